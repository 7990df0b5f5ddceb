/* file_watch.h -- noticing, by polling, that a file's content changed on
 * disk (the window's reload of its scene file on save). */
#ifndef APP_FILE_WATCH_H
#define APP_FILE_WATCH_H

#include <stdbool.h>
#include <stdint.h>
#include <sys/types.h>
#include <time.h>

struct app_file_watch {
    const char *path;
    /* What stat said at the last poll, and whether it has stayed so. */
    struct timespec mtime;
    off_t size;
    bool present, settled;
    uint64_t content_hash; /* of the content last reported (or first seen) */
};

/* Start watching path as it is now. */
void app_file_watch_init(struct app_file_watch *w, const char *path);

/* True once for each new content: when mtime or size changed, then stayed
 * the same for one more poll (an editor's save is finished), and the bytes
 * differ from the last ones reported. A missing file (an editor between
 * deleting and writing) is no change. */
bool app_file_watch_poll(struct app_file_watch *w);

#endif /* APP_FILE_WATCH_H */
