/* file_read.c -- non-blocking open of user-named files, regular files only
 * (file_read.h). */
#include "file_read.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *kind_of(mode_t mode)
{
    if (S_ISDIR(mode))
        return "a folder";
    if (S_ISFIFO(mode))
        return "a FIFO";
    if (S_ISCHR(mode))
        return "a character device";
    if (S_ISBLK(mode))
        return "a block device";
    if (S_ISSOCK(mode))
        return "a socket";
    return "a special file";
}

static int open_regular_fd(const char *path, struct scn_error *err)
{
    if (!path || !*path) {
        scn_fail(err, "no file name to read");
        return -1;
    }
    /* O_NONBLOCK: opening a FIFO for reading returns at once instead of
     * waiting for a writer; O_NOCTTY: a terminal named by mistake does not
     * become ours. */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        int e = errno;
        scn_fail(err, "%s: cannot read: %s", path, strerror(e));
        errno = e; /* callers may tell ENOENT from the rest */
        return -1;
    }
    struct stat st;
    if (fstat(fd, &st) != 0) {
        int e = errno;
        close(fd);
        scn_fail(err, "%s: cannot read: %s", path, strerror(e));
        return -1;
    }
    if (!S_ISREG(st.st_mode)) {
        close(fd);
        errno = S_ISDIR(st.st_mode) ? EISDIR : EINVAL;
        if (S_ISDIR(st.st_mode))
            scn_fail(err, "%s: cannot read: %s", path, strerror(EISDIR));
        else
            scn_fail(err, "%s: is %s, not a regular file", path, kind_of(st.st_mode));
        return -1;
    }
    int flags = fcntl(fd, F_GETFL);
    if (flags < 0 || fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) {
        int e = errno;
        close(fd);
        scn_fail(err, "%s: cannot read: %s", path, strerror(e));
        return -1;
    }
    return fd;
}

FILE *scn_file_open_regular(const char *path, struct scn_error *err)
{
    int fd = open_regular_fd(path, err);
    if (fd < 0)
        return NULL;
    FILE *f = fdopen(fd, "rb");
    if (!f) {
        int e = errno;
        close(fd);
        scn_fail(err, "%s: cannot read: %s", path, strerror(e));
    }
    return f;
}

int scn_file_check_regular(const char *path, struct scn_error *err)
{
    int fd = open_regular_fd(path, err);
    if (fd < 0)
        return -1;
    close(fd);
    return 0;
}

char *scn_read_text_file(const char *path, size_t *length, struct scn_error *err)
{
    /* Regular files only: a FIFO #included by an effect would block the
     * compile forever. */
    FILE *f = scn_file_open_regular(path, err);
    if (!f)
        return NULL;
    struct stat st;
    if (fstat(fileno(f), &st) != 0) {
        scn_fail(err, "%s: cannot read: %s", path, strerror(errno));
        fclose(f);
        return NULL;
    }
    if (st.st_size > (1 << 20)) {
        scn_fail(err, "%s: larger than 1 MiB", path);
        fclose(f);
        return NULL;
    }
    char *text = malloc((size_t)st.st_size + 1);
    size_t n = text ? fread(text, 1, (size_t)st.st_size, f) : 0;
    int failed = !text || ferror(f);
    fclose(f);
    if (failed) {
        free(text);
        scn_fail(err, "%s: read error", path);
        return NULL;
    }
    text[n] = '\0';
    if (length)
        *length = n;
    return text;
}
