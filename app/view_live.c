/* view_live.c -- the window's reloads on save and its title (view_live.h). */
#include <stdio.h>
#include <string.h>

#include "app_messages.h"
#include "view_live.h"

/* How often the files are looked at, and the title rewritten: often enough
 * to feel immediate, rarely enough to cost nothing. */
#define RELOAD_PERIOD_S 0.25
#define TITLE_PERIOD_S 0.5
/* The frame time's smoothing: each frame moves it this share of the way. */
#define FRAME_SMOOTHING 0.1

static void show_title(struct app_view_live *l, const struct scn_session *s)
{
    char title[SCN_ERROR_SIZE + 512];
    int n = snprintf(title, sizeof title, "%s", s->scene->path);
    if (l->frame_ms > 0 && n >= 0 && (size_t)n < sizeof title)
        n += snprintf(title + n, sizeof title - (size_t)n, " - %.1f ms", l->frame_ms);
    l->shown_ms = l->frame_ms;
    if (l->error[0] && n >= 0 && (size_t)n < sizeof title)
        snprintf(title + n, sizeof title - (size_t)n, " - error: %s", l->error);
    s->backend->set_title(s->ctx, title);
}

void app_view_live_init(struct app_view_live *l, const char *scene_path, double now)
{
    memset(l, 0, sizeof *l);
    app_file_watch_init(&l->scene_file, scene_path);
    l->last_check = l->last_title = now;
}

/* A failure is printed once (the poll reports each content once) and
 * stays in the title until a reload succeeds. */
static void keep_error(struct app_view_live *l, const struct scn_session *s,
                       const struct scn_error *err)
{
    app_message("%s", err->message);
    snprintf(l->error, sizeof l->error, "%s", err->message);
    show_title(l, s);
}

enum app_view_reload app_view_live_reload(struct app_view_live *l, struct scn_session *s,
                                          const struct scn_session_options *o, double now)
{
    if (now - l->last_check < RELOAD_PERIOD_S)
        return APP_VIEW_UNCHANGED;
    l->last_check = now;
    struct scn_error err;
    if (app_file_watch_poll(&l->scene_file)) {
        if (scn_session_reload_scene(s, o, &err) < 0) {
            keep_error(l, s, &err);
            return APP_VIEW_UNCHANGED;
        }
        app_message("reloaded scene %s", s->scene->path);
        l->error[0] = '\0';
        show_title(l, s);
        return APP_VIEW_NEW_SCENE;
    }
    int n = scn_renderer_reload_changed(s->renderer, &err);
    if (n < 0) {
        keep_error(l, s, &err);
    } else if (n > 0) {
        app_message("reloaded %d program%s", n, n == 1 ? "" : "s");
        l->error[0] = '\0';
        show_title(l, s);
        return APP_VIEW_PROGRAMS;
    }
    return APP_VIEW_UNCHANGED;
}

double app_view_live_wait_s(const struct app_view_live *l, double now)
{
    double left = l->last_check + RELOAD_PERIOD_S - now;
    return left > 0 ? left : 0;
}

/* The frame's own time, not the time since the last frame: a window that
 * draws only on change may have waited seconds in between. */
void app_view_live_frame(struct app_view_live *l, const struct scn_session *s,
                         double frame_s, double now)
{
    double ms = frame_s * 1e3;
    l->frame_ms = l->frame_ms > 0 ? l->frame_ms + FRAME_SMOOTHING * (ms - l->frame_ms) : ms;
    if (now - l->last_title >= TITLE_PERIOD_S) {
        l->last_title = now;
        show_title(l, s);
    }
}

void app_view_live_idle(struct app_view_live *l, const struct scn_session *s, double now)
{
    if (l->frame_ms != l->shown_ms) {
        l->last_title = now;
        show_title(l, s);
    }
}
