/* render_envbake.c -- the frame each environment's sphere map is looked up
 * in, and the re-bake of generated sphere maps for a camera that moved
 * (scn_renderer_follow_camera, render.h; envframe.h says why). */
#include "render_internal.h"

#include <math.h>
#include <string.h>
#include <time.h>

#include "envframe.h"
#include "texgen.h"
#include "textures.h"

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void camera_eye_to_world(const struct scn_camera *camera, double out[9])
{
    struct scn_view_matrices view;
    scn_camera_matrices(camera, 1.0, &view);
    scn_view_eye_to_world3(&view, out);
}

void scn_render_init_env_frames(struct scn_renderer *r)
{
    double eye_to_world[9];
    camera_eye_to_world(&r->scene->camera, eye_to_world);
    for (int e = 0; e < r->scene->environment_count; e++) {
        const struct scn_environment *env = &r->scene->environments[e];
        struct env_spheremap *m = &r->env_maps[e];
        m->mode = (int)scn_env_spheremap_mode(env);
        /* What core/assets.c baked a generated map in, or the fixed axes. */
        scn_env_spheremap_frame(env, eye_to_world, m->frame);
    }
}

void scn_render_free_env_bakes(struct scn_renderer *r)
{
    for (int e = 0; r->env_maps && e < r->scene->environment_count; e++)
        scn_image_free(&r->env_maps[e].staging);
}

/* Whether two rotations differ by more than rounding. */
static bool frames_differ(const double a[9], const double b[9])
{
    for (int i = 0; i < 9; i++)
        if (!(fabs(a[i] - b[i]) <= 1e-12))
            return true;
    return false;
}

bool scn_renderer_follow_pending(const struct scn_renderer *r, const struct scn_camera *camera)
{
    double eye_to_world[9];
    camera_eye_to_world(camera ? camera : &r->scene->camera, eye_to_world);
    /* The same tests as scn_renderer_follow_camera's, which this answers for. */
    for (int e = 0; e < r->scene->environment_count; e++) {
        const struct env_spheremap *m = &r->env_maps[e];
        if (m->mode != SCN_SPHEREMAP_BAKED || !r->env_sphere[e] || m->size <= 0)
            continue;
        if (m->staging.width || frames_differ(m->frame, eye_to_world))
            return true;
    }
    return false;
}

int scn_renderer_follow_camera(struct scn_renderer *r, const struct scn_camera *camera,
                               double budget_seconds, struct scn_error *err)
{
    double eye_to_world[9];
    camera_eye_to_world(camera ? camera : &r->scene->camera, eye_to_world);
    double start = now_seconds();
    int replaced = 0;
    for (int e = 0; e < r->scene->environment_count; e++) {
        struct env_spheremap *m = &r->env_maps[e];
        if (m->mode != SCN_SPHEREMAP_BAKED || !r->env_sphere[e] || m->size <= 0)
            continue;
        if (!m->staging.width) {
            if (!frames_differ(m->frame, eye_to_world))
                continue;
            if (scn_image_alloc(&m->staging, m->size, m->size, false, err) < 0)
                return -1;
            memcpy(m->staging_frame, eye_to_world, sizeof m->staging_frame);
            m->next_row = 0;
        }
        /* At least one row per call, so a bake always finishes. */
        do {
            scn_texgen_sky_spheremap_rows(&m->staging, m->staging_frame, m->next_row,
                                          m->next_row + 1);
            m->next_row++;
        } while (m->next_row < m->size &&
                 (budget_seconds <= 0 || now_seconds() - start < budget_seconds));
        if (m->next_row < m->size)
            return replaced; /* the budget is spent: go on next call */
        if (scn_texture_replace_spheremap(r->env_sphere[e], &m->staging, err) < 0)
            return -1;
        memcpy(m->frame, m->staging_frame, sizeof m->frame);
        scn_image_free(&m->staging);
        replaced++;
    }
    return replaced;
}
