/* cmd_bench.c -- `scene bench`: its options, and the report of the frame
 * timing (bench/bench_frames.c) or the sweep (bench/bench_sweep.c) it runs. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "commands.h"
#include "libscene.h"

/* What the command line asked for, beyond the scene options. */
struct bench_args {
    struct scn_session_options o;
    int frames, warmup;
    double time_step;
    bool csv;
    const char *sweep;
};

enum { OPT_FRAMES = APP_OPT_OWN, OPT_WARMUP, OPT_CSV, OPT_ANIMATE, OPT_SWEEP };

static const struct app_option bench_options[] = {
    {OPT_FRAMES, "frames", "N", "timed frames (default 60)", 0},
    {OPT_WARMUP, "warmup", "W", "untimed frames first (default 5)", 0},
    {OPT_CSV, "csv", NULL, "one CSV line instead of the report", 0},
    {OPT_ANIMATE, "animate", NULL,
     "advance scene time 1/60 s per frame (the water is rebuilt\non the CPU each frame, as in a "
     "sequence); default: one time", 0},
    {OPT_SWEEP, "sweep", "DIR",
     "run the speed/accuracy sweep (see docs/tradeoffs.md) and\nwrite its tables and plot into "
     "DIR: every quality knob on\nscenes/earth.json and scenes/pool.json (or on SCENE when\n"
     "given), scored against the reference; --size and --set\napply to every row, --quality is "
     "ignored", 0},
    {0, NULL, NULL, NULL, 0},
};

static const struct app_command_spec bench_spec = {
    "bench", "SCENE [options]",
    "Time SCENE's frames: W warm-up frames, then N frames each timed by a GL\n"
    "timer query and by the wall clock (draw + glFinish), then N frames with\n"
    "read-back (8-bit glReadPixels, pipelined through two pixel-buffer objects).\n"
    "Prints medians, the 10th-90th percentile spread, set-up costs (parse,\n"
    "effects, textures, context, compile) and peak memory, with the machine,\n"
    "backend and GL renderer.\n",
    bench_options, APP_COMMON_ALL, NULL,
};

/* A frame count in min..100000. */
static int parse_count(const char *option, const char *text, int min, int *out)
{
    char *end;
    long n = strtol(text, &end, 10);
    /* Out-of-range text saturates at LONG_MAX, above the bound. */
    if (end == text || *end || n < min || n > 100000) {
        app_message("--%s %s: expected a count", option, text);
        return -1;
    }
    *out = (int)n;
    return 0;
}

static int bench_option(void *ctx, int id, const char *value)
{
    struct bench_args *b = ctx;
    switch (id) {
    case OPT_FRAMES: return parse_count("frames", value, 1, &b->frames);
    case OPT_WARMUP: return parse_count("warmup", value, 0, &b->warmup);
    case OPT_CSV: b->csv = true; return 0;
    case OPT_ANIMATE: b->time_step = 1.0 / 60.0; return 0;
    case OPT_SWEEP: b->sweep = value; return 0;
    }
    return app_scene_operand(&b->o, id, value);
}

/* The measurement's reporter on a terminal: progress as it happens on
 * stderr, the closing summary on stdout. */
static void report_to_terminal(void *ctx, enum bench_report_kind kind, const char *text)
{
    /* Progress through the prefixing log stream: "scene bench: " per line. */
    FILE *progress = ctx;
    fputs(text, kind == BENCH_REPORT_SUMMARY ? stdout : progress);
    if (kind != BENCH_REPORT_SUMMARY)
        fflush(progress);
}

int app_cmd_bench(int argc, char **argv)
{
    struct bench_args args = {.frames = 60, .warmup = 5};
    app_session_options_init(&args.o);
    enum app_parse_result parsed =
        app_options_parse(&bench_spec, argc, argv, &args.o, bench_option, &args);
    if (parsed != APP_PARSE_GO_ON)
        return app_parse_exit_status(parsed);
    struct scn_session_options o = args.o;
    int frames = args.frames, warmup = args.warmup;
    double time_step = args.time_step;
    bool csv = args.csv;
    const char *sweep = args.sweep;
    if (sweep) {
        const struct bench_reporter terminal = {report_to_terminal, o.log};
        switch (bench_sweep(&o, sweep, frames, warmup, &terminal)) {
        case SCN_SWEEP_OK: return SCN_EXIT_OK;
        case SCN_SWEEP_BAD_REQUEST: return SCN_EXIT_USAGE;
        default: return SCN_EXIT_FAILURE;
        }
    }
    if (!o.scene_path) {
        app_message("needs SCENE (see scene bench --help)");
        return SCN_EXIT_USAGE;
    }
    struct scn_session s;
    struct scn_error err;
    if (scn_session_open(&s, &o, &err) < 0) {
        app_error(&err);
        return SCN_EXIT_FAILURE;
    }
    struct bench_result r;
    if (bench_frames(&s, warmup, frames, time_step, &r, &err) < 0) {
        app_error(&err);
        scn_session_close(&s);
        return SCN_EXIT_FAILURE;
    }
    const char *backend = s.backend->describe(s.ctx);
    const char *renderer = scn_gl_renderer();
    if (csv) {
        /* scene,size,machine,backend,renderer,animate,wall_ms,gl_ms,readback_ms,
         * wall_p10_p90_ms,throughput_fps,readback_fps,peak_mib */
        printf("%s,%dx%d,\"%s\",\"%s\",\"%s\",%d,%.4f,%.4f,%.4f,%.4f,%.1f,%.1f,%.1f\n",
               s.scene->path, s.width, s.height, bench_machine_description(), backend, renderer,
               time_step > 0, r.wall.median * 1e3, r.gpu.n ? r.gpu.median * 1e3 : NAN,
               r.with_readback.median * 1e3, (r.wall.p90 - r.wall.p10) * 1e3, r.throughput_fps,
               r.readback_fps, bench_peak_rss_mib());
    } else {
        printf("scene:    %s at %dx%d\n", s.scene->path, s.width, s.height);
        printf("machine:  %s\nbackend:  %s\nrenderer: %s\n", bench_machine_description(), backend,
               renderer);
        printf("frames:   %d timed after %d warm-up\n", frames, warmup);
        printf("render only, wall clock (draw + glFinish): median %.3f ms, p10-p90 %.3f-%.3f ms "
               "(%.0f fps)\n", r.wall.median * 1e3, r.wall.p10 * 1e3, r.wall.p90 * 1e3,
               1.0 / r.wall.median);
        if (r.gpu.n)
            printf("render only, GL timer query:             median %.3f ms, p10-p90 %.3f-%.3f "
                   "ms (%.0f fps)\n", r.gpu.median * 1e3, r.gpu.p10 * 1e3, r.gpu.p90 * 1e3,
                   1.0 / r.gpu.median);
        else
            printf("render only, GL timer query:             not available on this driver\n");
        printf("render only, back to back (one glFinish): %.0f fps\n", r.throughput_fps);
        printf("with read-back (8-bit, 2 PBOs):          median %.3f ms per frame, %.0f fps "
               "sustained\n", r.with_readback.median * 1e3, r.readback_fps);
        printf("scene time: %s\n", time_step > 0 ? "advancing 1/60 s a frame (water rebuilt each "
                                                   "frame)" : "fixed (geometry built once)");
        printf("set-up:   parse %.1f ms, effects %.1f ms, textures %.1f ms, context %.1f ms, "
               "upload %.1f ms, compile %.1f ms\n", s.parse_seconds * 1e3, s.plan_seconds * 1e3,
               s.assets_seconds * 1e3, s.context_seconds * 1e3,
               scn_renderer_upload_seconds(s.renderer) * 1e3,
               scn_renderer_compile_seconds(s.renderer) * 1e3);
        printf("process:  %.3f s since start, peak memory %.1f MiB\n", bench_process_seconds(),
               bench_peak_rss_mib());
    }
    scn_session_close(&s);
    return SCN_EXIT_OK;
}
