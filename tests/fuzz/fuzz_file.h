/* fuzz_file.h -- the fuzz targets that read files by name (images, models):
 * the input written to a fresh temporary file with the extension that picks
 * the reader. */
#ifndef SCN_FUZZ_FILE_H
#define SCN_FUZZ_FILE_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* data[0..size) into $TMPDIR/PREFIX_XXXXXXEXT (or /tmp), its name in
 * path. 0 when all of it was written; -1 (nothing left behind) else. */
static inline int fuzz_write_file(const uint8_t *data, size_t size, const char *prefix,
                                  const char *ext, char *path, size_t path_size)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(path, path_size, "%s/%s_XXXXXX%s", tmp && *tmp ? tmp : "/tmp", prefix, ext);
    int fd = mkstemps(path, (int)strlen(ext));
    if (fd < 0)
        return -1;
    size_t done = 0;
    while (done < size) {
        ssize_t w = write(fd, data + done, size - done);
        if (w <= 0)
            break;
        done += (size_t)w;
    }
    close(fd);
    if (done == size)
        return 0;
    unlink(path);
    return -1;
}

#endif /* SCN_FUZZ_FILE_H */
