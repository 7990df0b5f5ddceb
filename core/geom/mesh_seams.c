/* mesh_seams.c -- splitting a model's vertices at mirror seams before its
 * tangents are computed (docs/spec.md §3.4).
 *
 * docs/spec.md §3.2 averages each vertex's triangle frames. Where a uv
 * island is mirrored against its neighbour (the halves of glTF's
 * NormalTangentMirrorTest; the two sides of most character models), the
 * vertices on the seam have the same position, normal and uv on both sides,
 * so a file (or Assimp's JoinIdenticalVertices) shares them; their triangles'
 * tangents point opposite ways and the average cancels, leaving the
 * degenerate-uv fallback on the seam and a frame smeared across the
 * triangles next to it. Giving each side its own copy of the vertex lets each
 * keep its own frame and handedness, which is what the built-in meshes (no
 * mirrored islands) always had. */
#include "mesh.h"

#include <stdlib.h>
#include <string.h>

/* The sign of triangle t's uv area (the determinant |M| of §3.1, up to its
 * sign convention): +1, -1, or 0 for a degenerate uv triangle. */
static int uv_winding(const struct scn_mesh *m, uint32_t t)
{
    const float *a = &m->uvs[2 * m->indices[t]], *b = &m->uvs[2 * m->indices[t + 1]],
                *c = &m->uvs[2 * m->indices[t + 2]];
    double area = ((double)b[0] - a[0]) * ((double)c[1] - a[1]) -
                  ((double)b[1] - a[1]) * ((double)c[0] - a[0]);
    return area > 0 ? 1 : area < 0 ? -1 : 0;
}

static bool grow(float **array, size_t old_count, size_t new_count)
{
    if (!*array)
        return true;
    float *grown = realloc(*array, new_count * sizeof *grown);
    if (!grown)
        return false;
    (void)old_count;
    *array = grown;
    return true;
}

int scn_mesh_split_mirror_seams(struct scn_mesh *m, uint32_t max_vertices, uint32_t *split,
                                struct scn_error *err)
{
    *split = 0;
    if (!m->uvs || m->tangents)
        return 0;
    uint32_t vc = m->vertex_count;
    /* Per vertex: bit 0 a triangle of positive uv winding uses it, bit 1 a
     * negative one. */
    unsigned char *seen = calloc((size_t)vc + 1, 1);
    if (!seen)
        return scn_fail(err, "out of memory splitting mirror seams");
    for (uint32_t t = 0; t + 2 < m->index_count; t += 3) {
        int w = uv_winding(m, t);
        for (int k = 0; k < 3 && w != 0; k++)
            seen[m->indices[t + k]] |= w > 0 ? 1 : 2;
    }
    uint32_t extra = 0;
    for (uint32_t v = 0; v < vc; v++)
        extra += seen[v] == 3;
    if (extra == 0) {
        free(seen);
        return 0;
    }
    if (extra > max_vertices - vc) {
        free(seen);
        return scn_fail(err, "more than %u vertices once its mirror seams are split",
                        max_vertices);
    }
    size_t n = (size_t)vc + extra;
    uint32_t *copy_of = malloc((size_t)vc * sizeof *copy_of + 1);
    if (!copy_of || !grow(&m->positions, vc * 3, n * 3) || !grow(&m->normals, vc * 3, n * 3) ||
        !grow(&m->uvs, vc * 2, n * 2) || !grow(&m->colors, vc * 4, n * 4) ||
        !grow(&m->uvs1, vc * 2, n * 2)) {
        free(seen);
        free(copy_of);
        return scn_fail(err, "out of memory splitting mirror seams");
    }
    /* The negative side of each seam vertex gets the copy. */
    uint32_t next = vc;
    for (uint32_t v = 0; v < vc; v++) {
        if (seen[v] != 3)
            continue;
        copy_of[v] = next;
        memcpy(&m->positions[3 * (size_t)next], &m->positions[3 * (size_t)v], 3 * sizeof(float));
        if (m->normals)
            memcpy(&m->normals[3 * (size_t)next], &m->normals[3 * (size_t)v], 3 * sizeof(float));
        memcpy(&m->uvs[2 * (size_t)next], &m->uvs[2 * (size_t)v], 2 * sizeof(float));
        if (m->colors)
            memcpy(&m->colors[4 * (size_t)next], &m->colors[4 * (size_t)v], 4 * sizeof(float));
        if (m->uvs1)
            memcpy(&m->uvs1[2 * (size_t)next], &m->uvs1[2 * (size_t)v], 2 * sizeof(float));
        next++;
    }
    for (uint32_t t = 0; t + 2 < m->index_count; t += 3)
        if (uv_winding(m, t) < 0)
            for (int k = 0; k < 3; k++)
                if (m->indices[t + k] < vc && seen[m->indices[t + k]] == 3)
                    m->indices[t + k] = copy_of[m->indices[t + k]];
    m->vertex_count = (uint32_t)n;
    *split = extra;
    free(seen);
    free(copy_of);
    return 0;
}
