/* texcache.h -- decoded texture files, generated textures and baked
 * environments, with their mip levels, kept on disk.
 *
 * Decoding a file takes time (a 2048x1024 PNG: about 60 ms through
 * libpng, png_decode.h; other formats also need OpenImageIO, whose ~260
 * libraries take a process about 0.3 s to load), and the levels below it
 * took llvmpipe's glGenerateMipmap most of an upload. A texture file read
 * once is kept decoded, with its levels (mipmap.h), in one file of the
 * cache; later reads of the same bytes take that file and load nothing.
 *
 * The rule:
 * - Where: $SCENE_TEXTURE_CACHE when set to a folder; "off" (or "0")
 *   turns the cache off; unset or empty, $XDG_CACHE_HOME/scene/textures,
 *   else $HOME/.cache/scene/textures (neither set: off). The folder is made
 *   (0700) on the first write. Delete it, or any file in it, at any time.
 * - Whose: only a folder and entries of the user's own, writable by nobody
 *   else, are used, and no folder is made in another user's (their HOME);
 *   entries are written 0600 (texcache_folder.h).
 * - How much: $SCENE_TEXTURE_CACHE_MAX (default 1 GiB), least recently
 *   used entries evicted after each write; an image over a quarter of it
 *   is not kept (texcache_evict.h, texcache_folder.h).
 * - Key: the source file's content (its size and a 64-bit hash of every
 *   byte, hash64.h), never its name or time: each read hashes the source
 *   again, so an edited file misses and a renamed or copied one hits.
 * - Never trusted without a check: an entry is used only when its magic,
 *   format version, byte order, source size and hash, sizes, level count
 *   and file size are what they must be and the hash of its pixels matches
 *   the one stored with them; anything else is a miss, and the file is
 *   decoded (with every message a decode gives) and the entry rewritten.
 * - Written atomically but not synced (file_write.h: a crash may leave a
 *   part, which the check refuses); a failed write (read-only or full
 *   disk) costs nothing but the next read's decode.
 * Only 8-bit reads are kept (what textures and environments read).
 *
 * Generated images (texgen.h's generators named by scenes, the generated
 * sky baked as a sphere map for a camera, its cube faces) cost up to a
 * second of CPU each and are kept the same way, under the same folder,
 * checks and atomic writes, with their levels:
 * - Key: everything the pixels follow from: the generator's name, the
 *   width and height, its parameters (a baked sphere map's frame, 9
 *   doubles, bit for bit), and the identity of the code that generates
 *   them: the GNU build-id (build_id.h) of the object that holds the
 *   generator. The key's bytes are stored in the entry and compared whole,
 *   so an entry made by another build (any change to the code gives
 *   another build-id), size or camera is never used.
 * - No build-id (an object linked with --build-id=none), no caching: the
 *   image is generated every time (outcome SCN_TEXCACHE_UNKEYED), since
 *   nothing would then tell this build's pixels from an older one's.
 */
#ifndef SCN_TEXCACHE_H
#define SCN_TEXCACHE_H

#include <stdbool.h>
#include <stddef.h>

#include "build_id.h"
#include "error.h"
#include "image.h"
#include "mipmap.h"

/* The folder in use, written into dir; false when the cache is off or not
 * to be used (texcache_folder.h's scn_texcache_place says why). */
bool scn_texcache_dir(char *dir, size_t size);

enum scn_texcache_outcome {
    SCN_TEXCACHE_OFF,     /* no cache: decoded */
    SCN_TEXCACHE_HIT,     /* from the cache: nothing decoded */
    SCN_TEXCACHE_STORED,  /* decoded, then kept */
    SCN_TEXCACHE_UNSAVED, /* decoded; the entry could not be written */
    SCN_TEXCACHE_UNKEYED, /* generated, not cached: no build-id to key it */
    SCN_TEXCACHE_TOO_LARGE, /* decoded; larger than an entry may be, not kept */
    /* decoded: the entry there was not the user's own, or others could
     * write it (texcache_folder.h), so it was not read; ours replaces it
     * where the folder allows */
    SCN_TEXCACHE_DISTRUSTED,
};

/* scn_image_read(path, false, max_side, img) with the image's levels in
 * *mips (count 0 where mipmap.h makes none): from the cache when it holds
 * the file's content, else decoded and stored. Failures are
 * scn_image_read's, with its messages. outcome may be NULL. */
int scn_texcache_read(const char *path, int max_side, struct scn_image *img,
                      struct scn_mips *mips, enum scn_texcache_outcome *outcome,
                      struct scn_error *err);

/* The same for an image held in memory (a model's embedded one,
 * image.h's scn_image_read_memory), name for messages: keyed by its bytes
 * exactly as a file holding them would be. */
int scn_texcache_read_memory(const void *bytes, size_t size, const char *name, int max_side,
                             struct scn_image *img, struct scn_mips *mips,
                             enum scn_texcache_outcome *outcome, struct scn_error *err);

/* A generated image's key (see the rule above). */
#define SCN_TEXCACHE_MAX_PARAMS 16
struct scn_texcache_gen_key {
    const char *generator;         /* texgen.h's name, or a baker's: up to 64 bytes */
    int width, height;             /* as asked (0x0: the generator's default,
                                    * which the build-id covers) */
    const double *params;          /* param_count of them, compared bit for bit */
    int param_count;
    const unsigned char *code_id;  /* the generator's build-id (build_id.h) */
    size_t code_id_size;           /* 0: none, and the image is not cached */
};
/* The key's bytes as stored in an entry; 0 when it cannot be cached. */
#define SCN_TEXCACHE_GEN_KEY_MAX (16 + 65 + 16 + 8 * SCN_TEXCACHE_MAX_PARAMS + SCN_BUILD_ID_MAX)
size_t scn_texcache_generated_key(const struct scn_texcache_gen_key *key,
                                  unsigned char out[SCN_TEXCACHE_GEN_KEY_MAX]);

/* Makes a generated image into img (allocating it); -1 with err set. */
typedef int (*scn_texcache_generate_fn)(const void *context, struct scn_image *img,
                                        struct scn_error *err);

/* The image key names, with its levels in *mips (as for files): from the
 * cache when an entry for exactly that key checks out, else made by
 * generate(context, ...) and stored. Failures are generate's. outcome may
 * be NULL. */
int scn_texcache_generated(const struct scn_texcache_gen_key *key,
                           scn_texcache_generate_fn generate, const void *context,
                           struct scn_image *img, struct scn_mips *mips,
                           enum scn_texcache_outcome *outcome, struct scn_error *err);

#endif /* SCN_TEXCACHE_H */
