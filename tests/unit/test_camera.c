/* test_camera.c -- the matrix maths (core/geom/mat4.h) and the camera built on it
 * (core/geom/camera.h): products, inverses, normal matrices, look-at and
 * orientation cameras, gluPerspective's projection and the orbit. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "camera.h"
#include "mat4.h"

static void assert_near(double actual, double expected, double tol)
{
    if (!(fabs(actual - expected) <= tol))
        fail_msg("got %.17g, expected %.17g (tolerance %g)", actual, expected, tol);
}

static void assert_vec3_near(const double a[3], double x, double y, double z, double tol)
{
    assert_near(a[0], x, tol);
    assert_near(a[1], y, tol);
    assert_near(a[2], z, tol);
}

/* A matrix with no symmetry, so a transposed index shows. */
static const double skew[16] = {2, 1, 0, 0, 0.5, 3, 0.25, 0, -1, 0, 4, 0, 5, -2, 7, 1};

static void test_multiply_and_identity(void **state)
{
    double id[16], r[16];
    scn_mat4_identity(id);
    scn_mat4_multiply(skew, id, r);
    assert_memory_equal(r, skew, sizeof r);
    scn_mat4_multiply(id, skew, r);
    assert_memory_equal(r, skew, sizeof r);
    /* Column-major: translate(t) * scale(s) applied to p is s*p + t. */
    const double t[3] = {1, 2, 3}, s[3] = {2, 3, 4}, p[3] = {1, 1, 1};
    double m[16], q[3];
    scn_mat4_translate_scale(t, s, m);
    scn_mat4_apply(m, p, 1.0, q);
    assert_vec3_near(q, 3, 5, 7, 0);
    /* A direction ignores the translation. */
    scn_mat4_apply(m, p, 0.0, q);
    assert_vec3_near(q, 2, 3, 4, 0);
    /* out may alias an input. */
    memcpy(r, skew, sizeof r);
    scn_mat4_multiply(r, m, r);
    double expect[16];
    scn_mat4_multiply(skew, m, expect);
    assert_memory_equal(r, expect, sizeof r);
}

static void test_invert(void **state)
{
    double inv[16], prod[16];
    assert_int_equal(scn_mat4_invert(skew, inv), 0);
    scn_mat4_multiply(skew, inv, prod);
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            assert_near(prod[c * 4 + r], r == c ? 1.0 : 0.0, 1e-14);
    /* A singular matrix is refused and the output left alone. */
    double singular[16] = {0};
    singular[0] = 1;
    for (int i = 0; i < 16; i++)
        inv[i] = 42;
    assert_int_equal(scn_mat4_invert(singular, inv), -1);
    for (int i = 0; i < 16; i++)
        assert_near(inv[i], 42, 0);
}

static void test_normal_matrix(void **state)
{
    /* For a non-uniform scale the normal matrix is the inverse scale: a
     * normal of a surface stretched along x tilts away from x. */
    const double t[3] = {4, 5, 6}, s[3] = {2, 4, 0.5};
    double m[16], n[9];
    scn_mat4_translate_scale(t, s, m);
    scn_mat3_normal(m, n);
    const double expect[9] = {0.5, 0, 0, 0, 0.25, 0, 0, 0, 2};
    for (int i = 0; i < 9; i++)
        assert_near(n[i], expect[i], 1e-15);
    /* General case: inverse-transpose of the upper 3x3. */
    double inv[16];
    assert_int_equal(scn_mat4_invert(skew, inv), 0);
    scn_mat3_normal(skew, n);
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++)
            assert_near(n[c * 3 + r], inv[r * 4 + c], 1e-14);
    float f[16];
    scn_mat4_to_float(skew, f);
    for (int i = 0; i < 16; i++)
        assert_near(f[i], skew[i], 0);
}

static struct scn_camera look_at_camera(void)
{
    struct scn_camera c;
    memset(&c, 0, sizeof c);
    c.position[2] = 5;
    c.up[1] = 1;
    c.fov_degrees = 90;
    c.near_plane = 1;
    c.far_plane = 11;
    return c;
}

static void test_look_at(void **state)
{
    struct scn_camera c = look_at_camera();
    c.position[0] = 3;
    c.position[1] = 4;
    c.position[2] = 0;
    struct scn_view_matrices m;
    scn_camera_matrices(&c, 2.0, &m);
    /* The look-at point lands on the eye's -z axis at its distance (5). */
    double e[3];
    scn_mat4_apply(m.view, c.look_at, 1.0, e);
    assert_vec3_near(e, 0, 0, -5, 1e-14);
    scn_mat4_apply(m.view, c.position, 1.0, e);
    assert_vec3_near(e, 0, 0, 0, 1e-14);
    assert_vec3_near(m.eye_world, 3, 4, 0, 0);
    /* view_inverse undoes view. */
    double prod[16];
    scn_mat4_multiply(m.view_inverse, m.view, prod);
    for (int i = 0; i < 16; i++)
        assert_near(prod[i], i % 5 == 0 ? 1.0 : 0.0, 1e-14);
    /* gluPerspective with fov 90 (f = 1), aspect 2, near 1, far 11. */
    assert_near(m.projection[0], 0.5, 1e-15);
    assert_near(m.projection[5], 1.0, 1e-15);
    assert_near(m.projection[10], -1.2, 1e-15);
    assert_near(m.projection[11], -1.0, 0);
    assert_near(m.projection[14], -2.2, 1e-15);
    assert_near(m.projection[15], 0.0, 0);
}

static void test_up_parallel_to_view(void **state)
{
    /* Looking straight down with up = +y: the matrix must stay finite. */
    struct scn_camera c = look_at_camera();
    c.position[2] = 0;
    c.position[1] = 5;
    struct scn_view_matrices m;
    scn_camera_matrices(&c, 1.0, &m);
    for (int i = 0; i < 16; i++)
        assert_true(isfinite(m.view[i]));
    double e[3];
    scn_mat4_apply(m.view, c.look_at, 1.0, e);
    assert_vec3_near(e, 0, 0, -5, 1e-14);
}

static void test_orientation(void **state)
{
    /* The identity quaternion is the default view: looking down -z. */
    struct scn_camera c = look_at_camera();
    c.has_orientation = true;
    c.orientation[0] = 2; /* not unit: normalised */
    struct scn_view_matrices m;
    scn_camera_matrices(&c, 1.0, &m);
    const double ahead[3] = {0, 0, 1};
    double e[3];
    scn_mat4_apply(m.view, ahead, 1.0, e);
    assert_vec3_near(e, 0, 0, -4, 1e-14);
    /* 90 degrees about +y turns the view from -z to -x. */
    c.orientation[0] = cos(M_PI / 4);
    c.orientation[2] = sin(M_PI / 4);
    scn_camera_matrices(&c, 1.0, &m);
    const double left[3] = {-1, 0, 5};
    scn_mat4_apply(m.view, left, 1.0, e);
    assert_vec3_near(e, 0, 0, -1, 1e-14);
}

static void test_orbit(void **state)
{
    struct scn_camera c = look_at_camera();
    /* A quarter turn of yaw about +y moves +z to +x, keeping the distance. */
    scn_camera_orbit(&c, M_PI / 2, 0, 1.0);
    assert_vec3_near(c.position, 5, 0, 0, 1e-14);
    scn_camera_orbit(&c, 0, 0, 0.5);
    assert_vec3_near(c.position, 2.5, 0, 0, 1e-14);
    /* Pitch stops short of the pole (1.55 rad), so up never meets the view. */
    scn_camera_orbit(&c, 0, 10.0, 1.0);
    assert_near(c.position[1], 2.5 * sin(1.55), 1e-14);
    /* An orientation camera turns into look-at form first. */
    struct scn_camera o = look_at_camera();
    o.has_orientation = true;
    o.orientation[0] = 1;
    scn_camera_orbit(&o, 0, 0, 1.0);
    assert_false(o.has_orientation);
    assert_vec3_near(o.look_at, 0, 0, 0, 1e-14);
    assert_vec3_near(o.position, 0, 0, 5, 1e-14);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_multiply_and_identity),
        cmocka_unit_test(test_invert),
        cmocka_unit_test(test_normal_matrix),
        cmocka_unit_test(test_look_at),
        cmocka_unit_test(test_up_parallel_to_view),
        cmocka_unit_test(test_orientation),
        cmocka_unit_test(test_orbit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
