/* texcache_evict.h -- keeping the texture cache's folder (texcache.h)
 * within its bound, least recently used entries out first.
 *
 * Use is recorded in an entry's modification time: written at its write,
 * set to now at each hit (scn_texcache_touch). Access times would say the
 * same for free, but noatime and relatime mounts do not keep them.
 *
 * After each entry is written, the writer takes the folder's lock (flock
 * on ".lock" in it), lists the entries (*.tex, *.gen), and removes the
 * oldest until the rest total at most the bound; files of a write that
 * died (file_write.h's hidden temporaries, over an hour old) go too.
 * Because every writer evicts after its own rename, under the lock, the
 * last eviction of any set of processes sees every entry they wrote: once
 * they are done, the folder is within the bound. While they run it may
 * exceed it by the entries being written (each at most a quarter of it,
 * texcache_folder.h).
 *
 * Safe against other processes at every step: an entry listed then
 * removed by someone else is just skipped; one removed while a process
 * reads it stays readable to that process (the open file outlives the
 * name); a name is only ever replaced by rename, so nobody reads half an
 * entry; and an entry that still fails its checks is a miss. The lock
 * keeps two evictions from each removing the same amount, which would
 * empty the cache twice as far as it needs. A lock held too long (a
 * stopped process) is waited for a few seconds, then eviction goes on
 * without it: removing too much costs decodes, waiting forever a render.
 */
#ifndef SCN_TEXCACHE_EVICT_H
#define SCN_TEXCACHE_EVICT_H

#include <stdint.h>

/* Remove the least recently used entries of dir until the rest total at
 * most max_bytes (file sizes); the number removed, -1 when dir cannot be
 * read. */
int scn_texcache_evict(const char *dir, uint64_t max_bytes);

/* An entry just read from fd was used: its times set to now. */
void scn_texcache_touch(int fd);

#endif /* SCN_TEXCACHE_EVICT_H */
