/* reporter.h -- where the measurement's lines go. The measurement prints
 * nothing itself: the app hands it a reporter and decides which stream each
 * kind of line reaches (the command line: progress on stderr, the summary on
 * stdout), so a test or another front end can collect them instead. */
#ifndef BENCH_REPORTER_H
#define BENCH_REPORTER_H

enum bench_report_kind {
    BENCH_REPORT_PROGRESS, /* a step done, skipped or failed, as it happens */
    BENCH_REPORT_SUMMARY,  /* the closing line of a finished run */
};

struct bench_reporter {
    /* text: one or more whole lines, each ending in '\n'. */
    void (*emit)(void *ctx, enum bench_report_kind kind, const char *text);
    void *ctx;
};

/* Formats and hands one message to the reporter; a NULL reporter, or one
 * without emit, drops it. A message longer than 4 KiB is cut short. */
void bench_report(const struct bench_reporter *reporter, enum bench_report_kind kind,
                const char *fmt, ...) __attribute__((format(printf, 3, 4)));

#endif /* BENCH_REPORTER_H */
