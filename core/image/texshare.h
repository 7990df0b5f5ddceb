/* texshare.h -- decoded texture files shared between the scenes of one
 * process (a batch render): the second scene naming the same file gets a
 * copy of the pixels and mip levels the first decoded, instead of reading
 * and decoding them again (or the texture cache's entry, texcache.h).
 *
 * Generated textures are shared too, by generator and size: texgen.c makes
 * the same pixels for them every time, and a planet takes a second or two.
 *
 * A file is the same when its resolved path and its identity (device,
 * inode, size, modification time in nanoseconds) are: a file rewritten
 * between two scenes of a batch is read again. Copies, not references: a
 * session frees its assets as it always did. Not thread-safe (one batch's
 * render thread). */
#ifndef SCN_TEXSHARE_H
#define SCN_TEXSHARE_H

#include "error.h"
#include "image.h"
#include "mipmap.h"

#include <limits.h>
#include <sys/types.h>

/* realpath's buffer. PATH_MAX is POSIX's, unseen by a program that
 * includes libscene.h as strict ISO C (-std=c11 without _POSIX_C_SOURCE):
 * Linux's value then, the one the library was built with, so the key has
 * the same layout on both sides. */
#ifdef PATH_MAX
#define SCN_PATH_MAX PATH_MAX
#else
#define SCN_PATH_MAX 4096
#endif

struct scn_texshare;

/* What makes two reads of a file the same file with the same bytes. Taken
 * before the file is read, so a rewrite during the read is not kept under
 * the new identity. */
struct scn_texshare_key {
    char path[SCN_PATH_MAX]; /* resolved: two spellings of one file match */
    dev_t dev;
    ino_t ino;
    off_t size;
    long long mtime_ns;
};
int scn_texshare_identify(const char *path, struct scn_texshare_key *key, struct scn_error *err);
/* The key of a generated texture (texgen.h, deterministic): its generator
 * and size; it never equals a file's (no path starts with '{'). */
void scn_texshare_generated_key(const char *generator, int width, int height,
                                struct scn_texshare_key *key);

struct scn_texshare *scn_texshare_new(void);
void scn_texshare_free(struct scn_texshare *share);

/* 1: key's image was there, *img and *mips are the caller's copies; 0: it
 * was not (nothing touched); -1 out of memory. */
int scn_texshare_find(const struct scn_texshare *share, const struct scn_texshare_key *key,
                      struct scn_image *img, struct scn_mips *mips, struct scn_error *err);
/* Keep a copy of key's image and mips for the next scene; -1 out of memory
 * (the share unchanged). */
int scn_texshare_add(struct scn_texshare *share, const struct scn_texshare_key *key,
                     const struct scn_image *img, const struct scn_mips *mips,
                     struct scn_error *err);

#endif /* SCN_TEXSHARE_H */
