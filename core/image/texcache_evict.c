/* texcache_evict.c -- the texture cache's bound (texcache_evict.h). */
#include "texcache_evict.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* How long a writer may take before its temporary counts as abandoned: a
 * write of the largest entry takes seconds. */
#define STALE_TEMP_SECONDS 3600
/* How long to wait for another process's eviction: 500 x 10 ms. */
#define LOCK_TRIES 500

struct listed {
    char *name;
    uint64_t size;
    struct timespec used;
};

void scn_texcache_touch(int fd)
{
    /* A failure (a read-only cache) only makes this entry look older. */
    (void)futimens(fd, NULL);
}

static bool ends_with(const char *name, const char *suffix)
{
    size_t n = strlen(name), s = strlen(suffix);
    return n > s && strcmp(name + n - s, suffix) == 0;
}

static int oldest_first(const void *a, const void *b)
{
    const struct listed *x = a, *y = b;
    if (x->used.tv_sec != y->used.tv_sec)
        return x->used.tv_sec < y->used.tv_sec ? -1 : 1;
    if (x->used.tv_nsec != y->used.tv_nsec)
        return x->used.tv_nsec < y->used.tv_nsec ? -1 : 1;
    return strcmp(x->name, y->name); /* the same order in every process */
}

/* The folder's lock, waited for a bounded time; -1 when there is none
 * (the eviction goes on unlocked). */
static int take_lock(int dfd)
{
    int fd = openat(dfd, ".lock", O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd < 0)
        return -1;
    for (int i = 0; i < LOCK_TRIES; i++) {
        if (flock(fd, LOCK_EX | LOCK_NB) == 0)
            return fd;
        if (errno != EWOULDBLOCK && errno != EINTR)
            break;
        nanosleep(&(struct timespec){0, 10 * 1000 * 1000}, NULL);
    }
    close(fd);
    return -1;
}

/* Every entry of the folder (and stale temporaries removed on the way),
 * their sizes added into *total; NULL with *count 0 when there are none
 * or memory ran out (nothing is then evicted: a bound kept loosely for
 * one write is better than a failed render). */
static struct listed *list_entries(int dfd, int *count, uint64_t *total)
{
    *count = 0;
    *total = 0;
    int dup_fd = dup(dfd);
    DIR *d = dup_fd >= 0 ? fdopendir(dup_fd) : NULL;
    if (!d) {
        if (dup_fd >= 0)
            close(dup_fd);
        return NULL;
    }
    struct listed *list = NULL;
    int capacity = 0;
    time_t now = time(NULL);
    for (struct dirent *e; (e = readdir(d));) {
        bool temp = e->d_name[0] == '.' && strstr(e->d_name, ".tmp-") != NULL;
        bool entry = e->d_name[0] != '.' &&
                     (ends_with(e->d_name, ".tex") || ends_with(e->d_name, ".gen"));
        struct stat st;
        if ((!temp && !entry) || fstatat(dfd, e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0 ||
            !S_ISREG(st.st_mode))
            continue; /* not ours to count, or gone meanwhile */
        if (temp) {
            if (now - st.st_mtime > STALE_TEMP_SECONDS)
                (void)unlinkat(dfd, e->d_name, 0);
            continue;
        }
        if (*count == capacity) {
            int grown_capacity = capacity ? 2 * capacity : 64;
            struct listed *grown = realloc(list, (size_t)grown_capacity * sizeof *grown);
            if (!grown)
                break;
            list = grown;
            capacity = grown_capacity;
        }
        char *name = strdup(e->d_name);
        if (!name)
            break;
        list[(*count)++] = (struct listed){name, (uint64_t)st.st_size, st.st_mtim};
        *total += (uint64_t)st.st_size;
    }
    closedir(d);
    return list;
}

int scn_texcache_evict(const char *dir, uint64_t max_bytes)
{
    int dfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd < 0)
        return -1;
    int lock = take_lock(dfd);
    int count, removed = 0;
    uint64_t total;
    struct listed *list = list_entries(dfd, &count, &total);
    if (total > max_bytes) {
        qsort(list, (size_t)count, sizeof *list, oldest_first);
        for (int i = 0; i < count && total > max_bytes; i++) {
            /* ENOENT: another process took it out first; it is gone all
             * the same. */
            if (unlinkat(dfd, list[i].name, 0) == 0 || errno == ENOENT) {
                total -= list[i].size;
                removed++;
            }
        }
    }
    for (int i = 0; i < count; i++)
        free(list[i].name);
    free(list);
    if (lock >= 0)
        close(lock); /* releases the flock */
    close(dfd);
    return removed;
}
