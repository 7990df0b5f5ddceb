/* file_write.h -- replacing a file atomically, and cleaning up on signals.
 *
 * scn_file_replace() writes bytes to a hidden temporary file in the target's
 * folder, checks every write, fsync and close, renames it over the target
 * and syncs the folder, so a reader sees the old file or the complete new
 * one, never a part. On any failure the temporary file is removed, the old
 * file is left as it was, and the message names the file and the reason
 * (strerror of ENOSPC, EFBIG, EIO ...).
 *
 * Writes from several threads at once are safe. While a temporary file
 * exists its name is kept where a signal handler can
 * reach it: scn_file_install_signal_cleanup() (called once by main) makes
 * SIGINT, SIGTERM and SIGHUP remove it before the process dies of the
 * signal as it would have, and ignores SIGXFSZ so that exceeding
 * `ulimit -f` is an EFBIG write error rather than a silent death.
 */
#ifndef SCN_FILE_WRITE_H
#define SCN_FILE_WRITE_H

#include <stddef.h>

#include "error.h"

/* The checks made before anything is written: a file name after the
 * folder, a folder that exists, a target that is not a folder. */
int scn_file_check_target(const char *path, struct scn_error *err);

int scn_file_replace(const char *path, const void *bytes, size_t size, struct scn_error *err);
/* The same for a file made of `count` pieces, written one after another. */
int scn_file_replace_parts(const char *path, const void *const *parts, const size_t *sizes,
                           int count, struct scn_error *err);

/* The same without the fsync of the file and its folder, for a file whose
 * every reader checks its content (the texture cache, texcache.h): the
 * syncs cost a cold render about 0.1 s for an 11 MB entry, and what a crash
 * may leave under the name (nothing, or a part) fails that check. */
int scn_file_replace_parts_unsynced(const char *path, const void *const *parts,
                                    const size_t *sizes, int count, struct scn_error *err);
/* The same (unsynced), the file made 0600 whatever the umask, so that no
 * other user can change what the next reader trusts (the texture cache's
 * entries: a umask of 000 would otherwise give 0666). */
int scn_file_replace_parts_private(const char *path, const void *const *parts,
                                   const size_t *sizes, int count, struct scn_error *err);

/* A temporary file for a writer that is not scn_file_replace (an ffmpeg
 * child writing a video): begin makes a hidden, unique name in path's
 * folder ending in `suffix` and registers it with the signal handler (it
 * creates nothing); commit renames it over path and syncs the folder;
 * abandon removes it. Either ends the registration. Safe from several
 * threads at once (at most 64 names at a time). */
struct scn_file_temp {
    char name[4096];
    char target[4096];
    int slot;
};
int scn_file_temp_begin(const char *path, const char *suffix, struct scn_file_temp *t,
                        struct scn_error *err);
int scn_file_temp_commit(struct scn_file_temp *t, struct scn_error *err);
void scn_file_temp_abandon(struct scn_file_temp *t);

void scn_file_install_signal_cleanup(void);

#endif /* SCN_FILE_WRITE_H */
