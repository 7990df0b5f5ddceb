/* app_messages.c -- the "scene CMD: " prefix on every line the app prints
 * on stderr (app_messages.h). */
#define _GNU_SOURCE /* fopencookie: a FILE whose writes we see */
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <sys/types.h>

#include "app_messages.h"

static const char *command;

void scn_app_set_command(const char *name)
{
    command = name;
}

static void print_prefix(void)
{
    if (command)
        fprintf(stderr, "scene %s: ", command);
    else
        fputs("scene: ", stderr);
}

static FILE *log_stream;

void scn_app_message(const char *fmt, ...)
{
    /* A log line still in the buffer comes first: lines stay in order. */
    if (log_stream)
        fflush(log_stream);
    print_prefix();
    va_list ap;
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

/* The log stream's writer: the prefix before the first byte of each line. */
static bool at_line_start = true;

static ssize_t write_prefixed(void *cookie, const char *buf, size_t size)
{
    (void)cookie;
    size_t start = 0;
    for (size_t i = 0; i < size; i++) {
        if (at_line_start) {
            print_prefix();
            at_line_start = false;
        }
        if (buf[i] == '\n') {
            fwrite(buf + start, 1, i + 1 - start, stderr);
            start = i + 1;
            at_line_start = true;
        }
    }
    if (start < size)
        fwrite(buf + start, 1, size - start, stderr);
    return (ssize_t)size;
}

FILE *scn_app_log(void)
{
    if (log_stream)
        return log_stream;
    cookie_io_functions_t io = {NULL, write_prefixed, NULL, NULL};
    log_stream = fopencookie(NULL, "w", io);
    if (!log_stream)
        return stderr;
    /* Whole lines reach stderr at once, as the app's own messages do. */
    setvbuf(log_stream, NULL, _IOLBF, 0);
    return log_stream;
}
