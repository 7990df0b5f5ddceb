/* error.c -- formatting of error values (see error.h). */
#include "error.h"

#include <stdio.h>
#include <string.h>

#include "utf8.h"

/* A message is one line of printable text whatever it quotes: a newline
 * or other control character (C0 or C1) from a file name, a scene string
 * or a library becomes '?' (utf8.h). */
static void one_line(char *message)
{
    scn_utf8_printable(message, 0);
}

int scn_vfail(struct scn_error *err, const char *fmt, va_list ap)
{
    if (err) {
        vsnprintf(err->message, sizeof err->message, fmt, ap);
        one_line(err->message);
    }
    return -1;
}

int scn_fail(struct scn_error *err, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    scn_vfail(err, fmt, ap);
    va_end(ap);
    return -1;
}

int scn_fail_prefix(struct scn_error *err, const char *fmt, ...)
{
    if (!err)
        return -1;
    char prefix[SCN_ERROR_SIZE];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(prefix, sizeof prefix, fmt, ap);
    va_end(ap);
    char old[SCN_ERROR_SIZE];
    memcpy(old, err->message, sizeof old);
    old[sizeof old - 1] = '\0';
    /* Assembled by hand: the message is cut, never overflowed, when the two
     * together exceed the buffer. */
    size_t cap = sizeof err->message - 1, used = 0;
    size_t a = strlen(prefix), b = strlen(old);
    if (a > cap)
        a = cap;
    memcpy(err->message, prefix, a);
    used = a;
    if (used + 2 <= cap) {
        memcpy(err->message + used, ": ", 2);
        used += 2;
    }
    if (b > cap - used)
        b = cap - used;
    memcpy(err->message + used, old, b);
    used += b;
    err->message[used] = '\0';
    one_line(err->message);
    return -1;
}
