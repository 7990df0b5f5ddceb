/* test_reference.c -- the CPU reference renderer (bench/reference.h) against
 * closed forms: silhouette areas of spheres and ellipsoids, texture
 * coordinates at known points, hand-computed Phong, bump, Fresnel and
 * background values, depth order, clipping, pixel orientation and coverage,
 * unsupported objects and bad arguments. Runs from the repository root (the
 * built-in effects are read from build/lib/scene/effects). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assets.h"
#include "camera.h"
#include "envmap.h"
#include "optics.h"
#include "plan.h"
#include "plugin.h"
#include "reference.h"
#include "scene.h"

#define PI 3.14159265358979323846
#define EFFECTS_DIR "build/lib/scene/effects"

/* A scene made ready for the reference: parsed (YAML), planned against the
 * built-in effects, its assets loaded. */
struct fixture {
    struct scene *scene;
    struct scn_effect_path path;
    struct scn_plan plan;
    struct scn_assets assets;
};

static void fixture_open(struct fixture *f, const char *yaml)
{
    memset(f, 0, sizeof *f);
    struct scn_error err = {{0}};
    if (scn_scene_parse(yaml, strlen(yaml), "test.yaml", ".", NULL, 0, &f->scene, &err) != 0)
        fail_msg("scene: %s", err.message);
    scn_effect_path_init(&f->path, NULL, NULL, EFFECTS_DIR, NULL);
    if (scn_plan_build(f->scene, &f->path, &f->plan, &err) != 0)
        fail_msg("plan: %s", err.message);
    if (scn_assets_load(f->scene, &f->plan, &f->assets, &err) != 0)
        fail_msg("assets: %s", err.message);
}

static void fixture_close(struct fixture *f)
{
    scn_assets_free(&f->assets, f->scene);
    scn_plan_free(&f->plan);
    scn_effect_path_free(&f->path);
    scn_scene_free(f->scene);
}

/* Replace texture t's pixels with a w x h float image of the given RGB
 * texels (rows top first, as images are). */
static void set_texture(struct fixture *f, int t, int w, int h, const double *rgb)
{
    struct scn_error err;
    struct scn_image *img = &f->assets.textures[t];
    scn_image_free(img);
    assert_int_equal(scn_image_alloc(img, w, h, true, &err), 0);
    for (int i = 0; i < w * h; i++) {
        for (int c = 0; c < 3; c++)
            img->pixelsf[4 * i + c] = (float)rgb[3 * i + c];
        img->pixelsf[4 * i + 3] = 1.0f;
    }
}

static void render(struct fixture *f, int w, int h, int samples, struct scn_image *out,
                   struct bench_reference_info *info)
{
    struct scn_error err = {{0}};
    if (bench_reference_render(f->scene, &f->plan, &f->assets, w, h, samples, out, info, &err) !=
        0)
        fail_msg("render: %s", err.message);
    assert_int_equal(out->width, w);
    assert_int_equal(out->height, h);
    assert_true(out->is_float);
}

/* The one pixel of a 1x1 render with one sample: the view axis's colour. */
static void centre_colour(struct fixture *f, double rgb[3])
{
    struct scn_image img;
    render(f, 1, 1, 1, &img, NULL);
    for (int c = 0; c < 3; c++)
        rgb[c] = img.pixelsf[c];
    assert_true(img.pixelsf[3] == 1.0f);
    scn_image_free(&img);
}

static void assert_near(double actual, double expected, double tol)
{
    if (!(fabs(actual - expected) <= tol))
        fail_msg("got %.10g, expected %.10g (tolerance %g)", actual, expected, tol);
}

static void assert_rgb(const double got[3], const double want[3], double tol)
{
    for (int c = 0; c < 3; c++)
        if (!(fabs(got[c] - want[c]) <= tol))
            fail_msg("channel %d: got (%.8g, %.8g, %.8g), expected (%.8g, %.8g, %.8g)", c,
                     got[0], got[1], got[2], want[0], want[1], want[2]);
}

static void normalize(double v[3])
{
    double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; i++)
        v[i] /= n;
}

static double dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Red-channel sums over an image: the covered area (in pixels) of a white
 * object on black, and its centroid. */
static double coverage(const struct scn_image *img, double *cx, double *cy)
{
    double sum = 0, sx = 0, sy = 0;
    for (int y = 0; y < img->height; y++)
        for (int x = 0; x < img->width; x++) {
            double v = img->pixelsf[4 * ((size_t)y * img->width + x)];
            sum += v;
            sx += v * (x + 0.5);
            sy += v * (y + 0.5);
        }
    if (cx)
        *cx = sum > 0 ? sx / sum : -1;
    if (cy)
        *cy = sum > 0 ? sy / sum : -1;
    return sum;
}

/* A white, unlit (ambient only) object on black. */
#define WHITE_SCENE_HEAD                                                                   \
    "camera: {position: [0, 0, 5], look_at: [0, 0, 0], up: [0, 1, 0], fov: 40,\n"          \
    "         near: 0.1, far: 100}\n"                                                     \
    "ambient: [1, 1, 1]\n"                                                                \
    "materials: {white: {ambient: [1, 1, 1], diffuse: [0, 0, 0]}}\n"

/* ------------------------------------------------------------ silhouettes */

/* Seen from distance d on its axis, a sphere of radius r subtends a cone of
 * half-angle asin(r/d): on the image plane at depth 1 a disc of radius
 * tan(asin(r/d)) = r / sqrt(d^2 - r^2). An ellipsoid S(a, b, c) of the unit
 * sphere seen from (0, 0, d) is that picture for radius c stretched by a/c
 * and b/c (the scale fixes the eye and commutes with the projection x/z):
 * an ellipse of semi-axes a / sqrt(d^2 - c^2), b / sqrt(d^2 - c^2). */
static void check_area(const char *objects, double semi_x, double semi_y)
{
    char yaml[1024];
    snprintf(yaml, sizeof yaml, WHITE_SCENE_HEAD "objects:\n%s", objects);
    struct fixture f;
    fixture_open(&f, yaml);
    int w = 240, h = 200;
    struct scn_image img;
    render(&f, w, h, 6, &img, NULL);
    double cx, cy;
    double area = coverage(&img, &cx, &cy);
    /* Image-plane units to pixels: the half-height tan(fov/2) is h/2. */
    double k = (h / 2.0) / tan(20.0 * PI / 180.0);
    double expected = PI * semi_x * k * semi_y * k;
    if (!(fabs(area - expected) <= 0.005 * expected))
        fail_msg("covered %.2f pixels, the projected area is %.2f (%.3f%% off)", area,
                 expected, 100.0 * (area - expected) / expected);
    /* Centred on the view axis. */
    assert_near(cx, w / 2.0, 0.05);
    assert_near(cy, h / 2.0, 0.05);
    scn_image_free(&img);
    fixture_close(&f);
}

static void test_sphere_silhouette_area(void **state)
{
    double r = 1.3, d = 5.0, q = r / sqrt(d * d - r * r);
    check_area("  - {type: sphere, center: [0, 0, 0], radius: 1.3, material: white}\n", q, q);
}

static void test_mirrored_sphere_silhouette_area(void **state)
{
    double r = 1.3, d = 5.0, q = r / sqrt(d * d - r * r);
    check_area("  - {type: sphere, radius: 1.3, scale: [-1, 1, 1], material: white}\n", q, q);
}

static void test_ellipsoid_silhouette_area(void **state)
{
    /* radius 0.8 scaled (2, 1, 1.5): semi-axes a = 1.6, b = 0.8, c = 1.2. */
    double d = 5.0, s = sqrt(d * d - 1.2 * 1.2);
    check_area("  - {type: sphere, radius: 0.8, scale: [2, 1, 1.5], material: white}\n",
               1.6 / s, 0.8 / s);
}

/* Images are top first and x grows to the right: a sphere above and to the
 * right of the view axis lands in the top-right quadrant. */
static void test_image_orientation(void **state)
{
    struct fixture f;
    fixture_open(&f, WHITE_SCENE_HEAD "objects:\n"
                     "  - {type: sphere, center: [0.8, 0.6, 0], radius: 0.3, material: white}\n");
    struct scn_image img;
    render(&f, 160, 120, 2, &img, NULL);
    double cx, cy;
    assert_true(coverage(&img, &cx, &cy) > 10);
    assert_true(cx > 80);
    assert_true(cy < 60);
    scn_image_free(&img);
    fixture_close(&f);
}

/* A pixel is the average of its stratified samples: a quad covering
 * exactly the left half of a 1x1 image gives 0.5 for any even number of
 * samples per axis, and with 3 per axis (the middle column on the edge
 * line, 0 <= u counts as inside) 2/3. */
static void test_pixel_box_filter(void **state)
{
    struct fixture f;
    fixture_open(&f, WHITE_SCENE_HEAD
                 "objects:\n"
                 "  - {type: quad, corner: [-4, -4, 0], edge_u: [4, 0, 0], edge_v: [0, 8, 0],\n"
                 "     material: white}\n");
    for (int n = 2; n <= 8; n += 2) {
        struct scn_image img;
        render(&f, 1, 1, n, &img, NULL);
        assert_near(img.pixelsf[0], 0.5, 1e-6);
        scn_image_free(&img);
    }
    struct scn_image img;
    render(&f, 1, 1, 3, &img, NULL);
    assert_near(img.pixelsf[0], 2.0 / 3.0, 1e-6);
    scn_image_free(&img);
    fixture_close(&f);
}

/* ------------------------------------------------------------ uv and hits */

static void expect_uv(double nx, double ny, double nz, double eu, double ev)
{
    double n[3] = {nx, ny, nz}, uv[2];
    bench_reference_sphere_uv(n, uv);
    if (!(fabs(uv[0] - eu) <= 1e-12 && fabs(uv[1] - ev) <= 1e-12))
        fail_msg("uv of (%g, %g, %g) = (%.15g, %.15g), expected (%g, %g)", nx, ny, nz, uv[0],
                 uv[1], eu, ev);
}

static void test_sphere_uv_known_points(void **state)
{
    expect_uv(0, 0, 1, 0.25, 0.5);   /* facing +z: theta = pi/2 */
    expect_uv(1, 0, 0, 0.0, 0.5);    /* theta = 0, the seam */
    expect_uv(-1, 0, 0, 0.5, 0.5);   /* theta = pi */
    expect_uv(0, 0, -1, 0.75, 0.5);  /* theta = 3 pi / 2 */
    expect_uv(0, -1, 0, 0.0, 0.0);   /* the south pole, phi = 0: v = 0 */
    expect_uv(0, 1, 0, 0.0, 1.0);    /* the north pole, phi = pi: v = 1 */
    expect_uv(0, 0, 7, 0.25, 0.5);   /* any length */
    /* The inverse of the parametrisation of docs/spec.md §2 everywhere. */
    for (int i = 1; i < 40; i++)
        for (int j = 1; j < 20; j++) {
            double theta = 2 * PI * (i + 0.37) / 40, phi = PI * (j + 0.11) / 20.5;
            expect_uv(sin(phi) * cos(theta), -cos(phi), sin(phi) * sin(theta),
                      theta / (2 * PI), phi / PI);
        }
    double zero[3] = {0, 0, 0}, uv[2] = {9, 9};
    bench_reference_sphere_uv(zero, uv);
    assert_true(uv[0] == 0 && uv[1] == 0);
}

static void test_intersect_sphere_points(void **state)
{
    struct fixture f;
    fixture_open(&f, WHITE_SCENE_HEAD "objects:\n"
                     "  - {type: sphere, center: [0, 0, 0], radius: 2, material: white}\n"
                     "  - {type: sphere, center: [10, 0, 0], radius: 1, scale: [-1, 1, 1],\n"
                     "     material: white}\n"
                     "  - {type: sphere, center: [0, 10, 0], radius: 0.5, scale: [4, 2, 2],\n"
                     "     material: white}\n");
    struct bench_reference_hit h;
    const double o1[3] = {0, 0, 10}, d1[3] = {0, 0, -2};
    assert_int_equal(bench_reference_intersect(f.scene, o1, d1, 0, 100, &h), 1);
    assert_int_equal(h.object, 0);
    assert_near(h.t, 4.0, 1e-12); /* |d| = 2: 8 units away */
    assert_near(h.point[2], 2.0, 1e-12);
    assert_near(h.normal[2], 1.0, 1e-12);
    assert_near(h.uv[0], 0.25, 1e-12);
    assert_near(h.uv[1], 0.5, 1e-12);
    /* From below: the south pole, v = 0. */
    const double o2[3] = {0, -10, 0}, d2[3] = {0, 1, 0};
    assert_int_equal(bench_reference_intersect(f.scene, o2, d2, 0, 100, &h), 1);
    assert_near(h.point[1], -2.0, 1e-12);
    assert_near(h.normal[1], -1.0, 1e-12);
    assert_near(h.uv[1], 0.0, 1e-12);
    /* The mirrored sphere hit from +x: the world point (11, 0, 0) is the
     * object point (-1, 0, 0) (u = 0.5), and the normal is still outward. */
    const double o3[3] = {20, 0, 0}, d3[3] = {-1, 0, 0};
    assert_int_equal(bench_reference_intersect(f.scene, o3, d3, 0, 100, &h), 1);
    assert_int_equal(h.object, 1);
    assert_near(h.point[0], 11.0, 1e-12);
    assert_near(h.normal[0], 1.0, 1e-12);
    assert_near(h.uv[0], 0.5, 1e-12);
    /* From +z it faces +z with u = 0.25, whatever the mirror. */
    const double o4[3] = {10, 0, 10}, d4[3] = {0, 0, -1};
    assert_int_equal(bench_reference_intersect(f.scene, o4, d4, 0, 100, &h), 1);
    assert_int_equal(h.object, 1);
    assert_near(h.normal[2], 1.0, 1e-12);
    assert_near(h.uv[0], 0.25, 1e-12);
    /* The ellipsoid x^2/4 + (y-10)^2 + z^2 = 1 at (sqrt 2, 10, sqrt 0.5):
     * the normal is the gradient (x/4, y-10, z), not the scaled sphere
     * normal. */
    const double o7[3] = {sqrt(2.0), 10, 10}, d7[3] = {0, 0, -1};
    assert_int_equal(bench_reference_intersect(f.scene, o7, d7, 0, 100, &h), 1);
    assert_int_equal(h.object, 2);
    assert_near(h.point[2], sqrt(0.5), 1e-12);
    double g[3] = {sqrt(2.0) / 4, 0, sqrt(0.5)};
    normalize(g);
    for (int c = 0; c < 3; c++)
        assert_near(h.normal[c], g[c], 1e-12);
    /* Outside [t_min, t_max]: from inside the first sphere only its far
     * side; past t_max nothing. */
    const double o5[3] = {0, 0, 0}, d5[3] = {0, 0, 1};
    assert_int_equal(bench_reference_intersect(f.scene, o5, d5, 0, 100, &h), 1);
    assert_near(h.t, 2.0, 1e-12);
    assert_int_equal(bench_reference_intersect(f.scene, o1, d1, 0, 3.9, &h), 0);
    const double d6[3] = {0, 1, 0};
    assert_int_equal(bench_reference_intersect(f.scene, o1, d6, 0, 100, &h), 0);
    fixture_close(&f);
}

static void test_intersect_triangle_interpolates(void **state)
{
    struct fixture f;
    fixture_open(&f, WHITE_SCENE_HEAD
                 "objects:\n"
                 "  - {type: triangle, vertices: [[0, 0, 0], [4, 0, 0], [0, 4, 0]],\n"
                 "     normals: [[0, 0, 1], [1, 0, 0], [0, 1, 0]],\n"
                 "     uvs: [[0.1, 0.2], [0.9, 0.2], [0.1, 0.6]], material: white}\n");
    struct bench_reference_hit h;
    /* (1, 2, 0): barycentrics (0.25, 0.25, 0.5). */
    const double o[3] = {1, 2, 5}, d[3] = {0, 0, -1};
    assert_int_equal(bench_reference_intersect(f.scene, o, d, 0, 100, &h), 1);
    assert_int_equal(h.triangle, 0);
    assert_near(h.t, 5.0, 1e-12);
    double n[3] = {0.25, 0.5, 0.25};
    normalize(n);
    for (int c = 0; c < 3; c++)
        assert_near(h.normal[c], n[c], 1e-12);
    assert_near(h.uv[0], 0.25 * 0.1 + 0.25 * 0.9 + 0.5 * 0.1, 1e-12);
    assert_near(h.uv[1], 0.25 * 0.2 + 0.25 * 0.2 + 0.5 * 0.6, 1e-12);
    /* dP/du: u grows 0.8 over the x edge of length 4; dP/dv 0.4 over y. */
    assert_near(h.tangent[0], 5.0, 1e-12);
    assert_near(h.tangent[1], 0.0, 1e-12);
    assert_near(h.bitangent[1], 10.0, 1e-12);
    assert_near(h.bitangent[0], 0.0, 1e-12);
    /* Outside the triangle, and from behind (two-sided). */
    const double o2[3] = {3, 3, 5};
    assert_int_equal(bench_reference_intersect(f.scene, o2, d, 0, 100, &h), 0);
    const double o3[3] = {1, 1, -5}, d3[3] = {0, 0, 1};
    assert_int_equal(bench_reference_intersect(f.scene, o3, d3, 0, 100, &h), 1);
    fixture_close(&f);
}

/* The nearest hit wins, and GL's clip volume holds: nothing nearer than the
 * near plane or beyond the far plane is seen. */
static void test_depth_order_and_clipping(void **state)
{
    const char *yaml =
        "camera: {position: [0, 0, 10], look_at: [0, 0, 0], near: %g, far: %g}\n"
        "ambient: [1, 1, 1]\n"
        "materials: {red: {ambient: [1, 0, 0]}, green: {ambient: [0, 1, 0]}}\n"
        "objects:\n"
        "  - {type: sphere, center: [0, 0, -3], radius: 1, material: green}\n"
        "  - {type: sphere, center: [0, 0, 0], radius: 1, material: red}\n";
    struct {
        double near, far, rgb[3];
    } cases[] = {
        {0.1, 100, {1, 0, 0}},  /* red in front */
        {9.5, 100, {1, 0, 0}},  /* red cut open: its inside */
        {11.5, 100, {0, 1, 0}}, /* red wholly clipped: green */
        {0.1, 8.5, {0, 0, 0}},  /* both beyond the far plane */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char text[1024];
        snprintf(text, sizeof text, yaml, cases[i].near, cases[i].far);
        struct fixture f;
        fixture_open(&f, text);
        double rgb[3];
        centre_colour(&f, rgb);
        assert_rgb(rgb, cases[i].rgb, 1e-6);
        fixture_close(&f);
    }
}

/* --------------------------------------------------------------- shading */

/* The Phong colour at a point, by hand (phong effect's README). */
static void phong_by_hand(const double p[3], const double n[3], const double eye[3],
                          const double light[3], const double light_color[3],
                          const double scene_ambient[3], const double ka[3], const double kd[3],
                          const double ks[3], double shininess, const double b[3], double a,
                          double out[3])
{
    double L[3], V[3], R[3];
    for (int i = 0; i < 3; i++) {
        L[i] = light[i] - p[i];
        V[i] = eye[i] - p[i];
    }
    normalize(L);
    normalize(V);
    double ndl = dot(n, L);
    for (int i = 0; i < 3; i++)
        R[i] = 2 * ndl * n[i] - L[i];
    double spec = ndl > 0 ? pow(fmax(dot(R, V), 0), shininess) : 0;
    /* The phong effect's default, fixed-function GL_SINGLE_COLOR: the lit
     * colour, specular included, clamped to 1 and then times the texture. */
    for (int i = 0; i < 3; i++)
        out[i] = a * b[i] *
                 fmin(scene_ambient[i] * ka[i] + light_color[i] * kd[i] * fmax(ndl, 0) +
                          light_color[i] * ks[i] * spec,
                      1.0);
}

static const char phong_yaml[] =
    "camera: {position: [0, 0, 10], look_at: [0, 0, 0], near: 0.1, far: 100}\n"
    "ambient: [0.1, 0.2, 0.3]\n"
    "lights: [{position: [5, 5, 10], color: [0.9, 0.8, 0.7]}]\n"
    "textures: {t: {generate: checker}}\n"
    "materials:\n"
    "  m: {ambient: [0.5, 0.6, 0.7], diffuse: [0.6, 0.5, 0.4], specular: [0.3, 0.3, 0.3],\n"
    "      shininess: 10, %s effect: {name: phong, attenuation: 0.5}}\n"
    "objects: [{type: sphere, center: [0, 0, 0], radius: 2, material: m}]\n";

static void test_phong_lit_point(void **state)
{
    char yaml[1024];
    snprintf(yaml, sizeof yaml, phong_yaml, "");
    struct fixture f;
    fixture_open(&f, yaml);
    double rgb[3], want[3];
    const double p[3] = {0, 0, 2}, n[3] = {0, 0, 1}, eye[3] = {0, 0, 10}, light[3] = {5, 5, 10};
    const double lc[3] = {0.9, 0.8, 0.7}, amb[3] = {0.1, 0.2, 0.3}, ka[3] = {0.5, 0.6, 0.7};
    const double kd[3] = {0.6, 0.5, 0.4}, ks[3] = {0.3, 0.3, 0.3}, white[3] = {1, 1, 1};
    phong_by_hand(p, n, eye, light, lc, amb, ka, kd, ks, 10, white, 0.5, want);
    centre_colour(&f, rgb);
    assert_rgb(rgb, want, 1e-6);
    /* Diffuse and highlight matter: ambient alone would be 0.025 in red. */
    assert_true(want[0] > 0.1);
    fixture_close(&f);
}

/* shininess 0 means a highlight of x^0 = 1 wherever the light is in
 * front; a light behind the surface leaves only the ambient term (no
 * highlight through the back). */
static void test_phong_special_cases(void **state)
{
    const char *yaml =
        "camera: {position: [0, 0, 10], look_at: [0, 0, 0], near: 0.1, far: 100}\n"
        "ambient: [0.1, 0.2, 0.3]\n"
        "lights: [{position: %s, color: [0.9, 0.8, 0.7]}]\n"
        "materials:\n"
        "  m: {ambient: [0.5, 0.6, 0.7], diffuse: [0.6, 0.5, 0.4], specular: [0.3, 0.2, 0.1],\n"
        "      shininess: %s}\n"
        "objects: [{type: sphere, center: [0, 0, 0], radius: 2, material: m}]\n";
    char text[1024];
    struct fixture f;
    double rgb[3];
    snprintf(text, sizeof text, yaml, "[0, 8, 2]", "0");
    fixture_open(&f, text);
    centre_colour(&f, rgb);
    /* At (0, 0, 2) with N = +z the light at (0, 8, 2) is exactly grazing
     * (N.L = 0): nothing but ambient. */
    const double ambient[3] = {0.05, 0.12, 0.21};
    assert_rgb(rgb, ambient, 1e-6);
    fixture_close(&f);

    snprintf(text, sizeof text, yaml, "[0, 8, 3]", "0");
    fixture_open(&f, text);
    centre_colour(&f, rgb);
    double L[3] = {0, 8, 1};
    normalize(L);
    double want[3];
    const double lc[3] = {0.9, 0.8, 0.7}, kd[3] = {0.6, 0.5, 0.4}, ks[3] = {0.3, 0.2, 0.1};
    for (int c = 0; c < 3; c++)
        want[c] = ambient[c] + lc[c] * kd[c] * L[2] + lc[c] * ks[c] * 1.0;
    assert_rgb(rgb, want, 1e-6);
    fixture_close(&f);

    snprintf(text, sizeof text, yaml, "[0, 0, -10]", "20");
    fixture_open(&f, text);
    centre_colour(&f, rgb);
    assert_rgb(rgb, ambient, 1e-6);
    fixture_close(&f);
}

/* The texture as GL samples it: at uv (0.25, 0.5) of a 2x2 texture the
 * lookup sits on texel column 0 and halfway between the two rows, so b is
 * the mean of the left column's texels. */
static void test_phong_textured_point(void **state)
{
    char yaml[1024];
    snprintf(yaml, sizeof yaml, phong_yaml, "texture: t,");
    struct fixture f;
    fixture_open(&f, yaml);
    const double texels[] = {1, 0, 0, 0, 1, 0,   /* top row: red, green */
                             0, 0, 1, 1, 1, 1};  /* bottom row: blue, white */
    set_texture(&f, 0, 2, 2, texels);
    double rgb[3], want[3];
    const double p[3] = {0, 0, 2}, n[3] = {0, 0, 1}, eye[3] = {0, 0, 10}, light[3] = {5, 5, 10};
    const double lc[3] = {0.9, 0.8, 0.7}, amb[3] = {0.1, 0.2, 0.3}, ka[3] = {0.5, 0.6, 0.7};
    const double kd[3] = {0.6, 0.5, 0.4}, ks[3] = {0.3, 0.3, 0.3}, b[3] = {0.5, 0, 0.5};
    phong_by_hand(p, n, eye, light, lc, amb, ka, kd, ks, 10, b, 0.5, want);
    centre_colour(&f, rgb);
    assert_rgb(rgb, want, 1e-6);
    fixture_close(&f);
}

/* Texel placement on an unlit quad facing the camera, whose centre pixel
 * sees uv = (c_u, c_v): v = 0 is the image's BOTTOM row, texel centres at
 * (i + 0.5) / W, GL_REPEAT across the edge. */
static void texture_case(const char *quad, const double want[3])
{
    char yaml[1024];
    snprintf(yaml, sizeof yaml,
             "camera: {position: [0, 0, 5], look_at: [0, 0, 0], near: 0.1, far: 100}\n"
             "ambient: [1, 1, 1]\n"
             "textures: {t: {generate: checker}}\n"
             "materials: {m: {ambient: [1, 1, 1], diffuse: [0, 0, 0], texture: t}}\n"
             "objects: [{type: quad, %s, edge_u: [2, 0, 0], edge_v: [0, 2, 0], material: m}]\n",
             quad);
    struct fixture f;
    fixture_open(&f, yaml);
    const double texels[] = {1, 0, 0, 0, 1, 0,   /* top row: red, green */
                             0, 0, 1, 1, 1, 1};  /* bottom row: blue, white */
    set_texture(&f, 0, 2, 2, texels);
    double rgb[3];
    centre_colour(&f, rgb);
    assert_rgb(rgb, want, 1e-6);
    fixture_close(&f);
}

static void test_texture_placement(void **state)
{
    const double blue[3] = {0, 0, 1}, white[3] = {1, 1, 1}, green[3] = {0, 1, 0};
    const double mean[3] = {0.5, 0.5, 0.5}, left_mean[3] = {0.5, 0, 0.5};
    texture_case("corner: [-0.5, -0.5, 0]", blue);   /* uv (0.25, 0.25): bottom left */
    texture_case("corner: [-1.5, -0.5, 0]", white);  /* uv (0.75, 0.25): bottom right */
    texture_case("corner: [-0.5, -0.5, 0], uv_scale: 3", green); /* (0.75, 0.75) repeated */
    /* u = 1 lies between the last column and, wrapped, the first. */
    texture_case("corner: [-1, -1, 0], uv_scale: [2, 1]", mean);
    texture_case("corner: [-0.5, -1, 0]", left_mean); /* (0.25, 0.5): the left column */
}

/* Bump on a floor quad lit from the side: a float normal map texel
 * encoding n = (sin a, 0, cos a) in tangent space tilts the world normal
 * toward +u; with u along +x that is toward +x, with the texture mirrored
 * (uv_scale [-1, 1]) toward -x. Strength 0 is the flat normal: plain Phong
 * (the light is high enough that the self-shadow ramp is 1). */
static const char bump_yaml[] =
    "camera: {position: [0, 6, 0.001], look_at: [0, 0, 0], up: [0, 0, -1], near: 0.1,\n"
    "         far: 100}\n"
    "ambient: [0, 0, 0]\n"
    "lights: [{position: %s, color: [1, 1, 1]}]\n"
    "textures: {n: {generate: bumps_normal}}\n"
    "materials:\n"
    "  m: {ambient: [0, 0, 0], diffuse: [1, 1, 1], specular: [0, 0, 0],\n"
    "      effect: {name: bump, normal_map: n, strength: %g, flip_green: %s}}\n"
    "objects:\n"
    "  - {type: quad, corner: [-2, 0, 2], edge_u: [4, 0, 0], edge_v: [0, 0, -4],\n"
    "     uv_scale: [%g, 1], material: m}\n";

static double bump_value_lit(double strength, const char *flip, double uv_scale,
                             const double n[3], const char *light)
{
    char yaml[1024];
    snprintf(yaml, sizeof yaml, bump_yaml, light, strength, flip, uv_scale);
    struct fixture f;
    fixture_open(&f, yaml);
    const double texel[3] = {0.5 + 0.5 * n[0], 0.5 + 0.5 * n[1], 0.5 + 0.5 * n[2]};
    set_texture(&f, 0, 1, 1, texel);
    double rgb[3];
    centre_colour(&f, rgb);
    fixture_close(&f);
    return rgb[0];
}

static double bump_value(double strength, const char *flip, double uv_scale, const double n[3])
{
    return bump_value_lit(strength, flip, uv_scale, n, "[6, 4, -3]");
}

/* max(N'.L, 0) for the tangent-space normal nt (unit) in the frame T, B
 * = -z, N = +y at the quad's centre, light at (6, 4, -3). */
static double lambert_by_hand(const double nt[3], double tx)
{
    double L[3] = {6, 4, -3};
    normalize(L);
    const double T[3] = {tx, 0, 0}, B[3] = {0, 0, -1}, N[3] = {0, 1, 0};
    double n[3];
    for (int i = 0; i < 3; i++)
        n[i] = nt[0] * T[i] + nt[1] * B[i] + nt[2] * N[i];
    normalize(n);
    return fmax(dot(n, L), 0.0);
}

static void test_bump_tangent_frame(void **state)
{
    double a = 0.5;
    const double tilt_u[3] = {sin(a), 0, cos(a)}, tilt_v[3] = {0, sin(a), cos(a)};
    const double tilt_minus_v[3] = {0, -sin(a), cos(a)}, flat[3] = {0, 0, 1};
    double t2[3] = {2 * sin(a), 0, cos(a)};
    normalize(t2);
    struct {
        double strength;
        const char *flip;
        double uv_scale;
        const double *texel, *expect_nt;
        double tx; /* T = (tx, 0, 0) */
    } cases[] = {
        {0, "false", 1, tilt_u, flat, 1},         /* strength 0: flat */
        {1, "false", 1, tilt_u, tilt_u, 1},       /* toward +u = +x */
        {1, "false", -1, tilt_u, tilt_u, -1},     /* mirrored: +u = -x */
        {1, "false", 1, tilt_v, tilt_v, 1},       /* toward +v = -z */
        {1, "true", 1, tilt_v, tilt_minus_v, 1},  /* DirectX green: -v */
        {2, "false", 1, tilt_u, t2, 1},           /* strength 2 doubles the tilt */
        {1, "false", -1, tilt_v, tilt_v, -1},     /* mirrored: +v still -z */
    };
    double values[7];
    for (int i = 0; i < 7; i++) {
        values[i] = bump_value(cases[i].strength, cases[i].flip, cases[i].uv_scale,
                               cases[i].texel);
        assert_near(values[i], lambert_by_hand(cases[i].expect_nt, cases[i].tx), 1e-6);
    }
    /* The cases really differ. */
    assert_true(fabs(values[1] - values[2]) > 0.3);
    assert_true(fabs(values[3] - values[4]) > 0.3);
    assert_true(fabs(values[0] - values[1]) > 0.1);
    /* A light 2.86 degrees above the floor (L.N = 0.05) counts only
     * 8 L.N = 0.4 of its direct light, however the map tilts the normal
     * toward it (the self-shadow ramp of effects/bump). */
    double L[3] = {20, 1, 0};
    normalize(L);
    double nt[3] = {sin(a), 0, cos(a)};
    double lambert = nt[0] * L[0] + nt[2] * L[1];
    assert_near(bump_value_lit(1, "false", 1, tilt_u, "[20, 1, 0]"), 8 * L[1] * lambert, 1e-6);
}

/* A mirror (r0_override 1 through Schlick: F = 1 at every angle) shows the
 * analytic sky in the reflected direction, times environment_intensity. */
static const char mirror_yaml[] =
    "camera: {position: [0, 3, 6], look_at: [0, 0, 0], near: 0.1, far: 100}\n"
    "environments: {sky: {generate: sky, size: 64}}\n"
    "materials:\n"
    "  m: {diffuse: [0.3, 0.2, 0.1], ior: 1.5, effect: {name: %s, environment: sky%s}}\n"
    "objects:\n"
    "  - {type: quad, corner: [-5, 0, 5], edge_u: [10, 0, 0], edge_v: [0, 0, -10],\n"
    "     normal: [0, %d, 0], material: m}\n";

static void mirror_colour_n(const char *effect, const char *params, int normal_y, double rgb[3],
                            double I[3])
{
    char yaml[1024];
    snprintf(yaml, sizeof yaml, mirror_yaml, effect, params, normal_y);
    struct fixture f;
    fixture_open(&f, yaml);
    centre_colour(&f, rgb);
    fixture_close(&f);
    I[0] = 0;
    I[1] = -3;
    I[2] = -6;
    normalize(I);
}

static void mirror_colour(const char *effect, const char *params, double rgb[3], double I[3])
{
    mirror_colour_n(effect, params, 1, rgb, I);
}

static void test_mirror_reflects_analytic_sky(void **state)
{
    const char *effects[] = {"fresnel", "cubemap"};
    for (int e = 0; e < 2; e++) {
        double rgb[3], I[3], want[3];
        mirror_colour(effects[e], ", r0_override: 1, environment_intensity: 0.5", rgb, I);
        const double R[3] = {I[0], -I[1], I[2]};
        scn_sky_radiance(R, want);
        for (int c = 0; c < 3; c++)
            want[c] *= 0.5;
        assert_rgb(rgb, want, 1e-6);
        assert_true(want[0] + want[1] + want[2] > 0.1);
    }
}

static void test_fresnel_mix(void **state)
{
    double rgb[3], I[3], sky[3], want[3];
    const double kd[3] = {0.3, 0.2, 0.1};
    /* Schlick with R0 from the indices 1 (air) and 1.5. */
    mirror_colour("fresnel", "", rgb, I);
    const double R[3] = {I[0], -I[1], I[2]};
    scn_sky_radiance(R, sky);
    double cos_theta = -I[1];
    double F = scn_schlick(scn_fresnel_r0(1.0, 1.5), cos_theta);
    for (int c = 0; c < 3; c++)
        want[c] = sky[c] * F + kd[c] * (1 - F);
    assert_rgb(rgb, want, 1e-6);
    /* A normal facing away from the viewer is turned toward it: the same. */
    mirror_colour_n("fresnel", "", -1, rgb, I);
    assert_rgb(rgb, want, 1e-6);
    /* The exact equations differ from Schlick at this angle. */
    mirror_colour("fresnel", ", exact: true", rgb, I);
    double Fe = scn_fresnel_exact(1.0, 1.5, cos_theta);
    assert_true(fabs(Fe - F) > 1e-3);
    for (int c = 0; c < 3; c++)
        want[c] = sky[c] * Fe + kd[c] * (1 - Fe);
    assert_rgb(rgb, want, 1e-6);
}

/* The background: the analytic sky along the view direction for a
 * background effect with an environment, its colour (times intensity)
 * without one, the scene's colour otherwise. */
static void test_background(void **state)
{
    const char *head =
        "camera: {position: [0, 0, 0], look_at: [0, 0.3, -1], near: 0.1, far: 100}\n"
        "environments: {sky: {generate: sky}}\n"
        "materials: {m: {}}\n"
        "objects: [{type: sphere, center: [0, 0, 50], radius: 1, material: m}]\n";
    char yaml[1024];
    double rgb[3], want[3];
    struct fixture f;

    snprintf(yaml, sizeof yaml, "%sbackground: {effect: background, environment: sky, "
             "intensity: 0.5}\n", head);
    fixture_open(&f, yaml);
    centre_colour(&f, rgb);
    const double view[3] = {0, 0.3, -1};
    scn_sky_radiance(view, want);
    for (int c = 0; c < 3; c++)
        want[c] *= 0.5;
    assert_rgb(rgb, want, 1e-6);
    fixture_close(&f);

    snprintf(yaml, sizeof yaml, "%sbackground: {effect: background, color: [0.2, 0.4, 0.6], "
             "intensity: 2}\n", head);
    fixture_open(&f, yaml);
    centre_colour(&f, rgb);
    const double twice[3] = {0.4, 0.8, 1.2};
    assert_rgb(rgb, twice, 1e-6);
    fixture_close(&f);

    snprintf(yaml, sizeof yaml, "%sbackground: [0.1, 0.2, 0.3]\n", head);
    fixture_open(&f, yaml);
    centre_colour(&f, rgb);
    const double plain[3] = {0.1, 0.2, 0.3};
    assert_rgb(rgb, plain, 1e-6);
    fixture_close(&f);
}

/* ------------------------------------------------- unsupported, bad input */

static void test_water_is_reported_and_skipped(void **state)
{
    struct fixture f;
    fixture_open(&f, WHITE_SCENE_HEAD
                 "objects:\n"
                 "  - {type: water, position: [0, 0, 2], scale: [3, 1, 3], material: white,\n"
                 "     resolution: [8, 8]}\n"
                 "  - {type: sphere, radius: 1, material: white}\n");
    struct scn_image img;
    struct bench_reference_info info;
    memset(&info, 0x5a, sizeof info);
    render(&f, 40, 30, 1, &img, &info);
    assert_int_equal(info.unsupported_objects, 1);
    assert_non_null(strstr(info.unsupported, "water"));
    assert_true(info.seconds >= 0 && info.seconds < 60);
    /* The sphere behind the water is still drawn. */
    assert_true(img.pixelsf[4 * (15 * 40 + 20)] == 1.0f);
    scn_image_free(&img);

    render(&f, 4, 4, 1, &img, &info);
    scn_image_free(&img);
    fixture_close(&f);

    fixture_open(&f, WHITE_SCENE_HEAD "objects: [{type: sphere, radius: 1, material: white}]\n");
    render(&f, 4, 4, 1, &img, &info);
    assert_int_equal(info.unsupported_objects, 0);
    assert_string_equal(info.unsupported, "");
    scn_image_free(&img);
    fixture_close(&f);
}

static void test_bad_arguments(void **state)
{
    struct fixture f;
    fixture_open(&f, WHITE_SCENE_HEAD "objects: [{type: sphere, radius: 1, material: white}]\n");
    struct scn_image img = {.width = 77};
    struct scn_error err = {{0}};
    const struct {
        int w, h, n;
        const char *text;
    } bad[] = {
        {0, 10, 1, "image size 0x10"},     {10, -1, 1, "image size 10x-1"},
        {16385, 10, 1, "image size"},      {10, 10, 0, "0 samples per axis"},
        {10, 10, 65, "65 samples per axis"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        err.message[0] = '\0';
        assert_int_equal(bench_reference_render(f.scene, &f.plan, &f.assets, bad[i].w, bad[i].h,
                                              bad[i].n, &img, NULL, &err),
                         -1);
        if (!strstr(err.message, bad[i].text))
            fail_msg("message '%s' lacks '%s'", err.message, bad[i].text);
        assert_int_equal(img.width, 77); /* untouched */
    }
    assert_int_equal(bench_reference_render(NULL, &f.plan, &f.assets, 4, 4, 1, &img, NULL, &err),
                     -1);
    assert_int_equal(bench_reference_render(f.scene, &f.plan, NULL, 4, 4, 1, &img, NULL, &err), -1);
    assert_int_equal(img.width, 77);
    fixture_close(&f);
}

/* A texture the plan uses but the assets lack is refused before any work. */
static void test_missing_texture_refused(void **state)
{
    char yaml[1024];
    snprintf(yaml, sizeof yaml, phong_yaml, "texture: t,");
    struct fixture f;
    fixture_open(&f, yaml);
    scn_image_free(&f.assets.textures[0]);
    struct scn_image img = {.width = 77};
    struct scn_error err = {{0}};
    assert_int_equal(bench_reference_render(f.scene, &f.plan, &f.assets, 4, 4, 1, &img, NULL, &err),
                     -1);
    assert_non_null(strstr(err.message, "texture 't' is not loaded"));
    assert_int_equal(img.width, 77);
    fixture_close(&f);
}

/* The camera ray: the pixel centre of a 1x1 image is the view axis, and a
 * corner of the image is at the field of view's edge. */
static void test_camera_ray(void **state)
{
    struct scn_camera cam = {.position = {1, 2, 3}, .look_at = {1, 2, -7}, .up = {0, 1, 0},
                             .fov_degrees = 60, .near_plane = 0.1, .far_plane = 100};
    struct scn_view_matrices v;
    scn_camera_matrices(&cam, 2.0, &v);
    double o[3], d[3];
    bench_reference_camera_ray(&v, 1, 1, 0.5, 0.5, o, d);
    assert_near(o[0], 1, 1e-12);
    assert_near(o[2], 3, 1e-12);
    assert_near(d[0], 0, 1e-12);
    assert_near(d[1], 0, 1e-12);
    assert_near(d[2], -1, 1e-12);
    /* Top-left corner of a 200x100 image: up (y = 0 is the top) and left. */
    bench_reference_camera_ray(&v, 200, 100, 0, 0, o, d);
    double t = tan(30.0 * PI / 180.0);
    assert_near(d[0], -2.0 * t, 1e-12);
    assert_near(d[1], t, 1e-12);
    assert_near(d[2], -1, 1e-12);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sphere_silhouette_area),
        cmocka_unit_test(test_mirrored_sphere_silhouette_area),
        cmocka_unit_test(test_ellipsoid_silhouette_area),
        cmocka_unit_test(test_image_orientation),
        cmocka_unit_test(test_pixel_box_filter),
        cmocka_unit_test(test_sphere_uv_known_points),
        cmocka_unit_test(test_intersect_sphere_points),
        cmocka_unit_test(test_intersect_triangle_interpolates),
        cmocka_unit_test(test_depth_order_and_clipping),
        cmocka_unit_test(test_phong_lit_point),
        cmocka_unit_test(test_phong_special_cases),
        cmocka_unit_test(test_phong_textured_point),
        cmocka_unit_test(test_texture_placement),
        cmocka_unit_test(test_bump_tangent_frame),
        cmocka_unit_test(test_mirror_reflects_analytic_sky),
        cmocka_unit_test(test_fresnel_mix),
        cmocka_unit_test(test_background),
        cmocka_unit_test(test_water_is_reported_and_skipped),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_missing_texture_refused),
        cmocka_unit_test(test_camera_ray),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
