/* cmd_render.c -- `scene render` (one image or a frame sequence, headless)
 * and `scene check` (validation only). */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "commands.h"
#include "libscene.h"

/* What the command line asked for, beyond the scene options. */
struct render_args {
    struct scn_session_options o;
    const char *output, *frames;
    double fps;
    bool check_finite, print_renderer;
};

enum { OPT_FRAMES = SCN_OPT_OWN, OPT_FPS, OPT_FLOAT, OPT_CHECK_FINITE, OPT_PRINT_RENDERER };

static const struct scn_option render_options[] = {
    {'o', "output", "FILE", "the image; with --frames a pattern such as out_%04d.png", 0},
    {OPT_FRAMES, "frames", "A:B",
     "render frames A..B (inclusive), frame N at time\nT0 + N/fps (T0: the scene's \"time\" or "
     "--time); any\nchunk renders the same frames the same way", 0},
    {OPT_FPS, "fps", "N", "frames per second for --frames (default 30)", 0},
    {OPT_FLOAT, "float", NULL, "render into a float target (implied by .exr)", 0},
    {OPT_CHECK_FINITE, "check-finite", NULL,
     "render into a float target and report NaN/Inf pixels;\nexits 1 if any", 0},
    {OPT_PRINT_RENDERER, "print-renderer", NULL, "print the backend's GL renderer string and exit",
     0},
    {0, NULL, NULL, NULL, 0},
};

static const struct scn_command_spec render_spec = {
    "render", "SCENE -o FILE [options]",
    "Render SCENE headless into FILE: .png (8-bit) or .exr (float). The file is\n"
    "written atomically: it appears complete or not at all.\n",
    render_options, SCN_COMMON_ALL, NULL,
};

/* Frame numbers stay within int (the %d of a pattern) and a sequence
 * within a million frames. */
#define MAX_FRAME_SPAN 1000000L
/* A pattern's field width: enough for any int, small enough that a name
 * stays a name. */
#define MAX_PATTERN_WIDTH 32
/* Frames per second: INT_MAX frames at MIN_FPS are about 2e12 seconds. */
#define MIN_FPS 1e-3
#define MAX_FPS 1e4

/* A frame pattern must hold exactly one integer conversion (%d, %04d ...)
 * of at most MAX_PATTERN_WIDTH digits, and nothing else printf would
 * interpret. */
static int check_pattern(const char *pattern)
{
    int conversions = 0;
    for (const char *p = pattern; *p; p++) {
        if (*p != '%')
            continue;
        p++;
        if (*p == '%')
            continue;
        long width = 0;
        while (*p >= '0' && *p <= '9') {
            width = width * 10 + (*p - '0');
            if (width > MAX_PATTERN_WIDTH)
                return -1;
            p++;
        }
        if (*p != 'd')
            return -1;
        conversions++;
    }
    return conversions == 1 ? 0 : -1;
}

/* A whole number in 0..INT_MAX at the start of text; -1 when there is
 * none, it overflows, or it is negative. */
static int parse_frame_number(const char *text, char **end, long *out)
{
    errno = 0;
    long v = strtol(text, end, 10);
    if (*end == text || errno == ERANGE || v < 0 || v > INT_MAX)
        return -1;
    *out = v;
    return 0;
}

static int parse_frames(const char *text, long *first, long *last)
{
    char *end;
    if (parse_frame_number(text, &end, first) != 0 || *end != ':')
        return -1;
    const char *b = end + 1;
    if (parse_frame_number(b, &end, last) != 0 || *end || *last < *first ||
        *last - *first >= MAX_FRAME_SPAN)
        return -1;
    return 0;
}

/* The file name of frame f; -1 when it does not fit. */
static int frame_path(const char *pattern, long f, char *path, size_t size)
{
    int n = snprintf(path, size, pattern, (int)f);
    return n < 0 || (size_t)n >= size ? -1 : 0;
}

/* Every output (one file, or each frame's) checked against the scene's
 * inputs: against the scene file alone while sc is NULL (before it is
 * read), then against everything it names. */
static int check_outputs(const char *output, bool frames, long first, long last,
                         const char *scene_path, const struct scene *sc,
                         struct scn_error *err)
{
    for (long f = frames ? first : 0; f <= (frames ? last : 0); f++) {
        char path[4096];
        if (!frames)
            snprintf(path, sizeof path, "%s", output);
        else if (frame_path(output, f, path, sizeof path) != 0)
            return scn_fail(err, "-o %s: the name of frame %ld is too long", output, f);
        int rc = sc ? scn_output_not_scene_input(path, sc, err)
                    : scn_output_not(path, scene_path, "the scene file", err);
        if (rc != 0)
            return -1;
    }
    return 0;
}

static long count_non_finite(const struct scn_image *img)
{
    long bad = 0;
    size_t n = (size_t)img->width * (size_t)img->height;
    for (size_t i = 0; i < n; i++) {
        const float *px = img->pixelsf + 4 * i;
        if (!isfinite(px[0]) || !isfinite(px[1]) || !isfinite(px[2]) || !isfinite(px[3]))
            bad++;
    }
    return bad;
}

static void progress(int done, int total)
{
    int width = 40, filled = total ? done * width / total : width;
    fprintf(stderr, "\r[");
    for (int i = 0; i < width; i++)
        fputc(i < filled ? '#' : '.', stderr);
    fprintf(stderr, "] %d/%d", done, total);
    if (done == total)
        fputc('\n', stderr);
    fflush(stderr);
}

static int render_one(struct scn_session *s, double t, const char *path, bool check_finite,
                      struct scn_error *err)
{
    if (scn_renderer_draw(s->renderer, t, NULL, err) < 0)
        return -1;
    struct scn_image img;
    if (scn_renderer_read(s->renderer, &img, err) < 0)
        return -1;
    if (check_finite) {
        long bad = count_non_finite(&img);
        if (bad) {
            scn_image_free(&img);
            return scn_fail(err, "%s: %ld non-finite (NaN or Inf) pixels at time %g; no image "
                            "written", s->scene->path, bad, t);
        }
    }
    int rc = scn_image_write(path, &img, err);
    scn_image_free(&img);
    return rc;
}

/* Frames per second: from below too, a frame's time N / fps must stay
 * finite and within the range of a scene's own numbers. */
static int parse_fps(const char *text, double *fps)
{
    char *end;
    *fps = strtod(text, &end);
    if (end == text || *end || !(*fps >= MIN_FPS && *fps <= MAX_FPS)) {
        scn_app_message("--fps %s: expected a number in [%g, %g]", text, MIN_FPS, MAX_FPS);
        return -1;
    }
    return 0;
}

static int render_option(void *ctx, int id, const char *value)
{
    struct render_args *r = ctx;
    switch (id) {
    case 'o': r->output = value; return 0;
    case OPT_FRAMES: r->frames = value; return 0;
    case OPT_FPS: return parse_fps(value, &r->fps);
    case OPT_FLOAT: r->o.float_target = true; return 0;
    case OPT_CHECK_FINITE: r->check_finite = r->o.float_target = true; return 0;
    case OPT_PRINT_RENDERER: r->print_renderer = true; return 0;
    case SCN_OPT_ARGUMENT:
        if (r->o.scene_path) {
            scn_app_message("unexpected argument '%s'", value);
            return -1;
        }
        r->o.scene_path = value;
        return 0;
    }
    return -1;
}

int scn_cmd_render(int argc, char **argv)
{
    struct render_args r = {.fps = 30};
    scn_session_options_init(&r.o);
    enum scn_parse_result parsed =
        scn_options_parse(&render_spec, argc, argv, &r.o, render_option, &r);
    if (parsed != SCN_PARSE_GO_ON)
        return scn_parse_exit_status(parsed);
    struct scn_session_options o = r.o;
    const char *output = r.output, *frames = r.frames;
    double fps = r.fps;
    bool check_finite = r.check_finite, print_renderer = r.print_renderer;
    if (print_renderer) {
        struct scn_error perr;
        char text[512];
        if (scn_backend_renderer(o.backend ? o.backend : "osmesa", text, sizeof text, &perr) < 0) {
            scn_app_error(&perr);
            return SCN_EXIT_FAILURE;
        }
        printf("%s\n", text);
        return SCN_EXIT_OK;
    }
    if (!o.scene_path || !output) {
        scn_app_message("needs SCENE and -o FILE (see scene render --help)");
        return SCN_EXIT_USAGE;
    }
    const char *ext = strrchr(output, '.');
    if (!ext || (strcmp(ext, ".png") != 0 && strcmp(ext, ".exr") != 0)) {
        scn_app_message("%s: the output must end in .png or .exr", output);
        return SCN_EXIT_USAGE;
    }
    if (strcmp(ext, ".exr") == 0)
        o.float_target = true;
    long first = 0, last = -1;
    if (frames) {
        if (parse_frames(frames, &first, &last) < 0) {
            scn_app_message("--frames %s: expected A:B with 0 <= A <= B <= %d "
                    "and at most %ld frames", frames, INT_MAX, MAX_FRAME_SPAN);
            return SCN_EXIT_USAGE;
        }
        if (check_pattern(output) < 0) {
            scn_app_message("-o %s: with --frames the output needs one %%d "
                    "of width at most %d (e.g. out_%%04d.png)", output, MAX_PATTERN_WIDTH);
            return SCN_EXIT_USAGE;
        }
    }

    struct scn_session s;
    struct scn_error err;
    /* No output may replace an input: the scene file is checked before it
     * is read, the files it names before any of them is. */
    if (check_outputs(output, frames, first, last, o.scene_path, NULL, &err) < 0) {
        scn_app_error(&err);
        return SCN_EXIT_FAILURE;
    }
    if (scn_session_prepare(&s, &o, &err) < 0) {
        scn_app_error(&err);
        return SCN_EXIT_FAILURE;
    }
    if (check_outputs(output, frames, first, last, o.scene_path, s.scene, &err) < 0) {
        scn_app_error(&err);
        scn_session_close(&s);
        return SCN_EXIT_FAILURE;
    }
    if (scn_session_start(&s, &o, &err) < 0) {
        scn_app_error(&err);
        return SCN_EXIT_FAILURE;
    }
    int rc = 0;
    if (!frames) {
        rc = render_one(&s, s.scene->time, output, check_finite, &err);
        if (rc == 0 && o.verbose)
            scn_app_message("wrote %s", output);
    } else {
        bool bar = isatty(STDERR_FILENO);
        int total = (int)(last - first + 1);
        for (long f = first; f <= last && rc == 0; f++) {
            char path[4096];
            /* check_outputs() has made every frame's name already. */
            frame_path(output, f, path, sizeof path);
            /* Time from the frame number alone, so frame N is the same image
             * whichever chunk (or machine) renders it. */
            double t = s.scene->time + (double)f / fps;
            rc = render_one(&s, t, path, check_finite, &err);
            if (bar)
                progress((int)(f - first + 1), total);
        }
    }
    if (rc < 0)
        scn_app_error(&err);
    scn_session_close(&s);
    return rc < 0 ? SCN_EXIT_FAILURE : SCN_EXIT_OK;
}

static const struct scn_command_spec check_spec = {
    "check", "SCENE [options]",
    "Parse and validate SCENE, load the effects it names and validate their\n"
    "parameters, read every image file it uses as render would, compile and link\n"
    "every program render would build (in a small headless context) and check\n"
    "each against its effect's parameters; render nothing. Exits 0 when valid,\n"
    "1 with the message render would give otherwise.\n",
    NULL, SCN_COMMON_ALL, NULL,
};

int scn_cmd_check(int argc, char **argv)
{
    struct scn_session_options o;
    scn_session_options_init(&o);
    enum scn_parse_result parsed =
        scn_options_parse(&check_spec, argc, argv, &o, scn_scene_operand, &o);
    if (parsed != SCN_PARSE_GO_ON)
        return scn_parse_exit_status(parsed);
    if (!o.scene_path) {
        scn_app_message("needs SCENE (see scene check --help)");
        return SCN_EXIT_USAGE;
    }
    struct scn_session s;
    struct scn_error err;
    if (scn_session_prepare(&s, &o, &err) < 0) {
        scn_app_error(&err);
        return SCN_EXIT_FAILURE;
    }
    int rc = scn_assets_check_files(s.scene, &s.plan, &err);
    if (rc == 0)
        rc = scn_session_check_programs(&s, &o, &err);
    if (rc < 0)
        scn_app_error(&err);
    if (rc == 0)
        printf("%s: ok (%d objects, %d effects)\n", s.scene->path, s.scene->object_count,
               s.plan.effect_count);
    scn_session_close(&s);
    return rc < 0 ? SCN_EXIT_FAILURE : SCN_EXIT_OK;
}
