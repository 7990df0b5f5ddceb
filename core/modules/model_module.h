/* model_module.h -- the private C ABI between model.c and model_assimp.so.
 *
 * model_assimp.so exports one function, named by SCN_MODEL_MODULE_SYMBOL,
 * that returns a constant table of plain C function pointers. The module
 * only talks to Assimp: it imports the file, walks the node tree, and copies
 * each selected mesh out with its node's accumulated transform. It never
 * prints: Assimp's log is routed into a buffer and the failure, with the
 * log's last error line, comes back in `message` (one line, no newline).
 *
 * Division of work: model.c resolves the path, refuses files it can tell
 * are wrong before Assimp sees them, and validates everything the module
 * returns (counts, index ranges, finite numbers, the memory budget); it
 * applies the transforms and computes missing attributes. So the module
 * copies what Assimp gives without judging it.
 *
 * Change SCN_MODEL_MODULE_ABI whenever this table or a struct here changes;
 * model.c refuses a module whose number differs.
 */
#ifndef SCN_MODEL_MODULE_H
#define SCN_MODEL_MODULE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SCN_MODEL_MODULE_ABI 3
#define SCN_MODEL_MODULE_FILE "model_assimp.so"
#define SCN_MODEL_MODULE_SYMBOL "scn_model_module_v1"

/* One mesh of the file as one node places it. Arrays are malloc'd by the
 * module and freed by its release(); an attribute the file does not give is
 * NULL. */
struct scn_model_part {
    double transform[16]; /* node to model space, column-major (GL order):
                             p_model = M p_mesh */
    uint32_t vertex_count;
    uint32_t index_count;  /* 3 per triangle: the module keeps triangles only */
    float *positions;      /* 3 per vertex, mesh space */
    float *normals;        /* 3 per vertex or NULL */
    float *uvs;            /* 2 per vertex (first uv set) or NULL; v = 0 is the
                              image's bottom row (Assimp flips glTF's v) */
    float *tangents;       /* 4 per vertex or NULL: xyz along increasing u,
                              w = +1 or -1 so that w * cross(N, T) is the
                              file's bitangent (glTF's TANGENT.w) */
    uint32_t *indices;     /* index_count; NOT range-checked here */
    unsigned material;     /* the file's material index */
    char node_name[64];    /* the node placing it and the mesh's own name, cut */
    char mesh_name[64];    /* to fit, for messages ("" when the file has none) */
};

/* Bytes of the model file that the module serves as '_' whatever the file
 * holds (model_gltf_check.h: a glTF member name made one Assimp does not
 * know, the length of the file unchanged). Sorted or not; they apply to
 * the file named by path only, not to the files it refers to. */
struct scn_model_patch {
    uint64_t at;
    uint32_t size;
};

struct scn_model_data {
    struct scn_model_part *parts;
    int part_count;
};

/* load()'s flags. */
enum {
    /* Meshes that give no normals get flat ones, each face's own, before
     * vertices are joined (Assimp's GenNormals: the corners of a face are
     * still vertices of their own then), so a hard edge stays hard. For
     * OBJ only (whose reader gives each face corner its own vertex); model.c
     * asks for it when no smoothing group ('s') asks for smooth normals. */
    SCN_MODEL_LOAD_FLAT_NORMALS = 1u << 0,
};

/* The texture roles a scene may name (scene format: textures "model"). */
enum scn_model_role {
    SCN_MODEL_ROLE_BASE_COLOR = 0,
    SCN_MODEL_ROLE_NORMAL,
    SCN_MODEL_ROLE_EMISSIVE,
    SCN_MODEL_ROLE_OCCLUSION,
    SCN_MODEL_ROLE_COUNT
};

struct scn_model_module {
    int abi; /* SCN_MODEL_MODULE_ABI */

    /* Import path; select NULL: every mesh of every node, else the node or
     * mesh of that name (node names first). *out is set only on success;
     * on failure -1 and a one-line message. */
    int (*load)(const char *path, const char *select, const struct scn_model_patch *patches,
                int patch_count, unsigned flags, struct scn_model_data *out, char *message,
                size_t message_size);

    /* Everything load() allocated. */
    void (*release)(struct scn_model_data *data);

    /* The file name the material of the first selected mesh gives for
     * `role` (as written in the file, relative to it), into out. 0 on
     * success, 1 when that material has no such texture, -1 on failure
     * with a message. */
    int (*texture)(const char *path, const char *select, const struct scn_model_patch *patches,
                   int patch_count, enum scn_model_role role, char *out, size_t out_size,
                   char *message, size_t message_size);
};

typedef const struct scn_model_module *(*scn_model_module_entry)(void);

/* The one symbol the module exports. */
const struct scn_model_module *scn_model_module_v1(void);

#ifdef __cplusplus
}
#endif

#endif /* SCN_MODEL_MODULE_H */
