/* mesh_copy.c -- a mesh's copy with some of its attributes (mesh.h). */
#include "mesh.h"

#include <stdlib.h>
#include <string.h>

/* A copy of n floats, or NULL when src is NULL or not wanted; false when
 * out of memory. */
static bool copy_floats(float **dst, const float *src, size_t n, bool wanted)
{
    *dst = NULL;
    if (!src || !wanted)
        return true;
    if (!(*dst = malloc(n * sizeof **dst)))
        return false;
    memcpy(*dst, src, n * sizeof **dst);
    return true;
}

int scn_mesh_copy(const struct scn_mesh *src, uint32_t attributes, struct scn_mesh *out,
                  struct scn_error *err)
{
    struct scn_mesh m;
    memset(&m, 0, sizeof m);
    size_t n = src->vertex_count;
    bool tangents = attributes & SCN_MESH_TANGENTS;
    m.vertex_count = src->vertex_count;
    m.index_count = src->index_count;
    bool ok = copy_floats(&m.positions, src->positions, 3 * n, true) &&
              copy_floats(&m.normals, src->normals, 3 * n,
                          tangents || (attributes & SCN_MESH_NORMALS)) &&
              copy_floats(&m.uvs, src->uvs, 2 * n, tangents || (attributes & SCN_MESH_UVS)) &&
              copy_floats(&m.tangents, src->tangents, 4 * n, tangents) &&
              copy_floats(&m.colors, src->colors, 4 * n, attributes & SCN_MESH_COLORS) &&
              copy_floats(&m.uvs1, src->uvs1, 2 * n, attributes & SCN_MESH_UVS1);
    if (ok && (m.indices = malloc((size_t)src->index_count * sizeof *m.indices + 1)))
        memcpy(m.indices, src->indices, (size_t)src->index_count * sizeof *m.indices);
    if (!ok || !m.indices) {
        scn_mesh_free(&m);
        return scn_fail(err, "out of memory copying a mesh of %u vertices", src->vertex_count);
    }
    *out = m;
    return 0;
}
