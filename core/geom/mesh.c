/* mesh.c -- CPU geometry: lat/long spheres, triangle lists, the water height
 * field and tangent frames (see mesh.h).
 *
 * Everything is computed in double and stored as float. Vectors are
 * normalised by first dividing by their largest component, so huge (1e30),
 * tiny and denormal inputs give unit vectors instead of Inf, NaN or zero.
 *
 * Tangent convention (what the shaders expect, core/effect.h): tangent.xyz is
 * the unit direction of increasing u, and the bitangent the shader rebuilds,
 * w * cross(N, T), is the direction of increasing v (OpenGL normal maps:
 * green points up the image, towards +v). docs/spec.md §3.1's B is the opposite: its
 * matrix solves v12 = c12u T + (-c12v) B, so B_spec = -dP/dv. Hence
 *   w = sign(dot(cross(N, T), -B_spec)),  +1 when that dot is zero.
 * Where no tangent can be found (no triangle with both area and independent
 * uvs touches the vertex, or T is parallel to N), the frame falls back to a
 * unit vector perpendicular to N: cross(N, axis least aligned with N), w = +1.
 */
#include "mesh.h"
#include "vec3.h"

#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#define MESH_PI 3.14159265358979323846

#define KNOWN_ATTRIBUTES (SCN_MESH_NORMALS | SCN_MESH_UVS | SCN_MESH_TANGENTS)

#define SPHERE_MIN_SLICES 3
#define SPHERE_MIN_STACKS 2
#define SPHERE_MAX_STACKS 4096
/* Radii whose float positions are neither Inf nor flushed to zero, with
 * room left for the object's scale. */
#define SPHERE_MIN_RADIUS SCN_MIN_SPHERE_RADIUS
#define SPHERE_MAX_RADIUS 1e30

/* |M| relative to |c12| |c13| (the sine of the angle between the two uv
 * edges): below this the uvs are taken as colinear and the triangle gives no
 * tangent, since M^-1 would only amplify rounding. */
#define UV_DEGENERATE_EPS 1e-10
/* Twice the area relative to the longest edge squared: below this a triangle
 * is thinner than float positions resolve, so its plane is rounding noise
 * and it contributes nothing. Slivers above it count normally. */
#define AREA_DEGENERATE_EPS 1e-9
/* |T - N (N.T)| for a unit T, the sine of the angle between T and N: below
 * this the averaged tangent is (nearly) along the normal and its projection
 * is noise, so the fallback frame is used. */
#define GRAM_SCHMIDT_EPS 1e-5

/* ---------------------------------------------------------------- vectors */

static void load3(const float *f, double out[3])
{
    out[0] = f[0];
    out[1] = f[1];
    out[2] = f[2];
}

/* Unit normal from a stored one; (0, 1, 0) if it cannot be normalised. */
static void unit_normal_or_up(const float *f, double out[3])
{
    load3(f, out);
    if (scn_normalize3_in_place(out) != 0) {
        out[0] = 0.0;
        out[1] = 1.0;
        out[2] = 0.0;
    }
}

/* Write the orthonormal frame for unit normal n: t (any length) made
 * perpendicular to n by Gram-Schmidt, and w chosen so that w * cross(n, t)
 * points along vdir (the direction of increasing v); see the top comment. */
static void store_frame(const double n[3], const double t[3], const double vdir[3], float out[4])
{
    double tt[3] = {t[0], t[1], t[2]};
    if (scn_normalize3_in_place(tt) == 0) {
        double d = scn_dot3(n, tt);
        double tp[3] = {tt[0] - n[0] * d, tt[1] - n[1] * d, tt[2] - n[2] * d};
        double len = sqrt(scn_dot3(tp, tp));
        if (isfinite(len) && len > GRAM_SCHMIDT_EPS) {
            tp[0] /= len;
            tp[1] /= len;
            tp[2] /= len;
            double b[3];
            scn_cross3(n, tp, b);
            double side = scn_dot3(b, vdir);
            out[0] = (float)tp[0];
            out[1] = (float)tp[1];
            out[2] = (float)tp[2];
            out[3] = side < 0.0 ? -1.0f : 1.0f;
            return;
        }
    }
    double p[3];
    scn_perpendicular3(n, p);
    out[0] = (float)p[0];
    out[1] = (float)p[1];
    out[2] = (float)p[2];
    out[3] = 1.0f;
}

/* -------------------------------------------------------------- triangles */

struct tri_info {
    int has_area;     /* normal and angle valid */
    int has_tangent;  /* tangent and bitangent valid (implies has_area) */
    double normal[3]; /* unit, counter-clockwise face normal */
    double angle[3];  /* interior angle at each corner, radians */
    double tangent[3], bitangent[3]; /* unit; T and B of docs/spec.md §3.1 */
};

/* Face normal, corner angles and docs/spec.md §3.1's T and B directions of one
 * triangle. Edges are divided by their largest component and uv deltas by
 * theirs before anything is multiplied, so any finite input works; only the
 * directions are kept (positive scalings do not change them). */
static void analyse_triangle(const double p0[3], const double p1[3], const double p2[3],
                             const double c0[2], const double c1[2], const double c2[2],
                             struct tri_info *ti)
{
    memset(ti, 0, sizeof *ti);
    double e01[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    double e02[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    if (!scn_finite3(e01) || !scn_finite3(e02))
        return;
    double s = fmax(scn_max_abs3(e01), scn_max_abs3(e02));
    if (s == 0.0)
        return;
    for (int k = 0; k < 3; k++) {
        e01[k] /= s;
        e02[k] /= s;
    }
    double e12[3] = {e02[0] - e01[0], e02[1] - e01[1], e02[2] - e01[2]};

    double cr[3];
    scn_cross3(e01, e02, cr);
    double area2 = sqrt(scn_dot3(cr, cr)); /* twice the (scaled) area */
    double longest = fmax(scn_dot3(e01, e01), fmax(scn_dot3(e02, e02), scn_dot3(e12, e12)));
    if (!(area2 > AREA_DEGENERATE_EPS * longest))
        return;
    ti->normal[0] = cr[0];
    ti->normal[1] = cr[1];
    ti->normal[2] = cr[2];
    if (scn_normalize3_in_place(ti->normal) != 0)
        return;
    /* |cross| of any two edges of a triangle is twice its area, so only the
     * dot products differ between the corners. */
    double m01[3] = {-e01[0], -e01[1], -e01[2]};
    double m02[3] = {-e02[0], -e02[1], -e02[2]};
    double m12[3] = {-e12[0], -e12[1], -e12[2]};
    ti->angle[0] = atan2(area2, scn_dot3(e01, e02));
    ti->angle[1] = atan2(area2, scn_dot3(m01, e12));
    ti->angle[2] = atan2(area2, scn_dot3(m02, m12));
    ti->has_area = 1;

    double c12[2] = {c1[0] - c0[0], c1[1] - c0[1]};
    double c13[2] = {c2[0] - c0[0], c2[1] - c0[1]};
    if (!isfinite(c12[0]) || !isfinite(c12[1]) || !isfinite(c13[0]) || !isfinite(c13[1]))
        return;
    /* u and v are scaled apart: that leaves the directions of T and B as
     * they are, and makes the colinearity test below blind to a texture
     * stretched along one axis (u in 1e30, v in 1e-30). */
    double su = fmax(fabs(c12[0]), fabs(c13[0])), sv = fmax(fabs(c12[1]), fabs(c13[1]));
    if (su == 0.0 || sv == 0.0)
        return;
    c12[0] /= su;
    c13[0] /= su;
    c12[1] /= sv;
    c13[1] /= sv;
    /* |M| for M = [c12u -c12v; c13u -c13v] */
    double det = c12[0] * -c13[1] - -c12[1] * c13[0];
    double lens = sqrt((c12[0] * c12[0] + c12[1] * c12[1]) * (c13[0] * c13[0] + c13[1] * c13[1]));
    if (!(fabs(det) > UV_DEGENERATE_EPS * lens))
        return;
    /* [T; B] = M^-1 [v12; v13]; dividing by |M| only scales, so multiply
     * by its sign instead (no overflow for a small |M|). */
    double sg = det > 0.0 ? 1.0 : -1.0;
    for (int k = 0; k < 3; k++) {
        ti->tangent[k] = sg * (-c13[1] * e01[k] + c12[1] * e02[k]);
        ti->bitangent[k] = sg * (-c13[0] * e01[k] + c12[0] * e02[k]);
    }
    if (scn_normalize3_in_place(ti->tangent) != 0 || scn_normalize3_in_place(ti->bitangent) != 0)
        return;
    ti->has_tangent = 1;
}

static void analyse_mesh_triangle(const struct scn_mesh *m, const uint32_t idx[3],
                                  struct tri_info *ti)
{
    double p[3][3], c[3][2];
    for (int k = 0; k < 3; k++) {
        load3(m->positions + 3 * (size_t)idx[k], p[k]);
        c[k][0] = m->uvs[2 * (size_t)idx[k]];
        c[k][1] = m->uvs[2 * (size_t)idx[k] + 1];
    }
    analyse_triangle(p[0], p[1], p[2], c[0], c[1], c[2], ti);
}

int scn_triangle_tangent(const double p1[3], const double p2[3], const double p3[3],
                         const double c1[2], const double c2[2], const double c3[2],
                         double tangent[3], double bitangent[3])
{
    if (!p1 || !p2 || !p3 || !c1 || !c2 || !c3 || !tangent || !bitangent)
        return -1;
    double v12[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
    double v13[3] = {p3[0] - p1[0], p3[1] - p1[1], p3[2] - p1[2]};
    double c12u = c2[0] - c1[0], c12v = c2[1] - c1[1];
    double c13u = c3[0] - c1[0], c13v = c3[1] - c1[1];
    if (!isfinite(c12u) || !isfinite(c12v) || !isfinite(c13u) || !isfinite(c13v))
        return -1;

    /* Near-zero test on deltas scaled per axis (as in analyse_triangle), so
     * it means "colinear or repeated uvs" whatever the scale of u and v. */
    double su = fmax(fabs(c12u), fabs(c13u)), sv = fmax(fabs(c12v), fabs(c13v));
    if (su == 0.0 || sv == 0.0)
        return -1;
    double a = c12u / su, b = c12v / sv, c = c13u / su, d = c13v / sv;
    double sdet = a * -d - -b * c;
    if (!(fabs(sdet) > UV_DEGENERATE_EPS * sqrt((a * a + b * b) * (c * c + d * d))))
        return -1;

    /* docs/spec.md §3.1's expansion, unscaled:
     * [T; B] = 1/|M| [-c13v c12v; -c13u c12u] [v12; v13]. */
    double det = c12u * -c13v - -c12v * c13u;
    if (det == 0.0)
        return -1;
    double t[3], bt[3];
    for (int k = 0; k < 3; k++) {
        t[k] = (-c13v * v12[k] + c12v * v13[k]) / det;
        bt[k] = (-c13u * v12[k] + c12u * v13[k]) / det;
    }
    if (!scn_finite3(t) || !scn_finite3(bt))
        return -1;
    memcpy(tangent, t, sizeof t);
    memcpy(bitangent, bt, sizeof bt);
    return 0;
}

/* ------------------------------------------------------------- tangents */

/* The mesh a tangent pass can work on: a known mode, positions, normals
 * and uvs, whole triangles, every index inside the vertex array. */
/* Triangle idx analysed into ti; whether it has a tangent frame to add
 * (zero-area triangles and those with degenerate uvs have none). */
static bool triangle_has_tangent(const struct scn_mesh *m, const uint32_t idx[3],
                                 struct tri_info *ti)
{
    analyse_mesh_triangle(m, idx, ti);
    return ti->has_tangent;
}

static int check_tangent_input(const struct scn_mesh *m, enum scn_tangents mode,
                               struct scn_error *err)
{
    if (!m)
        return scn_fail(err, "tangents: no mesh");
    if (mode != SCN_TANGENTS_PER_VERTEX && mode != SCN_TANGENTS_PER_FACE)
        return scn_fail(err, "tangents: unknown mode %d", (int)mode);
    if (!m->positions || !m->normals || !m->uvs)
        return scn_fail(err, "tangents: the mesh needs positions, normals and uvs");
    if (m->vertex_count == 0)
        return scn_fail(err, "tangents: the mesh has no vertices");
    if (m->index_count % 3 != 0)
        return scn_fail(err, "tangents: index count %u is not a multiple of 3",
                        (unsigned)m->index_count);
    if (m->index_count > 0 && !m->indices)
        return scn_fail(err, "tangents: the mesh has no index array");
    for (uint32_t i = 0; i < m->index_count; i++)
        if (m->indices[i] >= m->vertex_count)
            return scn_fail(err, "tangents: index %u is %u, past the %u vertices", (unsigned)i,
                            (unsigned)m->indices[i], (unsigned)m->vertex_count);
    return 0;
}

/* A zero or non-finite vertex normal cannot anchor a frame. It is
 * replaced, in mesh->normals too so the frame stays orthonormal with what
 * the shader reads, by the angle-weighted normal of the triangles around
 * it, or (0, 1, 0) when they have no area either. `bad` is a zeroed
 * scratch array of one byte per vertex. */
static void repair_vertex_normals(struct scn_mesh *m, unsigned char *bad)
{
    size_t vc = m->vertex_count;
    size_t bad_count = 0;
    for (size_t v = 0; v < vc; v++) {
        double n[3];
        load3(m->normals + 3 * v, n);
        if (scn_normalize3_in_place(n) != 0) {
            bad[v] = 1;
            bad_count++;
            m->normals[3 * v] = m->normals[3 * v + 1] = m->normals[3 * v + 2] = 0.0f;
        }
    }
    if (bad_count == 0)
        return;
    for (uint32_t i = 0; i < m->index_count; i += 3) {
        const uint32_t *idx = m->indices + i;
        if (!bad[idx[0]] && !bad[idx[1]] && !bad[idx[2]])
            continue;
        struct tri_info ti;
        analyse_mesh_triangle(m, idx, &ti);
        if (!ti.has_area)
            continue;
        for (int k = 0; k < 3; k++) {
            if (!bad[idx[k]])
                continue;
            float *n = m->normals + 3 * (size_t)idx[k];
            for (int c = 0; c < 3; c++)
                n[c] += (float)(ti.angle[k] * ti.normal[c]);
        }
    }
    for (size_t v = 0; v < vc; v++) {
        if (!bad[v])
            continue;
        double n[3];
        unit_normal_or_up(m->normals + 3 * v, n);
        for (int c = 0; c < 3; c++)
            m->normals[3 * v + c] = (float)n[c];
    }
}

/* Every vertex starts with the fallback; each triangle with a tangent then
 * overwrites its corners, so with shared vertices the later triangle wins
 * (scenes use per-face with unshared vertices, where each vertex has
 * exactly one triangle). */
static void store_face_frames(const struct scn_mesh *m, float *tangents)
{
    static const double zero[3] = {0.0, 0.0, 0.0};
    for (size_t v = 0; v < m->vertex_count; v++) {
        double n[3];
        unit_normal_or_up(m->normals + 3 * v, n);
        store_frame(n, zero, zero, tangents + 4 * v);
    }
    for (uint32_t i = 0; i < m->index_count; i += 3) {
        const uint32_t *idx = m->indices + i;
        struct tri_info ti;
        if (!triangle_has_tangent(m, idx, &ti))
            continue;
        double vdir[3] = {-ti.bitangent[0], -ti.bitangent[1], -ti.bitangent[2]};
        for (int k = 0; k < 3; k++) {
            double n[3];
            unit_normal_or_up(m->normals + 3 * (size_t)idx[k], n);
            store_frame(n, ti.tangent, vdir, tangents + 4 * (size_t)idx[k]);
        }
    }
}

/* Per vertex: sum the unit per-triangle T and B weighted by the corner
 * angle. Unit vectors make the sum independent of the triangles' sizes
 * (and of the coordinates' scale: no overflow at 1e30), and angle
 * weights make it independent of how a surface is split into triangles
 * (a fan of thin triangles does not outvote one wide one). Zero-area
 * triangles and those with degenerate uvs add nothing. T sums go into
 * tangents (stride 4), B sums into bsum (stride 3). */
static void sum_vertex_frames(const struct scn_mesh *m, float *tangents, float *bsum)
{
    memset(tangents, 0, m->vertex_count * 4 * sizeof *tangents);
    for (uint32_t i = 0; i < m->index_count; i += 3) {
        const uint32_t *idx = m->indices + i;
        struct tri_info ti;
        if (!triangle_has_tangent(m, idx, &ti))
            continue;
        for (int k = 0; k < 3; k++) {
            size_t v = idx[k];
            for (int c = 0; c < 3; c++) {
                tangents[4 * v + c] += (float)(ti.angle[k] * ti.tangent[c]);
                bsum[3 * v + c] += (float)(ti.angle[k] * ti.bitangent[c]);
            }
        }
    }
}

/* A sphere grid's seam columns 0 and slices are one point of the surface:
 * both get the sum of the two, the pole rows left as they are. */
static void weld_seam_sums(float *tangents, float *bsum, int slices, int stacks)
{
    size_t cols = (size_t)slices + 1;
    for (size_t j = 1; j < (size_t)stacks; j++) {
        size_t a = j * cols, b = a + (size_t)slices;
        for (int c = 0; c < 3; c++) {
            float t = tangents[4 * a + c] + tangents[4 * b + c];
            float bb = bsum[3 * a + c] + bsum[3 * b + c];
            tangents[4 * a + c] = tangents[4 * b + c] = t;
            bsum[3 * a + c] = bsum[3 * b + c] = bb;
        }
    }
}

/* The summed frames, orthonormalised against each vertex normal, with the
 * handedness from the flipped B (docs/spec.md §3.2). */
static void store_vertex_frames(const struct scn_mesh *m, float *tangents, const float *bsum)
{
    for (size_t v = 0; v < m->vertex_count; v++) {
        double n[3], t[3], vdir[3];
        unit_normal_or_up(m->normals + 3 * v, n);
        load3(tangents + 4 * v, t);
        load3(bsum + 3 * v, vdir);
        vdir[0] = -vdir[0];
        vdir[1] = -vdir[1];
        vdir[2] = -vdir[2];
        store_frame(n, t, vdir, tangents + 4 * v);
    }
}

/* The tangent pass shared by scn_mesh_compute_tangents and the sphere.
 * weld_slices > 0 names a sphere grid whose seam columns 0 and weld_slices
 * are one point of the surface: their sums are merged so the seam vertices
 * average over both sides like any other vertex (their u differs by 1, which
 * does not change the uv deltas within a triangle). */
static int build_tangents(struct scn_mesh *m, enum scn_tangents mode, int weld_slices,
                          int weld_stacks, struct scn_error *err)
{
    if (check_tangent_input(m, mode, err) != 0)
        return -1;

    size_t vc = m->vertex_count;
    if (vc > SIZE_MAX / (4 * sizeof(float)))
        return scn_fail(err, "tangents: %zu vertices are too many", vc);
    float *tangents = m->tangents;
    float *owned = NULL;
    if (!tangents) {
        owned = tangents = malloc(vc * 4 * sizeof *tangents);
        if (!tangents)
            return scn_fail(err, "tangents: out of memory for %zu vertices", vc);
    }
    float *bsum = NULL;
    if (mode == SCN_TANGENTS_PER_VERTEX) {
        bsum = calloc(vc * 3, sizeof *bsum);
        if (!bsum) {
            free(owned);
            return scn_fail(err, "tangents: out of memory for %zu vertices", vc);
        }
    }
    unsigned char *bad = calloc(vc, 1);
    if (!bad) {
        free(owned);
        free(bsum);
        return scn_fail(err, "tangents: out of memory for %zu vertices", vc);
    }
    /* Nothing can fail from here on: the mesh may be written. */
    m->tangents = tangents;
    repair_vertex_normals(m, bad);
    free(bad);

    if (mode == SCN_TANGENTS_PER_FACE) {
        store_face_frames(m, tangents);
        return 0;
    }
    sum_vertex_frames(m, tangents, bsum);
    if (weld_slices > 0)
        weld_seam_sums(tangents, bsum, weld_slices, weld_stacks);
    store_vertex_frames(m, tangents, bsum);
    free(bsum);
    return 0;
}

int scn_mesh_compute_tangents(struct scn_mesh *mesh, enum scn_tangents mode,
                              struct scn_error *err)
{
    return build_tangents(mesh, mode, 0, 0, err);
}

/* ------------------------------------------------------------ allocation */

/* malloc of count * size with the product checked; NULL on overflow. */
static void *alloc_array(size_t count, size_t size)
{
    if (size != 0 && count > SIZE_MAX / size)
        return NULL;
    return malloc(count * size == 0 ? 1 : count * size);
}

struct scn_water_cache {
    int wave_count;
    size_t vertex_count;
    struct scn_wave waves[SCN_MAX_WAVES]; /* what the factors were made from */
    double *factors;                      /* 5 per vertex per wave */
};

static void water_cache_free(struct scn_mesh *mesh)
{
    if (mesh->water_cache) {
        free(mesh->water_cache->factors);
        free(mesh->water_cache);
        mesh->water_cache = NULL;
    }
}

void scn_mesh_free(struct scn_mesh *mesh)
{
    if (!mesh)
        return;
    water_cache_free(mesh);
    free(mesh->positions);
    free(mesh->normals);
    free(mesh->uvs);
    free(mesh->tangents);
    free(mesh->colors);
    free(mesh->uvs1);
    free(mesh->indices);
    memset(mesh, 0, sizeof *mesh);
}

/* Allocate the arrays of m for vc vertices and ic indices; normals, uvs and
 * tangents only where asked. On failure everything is freed. */
/* The attribute bits a generator was asked for, checked ("WHAT: unknown
 * attribute bits 0x..."), and what it must build for them: tangents need
 * normals and uvs, so those are built when tangents are asked and dropped
 * afterwards if they were not. */
struct wanted {
    int tangents, normals, uvs;
};

static int check_attributes(const char *what, uint32_t attributes, struct wanted *w,
                            struct scn_error *err)
{
    if (attributes & ~(uint32_t)KNOWN_ATTRIBUTES)
        return scn_fail(err, "%s: unknown attribute bits 0x%x", what,
                        (unsigned)(attributes & ~(uint32_t)KNOWN_ATTRIBUTES));
    w->tangents = (attributes & SCN_MESH_TANGENTS) != 0;
    w->normals = w->tangents || (attributes & SCN_MESH_NORMALS);
    w->uvs = w->tangents || (attributes & SCN_MESH_UVS);
    return 0;
}

static int alloc_mesh(struct scn_mesh *m, size_t vc, size_t ic, int normals, int uvs,
                      int tangents, const char *what, struct scn_error *err)
{
    memset(m, 0, sizeof *m);
    if (vc > UINT32_MAX || ic > UINT32_MAX)
        return scn_fail(err, "%s: %zu vertices and %zu indices are too many", what, vc, ic);
    m->vertex_count = (uint32_t)vc;
    m->index_count = (uint32_t)ic;
    int ok = (m->positions = alloc_array(vc, 3 * sizeof(float))) != NULL;
    if (ok && normals)
        ok = (m->normals = alloc_array(vc, 3 * sizeof(float))) != NULL;
    if (ok && uvs)
        ok = (m->uvs = alloc_array(vc, 2 * sizeof(float))) != NULL;
    if (ok && tangents)
        ok = (m->tangents = alloc_array(vc, 4 * sizeof(float))) != NULL;
    if (ok)
        ok = (m->indices = alloc_array(ic, sizeof(uint32_t))) != NULL;
    if (!ok) {
        scn_mesh_free(m);
        return scn_fail(err, "%s: out of memory for %zu vertices", what, vc);
    }
    return 0;
}

/* After tangents were built, drop the normals or uvs they needed but the
 * caller did not ask for. */
static void drop_unasked(struct scn_mesh *m, uint32_t attributes)
{
    if (!(attributes & SCN_MESH_NORMALS)) {
        free(m->normals);
        m->normals = NULL;
    }
    if (!(attributes & SCN_MESH_UVS)) {
        free(m->uvs);
        m->uvs = NULL;
    }
}

/* ---------------------------------------------------------------- sphere */

int scn_mesh_sphere(struct scn_mesh *mesh, int slices, int stacks, double radius,
                    uint32_t attributes, struct scn_error *err)
{
    if (!mesh)
        return scn_fail(err, "sphere: no mesh to fill");
    if (slices < SPHERE_MIN_SLICES || slices > SCN_MAX_SPHERE_SLICES)
        return scn_fail(err, "sphere: slices %d out of range [%d, %d]", slices,
                        SPHERE_MIN_SLICES, SCN_MAX_SPHERE_SLICES);
    if (stacks < SPHERE_MIN_STACKS || stacks > SPHERE_MAX_STACKS)
        return scn_fail(err, "sphere: stacks %d out of range [%d, %d]", stacks,
                        SPHERE_MIN_STACKS, SPHERE_MAX_STACKS);
    if (!isfinite(radius) || radius < SPHERE_MIN_RADIUS || radius > SPHERE_MAX_RADIUS)
        return scn_fail(err, "sphere: radius %g out of range [%g, %g]", radius,
                        SPHERE_MIN_RADIUS, SPHERE_MAX_RADIUS);
    struct wanted w;
    if (check_attributes("sphere", attributes, &w, err) != 0)
        return -1;
    int want_t = w.tangents, want_n = w.normals, want_uv = w.uvs;
    size_t cols = (size_t)slices + 1, rows = (size_t)stacks + 1;
    /* Two triangles per cell, one in each pole band (the other would have
     * two corners at the pole: zero area). */
    size_t triangles = (size_t)slices * (2 * (size_t)stacks - 2);
    struct scn_mesh m;
    if (alloc_mesh(&m, cols * rows, 3 * triangles, want_n, want_uv, 0, "sphere", err) != 0)
        return -1;
    /* Every row has the same longitudes: their sines and cosines computed
     * once (the same calls on the same arguments, so the same bits), not
     * once per vertex. The seam column i = slices is computed as column 0,
     * so its positions and normals equal column 0's bit for bit. */
    double *sin_theta = alloc_array(2 * cols, sizeof *sin_theta);
    if (!sin_theta) {
        scn_mesh_free(&m);
        return scn_fail(err, "sphere: out of memory for %d slices", slices);
    }
    double *cos_theta = sin_theta + cols;
    for (size_t i = 0; i < cols; i++) {
        size_t ii = i == (size_t)slices ? 0 : i;
        double theta = 2.0 * MESH_PI * (double)ii / (double)slices;
        sin_theta[i] = sin(theta);
        cos_theta[i] = cos(theta);
    }

    for (size_t j = 0; j < rows; j++) {
        double phi = MESH_PI * (double)j / (double)stacks;
        double sp = sin(phi), cp = cos(phi);
        int pole = j == 0 || j == (size_t)stacks;
        /* Exact poles: sin(pi) is 1.2e-16 in double, not 0. */
        if (j == 0) {
            sp = 0.0;
            cp = 1.0;
        } else if (j == (size_t)stacks) {
            sp = 0.0;
            cp = -1.0;
        }
        for (size_t i = 0; i < cols; i++) {
            double st = sin_theta[i], ct = cos_theta[i];
            double n[3] = {sp * ct, -cp, sp * st};
            if (pole)
                n[0] = n[2] = 0.0;
            size_t v = j * cols + i;
            for (int c = 0; c < 3; c++)
                m.positions[3 * v + c] = (float)(radius * n[c]);
            if (m.normals)
                for (int c = 0; c < 3; c++)
                    m.normals[3 * v + c] = (float)n[c];
            if (m.uvs) {
                /* A pole vertex of column i serves only the triangle between
                 * columns i and i+1, so it takes the middle u: the texture
                 * at the pole is not sheared towards one side. The last pole
                 * vertex (i = slices) belongs to no triangle and keeps u = 1. */
                double u = (double)i / (double)slices;
                if (pole && i < (size_t)slices)
                    u = ((double)i + 0.5) / (double)slices;
                m.uvs[2 * v] = (float)u;
                m.uvs[2 * v + 1] = (float)((double)j / (double)stacks);
            }
        }
    }
    free(sin_theta);

    /* Counter-clockwise seen from outside: from (i, j) first towards +phi
     * (j+1), then towards +theta (i+1), since cross(dP/dphi, dP/dtheta)
     * points outward for this parametrisation. */
    uint32_t *out = m.indices;
    for (size_t j = 0; j < (size_t)stacks; j++) {
        for (size_t i = 0; i < (size_t)slices; i++) {
            uint32_t a = (uint32_t)(j * cols + i), b = (uint32_t)((j + 1) * cols + i);
            uint32_t c = a + 1, d = b + 1;
            if (j == 0) {
                /* a is the pole vertex of column i (c is at the same point) */
                *out++ = a;
                *out++ = b;
                *out++ = d;
            } else if (j == (size_t)stacks - 1) {
                /* b is the pole vertex of column i */
                *out++ = a;
                *out++ = b;
                *out++ = c;
            } else {
                *out++ = a;
                *out++ = b;
                *out++ = c;
                *out++ = c;
                *out++ = b;
                *out++ = d;
            }
        }
    }

    if (want_t) {
        if (build_tangents(&m, SCN_TANGENTS_PER_VERTEX, slices, stacks, err) != 0) {
            scn_mesh_free(&m);
            return scn_fail_prefix(err, "sphere");
        }
        drop_unasked(&m, attributes);
    }
    *mesh = m;
    return 0;
}

/* ------------------------------------------------------------- triangles */

static int representable(double x)
{
    return isfinite(x) && fabs(x) <= FLT_MAX;
}

int scn_mesh_triangles(struct scn_mesh *mesh, int count, const double (*positions)[3],
                       const double (*normals)[3], const double (*uvs)[2],
                       uint32_t attributes, struct scn_error *err)
{
    if (!mesh)
        return scn_fail(err, "triangles: no mesh to fill");
    if (count < 1 || (size_t)count > UINT32_MAX / 3)
        return scn_fail(err, "triangles: count %d out of range [1, %u]", count,
                        (unsigned)(UINT32_MAX / 3));
    if (!positions)
        return scn_fail(err, "triangles: no positions");
    struct wanted w;
    if (check_attributes("triangles", attributes, &w, err) != 0)
        return -1;
    int want_t = w.tangents, want_n = w.normals, want_uv = w.uvs;
    size_t vc = 3 * (size_t)count;

    for (size_t v = 0; v < vc; v++) {
        for (int c = 0; c < 3; c++)
            if (!representable(positions[v][c]))
                return scn_fail(err, "triangles: triangle %zu vertex %zu: position %g is not a "
                                "finite float", v / 3, v % 3, positions[v][c]);
        if (want_n && normals) {
            double n[3] = {normals[v][0], normals[v][1], normals[v][2]};
            if (scn_normalize3_in_place(n) != 0)
                return scn_fail(err, "triangles: triangle %zu vertex %zu: normal is zero or "
                                "not finite", v / 3, v % 3);
        }
        if (want_uv && uvs)
            for (int c = 0; c < 2; c++)
                if (!representable(uvs[v][c]))
                    return scn_fail(err, "triangles: triangle %zu vertex %zu: uv %g is not a "
                                    "finite float", v / 3, v % 3, uvs[v][c]);
    }

    struct scn_mesh m;
    if (alloc_mesh(&m, vc, vc, want_n, want_uv, 0, "triangles", err) != 0)
        return -1;
    /* The defaults when a scene gives no uvs (scene.h). */
    static const double default_uv[3][2] = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
    for (size_t v = 0; v < vc; v++) {
        for (int c = 0; c < 3; c++)
            m.positions[3 * v + c] = (float)positions[v][c];
        m.indices[v] = (uint32_t)v;
        if (m.uvs) {
            const double *uv = uvs ? uvs[v] : default_uv[v % 3];
            m.uvs[2 * v] = (float)uv[0];
            m.uvs[2 * v + 1] = (float)uv[1];
        }
        if (m.normals && normals) {
            double n[3] = {normals[v][0], normals[v][1], normals[v][2]};
            scn_normalize3_in_place(n); /* checked above */
            for (int c = 0; c < 3; c++)
                m.normals[3 * v + c] = (float)n[c];
        }
    }
    if (m.normals && !normals) {
        /* Face normals from the double positions; a zero-area triangle has
         * none and gets (0, 1, 0). */
        for (size_t t = 0; t < (size_t)count; t++) {
            struct tri_info ti;
            static const double uv0[2] = {0.0, 0.0};
            analyse_triangle(positions[3 * t], positions[3 * t + 1], positions[3 * t + 2], uv0,
                             uv0, uv0, &ti);
            double n[3] = {0.0, 1.0, 0.0};
            if (ti.has_area)
                memcpy(n, ti.normal, sizeof n);
            for (size_t k = 0; k < 3; k++)
                for (int c = 0; c < 3; c++)
                    m.normals[3 * (3 * t + k) + c] = (float)n[c];
        }
    }

    if (want_t) {
        /* Unshared vertices: per vertex and per face give the same frames. */
        if (build_tangents(&m, SCN_TANGENTS_PER_VERTEX, 0, 0, err) != 0) {
            scn_mesh_free(&m);
            return scn_fail_prefix(err, "triangles");
        }
        drop_unasked(&m, attributes);
    }
    *mesh = m;
    return 0;
}

/* ----------------------------------------------------------------- water */

void scn_water_height(const struct scn_wave *waves, int wave_count, double x, double z,
                      double t, double *height, double *dh_dx, double *dh_dz)
{
    double h = 0.0, gx = 0.0, gz = 0.0;
    for (int w = 0; waves && w < wave_count; w++) {
        const struct scn_wave *wv = &waves[w];
        /* A silent wave adds nothing, even where exp() would overflow
         * (0 * Inf is NaN). */
        if (wv->amplitude == 0.0)
            continue;
        double dx = x - wv->origin[0], dz = z - wv->origin[1];
        double r = hypot(dx, dz);
        double e = wv->amplitude * exp(-wv->falloff * r);
        double phase = wv->frequency * r + wv->time_rate * t;
        double s = sin(phase), c = cos(phase);
        h += e * s;
        /* dh/dr, then the chain rule with dr/dx = (x - ox) / r. At r = 0 the
         * surface has a cone tip (h depends on |r|) and no gradient; the
         * direction factor is taken as 0 there, the average of all the
         * one-sided limits. */
        double dh_dr = e * (-wv->falloff * s + wv->frequency * c);
        if (r > 0.0) {
            gx += dh_dr * (dx / r);
            gz += dh_dr * (dz / r);
        }
    }
    if (height)
        *height = h;
    if (dh_dx)
        *dh_dx = gx;
    if (dh_dz)
        *dh_dz = gz;
}

int scn_mesh_water(struct scn_mesh *mesh, int res_x, int res_z, uint32_t attributes,
                   struct scn_error *err)
{
    if (!mesh)
        return scn_fail(err, "water: no mesh to fill");
    if (res_x < 1 || res_x > SCN_MAX_WATER_RESOLUTION || res_z < 1 ||
        res_z > SCN_MAX_WATER_RESOLUTION)
        return scn_fail(err, "water: resolution %dx%d out of range [1, %d]", res_x, res_z,
                        SCN_MAX_WATER_RESOLUTION);
    struct wanted unused; /* water builds exactly what is asked (its own frames) */
    if (check_attributes("water", attributes, &unused, err) != 0)
        return -1;
    size_t cols = (size_t)res_x + 1, rows = (size_t)res_z + 1;
    struct scn_mesh m;
    if (alloc_mesh(&m, cols * rows, 6 * (size_t)res_x * (size_t)res_z,
                   (attributes & SCN_MESH_NORMALS) != 0, (attributes & SCN_MESH_UVS) != 0,
                   (attributes & SCN_MESH_TANGENTS) != 0, "water", err) != 0)
        return -1;

    for (size_t k = 0; k < rows; k++) {
        for (size_t i = 0; i < cols; i++) {
            size_t v = k * cols + i;
            /* u follows +x and v follows +z, both from 0 at -1 to 1 at +1. */
            double u = (double)i / (double)res_x, w = (double)k / (double)res_z;
            m.positions[3 * v] = (float)(2.0 * u - 1.0);
            m.positions[3 * v + 1] = 0.0f;
            m.positions[3 * v + 2] = (float)(2.0 * w - 1.0);
            if (m.uvs) {
                m.uvs[2 * v] = (float)u;
                m.uvs[2 * v + 1] = (float)w;
            }
        }
    }
    /* Counter-clockwise seen from +y: from (i, k) first towards +z, then
     * towards +x, since cross(+z, +x) = +y. */
    uint32_t *out = m.indices;
    for (size_t k = 0; k < (size_t)res_z; k++) {
        for (size_t i = 0; i < (size_t)res_x; i++) {
            uint32_t a = (uint32_t)(k * cols + i), b = (uint32_t)((k + 1) * cols + i);
            uint32_t c = a + 1, d = b + 1;
            *out++ = a;
            *out++ = b;
            *out++ = c;
            *out++ = c;
            *out++ = b;
            *out++ = d;
        }
    }
    /* The flat sheet: y = 0, normals +y, tangents +x. */
    scn_mesh_water_update(&m, res_x, res_z, NULL, 0, 0.0, SCN_WATER_NORMALS_ANALYTIC);
    *mesh = m;
    return 0;
}

/* A float height that is finite: non-finite sums (only from parameters the
 * scene loader should have refused) become 0, huge ones the largest float. */
static float clamp_height(double h)
{
    if (isnan(h))
        return 0.0f;
    if (h > FLT_MAX)
        return FLT_MAX;
    if (h < -FLT_MAX)
        return -FLT_MAX;
    return (float)h;
}

/* Normal and tangent of the graph y = h(x, z) with slopes hx, hz: the
 * normal is (-hx, 1, -hz), T = dP/dx = (1, hx, 0) (u follows x) and the
 * direction of increasing v is dP/dz = (0, hz, 1). Seen from +y, u right
 * and v towards +z is a mirrored map, so w comes out -1. */
static void water_frame(struct scn_mesh *m, size_t v, double hx, double hz)
{
    if (!isfinite(hx))
        hx = 0.0;
    if (!isfinite(hz))
        hz = 0.0;
    double n[3] = {-hx, 1.0, -hz};
    if (scn_normalize3_in_place(n) != 0) {
        n[0] = n[2] = 0.0;
        n[1] = 1.0;
    }
    if (m->normals)
        for (int c = 0; c < 3; c++)
            m->normals[3 * v + c] = (float)n[c];
    if (m->tangents) {
        double t[3] = {1.0, hx, 0.0}, vdir[3] = {0.0, hz, 1.0};
        store_frame(n, t, vdir, m->tangents + 4 * v);
    }
}

/* The time-independent part of every wave at every vertex. With
 * phase = frequency r + time_rate t, sin(phase) = sin(wr) cos(tt) + cos(wr)
 * sin(tt) and cos(phase) = cos(wr) cos(tt) - sin(wr) sin(tt): once these are
 * stored, a new time costs two sin/cos per wave for the whole grid instead
 * of an exp, a hypot and a sin/cos per wave per vertex (about 20 times less
 * work for the pool's 58,081 vertices). */


static struct scn_water_cache *water_cache_get(struct scn_mesh *mesh, int res_x, int res_z,
                                               const struct scn_wave *waves, int wave_count)
{
    struct scn_water_cache *c = mesh->water_cache;
    size_t cols = (size_t)res_x + 1, rows = (size_t)res_z + 1, n = cols * rows;
    if (wave_count > SCN_MAX_WAVES)
        return NULL;
    if (c && c->wave_count == wave_count && c->vertex_count == n &&
        memcmp(c->waves, waves, (size_t)wave_count * sizeof *waves) == 0)
        return c;
    water_cache_free(mesh);
    if (wave_count == 0 || n > SIZE_MAX / (5 * (size_t)wave_count * sizeof(double)))
        return NULL;
    c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    c->factors = malloc(n * 5 * (size_t)wave_count * sizeof(double));
    if (!c->factors) {
        free(c);
        return NULL; /* the caller falls back to the direct formula */
    }
    c->wave_count = wave_count;
    c->vertex_count = n;
    memcpy(c->waves, waves, (size_t)wave_count * sizeof *waves);
    double *f = c->factors;
    for (size_t k = 0; k < rows; k++) {
        double z = 2.0 * (double)k / (double)res_z - 1.0;
        for (size_t i = 0; i < cols; i++) {
            double x = 2.0 * (double)i / (double)res_x - 1.0;
            for (int w = 0; w < wave_count; w++, f += 5) {
                const struct scn_wave *wv = &waves[w];
                double dx = x - wv->origin[0], dz = z - wv->origin[1];
                double r = hypot(dx, dz);
                /* As scn_water_height: a silent wave is exactly 0 (no
                 * 0 * Inf), and the direction is 0 at the cone tip. */
                f[0] = wv->amplitude == 0.0 ? 0.0 : wv->amplitude * exp(-wv->falloff * r);
                f[1] = sin(wv->frequency * r);
                f[2] = cos(wv->frequency * r);
                f[3] = r > 0.0 ? dx / r : 0.0;
                f[4] = r > 0.0 ? dz / r : 0.0;
            }
        }
    }
    mesh->water_cache = c;
    return c;
}

void scn_mesh_water_update(struct scn_mesh *mesh, int res_x, int res_z,
                           const struct scn_wave *waves, int wave_count, double t,
                           enum scn_water_normals normals)
{
    /* No error channel: a mesh that does not match is left alone. */
    if (!mesh || !mesh->positions || res_x < 1 || res_x > SCN_MAX_WATER_RESOLUTION ||
        res_z < 1 || res_z > SCN_MAX_WATER_RESOLUTION)
        return;
    size_t cols = (size_t)res_x + 1, rows = (size_t)res_z + 1;
    if (mesh->vertex_count != cols * rows)
        return;
    if (!waves || wave_count < 0)
        wave_count = 0;
    int frames = mesh->normals || mesh->tangents;
    int analytic = normals != SCN_WATER_NORMALS_FINITE_DIFFERENCE;

    const struct scn_water_cache *cache =
        wave_count > 0 ? water_cache_get(mesh, res_x, res_z, waves, wave_count) : NULL;
    if (cache) {
        double st[SCN_MAX_WAVES], ct[SCN_MAX_WAVES];
        for (int w = 0; w < wave_count; w++) {
            st[w] = sin(waves[w].time_rate * t);
            ct[w] = cos(waves[w].time_rate * t);
        }
        const double *f = cache->factors;
        for (size_t v = 0; v < cols * rows; v++) {
            double h = 0.0, hx = 0.0, hz = 0.0;
            for (int w = 0; w < wave_count; w++, f += 5) {
                double s = f[1] * ct[w] + f[2] * st[w];   /* sin(wr + tt) */
                double c = f[2] * ct[w] - f[1] * st[w];   /* cos(wr + tt) */
                double dh_dr = f[0] * (-waves[w].falloff * s + waves[w].frequency * c);
                h += f[0] * s;
                hx += dh_dr * f[3];
                hz += dh_dr * f[4];
            }
            mesh->positions[3 * v + 1] = clamp_height(h);
            if (frames && analytic)
                water_frame(mesh, v, hx, hz);
        }
    }
    for (size_t k = 0; k < rows && !cache; k++) {
        double z = 2.0 * (double)k / (double)res_z - 1.0;
        for (size_t i = 0; i < cols; i++) {
            double x = 2.0 * (double)i / (double)res_x - 1.0;
            size_t v = k * cols + i;
            double h, hx, hz;
            scn_water_height(waves, wave_count, x, z, t, &h, &hx, &hz);
            mesh->positions[3 * v + 1] = clamp_height(h);
            if (frames && analytic)
                water_frame(mesh, v, hx, hz);
        }
    }
    if (!frames || analytic)
        return;

    /* Finite differences of the stored heights, what is drawn: central
     * inside, one-sided on the border; grid spacing 2/res. */
    const float *p = mesh->positions;
    double dx = 2.0 / (double)res_x, dz = 2.0 / (double)res_z;
    for (size_t k = 0; k < rows; k++) {
        size_t k0 = k > 0 ? k - 1 : k, k1 = k < (size_t)res_z ? k + 1 : k;
        for (size_t i = 0; i < cols; i++) {
            size_t i0 = i > 0 ? i - 1 : i, i1 = i < (size_t)res_x ? i + 1 : i;
            double hx = ((double)p[3 * (k * cols + i1) + 1] - (double)p[3 * (k * cols + i0) + 1]) /
                        ((double)(i1 - i0) * dx);
            double hz = ((double)p[3 * (k1 * cols + i) + 1] - (double)p[3 * (k0 * cols + i) + 1]) /
                        ((double)(k1 - k0) * dz);
            water_frame(mesh, k * cols + i, hx, hz);
        }
    }
}
