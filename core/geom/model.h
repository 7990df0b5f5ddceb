/* model.h -- meshes from model files (OBJ, PLY, glTF 2.0 .gltf/.glb),
 * through model_assimp.so (model_module.h), loaded the first time a scene
 * has a mesh object.
 *
 * The attributes the file gives are used as they are (normals, the first uv
 * set, glTF tangents with their handedness); a missing one is computed only
 * when asked for: normals from the faces, angle-weighted
 * (scn_mesh_angle_weighted_normals), tangents by docs/spec.md §3
 * (scn_mesh_compute_tangents, the built-in meshes' method and guards).
 * Only the attributes asked for are kept.
 *
 * Every fault is one line naming the model file: a file that is not there
 * or not regular, an extension that is none of the four, what Assimp could
 * not read (truncated, corrupt), no triangles, an index out of range, a
 * position or attribute that is not finite, too many vertices.
 */
#ifndef SCN_MODEL_H
#define SCN_MODEL_H

#include <stdbool.h>
#include <stdint.h>

#include "error.h"
#include "mesh.h"
#include "scene.h"

/* More vertices or indices than this in one model are refused (the GL
 * draws with 32-bit indices; a file claiming more is broken or absurd). */
#define SCN_MODEL_MAX_VERTICES (1u << 26)
#define SCN_MODEL_MAX_INDICES (3u << 26)

/* What the file gave and what was computed, for -v. */
enum scn_model_source {
    SCN_MODEL_NOT_NEEDED = 0, /* not asked for: not loaded */
    SCN_MODEL_SUPPLIED,       /* every mesh of the file gave it */
    SCN_MODEL_COMPUTED,       /* no mesh gave it */
    SCN_MODEL_MIXED,          /* some gave it, the rest computed */
};
struct scn_model_report {
    int parts;                 /* meshes placed by the file's nodes */
    uint32_t vertices, triangles;
    uint32_t seam_splits; /* vertices copied at mirror seams (mesh_seams.c) */
    enum scn_model_source normals, uvs, tangents;
};

/* The module folder (NULL: SCENE_MODULE_DIR). */
void scn_model_set_module_dir(const char *dir);
bool scn_model_module_loaded(void);

/* Read `path` (select: a node or mesh name in it, or NULL for all) into
 * *out in model space with the attributes asked for (SCN_MESH_* bits;
 * tangents imply normals). mode: how missing tangents are computed. On
 * failure -1 with "PATH: ..." in err and *out untouched. */
int scn_model_load(const char *path, const char *select, uint32_t attributes,
                   enum scn_tangents mode, struct scn_mesh *out, struct scn_model_report *report,
                   struct scn_error *err);

/* The file of the texture that the material of the (selected) model gives
 * for role (one of scene.h's scn_model_roles), resolved
 * against the model's folder, malloc'd into *out. -1 with err set when the
 * role is unknown, the model has no such texture, or cannot be read. */
int scn_model_texture(const char *path, const char *select, const char *role, char **out,
                      struct scn_error *err);

/* model_ply.c: 0 when path's PLY header follows the format's grammar, else
 * -1 with "PATH:LINE: ..." (Assimp 5.2 loops forever on some malformed
 * ones). */
int scn_model_check_ply_header(const char *path, struct scn_error *err);

/* "supplied", "computed", ... for -v. */
const char *scn_model_source_name(enum scn_model_source s);

#endif /* SCN_MODEL_H */
