/* fuzz_model.c -- libFuzzer target: the model path (model.c, the model
 * module, Assimp's OBJ, PLY and glTF 2.0 readers), as a scene's mesh object
 * reads a file.
 *
 * Input: the first byte picks the extension (and so the reader) and the
 * attributes asked for (so the computed normals, the mirror-seam split and
 * the tangents run too); the rest is the file, written to a temporary file
 * that scn_model_load() reads. The model module is found through
 * SCENE_MODULE_DIR (tools/fuzz.sh builds one with the sanitizers). Besides
 * "no crash, no leak, no undefined behaviour", every call keeps model.h's
 * contract: 0 with a mesh whose indices are in range and whose numbers are
 * finite, or -1 with the mesh untouched and a one-line message naming the
 * file. The load goes through a share (model_share.c), and the model's
 * base colour texture is then asked of the same share, as a scene's role
 * texture is: a file name, or an embedded image's bytes (a .glb
 * bufferView or a data: URI), or a one-line refusal naming the file; and
 * the file's materials as data, each once, with each one's base colour
 * texture by material (model_materials.c's questions).
 * (Decoding those bytes is fuzz_png's: png_decode.c, the same decoder.)
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz_file.h"
#include "model.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void require(int ok, const char *what, const char *detail)
{
    if (!ok) {
        fprintf(stderr, "fuzz_model: contract broken: %s: %s\n", what, detail ? detail : "");
        abort();
    }
}

static const char *const extensions[] = {".obj", ".ply", ".gltf", ".glb"};

static void check_mesh(const struct scn_mesh *m, uint32_t attrs, const char *path)
{
    require(m->vertex_count > 0 && m->index_count > 0 && m->index_count % 3 == 0,
            "empty mesh or not triangles", path);
    for (uint32_t i = 0; i < m->index_count; i++)
        require(m->indices[i] < m->vertex_count, "index out of range", path);
    size_t n = m->vertex_count;
    for (size_t i = 0; i < 3 * n; i++)
        require(isfinite(m->positions[i]), "position not finite", path);
    bool tangents = attrs & SCN_MESH_TANGENTS;
    require(!(attrs & SCN_MESH_NORMALS) && !tangents ? m->normals == NULL : m->normals != NULL,
            "normals not as asked", path);
    require(tangents ? m->tangents != NULL : m->tangents == NULL, "tangents not as asked", path);
    for (size_t i = 0; m->normals && i < 3 * n; i++)
        require(isfinite(m->normals[i]), "normal not finite", path);
    for (size_t i = 0; m->tangents && i < 4 * n; i++)
        require(isfinite(m->tangents[i]), "tangent not finite", path);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    const char *ext = extensions[data[0] & 3];
    /* bits 2-4: normals, uvs, tangents */
    uint32_t attrs = (data[0] >> 2) & 7;
    char path[512];
    if (fuzz_write_file(data + 1, size - 1, "fuzz_model", ext, path, sizeof path) == 0) {
        struct scn_mesh mesh = {.vertex_count = 7};
        struct scn_error err;
        memset(&err, 0, sizeof err);
        struct scn_model_share *share = scn_model_share_new();
        require(share != NULL, "out of memory", path);
        int rc = scn_model_load_shared(share, path, NULL, attrs, SCN_TANGENTS_PER_VERTEX, &mesh,
                                       NULL, &err);
        if (rc == 0) {
            check_mesh(&mesh, attrs, path);
            scn_mesh_free(&mesh);
        } else {
            require(rc == -1, "return value neither 0 nor -1", path);
            require(mesh.vertex_count == 7 && !mesh.positions, "mesh changed on failure",
                    err.message);
            require(err.message[0] != '\0', "failure without a message", path);
            require(strstr(err.message, "model module") == NULL, "the model module did not load",
                    err.message);
            require(strstr(err.message, path) != NULL, "message does not name the file",
                    err.message);
            require(strchr(err.message, '\n') == NULL && strchr(err.message, '\r') == NULL,
                    "message spans lines", err.message);
        }
        char *name = NULL;
        unsigned char *bytes = NULL;
        size_t n = 0;
        memset(&err, 0, sizeof err);
        if (scn_model_texture_shared(share, path, NULL, "base_color", &name, &bytes, &n, &err) ==
            0) {
            require(name != NULL, "a texture without a name", path);
            require(!bytes || n > 0, "embedded bytes without a size", path);
        } else {
            require(err.message[0] != '\0' && strstr(err.message, path) != NULL,
                    "texture failure without a message naming the file", err.message);
            require(strchr(err.message, '\n') == NULL, "message spans lines", err.message);
        }
        free(name);
        free(bytes);
        /* The file's materials, as a mesh without a material asks for them
         * (model_materials.c): each once, each with its role textures. */
        struct scn_model_material_list list;
        memset(&err, 0, sizeof err);
        if (scn_model_materials_shared(share, path, NULL, &list, &err) == 0) {
            require(list.count > 0, "a model with parts but no material entry", path);
            for (int i = 0; i < list.count; i++) {
                for (int j = 0; j < i; j++)
                    require(list.items[j].index != list.items[i].index,
                            "a material listed twice", path);
                require(memchr(list.items[i].material.name, 0,
                               sizeof list.items[i].material.name) != NULL,
                        "a material name not terminated", path);
                name = NULL;
                bytes = NULL;
                memset(&err, 0, sizeof err);
                if (scn_model_material_texture_shared(share, path, (int)list.items[i].index,
                                                      "base_color", &name, &bytes, &n,
                                                      &err) == 0)
                    require(name != NULL && (!bytes || n > 0), "a material's texture", path);
                else
                    require(err.message[0] != '\0' && strstr(err.message, path) != NULL &&
                                strchr(err.message, '\n') == NULL,
                            "material texture failure without one line naming the file",
                            err.message);
                free(name);
                free(bytes);
            }
            scn_model_material_list_free(&list);
        } else {
            require(err.message[0] != '\0' && strstr(err.message, path) != NULL &&
                        strchr(err.message, '\n') == NULL,
                    "materials failure without one line naming the file", err.message);
        }
        scn_model_share_free(share);
        unlink(path);
    }
    return 0;
}
