/* test_envmap.c -- the analytic sky, the sphere-map and cube-map mappings
 * and the bilinear sphere-map lookup (core/image/envmap.h). */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "camera.h"
#include "envframe.h"
#include "envmap.h"
#include "error.h"
#include "image.h"
#include "texgen.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static void assert_near(double actual, double expected, double tol)
{
    if (!(fabs(actual - expected) <= tol))
        fail_msg("got %.17g, expected %.17g (tolerance %g)", actual, expected, tol);
}

static void assert_uv(const double d[3], double eu, double ev, double tol)
{
    double uv[2];
    scn_spheremap_uv(d, uv);
    if (!(fabs(uv[0] - eu) <= tol && fabs(uv[1] - ev) <= tol))
        fail_msg("uv of (%g, %g, %g) = (%.17g, %.17g), expected (%.17g, %.17g)", d[0], d[1],
                 d[2], uv[0], uv[1], eu, ev);
}

static void assert_in_disc(const double uv[2])
{
    assert_true(isfinite(uv[0]) && isfinite(uv[1]));
    double a = uv[0] - 0.5, b = uv[1] - 0.5;
    assert_true(a * a + b * b <= 0.25 + 1e-15);
    assert_true(uv[0] >= 0.0 && uv[0] <= 1.0 && uv[1] >= 0.0 && uv[1] <= 1.0);
}

static double luminance(const double rgb[3])
{
    return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}

static void unit_sun(double s[3])
{
    const double raw[3] = SCN_SKY_SUN_DIR;
    double len = sqrt(raw[0] * raw[0] + raw[1] * raw[1] + raw[2] * raw[2]);
    for (int c = 0; c < 3; c++)
        s[c] = raw[c] / len;
}

/* ------------------------------------------------------------ sphere map */

static void test_spheremap_known_points(void **state)
{
    double q = sqrt(2.0) / 4.0; /* (1/p) for p = 2 sqrt(2) */
    assert_uv((double[3]){0, 0, 1}, 0.5, 0.5, 0.0);
    assert_uv((double[3]){1, 0, 0}, 0.5 + q, 0.5, 1e-15);
    assert_uv((double[3]){-1, 0, 0}, 0.5 - q, 0.5, 1e-15);
    assert_uv((double[3]){0, 1, 0}, 0.5, 0.5 + q, 1e-15);
    assert_uv((double[3]){0, -1, 0}, 0.5, 0.5 - q, 1e-15);
    /* Non-unit inputs equal unit ones. */
    assert_uv((double[3]){7, 0, 0}, 0.5 + q, 0.5, 1e-15);
    double a[2], b[2];
    scn_spheremap_uv((double[3]){3, 4, 12}, a);
    scn_spheremap_uv((double[3]){3.0 / 13, 4.0 / 13, 12.0 / 13}, b);
    assert_near(a[0], b[0], 1e-15);
    assert_near(a[1], b[1], 1e-15);
    scn_spheremap_uv((double[3]){3e-300, -4e-300, -12e-300}, a);
    scn_spheremap_uv((double[3]){3e300, -4e300, -12e300}, b);
    assert_near(a[0], b[0], 1e-15);
    assert_near(a[1], b[1], 1e-15);
}

/* At polar angle t from +z and azimuth f the formula reduces to
 * (u, v) = 0.5 + 0.5 sin(t/2) (cos f, sin f): check it over the sphere,
 * right up to the singular direction. */
static void test_spheremap_closed_form(void **state)
{
    for (int i = 0; i <= 180; i++) {
        double t = i * DEG;
        if (i == 180)
            t = PI - 1e-7;
        for (int j = 0; j < 24; j++) {
            double f = j * 15.0 * DEG;
            double d[3] = {sin(t) * cos(f), sin(t) * sin(f), cos(t)};
            double r = 0.5 * sin(0.5 * t);
            assert_uv(d, 0.5 + r * cos(f), 0.5 + r * sin(f), 2e-15);
        }
    }
}

static void test_spheremap_singularity(void **state)
{
    double uv[2];
    /* Exactly -z: the documented rim point (1, 0.5), however scaled. */
    assert_uv((double[3]){0, 0, -1}, 1.0, 0.5, 0.0);
    assert_uv((double[3]){0, 0, -5e-300}, 1.0, 0.5, 0.0);
    assert_uv((double[3]){0, 0, -1e300}, 1.0, 0.5, 0.0);
    /* Inside the guard: the rim point along the input's own xy. */
    assert_uv((double[3]){1e-13, 0, -1}, 1.0, 0.5, 1e-15);
    assert_uv((double[3]){0, -1e-13, -1}, 0.5, 0.0, 1e-15);
    assert_uv((double[3]){-3e-14, 4e-14, -1}, 0.5 - 0.3, 0.5 + 0.4, 1e-15);
    assert_uv((double[3]){1e-300, 1e-300, -1}, 0.5 + 0.5 * sqrt(0.5), 0.5 + 0.5 * sqrt(0.5),
              1e-15);
    /* Near it, outside the guard: finite, in the disc, pointing along xy. */
    const double nears[][3] = {
        {1e-5, 2e-5, -1.0 + 1e-9}, {1e-9, 0.0, -1.0}, {-1e-11, -1e-11, -1.0},
        {4.4e-5, 0.0, -1.0 + 1e-9}, {0.0, 1e-12, -1.0},
    };
    for (size_t k = 0; k < sizeof nears / sizeof nears[0]; k++) {
        scn_spheremap_uv(nears[k], uv);
        assert_in_disc(uv);
        double a = uv[0] - 0.5, b = uv[1] - 0.5;
        double len = hypot(nears[k][0], nears[k][1]);
        /* On the rim to ~1e-9 and along the input's xy. */
        assert_near(hypot(a, b), 0.5, 1e-6);
        assert_near(a / hypot(a, b), nears[k][0] / len, 1e-12);
        assert_near(b / hypot(a, b), nears[k][1] / len, 1e-12);
    }
    /* Zero and non-finite: the centre. */
    assert_uv((double[3]){0, 0, 0}, 0.5, 0.5, 0.0);
    assert_uv((double[3]){NAN, 0, 1}, 0.5, 0.5, 0.0);
    assert_uv((double[3]){INFINITY, 0, 0}, 0.5, 0.5, 0.0);
}

static void test_spheremap_round_trip(void **state)
{
    /* direction -> uv -> direction, away from the singular neighbourhood. */
    for (int i = 0; i <= 170; i += 2) {
        double t = i * DEG;
        for (int j = 0; j < 36; j++) {
            double f = j * 10.0 * DEG + 0.1;
            double d[3] = {sin(t) * cos(f), sin(t) * sin(f), cos(t)}, uv[2], back[3];
            scn_spheremap_uv(d, uv);
            scn_spheremap_direction(uv[0], uv[1], back);
            for (int c = 0; c < 3; c++)
                assert_near(back[c], d[c], 1e-9);
        }
    }
    /* uv -> direction -> uv inside the disc; directions are unit. */
    for (int i = 0; i < 50; i++)
        for (int j = 0; j < 50; j++) {
            double u = (i + 0.5) / 50, v = (j + 0.5) / 50;
            if (pow(u - 0.5, 2) + pow(v - 0.5, 2) > 0.49 * 0.49)
                continue;
            double d[3], uv[2];
            scn_spheremap_direction(u, v, d);
            assert_near(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], 1.0, 1e-15);
            scn_spheremap_uv(d, uv);
            assert_near(uv[0], u, 1e-12);
            assert_near(uv[1], v, 1e-12);
        }
    double d[3];
    scn_spheremap_direction(0.5, 0.5, d);
    assert_true(d[0] == 0.0 && d[1] == 0.0 && d[2] == 1.0);
    /* On and outside the rim: -z. */
    const double outside[][2] = {{1.0, 0.5}, {0.0, 0.0}, {1.0, 1.0}, {-3.0, 7.0}, {1e300, 0.5}};
    for (size_t k = 0; k < sizeof outside / sizeof outside[0]; k++) {
        scn_spheremap_direction(outside[k][0], outside[k][1], d);
        assert_true(d[0] == 0.0 && d[1] == 0.0 && d[2] == -1.0);
    }
    scn_spheremap_direction(NAN, 0.5, d);
    assert_true(d[2] == 1.0);
}

/* The project's world-fixed bake (texgen "sky_spheremap", the files of
 * scenes/textures/) has the zenith at its centre: the old convention, now
 * one frame among others, named by its axes. */
static void test_frames(void **state)
{
    double z[9], m[3], w[3];
    scn_spheremap_frame_zenith(z);
    /* World up is the map centre (+z), world down the singular -z. */
    scn_spheremap_from_world(z, (double[3]){0, 1, 0}, m);
    assert_true(m[0] == 0.0 && m[1] == 0.0 && m[2] == 1.0);
    scn_spheremap_from_world(z, (double[3]){0, -1, 0}, m);
    assert_true(m[2] == -1.0);
    /* map y = world -z, map x = world x. */
    scn_spheremap_from_world(z, (double[3]){0, 0, 1}, m);
    assert_true(m[0] == 0.0 && m[1] == -1.0 && m[2] == 0.0);
    scn_spheremap_from_world(z, (double[3]){1, 0, 0}, m);
    assert_true(m[0] == 1.0 && m[1] == 0.0 && m[2] == 0.0);
    /* A rotation: it keeps handedness (x cross y = z in both frames). */
    double ex[3], ey[3], ez[3];
    scn_spheremap_from_world(z, (double[3]){1, 0, 0}, ex);
    scn_spheremap_from_world(z, (double[3]){0, 1, 0}, ey);
    scn_spheremap_from_world(z, (double[3]){0, 0, 1}, ez);
    assert_near(ex[1] * ey[2] - ex[2] * ey[1], ez[0], 0.0);
    assert_near(ex[2] * ey[0] - ex[0] * ey[2], ez[1], 0.0);
    assert_near(ex[0] * ey[1] - ex[1] * ey[0], ez[2], 0.0);
    /* Round trips, in place too. */
    double v[3] = {0.3, -0.7, 2.5};
    scn_spheremap_from_world(z, v, m);
    scn_spheremap_to_world(z, m, w);
    for (int c = 0; c < 3; c++)
        assert_near(w[c], v[c], 0.0);
    scn_spheremap_to_world(z, v, m);
    scn_spheremap_from_world(z, m, w);
    for (int c = 0; c < 3; c++)
        assert_near(w[c], v[c], 0.0);
    double x[3] = {0.3, -0.7, 2.5};
    scn_spheremap_from_world(z, x, x);
    assert_true(x[0] == 0.3 && x[1] == -2.5 && x[2] == -0.7);
}

/* A frame from any two axes: orthonormal and right-handed, the centre
 * along +z, up in the +y half-plane; degenerate axes refused. */
static void test_frame_from_axes(void **state)
{
    const double center[3] = {0.3, -2.0, 1.1}, up[3] = {1.0, 0.5, 0.2};
    double f[9];
    assert_int_equal(scn_spheremap_frame_from_axes(center, up, f), 0);
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
            double d = f[3 * a] * f[3 * b] + f[3 * a + 1] * f[3 * b + 1] +
                       f[3 * a + 2] * f[3 * b + 2];
            assert_near(d, a == b ? 1.0 : 0.0, 1e-15);
        }
    /* x cross y = z: right-handed, like eye space. */
    assert_near(f[1] * f[5] - f[2] * f[4], f[6], 1e-15);
    assert_near(f[2] * f[3] - f[0] * f[5], f[7], 1e-15);
    assert_near(f[0] * f[4] - f[1] * f[3], f[8], 1e-15);
    double m[3];
    scn_spheremap_from_world(f, center, m);
    double len = sqrt(center[0] * center[0] + center[1] * center[1] + center[2] * center[2]);
    assert_near(m[0], 0.0, 1e-15);
    assert_near(m[1], 0.0, 1e-15);
    assert_near(m[2], len, 1e-14);
    scn_spheremap_from_world(f, up, m);
    assert_near(m[0], 0.0, 1e-15);
    assert_true(m[1] > 0.0);
    /* The image's up really is up: the texel above the centre shows it. */
    double uv[2];
    double yo[3] = {f[3], f[4], f[5]};
    scn_spheremap_from_world(f, yo, m);
    scn_spheremap_uv(m, uv);
    assert_near(uv[0], 0.5, 1e-15);
    assert_true(uv[1] > 0.5);
    /* Refused: zero, parallel (within 1e-3 rad), not finite. */
    double keep[9];
    memcpy(keep, f, sizeof keep);
    assert_int_equal(scn_spheremap_frame_from_axes((double[3]){0, 0, 0}, up, f), -1);
    assert_int_equal(scn_spheremap_frame_from_axes(center, (double[3]){0, 0, 0}, f), -1);
    assert_int_equal(scn_spheremap_frame_from_axes(center, (double[3]){-0.6, 4.0, -2.2}, f),
                     -1);
    assert_int_equal(
        scn_spheremap_frame_from_axes((double[3]){0, 1, 0}, (double[3]){5e-4, 1, 0}, f), -1);
    assert_int_equal(
        scn_spheremap_frame_from_axes((double[3]){0, 1, 0}, (double[3]){2e-3, 1, 0}, f), 0);
    memcpy(f, keep, sizeof keep);
    assert_int_equal(scn_spheremap_frame_from_axes((double[3]){NAN, 1, 0}, up, f), -1);
    assert_memory_equal(f, keep, sizeof keep);
}

/* Eye space: with the map's frame the camera's own rotation, the lookup
 * rotation is the identity and a direction's map coordinates are its eye
 * coordinates, the reflected eye vector of docs/spec.md §5 as it is. */
static void test_eye_space_frame(void **state)
{
    struct scn_camera cam = {.position = {4, 3, 9}, .look_at = {0, 0.2, 0}, .up = {0.3, 1, 0},
                             .fov_degrees = 30, .near_plane = 1, .far_plane = 100};
    struct scn_view_matrices v;
    scn_camera_matrices(&cam, 1.0, &v);
    double e2w[9], frame[9], from_eye[9];
    scn_view_eye_to_world3(&v, e2w);
    struct scn_environment file = {.spheremap_path = "probe.png"};
    assert_int_equal(scn_env_spheremap_mode(&file), SCN_SPHEREMAP_EYE);
    scn_env_spheremap_frame(&file, e2w, frame);
    scn_spheremap_from_eye(frame, e2w, from_eye);
    for (int i = 0; i < 9; i++)
        assert_near(from_eye[i], i % 4 == 0 ? 1.0 : 0.0, 1e-15);
    /* The direction back toward the camera is the map's centre, straight
     * ahead of it (eye -z) the singular rim. */
    double back_world[3] = {e2w[6], e2w[7], e2w[8]}, m[3], uv[2];
    scn_spheremap_from_world(frame, back_world, m);
    scn_spheremap_uv(m, uv);
    assert_near(uv[0], 0.5, 1e-15);
    assert_near(uv[1], 0.5, 1e-15);
    double ahead[3] = {-e2w[6], -e2w[7], -e2w[8]};
    scn_spheremap_from_world(frame, ahead, m);
    assert_near(m[2], -1.0, 1e-15);
    struct scn_environment generated = {.generator = "sky"};
    assert_int_equal(scn_env_spheremap_mode(&generated), SCN_SPHEREMAP_BAKED);
    /* Fixed axes ignore the camera. */
    struct scn_environment fixed = {.spheremap_path = "sky.png", .spheremap_fixed = true,
                                    .spheremap_center = {0, 1, 0},
                                    .spheremap_up = {0, 0, -1}};
    double z[9];
    scn_spheremap_frame_zenith(z);
    assert_int_equal(scn_env_spheremap_mode(&fixed), SCN_SPHEREMAP_FIXED);
    scn_env_spheremap_frame(&fixed, e2w, frame);
    for (int i = 0; i < 9; i++)
        assert_near(frame[i], z[i], 1e-15);
}

/* --------------------------------------------------------------- cube map */

static void test_cube_face_centres(void **state)
{
    static const double axes[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                      {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; f++) {
        double d[3], s, t;
        int face;
        scn_cube_direction(f, 0.5, 0.5, d);
        for (int c = 0; c < 3; c++)
            assert_near(d[c], axes[f][c], 0.0);
        scn_cube_face_uv(axes[f], &face, &s, &t);
        assert_int_equal(face, f);
        assert_near(s, 0.5, 0.0);
        assert_near(t, 0.5, 0.0);
    }
}

static void check_face(double x, double y, double z, int ef, double es, double et)
{
    int f;
    double s, t;
    scn_cube_face_uv((double[3]){x, y, z}, &f, &s, &t);
    if (f != ef || fabs(s - es) > 1e-15 || fabs(t - et) > 1e-15)
        fail_msg("(%g, %g, %g): face %d s %.17g t %.17g, expected %d %g %g", x, y, z, f, s, t,
                 ef, es, et);
}

/* GL 3.3 table 3.19, worked by hand. */
static void test_cube_gl_signs(void **state)
{
    check_face(1, 0.5, 0.25, 0, 0.375, 0.25);   /* +x: sc = -z, tc = -y */
    check_face(-2, 0.5, 1, 1, 0.75, 0.375);     /* -x: sc = +z, tc = -y */
    check_face(0.2, 1, -0.4, 2, 0.6, 0.3);      /* +y: sc = +x, tc = +z */
    check_face(-0.5, -1, 0.25, 3, 0.25, 0.375); /* -y: sc = +x, tc = -z */
    check_face(0.5, 0.25, 1, 4, 0.75, 0.375);   /* +z: sc = +x, tc = -y */
    check_face(0.3, -0.2, -1, 5, 0.35, 0.6);    /* -z: sc = -x, tc = -y */
    /* Scale does not matter; ties go to x, then y. */
    check_face(1e300, 0.5e300, 0.25e300, 0, 0.375, 0.25);
    check_face(1, 1, 0, 0, 0.5, 0.0);
    check_face(0, 1, -1, 2, 0.5, 0.0);
    /* Side faces have up (+y) at t = 0: the first row, the top of the file. */
    for (int f = 0; f < 6; f++) {
        if (f == 2 || f == 3)
            continue;
        double d[3];
        scn_cube_direction(f, 0.5, 0.1, d);
        assert_true(d[1] > 0.0);
    }
    /* Bad input: face 0, the centre; a bad face gives the zero vector. */
    check_face(0, 0, 0, 0, 0.5, 0.5);
    check_face(NAN, 1, 0, 0, 0.5, 0.5);
    double d[3] = {9, 9, 9};
    scn_cube_direction(6, 0.5, 0.5, d);
    assert_true(d[0] == 0.0 && d[1] == 0.0 && d[2] == 0.0);
    scn_cube_direction(-1, 0.5, 0.5, d);
    assert_true(d[0] == 0.0 && d[1] == 0.0 && d[2] == 0.0);
}

static void test_cube_round_trip(void **state)
{
    for (int f = 0; f < 6; f++)
        for (int i = 0; i < 40; i++)
            for (int j = 0; j < 40; j++) {
                double s = (i + 0.5) / 40, t = (j + 0.5) / 40, d[3], s2, t2;
                int f2;
                scn_cube_direction(f, s, t, d);
                assert_near(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], 1.0, 1e-15);
                scn_cube_face_uv(d, &f2, &s2, &t2);
                assert_int_equal(f2, f);
                assert_near(s2, s, 1e-14);
                assert_near(t2, t, 1e-14);
            }
}

/* -------------------------------------------------------------------- sky */

static void check_sky(const double d[3])
{
    double rgb[3] = {-1, -1, -1};
    scn_sky_radiance(d, rgb);
    for (int c = 0; c < 3; c++)
        if (!(rgb[c] >= 0.0 && rgb[c] <= 1.0))
            fail_msg("sky(%g, %g, %g)[%d] = %g", d[0], d[1], d[2], c, rgb[c]);
}

static void test_sky_finite(void **state)
{
    for (int i = 0; i <= 720; i++) {
        double t = i * 0.25 * DEG;
        for (int j = 0; j < 720; j++) {
            double f = j * 0.5 * DEG;
            double d[3] = {sin(t) * cos(f), cos(t), sin(t) * sin(f)};
            check_sky(d);
        }
    }
    const double odd[][3] = {
        {0, 0, 0}, {1e300, 1e300, 1e300}, {-1e300, 1e-300, 0}, {1e-310, -1e-310, 0},
        {0, -1, 0}, {0, 1, 0}, {1, 0, 0}, {0, -0.0, 1}, {NAN, 0, 0}, {INFINITY, 1, 0},
        {0, -INFINITY, 0}, {DBL_MAX, DBL_MAX, 0},
    };
    for (size_t k = 0; k < sizeof odd / sizeof odd[0]; k++)
        check_sky(odd[k]);
}

static void test_sky_properties(void **state)
{
    double a[3], b[3];
    /* Scale-invariant. */
    scn_sky_radiance((double[3]){0.3, 0.2, -0.4}, a);
    scn_sky_radiance((double[3]){3e200, 2e200, -4e200}, b);
    for (int c = 0; c < 3; c++)
        assert_near(a[c], b[c], 1e-15);
    /* Zero gives the horizon haze: what a direction just above the horizon,
     * away from the sun and the blocks, shows. */
    scn_sky_radiance((double[3]){0, 0, 0}, a);
    scn_sky_radiance((double[3]){-1, 1e-9, 0}, b);
    for (int c = 0; c < 3; c++)
        assert_near(a[c], b[c], 0.01);
    /* The zenith is bluer than the horizon haze, the ground darker. */
    double zen[3], ground[3];
    scn_sky_radiance((double[3]){0, 1, 0}, zen);
    scn_sky_radiance((double[3]){0.3, -1, 0.2}, ground);
    assert_true(zen[2] > zen[0] + 0.3);
    assert_true(luminance(ground) < 0.5 * luminance(a));
}

static void test_sky_sun_brightest(void **state)
{
    double sun[3], at_sun[3];
    unit_sun(sun);
    scn_sky_radiance(sun, at_sun);
    double lum_sun = luminance(at_sun);
    /* A dense scan: nothing brighter than the sun, and what comes close is
     * within the disc. */
    double best = -1.0, best_dir[3] = {0, 0, 0};
    for (int i = 0; i <= 900; i++) {
        double t = i * 0.2 * DEG;
        for (int j = 0; j < 1800; j++) {
            double f = j * 0.2 * DEG;
            double d[3] = {sin(t) * cos(f), cos(t), sin(t) * sin(f)}, rgb[3];
            scn_sky_radiance(d, rgb);
            double l = luminance(rgb);
            assert_true(l <= lum_sun + 1e-12);
            if (l > best) {
                best = l;
                memcpy(best_dir, d, sizeof d);
            }
        }
    }
    double cosang = best_dir[0] * sun[0] + best_dir[1] * sun[1] + best_dir[2] * sun[2];
    assert_true(acos(fmin(cosang, 1.0)) < SCN_SKY_SUN_RADIUS_DEG * DEG);
    /* Well outside the disc it is clearly dimmer. */
    double off[3] = {sun[0] + 0.2, sun[1], sun[2]}, rgb[3];
    scn_sky_radiance(off, rgb);
    assert_true(luminance(rgb) < lum_sun - 0.1);
}

/* ------------------------------------------------------- bilinear sample */

static void put_f(struct scn_image *img, int i, int row, double r, double g, double b)
{
    float *p = img->pixelsf + 4 * ((size_t)row * img->width + i);
    p[0] = (float)r;
    p[1] = (float)g;
    p[2] = (float)b;
    p[3] = 1.0f;
}

static void sample_uv(const struct scn_image *img, double u, double v, double rgb[3])
{
    double d[3];
    scn_spheremap_direction(u, v, d);
    scn_spheremap_sample(img, d, rgb);
}

/* The texel conventions, on a tiny image with known values. */
static void test_bilinear_conventions(void **state)
{
    struct scn_image img;
    struct scn_error err;
    assert_int_equal(scn_image_alloc(&img, 4, 4, true, &err), 0);
    for (int row = 0; row < 4; row++)
        for (int i = 0; i < 4; i++)
            put_f(&img, i, row, i / 4.0, row / 4.0, 0.5);
    double rgb[3];
    /* Texel centre (1.5/4, 1.5/4) is column 1, row 1 from the bottom =
     * memory row 2. */
    sample_uv(&img, 1.5 / 4, 1.5 / 4, rgb);
    assert_near(rgb[0], 0.25, 1e-9);
    assert_near(rgb[1], 0.5, 1e-9);
    /* Halfway between columns 1 and 2, rows 1 and 2 from the bottom. */
    sample_uv(&img, 0.5, 0.5, rgb);
    assert_near(rgb[0], 0.375, 1e-12);
    assert_near(rgb[1], 0.375, 1e-12);
    /* Near the top edge (v -> 1) memory row 0 dominates; clamp to edge. */
    sample_uv(&img, 0.5, 0.5 + 0.4999, rgb);
    assert_near(rgb[1], 0.0, 1e-9);
    sample_uv(&img, 0.5, 0.5 - 0.4999, rgb);
    assert_near(rgb[1], 0.75, 1e-9);
    scn_image_free(&img);

    /* 8-bit: texel / 255. */
    assert_int_equal(scn_image_alloc(&img, 2, 2, false, &err), 0);
    for (int k = 0; k < 4; k++) {
        img.pixels8[4 * k + 0] = 51;
        img.pixels8[4 * k + 1] = 102;
        img.pixels8[4 * k + 2] = 255;
    }
    scn_spheremap_sample(&img, (double[3]){0.3, 0.1, 0.9}, rgb);
    assert_near(rgb[0], 0.2, 1e-12);
    assert_near(rgb[1], 0.4, 1e-12);
    assert_near(rgb[2], 1.0, 1e-12);
    scn_image_free(&img);

    /* No image: black, no crash. */
    scn_spheremap_sample(NULL, (double[3]){0, 0, 1}, rgb);
    assert_true(rgb[0] == 0.0 && rgb[1] == 0.0 && rgb[2] == 0.0);
}

/* Directions in smooth parts of the sky (no edges near): high up, away
 * from the sun. */
static const double SMOOTH_DIRS[][3] = {
    {0.0, 1.0, 0.0}, {0.5, 0.8, 0.1}, {-0.6, 0.7, 0.2}, {0.1, 0.6, -0.7},
    {-0.4, 0.5, -0.5}, {0.7, 0.45, -0.3}, {-0.8, 0.55, 0.05},
};

/* A bake in any frame (as a generated environment is baked for its
 * camera), a few rows at a time: each texel shows the sky in the direction
 * the frame gives its map direction. */
static void test_baked_spheremap_any_frame(void **state)
{
    const int n = 512;
    double frame[9];
    assert_int_equal(
        scn_spheremap_frame_from_axes((double[3]){0.2, 1, 0.3}, (double[3]){1, 0, 0.4}, frame),
        0);
    struct scn_image img;
    struct scn_error err;
    assert_int_equal(scn_image_alloc(&img, n, n, false, &err), 0);
    for (int row = 0; row < n; row += 37)
        scn_texgen_sky_spheremap_rows(&img, frame, row, row + 37);
    for (size_t k = 0; k < sizeof SMOOTH_DIRS / sizeof SMOOTH_DIRS[0]; k++) {
        double dm[3], want[3], got[3];
        scn_sky_radiance(SMOOTH_DIRS[k], want);
        scn_spheremap_from_world(frame, SMOOTH_DIRS[k], dm);
        scn_spheremap_sample(&img, dm, got);
        for (int c = 0; c < 3; c++)
            assert_near(got[c], want[c], 0.004 + 1.0 / 255);
    }
    /* The same rows in one call give the same bytes. */
    struct scn_image whole;
    assert_int_equal(scn_image_alloc(&whole, n, n, false, &err), 0);
    scn_texgen_sky_spheremap_rows(&whole, frame, 0, n);
    assert_memory_equal(img.pixels8, whole.pixels8, (size_t)n * n * 4);
    scn_image_free(&img);
    scn_image_free(&whole);
}

static void test_baked_spheremap(void **state)
{
    /* Bake a float map here, from the documented definitions only, in the
     * world-fixed frame the generator's files have. */
    const int n = 512;
    double zenith[9];
    scn_spheremap_frame_zenith(zenith);
    struct scn_image map;
    struct scn_error err;
    assert_int_equal(scn_image_alloc(&map, n, n, true, &err), 0);
    for (int row = 0; row < n; row++)
        for (int i = 0; i < n; i++) {
            double dm[3], dw[3], rgb[3];
            scn_spheremap_direction((i + 0.5) / n, (n - row - 0.5) / n, dm);
            scn_spheremap_to_world(zenith, dm, dw);
            scn_sky_radiance(dw, rgb);
            put_f(&map, i, row, rgb[0], rgb[1], rgb[2]);
        }
    /* And the generator's 8-bit one (2x2 samples per texel). */
    struct scn_image gen;
    assert_int_equal(scn_texgen("sky_spheremap", n, n, &gen, &err), 0);

    for (size_t k = 0; k < sizeof SMOOTH_DIRS / sizeof SMOOTH_DIRS[0]; k++) {
        double dm[3], want[3], got[3], got8[3];
        scn_sky_radiance(SMOOTH_DIRS[k], want);
        scn_spheremap_from_world(zenith, SMOOTH_DIRS[k], dm);
        scn_spheremap_sample(&map, dm, got);
        scn_spheremap_sample(&gen, dm, got8);
        for (int c = 0; c < 3; c++) {
            assert_near(got[c], want[c], 0.004);
            assert_near(got8[c], want[c], 0.004 + 1.0 / 255);
        }
    }
    /* Outside the disc the generator holds the rim's colour (the nadir's),
     * so filtering at the rim blends no black in. */
    double nadir[3];
    scn_sky_radiance((double[3]){0, -1, 0}, nadir);
    const uint8_t *corner = gen.pixels8; /* top-left texel */
    for (int c = 0; c < 3; c++)
        assert_near(corner[c] / 255.0, nadir[c], 0.6 / 255);
    assert_int_equal(corner[3], 255);
    scn_image_free(&map);
    scn_image_free(&gen);
}

static void test_baked_cube_faces(void **state)
{
    static const char *const names[6] = {"sky_px", "sky_nx", "sky_py", "sky_ny", "sky_pz",
                                         "sky_nz"};
    struct scn_error err;
    for (int f = 0; f < 6; f++) {
        struct scn_image img;
        assert_int_equal(scn_texgen(names[f], 64, 64, &img, &err), 0);
        /* Each texel holds the sky where GL would look it up: the texel's
         * direction maps back to this face and texel (row 0 = t near 0). */
        for (size_t k = 0; k < sizeof SMOOTH_DIRS / sizeof SMOOTH_DIRS[0]; k++) {
            int face;
            double s, t, want[3];
            scn_cube_face_uv(SMOOTH_DIRS[k], &face, &s, &t);
            if (face != f)
                continue;
            int i = (int)(s * 64), row = (int)(t * 64);
            if (i > 63)
                i = 63;
            if (row > 63)
                row = 63;
            double d[3];
            scn_cube_direction(f, (i + 0.5) / 64, (row + 0.5) / 64, d);
            scn_sky_radiance(d, want);
            const uint8_t *p = img.pixels8 + 4 * ((size_t)row * 64 + i);
            for (int c = 0; c < 3; c++)
                assert_near(p[c] / 255.0, want[c], 0.01);
        }
        /* Side faces: sky on the top row, ground on the bottom row (column
         * 20: the face's centre column is on one of the ground's lines). */
        if (f != 2 && f != 3) {
            const uint8_t *top = img.pixels8 + 4 * 20;
            const uint8_t *bottom = img.pixels8 + 4 * ((size_t)63 * 64 + 20);
            assert_true(top[2] > top[0]);
            assert_true(bottom[0] + bottom[1] + bottom[2] < top[0] + top[1] + top[2]);
        }
        scn_image_free(&img);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_spheremap_known_points),
        cmocka_unit_test(test_spheremap_closed_form),
        cmocka_unit_test(test_spheremap_singularity),
        cmocka_unit_test(test_spheremap_round_trip),
        cmocka_unit_test(test_frames),
        cmocka_unit_test(test_frame_from_axes),
        cmocka_unit_test(test_eye_space_frame),
        cmocka_unit_test(test_cube_face_centres),
        cmocka_unit_test(test_cube_gl_signs),
        cmocka_unit_test(test_cube_round_trip),
        cmocka_unit_test(test_sky_finite),
        cmocka_unit_test(test_sky_properties),
        cmocka_unit_test(test_sky_sun_brightest),
        cmocka_unit_test(test_bilinear_conventions),
        cmocka_unit_test(test_baked_spheremap),
        cmocka_unit_test(test_baked_spheremap_any_frame),
        cmocka_unit_test(test_baked_cube_faces),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
