/* bench_frames.c -- honest frame timing for `scene bench`: warm-up frames,
 * then N timed frames by GL timer queries (GPU time) and by wall clock (draw +
 * glFinish), with and without read-back; the statistics of those times, and
 * the machine and process facts (peak memory, age) printed beside them. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"
#include "libscene.h"

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

void bench_stats_of(double *v, int n, struct bench_stats *out)
{
    memset(out, 0, sizeof *out);
    if (n <= 0)
        return;
    qsort(v, (size_t)n, sizeof v[0], compare_doubles);
    out->median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    out->p10 = v[(n - 1) / 10];
    out->p90 = v[(n - 1) - (n - 1) / 10];
    out->min = v[0];
    out->max = v[n - 1];
    out->n = n;
}

const char *bench_machine_description(void)
{
    static char text[256];
    if (text[0])
        return text;
    char model[160] = "unknown CPU";
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (f) {
        char line[512];
        while (fgets(line, sizeof line, f)) {
            if (strncmp(line, "model name", 10) == 0) {
                char *colon = strchr(line, ':');
                if (colon) {
                    snprintf(model, sizeof model, "%s", colon + 2);
                    model[strcspn(model, "\n")] = '\0';
                }
                break;
            }
        }
        fclose(f);
    }
    snprintf(text, sizeof text, "%s, %ld cores", model, sysconf(_SC_NPROCESSORS_ONLN));
    return text;
}

double bench_peak_rss_mib(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_maxrss / 1024.0; /* ru_maxrss is in KiB on Linux */
}

/* Seconds since this process started, from /proc (start time in clock
 * ticks since boot) and CLOCK_BOOTTIME. */
double bench_process_seconds(void)
{
    FILE *f = fopen("/proc/self/stat", "r");
    if (!f)
        return NAN;
    char buf[2048];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    char *p = strrchr(buf, ')');
    if (!p)
        return NAN;
    /* Fields after the command name: state is field 3; starttime is 22. */
    unsigned long long start = 0;
    int field = 2;
    for (char *tok = strtok(p + 1, " "); tok; tok = strtok(NULL, " ")) {
        field++;
        if (field == 22) {
            start = strtoull(tok, NULL, 10);
            break;
        }
    }
    struct timespec ts;
    clock_gettime(CLOCK_BOOTTIME, &ts);
    double now = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
    return now - (double)start / (double)sysconf(_SC_CLK_TCK);
}

int bench_frames(struct scn_session *s, int warmup, int frames, double time_step,
                     struct bench_result *out, struct scn_error *err)
{
    memset(out, 0, sizeof *out);
    double *wall = calloc((size_t)frames, sizeof *wall);
    double *gpu = calloc((size_t)frames, sizeof *gpu);
    double *readback = calloc((size_t)frames, sizeof *readback);
    GLuint *queries = calloc((size_t)frames, sizeof *queries);
    if (!wall || !gpu || !readback || !queries) {
        free(wall);
        free(gpu);
        free(readback);
        free(queries);
        return scn_fail(err, "out of memory");
    }
    int rc = 0;
    double t = s->scene->time;
    for (int i = 0; i < warmup && rc == 0; i++)
        rc = scn_renderer_draw(s->renderer, t, NULL, err);
    glFinish();
    glGenQueries(frames, queries);
    /* Render only: each frame finished before the next, timed both ways. */
    for (int i = 0; i < frames && rc == 0; i++) {
        double t0 = now_seconds();
        glBeginQuery(GL_TIME_ELAPSED, queries[i]);
        rc = scn_renderer_draw(s->renderer, t + time_step * i, NULL, err);
        glEndQuery(GL_TIME_ELAPSED);
        glFinish();
        wall[i] = now_seconds() - t0;
    }
    int gpu_ok = 0;
    for (int i = 0; i < frames && rc == 0; i++) {
        GLuint64 ns = 0;
        glGetQueryObjectui64v(queries[i], GL_QUERY_RESULT, &ns);
        gpu[i] = (double)ns * 1e-9;
        gpu_ok += ns > 0;
    }
    glDeleteQueries(frames, queries);
    /* Throughput: no synchronisation between frames, the GPU's queue kept
     * full, one glFinish at the end (what a renderer that never waits gets). */
    if (rc == 0) {
        double t0 = now_seconds();
        for (int i = 0; i < frames && rc == 0; i++)
            rc = scn_renderer_draw(s->renderer, t + time_step * i, NULL, err);
        glFinish();
        double total_draw = now_seconds() - t0;
        out->throughput_fps = total_draw > 0 ? frames / total_draw : 0;
    }
    /* With read-back, pipelined: frame i's pixels are fetched while frame
     * i+1 draws (two PBOs), the throughput a sequence render gets. */
    double total = 0;
    if (rc == 0)
        rc = scn_renderer_readback_loop(s->renderer, t, time_step, frames, readback, &total,
                                        err);
    if (rc == 0) {
        bench_stats_of(wall, frames, &out->wall);
        if (gpu_ok == frames)
            bench_stats_of(gpu, frames, &out->gpu);
        bench_stats_of(readback, frames, &out->with_readback);
        out->readback_fps = total > 0 ? frames / total : 0;
    }
    free(wall);
    free(gpu);
    free(readback);
    free(queries);
    return rc;
}
