/* error.h -- errors as values: a message filled in by the callee.
 *
 * Every core function that can fail returns 0 or -1 and writes one line into
 * a caller-owned struct scn_error. The library (core/) and the measurement
 * (bench/) never print or exit on their own; the app (app/) prints the
 * message and chooses the exit status.
 */
#ifndef SCN_ERROR_H
#define SCN_ERROR_H

#include <stdarg.h>

#define SCN_ERROR_SIZE 1024

struct scn_error {
    char message[SCN_ERROR_SIZE];
};

/* Format into err (if non-NULL) and return -1, so callers can write
 * `return scn_fail(err, "...", ...);`. */
int scn_fail(struct scn_error *err, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
int scn_vfail(struct scn_error *err, const char *fmt, va_list ap);

/* Prefix an existing message ("context: message"), for adding the file or
 * the object that a lower-level error came from. */
int scn_fail_prefix(struct scn_error *err, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

#endif /* SCN_ERROR_H */
