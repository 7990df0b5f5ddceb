/* file_read.h -- opening a file the user named, for reading, without
 * blocking on what is not a regular file.
 *
 * fopen() of a FIFO blocks until a writer comes (forever, for a scene file
 * or a GLSL #include named by mistake), and a character device such as
 * /dev/zero never ends. scn_file_open_regular() opens with O_NONBLOCK,
 * refuses anything but a regular file in one message ("is a folder", "is a
 * FIFO, not a regular file" ...), then clears O_NONBLOCK so reads behave
 * as usual.
 */
#ifndef SCN_FILE_READ_H
#define SCN_FILE_READ_H

#include <stddef.h>
#include <stdio.h>

#include "error.h"

/* A FILE opened "rb" on a regular file, or NULL with err set to
 * "PATH: cannot read: ..." or "PATH: is a FIFO, not a regular
 * file" (and errno set: ENOENT for a missing file, EISDIR, EINVAL ...). */
FILE *scn_file_open_regular(const char *path, struct scn_error *err);

/* The same check without keeping the file open (for files that a library
 * opens by name afterwards, such as images through OpenImageIO). */
int scn_file_check_regular(const char *path, struct scn_error *err);

/* Read a whole text file (bounded to 1 MiB); NUL-terminated. */
char *scn_read_text_file(const char *path, size_t *length, struct scn_error *err);

#endif /* SCN_FILE_READ_H */
