/* app_messages.c -- the "scene CMD: " prefix on every line the app prints
 * on stderr (app_messages.h). */
#define _GNU_SOURCE /* fopencookie: a FILE whose writes we see */
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

#include "app_messages.h"
#include "utf8.h"

static const char *command;

void app_set_command(const char *name)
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

/* Every line the app prints may quote what a user or a file gave it (an
 * argument, a file name, a library's message): each is made printable
 * (utf8.h) before it reaches the terminal, as the library's errors are. */
static void put_printable(const char *text, size_t len)
{
    char piece[1024];
    while (len > 0) {
        size_t n = len < sizeof piece - 1 ? len : sizeof piece - 1;
        /* Cut between characters, not inside one (a UTF-8 continuation
         * byte begins 10), so that a valid one is not taken for two bad. */
        if (n < len)
            while (n > 1 && ((unsigned char)text[n] & 0xC0) == 0x80)
                n--;
        memcpy(piece, text, n);
        piece[n] = '\0';
        scn_utf8_printable(piece, 1);
        fputs(piece, stderr);
        text += n;
        len -= n;
    }
}

void app_message(const char *fmt, ...)
{
    /* A log line still in the buffer comes first: lines stay in order. */
    if (log_stream)
        fflush(log_stream);
    char small[2048], *text = small;
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0)
        n = 0;
    if ((size_t)n >= sizeof small) {
        char *big = malloc((size_t)n + 1);
        if (big) {
            va_start(ap, fmt);
            vsnprintf(big, (size_t)n + 1, fmt, ap);
            va_end(ap);
            text = big;
        } /* else small holds it cut short, rather than nothing */
    }
    print_prefix();
    /* Without keep_newlines: a message is one line, whatever it quotes. */
    scn_utf8_printable(text, 0);
    fputs(text, stderr);
    fputc('\n', stderr);
    if (text != small)
        free(text);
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
            put_printable(buf + start, i + 1 - start);
            start = i + 1;
            at_line_start = true;
        }
    }
    if (start < size)
        put_printable(buf + start, size - start);
    return (ssize_t)size;
}

FILE *app_log(void)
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
