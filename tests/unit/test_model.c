/* test_model.c -- unit tests for the model path: angle-weighted normals
 * (core/geom/mesh_normals.c), the mirror-seam split (core/geom/mesh_seams.c), the
 * mesh object's model matrix (mat4.c), and scn_model_load (core/geom/model.c
 * through model_assimp.so, SCENE_MODULE_DIR else build/lib/scene/modules)
 * on small files written here. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mat4.h"
#include "mesh.h"
#include "model.h"
#include "scratch.h"

static char dir[256];

static int make_dir(void **state)
{
    (void)state;
    return scratch_make_dir(dir, sizeof dir, "test_model");
}

static int remove_dir(void **state)
{
    (void)state;
    return scratch_remove_tree(dir);
}

static const char *in_dir(const char *name)
{
    return scratch_join(dir, name);
}

/* A corner at the origin: the three unit squares in the planes x = 0,
 * y = 0 and z = 0 of the first octant, facing it. The x = 0 square is split by the diagonal through the
 * corner, the other two by the other diagonal, so the corner's triangles
 * have areas 1/2, 1/2 (x face), 1/2 (y), 1/2 (z) and angles 45, 45, 90,
 * 90 degrees: area weighting, or none, gives (2, 1, 1)/sqrt(6) (measured
 * by replacing the weight with 1: the test fails), angle weighting
 * exactly (1, 1, 1)/sqrt(3). */
static void test_angle_weighted_corner(void **state)
{
    (void)state;
    const float p[] = {
        0, 0, 0, /* 0: the corner */
        0, 1, 0, 0, 1, 1, 0, 0, 1, /* 1-3: the x = 0 square */
        1, 0, 0, 1, 0, 1,          /* 4-5: the y = 0 square (with 0, 3) */
        1, 1, 0,                   /* 6: the z = 0 square (with 0, 1, 4) */
    };
    /* Counter-clockwise seen from the first octant (normals +x, +y, +z);
     * the y and z squares split by the diagonal that misses the corner. */
    const uint32_t tris[] = {
        0, 1, 2, 0, 2, 3, /* x = 0 (normal +x), two 45-degree corners */
        0, 3, 4, 3, 5, 4, /* y = 0 (normal +y): 0 3 4 has the corner's 90 degrees */
        0, 4, 1, 4, 6, 1, /* z = 0 (normal +z): 0 4 1 has the corner's 90 degrees */
    };
    float n[7 * 3];
    scn_mesh_angle_weighted_normals(p, 7, tris, 18, n);
    double s = 1 / sqrt(3.0);
    assert_true(fabs(n[0] - s) < 1e-6 && fabs(n[1] - s) < 1e-6 && fabs(n[2] - s) < 1e-6);
    /* A vertex of the x face alone keeps that face's normal. */
    assert_true(fabs(n[3 * 2] - 1) < 1e-6 && fabs(n[3 * 2 + 1]) < 1e-6);
}

static void test_angle_weighted_degenerate(void **state)
{
    (void)state;
    /* A zero-area triangle adds nothing; a vertex of no triangle with area
     * (3, 4: used by the degenerate one only; 5: by none) gets +z. */
    const float p[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 2, 2, 2, 2, 2, 7, 7, 7};
    const uint32_t tris[] = {0, 1, 2, 3, 4, 3};
    float n[6 * 3];
    scn_mesh_angle_weighted_normals(p, 6, tris, 6, n);
    for (int v = 0; v < 6; v++) {
        assert_float_equal(n[3 * v], 0, 1e-7);
        assert_float_equal(n[3 * v + 1], 0, 1e-7);
        assert_float_equal(n[3 * v + 2], 1, 1e-7);
    }
}

/* The two quads of glTF's NormalTangentMirrorTest layout sharing their seam
 * vertices (1 and 2): u runs +x on the left, -x on the right. */
static void mirror_mesh(struct scn_mesh *m)
{
    static const float p[] = {-2, -1, 0, 0, -1, 0, 0, 1, 0, -2, 1, 0, 2, -1, 0, 2, 1, 0};
    static const float uv[] = {0, 0, 1, 0, 1, 1, 0, 1, 0, 0, 0, 1};
    static const uint32_t idx[] = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
    memset(m, 0, sizeof *m);
    m->vertex_count = 6;
    m->index_count = 12;
    m->positions = malloc(sizeof p);
    m->uvs = malloc(sizeof uv);
    m->normals = malloc(sizeof p);
    m->indices = malloc(sizeof idx);
    assert_non_null(m->positions && m->uvs && m->normals && m->indices);
    memcpy(m->positions, p, sizeof p);
    memcpy(m->uvs, uv, sizeof uv);
    memcpy(m->indices, idx, sizeof idx);
    for (int v = 0; v < 6; v++) {
        m->normals[3 * v] = m->normals[3 * v + 1] = 0;
        m->normals[3 * v + 2] = 1;
    }
}

static void test_seam_split(void **state)
{
    (void)state;
    struct scn_error err;
    struct scn_mesh m;
    mirror_mesh(&m);
    uint32_t split = 99;
    assert_int_equal(scn_mesh_split_mirror_seams(&m, 1000, &split, &err), 0);
    assert_int_equal(split, 2);
    assert_int_equal(m.vertex_count, 8);
    assert_int_equal(scn_mesh_compute_tangents(&m, SCN_TANGENTS_PER_VERTEX, &err), 0);
    /* Every vertex: B = w cross(N, T) along +y (increasing v), T along
     * increasing u: +x on the left quad's vertices, -x on the right's. */
    for (uint32_t k = 0; k < m.index_count; k++) {
        uint32_t v = m.indices[k];
        const float *t = &m.tangents[4 * v];
        double want_tx = k < 6 ? 1 : -1;
        assert_float_equal(t[0], want_tx, 1e-6);
        /* cross(+z, T) = (0, T.x, 0) */
        assert_float_equal(t[3] * t[0], 1, 1e-6);
    }
    scn_mesh_free(&m);
    /* Without the split the seam's T cancels: the guard's fallback there. */
    mirror_mesh(&m);
    assert_int_equal(scn_mesh_compute_tangents(&m, SCN_TANGENTS_PER_VERTEX, &err), 0);
    assert_true(fabs(m.tangents[4 * 1] - 1) > 0.5 || fabs(m.tangents[4 * 1 + 3] - 1) > 0.5 ||
                fabs(m.tangents[4 * 1 + 1]) > 0.5);
    scn_mesh_free(&m);
    /* A limit on the vertices is kept. */
    mirror_mesh(&m);
    assert_int_equal(scn_mesh_split_mirror_seams(&m, 7, &split, &err), -1);
    assert_non_null(strstr(err.message, "more than 7 vertices"));
    scn_mesh_free(&m);
}

static void test_rotation_order(void **state)
{
    (void)state;
    const double t[3] = {1, 2, 3}, s[3] = {2, 2, 2}, y[3] = {0, 1, 0};
    double m[16], out[3];
    /* x first (y -> z), then y (z -> x): +y ends on +x, scaled and moved. */
    const double r[3] = {90, 90, 0};
    scn_mat4_translate_rotate_scale(t, r, s, m);
    scn_mat4_apply(m, y, 1, out);
    assert_float_equal(out[0], 1 + 2, 1e-12);
    assert_float_equal(out[1], 2, 1e-12);
    assert_float_equal(out[2], 3, 1e-12);
    /* About z alone: +x to +y (counter-clockwise seen from +z). */
    const double rz[3] = {0, 0, 90}, x[3] = {1, 0, 0}, o[3] = {0, 0, 0}, one[3] = {1, 1, 1};
    scn_mat4_translate_rotate_scale(o, rz, one, m);
    scn_mat4_apply(m, x, 0, out);
    assert_float_equal(out[0], 0, 1e-12);
    assert_float_equal(out[1], 1, 1e-12);
}

/* Two triangles sharing an edge, without normals; uvs given. */
static const char *const square_obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                      "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";

static void test_load_obj(void **state)
{
    (void)state;
    scratch_write_text(in_dir("square.obj"), square_obj);
    struct scn_error err;
    struct scn_mesh m;
    struct scn_model_report r;
    /* Positions only: nothing else is kept. */
    assert_int_equal(scn_model_load(in_dir("square.obj"), NULL, 0, SCN_TANGENTS_PER_VERTEX, &m,
                                    &r, &err), 0);
    assert_int_equal(m.vertex_count, 4);
    assert_int_equal(m.index_count, 6);
    assert_null(m.normals);
    assert_null(m.uvs);
    assert_null(m.tangents);
    assert_int_equal(r.normals, SCN_MODEL_NOT_NEEDED);
    scn_mesh_free(&m);
    /* Tangents: normals computed (+z), uvs supplied, T = +x, w = +1. */
    assert_int_equal(scn_model_load(in_dir("square.obj"), NULL, SCN_MESH_TANGENTS,
                                    SCN_TANGENTS_PER_VERTEX, &m, &r, &err), 0);
    /* No vn and no smoothing group: flat, per face (the OBJ format). */
    assert_int_equal(r.normals, SCN_MODEL_FLAT);
    assert_int_equal(r.uvs, SCN_MODEL_SUPPLIED);
    assert_int_equal(r.tangents, SCN_MODEL_COMPUTED);
    for (uint32_t v = 0; v < m.vertex_count; v++) {
        assert_float_equal(m.normals[3 * v + 2], 1, 1e-6);
        assert_float_equal(m.tangents[4 * v], 1, 1e-6);
        assert_float_equal(m.tangents[4 * v + 3], 1, 0);
    }
    scn_mesh_free(&m);
    /* In a smoothing group: ours, angle-weighted over the joined vertices. */
    char smooth[256];
    snprintf(smooth, sizeof smooth, "s 1\n%s", square_obj);
    scratch_write_text(in_dir("smooth.obj"), smooth);
    assert_int_equal(scn_model_load(in_dir("smooth.obj"), NULL, SCN_MESH_NORMALS,
                                    SCN_TANGENTS_PER_VERTEX, &m, &r, &err), 0);
    assert_int_equal(r.normals, SCN_MODEL_COMPUTED);
    assert_int_equal(m.vertex_count, 4);
    scn_mesh_free(&m);
    /* uvs only if there: none in the file, (0, 0) and said so. */
    scratch_write_text(in_dir("nouv.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    assert_int_equal(scn_model_load(in_dir("nouv.obj"), NULL,
                                    SCN_MESH_NORMALS | SCN_MODEL_UVS_IF_ANY,
                                    SCN_TANGENTS_PER_VERTEX, &m, &r, &err), 0);
    assert_int_equal(r.uvs, SCN_MODEL_ZERO);
    assert_non_null(m.uvs);
    for (uint32_t v = 0; v < 2 * m.vertex_count; v++)
        assert_float_equal(m.uvs[v], 0, 0);
    scn_mesh_free(&m);
    assert_int_equal(scn_model_load(in_dir("nouv.obj"), NULL, SCN_MESH_UVS,
                                    SCN_TANGENTS_PER_VERTEX, &m, &r, &err), -1);
    assert_non_null(strstr(err.message, "mesh 'defaultobject' has no texture coordinates"));
}

static void test_load_errors(void **state)
{
    (void)state;
    struct scn_error err;
    struct scn_mesh m = {.vertex_count = 5};
    scratch_write_text(in_dir("square.obj"), square_obj);
    assert_int_equal(scn_model_load(in_dir("square.obj"), "nope", 0, SCN_TANGENTS_PER_VERTEX, &m,
                                    NULL, &err), -1);
    assert_non_null(strstr(err.message, "no node or mesh named 'nope'"));
    assert_non_null(strstr(err.message, in_dir("square.obj")));
    assert_int_equal(m.vertex_count, 5);
    scratch_write_text(in_dir("empty.obj"), "");
    assert_int_equal(scn_model_load(in_dir("empty.obj"), NULL, 0, SCN_TANGENTS_PER_VERTEX, &m,
                                    NULL, &err), -1);
    assert_non_null(strstr(err.message, "cannot read the model"));
    /* PLY headers are checked before Assimp reads them (model_ply.c). */
    scratch_write_text(in_dir("empty.ply"), "");
    assert_int_equal(scn_model_load(in_dir("empty.ply"), NULL, 0, SCN_TANGENTS_PER_VERTEX, &m,
                                    NULL, &err), -1);
    assert_non_null(strstr(err.message, "a PLY header without 'end_header'"));
    scratch_write_text(in_dir("bad.ply"), "ply\nformat ascii 1.0\nproperty float x\nend_header\n");
    assert_int_equal(scn_model_load(in_dir("bad.ply"), NULL, 0, SCN_TANGENTS_PER_VERTEX, &m,
                                    NULL, &err), -1);
    assert_non_null(strstr(err.message, "bad.ply:3: a property before any element"));
    scratch_write_text(in_dir("good.ply"), "ply\r\nformat binary_little_endian 1.0\r\n"
                       "comment crlf\r\nelement vertex 0\r\nproperty float x\r\n"
                       "element face 0\r\nproperty list uchar int vertex_indices\r\n"
                       "end_header\r\n");
    struct scn_error ply_err;
    assert_int_equal(scn_model_check_ply_header(in_dir("good.ply"), &ply_err), 0);
    assert_int_equal(scn_model_load(in_dir("square.fbx"), NULL, 0, SCN_TANGENTS_PER_VERTEX, &m,
                                    NULL, &err), -1);
    /* Not there: the regular-file check speaks first. */
    assert_non_null(strstr(err.message, "cannot read"));
    scratch_write_text(in_dir("square.fbx"), square_obj);
    assert_int_equal(scn_model_load(in_dir("square.fbx"), NULL, 0, SCN_TANGENTS_PER_VERTEX, &m,
                                    NULL, &err), -1);
    assert_non_null(strstr(err.message, "unsupported model format"));
    assert_int_equal(m.vertex_count, 5);
}

int main(void)
{
    setenv("SCENE_MODULE_DIR", "build/lib/scene/modules", 0);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_angle_weighted_corner),
        cmocka_unit_test(test_angle_weighted_degenerate),
        cmocka_unit_test(test_seam_split),
        cmocka_unit_test(test_rotation_order),
        cmocka_unit_test(test_load_obj),
        cmocka_unit_test(test_load_errors),
    };
    return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
