/* bench_report.c -- the sweep's files: tradeoffs.csv, the generated tables
 * of tradeoffs.md spliced between their markers, the Pareto marks and the
 * targets (bench_sweep.h). */
#include "bench_sweep.h"
#include "libscene.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* The targets. */
#define TARGET_FRAME_MS BENCH_SWEEP_TARGET_FRAME_MS
#define TARGET_PSNR_DB BENCH_SWEEP_TARGET_PSNR_DB
#define TARGET_SLOWDOWN BENCH_SWEEP_TARGET_SLOWDOWN
/* Markdown files larger than this are not ours to splice. */
#define MAX_MARKDOWN_BYTES (4 << 20)

/* --- a growable string ---------------------------------------------------- */

struct text {
    char *s;
    size_t len, cap;
    bool failed;
};

static void text_add(struct text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void text_add(struct text *t, const char *fmt, ...)
{
    if (t->failed)
        return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        size_t room = t->cap - t->len;
        int n = t->s ? vsnprintf(t->s + t->len, room, fmt, ap) : -2;
        va_end(ap);
        if (n == -1) {
            t->failed = true;
            return;
        }
        if (n >= 0 && (size_t)n < room) {
            t->len += (size_t)n;
            return;
        }
        size_t need = t->len + (n > 0 ? (size_t)n : 0) + 1;
        size_t cap = t->cap ? t->cap : 4096;
        while (cap < need && cap < ((size_t)1 << 30))
            cap *= 2;
        if (cap < need) {
            t->failed = true;
            return;
        }
        char *s = realloc(t->s, cap);
        if (!s) {
            t->failed = true;
            return;
        }
        t->s = s;
        t->cap = cap;
    }
}

/* --- helpers ---------------------------------------------------------------- */

static int write_atomically(const char *path, const char *data, size_t length,
                            struct scn_error *err)
{
    return scn_file_replace(path, data, length, err);
}

/* A number for the CSV: "nan", "inf" or fixed-point. */
static void csv_number(struct text *t, double v, int decimals)
{
    if (isnan(v))
        text_add(t, ",nan");
    else if (isinf(v))
        text_add(t, v > 0 ? ",inf" : ",-inf");
    else
        text_add(t, ",%.*f", decimals, v);
}

/* A field without the characters that would break a CSV line. */
static void csv_field(struct text *t, const char *s, bool first)
{
    if (!first)
        text_add(t, ",");
    for (; s && *s; s++)
        text_add(t, "%c", (*s == ',' || *s == '"' || *s == '\n' || *s == '\r') ? '_' : *s);
}

/* Markdown cell text: '|' and newlines would end the cell or the row. */
static void md_cell(struct text *t, const char *s)
{
    text_add(t, " ");
    for (; s && *s; s++)
        text_add(t, "%c", (*s == '|' || *s == '\n' || *s == '\r') ? '/' : *s);
    text_add(t, " |");
}

static void md_number(struct text *t, double v, const char *fmt)
{
    if (isnan(v))
        text_add(t, " – |");
    else if (isinf(v))
        text_add(t, " ∞ |");
    else {
        text_add(t, " ");
        text_add(t, fmt, v);
        text_add(t, " |");
    }
}

/* --- Pareto ------------------------------------------------------------------ */

void bench_sweep_mark_pareto(struct bench_sweep_row *rows, int count)
{
    if (!rows || count <= 0)
        return;
    double *cost = malloc((size_t)count * sizeof *cost);
    double *error = malloc((size_t)count * sizeof *error);
    bool *front = malloc((size_t)count * sizeof *front);
    int *index = malloc((size_t)count * sizeof *index);
    if (cost && error && front && index) {
        for (int i = 0; i < count; i++)
            rows[i].pareto = false;
        for (int i = 0; i < count; i++) {
            /* Once per scene, at its first row. */
            bool first = true;
            for (int j = 0; j < i && first; j++)
                first = rows[j].scene != rows[i].scene;
            if (!first)
                continue;
            int n = 0;
            for (int j = i; j < count; j++)
                if (rows[j].scene == rows[i].scene) {
                    cost[n] = rows[j].ms_median;
                    error[n] = rows[j].score.rmse;
                    index[n++] = j;
                }
            bench_pareto_mark(cost, error, n, front);
            for (int k = 0; k < n; k++)
                rows[index[k]].pareto = front[k];
        }
    }
    free(cost);
    free(error);
    free(front);
    free(index);
}

/* --- CSV ---------------------------------------------------------------------- */

int bench_sweep_write_csv(const char *path, const struct bench_sweep_report *report,
                        struct scn_error *err)
{
    struct text t = {0};
    text_add(&t, "%s\n", BENCH_SWEEP_CSV_HEADER);
    for (int i = 0; i < report->row_count; i++) {
        const struct bench_sweep_row *r = &report->rows[i];
        const struct bench_sweep_scene *sc = &report->scenes[r->scene];
        csv_field(&t, sc->name, true);
        csv_field(&t, r->knob, false);
        csv_field(&t, r->value, false);
        csv_field(&t, sc->reference, false);
        csv_number(&t, r->ms_median, 4);
        csv_number(&t, r->ms_p10, 4);
        csv_number(&t, r->ms_p90, 4);
        csv_number(&t, r->gl_ms, 4);
        csv_number(&t, r->score.rmse, 4);
        csv_number(&t, r->score.psnr, 3);
        csv_number(&t, r->score.mean_abs, 4);
        csv_number(&t, r->score.p99_abs, 3);
        csv_number(&t, r->score.pct_over_3, 4);
        text_add(&t, ",%d,", r->pareto ? 1 : 0);
        if (!isnan(r->predicted))
            text_add(&t, "%.6g", r->predicted);
        text_add(&t, "\n");
    }
    if (t.failed) {
        free(t.s);
        return scn_fail(err, "%s: out of memory", path);
    }
    int rc = write_atomically(path, t.s, t.len, err);
    free(t.s);
    return rc;
}

/* --- Markdown ----------------------------------------------------------------- */

static const struct bench_sweep_row *find_row(const struct bench_sweep_report *report, int scene,
                                            const char *knob, const char *value)
{
    for (int i = 0; i < report->row_count; i++) {
        const struct bench_sweep_row *r = &report->rows[i];
        if (r->scene == scene && strcmp(r->knob, knob) == 0 && strcmp(r->value, value) == 0)
            return r;
    }
    return NULL;
}

static const char *met(bool ok)
{
    return ok ? "**met**" : "**not met**";
}

static void md_targets(struct text *t, const struct bench_sweep_report *report, int scene)
{
    const struct bench_sweep_row *d = find_row(report, scene, "preset", "default");
    if (!d || isnan(d->ms_median)) {
        text_add(t, "- the default preset was not measured\n");
        return;
    }
    text_add(t, "- default preset: %.2f ms per frame (%.0f fps); target <= %.1f ms: %s\n",
             d->ms_median, 1e3 / d->ms_median, TARGET_FRAME_MS,
             met(d->ms_median <= TARGET_FRAME_MS));
    text_add(t, "- default preset: PSNR %.2f dB against the reference; target >= %.0f dB: %s\n",
             d->score.psnr, TARGET_PSNR_DB, met(d->score.psnr >= TARGET_PSNR_DB));
    text_add(t, "- default preset on the Pareto front: %s\n", met(d->pareto));
    const struct bench_sweep_row *fast = NULL;
    for (int i = 0; i < report->row_count; i++) {
        const struct bench_sweep_row *r = &report->rows[i];
        if (r->scene == scene && r->score.psnr >= TARGET_PSNR_DB && !isnan(r->ms_median) &&
            (!fast || r->ms_median < fast->ms_median))
            fast = r;
    }
    const struct bench_sweep_scene *sc = &report->scenes[scene];
    if (fast && sc->ab_rounds > 0 && sc->ab_row >= 0 && sc->ab_row < report->row_count) {
        const struct bench_sweep_row *ab = &report->rows[sc->ab_row];
        text_add(t, "- fastest row reaching %.0f dB: %s = %s at %.2f ms (%.2f dB); the table's "
                 "figures give the default %.2fx its time. Timed alternately with the default "
                 "(%d rounds, fresh sessions): medians %.2f and %.2f ms, the default %.2fx "
                 "(rounds %.2f–%.2f); target <= %.1fx: %s\n",
                 TARGET_PSNR_DB, fast->knob, fast->value, fast->ms_median, fast->score.psnr,
                 d->ms_median / fast->ms_median, sc->ab_rounds, sc->ab_default_ms,
                 sc->ab_fast_ms, sc->ab_ratio, sc->ab_ratio_min, sc->ab_ratio_max,
                 TARGET_SLOWDOWN, met(sc->ab_ratio <= TARGET_SLOWDOWN));
        if (ab != fast)
            text_add(t, "  (the alternate timing used %s = %s)\n", ab->knob, ab->value);
    } else if (fast)
        text_add(t, "- fastest row reaching %.0f dB: %s = %s at %.2f ms (%.2f dB); the default "
                 "takes %.2fx its time; target <= %.1fx: %s\n", TARGET_PSNR_DB, fast->knob,
                 fast->value, fast->ms_median, fast->score.psnr, d->ms_median / fast->ms_median,
                 TARGET_SLOWDOWN, met(d->ms_median <= TARGET_SLOWDOWN * fast->ms_median));
    else
        text_add(t, "- no row reaches %.0f dB\n", TARGET_PSNR_DB);
}

static void md_scene(struct text *t, const struct bench_sweep_report *report, int scene)
{
    const struct bench_sweep_scene *sc = &report->scenes[scene];
    text_add(t, "\n### %s (%s)\n\nReference: %s\n\n", sc->name, sc->path, sc->reference_text);
    text_add(t, "| | knob | value | ms | p10–p90 ms | GL ms | RMSE | PSNR dB | mean | p99 | "
                "%% > 3/255 | predicted | note |\n");
    text_add(t, "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n");
    for (int i = 0; i < report->row_count; i++) {
        const struct bench_sweep_row *r = &report->rows[i];
        if (r->scene != scene)
            continue;
        text_add(t, "| %s |", r->pareto ? "★" : "");
        md_cell(t, r->knob);
        md_cell(t, r->value);
        md_number(t, r->ms_median, "%.2f");
        if (isnan(r->ms_p10))
            text_add(t, " – |");
        else
            text_add(t, " %.2f–%.2f |", r->ms_p10, r->ms_p90);
        md_number(t, r->gl_ms, "%.2f");
        md_number(t, r->score.rmse, "%.3f");
        md_number(t, r->score.psnr, "%.2f");
        md_number(t, r->score.mean_abs, "%.3f");
        md_number(t, r->score.p99_abs, "%.1f");
        md_number(t, r->score.pct_over_3, "%.3f");
        md_cell(t, r->predicted_text);
        md_cell(t, r->note);
        text_add(t, "\n");
    }
    text_add(t, "\nTargets (%s):\n\n", sc->name);
    md_targets(t, report, scene);
}

int bench_sweep_markdown(const struct bench_sweep_report *report, char **out,
                       struct scn_error *err)
{
    struct text t = {0};
    char when[64] = "";
    time_t now = time(NULL);
    struct tm tm;
    if (localtime_r(&now, &tm))
        strftime(when, sizeof when, "%Y-%m-%d %H:%M", &tm);
    text_add(&t, "%s\n\n", BENCH_SWEEP_MD_BEGIN);
    text_add(&t, "Measured %s on **%s**; backend **%s**; GL renderer **%s**.\n\n", when,
             report->machine, report->backend, report->renderer);
    if (report->width)
        text_add(&t, "Every row at %dx%d", report->width, report->height);
    else
        text_add(&t, "Every row at the scene's own size");
    text_add(&t, ": two passes over the rows (the second in reverse order), each a fresh "
             "session (in one GL context per scene, sharing its linked programs) with %d "
             "warm-up frames, then %d frames (fewer for slow rows, as noted) "
             "timed by the wall clock (draw + glFinish) and by GL timer queries, all at the "
             "scene's time (the water built once), then `scene bench`'s throughput and "
             "read-back loops (not tabled); in the first pass one 8-bit frame is read back "
             "and scored against the scene's reference.",
             report->warmup, (report->frames + 1) / 2);
    if (report->max_samples > 0)
        text_add(&t, " GL_MAX_SAMPLES is %d: a larger `msaa` is clamped to it.",
                 report->max_samples);
    if (report->max_anisotropy > 0)
        text_add(&t, " The largest anisotropy is %g.", report->max_anisotropy);
    text_add(&t, " The sweep took %.0f s.", report->seconds);
    if (!isnan(report->load_min))
        text_add(&t, " The 1-minute load average was %.1f to %.1f before the rows (anything "
                 "above 1 means other work shared the cores and slowed the rows).",
                 report->load_min, report->load_max);
    text_add(&t, "\n\n");
    text_add(&t, "Columns: ★ on the Pareto front (no other row of the scene is both faster and "
                 "more accurate, by median ms and RMSE; equal RMSE is a tie); "
                 "ms the median wall-clock time per frame, p10–p90 its spread (of the less "
                 "disturbed of two passes, the second in reverse row order); GL ms the GL "
                 "timer's median; RMSE, mean and p99 (the 99th percentile of each pixel's "
                 "largest channel error) in 1/255 over R, G, B; %% > 3/255 the pixels with a "
                 "channel more than 3 levels off; predicted: the analytic figure (sphere "
                 "slices: chordal error in pixels at the silhouette; Schlick: its largest "
                 "error in reflectance).\n");
    for (int s = 0; s < report->scene_count; s++)
        md_scene(&t, report, s);
    text_add(&t, "\n%s\n", BENCH_SWEEP_MD_END);
    if (t.failed) {
        free(t.s);
        return scn_fail(err, "out of memory writing the tables");
    }
    *out = t.s;
    return 0;
}

/* The start of the line holding `marker` in text[0..n), or NULL. Only a
 * marker at the start of a line counts (a mention in prose does not). */
static const char *find_marker(const char *text, size_t n, const char *marker)
{
    size_t m = strlen(marker);
    for (size_t i = 0; i + m <= n; i++)
        if ((i == 0 || text[i - 1] == '\n') && memcmp(text + i, marker, m) == 0)
            return text + i;
    return NULL;
}

int bench_sweep_splice(const char *old, size_t old_length, const char *generated, char **out,
                     struct scn_error *err)
{
    if (!generated || !out)
        return scn_fail(err, "splice: invalid arguments");
    struct text t = {0};
    const char *begin = old ? find_marker(old, old_length, BENCH_SWEEP_MD_BEGIN) : NULL;
    const char *end = begin ? find_marker(begin, old_length - (size_t)(begin - old),
                                          BENCH_SWEEP_MD_END) : NULL;
    if (begin && !end) {
        free(t.s);
        return scn_fail(err, "the generated part has a begin marker but no end marker: "
                        "not overwriting (mend the file or remove the marker)");
    }
    if (!old || old_length == 0) {
        text_add(&t, "# Speed against accuracy\n\n%s", generated);
    } else if (!begin) {
        /* Prose without the tables yet: they go at the end. */
        text_add(&t, "%.*s%s\n%s", (int)old_length, old,
                 old[old_length - 1] == '\n' ? "" : "\n", generated);
    } else {
        const char *after = end + strlen(BENCH_SWEEP_MD_END);
        if ((size_t)(after - old) < old_length && *after == '\n')
            after++;
        text_add(&t, "%.*s%s", (int)(begin - old), old, generated);
        text_add(&t, "%.*s", (int)(old_length - (size_t)(after - old)), after);
    }
    if (t.failed) {
        free(t.s);
        return scn_fail(err, "out of memory splicing the tables");
    }
    *out = t.s;
    return 0;
}

int bench_sweep_write_markdown(const char *path, const struct bench_sweep_report *report,
                             struct scn_error *err)
{
    char *old = NULL;
    size_t old_length = 0;
    /* Opened without blocking: a FIFO there is refused below like any
     * other file that is not a regular one. */
    struct scn_error open_err;
    FILE *f = scn_file_open_regular(path, &open_err);
    if (f) {
        struct stat st;
        if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode) ||
            st.st_size > MAX_MARKDOWN_BYTES) {
            fclose(f);
            return scn_fail(err, "%s: not a regular file of at most %d bytes", path,
                            MAX_MARKDOWN_BYTES);
        }
        old = malloc((size_t)st.st_size + 1);
        if (!old) {
            fclose(f);
            return scn_fail(err, "%s: out of memory", path);
        }
        old_length = fread(old, 1, (size_t)st.st_size, f);
        old[old_length] = '\0';
        fclose(f);
    } else if (errno != ENOENT) {
        return scn_fail(err, "%s", open_err.message);
    }
    char *generated = NULL, *text = NULL;
    int rc = bench_sweep_markdown(report, &generated, err);
    if (rc == 0)
        rc = bench_sweep_splice(old, old_length, generated, &text, err);
    if (rc == 0)
        rc = write_atomically(path, text, strlen(text), err);
    free(old);
    free(generated);
    free(text);
    return rc;
}
