/* texcache_folder.h -- where the texture cache (texcache.h) lives, how
 * large it may grow, and whether this process may use it at all.
 *
 * A cache entry is taken on trust once its checks pass, and those checks
 * (a hash of the source, a hash of the pixels) are no defence against
 * someone who can write the file: they recompute the hashes. So the
 * folder and every entry must be the user's own and writable by nobody
 * else, and the cache never makes a folder where another user would then
 * find something of ours in their way (root rendering with another
 * user's HOME would otherwise make that user's ~/.cache, root:root 0700,
 * and lock them out of it). Every refusal has a one-line reason, which
 * `-v` prints ("texture cache: not used: ..."); the image is then read
 * or generated as with the cache off.
 *
 * The rule (geteuid() is "the user"):
 * - The folder, when it exists, must be a folder owned by the user and not
 *   writable by its group or others (a shared 1777 folder is refused).
 * - When it does not exist yet, the nearest folder above it that exists
 *   must be the user's or root's, and not writable by others unless it is
 *   sticky (as /tmp is); what is made below it is made 0700, at the first
 *   write (scn_texcache_make_folder).
 * - The default folder under $HOME ($XDG_CACHE_HOME unset) needs HOME
 *   itself to exist and be the user's.
 * - Size: $SCENE_TEXTURE_CACHE_MAX, bytes with an optional K, M, G or T
 *   suffix (powers of 1024, as --memory-limit); unset or empty, 1 GiB; 0
 *   turns the cache off; anything else unreadable refuses the cache (a
 *   limit the user asked for is never silently replaced by a larger one).
 *   An entry larger than a quarter of the limit is not kept.
 */
#ifndef SCN_TEXCACHE_FOLDER_H
#define SCN_TEXCACHE_FOLDER_H

#include <limits.h>
#include <stdbool.h>
#include <stdint.h>
#include <sys/stat.h>

/* A fixed figure rather than a fraction of the file system: the bound is
 * then the same on a 20 GB laptop partition and a 100 TB shared volume,
 * and predictable for a test. 1 GiB holds about 90 decoded 2048x1024
 * textures with their levels (11 MB each), more than any scene here uses,
 * while a single entry is bounded below by the quarter rule. */
#define SCN_TEXCACHE_DEFAULT_MAX ((uint64_t)1 << 30)
/* No entry takes more than this fraction of the bound, so one huge image
 * (a 16384^2 generated texture is 1.43 GB with its levels) cannot push out
 * everything else, or be written only to be evicted at once. */
#define SCN_TEXCACHE_ENTRY_SHARE 4

enum scn_texcache_use {
    SCN_TEXCACHE_USE_ON,      /* use place->dir */
    SCN_TEXCACHE_USE_OFF,     /* turned off by the user (SCENE_TEXTURE_CACHE=off, _MAX=0) */
    SCN_TEXCACHE_USE_REFUSED, /* not trusted or not understood: place->note says why */
};

struct scn_texcache_place {
    char dir[PATH_MAX];
    uint64_t max_bytes; /* the bound on the whole folder's entries */
    uint64_t entry_max; /* the largest entry kept */
    char note[PATH_MAX + 200]; /* REFUSED: why, one line without "\n"; else "" */
};

/* The folder the environment names, its bounds, and whether to use it. */
enum scn_texcache_use scn_texcache_place(struct scn_texcache_place *place);

/* Make place->dir (mkdir -p, 0700 for each folder made, whatever the
 * umask), then check it again as scn_texcache_place does: false when it
 * could not be made or is not to be trusted. */
bool scn_texcache_make_folder(const struct scn_texcache_place *place);

/* An opened entry may be read: a regular file owned by the user and not
 * writable by its group or others. */
bool scn_texcache_entry_trusted(const struct stat *st);

#endif /* SCN_TEXCACHE_FOLDER_H */
