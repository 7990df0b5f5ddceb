/* test_mesh.c -- unit tests for core/geom/mesh.c: sphere tessellation, triangle
 * lists, tangent frames (docs/spec.md §3.1's matrix form and its v flip, handedness,
 * degenerate and extreme inputs) and the water height field. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mesh.h"

#define PI 3.14159265358979323846

/* ---------------------------------------------------------------- helpers */

static double dot3d(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3d(const double a[3], const double b[3], double o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

static double len3d(const double a[3])
{
    return sqrt(dot3d(a, a));
}

static void getf3(const float *f, double o[3])
{
    o[0] = f[0];
    o[1] = f[1];
    o[2] = f[2];
}

static void assert_near(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.17g, want %.17g (tol %g)\n", what, got, want, tol);
        fail();
    }
}

/* A tangent frame must be finite, unit, perpendicular to the (unit) normal,
 * with w exactly +1 or -1. */
static void assert_frame(const float *t4, const float *n3)
{
    double t[3], n[3];
    getf3(t4, t);
    getf3(n3, n);
    for (int c = 0; c < 4; c++)
        assert_true(isfinite(t4[c]));
    assert_near(len3d(t), 1.0, 1e-6, "|T|");
    assert_near(len3d(n), 1.0, 1e-6, "|N|");
    assert_near(dot3d(t, n), 0.0, 1e-6, "T.N");
    assert_true(t4[3] == 1.0f || t4[3] == -1.0f);
}

/* The bitangent the shader builds: w * cross(N, T). */
static void shader_bitangent(const float *t4, const float *n3, double b[3])
{
    double t[3], n[3];
    getf3(t4, t);
    getf3(n3, n);
    cross3d(n, t, b);
    for (int c = 0; c < 3; c++)
        b[c] *= t4[3];
}

static double angle_between(const double a[3], const double b[3])
{
    double c[3];
    cross3d(a, b, c);
    return atan2(len3d(c), dot3d(a, b));
}

/* ----------------------------------------------------------------- sphere */

static void check_sphere(int slices, int stacks, double r, int check_winding)
{
    struct scn_mesh m;
    struct scn_error err = {{0}};
    assert_int_equal(scn_mesh_sphere(&m, slices, stacks, r, SCN_MESH_NORMALS | SCN_MESH_UVS, &err),
                     0);
    size_t cols = (size_t)slices + 1;
    assert_int_equal(m.vertex_count, cols * ((size_t)stacks + 1));
    assert_int_equal(m.index_count, 3 * (size_t)slices * (2 * (size_t)stacks - 2));
    assert_non_null(m.positions);
    assert_non_null(m.normals);
    assert_non_null(m.uvs);
    assert_null(m.tangents);

    for (size_t j = 0; j <= (size_t)stacks; j++) {
        double phi = PI * (double)j / stacks;
        for (size_t i = 0; i < cols; i++) {
            size_t v = j * cols + i;
            double theta = 2.0 * PI * (double)i / slices;
            double n[3], p[3];
            getf3(m.normals + 3 * v, n);
            getf3(m.positions + 3 * v, p);
            /* unit normals and v = r n, to float precision */
            assert_near(len3d(n), 1.0, 2e-7, "|n|");
            assert_near(len3d(p), r, 2e-7 * r, "|v|");
            for (int c = 0; c < 3; c++)
                assert_near(p[c], r * n[c], 1.2e-7 * r, "v = r n");
            /* docs/spec.md §3.1 */
            double want[3] = {sin(phi) * cos(theta), -cos(phi), sin(phi) * sin(theta)};
            for (int c = 0; c < 3; c++)
                assert_near(n[c], want[c], 3e-7, "n(theta, phi)");
            float u = m.uvs[2 * v], w = m.uvs[2 * v + 1];
            assert_true(u >= 0.0f && u <= 1.0f && w >= 0.0f && w <= 1.0f);
            assert_near(w, (double)j / stacks, 1e-7, "v = phi/pi");
            if (j > 0 && j < (size_t)stacks)
                assert_near(u, (double)i / slices, 1e-7, "u = theta/2pi");
        }
        /* seam: columns 0 and slices at the same point, u = 0 and u = 1 */
        size_t a = j * cols, b = a + (size_t)slices;
        for (int c = 0; c < 3; c++) {
            assert_true(m.positions[3 * a + c] == m.positions[3 * b + c]);
            assert_true(m.normals[3 * a + c] == m.normals[3 * b + c]);
        }
        if (j > 0 && j < (size_t)stacks) {
            assert_true(m.uvs[2 * a] == 0.0f);
            assert_true(m.uvs[2 * b] == 1.0f);
        }
    }
    /* poles exactly at (0, -r, 0) (phi = 0, v = 0) and (0, r, 0) */
    for (size_t i = 0; i < cols; i++) {
        const float *s = m.positions + 3 * i;
        const float *nn = m.positions + 3 * ((size_t)stacks * cols + i);
        assert_true(s[0] == 0.0f && s[1] == (float)-r && s[2] == 0.0f);
        assert_true(nn[0] == 0.0f && nn[1] == (float)r && nn[2] == 0.0f);
        assert_true(m.normals[3 * i + 1] == -1.0f);
        /* pole vertex of column i sits mid-column in u */
        if (i < (size_t)slices)
            assert_near(m.uvs[2 * i], (i + 0.5) / slices, 1e-7, "pole u");
    }

    for (uint32_t k = 0; k < m.index_count; k++)
        assert_true(m.indices[k] < m.vertex_count);
    if (check_winding) {
        /* counter-clockwise from outside: the face normal by cross product
         * has the sign of the vertex normals, and no triangle is degenerate */
        for (uint32_t k = 0; k < m.index_count; k += 3) {
            double p[3][3], nsum[3] = {0, 0, 0};
            for (int c = 0; c < 3; c++) {
                getf3(m.positions + 3 * (size_t)m.indices[k + c], p[c]);
                for (int d = 0; d < 3; d++)
                    nsum[d] += m.normals[3 * (size_t)m.indices[k + c] + d];
            }
            double e1[3], e2[3], f[3];
            for (int d = 0; d < 3; d++) {
                e1[d] = (p[1][d] - p[0][d]) / r;
                e2[d] = (p[2][d] - p[0][d]) / r;
            }
            cross3d(e1, e2, f);
            assert_true(len3d(f) > 0.0);
            assert_true(dot3d(f, nsum) > 0.0);
        }
    }
    scn_mesh_free(&m);
}

static void test_sphere_default(void **state)
{
    check_sphere(64, 32, 1.0, 1);
    check_sphere(8, 4, 3.0, 1);
}

static void test_sphere_radii(void **state)
{
    check_sphere(64, 32, 1e-4, 1);
    check_sphere(64, 32, 1e6, 1);
}

static void test_sphere_extreme_tessellation(void **state)
{
    check_sphere(3, 2, 1.0, 1);
    check_sphere(4096, 2, 1.0, 1);
    check_sphere(3, 4096, 1.0, 1);
    check_sphere(4096, 64, 2.0, 0);
}

static void test_sphere_bad_arguments(void **state)
{
    struct scn_mesh m;
    memset(&m, 0xab, sizeof m);
    struct scn_mesh before = m;
    struct scn_error err;
    struct {
        int slices, stacks;
        double r;
        uint32_t attr;
    } bad[] = {
        {2, 32, 1, 0},       {4097, 32, 1, 0},     {64, 1, 1, 0},         {64, 4097, 1, 0},
        {64, 32, 0, 0},      {64, 32, -1, 0},      {64, 32, NAN, 0},      {64, 32, INFINITY, 0},
        {64, 32, 1e31, 0},   {64, 32, 1e-31, 0},   {64, 32, 1, 1u << 5},  {-5, -5, 1, 0},
    };
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        err.message[0] = '\0';
        assert_int_equal(scn_mesh_sphere(&m, bad[k].slices, bad[k].stacks, bad[k].r, bad[k].attr,
                                         &err),
                         -1);
        assert_true(strlen(err.message) > 0);
        assert_null(strchr(err.message, '\n'));
        assert_memory_equal(&m, &before, sizeof m);
    }
    assert_int_equal(scn_mesh_sphere(NULL, 64, 32, 1, 0, &err), -1);
    assert_int_equal(scn_mesh_sphere(&m, 64, 32, 1, 0, NULL), 0); /* err is optional */
    scn_mesh_free(&m);
}

static void test_sphere_only_asked_attributes(void **state)
{
    struct scn_mesh m;
    struct scn_error err;
    assert_int_equal(scn_mesh_sphere(&m, 16, 8, 1, 0, &err), 0);
    assert_non_null(m.positions);
    assert_null(m.normals);
    assert_null(m.uvs);
    assert_null(m.tangents);
    scn_mesh_free(&m);
    assert_int_equal(scn_mesh_sphere(&m, 16, 8, 1, SCN_MESH_TANGENTS, &err), 0);
    assert_null(m.normals);
    assert_null(m.uvs);
    assert_non_null(m.tangents);
    scn_mesh_free(&m);
    assert_null(m.positions);
    assert_int_equal(m.vertex_count, 0);
    assert_int_equal(m.index_count, 0);
    scn_mesh_free(&m); /* twice is harmless */
    scn_mesh_free(NULL);
}

/* Per-vertex tangents from uv deltas against the analytic dP/dtheta,
 * normalised (-sin theta, 0, cos theta). Stated bound: 0.05 degrees at every
 * non-pole vertex of a 64x32 sphere (seam included: its two copies are
 * welded), 1 degree for 16x8. */
static void check_sphere_tangents(int slices, int stacks, double r, double max_degrees)
{
    struct scn_mesh m;
    struct scn_error err;
    assert_int_equal(scn_mesh_sphere(&m, slices, stacks, r,
                                     SCN_MESH_NORMALS | SCN_MESH_UVS | SCN_MESH_TANGENTS, &err),
                     0);
    size_t cols = (size_t)slices + 1;
    double worst = 0.0;
    for (size_t j = 0; j <= (size_t)stacks; j++) {
        double phi = PI * (double)j / stacks;
        for (size_t i = 0; i < cols; i++) {
            size_t v = j * cols + i;
            const float *t4 = m.tangents + 4 * v;
            assert_frame(t4, m.normals + 3 * v);
            if (j == 0 || j == (size_t)stacks)
                continue;
            double theta = 2.0 * PI * (double)i / slices;
            double want[3] = {-sin(theta), 0.0, cos(theta)}, t[3];
            getf3(t4, t);
            double a = angle_between(t, want) * 180.0 / PI;
            if (a > worst)
                worst = a;
            /* w * cross(N, T) along +dP/dv = +dP/dphi; the lat/long map is
             * mirrored seen from outside, so w = -1 */
            double b[3], dv[3] = {cos(phi) * cos(theta), sin(phi), cos(phi) * sin(theta)};
            shader_bitangent(t4, m.normals + 3 * v, b);
            assert_true(dot3d(b, dv) > 0.99);
            assert_true(t4[3] == -1.0f);
        }
    }
    /* the pole vertices that triangles use: tangent along dP/dtheta at the
     * column's middle longitude */
    for (size_t i = 0; i < (size_t)slices; i++) {
        double theta = 2.0 * PI * (i + 0.5) / slices;
        double want[3] = {-sin(theta), 0.0, cos(theta)}, t[3];
        getf3(m.tangents + 4 * i, t);
        assert_true(angle_between(t, want) * 180.0 / PI < max_degrees);
        getf3(m.tangents + 4 * ((size_t)stacks * cols + i), t);
        assert_true(angle_between(t, want) * 180.0 / PI < max_degrees);
    }
    if (worst >= max_degrees)
        print_error("worst tangent error %g degrees\n", worst);
    assert_true(worst < max_degrees);
    scn_mesh_free(&m);
}

static void test_sphere_tangents(void **state)
{
    check_sphere_tangents(64, 32, 1.0, 0.05);
    check_sphere_tangents(64, 32, 1e-4, 0.05);
    check_sphere_tangents(64, 32, 1e6, 0.05);
    check_sphere_tangents(16, 8, 1.0, 1.0);
    check_sphere_tangents(3, 2, 1.0, 1.0);
}

/* ------------------------------------------------------- tangent formula */

/* docs/spec.md §3.1: T = (1,1,1)/sqrt3, B = (-1,1,1)/sqrt3 and
 * v = c_u T + (-c_v) B (the worked point p = 0.3 T + (-0.5) B is c12).
 * scn_triangle_tangent must recover T and B exactly. */
static void test_spec_worked_example(void **state)
{
    double s = 1.0 / sqrt(3.0);
    double T[3] = {s, s, s}, B[3] = {-s, s, s};
    double c1[2] = {0.125, 0.25};
    double d12[2] = {0.3, 0.5}, d13[2] = {-0.2, 0.7};
    double c2[2] = {c1[0] + d12[0], c1[1] + d12[1]}, c3[2] = {c1[0] + d13[0], c1[1] + d13[1]};
    double p1[3] = {1.0, -2.0, 0.5}, p2[3], p3[3];
    for (int k = 0; k < 3; k++) {
        p2[k] = p1[k] + d12[0] * T[k] + (-d12[1]) * B[k];
        p3[k] = p1[k] + d13[0] * T[k] + (-d13[1]) * B[k];
    }
    double t[3], b[3];
    assert_int_equal(scn_triangle_tangent(p1, p2, p3, c1, c2, c3, t, b), 0);
    for (int k = 0; k < 3; k++) {
        assert_near(t[k], T[k], 1e-12, "T");
        assert_near(b[k], B[k], 1e-12, "B");
    }
}

/* Right triangle with edges (2,0,0) along u and (0,3,0) along v: the
 * unnormalised spec T = dP/du = (2,0,0) and B = -dP/dv = (0,-3,0). */
static void test_known_triangle(void **state)
{
    double p1[3] = {5, 5, 5}, p2[3] = {7, 5, 5}, p3[3] = {5, 8, 5};
    double c1[2] = {0, 0}, c2[2] = {1, 0}, c3[2] = {0, 1};
    double t[3], b[3];
    assert_int_equal(scn_triangle_tangent(p1, p2, p3, c1, c2, c3, t, b), 0);
    double wt[3] = {2, 0, 0}, wb[3] = {0, -3, 0};
    for (int k = 0; k < 3; k++) {
        assert_near(t[k], wt[k], 1e-14, "T");
        assert_near(b[k], wb[k], 1e-14, "B");
    }
    /* mirrored u flips T */
    double m2[2] = {-1, 0};
    assert_int_equal(scn_triangle_tangent(p1, p2, p3, c1, m2, c3, t, b), 0);
    assert_near(t[0], -2, 1e-14, "mirrored T");
    assert_near(b[1], -3, 1e-14, "mirrored B");
}

static void test_degenerate_uv_formula(void **state)
{
    double p1[3] = {0, 0, 0}, p2[3] = {1, 0, 0}, p3[3] = {0, 1, 0};
    double same[2] = {0.5, 0.5}, a[2] = {0, 0}, b2[2] = {1, 1}, c2[2] = {2, 2};
    double t[3] = {42, 42, 42}, b[3] = {43, 43, 43};
    /* repeated uvs */
    assert_int_equal(scn_triangle_tangent(p1, p2, p3, same, same, same, t, b), -1);
    assert_int_equal(scn_triangle_tangent(p1, p2, p3, a, a, b2, t, b), -1);
    /* colinear uvs */
    assert_int_equal(scn_triangle_tangent(p1, p2, p3, a, b2, c2, t, b), -1);
    double d1[2] = {0.1, 0.3}, d2[2] = {0.2, 0.6}, d3[2] = {0.4, 1.2};
    assert_int_equal(scn_triangle_tangent(p1, p2, p3, d1, d2, d3, t, b), -1);
    /* non-finite uvs */
    double nan2[2] = {NAN, 0};
    assert_int_equal(scn_triangle_tangent(p1, p2, p3, a, nan2, c2, t, b), -1);
    /* outputs untouched on failure */
    for (int k = 0; k < 3; k++) {
        assert_true(t[k] == 42.0);
        assert_true(b[k] == 43.0);
    }
    /* a result too large for a double is refused, not Inf */
    double h2[3] = {1e300, 0, 0}, h3[3] = {0, 1e300, 0};
    double u1[2] = {0, 0}, u2[2] = {1e-300, 0}, u3[2] = {0, 1e-300};
    assert_int_equal(scn_triangle_tangent(p1, h2, h3, u1, u2, u3, t, b), -1);
    assert_true(t[0] == 42.0);
    assert_int_equal(scn_triangle_tangent(NULL, p2, p3, a, b2, c2, t, b), -1);
}

/* ------------------------------------------------- tangents on meshes */

/* A quad in the xy plane (normal +z) with uv = (sx * x, y), as two
 * unindexed triangles. */
static void quad_triangles(double scale, double sx, double pos[6][3], double nrm[6][3],
                           double uv[6][2])
{
    static const double corner[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
    for (int v = 0; v < 6; v++) {
        pos[v][0] = scale * corner[v][0];
        pos[v][1] = scale * corner[v][1];
        pos[v][2] = 0.0;
        nrm[v][0] = nrm[v][1] = 0.0;
        nrm[v][2] = 1.0;
        uv[v][0] = sx * corner[v][0];
        uv[v][1] = corner[v][1];
    }
}

static void check_quad_frames(const struct scn_mesh *m, double tx, float w)
{
    for (uint32_t v = 0; v < m->vertex_count; v++) {
        const float *t4 = m->tangents + 4 * v;
        assert_frame(t4, m->normals + 3 * v);
        assert_near(t4[0], tx, 1e-6, "T.x");
        assert_true(t4[3] == w);
        double b[3];
        shader_bitangent(t4, m->normals + 3 * v, b);
        /* w * cross(N, T) points along +v = +y in both cases */
        assert_near(b[1], 1.0, 1e-6, "bitangent.y");
    }
}

static void test_quad_convention(void **state)
{
    double pos[6][3], nrm[6][3], uv[6][2];
    struct scn_mesh m;
    struct scn_error err;
    uint32_t all = SCN_MESH_NORMALS | SCN_MESH_UVS | SCN_MESH_TANGENTS;

    quad_triangles(1.0, 1.0, pos, nrm, uv);
    assert_int_equal(scn_mesh_triangles(&m, 2, (const double(*)[3])pos,
                                        (const double(*)[3])nrm, (const double(*)[2])uv, all,
                                        &err),
                     0);
    check_quad_frames(&m, 1.0, 1.0f);
    scn_mesh_free(&m);

    /* mirrored uvs, u = -x: T = -x and w = -1 */
    quad_triangles(1.0, -1.0, pos, nrm, uv);
    assert_int_equal(scn_mesh_triangles(&m, 2, (const double(*)[3])pos,
                                        (const double(*)[3])nrm, (const double(*)[2])uv, all,
                                        &err),
                     0);
    check_quad_frames(&m, -1.0, -1.0f);
    scn_mesh_free(&m);

    /* face normals computed when none are given: +z for this winding */
    quad_triangles(1.0, 1.0, pos, nrm, uv);
    assert_int_equal(scn_mesh_triangles(&m, 2, (const double(*)[3])pos, NULL,
                                        (const double(*)[2])uv, all, &err),
                     0);
    for (uint32_t v = 0; v < m.vertex_count; v++)
        assert_true(m.normals[3 * v + 2] == 1.0f);
    check_quad_frames(&m, 1.0, 1.0f);
    scn_mesh_free(&m);
}

/* A hand-built indexed quad with shared vertices. */
static float q_pos[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
static float q_nrm[4][3] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
static float q_uv[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
static uint32_t q_idx[6] = {0, 1, 2, 2, 1, 3};

static struct scn_mesh shared_quad(float pos[4][3], float nrm[4][3], float uv[4][2])
{
    memcpy(pos, q_pos, sizeof q_pos);
    memcpy(nrm, q_nrm, sizeof q_nrm);
    memcpy(uv, q_uv, sizeof q_uv);
    struct scn_mesh m = {.vertex_count = 4,
                         .index_count = 6,
                         .positions = &pos[0][0],
                         .normals = &nrm[0][0],
                         .uvs = &uv[0][0],
                         .tangents = NULL,
                         .indices = q_idx};
    return m;
}

static void test_shared_vertices_both_modes(void **state)
{
    float pos[4][3], nrm[4][3], uv[4][2], tan[4][4];
    struct scn_error err;
    for (int mode = 0; mode < 2; mode++) {
        struct scn_mesh m = shared_quad(pos, nrm, uv);
        m.tangents = &tan[0][0];
        assert_int_equal(scn_mesh_compute_tangents(&m, (enum scn_tangents)mode, &err), 0);
        check_quad_frames(&m, 1.0, 1.0f);
    }
    /* tangents allocated when the mesh has none */
    struct scn_mesh m = shared_quad(pos, nrm, uv);
    assert_int_equal(scn_mesh_compute_tangents(&m, SCN_TANGENTS_PER_VERTEX, &err), 0);
    assert_non_null(m.tangents);
    check_quad_frames(&m, 1.0, 1.0f);
    free(m.tangents);
}

/* Per face with shared vertices: the later triangle's frame wins. The second
 * triangle's uvs are rotated a quarter turn, so its T is +y, not +x. */
static void test_per_face_later_wins(void **state)
{
    float pos[4][3], nrm[4][3], uv[4][2], tan[4][4];
    struct scn_error err;
    struct scn_mesh m = shared_quad(pos, nrm, uv);
    m.tangents = &tan[0][0];
    /* triangle 2 1 3: positions (0,1) (1,0) (1,1); uvs chosen so u = y, v = -x
     * on it, while triangle 0 1 2 has u = x, v = y from vertices 0 1 2 --
     * vertices 1 and 2 are shared, so give vertex 3 the value that makes
     * the second triangle's uv map differ */
    uv[3][0] = 2.0f;
    uv[3][1] = 2.0f;
    assert_int_equal(scn_mesh_compute_tangents(&m, SCN_TANGENTS_PER_FACE, &err), 0);
    double p[3][3] = {{0, 1, 0}, {1, 0, 0}, {1, 1, 0}};
    double c[3][2] = {{0, 1}, {1, 0}, {2, 2}};
    double t2[3], b2[3];
    assert_int_equal(scn_triangle_tangent(p[0], p[1], p[2], c[0], c[1], c[2], t2, b2), 0);
    double l = len3d(t2);
    for (int v = 1; v <= 3; v++) {
        assert_frame(tan[v], nrm[v]);
        for (int k = 0; k < 3; k++)
            assert_near(tan[v][k], t2[k] / l, 1e-6, "later triangle's T");
    }
    /* vertex 0 only in the first triangle: T = +x */
    assert_near(tan[0][0], 1.0, 1e-6, "first triangle's T");
    /* and the two triangles' tangents really differ */
    assert_true(fabs(t2[0] / l - 1.0) > 0.1);
}

/* Frames of every vertex finite and orthonormal, whatever the input. */
static void assert_all_frames(const struct scn_mesh *m)
{
    for (uint32_t v = 0; v < m->vertex_count; v++)
        assert_frame(m->tangents + 4 * v, m->normals + 3 * v);
}

static void test_degenerate_uvs_on_mesh(void **state)
{
    float pos[4][3], nrm[4][3], uv[4][2], tan[4][4];
    struct scn_error err;
    /* all uvs equal, then colinear */
    for (int kind = 0; kind < 2; kind++) {
        for (int mode = 0; mode < 2; mode++) {
            struct scn_mesh m = shared_quad(pos, nrm, uv);
            m.tangents = &tan[0][0];
            for (int v = 0; v < 4; v++) {
                uv[v][0] = kind == 0 ? 0.5f : (float)v * 0.25f;
                uv[v][1] = kind == 0 ? 0.5f : (float)v * 0.5f;
            }
            assert_int_equal(scn_mesh_compute_tangents(&m, (enum scn_tangents)mode, &err), 0);
            assert_all_frames(&m);
            for (int v = 0; v < 4; v++)
                assert_true(tan[v][3] == 1.0f); /* the fallback's w */
        }
    }
}

static void test_zero_area_triangles(void **state)
{
    struct scn_mesh m;
    struct scn_error err;
    uint32_t all = SCN_MESH_NORMALS | SCN_MESH_UVS | SCN_MESH_TANGENTS;
    /* colinear, then all at one point; no normals given */
    double pos[6][3] = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {3, 3, 3}, {3, 3, 3}};
    double uv[6][2] = {{0, 0}, {1, 0}, {0, 1}, {0, 0}, {1, 0}, {0, 1}};
    assert_int_equal(scn_mesh_triangles(&m, 2, (const double(*)[3])pos, NULL,
                                        (const double(*)[2])uv, all, &err),
                     0);
    for (uint32_t v = 0; v < 6; v++) {
        /* no face normal exists: the documented (0, 1, 0) */
        assert_true(m.normals[3 * v] == 0.0f && m.normals[3 * v + 1] == 1.0f &&
                    m.normals[3 * v + 2] == 0.0f);
    }
    assert_all_frames(&m);
    scn_mesh_free(&m);

    /* A (numerically) zero-area triangle sharing vertices with good ones
     * changes nothing: 0 3 4 lie on y = x up to one float step at 1e5 (twice
     * its area is 4e-13 of its longest edge squared), so its cross product
     * is not exactly zero but its plane and tangent are rounding noise. */
    float p4[5][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1e5f, 1e5f + 0.0078125f, 0}};
    float n4[5][3] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    float u4[5][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {5, -3}};
    uint32_t i4[9] = {0, 1, 2, 2, 1, 3, 0, 3, 4};
    float t4[5][4];
    struct scn_mesh q = {.vertex_count = 5, .index_count = 9, .positions = &p4[0][0],
                         .normals = &n4[0][0], .uvs = &u4[0][0], .tangents = &t4[0][0],
                         .indices = i4};
    assert_int_equal(scn_mesh_compute_tangents(&q, SCN_TANGENTS_PER_VERTEX, &err), 0);
    for (int v = 0; v < 4; v++) {
        assert_near(t4[v][0], 1.0, 1e-6, "T unaffected by the zero-area triangle");
        assert_true(t4[v][3] == 1.0f);
    }
    assert_frame(t4[4], n4[4]); /* only degenerate triangles: fallback */
}

static void test_sliver_triangles(void **state)
{
    struct scn_mesh m;
    struct scn_error err;
    uint32_t all = SCN_MESH_NORMALS | SCN_MESH_UVS | SCN_MESH_TANGENTS;
    /* a flat cap (all angles near 0 or pi) and a needle, uv = (x, y) */
    double pos[6][3] = {{0, 0, 0}, {1, 0, 0}, {0.5, 1e-5, 0}, {0, 0, 0}, {1, 0.5, 0}, {1, 0.50002, 0}};
    double uv[6][2];
    for (int v = 0; v < 6; v++) {
        uv[v][0] = pos[v][0];
        uv[v][1] = pos[v][1];
    }
    assert_int_equal(scn_mesh_triangles(&m, 2, (const double(*)[3])pos, NULL,
                                        (const double(*)[2])uv, all, &err),
                     0);
    for (uint32_t v = 0; v < 6; v++) {
        assert_true(m.normals[3 * v + 2] == 1.0f);
        assert_frame(m.tangents + 4 * v, m.normals + 3 * v);
        assert_near(m.tangents[4 * v], 1.0, 1e-5, "sliver T = +x");
        assert_true(m.tangents[4 * v + 3] == 1.0f);
    }
    scn_mesh_free(&m);
}

/* The same quad at scale 1e20, 1e30 and 1e-20 gives the same frames. */
static void test_huge_and_tiny_coordinates(void **state)
{
    double scales[] = {1e20, 1e30, 1e-20, 1e-30, 1e6};
    uint32_t all = SCN_MESH_NORMALS | SCN_MESH_UVS | SCN_MESH_TANGENTS;
    for (size_t k = 0; k < sizeof scales / sizeof scales[0]; k++) {
        double pos[6][3], nrm[6][3], uv[6][2];
        struct scn_mesh m;
        struct scn_error err;
        quad_triangles(scales[k], 1.0, pos, nrm, uv);
        assert_int_equal(scn_mesh_triangles(&m, 2, (const double(*)[3])pos, NULL,
                                            (const double(*)[2])uv, all, &err),
                         0);
        check_quad_frames(&m, 1.0, 1.0f);
        scn_mesh_free(&m);
        /* and the formula directly: T = scale * x, B = -scale * y */
        double t[3], b[3];
        assert_int_equal(scn_triangle_tangent(pos[0], pos[1], pos[2], uv[0], uv[1], uv[2], t, b),
                         0);
        assert_near(t[0] / scales[k], 1.0, 1e-12, "T");
        assert_near(b[1] / scales[k], -1.0, 1e-12, "B");
    }
    /* huge uvs and tiny uvs too */
    double pos[6][3], nrm[6][3], uv[6][2];
    quad_triangles(1.0, 1e30, pos, nrm, uv);
    for (int v = 0; v < 6; v++)
        uv[v][1] *= 1e-30;
    struct scn_mesh m;
    struct scn_error err;
    assert_int_equal(scn_mesh_triangles(&m, 2, (const double(*)[3])pos, NULL,
                                        (const double(*)[2])uv, all, &err),
                     0);
    check_quad_frames(&m, 1.0, 1.0f);
    scn_mesh_free(&m);
}

static void test_denormal_inputs(void **state)
{
    struct scn_error err;
    /* float denormals: a quad 1e-40 across with denormal normals and uvs */
    float pos[4][3], nrm[4][3], uv[4][2], tan[4][4];
    struct scn_mesh m = shared_quad(pos, nrm, uv);
    m.tangents = &tan[0][0];
    for (int v = 0; v < 4; v++) {
        for (int c = 0; c < 3; c++) {
            pos[v][c] *= 1e-40f;
            nrm[v][c] *= 1e-40f;
        }
        uv[v][0] *= 1e-40f;
        uv[v][1] *= 1e-40f;
    }
    assert_true(pos[1][0] > 0.0f && pos[1][0] < FLT_MIN);
    assert_int_equal(scn_mesh_compute_tangents(&m, SCN_TANGENTS_PER_VERTEX, &err), 0);
    for (int v = 0; v < 4; v++) {
        for (int c = 0; c < 4; c++)
            assert_true(isfinite(tan[v][c]));
        double t[3];
        getf3(tan[v], t);
        assert_near(len3d(t), 1.0, 1e-6, "|T|");
        assert_near(tan[v][0], 1.0, 1e-3, "T = +x from denormal data");
    }

    /* double denormal normals given to scn_mesh_triangles become unit */
    double dpos[6][3], dnrm[6][3], duv[6][2];
    quad_triangles(1.0, 1.0, dpos, dnrm, duv);
    for (int v = 0; v < 6; v++)
        dnrm[v][2] = 4e-320;
    struct scn_mesh t;
    assert_int_equal(scn_mesh_triangles(&t, 2, (const double(*)[3])dpos,
                                        (const double(*)[3])dnrm, (const double(*)[2])duv,
                                        SCN_MESH_NORMALS | SCN_MESH_UVS | SCN_MESH_TANGENTS, &err),
                     0);
    for (uint32_t v = 0; v < 6; v++)
        assert_true(t.normals[3 * v + 2] == 1.0f);
    check_quad_frames(&t, 1.0, 1.0f);
    scn_mesh_free(&t);

    /* the formula on denormal doubles: finite, or refused */
    double p1[3] = {0, 0, 0}, p2[3] = {1e-310, 0, 0}, p3[3] = {0, 1e-310, 0};
    double c1[2] = {0, 0}, c2[2] = {1e-310, 0}, c3[2] = {0, 1e-310};
    double tt[3] = {0, 0, 0}, bb[3] = {0, 0, 0};
    if (scn_triangle_tangent(p1, p2, p3, c1, c2, c3, tt, bb) == 0)
        for (int k = 0; k < 3; k++)
            assert_true(isfinite(tt[k]) && isfinite(bb[k]));
}

/* Zero and non-finite vertex normals and positions: never NaN. */
static void test_bad_normals_and_nan(void **state)
{
    float pos[4][3], nrm[4][3], uv[4][2], tan[4][4];
    struct scn_error err;
    struct scn_mesh m = shared_quad(pos, nrm, uv);
    m.tangents = &tan[0][0];
    memset(nrm, 0, sizeof nrm);
    nrm[3][0] = NAN;
    assert_int_equal(scn_mesh_compute_tangents(&m, SCN_TANGENTS_PER_VERTEX, &err), 0);
    for (int v = 0; v < 4; v++) {
        /* replaced by the triangles' normal, +z */
        assert_near(nrm[v][2], 1.0, 1e-6, "repaired normal");
        assert_frame(tan[v], nrm[v]);
        assert_near(tan[v][0], 1.0, 1e-6, "T");
    }

    /* NaN and infinite positions and uvs */
    m = shared_quad(pos, nrm, uv);
    m.tangents = &tan[0][0];
    pos[1][0] = NAN;
    pos[2][1] = INFINITY;
    uv[3][0] = NAN;
    for (int mode = 0; mode < 2; mode++) {
        assert_int_equal(scn_mesh_compute_tangents(&m, (enum scn_tangents)mode, &err), 0);
        assert_all_frames(&m);
    }

    /* the tangent along the normal: fallback, not noise */
    float p3[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    float n3[3][3] = {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}}; /* normals along T */
    float u3[3][2] = {{0, 0}, {1, 0}, {0, 1}};
    float t3[3][4];
    uint32_t i3[3] = {0, 1, 2};
    struct scn_mesh s = {.vertex_count = 3, .index_count = 3, .positions = &p3[0][0],
                         .normals = &n3[0][0], .uvs = &u3[0][0], .tangents = &t3[0][0],
                         .indices = i3};
    assert_int_equal(scn_mesh_compute_tangents(&s, SCN_TANGENTS_PER_VERTEX, &err), 0);
    for (int v = 0; v < 3; v++) {
        assert_frame(t3[v], n3[v]);
        assert_true(t3[v][3] == 1.0f);
    }
}

static void test_compute_tangents_errors(void **state)
{
    float pos[4][3], nrm[4][3], uv[4][2];
    struct scn_error err;
    err.message[0] = '\0';
    assert_int_equal(scn_mesh_compute_tangents(NULL, SCN_TANGENTS_PER_VERTEX, &err), -1);
    assert_true(strlen(err.message) > 0);

    struct scn_mesh m = shared_quad(pos, nrm, uv);
    m.normals = NULL;
    assert_int_equal(scn_mesh_compute_tangents(&m, SCN_TANGENTS_PER_VERTEX, &err), -1);
    assert_null(m.tangents);

    m = shared_quad(pos, nrm, uv);
    m.uvs = NULL;
    assert_int_equal(scn_mesh_compute_tangents(&m, SCN_TANGENTS_PER_VERTEX, &err), -1);

    uint32_t bad_idx[3] = {0, 1, 4};
    m = shared_quad(pos, nrm, uv);
    m.indices = bad_idx;
    m.index_count = 3;
    err.message[0] = '\0';
    assert_int_equal(scn_mesh_compute_tangents(&m, SCN_TANGENTS_PER_VERTEX, &err), -1);
    assert_non_null(strstr(err.message, "index"));
    assert_null(m.tangents); /* nothing allocated or kept on failure */

    m = shared_quad(pos, nrm, uv);
    m.index_count = 5;
    assert_int_equal(scn_mesh_compute_tangents(&m, SCN_TANGENTS_PER_VERTEX, &err), -1);

    m = shared_quad(pos, nrm, uv);
    assert_int_equal(scn_mesh_compute_tangents(&m, (enum scn_tangents)7, &err), -1);
}

/* -------------------------------------------------------------- triangles */

static void test_triangles_basic(void **state)
{
    double pos[6][3] = {{0, 0, 0}, {2, 0, 0}, {0, 0, -2}, {1, 1, 1}, {1, 2, 1}, {1, 1, 3}};
    double nrm[6][3] = {{0, 3, 0}, {0, 3, 0}, {0, 3, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
    struct scn_mesh m;
    struct scn_error err;
    /* no uvs given: (0,0) (1,0) (0,1) per triangle */
    assert_int_equal(scn_mesh_triangles(&m, 2, (const double(*)[3])pos, (const double(*)[3])nrm,
                                        NULL, SCN_MESH_NORMALS | SCN_MESH_UVS, &err),
                     0);
    assert_int_equal(m.vertex_count, 6);
    assert_int_equal(m.index_count, 6);
    assert_null(m.tangents);
    for (uint32_t v = 0; v < 6; v++) {
        assert_int_equal(m.indices[v], v);
        for (int c = 0; c < 3; c++)
            assert_true(m.positions[3 * v + c] == (float)pos[v][c]);
        /* given normals are stored unit */
        double n[3];
        getf3(m.normals + 3 * v, n);
        assert_near(len3d(n), 1.0, 1e-7, "|n|");
        assert_near(n[v < 3 ? 1 : 0], 1.0, 1e-7, "given normal");
    }
    float want_uv[3][2] = {{0, 0}, {1, 0}, {0, 1}};
    for (uint32_t v = 0; v < 6; v++) {
        assert_true(m.uvs[2 * v] == want_uv[v % 3][0]);
        assert_true(m.uvs[2 * v + 1] == want_uv[v % 3][1]);
    }
    scn_mesh_free(&m);

    /* face normals: counter-clockwise (0,0,0) (2,0,0) (0,0,-2) faces +y,
     * (1,1,1) (1,2,1) (1,1,3) faces +x */
    assert_int_equal(scn_mesh_triangles(&m, 2, (const double(*)[3])pos, NULL, NULL,
                                        SCN_MESH_NORMALS, &err),
                     0);
    assert_null(m.uvs);
    for (uint32_t v = 0; v < 3; v++)
        assert_true(m.normals[3 * v + 1] == 1.0f);
    for (uint32_t v = 3; v < 6; v++)
        assert_true(m.normals[3 * v] == 1.0f);
    scn_mesh_free(&m);
}

static void test_triangles_bad_input(void **state)
{
    double pos[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    double zero_n[3][3] = {{0, 0, 0}, {0, 0, 1}, {0, 0, 1}};
    double uv[3][2] = {{0, 0}, {1, 0}, {NAN, 1}};
    struct scn_mesh m;
    memset(&m, 0x5a, sizeof m);
    struct scn_mesh before = m;
    struct scn_error err;
    const double(*P)[3] = (const double(*)[3])pos;
    assert_int_equal(scn_mesh_triangles(&m, 0, P, NULL, NULL, 0, &err), -1);
    assert_int_equal(scn_mesh_triangles(&m, -1, P, NULL, NULL, 0, &err), -1);
    assert_int_equal(scn_mesh_triangles(&m, 1, NULL, NULL, NULL, 0, &err), -1);
    assert_int_equal(scn_mesh_triangles(&m, 1, P, NULL, NULL, 1u << 7, &err), -1);
    err.message[0] = '\0';
    assert_int_equal(scn_mesh_triangles(&m, 1, P, (const double(*)[3])zero_n, NULL,
                                        SCN_MESH_NORMALS, &err),
                     -1);
    assert_non_null(strstr(err.message, "normal"));
    assert_int_equal(scn_mesh_triangles(&m, 1, P, NULL, (const double(*)[2])uv, SCN_MESH_UVS,
                                        &err),
                     -1);
    pos[1][0] = 1e39; /* not a float */
    assert_int_equal(scn_mesh_triangles(&m, 1, P, NULL, NULL, 0, &err), -1);
    pos[1][0] = NAN;
    assert_int_equal(scn_mesh_triangles(&m, 1, P, NULL, NULL, 0, &err), -1);
    assert_memory_equal(&m, &before, sizeof m);
    assert_int_equal(scn_mesh_triangles(NULL, 1, P, NULL, NULL, 0, &err), -1);
}

/* ------------------------------------------------------------------ water */

static const struct scn_wave test_waves[2] = {
    {.origin = {0.42, 0.56}, .falloff = 2, .amplitude = 0.3, .time_rate = -18.85,
     .frequency = 50.27},
    {.origin = {-0.3, -0.7}, .falloff = 0.5, .amplitude = 0.1, .time_rate = 3, .frequency = 7},
};

static void test_water_height_gradient(void **state)
{
    const double pts[][2] = {{0, 0}, {0.9, -0.8}, {-1, 1}, {0.43, 0.56}, {0.1, 0.3}, {-0.5, 0.25}};
    const double times[] = {0.0, 0.37, 12.5};
    for (size_t k = 0; k < sizeof pts / sizeof pts[0]; k++) {
        for (size_t q = 0; q < sizeof times / sizeof times[0]; q++) {
            double x = pts[k][0], z = pts[k][1], t = times[q];
            double h, gx, gz, hp, hm;
            scn_water_height(test_waves, 2, x, z, t, &h, &gx, &gz);
            /* the height by the formula */
            double want = 0.0;
            for (int w = 0; w < 2; w++) {
                const struct scn_wave *wv = &test_waves[w];
                double r = hypot(x - wv->origin[0], z - wv->origin[1]);
                want += wv->amplitude * exp(-wv->falloff * r) *
                        sin(wv->frequency * r + wv->time_rate * t);
            }
            assert_near(h, want, 1e-14, "height");
            /* the gradient against central differences, relative */
            double step = 1e-6;
            scn_water_height(test_waves, 2, x + step, z, t, &hp, NULL, NULL);
            scn_water_height(test_waves, 2, x - step, z, t, &hm, NULL, NULL);
            double fx = (hp - hm) / (2 * step);
            scn_water_height(test_waves, 2, x, z + step, t, &hp, NULL, NULL);
            scn_water_height(test_waves, 2, x, z - step, t, &hm, NULL, NULL);
            double fz = (hp - hm) / (2 * step);
            double scale = fmax(1.0, hypot(gx, gz));
            assert_near(gx, fx, 1e-6 * scale, "dh/dx");
            assert_near(gz, fz, 1e-6 * scale, "dh/dz");
        }
    }
    /* at the origin of the only wave: the cone tip, gradient 0 by choice */
    double h, gx = 1, gz = 1;
    scn_water_height(test_waves, 1, 0.42, 0.56, 0.5, &h, &gx, &gz);
    assert_true(gx == 0.0 && gz == 0.0);
    assert_near(h, 0.3 * sin(-18.85 * 0.5), 1e-15, "height at origin");
    /* no waves, NULL outputs */
    scn_water_height(NULL, 3, 0.1, 0.2, 0.0, &h, &gx, &gz);
    assert_true(h == 0.0 && gx == 0.0 && gz == 0.0);
    scn_water_height(test_waves, 2, 0.1, 0.2, 0.0, NULL, NULL, NULL);
}

static void test_water_extreme_waves(void **state)
{
    struct scn_wave w[3] = {
        {.origin = {0, 0}, .falloff = 0, .amplitude = 1, .time_rate = 1e6, .frequency = 1e6},
        {.origin = {0.5, 0.5}, .falloff = -1e6, .amplitude = 0, .time_rate = 1, .frequency = 1},
        {.origin = {0, 0}, .falloff = 1e6, .amplitude = 1e3, .time_rate = 1, .frequency = 1},
    };
    for (int i = 0; i <= 20; i++) {
        double x = -1 + 0.1 * i, h, gx, gz;
        scn_water_height(w, 3, x, 0.3 * x, 1e3, &h, &gx, &gz);
        assert_true(isfinite(h) && isfinite(gx) && isfinite(gz));
        assert_true(fabs(h) <= 1.0 + 1e3);
    }
    /* the mesh with huge frequency: unit normals, finite frames */
    struct scn_mesh m;
    struct scn_error err;
    assert_int_equal(scn_mesh_water(&m, 16, 16, SCN_MESH_NORMALS | SCN_MESH_TANGENTS, &err), 0);
    for (int mode = 0; mode < 2; mode++) {
        scn_mesh_water_update(&m, 16, 16, w, 3, 2.5, (enum scn_water_normals)mode);
        for (uint32_t v = 0; v < m.vertex_count; v++) {
            assert_true(isfinite(m.positions[3 * v + 1]));
            assert_frame(m.tangents + 4 * v, m.normals + 3 * v);
        }
    }
    scn_mesh_free(&m);
}

static void test_water_mesh(void **state)
{
    struct scn_mesh m;
    struct scn_error err;
    int rx = 12, rz = 7;
    assert_int_equal(scn_mesh_water(&m, rx, rz, SCN_MESH_NORMALS | SCN_MESH_UVS | SCN_MESH_TANGENTS,
                                    &err),
                     0);
    size_t cols = (size_t)rx + 1;
    assert_int_equal(m.vertex_count, cols * (rz + 1));
    assert_int_equal(m.index_count, 6 * rx * rz);
    /* flat before any update */
    for (size_t k = 0; k <= (size_t)rz; k++) {
        for (size_t i = 0; i < cols; i++) {
            size_t v = k * cols + i;
            double x = -1.0 + 2.0 * i / rx, z = -1.0 + 2.0 * k / rz;
            assert_near(m.positions[3 * v], x, 1e-7, "x");
            assert_true(m.positions[3 * v + 1] == 0.0f);
            assert_near(m.positions[3 * v + 2], z, 1e-7, "z");
            assert_near(m.uvs[2 * v], (x + 1) / 2, 1e-7, "u");
            assert_near(m.uvs[2 * v + 1], (z + 1) / 2, 1e-7, "v");
            assert_true(m.normals[3 * v + 1] == 1.0f);
        }
    }
    assert_true(m.positions[0] == -1.0f && m.positions[3 * (m.vertex_count - 1)] == 1.0f);
    /* counter-clockwise seen from +y */
    for (uint32_t k = 0; k < m.index_count; k += 3) {
        double p[3][3], e1[3], e2[3], f[3];
        for (int c = 0; c < 3; c++) {
            assert_true(m.indices[k + c] < m.vertex_count);
            getf3(m.positions + 3 * (size_t)m.indices[k + c], p[c]);
        }
        for (int d = 0; d < 3; d++) {
            e1[d] = p[1][d] - p[0][d];
            e2[d] = p[2][d] - p[0][d];
        }
        cross3d(e1, e2, f);
        assert_true(f[1] > 0.0);
    }

    for (int mode = 0; mode < 2; mode++) {
        scn_mesh_water_update(&m, rx, rz, test_waves, 2, 0.8, (enum scn_water_normals)mode);
        for (size_t v = 0; v < m.vertex_count; v++) {
            double x = -1.0 + 2.0 * (double)(v % cols) / rx;
            double z = -1.0 + 2.0 * (double)(v / cols) / rz, h, gx, gz;
            scn_water_height(test_waves, 2, x, z, 0.8, &h, &gx, &gz);
            assert_near(m.positions[3 * v + 1], h, 1e-6, "y = h");
            assert_frame(m.tangents + 4 * v, m.normals + 3 * v);
            if (mode == SCN_WATER_NORMALS_ANALYTIC) {
                double n[3] = {-gx, 1, -gz}, l = len3d(n);
                for (int c = 0; c < 3; c++)
                    assert_near(m.normals[3 * v + c], n[c] / l, 1e-6, "analytic normal");
            }
            /* T goes along +x (u), w * cross(N, T) along +z (v): w = -1 */
            double b[3];
            shader_bitangent(m.tangents + 4 * v, m.normals + 3 * v, b);
            assert_true(m.tangents[4 * v] > 0.0f);
            assert_true(b[2] > 0.0);
            assert_true(m.tangents[4 * v + 3] == -1.0f);
        }
    }

    /* zero amplitude: a flat plane with normal (0, 1, 0), in both modes */
    struct scn_wave calm = test_waves[0];
    calm.amplitude = 0.0;
    for (int mode = 0; mode < 2; mode++) {
        scn_mesh_water_update(&m, rx, rz, &calm, 1, 3.0, (enum scn_water_normals)mode);
        for (size_t v = 0; v < m.vertex_count; v++) {
            assert_true(m.positions[3 * v + 1] == 0.0f);
            assert_true(m.normals[3 * v] == 0.0f && m.normals[3 * v + 1] == 1.0f &&
                        m.normals[3 * v + 2] == 0.0f);
            assert_true(m.tangents[4 * v] == 1.0f);
        }
    }

    /* a mismatched resolution leaves the mesh alone */
    scn_mesh_water_update(&m, rx, rz, test_waves, 2, 0.8, SCN_WATER_NORMALS_ANALYTIC);
    float y = m.positions[3 * 20 + 1];
    scn_mesh_water_update(&m, rx + 1, rz, &calm, 1, 0.0, SCN_WATER_NORMALS_ANALYTIC);
    assert_true(m.positions[3 * 20 + 1] == y);
    scn_mesh_water_update(NULL, rx, rz, &calm, 1, 0.0, SCN_WATER_NORMALS_ANALYTIC);
    scn_mesh_free(&m);
}

/* Finite-difference normals approach the analytic ones on a fine grid, and
 * are unit in both modes. */
static void test_water_fd_normals(void **state)
{
    struct scn_wave smooth = {.origin = {0.2, -0.1}, .falloff = 1, .amplitude = 0.2,
                              .time_rate = 1, .frequency = 4};
    struct scn_mesh a, f;
    struct scn_error err;
    int res = 200;
    assert_int_equal(scn_mesh_water(&a, res, res, SCN_MESH_NORMALS, &err), 0);
    assert_int_equal(scn_mesh_water(&f, res, res, SCN_MESH_NORMALS, &err), 0);
    scn_mesh_water_update(&a, res, res, &smooth, 1, 0.3, SCN_WATER_NORMALS_ANALYTIC);
    scn_mesh_water_update(&f, res, res, &smooth, 1, 0.3, SCN_WATER_NORMALS_FINITE_DIFFERENCE);
    double worst = 0.0;
    size_t cols = (size_t)res + 1;
    for (size_t k = 0; k < cols; k++) {
        for (size_t i = 0; i < cols; i++) {
            size_t v = k * cols + i;
            double na[3], nf[3];
            getf3(a.normals + 3 * v, na);
            getf3(f.normals + 3 * v, nf);
            assert_near(len3d(na), 1.0, 1e-6, "|n| analytic");
            assert_near(len3d(nf), 1.0, 1e-6, "|n| finite difference");
            /* Interior vertices away from the cone tip: there the central
             * difference error h_xxx dx^2 / 6 grows like A w / r^2 (0.3
             * degrees at r = 0.05); beyond r = 0.2 it is about 0.02 degrees. */
            double x = -1.0 + 2.0 * i / res, z = -1.0 + 2.0 * k / res;
            if (i > 0 && k > 0 && i < (size_t)res && k < (size_t)res &&
                hypot(x - 0.2, z + 0.1) > 0.2) {
                double ang = angle_between(na, nf) * 180.0 / PI;
                if (ang > worst)
                    worst = ang;
            }
        }
    }
    if (worst >= 0.05)
        print_error("worst finite-difference normal error %g degrees\n", worst);
    assert_true(worst < 0.05);
    assert_true(worst > 0.0); /* they are different methods */
    /* the border's one-sided differences: first order, error about
     * A w^2 dx / 2 = 0.9 degrees */
    double border = 0.0;
    for (size_t k = 0; k < cols; k++) {
        size_t vs[2] = {k * cols, k * cols + (size_t)res};
        for (int e = 0; e < 2; e++) {
            double na[3], nf[3];
            getf3(a.normals + 3 * vs[e], na);
            getf3(f.normals + 3 * vs[e], nf);
            double ang = angle_between(na, nf) * 180.0 / PI;
            if (ang > border)
                border = ang;
        }
    }
    assert_true(border < 1.5);
    scn_mesh_free(&a);
    scn_mesh_free(&f);
}

/* The update reuses per-vertex factors across times (mesh.c's water cache):
 * every frame must equal scn_water_height evaluated directly, also after
 * the waves change (the cache is rebuilt, not reused). */
static void test_water_cache_matches_direct(void **state)
{
    (void)state;
    struct scn_wave waves[2] = {
        {{0.42, 0.56}, 2.0, 0.3, -6.0 * M_PI, 16.0 * M_PI},
        {{-0.58, -0.30}, 2.0, 0.3, -8.0 * M_PI, 20.0 * M_PI},
    };
    struct scn_mesh m;
    struct scn_error err;
    const int res = 40;
    assert_int_equal(scn_mesh_water(&m, res, res, SCN_MESH_NORMALS, &err), 0);
    const double times[4] = {0.0, 0.25, 7.3, 0.25};
    for (int pass = 0; pass < 4; pass++) {
        if (pass == 3)
            waves[1].amplitude = 0.1; /* new waves, same mesh */
        scn_mesh_water_update(&m, res, res, waves, 2, times[pass], SCN_WATER_NORMALS_ANALYTIC);
        double worst_h = 0, worst_n = 0;
        for (int k = 0; k <= res; k++)
            for (int i = 0; i <= res; i++) {
                size_t v = (size_t)k * (res + 1) + (size_t)i;
                double x = 2.0 * i / res - 1.0, z = 2.0 * k / res - 1.0, h, hx, hz;
                scn_water_height(waves, 2, x, z, times[pass], &h, &hx, &hz);
                worst_h = fmax(worst_h, fabs(m.positions[3 * v + 1] - h));
                double n[3] = {-hx, 1.0, -hz}, len = sqrt(n[0] * n[0] + 1.0 + n[2] * n[2]);
                for (int c = 0; c < 3; c++)
                    worst_n = fmax(worst_n, fabs(m.normals[3 * v + c] - n[c] / len));
            }
        assert_true(worst_h < 1e-6); /* float storage of heights up to 0.6 */
        assert_true(worst_n < 1e-6);
    }
    scn_mesh_free(&m);
    assert_null(m.water_cache);
}

static void test_water_bad_arguments(void **state)
{
    struct scn_mesh m;
    memset(&m, 0x11, sizeof m);
    struct scn_mesh before = m;
    struct scn_error err;
    assert_int_equal(scn_mesh_water(&m, 0, 10, 0, &err), -1);
    assert_int_equal(scn_mesh_water(&m, 10, 0, 0, &err), -1);
    assert_int_equal(scn_mesh_water(&m, 4097, 10, 0, &err), -1);
    assert_int_equal(scn_mesh_water(&m, 10, -3, 0, &err), -1);
    assert_int_equal(scn_mesh_water(&m, 10, 10, 1u << 9, &err), -1);
    assert_memory_equal(&m, &before, sizeof m);
    assert_int_equal(scn_mesh_water(NULL, 10, 10, 0, &err), -1);
    /* the smallest grid, and attributes left out */
    assert_int_equal(scn_mesh_water(&m, 1, 1, 0, &err), 0);
    assert_int_equal(m.vertex_count, 4);
    assert_int_equal(m.index_count, 6);
    assert_null(m.normals);
    assert_null(m.uvs);
    assert_null(m.tangents);
    scn_mesh_water_update(&m, 1, 1, test_waves, 2, 1.0, SCN_WATER_NORMALS_FINITE_DIFFERENCE);
    scn_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sphere_default),
        cmocka_unit_test(test_sphere_radii),
        cmocka_unit_test(test_sphere_extreme_tessellation),
        cmocka_unit_test(test_sphere_bad_arguments),
        cmocka_unit_test(test_sphere_only_asked_attributes),
        cmocka_unit_test(test_sphere_tangents),
        cmocka_unit_test(test_spec_worked_example),
        cmocka_unit_test(test_known_triangle),
        cmocka_unit_test(test_degenerate_uv_formula),
        cmocka_unit_test(test_quad_convention),
        cmocka_unit_test(test_shared_vertices_both_modes),
        cmocka_unit_test(test_per_face_later_wins),
        cmocka_unit_test(test_degenerate_uvs_on_mesh),
        cmocka_unit_test(test_zero_area_triangles),
        cmocka_unit_test(test_sliver_triangles),
        cmocka_unit_test(test_huge_and_tiny_coordinates),
        cmocka_unit_test(test_denormal_inputs),
        cmocka_unit_test(test_bad_normals_and_nan),
        cmocka_unit_test(test_compute_tangents_errors),
        cmocka_unit_test(test_triangles_basic),
        cmocka_unit_test(test_triangles_bad_input),
        cmocka_unit_test(test_water_height_gradient),
        cmocka_unit_test(test_water_extreme_waves),
        cmocka_unit_test(test_water_mesh),
        cmocka_unit_test(test_water_fd_normals),
        cmocka_unit_test(test_water_cache_matches_direct),
        cmocka_unit_test(test_water_bad_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
