/* reporter.c -- formats the measurement's messages for the app's reporter. */
#include "reporter.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void bench_report(const struct bench_reporter *reporter, enum bench_report_kind kind,
                const char *fmt, ...)
{
    if (!reporter || !reporter->emit)
        return;
    char text[4096];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    if (n < 0)
        return;
    /* Cut short: keep the promise of whole lines. */
    if ((size_t)n >= sizeof text)
        text[sizeof text - 2] = '\n';
    reporter->emit(reporter->ctx, kind, text);
}
