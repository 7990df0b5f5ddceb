/* file_write.c -- atomic file replacement with every step checked, and the
 * signal handler that removes a temporary file left mid-write (file_write.h). */
#include "file_write.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* The temporary files now being written, for the signal handler. Several
 * threads may write at once (a sequence's encoders, an ffmpeg child's
 * output), so each write claims a slot: the name is complete before the
 * slot's `set` flag turns on, and the flag turns off before the name is
 * reused, so the handler never reads a half-copied name. `claimed` is only
 * touched under the lock; the handler reads only `set`. */
#define MAX_PENDING 64
static char pending_tmp[MAX_PENDING][PATH_MAX];
static volatile sig_atomic_t pending_set[MAX_PENDING];
static bool pending_claimed[MAX_PENDING];
static unsigned pending_counter;
static pthread_mutex_t pending_lock = PTHREAD_MUTEX_INITIALIZER;
/* A signal can arrive while another thread is between registering a name
 * and creating its file: the handler's unlink would then come first and the
 * file outlive the process. So the handler raises `dying`, which stops new
 * creates, and waits (boundedly: it may be that very thread) until none is
 * in flight before it unlinks. Lock-free atomics are async-signal-safe. */
static atomic_int creating;
static atomic_bool dying;

static void cleanup_and_die(int sig)
{
    /* Only async-signal-safe calls: atomics, nanosleep, unlink, sigaction,
     * raise. */
    atomic_store(&dying, true);
    struct timespec ms = {0, 1000000};
    for (int tries = 0; atomic_load(&creating) > 0 && tries < 200; tries++)
        nanosleep(&ms, NULL);
    for (int i = 0; i < MAX_PENDING; i++)
        if (pending_set[i])
            unlink(pending_tmp[i]);
    struct sigaction dfl;
    memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, NULL);
    /* Delivered when the handler returns (the signal is blocked until then):
     * the process ends as the signal intended, so a shell sees 128 + sig. */
    raise(sig);
}

void scn_file_install_signal_cleanup(void)
{
    /* Beyond `ulimit -f` a write then fails with EFBIG, which is reported,
     * instead of the process being killed by SIGXFSZ before it can say why
     * or remove its temporary file. */
    signal(SIGXFSZ, SIG_IGN);

    static const int sigs[] = { SIGINT, SIGTERM, SIGHUP };
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        struct sigaction old;
        if (sigaction(sigs[i], NULL, &old) != 0)
            continue;
        /* A hang-up ignored by nohup stays ignored. SIGINT is caught even
         * when ignored: a shell without job control starts background
         * commands with it ignored, and an interrupt of those should still
         * leave no temporary file. */
        if (sigs[i] == SIGHUP && old.sa_handler == SIG_IGN)
            continue;
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = cleanup_and_die;
        sigemptyset(&sa.sa_mask);
        sigaction(sigs[i], &sa, NULL);
    }
}

/* The folder part of path ("." when there is none), for the temporary
 * file and the folder sync. */
static void folder_of(const char *path, char *dir, size_t size)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(dir, size, ".");
    else if (slash == path)
        snprintf(dir, size, "/");
    else
        snprintf(dir, size, "%.*s", (int)(slash - path), path);
}

int scn_file_check_target(const char *path, struct scn_error *err)
{
    if (!path || !*path)
        return scn_fail(err, "no file name to write");
    size_t len = strlen(path);
    if (len >= PATH_MAX - 64)
        return scn_fail(err, "%.64s...: file name too long", path);
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    if (!*base || strcmp(base, ".") == 0 || strcmp(base, "..") == 0)
        return scn_fail(err, "%s: no file name after the folder", path);

    char dir[PATH_MAX];
    folder_of(path, dir, sizeof dir);
    struct stat st;
    if (stat(dir, &st) != 0)
        return scn_fail(err, "%s: cannot use the folder %s: %s", path, dir, strerror(errno));
    if (!S_ISDIR(st.st_mode))
        return scn_fail(err, "%s: %s is not a folder", path, dir);
    if (stat(path, &st) == 0) {
        if (S_ISDIR(st.st_mode))
            return scn_fail(err, "%s: is a folder", path);
        /* rename() would put a file where a FIFO or device was. */
        if (!S_ISREG(st.st_mode))
            return scn_fail(err, "%s: exists and is not a regular file", path);
    }
    return 0;
}

static int write_all(int fd, const unsigned char *p, size_t size)
{
    while (size > 0) {
        ssize_t n = write(fd, p, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            return -1;
        if (n == 0) {
            errno = EIO;
            return -1;
        }
        p += n;
        size -= (size_t)n;
    }
    return 0;
}

/* Syncing the folder makes the rename itself durable. File systems that
 * cannot sync a folder say EINVAL (or EROFS, ENOTSUP); that is no failure
 * of this write. */
static int sync_folder(const char *dir)
{
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
        return 0;
    int rc = fsync(fd);
    int e = errno;
    close(fd);
    if (rc != 0 && (e == EINVAL || e == EROFS || e == ENOTSUP))
        rc = 0;
    errno = e;
    return rc;
}

static void release_slot(int slot)
{
    pending_set[slot] = 0;
    pthread_mutex_lock(&pending_lock);
    pending_claimed[slot] = false;
    pthread_mutex_unlock(&pending_lock);
}

static int fail_removing(struct scn_file_temp *t, const char *what, int e,
                         struct scn_error *err)
{
    scn_file_temp_abandon(t);
    return scn_fail(err, "%s: %s: %s", t->target, what, strerror(e));
}

int scn_file_temp_begin(const char *path, const char *suffix, struct scn_file_temp *t,
                        struct scn_error *err)
{
    if (scn_file_check_target(path, err) != 0)
        return -1;
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    char dir[PATH_MAX];
    folder_of(path, dir, sizeof dir);
    int slot = -1;
    unsigned serial;
    pthread_mutex_lock(&pending_lock);
    for (int i = 0; i < MAX_PENDING && slot < 0; i++)
        if (!pending_claimed[i]) {
            pending_claimed[i] = true;
            slot = i;
        }
    serial = ++pending_counter;
    pthread_mutex_unlock(&pending_lock);
    if (slot < 0)
        return scn_fail(err, "%s: more than %d files being written at once", path, MAX_PENDING);
    /* Same folder (so the rename is atomic), hidden, and unique to this
     * process and call; `suffix` keeps an extension a writer such as ffmpeg
     * chooses its format by. */
    int n = snprintf(pending_tmp[slot], PATH_MAX, "%s/.%s.tmp-%ld-%u%s", dir, base,
                     (long)getpid(), serial, suffix);
    int m = snprintf(t->target, sizeof t->target, "%s", path);
    if (n < 0 || n >= PATH_MAX || m < 0 || (size_t)m >= sizeof t->target) {
        release_slot(slot);
        return scn_fail(err, "%s: file name too long", path);
    }
    memcpy(t->name, pending_tmp[slot], (size_t)n + 1);
    t->slot = slot;
    pending_set[slot] = 1;
    return 0;
}

void scn_file_temp_abandon(struct scn_file_temp *t)
{
    unlink(t->name);
    release_slot(t->slot);
}

/* durable: sync the folder after the rename (the caller synced the file). */
static int commit(struct scn_file_temp *t, bool durable, struct scn_error *err)
{
    if (rename(t->name, t->target) != 0) {
        int e = errno;
        return fail_removing(t, "cannot move the written file into place", e, err);
    }
    release_slot(t->slot);
    char dir[PATH_MAX];
    folder_of(t->target, dir, sizeof dir);
    if (durable && sync_folder(dir) != 0)
        return scn_fail(err, "%s: written, but the folder %s could not be synced: %s",
                        t->target, dir, strerror(errno));
    return 0;
}

int scn_file_temp_commit(struct scn_file_temp *t, struct scn_error *err)
{
    return commit(t, true, err);
}

int scn_file_replace(const char *path, const void *bytes, size_t size, struct scn_error *err)
{
    return scn_file_replace_parts(path, &bytes, &size, 1, err);
}

/* durable: fsync the file before the rename and the folder after it;
 * private: the file made 0600 whatever the umask. */
static int replace_parts(const char *path, const void *const *parts, const size_t *sizes,
                         int count, bool durable, bool private_file, struct scn_error *err)
{
    char dir[PATH_MAX];
    folder_of(path, dir, sizeof dir);
    struct scn_file_temp t;
    if (scn_file_temp_begin(path, "", &t, err) != 0)
        return -1;
    atomic_fetch_add(&creating, 1);
    int fd = atomic_load(&dying) ? (errno = EINTR, -1)
                                 : open(t.name, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC,
                                        private_file ? 0600 : 0666);
    atomic_fetch_sub(&creating, 1);
    if (fd < 0) {
        int e = errno;
        release_slot(t.slot);
        return scn_fail(err, "%s: cannot create a file in %s: %s", path, dir, strerror(e));
    }
    /* open's mode only loses bits to the umask, so the file was never more
     * open than 0600; fchmod gives exactly 0600 under a umask such as 0277
     * too, before any byte is written. */
    if (private_file && fchmod(fd, 0600) != 0) {
        int e = errno;
        close(fd);
        return fail_removing(&t, "cannot set its mode", e, err);
    }
    for (int i = 0; i < count; i++)
        if (write_all(fd, parts[i], sizes[i]) != 0) {
            int e = errno;
            close(fd);
            return fail_removing(&t, "cannot write", e, err);
        }
    /* A delayed write error (EIO, ENOSPC on a network or thin file system)
     * shows only at fsync or close. */
    if (durable && fsync(fd) != 0 && errno != EINVAL) {
        int e = errno;
        close(fd);
        return fail_removing(&t, "cannot write", e, err);
    }
    if (close(fd) != 0) {
        int e = errno;
        return fail_removing(&t, "cannot write", e, err);
    }
    return commit(&t, durable, err);
}

int scn_file_replace_parts(const char *path, const void *const *parts, const size_t *sizes,
                           int count, struct scn_error *err)
{
    return replace_parts(path, parts, sizes, count, true, false, err);
}

int scn_file_replace_parts_unsynced(const char *path, const void *const *parts,
                                    const size_t *sizes, int count, struct scn_error *err)
{
    return replace_parts(path, parts, sizes, count, false, false, err);
}

int scn_file_replace_parts_private(const char *path, const void *const *parts,
                                   const size_t *sizes, int count, struct scn_error *err)
{
    return replace_parts(path, parts, sizes, count, false, true, err);
}
