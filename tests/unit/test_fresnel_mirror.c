/* test_fresnel_mirror.c -- the fresnel and cubemap effects' shaders against
 * the double-precision references of core/image/envmap.c and core/geom/optics.c, pixel
 * by pixel.
 *
 * Each case is a small scene (a flat mirror quad, a generated sky); the
 * setup writes them all and renders them in one batch, `scene render
 * a.json b.json ... --float --format exr -o DIR/` (one process, one GL
 * context: a batch renders each scene as a render of its own would), and
 * each test reads its cases' pictures back. For every pixel it traces the
 * same ray in C: the camera matrices of core/geom/camera.c,
 * the ray through the pixel centre, its intersection with the plane, the
 * reflection about the plane's normal, then the environment lookup the
 * effect makes (scn_spheremap_sample of the same baked sphere map, a
 * bilinear lookup of the same cube face at scn_cube_face_uv, or
 * scn_sky_radiance) and the Fresnel mix (scn_schlick / scn_fresnel_exact).
 * It reports the mean and largest absolute error over the compared pixels
 * and asserts the bounds derived at ERROR BOUNDS below.
 *
 * Which pixels are compared: the reference is a bilinear lookup in the
 * full-resolution map (level 0). The scenes use quality.filter = bilinear
 * (GL_LINEAR_MIPMAP_NEAREST), so the GPU uses level 0 too wherever the
 * footprint is at most about a texel per pixel. Pixels whose reference
 * footprint (measured from the neighbouring pixels' lookups) is larger are
 * left out and counted; so are cube-map pixels within a texel of a face
 * edge, where the GPU's seamless filter reads the next face and the
 * reference clamps. Near the sphere map's singular direction the footprint
 * is large by nature: those pixels get their own check, against the
 * level-0 reference and a 4x4 supersampled one, which fails if the
 * shader's mip selection there blurs across the map.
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
#include "envframe.h"
#include "envmap.h"
#include "error.h"
#include "image.h"
#include "optics.h"
#include "scene.h"
#include "texgen.h"
#include "scratch.h"

#define WIDTH 640
#define HEIGHT 480
#define PI 3.14159265358979323846
/* Pixels reflecting within this angle of the sphere map's singular
 * direction (map -z: straight down in the zenith-centred frame the tilted
 * case names) are checked on their own. */
#define SINGULAR_DEG 10.0

static char tmpdir[256];
static const char *scene_bin;
/* The baked environments, the same bytes the renderer generates for an
 * environment {"generate": "sky"} at its default sizes. The sphere map is
 * baked per case in the frame the renderer bakes it in (envframe.h): the
 * case's camera, or the zenith-centred axes a case names. */
static struct scn_image spheremap;
static double map_frame[9];
static struct scn_image faces[6];
static const char *const face_generators[6] = {"sky_px", "sky_nx", "sky_py",
                                               "sky_ny", "sky_pz", "sky_nz"};

/* ----------------------------------------------------------- the cases */

enum env_kind { ENV_SPHEREMAP, ENV_CUBEMAP, ENV_ANALYTIC };

/* A flat mirror (a large quad) and a camera. */
struct mirror {
    const char *name;
    double camera[3], look_at[3];
    double point[3], normal[3]; /* the plane; normal unit, facing the camera */
    double edge_u[3], edge_v[3]; /* the quad, centred on point */
};

/* Horizontal, seen from 2 units up, looking toward +z and 35 degrees down:
 * reflections from 5 to 65 degrees above the horizon, the sun (19 degrees
 * up, toward +z) and the blocks in view, incidence angles 25..85 degrees. */
static const struct mirror FLOOR = {
    "floor", {0, 2, 0}, {0, 1.299792, 1}, {0, 0, 0}, {0, 1, 0}, {0, 0, 100}, {100, 0, 0},
};
/* Tilted to face down toward the camera, normal (0, -1, 1)/sqrt 2: the
 * centre pixel reflects straight down (the sphere map's singular
 * direction), the rest within ~40 degrees of it: the map's rim region. */
static const struct mirror TILTED = {
    "tilted", {0, 0, 5}, {0, 0, 0}, {0, 0, 0},
    {0, -0.70710678118654752, 0.70710678118654752},
    {100, 0, 0}, {0, 70.710678118654752, 70.710678118654752},
};

struct render_case {
    const char *tag;       /* the scene's file name and its picture's */
    const char *effect;    /* "fresnel" or "cubemap" */
    enum env_kind env;
    const struct mirror *mirror;
    double r0_override;    /* < 0: from the indices */
    bool exact_param;      /* the effect's `exact` */
    bool exact_quality;    /* quality.fresnel = exact */
    double diffuse[3], ior;
    int env_size;          /* the generated environment's "size"; 0: default */
    bool zenith_axes;      /* "spheremap_axes" of the zenith-centred frame */
};

struct stats {
    long compared, excluded, singular;
    double mean, max;           /* over compared pixels, RGB channels */
    int max_x, max_y;
    double singular_max;        /* over pixels near the singular direction */
    long over_002;              /* compared pixels with a channel off by > 0.02 */
    double max_texel_step;      /* largest adjacent-texel difference seen in footprints */
};

/* Every case the tests compare, rendered once, up front, in one batch. */
enum case_id {
    CASE_MIRROR_FLOOR,
    CASE_MIRROR_TILTED,
    CASE_SCHLICK,
    CASE_EXACT_PARAM,
    CASE_EXACT_QUALITY,
    CASE_CUBEMAP_FLOOR,
    CASE_CUBEMAP_TILTED,
    CASE_CUBEMAP_SEAMLESS,
    CASE_ANALYTIC_FLOOR,
    CASE_ANALYTIC_TILTED,
    CASE_CUBEMAP_ANALYTIC_TILTED,
    CASE_COUNT
};

/* Water against air: R0 = 0.0201; the diffuse colour shows where F is
 * small, the environment at grazing angles. */
#define WATER .r0_override = -1, .diffuse = {0.05, 0.25, 0.4}, .ior = 1.33
/* A perfect mirror. */
#define MIRROR .r0_override = 1.0, .ior = 1.33

static const struct render_case CASES[CASE_COUNT] = {
    /* A non-black diffuse must not show through a perfect mirror. */
    [CASE_MIRROR_FLOOR] = {"fresnel_mirror_floor", "fresnel", ENV_SPHEREMAP, &FLOOR, MIRROR,
                           .diffuse = {1, 0, 0}},
    /* The zenith-centred frame, named by its axes: the centre pixel
     * reflects straight down, the map's singular direction. */
    [CASE_MIRROR_TILTED] = {"fresnel_mirror_tilted", "fresnel", ENV_SPHEREMAP, &TILTED,
                            MIRROR, .zenith_axes = true},
    [CASE_SCHLICK] = {"fresnel_schlick", "fresnel", ENV_SPHEREMAP, &FLOOR, WATER},
    [CASE_EXACT_PARAM] = {"fresnel_exact_param", "fresnel", ENV_SPHEREMAP, &FLOOR, WATER,
                          .exact_param = true},
    [CASE_EXACT_QUALITY] = {"fresnel_exact_quality", "fresnel", ENV_SPHEREMAP, &FLOOR, WATER,
                            .exact_quality = true},
    [CASE_CUBEMAP_FLOOR] = {"cubemap_mirror_floor", "cubemap", ENV_CUBEMAP, &FLOOR, MIRROR},
    [CASE_CUBEMAP_TILTED] = {"cubemap_mirror_tilted", "cubemap", ENV_CUBEMAP, &TILTED, MIRROR},
    [CASE_CUBEMAP_SEAMLESS] = {"cubemap_seamless", "cubemap", ENV_CUBEMAP, &FLOOR, MIRROR,
                               .env_size = 8},
    [CASE_ANALYTIC_FLOOR] = {"fresnel_analytic_floor", "fresnel", ENV_ANALYTIC, &FLOOR, MIRROR},
    [CASE_ANALYTIC_TILTED] = {"fresnel_analytic_tilted", "fresnel", ENV_ANALYTIC, &TILTED,
                              MIRROR},
    [CASE_CUBEMAP_ANALYTIC_TILTED] = {"cubemap_analytic_tilted", "cubemap", ENV_ANALYTIC,
                                      &TILTED, MIRROR},
};

/* ------------------------------------------------------------- helpers */

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}




/* The scene text of a case. */
static void scene_text(const struct render_case *rc, char *out, size_t size)
{
    const struct mirror *m = rc->mirror;
    double corner[3];
    for (int i = 0; i < 3; i++)
        corner[i] = m->point[i] - 0.5 * (m->edge_u[i] + m->edge_v[i]);
    char extra[128] = "";
    if (rc->r0_override >= 0)
        snprintf(extra, sizeof extra, ", \"r0_override\": %.17g", rc->r0_override);
    if (rc->exact_param)
        strncat(extra, ", \"exact\": true", sizeof extra - strlen(extra) - 1);
    char env_size[160] = "";
    if (rc->env_size > 0)
        snprintf(env_size, sizeof env_size, ", \"size\": %d", rc->env_size);
    if (rc->zenith_axes)
        strncat(env_size, ", \"spheremap_axes\": { \"center\": [0, 1, 0], \"up\": [0, 0, -1] }",
                sizeof env_size - strlen(env_size) - 1);
    /* The quality knobs a case sets are the scene's own, since one batch
     * (one command line) renders every case. */
    char quality[96] = "";
    if (rc->env == ENV_ANALYTIC)
        strncat(quality, ", \"environment\": \"analytic\"", sizeof quality - strlen(quality) - 1);
    if (rc->exact_quality)
        strncat(quality, ", \"fresnel\": \"exact\"", sizeof quality - strlen(quality) - 1);
    snprintf(out, size,
             "{\n"
             "  \"camera\": { \"position\": [%.17g, %.17g, %.17g],\n"
             "              \"look_at\": [%.17g, %.17g, %.17g], \"up\": [0, 1, 0],\n"
             "              \"fov\": 60, \"near\": 0.1, \"far\": 1000 },\n"
             "  \"image\": { \"width\": %d, \"height\": %d },\n"
             "  \"environments\": { \"sky\": { \"generate\": \"sky\"%s } },\n"
             "  \"materials\": { \"mirror\": {\n"
             "    \"diffuse\": [%.17g, %.17g, %.17g], \"ior\": %.17g,\n"
             "    \"effect\": { \"name\": \"%s\", \"environment\": \"sky\"%s } } },\n"
             "  \"objects\": [ { \"type\": \"quad\", \"material\": \"mirror\",\n"
             "    \"corner\": [%.17g, %.17g, %.17g], \"edge_u\": [%.17g, %.17g, %.17g],\n"
             "    \"edge_v\": [%.17g, %.17g, %.17g], \"normal\": [%.17g, %.17g, %.17g] } ],\n"
             "  \"quality\": { \"filter\": \"bilinear\", \"msaa\": 0%s }\n"
             "}\n",
             m->camera[0], m->camera[1], m->camera[2], m->look_at[0], m->look_at[1],
             m->look_at[2], WIDTH, HEIGHT, env_size, rc->diffuse[0], rc->diffuse[1], rc->diffuse[2],
             rc->ior, rc->effect, extra, corner[0], corner[1], corner[2], m->edge_u[0],
             m->edge_u[1], m->edge_u[2], m->edge_v[0], m->edge_v[1], m->edge_v[2],
             m->normal[0], m->normal[1], m->normal[2], quality);
}

/* The sphere map the renderer bakes for this scene's environment (default
 * size), and its frame, into the globals the reference reads. Only a
 * sphere-map case reads the map's texels; cases that share the frame and
 * size (the floor's) share one bake, the same bytes as a bake of their own. */
static void bake_spheremap(const struct render_case *rc, const struct scene *scene)
{
    static int baked_size;
    static double baked_frame[9];
    struct scn_view_matrices v;
    double e2w[9];
    scn_camera_matrices(&scene->camera, 1.0, &v);
    scn_view_eye_to_world3(&v, e2w);
    scn_env_spheremap_frame(&scene->environments[0], e2w, map_frame);
    if (rc->env != ENV_SPHEREMAP)
        return;
    int n = scene->environments[0].gen_size ? scene->environments[0].gen_size
                                            : SCN_TEXGEN_SKY_SPHEREMAP_SIZE;
    if (spheremap.pixels8 && baked_size == n && memcmp(baked_frame, map_frame, sizeof map_frame) == 0)
        return;
    struct scn_error err;
    scn_image_free(&spheremap);
    if (scn_image_alloc(&spheremap, n, n, false, &err) != 0)
        fail_msg("%s", err.message);
    scn_texgen_sky_spheremap_rows(&spheremap, map_frame, 0, n);
    baked_size = n;
    memcpy(baked_frame, map_frame, sizeof map_frame);
}

/* The sphere map's singular direction in world space: map -z. */
static void singular_world(double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = -map_frame[6 + i];
}

/* The batch's folder, and its log. */
static void batch_paths(char *out_dir, size_t out_size, char *log_path, size_t log_size)
{
    snprintf(out_dir, out_size, "%s/out", tmpdir);
    snprintf(log_path, log_size, "%s/batch.log", tmpdir);
}

/* Writes every case's scene and renders them all in one `scene render`
 * batch into DIR/<tag>.exr; 0 on success. */
static int render_all(void)
{
    char out_dir[320], log_path[320], cmd[8192];
    batch_paths(out_dir, sizeof out_dir, log_path, sizeof log_path);
    int n = snprintf(cmd, sizeof cmd, "'%s' render", scene_bin);
    for (int i = 0; i < CASE_COUNT; i++) {
        char text[4096], scene_path[320];
        scene_text(&CASES[i], text, sizeof text);
        snprintf(scene_path, sizeof scene_path, "%s/%s.json", tmpdir, CASES[i].tag);
        FILE *f = fopen(scene_path, "w");
        if (!f || fputs(text, f) == EOF || fclose(f) != 0) {
            fprintf(stderr, "test_fresnel_mirror: cannot write %s\n", scene_path);
            return -1;
        }
        n += snprintf(cmd + n, sizeof cmd - (size_t)n, " '%s'", scene_path);
    }
    /* --compression 0: uncompressed EXR, the same half values as ZIP's
     * (lossless either way), without zlib's time on both sides. */
    snprintf(cmd + n, sizeof cmd - (size_t)n,
             " --float --format exr --compression 0 -q -o '%s/' >'%s' 2>&1",
             out_dir, log_path);
    int status = system(cmd);
    if (status != 0) {
        fprintf(stderr, "test_fresnel_mirror: `%s` failed (status %d):\n", cmd, status);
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

/* A case's picture from the batch, and its parsed scene (for its camera,
 * exactly as the renderer read it). */
static void render(const struct render_case *rc, struct scn_image *img, struct scene **scene)
{
    char text[4096], out_dir[320], log_path[320], out_path[700];
    scene_text(rc, text, sizeof text);
    struct scn_error err;
    if (scn_scene_parse(text, strlen(text), rc->tag, tmpdir, NULL, 0, scene, &err) != 0)
        fail_msg("%s: the test scene does not parse: %s", rc->tag, err.message);
    bake_spheremap(rc, *scene);

    batch_paths(out_dir, sizeof out_dir, log_path, sizeof log_path);
    snprintf(out_path, sizeof out_path, "%s/%s.exr", out_dir, rc->tag);
    if (scn_image_read(out_path, true, 0, img, &err) != 0)
        fail_msg("%s: reading %s: %s", rc->tag, out_path, err.message);
    assert_int_equal(img->width, WIDTH);
    assert_int_equal(img->height, HEIGHT);
}

/* The world-space ray through pixel (x, y) (y counted from the top) and
 * where it meets the mirror plane; false when it misses. */
static bool trace(const struct scn_view_matrices *v, const struct mirror *m, double x,
                  double y, double dir[3], double hit[3])
{
    /* Pixel centre -> normalised device coordinates -> an eye-space
     * direction on the z = -1 plane (symmetric perspective: projection[0]
     * and [5] are the x and y focal scales). */
    double ndc_x = 2.0 * (x + 0.5) / WIDTH - 1.0;
    double ndc_y = 1.0 - 2.0 * (y + 0.5) / HEIGHT;
    double d_eye[3] = {ndc_x / v->projection[0], ndc_y / v->projection[5], -1.0};
    double d[3];
    scn_mat4_apply(v->view_inverse, d_eye, 0.0, d);
    scn_normalize3(d, dir);
    double denom = dot3(dir, m->normal);
    if (!(fabs(denom) > 1e-12))
        return false;
    double to_plane[3] = {m->point[0] - v->eye_world[0], m->point[1] - v->eye_world[1],
                          m->point[2] - v->eye_world[2]};
    double t = dot3(to_plane, m->normal) / denom;
    if (!(t > 0))
        return false;
    for (int i = 0; i < 3; i++)
        hit[i] = v->eye_world[i] + t * dir[i];
    /* Inside the quad: |offset . edge| <= |edge|^2 / 2 along both edges. */
    double off[3] = {hit[0] - m->point[0], hit[1] - m->point[1], hit[2] - m->point[2]};
    return fabs(dot3(off, m->edge_u)) <= 0.5 * dot3(m->edge_u, m->edge_u) &&
           fabs(dot3(off, m->edge_v)) <= 0.5 * dot3(m->edge_v, m->edge_v);
}

/* A cube face's bilinear lookup at (s, t), GL rules: texel centres at
 * (i + 0.5) / W, t = 0 is the face's FIRST row (rows top first in memory;
 * faces are uploaded without a flip, envmap.h), clamp to edge. */
static void face_sample(const struct scn_image *img, double s, double t, double rgb[3])
{
    int w = img->width, h = img->height;
    double x = s * w - 0.5, y = t * h - 0.5;
    double x0f = floor(x), y0f = floor(y);
    double fx = x - x0f, fy = y - y0f;
    int x0 = (int)x0f, y0 = (int)y0f;
    int xs[2] = {x0, x0 + 1}, ys[2] = {y0, y0 + 1};
    for (int k = 0; k < 2; k++) {
        xs[k] = xs[k] < 0 ? 0 : xs[k] > w - 1 ? w - 1 : xs[k];
        ys[k] = ys[k] < 0 ? 0 : ys[k] > h - 1 ? h - 1 : ys[k];
    }
    double wx[2] = {1 - fx, fx}, wy[2] = {1 - fy, fy};
    rgb[0] = rgb[1] = rgb[2] = 0;
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) {
            const uint8_t *px = img->pixels8 + 4 * ((size_t)ys[j] * (size_t)w + (size_t)xs[i]);
            for (int c = 0; c < 3; c++)
                rgb[c] += wx[i] * wy[j] * px[c] / 255.0;
        }
}

/* Where a direction lands in the case's map, in texels of that map (a
 * face index for cube maps); for the footprint estimate. */
struct lookup {
    int face;
    double tx, ty; /* texel coordinates */
    double s, t;   /* cube face coordinates */
};

static void locate(enum env_kind env, const double r_world[3], struct lookup *l)
{
    l->face = 0;
    l->tx = l->ty = l->s = l->t = 0;
    if (env == ENV_SPHEREMAP) {
        double map[3], uv[2];
        scn_spheremap_from_world(map_frame, r_world, map);
        scn_spheremap_uv(map, uv);
        l->tx = uv[0] * spheremap.width;
        l->ty = uv[1] * spheremap.height;
    } else if (env == ENV_CUBEMAP) {
        scn_cube_face_uv(r_world, &l->face, &l->s, &l->t);
        l->tx = l->s * faces[0].width;
        l->ty = l->t * faces[0].height;
    }
}

/* The reference colour of the case for the reflected direction r (world)
 * at incidence cosine cos_i. */
static void reference(const struct render_case *rc, const double r_world[3], double cos_i,
                      double rgb[3])
{
    double c_e[3];
    if (rc->env == ENV_SPHEREMAP) {
        double map[3];
        scn_spheremap_from_world(map_frame, r_world, map);
        scn_spheremap_sample(&spheremap, map, c_e);
    } else if (rc->env == ENV_CUBEMAP) {
        int face;
        double s, t;
        scn_cube_face_uv(r_world, &face, &s, &t);
        face_sample(&faces[face], s, t, c_e);
    } else {
        scn_sky_radiance(r_world, c_e);
    }
    double F;
    if (rc->r0_override >= 0)
        F = scn_schlick(rc->r0_override, cos_i);
    else if (rc->exact_param || rc->exact_quality)
        F = scn_fresnel_exact(1.0, rc->ior, cos_i);
    else
        F = scn_schlick(scn_fresnel_r0(1.0, rc->ior), cos_i);
    for (int c = 0; c < 3; c++)
        rgb[c] = c_e[c] * F + rc->diffuse[c] * (1.0 - F);
}

/* Largest difference between the 2x2 texels a bilinear lookup at texel
 * coordinates (tx, ty) reads: what one step of subtexel error can cost. */
static double texel_step(enum env_kind env, const struct lookup *l)
{
    const struct scn_image *img = env == ENV_SPHEREMAP ? &spheremap : &faces[l->face];
    if (env == ENV_ANALYTIC)
        return 0;
    int w = img->width, h = img->height;
    int x0 = (int)floor(l->tx - 0.5), y0 = (int)floor(l->ty - 0.5);
    double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) {
            int x = x0 + i < 0 ? 0 : x0 + i > w - 1 ? w - 1 : x0 + i;
            int y = y0 + j < 0 ? 0 : y0 + j > h - 1 ? h - 1 : y0 + j;
            /* Sphere maps count rows from the bottom, cube faces from the top. */
            int row = env == ENV_SPHEREMAP ? h - 1 - y : y;
            const uint8_t *px = img->pixels8 + 4 * ((size_t)row * (size_t)w + (size_t)x);
            for (int c = 0; c < 3; c++) {
                lo[c] = fmin(lo[c], px[c] / 255.0);
                hi[c] = fmax(hi[c], px[c] / 255.0);
            }
        }
    return fmax(hi[0] - lo[0], fmax(hi[1] - lo[1], hi[2] - lo[2]));
}

/* What the reference needs of one pixel centre: its ray, whether it meets
 * the mirror, the reflected direction and where that lands in the map.
 * compare() reads each pixel's cell and its four neighbours', so every
 * ray is traced once (the same arithmetic as tracing it where it is read)
 * instead of five times. */
struct cell {
    bool hit;
    double dir[3], r[3];
    struct lookup at;
};

/* The cells of every pixel centre and of a one-pixel border around the
 * image (the neighbours of edge pixels); index with cell_at(). */
static struct cell *trace_cells(const struct render_case *rc,
                                const struct scn_view_matrices *v)
{
    struct cell *cells = malloc(sizeof *cells * (size_t)(WIDTH + 2) * (HEIGHT + 2));
    if (!cells)
        fail_msg("out of memory for the rays of %s", rc->tag);
    for (int y = -1; y <= HEIGHT; y++)
        for (int x = -1; x <= WIDTH; x++) {
            struct cell *c = cells + (size_t)(y + 1) * (WIDTH + 2) + (size_t)(x + 1);
            double hit[3];
            memset(c, 0, sizeof *c);
            c->hit = trace(v, rc->mirror, x, y, c->dir, hit);
            if (!c->hit)
                continue;
            scn_reflect(c->dir, rc->mirror->normal, c->r);
            locate(rc->env, c->r, &c->at);
        }
    return cells;
}

static const struct cell *cell_at(const struct cell *cells, int x, int y)
{
    return cells + (size_t)(y + 1) * (WIDTH + 2) + (size_t)(x + 1);
}

/* Compare a render with the reference; near_singular_deg > 0 puts pixels
 * whose reflection is within that angle of straight down (the sphere map's
 * singular direction) in their own class. */
static void compare(const struct render_case *rc, const struct scn_image *img,
                    const struct scene *scene, double near_singular_deg, struct stats *st)
{
    memset(st, 0, sizeof *st);
    struct scn_view_matrices v;
    scn_camera_matrices(&scene->camera, (double)WIDTH / HEIGHT, &v);
    const struct mirror *m = rc->mirror;
    double sum = 0;
    double down[3];
    singular_world(down); /* straight down for the zenith-centred frame */
    struct cell *cells = trace_cells(rc, &v);
    for (int y = 0; y < HEIGHT; y++)
        for (int x = 0; x < WIDTH; x++) {
            const struct cell *cell = cell_at(cells, x, y);
            if (!cell->hit)
                continue;
            const double *dir = cell->dir, *r = cell->r;
            double cos_i = -dot3(dir, m->normal);
            double ref[3];
            reference(rc, r, cos_i, ref);
            const float *px = img->pixelsf + 4 * ((size_t)y * WIDTH + (size_t)x);
            double e = 0;
            bool finite = true;
            for (int c = 0; c < 3; c++) {
                finite = finite && isfinite(px[c]);
                e = fmax(e, fabs((double)px[c] - ref[c]));
            }
            if (!finite)
                fail_msg("%s: pixel (%d, %d) is not finite", rc->effect, x, y);
            if (near_singular_deg > 0 &&
                acos(fmin(1.0, dot3(r, down))) < near_singular_deg * PI / 180.0) {
                st->singular++;
                st->singular_max = fmax(st->singular_max, e);
                continue;
            }
            /* The footprint: how far the lookup moves, in texels, to the
             * four neighbouring pixels (all must hit the same cube face). */
            struct lookup here = cell->at;
            double rho = 0;
            bool edge = false;
            static const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
            for (int k = 0; k < 4 && rc->env != ENV_ANALYTIC; k++) {
                const struct cell *next = cell_at(cells, x + nb[k][0], y + nb[k][1]);
                if (!next->hit) {
                    edge = true;
                    break;
                }
                struct lookup there = next->at;
                if (there.face != here.face) {
                    edge = true;
                    break;
                }
                rho = fmax(rho, hypot(there.tx - here.tx, there.ty - here.ty));
            }
            if (rc->env == ENV_CUBEMAP) {
                /* The seamless filter reads the next face within a texel. */
                double margin = 1.0 / faces[0].width;
                if (here.s < margin || here.s > 1 - margin || here.t < margin ||
                    here.t > 1 - margin)
                    edge = true;
            }
            /* At most ~one texel per pixel: the GPU's level 0 (the lod
             * is log2 rho <= 0 here; GL_LINEAR_MIPMAP_NEAREST switches to
             * level 1 at 0.5, a margin for the GPU's own rho estimate). */
            if (edge || rho > 1.0) {
                st->excluded++;
                continue;
            }
            st->compared++;
            st->max_texel_step = fmax(st->max_texel_step, texel_step(rc->env, &here));
            for (int c = 0; c < 3; c++)
                sum += fabs((double)px[c] - ref[c]);
            if (e > st->max) {
                st->max = e;
                st->max_x = x;
                st->max_y = y;
            }
            if (e > 0.02)
                st->over_002++;
        }
    free(cells);
    st->mean = st->compared ? sum / (3.0 * (double)st->compared) : 0;
}

/* Against a supersampled reference (n x n rays per pixel, box filter), over
 * every pixel and over those reflecting within near_singular_deg of
 * straight down: the fair yardstick where the footprint is large, since
 * the level-0 reference aliases there. Returns the mean over pixels of the
 * channels' mean absolute error; *singular_mean and *singular_max are the
 * mean and the largest channel error near the singular direction. */
static double supersampled_error(const struct render_case *rc, const struct scn_image *img,
                                 const struct scene *scene, int n, double near_singular_deg,
                                 double *singular_mean, double *singular_max)
{
    struct scn_view_matrices v;
    scn_camera_matrices(&scene->camera, (double)WIDTH / HEIGHT, &v);
    double down[3];
    singular_world(down); /* straight down for the zenith-centred frame */
    double sum = 0, ssum = 0, smax = 0;
    long count = 0, scount = 0;
    for (int y = 0; y < HEIGHT; y++)
        for (int x = 0; x < WIDTH; x++) {
            double acc[3] = {0, 0, 0}, centre[3];
            int hits = 0;
            for (int j = 0; j < n; j++)
                for (int i = 0; i < n; i++) {
                    double dir[3], hit[3], r[3], ref[3];
                    double sx = x - 0.5 + (i + 0.5) / n, sy = y - 0.5 + (j + 0.5) / n;
                    if (!trace(&v, rc->mirror, sx, sy, dir, hit))
                        continue;
                    scn_reflect(dir, rc->mirror->normal, r);
                    reference(rc, r, -dot3(dir, rc->mirror->normal), ref);
                    for (int c = 0; c < 3; c++)
                        acc[c] += ref[c];
                    hits++;
                }
            double dir[3], hit[3];
            if (hits < n * n || !trace(&v, rc->mirror, x, y, dir, hit))
                continue;
            scn_reflect(dir, rc->mirror->normal, centre);
            const float *px = img->pixelsf + 4 * ((size_t)y * WIDTH + (size_t)x);
            double e = 0, emax = 0;
            for (int c = 0; c < 3; c++) {
                double d = fabs((double)px[c] - acc[c] / hits);
                e += d / 3.0;
                emax = fmax(emax, d);
            }
            sum += e;
            count++;
            if (acos(fmin(1.0, dot3(centre, down))) < near_singular_deg * PI / 180.0) {
                ssum += e;
                scount++;
                smax = fmax(smax, emax);
            }
        }
    *singular_mean = scount ? ssum / (double)scount : 0;
    *singular_max = smax;
    return count ? sum / (double)count : 0;
}

static void report(const char *tag, const struct stats *st)
{
    print_message("%-26s compared %6ld  excluded %6ld  mean %.6f  max %.6f at (%d, %d)"
                  "  >0.02: %ld  steepest texel step %.3f",
                  tag, st->compared, st->excluded, st->mean, st->max, st->max_x, st->max_y,
                  st->over_002, st->max_texel_step);
    if (st->singular)
        print_message("  near the singular direction: %ld pixels, max %.6f", st->singular,
                      st->singular_max);
    print_message("\n");
}

static void run_case(const struct render_case *rc, double near_singular_deg, struct stats *st)
{
    struct scn_image img = {0};
    struct scene *scene = NULL;
    render(rc, &img, &scene);
    compare(rc, &img, scene, near_singular_deg, st);
    report(rc->tag, st);
    scn_image_free(&img);
    scn_scene_free(scene);
}

/* ------------------------------------------------------- ERROR BOUNDS
 *
 * Between the GPU's bilinear lookup and the reference's, on the same
 * texels of the same level:
 *  - subtexel precision: GL lets an implementation quantise the filter's
 *    weights; Mesa's llvmpipe keeps 8 bits (1/256 of a texel) per axis, so
 *    the weights can be off by up to 1/256 each way, costing at most
 *    2/256 of the largest difference D between the four texels read (D
 *    reaches ~0.6 at the sun's disc and the blocks' edges: 0.005);
 *  - float arithmetic in the shader: directions to ~1e-6 rad, 2.5e-7 in
 *    uv, 1e-4 of a texel: negligible beside the above;
 *  - the half-float EXR the picture goes through: values below 1 round to
 *    within 2^-12 = 2.4e-4.
 * So a compared pixel may be off by 2 D / 256 + 2.4e-4 <= ~0.006; we
 * assert MAX_BOUND = 2 D_max / 256 + 1e-3 with D_max the steepest step
 * actually read, and a mean below MEAN_BOUND (most of the sky is smooth,
 * D ~ 0.01, so the typical error is the EXR rounding).
 * The analytic sky has no texels: float against double evaluation of the
 * same formulas agrees to ~1e-5 except where a hard edge (a block's side,
 * a window pane) falls between the two: there a pixel takes the other
 * colour. Those are few: at most 1% of pixels off by more than 0.02. */
#define MEAN_BOUND 1e-3

static double max_bound(const struct stats *st)
{
    return 2.0 * st->max_texel_step / 256.0 + 1e-3;
}

static void assert_bounds(const char *tag, const struct stats *st, long min_compared)
{
    if (st->compared < min_compared)
        fail_msg("%s: only %ld pixels compared (expected at least %ld)", tag, st->compared,
                 min_compared);
    if (!(st->mean <= MEAN_BOUND))
        fail_msg("%s: mean error %g > %g", tag, st->mean, MEAN_BOUND);
    if (!(st->max <= max_bound(st)))
        fail_msg("%s: max error %g at (%d, %d) > %g", tag, st->max, st->max_x, st->max_y,
                 max_bound(st));
}

/* --------------------------------------------------------------- tests */

static void test_spheremap_mirror_floor(void **state)
{
    struct stats st;
    run_case(&CASES[CASE_MIRROR_FLOOR], 0, &st);
    assert_bounds("fresnel_mirror_floor", &st, WIDTH * HEIGHT * 9 / 10);
}

static void test_spheremap_mirror_near_singular(void **state)
{
    const struct render_case *rc = &CASES[CASE_MIRROR_TILTED];
    struct stats st;
    struct scn_image img = {0};
    struct scene *scene = NULL;
    render(rc, &img, &scene);
    compare(rc, &img, scene, SINGULAR_DEG, &st);
    report("fresnel_mirror_tilted", &st);
    double s_mean, s_max;
    double all_mean = supersampled_error(rc, &img, scene, 4, SINGULAR_DEG, &s_mean, &s_max);
    print_message("  against 4x4 supersampling: mean %.6f; near the singular direction "
                  "mean %.6f max %.6f\n", all_mean, s_mean, s_max);
    scn_image_free(&img);
    scn_scene_free(scene);
    /* Away from the rim's large footprints the bounds of a plain lookup. */
    assert_bounds("fresnel_mirror_tilted", &st, WIDTH * HEIGHT / 3);
    /* Near the singular direction the map is the ground round the nadir:
     * a lookup that chose its level from hardware derivatives or from the
     * longest axis of the footprint blurs rings from 15-25 degrees away
     * into it (measured on llvmpipe: max 0.13 to 0.31 off the supersampled
     * reference, mean 0.025 to 0.028, for the alternatives README.md
     * lists); the capped anisotropy of spheremap.glsl: max 0.035, mean
     * 0.0027, and within 0.004 of the level-0 reference. */
    assert_true(st.singular > 1000);
    if (!(st.singular_max <= 0.03))
        fail_msg("near the singular direction: max error %g > 0.03 against the level-0 "
                 "reference", st.singular_max);
    if (!(s_mean <= 0.005 && s_max <= 0.05))
        fail_msg("near the singular direction: mean %g (> 0.005?) max %g (> 0.05?) against "
                 "the supersampled reference", s_mean, s_max);
}

static void test_spheremap_schlick_and_exact(void **state)
{
    struct stats schlick, exact_param, exact_quality, schlick_vs_exact;
    run_case(&CASES[CASE_SCHLICK], 0, &schlick);
    assert_bounds("fresnel_schlick", &schlick, WIDTH * HEIGHT * 9 / 10);

    run_case(&CASES[CASE_EXACT_PARAM], 0, &exact_param);
    assert_bounds("fresnel_exact_param", &exact_param, WIDTH * HEIGHT * 9 / 10);

    /* quality.fresnel = exact (the core's SCN_FRESNEL_EXACT) with the
     * parameter off must give the exact equations too. */
    run_case(&CASES[CASE_EXACT_QUALITY], 0, &exact_quality);
    assert_bounds("fresnel_exact_quality", &exact_quality, WIDTH * HEIGHT * 9 / 10);

    /* And the two models differ enough here for the checks above to tell
     * them apart: Schlick's render against the exact reference. (Schlick's
     * picture is the batch's fresnel_schlick: a second render of the same
     * scene gives the same pixels, so it is not rendered again.) */
    struct scn_image img = {0};
    struct scene *scene = NULL;
    struct render_case rc = CASES[CASE_SCHLICK];
    render(&rc, &img, &scene);
    rc.exact_quality = true;
    compare(&rc, &img, scene, 0, &schlick_vs_exact);
    report("schlick render vs exact", &schlick_vs_exact);
    scn_image_free(&img);
    scn_scene_free(scene);
    if (!(schlick_vs_exact.max > 0.02 && schlick_vs_exact.max > 5 * exact_quality.max))
        fail_msg("Schlick's render is within %g of the exact reference (the exact renders "
                 "within %g): the test cannot tell them apart", schlick_vs_exact.max,
                 exact_quality.max);
}

static void test_cubemap_mirror(void **state)
{
    struct stats st;
    run_case(&CASES[CASE_CUBEMAP_FLOOR], 0, &st);
    assert_bounds("cubemap_mirror_floor", &st, WIDTH * HEIGHT * 3 / 4);
    run_case(&CASES[CASE_CUBEMAP_TILTED], 0, &st);
    assert_bounds("cubemap_mirror_tilted", &st, WIDTH * HEIGHT * 3 / 4);
}

/* Seamless cube-map filtering (cubemap.c enables it): with faces of 4x4
 * texels (22.5 degrees each) a colour step between two pixels is at most
 * a texel's difference spread over the ~90 pixels a texel covers, on a
 * face or across an edge alike. Without it, each face clamps to its own
 * edge texels and the picture jumps at every face edge by the difference
 * between the two faces' edge texels (measured on llvmpipe: without
 * seamless filtering 0.12 across edges against 0.012 within faces; with it
 * 0.0012 and 0.0034). */
static void test_cubemap_seamless(void **state)
{
    const struct render_case rc = CASES[CASE_CUBEMAP_SEAMLESS];
    struct scn_image img = {0};
    struct scene *scene = NULL;
    render(&rc, &img, &scene);
    struct scn_view_matrices v;
    scn_camera_matrices(&scene->camera, (double)WIDTH / HEIGHT, &v);
    double across = 0, within = 0;
    long across_pairs = 0;
    for (int y = 0; y + 1 < HEIGHT; y++)
        for (int x = 0; x + 1 < WIDTH; x++) {
            double d0[3], d1[3], h[3], r0[3], r1[3];
            if (!trace(&v, rc.mirror, x, y, d0, h))
                continue;
            scn_reflect(d0, rc.mirror->normal, r0);
            int f0, f1;
            double s, t;
            scn_cube_face_uv(r0, &f0, &s, &t);
            for (int k = 0; k < 2; k++) {
                int x1 = x + (k == 0), y1 = y + (k == 1);
                if (!trace(&v, rc.mirror, x1, y1, d1, h))
                    continue;
                scn_reflect(d1, rc.mirror->normal, r1);
                scn_cube_face_uv(r1, &f1, &s, &t);
                const float *p0 = img.pixelsf + 4 * ((size_t)y * WIDTH + (size_t)x);
                const float *p1 = img.pixelsf + 4 * ((size_t)y1 * WIDTH + (size_t)x1);
                double d = 0;
                for (int c = 0; c < 3; c++)
                    d = fmax(d, fabs((double)p0[c] - p1[c]));
                if (f0 != f1) {
                    across = fmax(across, d);
                    across_pairs++;
                } else {
                    within = fmax(within, d);
                }
            }
        }
    print_message("cubemap_seamless           %ld pixel pairs across face edges: largest step "
                  "%.5f; within faces %.5f\n", across_pairs, across, within);
    scn_image_free(&img);
    scn_scene_free(scene);
    assert_true(across_pairs > 100);
    if (!(across <= 3.0 * within + 2e-3))
        fail_msg("a step of %g across cube face edges, %g within faces: seams show", across,
                 within);
}

static void assert_analytic(const char *tag, const struct stats *st)
{
    if (st->compared < WIDTH * HEIGHT * 9 / 10)
        fail_msg("%s: only %ld pixels compared", tag, st->compared);
    if (!(st->mean <= MEAN_BOUND))
        fail_msg("%s: mean error %g > %g", tag, st->mean, MEAN_BOUND);
    if (!((double)st->over_002 <= 0.01 * (double)st->compared))
        fail_msg("%s: %ld of %ld pixels off by more than 0.02", tag, st->over_002,
                 st->compared);
}

static void test_analytic_sky(void **state)
{
    /* sky.glsl against scn_sky_radiance: both effects, both mirrors (the
     * sky above, with the sun and the blocks; the ground below). */
    static const enum case_id analytic[] = {CASE_ANALYTIC_FLOOR, CASE_ANALYTIC_TILTED,
                                            CASE_CUBEMAP_ANALYTIC_TILTED};
    for (size_t i = 0; i < sizeof analytic / sizeof analytic[0]; i++) {
        struct stats st;
        run_case(&CASES[analytic[i]], 0, &st);
        assert_analytic(CASES[analytic[i]].tag, &st);
    }
}

/* ------------------------------------------------------------- fixture */

static int setup(void **state)
{
    /* From the repository root, as the Makefile runs tests. */
    setenv("SCENE_MODULE_DIR", "build/lib/scene/modules", 0);
    scene_bin = getenv("SCENE_TEST_BIN");
    if (!scene_bin || !*scene_bin)
        scene_bin = getenv("SCENE_BIN");
    if (!scene_bin || !*scene_bin)
        scene_bin = "build/bin/scene";
    if (strchr(scene_bin, '\'') || access(scene_bin, X_OK) != 0) {
        fprintf(stderr, "test_fresnel_mirror: no scene binary at '%s' (build it, or set "
                        "SCENE_TEST_BIN)\n", scene_bin);
        return -1;
    }
    struct scn_error err;
    for (int f = 0; f < 6; f++)
        if (scn_texgen(face_generators[f], 0, 0, &faces[f], &err) != 0) {
            fprintf(stderr, "test_fresnel_mirror: %s\n", err.message);
            return -1;
        }
    snprintf(tmpdir, sizeof tmpdir, "/tmp/scn_test_fresnel_XXXXXX");
    char out_dir[320], log_path[320];
    if (!mkdtemp(tmpdir))
        return -1;
    batch_paths(out_dir, sizeof out_dir, log_path, sizeof log_path);
    /* cmocka runs no teardown after a failed setup: clean up here. */
    if (mkdir(out_dir, 0700) != 0 || render_all() != 0) {
        fprintf(stderr, "test_fresnel_mirror: no pictures to compare in %s\n", out_dir);
        scratch_remove_tree(tmpdir);
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    if (!getenv("SCENE_TEST_KEEP"))
        scratch_remove_tree(tmpdir);
    else
        fprintf(stderr, "test_fresnel_mirror: kept %s\n", tmpdir);
    scn_image_free(&spheremap);
    for (int f = 0; f < 6; f++)
        scn_image_free(&faces[f]);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_spheremap_mirror_floor),
        cmocka_unit_test(test_spheremap_mirror_near_singular),
        cmocka_unit_test(test_spheremap_schlick_and_exact),
        cmocka_unit_test(test_cubemap_mirror),
        cmocka_unit_test(test_cubemap_seamless),
        cmocka_unit_test(test_analytic_sky),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
