/* test_spheremap_identity.c -- the sphere-map convention of docs/spec.md §5 and
 * GL_SPHERE_MAP, checked on pictures rather than on our own formulas:
 *
 *  1. The mirror-ball identity. A perfect mirror ball (fresnel,
 *     r0_override 1) seen head-on by a nearly orthographic camera shows the
 *     sphere-map image itself: the ball's point at disc coordinates (a, b)
 *     (in units of its radius, +x right, +y up on screen) shows the map at
 *     u = (a + 1)/2, v = (b + 1)/2. That is what every downloadable sphere
 *     map is made for. The map is texgen's "spheremap_probe" (quadrants of
 *     four colours, rings, two markers: a flip or a rotation shows), read
 *     from a PNG file as a user's probe would be. The render is compared
 *     with the map resampled to the ball's disc (a box filter over each
 *     pixel, 4x4 bilinear samples of the full-resolution map), and with
 *     the same resampling mirrored left-right and turned half a turn, which
 *     must score far lower (the test can fail). The CPU reference
 *     (`scene reference`) must pass the same test.
 *  2. A generated sky's sphere map, baked for the scene's camera, shows the
 *     same world as the cube map of the same sky: the same mirror ball
 *     drawn by fresnel (sphere map) and by cubemap (cube map) from an
 *     oblique, rolled camera, compared where the sphere map is well
 *     sampled (reflections within 120 degrees of the map's centre).
 *  3. The re-bake of `scene view`: a generated sphere map drawn from
 *     another camera than its bake is still right (the lookup rotates into
 *     the bake's frame), and after scn_renderer_follow_camera the frame is
 *     byte for byte the one of a scene whose own camera is that one.
 *
 * Thresholds (measured on llvmpipe, Mesa 22.3): the identity scored
 * 12.1 dB with the old convention (the map's centre was the world's
 * zenith) and 50.6 dB with the eye-space one, mirrored 7.2 dB and turned
 * 8.3 dB; the CPU reference 64.5 dB (exact spheres, 16 samples a pixel).
 * Both must reach IDENTITY_MIN_DB, and the mirrored and turned pictures
 * stay at least ORIENTATION_GAP_DB below. The generated sky's
 * sphere map against its cube map gives 33.3 dB where well sampled (30.3
 * with the old zenith-centred bake); what remains is the two maps'
 * different sampling of the sky's hard edges (sun, blocks, ground lines).
 * Drawn from another camera than its bake, the map scores 29.1 dB against
 * the re-baked frame (a lookup in the wrong frame gave 14 to 19 dB while
 * this test was written: the map looked up in the wrong frame).
 *
 * Needs the scene binary (SCENE_TEST_BIN, else SCENE_BIN, else
 * build/bin/scene), the OSMesa backend and image_oiio.so (SCENE_MODULE_DIR,
 * else build/lib/scene/modules); run from the repository root, as make
 * does.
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
#include "optics.h"
#include "render.h"
#include "scene.h"
#include "session.h"
#include "texgen.h"
#include "scratch.h"

#define PI 3.14159265358979323846

#define IDENTITY_MIN_DB 35.0
#define ORIENTATION_GAP_DB 15.0
#define SKY_MIN_DB 30.0
#define REBAKE_STALE_MIN_DB 25.0

/* The identity scene: a unit ball 1000 units away, the frame 1.05 radii
 * tall, so the ball fills it and rays differ from parallel by 1e-3 rad. */
#define ID_SIZE 256
#define ID_DISTANCE 1000.0
#define ID_HALF_HEIGHT 1.05
/* Pixels whose box lies within this disc radius are compared: off the
 * silhouette, where the tessellated outline and the map's rim compression
 * decide (the last 3 %). */
#define ID_MAX_RADIUS 0.95

static char tmpdir[256];
static const char *scene_bin;
/* Sections 1 and 2's pictures (render_pictures): the probe as written to
 * probe.png, and the identity, sky_fresnel and sky_cubemap renders. */
static struct scn_image probe_image;
static struct scn_image batch_pictures[3];
static bool batch_rendered;
static void render_pictures(void);

/* ------------------------------------------------------------- helpers */




/* Render scene text `text` (saved as tag.json) to a float picture with
 * `scene COMMAND` (render, or reference: the CPU reference). */
static void render_with(const char *command, const char *tag, const char *text,
                        struct scn_image *img)
{
    char scene_path[320], out_path[320], log_path[320], cmd[1200];
    snprintf(scene_path, sizeof scene_path, "%s/%s.json", tmpdir, tag);
    snprintf(out_path, sizeof out_path, "%s/%s.exr", tmpdir, tag);
    snprintf(log_path, sizeof log_path, "%s/%s.log", tmpdir, tag);
    scratch_write_text(scene_path, text);
    snprintf(cmd, sizeof cmd, "'%s' %s '%s'%s -o '%s' >'%s' 2>&1", scene_bin, command,
             scene_path, strcmp(command, "render") == 0 ? " --float" : "", out_path, log_path);
    int status = system(cmd);
    if (status != 0) {
        print_message("%s: `%s` failed (status %d):\n", tag, cmd, status);
        scratch_print_file(log_path);
        fail_msg("%s: render failed", tag);
    }
    struct scn_error err;
    if (scn_image_read(out_path, true, 0, img, &err) != 0)
        fail_msg("%s: reading %s: %s", tag, out_path, err.message);
}

/* Scenes (saved as TAG.json) rendered by one batch, `scene render a.json
 * b.json ... --float --format exr -o DIR/` (one process loading the image
 * module once, each scene drawn as a render of its own would be), into
 * float pictures. */
#define BATCH_MAX 3
static void render_batch(int n, const char *const tags[], const char *const texts[],
                         struct scn_image imgs[])
{
    char scene_paths[BATCH_MAX][320], out_dir[320], log_path[320], cmd[2400];
    snprintf(out_dir, sizeof out_dir, "%s/%s_batch", tmpdir, tags[0]);
    snprintf(log_path, sizeof log_path, "%s/%s_batch.log", tmpdir, tags[0]);
    if (n > BATCH_MAX || mkdir(out_dir, 0700) != 0)
        fail_msg("cannot make %s", out_dir);
    int len = snprintf(cmd, sizeof cmd, "'%s' render", scene_bin);
    for (int k = 0; k < n; k++) {
        snprintf(scene_paths[k], sizeof scene_paths[k], "%s/%s.json", tmpdir, tags[k]);
        scratch_write_text(scene_paths[k], texts[k]);
        len += snprintf(cmd + len, sizeof cmd - (size_t)len, " '%s'", scene_paths[k]);
    }
    /* --compression 0: uncompressed EXR, the same half values as ZIP's
     * (lossless either way), without zlib's time on both sides. */
    snprintf(cmd + len, sizeof cmd - (size_t)len,
             " --float --format exr --compression 0 -q -o '%s/' >'%s' 2>&1",
             out_dir, log_path);
    int status = system(cmd);
    if (status != 0) {
        print_message("`%s` failed (status %d):\n", cmd, status);
        scratch_print_file(log_path);
        fail_msg("%s ...: render failed", tags[0]);
    }
    for (int k = 0; k < n; k++) {
        char out_path[700];
        struct scn_error err;
        snprintf(out_path, sizeof out_path, "%s/%s.exr", out_dir, tags[k]);
        if (scn_image_read(out_path, true, 0, &imgs[k], &err) != 0)
            fail_msg("%s: reading %s: %s", tags[k], out_path, err.message);
    }
}

/* Bilinear lookup of an 8-bit image at (u, v), GL's rules: texel centres at
 * (i + 0.5)/W, v = 0 the bottom row (rows top first in memory), clamp to
 * edge. */
static void sample_uv(const struct scn_image *img, double u, double v, double rgb[3])
{
    int w = img->width, h = img->height;
    double x = u * w - 0.5, y = v * h - 0.5;
    double x0f = floor(x), y0f = floor(y);
    double fx = x - x0f, fy = y - y0f;
    int xs[2] = {(int)x0f, (int)x0f + 1}, ys[2] = {(int)y0f, (int)y0f + 1};
    for (int k = 0; k < 2; k++) {
        xs[k] = xs[k] < 0 ? 0 : xs[k] > w - 1 ? w - 1 : xs[k];
        ys[k] = ys[k] < 0 ? 0 : ys[k] > h - 1 ? h - 1 : ys[k];
    }
    double wx[2] = {1 - fx, fx}, wy[2] = {1 - fy, fy};
    rgb[0] = rgb[1] = rgb[2] = 0;
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) {
            size_t row = (size_t)(h - 1 - ys[j]);
            const uint8_t *px = img->pixels8 + 4 * (row * (size_t)w + (size_t)xs[i]);
            for (int c = 0; c < 3; c++)
                rgb[c] += wx[i] * wy[j] * px[c] / 255.0;
        }
}

static double psnr(double sum_sq, long samples)
{
    return samples > 0 ? 10.0 * log10((double)samples / fmax(sum_sq, 1e-30)) : 0.0;
}

static int setup(void **state)
{
    (void)state;
    scene_bin = getenv("SCENE_TEST_BIN");
    if (!scene_bin)
        scene_bin = getenv("SCENE_BIN");
    if (!scene_bin)
        scene_bin = "build/bin/scene";
    snprintf(tmpdir, sizeof tmpdir, "/tmp/scene-spheremap-identity-XXXXXX");
    if (!mkdtemp(tmpdir))
        return -1;
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    scn_image_free(&probe_image);
    for (int k = 0; k < 3; k++)
        scn_image_free(&batch_pictures[k]);
    scratch_remove_tree(tmpdir);
    return 0;
}

/* ------------------------------------------- 1. the mirror-ball identity */

/* How the expected picture reads the map: as it is, mirrored left-right,
 * or turned half a turn (the two mistakes a convention can make). */
enum reading { AS_IS, MIRRORED, TURNED };

/* PSNR of a render of the identity scene against the probe resampled to
 * the ball's disc, read as it is, mirrored and turned (db[reading]);
 * returns the number of pixels compared. */
static long identity_psnr(const struct scn_image *img, const struct scn_image *probe,
                          double db[3])
{
    /* Disc coordinates of a point of the image: the nearly parallel rays
     * meet the ball where its disc, seen head-on, is (a, b) = screen
     * position / radius. */
    const double to_disc = ID_HALF_HEIGHT * 2.0 / ID_SIZE; /* disc units per pixel */
    double sum_sq[3] = {0, 0, 0};
    long samples = 0;
    const int n = 4;
    for (int y = 0; y < ID_SIZE; y++)
        for (int x = 0; x < ID_SIZE; x++) {
            double ca = (x + 0.5 - 0.5 * ID_SIZE) * to_disc;
            double cb = (0.5 * ID_SIZE - y - 0.5) * to_disc;
            double corner = hypot(fabs(ca) + 0.5 * to_disc, fabs(cb) + 0.5 * to_disc);
            if (corner > ID_MAX_RADIUS)
                continue;
            const float *px = img->pixelsf + 4 * ((size_t)y * ID_SIZE + (size_t)x);
            for (int r = 0; r < 3; r++) {
                double want[3] = {0, 0, 0};
                for (int j = 0; j < n; j++)
                    for (int i = 0; i < n; i++) {
                        double a = ca + ((i + 0.5) / n - 0.5) * to_disc;
                        double b = cb + ((j + 0.5) / n - 0.5) * to_disc;
                        if (r == MIRRORED)
                            a = -a;
                        else if (r == TURNED) {
                            a = -a;
                            b = -b;
                        }
                        double rgb[3];
                        sample_uv(probe, 0.5 * (a + 1.0), 0.5 * (b + 1.0), rgb);
                        for (int c = 0; c < 3; c++)
                            want[c] += rgb[c] / (n * n);
                    }
                for (int c = 0; c < 3; c++) {
                    if (!isfinite(px[c]))
                        fail_msg("identity: pixel (%d, %d) is not finite", x, y);
                    double e = (double)px[c] - want[c];
                    sum_sq[r] += e * e;
                }
            }
            samples += 3;
        }
    for (int r = 0; r < 3; r++)
        db[r] = psnr(sum_sq[r], samples);
    return samples / 3;
}

/* The identity scene's text. */
static void identity_scene(char *text, size_t size)
{
    double fov = 2.0 * atan(ID_HALF_HEIGHT / ID_DISTANCE) * 180.0 / PI;
    snprintf(text, size,
             "{\n"
             "  \"camera\": { \"position\": [0, 0, %.17g], \"look_at\": [0, 0, 0],\n"
             "              \"up\": [0, 1, 0], \"fov\": %.17g, \"near\": %.17g,"
             " \"far\": %.17g },\n"
             "  \"image\": { \"width\": %d, \"height\": %d },\n"
             "  \"environments\": { \"probe\": { \"spheremap\": \"probe.png\" } },\n"
             "  \"materials\": { \"mirror\": { \"effect\": { \"name\": \"fresnel\",\n"
             "    \"environment\": \"probe\", \"r0_override\": 1 } } },\n"
             "  \"objects\": [ { \"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1,\n"
             "                  \"material\": \"mirror\" } ],\n"
             "  \"quality\": { \"sphere_slices\": 512, \"sphere_stacks\": 256, \"msaa\": 0,\n"
             "               \"filter\": \"trilinear\" }\n"
             "}\n",
             ID_DISTANCE, fov, ID_DISTANCE - 2.0, ID_DISTANCE + 2.0, ID_SIZE, ID_SIZE);
}

static void test_mirror_ball_identity(void **state)
{
    (void)state;
    render_pictures();
    char text[2048];
    identity_scene(text, sizeof text);
    const struct scn_image img = batch_pictures[0];
    assert_int_equal(img.width, ID_SIZE);
    assert_int_equal(img.height, ID_SIZE);

    double db[3];
    long samples = identity_psnr(&img, &probe_image, db);
    double as_is = db[AS_IS], mirrored = db[MIRRORED], turned = db[TURNED];
    print_message("mirror-ball identity (%ld pixels): %.2f dB; mirrored %.2f dB, turned %.2f dB"
                  " (need >= %.0f dB, orientation gap >= %.0f dB)\n",
                  samples, as_is, mirrored, turned, IDENTITY_MIN_DB, ORIENTATION_GAP_DB);
    assert_true(samples > 40000);
    assert_true(as_is >= IDENTITY_MIN_DB);
    assert_true(mirrored <= as_is - ORIENTATION_GAP_DB);
    assert_true(turned <= as_is - ORIENTATION_GAP_DB);

    /* The CPU reference (scene reference) reads the map the same way. */
    struct scn_image ref;
    render_with("reference", "identity_reference", text, &ref);
    double ref_db[3];
    long ref_samples = identity_psnr(&ref, &probe_image, ref_db);
    print_message("the CPU reference: %.2f dB; mirrored %.2f dB, turned %.2f dB\n",
                  ref_db[AS_IS], ref_db[MIRRORED], ref_db[TURNED]);
    assert_true(ref_samples > 40000);
    assert_true(ref_db[AS_IS] >= IDENTITY_MIN_DB);
    assert_true(ref_db[MIRRORED] <= ref_db[AS_IS] - ORIENTATION_GAP_DB);
    scn_image_free(&ref);
}

/* ------------------------------- 2. a generated sky: sphere map vs cube map */

#define SKY_SIZE 320

static void sky_scene(const char *effect, int env_size, char *out, size_t size)
{
    /* Oblique and rolled (up tilted toward +x): a bake in the wrong frame,
     * or a transposed rotation, shows. */
    snprintf(out, size,
             "{\n"
             "  \"camera\": { \"position\": [4, 3, 9], \"look_at\": [0, 0.2, 0],\n"
             "              \"up\": [0.3, 1, 0], \"fov\": 22, \"near\": 1, \"far\": 100 },\n"
             "  \"image\": { \"width\": %d, \"height\": %d },\n"
             "  \"environments\": { \"sky\": { \"generate\": \"sky\", \"size\": %d } },\n"
             "  \"materials\": { \"mirror\": { \"effect\": { \"name\": \"%s\",\n"
             "    \"environment\": \"sky\", \"r0_override\": 1 } } },\n"
             "  \"objects\": [ { \"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1.5,\n"
             "                  \"material\": \"mirror\" } ],\n"
             "  \"quality\": { \"sphere_slices\": 256, \"sphere_stacks\": 128, \"msaa\": 0 }\n"
             "}\n",
             SKY_SIZE, SKY_SIZE, env_size, effect);
}

/* The pictures of sections 1 and 2 drawn by one batch render, at the first
 * test's call: one process loading the image module once instead of two,
 * each scene drawn as a render of its own would draw it. The probe is
 * written first, as the identity scene reads it from probe.png. */
static void render_pictures(void)
{
    if (batch_rendered)
        return;
    struct scn_error err;
    if (scn_texgen("spheremap_probe", 0, 0, &probe_image, &err) != 0)
        fail_msg("texgen: %s", err.message);
    char probe_path[320];
    snprintf(probe_path, sizeof probe_path, "%s/probe.png", tmpdir);
    if (scn_image_write(probe_path, &probe_image, &err) != 0)
        fail_msg("writing the probe: %s", err.message);
    char identity_text[2048], sphere_text[2048], cube_text[2048];
    identity_scene(identity_text, sizeof identity_text);
    sky_scene("fresnel", 1024, sphere_text, sizeof sphere_text);
    sky_scene("cubemap", 1024, cube_text, sizeof cube_text);
    render_batch(3, (const char *const[]){"identity", "sky_fresnel", "sky_cubemap"},
                 (const char *const[]){identity_text, sphere_text, cube_text}, batch_pictures);
    batch_rendered = true;
}

/* PSNR of a against b over the ball's pixels whose reflection lies within
 * max_deg of eye +z (the sphere map's centre), found by tracing each pixel
 * centre's ray; *count is how many. */
static double ball_psnr(const struct scn_image *a, const struct scn_image *b,
                        const struct scn_camera *camera, double radius, double max_deg,
                        long *count)
{
    struct scn_view_matrices v;
    scn_camera_matrices(camera, (double)a->width / a->height, &v);
    double sum_sq = 0;
    long n = 0;
    for (int y = 0; y < a->height; y++)
        for (int x = 0; x < a->width; x++) {
            double ndc_x = 2.0 * (x + 0.5) / a->width - 1.0;
            double ndc_y = 1.0 - 2.0 * (y + 0.5) / a->height;
            double d_eye[3] = {ndc_x / v.projection[0], ndc_y / v.projection[5], -1.0}, d[3];
            scn_normalize3(d_eye, d);
            /* The ball's centre in eye space; the ray from the origin. */
            double c[3];
            const double origin[3] = {0, 0, 0};
            scn_mat4_apply(v.view, origin, 1.0, c);
            double b_half = d[0] * c[0] + d[1] * c[1] + d[2] * c[2];
            double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] - radius * radius;
            double disc = b_half * b_half - cc;
            if (!(disc > 0))
                continue;
            double t = b_half - sqrt(disc);
            double h[3] = {t * d[0], t * d[1], t * d[2]};
            double nrm[3] = {(h[0] - c[0]) / radius, (h[1] - c[1]) / radius,
                             (h[2] - c[2]) / radius};
            double r[3];
            scn_reflect(d, nrm, r);
            if (acos(fmin(1.0, fmax(-1.0, r[2]))) > max_deg * PI / 180.0)
                continue;
            /* Off the silhouette by a pixel: the tessellated outline. */
            if (-(d[0] * nrm[0] + d[1] * nrm[1] + d[2] * nrm[2]) < 0.1)
                continue;
            const float *pa = a->pixelsf + 4 * ((size_t)y * a->width + (size_t)x);
            const float *pb = b->pixelsf + 4 * ((size_t)y * b->width + (size_t)x);
            for (int k = 0; k < 3; k++) {
                double e = (double)pa[k] - pb[k];
                sum_sq += e * e;
            }
            n++;
        }
    *count = n;
    return psnr(sum_sq, 3 * n);
}

static void test_generated_sky_matches_cubemap(void **state)
{
    (void)state;
    render_pictures();
    char text[2048];
    sky_scene("cubemap", 1024, text, sizeof text);
    const struct scn_image sphere = batch_pictures[1], cube = batch_pictures[2];
    struct scene *scene = NULL;
    struct scn_error err;
    if (scn_scene_parse(text, strlen(text), "sky", tmpdir, NULL, 0, &scene, &err) != 0)
        fail_msg("the sky scene does not parse: %s", err.message);
    long well = 0, all = 0;
    double db_well = ball_psnr(&sphere, &cube, &scene->camera, 1.5, 120.0, &well);
    double db_all = ball_psnr(&sphere, &cube, &scene->camera, 1.5, 180.0, &all);
    print_message("generated sky, sphere map vs cube map: %.2f dB over %ld pixels reflecting "
                  "within 120 deg of the map centre (need >= %.0f); %.2f dB over all %ld\n",
                  db_well, well, SKY_MIN_DB, db_all, all);
    assert_true(well > 20000);
    assert_true(db_well >= SKY_MIN_DB);
    scn_scene_free(scene);
}

/* ------------------------------------------ 3. the re-bake for a new camera */

static void open_session(const char *tag, const char *text, struct scn_session *s)
{
    char path[320];
    snprintf(path, sizeof path, "%s/%s.json", tmpdir, tag);
    scratch_write_text(path, text);
    struct scn_session_options o;
    memset(&o, 0, sizeof o);
    o.scene_path = path;
    o.backend = "osmesa";
    o.float_target = true;
    struct scn_error err;
    if (scn_session_open(s, &o, &err) != 0)
        fail_msg("%s: %s", tag, err.message);
}

static void draw_read(struct scn_session *s, const struct scn_camera *camera,
                      struct scn_image *img)
{
    struct scn_error err;
    if (scn_renderer_draw(s->renderer, s->scene->time, camera, &err) != 0 ||
        scn_renderer_read(s->renderer, img, &err) != 0)
        fail_msg("draw: %s", err.message);
}

static void test_rebake_follows_camera(void **state)
{
    (void)state;
    char text[2048];
    sky_scene("fresnel", 512, text, sizeof text);
    struct scn_session s;
    open_session("follow", text, &s);
    /* The second camera: the first orbited a quarter turn and up. */
    struct scn_camera moved = s.scene->camera;
    scn_camera_orbit(&moved, 1.2, 0.4, 1.0);
    char moved_text[2048];
    snprintf(moved_text, sizeof moved_text, "%s", text);
    char *cam = strstr(moved_text, "\"position\": [4, 3, 9]");
    assert_non_null(cam);
    /* The scene with the moved camera as its own. */
    char direct_text[2300];
    int head = (int)(cam - moved_text);
    snprintf(direct_text, sizeof direct_text, "%.*s\"position\": [%.17g, %.17g, %.17g]%s",
             head, moved_text, moved.position[0], moved.position[1], moved.position[2],
             cam + strlen("\"position\": [4, 3, 9]"));
    struct scn_image stale, rebaked, direct;
    draw_read(&s, &moved, &stale);
    struct scn_error err;
    int replaced = scn_renderer_follow_camera(s.renderer, &moved, 0.0, &err);
    if (replaced < 0)
        fail_msg("follow: %s", err.message);
    assert_int_equal(replaced, 1);
    assert_int_equal(scn_renderer_follow_camera(s.renderer, &moved, 0.0, &err), 0);
    draw_read(&s, &moved, &rebaked);
    /* One GL context at a time: the session with the moved camera as its
     * own is opened once the first is closed. */
    scn_session_close(&s);
    struct scn_session d;
    open_session("direct", direct_text, &d);
    draw_read(&d, NULL, &direct);
    assert_int_equal(rebaked.width, direct.width);
    size_t bytes = (size_t)direct.width * direct.height * 4 * sizeof(float);
    long stale_n = 0;
    double stale_db = ball_psnr(&stale, &direct, &moved, 1.5, 120.0, &stale_n);
    print_message("re-bake: identical to the scene with that camera: %s; before the re-bake "
                  "%.2f dB over %ld well-sampled pixels (need >= %.0f)\n",
                  memcmp(rebaked.pixelsf, direct.pixelsf, bytes) == 0 ? "yes" : "NO", stale_db,
                  stale_n, REBAKE_STALE_MIN_DB);
    assert_memory_equal(rebaked.pixelsf, direct.pixelsf, bytes);
    assert_true(stale_db >= REBAKE_STALE_MIN_DB);
    scn_image_free(&stale);
    scn_image_free(&rebaked);
    scn_image_free(&direct);
    scn_session_close(&d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mirror_ball_identity),
        cmocka_unit_test(test_generated_sky_matches_cubemap),
        cmocka_unit_test(test_rebake_follows_camera),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
