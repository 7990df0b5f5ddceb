/* cmd_render.c -- `scene render` (one image or a frame sequence, headless)
 * or a batch of scenes; frames encoded and written on worker threads while
 * the next is drawn) and `scene check` (validation only). */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "commands.h"
#include "frame_pipeline.h"
#include "frame_sinks.h"
#include "libscene.h"
#include "progress.h"
#include "render_output.h"
#include "render_output_options.h"
#include "video_pipe.h"

static const char render_help[] =
    "usage: scene render SCENE -o OUTPUT [options]\n"
    "       scene render SCENE... -o DIR/ [options]\n"
    "\n"
    "Render SCENE headless. OUTPUT is chosen by its extension: any image format\n"
    "OpenImageIO writes (.png, .jpg, .tif ... 8-bit; .exr, .hdr float; an unknown\n"
    "extension lists them), a video through the ffmpeg program (.mp4 .mkv .webm\n"
    ".mov .avi .gif), or - for standard output (PNG, or --raw). Files are written\n"
    "atomically: they appear complete or not at all.\n"
    "\n"
    "  -o, --output OUTPUT  the image; with --frames a pattern such as out_%04d.png\n"
    "                       (a video or - takes every frame in order)\n"
    "  --frames A:B         render frames A..B (inclusive), frame N at time\n"
    "                       T0 + N/fps (T0: the scene's \"time\" or --time); any\n"
    "                       chunk renders the same frames the same way\n"
    "  --fps N              frames per second for --frames (default 30)\n"
    "  --float              render into a float target (implied by .exr, .hdr)\n"
    "  --check-finite       render into a float target and report NaN/Inf pixels;\n"
    "                       exits 1 if any\n"
    "  --print-renderer     print the backend's GL renderer string and exit\n"
    SCN_RENDER_OUTPUT_OPTIONS_HELP
    SCN_COMMON_OPTIONS_HELP;

/* Frame numbers stay within int (the %d of a pattern) and a sequence
 * within a million frames. */
#define MAX_FRAME_SPAN 1000000L
/* A pattern's field width: enough for any int, small enough that a name
 * stays a name. */
#define MAX_PATTERN_WIDTH 32
/* Frames per second: INT_MAX frames at MIN_FPS are about 2e12 seconds. */
#define MIN_FPS 1e-3
#define MAX_FPS 1e4
/* A command line's scenes at most (a batch). */
#define MAX_SCENES 1024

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

/* What one `scene render` command line asks for. */
struct render_request {
    const char *output;
    struct render_output out;
    bool sequence; /* --frames given */
    long first, last;
    double fps;
    bool check_finite;
    struct render_output_options ro;
};

/* The file name of frame f of one scene's output; -1 when it does not fit. */
static int output_path(const struct render_request *rq, const char *scene_path, long f,
                       char *path, size_t size)
{
    int n;
    if (rq->out.kind == OUTPUT_FOLDER)
        return render_output_batch_name(rq->output, scene_path, rq->ro.folder_ext, path, size);
    if (rq->out.kind == OUTPUT_STDOUT)
        n = snprintf(path, size, "standard output");
    else if (rq->out.kind == OUTPUT_IMAGE && rq->sequence)
        n = snprintf(path, size, rq->output, (int)f);
    else
        n = snprintf(path, size, "%s", rq->output);
    return n < 0 || (size_t)n >= size ? -1 : 0;
}

/* Every output of a scene (one file, or each frame's) checked against the
 * scene's inputs: against the scene file alone while sc is NULL (before it
 * is read), then against everything it names. */
static int check_outputs(const struct render_request *rq, const char *scene_path,
                         const struct scene *sc, struct scn_error *err)
{
    if (rq->out.kind == OUTPUT_STDOUT)
        return 0;
    bool per_frame = rq->out.kind == OUTPUT_IMAGE && rq->sequence;
    for (long f = per_frame ? rq->first : 0; f <= (per_frame ? rq->last : 0); f++) {
        char path[4096];
        if (output_path(rq, scene_path, f, path, sizeof path) != 0)
            return scn_fail(err, "-o %s: the name of frame %ld is too long", rq->output, f);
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

/* Draw and read back frame f at time t and hand it to the pipeline. */
static int render_frame(struct scn_session *s, const struct render_request *rq, long f, double t,
                        struct frame_pipeline *pipe, struct scn_error *err)
{
    struct frame *fr = calloc(1, sizeof *fr);
    if (!fr)
        return scn_fail(err, "out of memory for frame %ld", f);
    fr->number = f;
    fr->started = frame_clock();
    /* check_outputs() has made every frame's name already. */
    output_path(rq, s->scene->path, f, fr->path, sizeof fr->path);
    if (scn_renderer_draw(s->renderer, t, NULL, err) < 0 ||
        scn_renderer_read(s->renderer, &fr->image, err) < 0) {
        free(fr);
        return -1;
    }
    if (rq->check_finite) {
        long bad = count_non_finite(&fr->image);
        if (bad) {
            scn_image_free(&fr->image);
            free(fr);
            return scn_fail(err, "%s: %ld non-finite (NaN or Inf) pixels at time %g; no image "
                            "written", s->scene->path, bad, t);
        }
    }
    return frame_pipeline_push(pipe, fr, err);
}

/* One scene: every frame asked for, into the pipeline. `context` carries
 * the GL context from one scene of a batch to the next. */
static int render_scene(const char *scene_path, struct scn_session_options *o,
                        const struct render_request *rq, struct frame_pipeline *pipe,
                        struct scn_session_context *context, struct scn_error *err)
{
    struct scn_session s;
    o->scene_path = scene_path;
    o->context = context;
    /* No output may replace an input: the scene file is checked before it
     * is read, the files it names before any of them is. */
    if (check_outputs(rq, scene_path, NULL, err) < 0 || scn_session_prepare(&s, o, err) < 0)
        return -1;
    if (check_outputs(rq, scene_path, s.scene, err) < 0) {
        scn_session_close(&s);
        return -1;
    }
    if (scn_session_start(&s, o, err) < 0)
        return -1;
    int rc = 0;
    if (!rq->sequence) {
        rc = render_frame(&s, rq, 0, s.scene->time, pipe, err);
    } else {
        for (long f = rq->first; f <= rq->last && rc == 0; f++) {
            /* Time from the frame number alone, so frame N is the same image
             * whichever chunk (or machine) renders it. */
            double t = s.scene->time + (double)f / rq->fps;
            rc = render_frame(&s, rq, f, t, pipe, err);
        }
    }
    scn_session_close_keeping_context(&s, context);
    return rc;
}

static void frame_written(void *ctx, const struct frame *f)
{
    progress_frame(ctx, f->number, frame_clock() - f->started, f->path);
}

/* The size a video's frames have: the scene's, or --size. */
static int video_size(struct scn_session_options *o, const char *scene_path, int *w, int *h,
                      struct scn_error *err)
{
    struct scn_session s;
    o->scene_path = scene_path;
    if (scn_session_prepare(&s, o, err) < 0)
        return -1;
    *w = s.width;
    *h = s.height;
    scn_session_close(&s);
    return 0;
}

/* Render every scene of the command line through one pipeline. A batch
 * keeps going past a scene that fails (each failure reported with its
 * file:line:col) and exits 1 at the end; a single scene stops at its first
 * failure. */
static int run_render(const char *const *scenes, int scene_count, struct scn_session_options *o,
                      struct render_request *rq)
{
    struct scn_error err;
    struct stream_sink stream = {STDOUT_FILENO, rq->ro.raw, {rq->ro.compression}};
    struct scn_encode_options encode = {rq->ro.compression};
    struct video_pipe video;
    bool ordered = rq->out.kind == OUTPUT_STDOUT || rq->out.kind == OUTPUT_VIDEO;
    int total = (int)(rq->sequence ? rq->last - rq->first + 1 : 1) * scene_count;
    struct progress progress;
    /* A single image keeps quiet unless asked (-v says what it wrote). */
    progress_begin(&progress, stderr, total, rq->ro.quiet || total == 1);

    struct frame_pipeline_options po = {
        .workers = ordered ? 1 : rq->ro.encoders,
        .queue_depth = ordered ? 2 : 2 * rq->ro.encoders,
        .sink = frame_sink_file, .sink_ctx = &encode,
        .done = frame_written, .done_ctx = &progress,
    };
    if (rq->out.kind == OUTPUT_STDOUT) {
        po.sink = frame_sink_stream;
        po.sink_ctx = &stream;
    } else if (rq->out.kind == OUTPUT_VIDEO) {
        int w, h;
        if (check_outputs(rq, scenes[0], NULL, &err) < 0 ||
            video_size(o, scenes[0], &w, &h, &err) < 0 ||
            video_pipe_open(&video, rq->output, w, h, rq->fps, &err) < 0) {
            fprintf(stderr, "%s\n", err.message);
            return SCN_EXIT_FAILURE;
        }
        po.sink = video_pipe_frame;
        po.sink_ctx = &video;
    }
    struct frame_pipeline *pipe;
    if (frame_pipeline_start(&pipe, &po, &err) < 0) {
        if (rq->out.kind == OUTPUT_VIDEO)
            video_pipe_close(&video, false, NULL);
        fprintf(stderr, "scene render: %s\n", err.message);
        return SCN_EXIT_FAILURE;
    }
    struct scn_session_context context = {0};
    int failed = 0;
    for (int i = 0; i < scene_count; i++) {
        if (render_scene(scenes[i], o, rq, pipe, &context, &err) == 0)
            continue;
        /* A frame that failed to write stops everything; finish says why. */
        if (frame_pipeline_failed(pipe))
            break;
        progress_end(&progress);
        fprintf(stderr, "%s\n", err.message);
        failed++;
        if (scene_count == 1)
            break;
    }
    int rc = frame_pipeline_finish(pipe, &err);
    progress_end(&progress);
    if (rc < 0) {
        fprintf(stderr, "%s\n", err.message);
        failed++;
    }
    if (rq->out.kind == OUTPUT_VIDEO && video_pipe_close(&video, failed == 0, &err) < 0 &&
        failed == 0) {
        fprintf(stderr, "%s\n", err.message);
        failed++;
    }
    scn_session_context_close(&context);
    if (failed == 0 && o->verbose && rq->out.kind != OUTPUT_STDOUT)
        fprintf(stderr, "wrote %s\n", rq->output);
    if (failed && scene_count > 1)
        fprintf(stderr, "scene render: %d of %d scenes failed\n", failed, scene_count);
    return failed ? SCN_EXIT_FAILURE : SCN_EXIT_OK;
}

/* The checks of a command line that need no scene read; SCN_EXIT_OK or
 * the exit status (the message printed). */
static int check_request(const char *const *scenes, int scene_count, const char *frames,
                         struct render_request *rq, struct scn_session_options *o)
{
    struct scn_error err;
    /* The output's format is the image module's to say. */
    char modules[PATH_MAX + 16];
    snprintf(modules, sizeof modules, "%s/modules", scn_libdir());
    scn_image_set_module_dir(modules);
    if (render_output_classify(rq->output, rq->ro.folder_ext, &rq->out, &err) < 0) {
        fprintf(stderr, "scene render: %s\n", err.message);
        return SCN_EXIT_USAGE;
    }
    if (rq->out.is_float)
        o->float_target = true;
    if (rq->ro.raw && rq->out.kind != OUTPUT_STDOUT) {
        fputs("scene render: --raw writes to standard output (-o -)\n", stderr);
        return SCN_EXIT_USAGE;
    }
    if (rq->out.kind == OUTPUT_STDOUT && isatty(STDOUT_FILENO)) {
        fputs("scene render: -o -: standard output is a terminal; redirect it to a file or "
              "a pipe\n", stderr);
        return SCN_EXIT_USAGE;
    }
    if (rq->out.kind == OUTPUT_VIDEO && video_find_ffmpeg(rq->output, &err) < 0) {
        fprintf(stderr, "scene render: %s\n", err.message);
        return SCN_EXIT_FAILURE;
    }
    if (scene_count > 1 && rq->out.kind != OUTPUT_FOLDER) {
        fprintf(stderr, "scene render: %d scenes need a folder to write into (-o DIR/)\n",
                scene_count);
        return SCN_EXIT_USAGE;
    }
    if (rq->out.kind == OUTPUT_FOLDER && frames) {
        fputs("scene render: --frames writes one scene's frames: give a pattern such as "
              "-o DIR/out_%04d.png\n", stderr);
        return SCN_EXIT_USAGE;
    }
    if (frames) {
        if (parse_frames(frames, &rq->first, &rq->last) < 0) {
            fprintf(stderr, "scene render: --frames %s: expected A:B with 0 <= A <= B <= %d "
                    "and at most %ld frames\n", frames, INT_MAX, MAX_FRAME_SPAN);
            return SCN_EXIT_USAGE;
        }
        rq->sequence = true;
        if (rq->out.kind == OUTPUT_IMAGE && check_pattern(rq->output) < 0) {
            fprintf(stderr, "scene render: -o %s: with --frames the output needs one %%d "
                    "of width at most %d (e.g. out_%%04d.png)\n", rq->output,
                    MAX_PATTERN_WIDTH);
            return SCN_EXIT_USAGE;
        }
    }
    /* Two scenes of a batch must not write one file. */
    for (int i = 0; rq->out.kind == OUTPUT_FOLDER && i < scene_count; i++)
        for (int j = 0; j < i; j++) {
            char a[4096], b[4096];
            if (render_output_batch_name(rq->output, scenes[i], rq->ro.folder_ext, a,
                                         sizeof a) != 0 ||
                render_output_batch_name(rq->output, scenes[j], rq->ro.folder_ext, b,
                                         sizeof b) != 0) {
                fprintf(stderr, "scene render: -o %s: a file name is too long\n", rq->output);
                return SCN_EXIT_USAGE;
            }
            if (strcmp(a, b) == 0) {
                fprintf(stderr, "scene render: %s and %s would both write %s (rename one, or "
                        "render them in two calls)\n", scenes[j], scenes[i], a);
                return SCN_EXIT_USAGE;
            }
        }
    /* Sequences default to fast compression: encoding is most of a frame's
     * cost (docs/tradeoffs.md). */
    if (rq->ro.compression == RENDER_COMPRESSION_UNSET)
        rq->ro.compression = rq->sequence ? SEQUENCE_COMPRESSION : -1;
    return SCN_EXIT_OK;
}

int scn_cmd_render(int argc, char **argv)
{
    struct scn_session_options o;
    memset(&o, 0, sizeof o);
    o.log = stderr; /* the library's notes and -v lines */
    const char *frames = NULL;
    static const char *scenes[MAX_SCENES];
    int scene_count = 0;
    struct render_request rq;
    memset(&rq, 0, sizeof rq);
    rq.fps = 30;
    render_output_options_default(&rq.ro);
    bool print_renderer = false;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int c = scn_parse_common(argc, argv, &i, &o, "render");
        if (c == 0)
            c = render_parse_output_option(argc, argv, &i, &rq.ro);
        if (c < 0)
            return SCN_EXIT_USAGE;
        if (c > 0)
            continue;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            fputs(render_help, stdout);
            return 0;
        } else if ((strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) && i + 1 < argc) {
            rq.output = argv[++i];
        } else if (strcmp(a, "--frames") == 0 && i + 1 < argc) {
            frames = argv[++i];
        } else if (strcmp(a, "--fps") == 0 && i + 1 < argc) {
            char *end;
            rq.fps = strtod(argv[++i], &end);
            /* From below too: a frame's time N / fps must stay finite and
             * within the range of a scene's own numbers. */
            if (*end || !(rq.fps >= MIN_FPS && rq.fps <= MAX_FPS)) {
                fprintf(stderr, "scene render: --fps %s: expected a number in [%g, %g]\n",
                        argv[i], MIN_FPS, MAX_FPS);
                return SCN_EXIT_USAGE;
            }
        } else if (strcmp(a, "--print-renderer") == 0) {
            print_renderer = true;
        } else if (strcmp(a, "--float") == 0) {
            o.float_target = true;
        } else if (strcmp(a, "--check-finite") == 0) {
            rq.check_finite = true;
            o.float_target = true;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "scene render: unknown option '%s' (see scene render --help)\n", a);
            return SCN_EXIT_USAGE;
        } else if (scene_count < MAX_SCENES) {
            scenes[scene_count++] = a;
        } else {
            fprintf(stderr, "scene render: more than %d scenes\n", MAX_SCENES);
            return SCN_EXIT_USAGE;
        }
    }
    if (print_renderer) {
        struct scn_error perr;
        char text[512];
        if (scn_backend_renderer(o.backend ? o.backend : "osmesa", text, sizeof text, &perr) < 0) {
            fprintf(stderr, "%s\n", perr.message);
            return SCN_EXIT_FAILURE;
        }
        printf("%s\n", text);
        return SCN_EXIT_OK;
    }
    if (scene_count == 0 || !rq.output) {
        fputs("scene render: needs SCENE and -o FILE (see scene render --help)\n", stderr);
        return SCN_EXIT_USAGE;
    }
    int status = check_request(scenes, scene_count, frames, &rq, &o);
    if (status != SCN_EXIT_OK)
        return status;
    return run_render(scenes, scene_count, &o, &rq);
}

static const char check_help[] =
    "usage: scene check SCENE [options]\n"
    "\n"
    "Parse and validate SCENE, load the effects it names and validate their\n"
    "parameters, read every image file it uses as render would; render nothing.\n"
    "Exits 0 when valid, 1 with one message naming file:line:col otherwise.\n"
    "\n" SCN_COMMON_OPTIONS_HELP;

int scn_cmd_check(int argc, char **argv)
{
    struct scn_session_options o;
    memset(&o, 0, sizeof o);
    o.log = stderr; /* the library's notes and -v lines */
    for (int i = 1; i < argc; i++) {
        int c = scn_parse_common(argc, argv, &i, &o, "check");
        if (c < 0)
            return SCN_EXIT_USAGE;
        if (c > 0)
            continue;
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            fputs(check_help, stdout);
            return 0;
        }
        if (argv[i][0] == '-' || o.scene_path) {
            fprintf(stderr, "scene check: unexpected argument '%s'\n", argv[i]);
            return SCN_EXIT_USAGE;
        }
        o.scene_path = argv[i];
    }
    if (!o.scene_path) {
        fputs("scene check: needs SCENE (see scene check --help)\n", stderr);
        return SCN_EXIT_USAGE;
    }
    struct scn_session s;
    struct scn_error err;
    if (scn_session_prepare(&s, &o, &err) < 0) {
        fprintf(stderr, "%s\n", err.message);
        return SCN_EXIT_FAILURE;
    }
    int rc = scn_assets_check_files(s.scene, &s.plan, &err);
    if (rc < 0)
        fprintf(stderr, "%s\n", err.message);
    if (rc == 0)
        printf("%s: ok (%d objects, %d effects)\n", s.scene->path, s.scene->object_count,
               s.plan.effect_count);
    scn_session_close(&s);
    return rc < 0 ? SCN_EXIT_FAILURE : SCN_EXIT_OK;
}
