/* test_latlong_poles.c -- a sphere's lat/long texture repeats in u and
 * clamps in v, so neither pole filters in the other pole's colour, while
 * the same texture on a quad still repeats in both.
 *
 * The test makes its own texture: the rows with v < 1/4 (the south pole's
 * cap: docs/spec.md §2 mapping puts v = 0 at n = (0, -1, 0)) red, the rows
 * with v > 3/4 (the north cap) blue, green between. Red and blue touch
 * nowhere in the image except across its top and bottom edges, so a pixel
 * with both red and blue in it can only come from a filter wrapping v
 * around: at the north pole the bottom row blended into the top one, or
 * the other way at the south pole. Each sphere is drawn with ambient light
 * only (scene ambient 1, material ambient 1, no light), so a pixel is the
 * filtered texel itself. Asserted:
 *   - seen from above and from below (mesh, impostor, an anisotropic
 *     filter, a mirrored ellipsoid, the CPU reference), no pixel has red and
 *     blue both above BLEED (2/255), and each view does show its pole's
 *     colour. That needs the clamp in v and also a limit on the mip level:
 *     the longitude's derivative is unbounded at a pole, and the 1x1 level
 *     (the whole map's average, 0.25 red and 0.25 blue here) showed on a
 *     few pixels of each pole until the sampler stopped at the two-row
 *     level;
 *   - a quad with v from 0 to 2 (uv_scale [1, 2]) beside the sphere, with
 *     the same texture, shows red and blue in equal shares (repeat in v),
 *     not a blue half (what clamping would give).
 * It can fail: with the texture's own GL_REPEAT in v on spheres (the code
 * before the lat/long sampler; llvmpipe) the north cap had 52 pixels with
 * red up to 0.486 (mesh), 46 up to 0.392 (impostor), 50 up to 0.400
 * (ellipsoid); the impostor without scn_impostor_limit_footprint had 3
 * pole pixels of the 1x1 level (red 0.251).
 *
 * Needs the scene binary (SCENE_TEST_BIN, else SCENE_BIN, else
 * build/bin/scene) and image_oiio.so (SCENE_MODULE_DIR, else
 * build/lib/scene/modules); run from the repository root, as make does.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dirent.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "camera.h"
#include "error.h"
#include "image.h"
#include "reference.h"
#include "scene.h"
#include "scratch.h"

#define TEX_W 64
#define TEX_H 32
/* Red and blue both above this in one pixel: a pole's bleed. */
#define BLEED (2.0 / 255.0)

static char tmpdir[256];
static const char *scene_bin;



/* The two-pole texture: memory rows are top first, and the top row is
 * v = 1 (image.h). */
static int write_pole_texture(const char *path)
{
    struct scn_image img;
    struct scn_error err;
    if (scn_image_alloc(&img, TEX_W, TEX_H, false, &err) != 0) {
        fprintf(stderr, "test_latlong_poles: %s\n", err.message);
        return -1;
    }
    for (int y = 0; y < TEX_H; y++) {
        double v = 1.0 - (y + 0.5) / TEX_H;
        uint8_t r = v < 0.25 ? 255 : 0, g = v >= 0.25 && v <= 0.75 ? 255 : 0,
                b = v > 0.75 ? 255 : 0;
        for (int x = 0; x < TEX_W; x++) {
            uint8_t *p = img.pixels8 + 4 * ((size_t)y * TEX_W + (size_t)x);
            p[0] = r;
            p[1] = g;
            p[2] = b;
            p[3] = 255;
        }
    }
    int rc = scn_image_write(path, &img, &err);
    if (rc != 0)
        fprintf(stderr, "test_latlong_poles: writing %s: %s\n", path, err.message);
    scn_image_free(&img);
    return rc;
}

struct counts {
    long cap;          /* sphere pixels inside the pole cap in view */
    long bleed;        /* of those, pixels with the other pole's colour above BLEED */
    double worst;      /* the largest such value */
    int worst_x, worst_y;
    long own;          /* cap pixels mostly the cap's own colour */
    long red, blue;    /* quad pixels mostly red, mostly blue */
};

/* Which pixel centres see the sphere (object 0) inside its pole cap: the
 * ray of core/geom/camera.c's matrices against the exact (scaled) sphere, the
 * hit's texture v beyond CAP_V from the equator. The cap stays clear of
 * the equator, where coarse mip levels legitimately mix the bands. */
#define CAP_V 0.2
static void count(const struct scene *scene, const struct scn_image *img, bool north,
                  struct counts *c)
{
    memset(c, 0, sizeof *c);
    struct scn_view_matrices view;
    scn_camera_matrices(&scene->camera, (double)img->width / img->height, &view);
    for (int y = 0; y < img->height; y++)
        for (int x = 0; x < img->width; x++) {
            const float *p = img->pixelsf + 4 * ((size_t)y * (size_t)img->width + (size_t)x);
            double origin[3], dir[3];
            bench_reference_camera_ray(&view, img->width, img->height, x + 0.5, y + 0.5, origin,
                                     dir);
            struct bench_reference_hit hit;
            if (!bench_reference_intersect(scene, origin, dir, 0.0, 1e9, &hit))
                continue;
            if (hit.object == 1) {
                if (p[0] > 0.5 && p[1] < 0.5 && p[2] < 0.5)
                    c->red++;
                if (p[2] > 0.5 && p[0] < 0.5 && p[1] < 0.5)
                    c->blue++;
                continue;
            }
            bool in_cap = north ? hit.uv[1] > 1.0 - CAP_V : hit.uv[1] < CAP_V;
            if (!in_cap)
                continue;
            c->cap++;
            double other = north ? p[0] : p[2], own = north ? p[2] : p[0];
            if (other > BLEED)
                c->bleed++;
            if (other > c->worst) {
                c->worst = other;
                c->worst_x = x;
                c->worst_y = y;
            }
            if (own > 0.5)
                c->own++;
        }
}

/* The scene of a 320x160 picture: on the left a sphere (scale `scale`)
 * seen from `camera_y` above or below, on the right a quad with v over
 * [0, 2]; `quality` is the text of the scene's quality section ("" for
 * none). */
static void scene_text(double camera_y, const char *scale, const char *quality, char *text,
                       size_t size)
{
    char quality_section[256] = "";
    if (*quality)
        snprintf(quality_section, sizeof quality_section, ",\n  \"quality\": { %s }", quality);
    snprintf(text, size,
             "{\n"
             "  \"camera\": { \"position\": [0, %g, 6], \"look_at\": [0, 0, 0],\n"
             "              \"up\": [0, 1, 0], \"fov\": 50 },\n"
             "  \"image\": { \"width\": 320, \"height\": 160 },\n"
             "  \"ambient\": [1, 1, 1],\n"
             "  \"textures\": { \"poles\": \"poles.png\" },\n"
             "  \"materials\": { \"m\": { \"ambient\": [1, 1, 1], \"diffuse\": [0, 0, 0],\n"
             "                          \"specular\": [0, 0, 0], \"texture\": \"poles\" } },\n"
             "  \"objects\": [\n"
             "    { \"type\": \"sphere\", \"center\": [-1.6, 0, 0], \"radius\": 1.3,\n"
             "      \"scale\": %s, \"material\": \"m\" },\n"
             "    { \"type\": \"quad\", \"corner\": [0.5, -1.5, 0], \"edge_u\": [2.6, 0, 0],\n"
             "      \"edge_v\": [0, 3, 0], \"uv_scale\": [1, 2], \"material\": \"m\" } ]%s\n"
             "}\n",
             camera_y, scale, quality_section);
}

/* The GPU configurations, each seen from both poles. They are rendered
 * once, in setup, by one batch (`scene render a.json b.json ... --float
 * --format exr -o DIR/`: one process loading the image module once, each
 * scene drawn as a render of its own would be), so the quality settings
 * are the scenes' own. The CPU reference (test_reference) is its own
 * command. */
struct config {
    const char *tag, *scale, *quality;
};
static const struct config CONFIGS[] = {
    {"mesh", "[1, 1, 1]", ""},
    {"impostor", "[1, 1, 1]", "\"sphere_impostor\": true"},
    {"anisotropic", "[1, 1, 1]", "\"filter\": \"anisotropic\", \"anisotropy\": 16"},
    {"ellipsoid", "[-1, 0.6, 1]", ""},
};
#define CONFIG_COUNT (sizeof CONFIGS / sizeof CONFIGS[0])

static void side_name(const char *tag, bool north, char *name, size_t size)
{
    snprintf(name, size, "%s_%s", tag, north ? "north" : "south");
}

/* Writes every configuration's two scenes and renders them all; 0 on
 * success. */
static int render_all(void)
{
    char cmd[4096], log_path[320];
    snprintf(log_path, sizeof log_path, "%s/batch.log", tmpdir);
    int n = snprintf(cmd, sizeof cmd, "'%s' render", scene_bin);
    for (size_t k = 0; k < CONFIG_COUNT; k++)
        for (int side = 0; side < 2; side++) {
            char text[4096], name[64], path[400];
            side_name(CONFIGS[k].tag, side == 0, name, sizeof name);
            scene_text(side == 0 ? 5.0 : -5.0, CONFIGS[k].scale, CONFIGS[k].quality, text,
                       sizeof text);
            snprintf(path, sizeof path, "%s/%s.json", tmpdir, name);
            FILE *f = fopen(path, "w");
            if (!f || fputs(text, f) == EOF || fclose(f) != 0) {
                fprintf(stderr, "test_latlong_poles: cannot write %s\n", path);
                return -1;
            }
            n += snprintf(cmd + n, sizeof cmd - (size_t)n, " '%s'", path);
        }
    snprintf(cmd + n, sizeof cmd - (size_t)n, " --float --format exr -q -o '%s/out/' >'%s' 2>&1",
             tmpdir, log_path);
    int status = system(cmd);
    if (status != 0) {
        fprintf(stderr, "test_latlong_poles: `%s` failed (status %d):\n", cmd, status);
        FILE *f = fopen(log_path, "r");
        char line[1024];
        while (f && fgets(line, sizeof line, f))
            fprintf(stderr, "  | %s", line);
        if (f)
            fclose(f);
        return -1;
    }
    return 0;
}

/* One side's picture, and its parsed scene: from the batch, or (reference)
 * ray-traced now by `scene reference OPTIONS`. */
static void render(const char *name, double camera_y, const struct config *config,
                   const char *options, bool reference, struct scn_image *img,
                   struct scene **scene)
{
    char text[4096], scene_path[320], out_path[320], log_path[320], cmd[2048];
    scene_text(camera_y, config->scale, config->quality, text, sizeof text);
    struct scn_error err;
    if (scn_scene_parse(text, strlen(text), name, tmpdir, NULL, 0, scene, &err) != 0)
        fail_msg("%s: the test scene does not parse: %s", name, err.message);
    if (reference) {
        snprintf(scene_path, sizeof scene_path, "%s/%s.json", tmpdir, name);
        snprintf(out_path, sizeof out_path, "%s/%s.exr", tmpdir, name);
        snprintf(log_path, sizeof log_path, "%s/%s.log", tmpdir, name);
        scratch_write_text(scene_path, text);
        snprintf(cmd, sizeof cmd, "'%s' reference '%s' -o '%s' %s >'%s' 2>&1", scene_bin,
                 scene_path, out_path, options, log_path);
        int status = system(cmd);
        if (status != 0)
            fail_msg("%s: `%s` failed (status %d)", name, cmd, status);
    } else {
        snprintf(out_path, sizeof out_path, "%s/out/%s.exr", tmpdir, name);
    }
    if (scn_image_read(out_path, true, 0, img, &err) != 0)
        fail_msg("%s: reading %s: %s", name, out_path, err.message);
    assert_int_equal(img->width, 320);
    assert_int_equal(img->height, 160);
}

/* Both poles of one configuration: no bleed in the sphere's pole cap, which
 * shows its own colour; the quad repeats. */
static void check_poles(const struct config *config, const char *options, bool reference)
{
    for (int side = 0; side < 2; side++) {
        bool north = side == 0;
        char name[64];
        side_name(reference ? "reference" : config->tag, north, name, sizeof name);
        struct scn_image img;
        struct scene *scene = NULL;
        render(name, north ? 5.0 : -5.0, config, options, reference, &img, &scene);
        struct counts c;
        count(scene, &img, north, &c);
        print_message("%-20s cap: %ld pixels, %ld of its own colour, %ld with the other "
                      "pole's (worst %.3f at (%d, %d)); quad: %ld red, %ld blue\n",
                      name, c.cap, c.own, c.bleed, c.worst, c.worst_x, c.worst_y, c.red,
                      c.blue);
        assert_int_equal(c.bleed, 0);
        /* The cap is in view, and (nearly all) of its own colour. */
        assert_true(c.cap > 500);
        assert_true(c.own > c.cap * 9 / 10);
        /* Repeat in v on the quad: two red and two blue bands of equal
         * height in v (their screen areas differ by perspective: within
         * 0.6-1.6 here); clamped, v in [1, 2] would be all blue, 1 : 5. */
        assert_true(c.red > 500 && c.blue > 500);
        double ratio = (double)c.red / (double)c.blue;
        assert_true(ratio > 0.6 && ratio < 1.6);
        scn_image_free(&img);
        scn_scene_free(scene);
    }
}

static void test_mesh(void **state)
{
    (void)state;
    check_poles(&CONFIGS[0], "", false);
}

static void test_impostor(void **state)
{
    (void)state;
    check_poles(&CONFIGS[1], "", false);
}

static void test_anisotropic(void **state)
{
    (void)state;
    check_poles(&CONFIGS[2], "", false);
}

static void test_mirrored_ellipsoid(void **state)
{
    (void)state;
    check_poles(&CONFIGS[3], "", false);
}

static void test_reference(void **state)
{
    (void)state;
    /* The mirrored ellipsoid, ray-traced. */
    check_poles(&CONFIGS[3], "--samples 2", true);
}

static int setup(void **state)
{
    (void)state;
    setenv("SCENE_MODULE_DIR", "build/lib/scene/modules", 0);
    scene_bin = getenv("SCENE_TEST_BIN");
    if (!scene_bin || !*scene_bin)
        scene_bin = getenv("SCENE_BIN");
    if (!scene_bin || !*scene_bin)
        scene_bin = "build/bin/scene";
    if (strchr(scene_bin, '\'') || access(scene_bin, X_OK) != 0) {
        fprintf(stderr, "test_latlong_poles: no scene binary at '%s' (build it, or set "
                        "SCENE_TEST_BIN)\n", scene_bin);
        return -1;
    }
    snprintf(tmpdir, sizeof tmpdir, "/tmp/scn_test_poles_XXXXXX");
    if (!mkdtemp(tmpdir))
        return -1;
    char path[320];
    snprintf(path, sizeof path, "%s/poles.png", tmpdir);
    if (write_pole_texture(path) != 0)
        return -1;
    /* cmocka runs no teardown after a failed setup: clean up here. */
    snprintf(path, sizeof path, "%s/out", tmpdir);
    if (mkdir(path, 0700) != 0 || render_all() != 0) {
        scratch_remove_tree(tmpdir);
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    if (!getenv("SCENE_TEST_KEEP"))
        scratch_remove_tree(tmpdir);
    else
        fprintf(stderr, "test_latlong_poles: kept %s\n", tmpdir);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mesh),
        cmocka_unit_test(test_impostor),
        cmocka_unit_test(test_anisotropic),
        cmocka_unit_test(test_mirrored_ellipsoid),
        cmocka_unit_test(test_reference),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
