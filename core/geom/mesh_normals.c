/* mesh_normals.c -- vertex normals from the faces, for model files that
 * give none: each triangle adds its unit face normal weighted by its angle
 * at the vertex (Thürmer and Wüthrich, "Computing vertex normals from
 * polygonal facets", 1998). Unlike area weighting, the result does not
 * change when a face is split into more triangles, so a model's shading does
 * not depend on how its exporter triangulated it. */
#include "mesh.h"

#include <math.h>

#include "vec3.h"

/* The angle between a and b, in [0, pi]; 0 for a zero vector. atan2 of
 * |a x b| and a . b stays accurate near 0 and pi, where acos does not. */
static double angle_between(const double a[3], const double b[3])
{
    double c[3];
    scn_cross3(a, b, c);
    double s = sqrt(scn_dot3(c, c)), d = scn_dot3(a, b);
    return s == 0 && d == 0 ? 0 : atan2(s, d);
}

void scn_mesh_angle_weighted_normals(const float *positions, uint32_t vertex_count,
                                     const uint32_t *indices, uint32_t index_count,
                                     float *normals)
{
    for (uint32_t i = 0; i < 3 * vertex_count; i++)
        normals[i] = 0;
    for (uint32_t t = 0; t + 2 < index_count; t += 3) {
        double p[3][3];
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 3; c++)
                p[k][c] = positions[3 * indices[t + k] + c];
        double e01[3], e02[3], face[3];
        scn_sub3(p[1], p[0], e01);
        scn_sub3(p[2], p[0], e02);
        scn_cross3(e01, e02, face);
        /* A degenerate (zero-area) triangle has no direction to add. */
        if (scn_normalize3_in_place(face) != 0)
            continue;
        for (int k = 0; k < 3; k++) {
            double to_next[3], to_prev[3];
            scn_sub3(p[(k + 1) % 3], p[k], to_next);
            scn_sub3(p[(k + 2) % 3], p[k], to_prev);
            double w = angle_between(to_next, to_prev);
            float *n = &normals[3 * indices[t + k]];
            for (int c = 0; c < 3; c++)
                n[c] += (float)(w * face[c]);
        }
    }
    /* A vertex of no usable triangle gets +z: finite, and never drawn with
     * any area (scn_mesh_compute_tangents would replace a zero one too). */
    for (uint32_t v = 0; v < vertex_count; v++) {
        double n[3] = {normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]};
        if (scn_normalize3_in_place(n) != 0) {
            n[0] = n[1] = 0;
            n[2] = 1;
        }
        for (int c = 0; c < 3; c++)
            normals[3 * v + c] = (float)n[c];
    }
}
