/* bench.h -- frame timing (bench_frames.c) and the speed/accuracy sweep
 * (bench_sweep.c) behind `scene bench`; the measurement layer, above core/. */
#ifndef BENCH_H
#define BENCH_H

#include "libscene.h"
#include "reporter.h"

struct bench_stats {
    double median, p10, p90, min, max; /* seconds */
    int n;
};

struct bench_result {
    struct bench_stats wall;          /* draw + glFinish, per frame */
    struct bench_stats gpu;           /* GL_TIME_ELAPSED; n == 0 when unavailable */
    struct bench_stats with_readback; /* per frame, pipelined PBO read-back */
    double readback_fps;            /* frames / total time of the read-back run */
    double throughput_fps;          /* frames drawn back to back, one glFinish at the end */
};

/* Sorts v in place. */
void bench_stats_of(double *v, int n, struct bench_stats *out);
/* time_step: seconds of scene time between frames (0: every frame at the
 * scene's time, so animated geometry is built once; > 0: the water is
 * rebuilt on the CPU every frame, as in a sequence). */
int bench_frames(struct scn_session *s, int warmup, int frames, double time_step,
                     struct bench_result *out, struct scn_error *err);
const char *bench_machine_description(void);
double bench_peak_rss_mib(void);
double bench_process_seconds(void);

/* What bench_sweep returned: done, failed on the way, or asked for
 * something it cannot do (the command turns these into its exit status). */
enum bench_sweep_status { SCN_SWEEP_OK = 0, SCN_SWEEP_FAILED = 1, SCN_SWEEP_BAD_REQUEST = 2 };

/* The sweep: every quality knob's settings on the given scenes, each image
 * scored against the reference; writes tradeoffs tables and plot into dir.
 * Its progress and summary go to reporter. Returns an enum bench_sweep_status. */
int bench_sweep(const struct scn_session_options *base, const char *dir, int frames,
                    int warmup, const struct bench_reporter *reporter);

#endif /* BENCH_H */
