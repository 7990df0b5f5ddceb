/* file_watch.c -- stat polling with a content hash (file_watch.h). */
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "file_watch.h"
#include "libscene.h"

/* FNV-1a of the file's bytes; 0 when it cannot be read (then the next
 * readable content counts as new). */
static uint64_t hash_content(const char *path)
{
    struct scn_error err;
    FILE *f = scn_file_open_regular(path, &err);
    if (!f)
        return 0;
    uint64_t h = 14695981039346656037ull;
    unsigned char buf[8192];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0)
        for (size_t i = 0; i < n; i++)
            h = (h ^ buf[i]) * 1099511628211ull;
    fclose(f);
    return h;
}

static bool stat_file(const char *path, struct timespec *mtime, off_t *size)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return false;
    *mtime = st.st_mtim;
    *size = st.st_size;
    return true;
}

void app_file_watch_init(struct app_file_watch *w, const char *path)
{
    memset(w, 0, sizeof *w);
    w->path = path;
    w->present = stat_file(path, &w->mtime, &w->size);
    w->settled = true;
    w->content_hash = hash_content(path);
}

bool app_file_watch_poll(struct app_file_watch *w)
{
    struct timespec mtime;
    off_t size;
    if (!stat_file(w->path, &mtime, &size)) {
        w->present = false;
        return false;
    }
    bool same = w->present && mtime.tv_sec == w->mtime.tv_sec &&
                mtime.tv_nsec == w->mtime.tv_nsec && size == w->size;
    w->present = true;
    w->mtime = mtime;
    w->size = size;
    if (!same) {
        w->settled = false; /* still being written, perhaps: look again next poll */
        return false;
    }
    if (w->settled)
        return false;
    w->settled = true;
    uint64_t h = hash_content(w->path);
    if (h == 0 || h == w->content_hash)
        return false;
    w->content_hash = h;
    return true;
}
