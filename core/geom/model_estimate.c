/* model_estimate.c -- what a model file will cost to read, before it is
 * read (model.h), for the memory budget (budget.c).
 *
 * A glTF says what it holds: model_gltf_check.c's reading gives the bytes
 * Assimp will hold (the file, its external and embedded buffers, embedded
 * images as stored), every accessor decoded, and the vertices and indices
 * of Assimp's meshes and of our copies. Measured (peak RSS of `scene
 * check` less that of a one-triangle glTF, 2-core VM): modelgen's
 * extbin-gltf sphere 1200x600 (721 801 vertices with normals and uvs,
 * 4 320 000 indices, a 40.4 MB external .bin) +487 MB, the same at 600x300
 * (10.1 MB .bin) +74 MB. Assimp's meshes, the copies JoinIdenticalVertices
 * makes, and one face allocation per triangle (aiFace plus its own 3
 * indices on the heap) come to about 64 bytes per attribute element and 48
 * per index over the decoded data; with those the two estimate 548 MB and
 * 137 MB (the larger is the one that matters: high by ~12%). Each node and
 * each mesh placed costs an aiNode or aiMesh (a 1 KB aiString name each)
 * and our part: 2 KB and 4 KB.
 *
 * OBJ and PLY do not say their size before they are read: their file
 * counts SCN_MODEL_BYTES_PER_FILE_BYTE times (budget.h), and an OBJ's
 * 'o', 'g' and 'usemtl' statements 4 KB each (a mesh and a node each,
 * measured: 100 000 'g' groups of one triangle 360 MB), 'usemtl' another
 * 36 KB (model_obj_check.c).
 */
#include "model.h"

#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "budget.h"
#include "model_gltf_check.h"

#define BYTES_PER_ATTRIBUTE_ELEMENT 64
#define BYTES_PER_INDEX 48
#define BYTES_PER_NODE 2048
#define BYTES_PER_PLACED_PRIMITIVE 4096
/* Our part (model_module.h): positions, normals, uvs, tangents, indices. */
#define PART_BYTES_PER_VERTEX (12 + 12 + 8 + 16)
#define OBJ_BYTES_PER_GROUP 4096
#define OBJ_BYTES_PER_MATERIAL (36 * 1024)

static uint64_t add(uint64_t a, uint64_t b)
{
    return b > UINT64_MAX - a ? UINT64_MAX : a + b;
}

static uint64_t mul(uint64_t a, uint64_t b)
{
    return a && b > UINT64_MAX / a ? UINT64_MAX : a * b;
}

static bool ends_with(const char *path, const char *ext)
{
    size_t n = strlen(path), e = strlen(ext);
    return n > e && strcasecmp(path + n - e, ext) == 0;
}

void scn_model_estimate(const char *path, struct scn_model_cost *out)
{
    memset(out, 0, sizeof *out);
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISREG(st.st_mode))
        return;
    uint64_t by_size = mul((uint64_t)st.st_size, SCN_MODEL_BYTES_PER_FILE_BYTE);
    out->reader_bytes = by_size;
    struct scn_error ignored;
    if (ends_with(path, ".gltf") || ends_with(path, ".glb")) {
        struct scn_gltf_facts f;
        if (scn_gltf_check(path, &f, &ignored) != 0)
            return;
        uint64_t b = add(f.file_bytes, f.accessor_bytes);
        b = add(b, mul(f.mesh_attributes, BYTES_PER_ATTRIBUTE_ELEMENT));
        b = add(b, mul(f.mesh_indices, BYTES_PER_INDEX));
        b = add(b, mul(f.nodes, BYTES_PER_NODE));
        b = add(b, mul(f.placed_primitives, BYTES_PER_PLACED_PRIMITIVE));
        b = add(b, add(mul(f.placed_vertices, PART_BYTES_PER_VERTEX),
                       mul(f.placed_indices, sizeof(uint32_t))));
        out->reader_bytes = b;
        out->vertices = f.placed_vertices;
        out->indices = f.placed_indices;
        scn_gltf_facts_free(&f);
    } else if (ends_with(path, ".obj")) {
        struct scn_model_obj_counts c;
        if (scn_model_check_obj(path, &c, &ignored) != 0)
            return;
        uint64_t groups = add(add(c.objects, c.groups), c.materials);
        out->reader_bytes = add(by_size, add(mul(groups, OBJ_BYTES_PER_GROUP),
                                             mul(c.materials, OBJ_BYTES_PER_MATERIAL)));
    }
}
