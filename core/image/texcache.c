/* texcache.c -- the decoded-texture cache (see texcache.h for its rule). */
#include "texcache.h"

#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "build_id.h"
#include "file_read.h"
#include "file_write.h"
#include "hash64.h"
#include "texcache_evict.h"
#include "texcache_folder.h"

/* Bump when the layout or the levels' filter changes: old entries miss. */
#define CACHE_VERSION 2u /* 2: generated entries, with their key after the header */
#define CACHE_ORDER 0x01020304u /* read back otherwise on another byte order */
static const char cache_magic[8] = {'S', 'C', 'N', 'T', 'E', 'X', '\r', '\n'};
/* The first bytes of a generated image's key (SCN_TEXCACHE_GEN_KEY_MAX
 * counts 16 for it, 65 for the name and its zero, 16 for the four numbers). */
static const char gen_key_tag[16] = "scene generated";

/* The entry's first bytes; then, for a generated image, its key's bytes
 * (key_size of them: what gen_key_bytes makes, compared byte for byte, so
 * not even a hash collision serves another key's pixels); then the pixels:
 * level 0, then each smaller level, RGBA8, rows top first. A file's entry
 * has key_size 0 and is keyed by source_size and source_hash (the file's);
 * a generated one's source_size and source_hash are its key's. */
struct cache_header {
    char magic[8];
    uint32_t version, order;
    uint64_t source_size, source_hash;
    int32_t width, height, levels, key_size;
    uint64_t payload_size, payload_hash;
};

/* What an entry must match: the source's (or key's) size and hash, and for
 * a generated image the key's bytes. */
struct entry_key {
    uint64_t size, hash;
    const unsigned char *bytes; /* NULL for a file */
    size_t byte_count;
};

bool scn_texcache_dir(char *dir, size_t size)
{
    struct scn_texcache_place place;
    if (scn_texcache_place(&place) != SCN_TEXCACHE_USE_ON)
        return false;
    int n = snprintf(dir, size, "%s", place.dir);
    return n > 0 && (size_t)n < size;
}

/* The source's size and content hash; false when it cannot be read whole
 * (the decode that follows says why). */
static bool hash_source(const char *path, uint64_t *size, uint64_t *hash)
{
    struct scn_error ignored;
    FILE *f = scn_file_open_regular(path, &ignored);
    if (!f)
        return false;
    struct scn_hash64 h;
    scn_hash64_begin(&h);
    unsigned char buf[1 << 16];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0)
        scn_hash64_add(&h, buf, n);
    bool ok = !ferror(f);
    fclose(f);
    *size = h.total;
    *hash = scn_hash64_end(&h);
    return ok;
}

static uint64_t level_bytes(const struct scn_image *img)
{
    return (uint64_t)img->width * (uint64_t)img->height * 4;
}

/* The levels a width x height image has in an entry. */
static int entry_levels(int width, int height)
{
    return scn_mips_box_exact(width, height, false) ? scn_mips_count(width, height) : 0;
}

/* Allocate the image and its levels as the header describes them. */
static int alloc_levels(const struct cache_header *hd, struct scn_image *img,
                        struct scn_mips *mips)
{
    struct scn_error ignored;
    if (scn_image_alloc(img, hd->width, hd->height, false, &ignored) < 0)
        return -1;
    int w = hd->width, h = hd->height;
    for (int i = 0; i < hd->levels; i++) {
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
        if (scn_image_alloc(&mips->level[i], w, h, false, &ignored) < 0) {
            scn_mips_free(mips);
            scn_image_free(img);
            return -1;
        }
        mips->count = i + 1;
    }
    return 0;
}

/* What a look at an entry found. */
enum found { FOUND_NONE, FOUND_HIT, FOUND_DISTRUSTED };

/* The entry, opened without following a link or waiting on a FIFO, only
 * when it is the user's and nobody else's to write (texcache_folder.h):
 * the checks below are hashes, which whoever can write the file can
 * recompute for pixels of their choosing. */
static FILE *open_entry(const char *entry, struct stat *st, enum found *found)
{
    *found = FOUND_NONE;
    int fd = open(entry, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        if (errno == ELOOP) /* a symbolic link where an entry belongs */
            *found = FOUND_DISTRUSTED;
        return NULL;
    }
    FILE *f = NULL;
    if (fstat(fd, st) == 0) { /* else a miss */
        if (scn_texcache_entry_trusted(st))
            f = fdopen(fd, "rb"); /* O_NONBLOCK does nothing to a regular file */
        else
            *found = FOUND_DISTRUSTED;
    }
    if (!f)
        close(fd);
    return f;
}

static enum found read_entry(const char *entry, const struct entry_key *key, int max_side,
                             struct scn_image *img, struct scn_mips *mips)
{
    struct stat st;
    enum found found;
    FILE *f = open_entry(entry, &st, &found);
    memset(mips, 0, sizeof *mips);
    if (!f)
        return found;
    struct cache_header hd;
    bool ok = fread(&hd, sizeof hd, 1, f) == 1 &&
              memcmp(hd.magic, cache_magic, sizeof cache_magic) == 0 &&
              hd.version == CACHE_VERSION && hd.order == CACHE_ORDER &&
              hd.source_size == key->size && hd.source_hash == key->hash &&
              hd.width >= 1 && hd.width <= max_side && hd.height >= 1 &&
              hd.height <= max_side && hd.levels == entry_levels(hd.width, hd.height) &&
              hd.key_size == (int32_t)key->byte_count;
    if (ok && key->byte_count > 0) {
        unsigned char stored[SCN_TEXCACHE_GEN_KEY_MAX];
        ok = key->byte_count <= sizeof stored &&
             fread(stored, 1, key->byte_count, f) == key->byte_count &&
             memcmp(stored, key->bytes, key->byte_count) == 0;
    }
    if (ok) {
        /* The payload's size follows from the header; the file must hold
         * exactly that much. */
        uint64_t want = (uint64_t)hd.width * (uint64_t)hd.height * 4, w = (uint64_t)hd.width,
                 h = (uint64_t)hd.height;
        for (int i = 0; i < hd.levels; i++) {
            w = w > 1 ? w / 2 : 1;
            h = h > 1 ? h / 2 : 1;
            want += w * h * 4;
        }
        ok = hd.payload_size == want &&
             (uint64_t)st.st_size == sizeof hd + key->byte_count + want;
    }
    if (ok)
        ok = alloc_levels(&hd, img, mips) == 0;
    if (ok) {
        struct scn_hash64 h;
        scn_hash64_begin(&h);
        ok = fread(img->pixels8, 1, level_bytes(img), f) == level_bytes(img);
        if (ok)
            scn_hash64_add(&h, img->pixels8, level_bytes(img));
        for (int i = 0; ok && i < mips->count; i++) {
            const struct scn_image *l = &mips->level[i];
            ok = fread(l->pixels8, 1, level_bytes(l), f) == level_bytes(l);
            if (ok)
                scn_hash64_add(&h, l->pixels8, level_bytes(l));
        }
        ok = ok && scn_hash64_end(&h) == hd.payload_hash;
        if (!ok) {
            scn_mips_free(mips);
            scn_image_free(img);
        }
    }
    if (ok)
        scn_texcache_touch(fileno(f)); /* used now: the last to be evicted */
    fclose(f);
    return ok ? FOUND_HIT : FOUND_NONE;
}

/* Keep the entry (STORED), unless it is larger than an entry may be
 * (TOO_LARGE) or cannot be written (UNSAVED); then bring the folder back
 * within its bound. */
static enum scn_texcache_outcome write_entry(const struct scn_texcache_place *place,
                                             const char *entry, const struct entry_key *key,
                                             const struct scn_image *img,
                                             const struct scn_mips *mips)
{
    uint64_t bytes = sizeof(struct cache_header) + key->byte_count + level_bytes(img);
    for (int i = 0; i < mips->count; i++)
        bytes += level_bytes(&mips->level[i]);
    if (bytes > place->entry_max)
        return SCN_TEXCACHE_TOO_LARGE;
    if (!scn_texcache_make_folder(place))
        return SCN_TEXCACHE_UNSAVED;
    struct cache_header hd;
    memset(&hd, 0, sizeof hd);
    memcpy(hd.magic, cache_magic, sizeof cache_magic);
    hd.version = CACHE_VERSION;
    hd.order = CACHE_ORDER;
    hd.source_size = key->size;
    hd.source_hash = key->hash;
    hd.width = img->width;
    hd.height = img->height;
    hd.levels = mips->count;
    hd.key_size = (int32_t)key->byte_count;
    /* The header, the key (an empty part for a file), then the pixels. */
    const void *parts[SCN_MIPS_MAX + 3] = {&hd, key->bytes ? (const void *)key->bytes : (const void *)"",
                                           img->pixels8};
    size_t sizes[SCN_MIPS_MAX + 3] = {sizeof hd, key->byte_count, (size_t)level_bytes(img)};
    struct scn_hash64 h;
    scn_hash64_begin(&h);
    scn_hash64_add(&h, img->pixels8, sizes[2]);
    hd.payload_size = sizes[2];
    for (int i = 0; i < mips->count; i++) {
        parts[i + 3] = mips->level[i].pixels8;
        sizes[i + 3] = (size_t)level_bytes(&mips->level[i]);
        scn_hash64_add(&h, parts[i + 3], sizes[i + 3]);
        hd.payload_size += sizes[i + 3];
    }
    hd.payload_hash = scn_hash64_end(&h);
    struct scn_error ignored;
    if (scn_file_replace_parts_private(entry, parts, sizes, mips->count + 3, &ignored) != 0)
        return SCN_TEXCACHE_UNSAVED;
    (void)scn_texcache_evict(place->dir, place->max_bytes);
    return SCN_TEXCACHE_STORED;
}

/* What a miss that was written as `stored` reports, the entry found being
 * `found`. */
static enum scn_texcache_outcome miss_outcome(enum found found,
                                              enum scn_texcache_outcome stored)
{
    return found == FOUND_DISTRUSTED ? SCN_TEXCACHE_DISTRUSTED : stored;
}

/* The entry of an image file's bytes (their size and hash) in the cache
 * folder: its name into entry, and whether it holds the image. */
static enum found look_up(const struct scn_texcache_place *place, uint64_t size, uint64_t hash,
                          int max_side, struct scn_image *img, struct scn_mips *mips,
                          char *entry, size_t entry_size)
{
    snprintf(entry, entry_size, "%s/%016" PRIx64 "-%" PRIu64 ".tex", place->dir, hash, size);
    struct entry_key key = {size, hash, NULL, 0};
    return read_entry(entry, &key, max_side, img, mips);
}

/* What both reads do first: an outcome to write to (the caller's, else
 * *dummy), set to OFF; no levels yet; the side limit made the real one. */
static enum scn_texcache_outcome *begin_read(enum scn_texcache_outcome *outcome,
                                             enum scn_texcache_outcome *dummy,
                                             struct scn_mips *mips, int *max_side)
{
    if (!outcome)
        outcome = dummy;
    *outcome = SCN_TEXCACHE_OFF;
    memset(mips, 0, sizeof *mips);
    if (*max_side <= 0 || *max_side > SCN_IMAGE_MAX_SIDE)
        *max_side = SCN_IMAGE_MAX_SIDE;
    return outcome;
}

int scn_texcache_read(const char *path, int max_side, struct scn_image *img,
                      struct scn_mips *mips, enum scn_texcache_outcome *outcome,
                      struct scn_error *err)
{
    enum scn_texcache_outcome dummy;
    outcome = begin_read(outcome, &dummy, mips, &max_side);
    struct scn_texcache_place place;
    char entry[PATH_MAX + 64];
    uint64_t size = 0, hash = 0;
    enum found found = FOUND_NONE;
    bool cached = scn_texcache_place(&place) == SCN_TEXCACHE_USE_ON &&
                  hash_source(path, &size, &hash);
    if (cached && (found = look_up(&place, size, hash, max_side, img, mips, entry,
                                   sizeof entry)) == FOUND_HIT) {
        *outcome = SCN_TEXCACHE_HIT;
        return 0;
    }
    if (scn_image_read(path, false, max_side, img, err) < 0)
        return -1;
    if (scn_mips_build(img, mips, err) < 0) {
        scn_image_free(img);
        return -1;
    }
    /* Kept only when the file still holds the bytes hashed before the
     * decode: one rewritten meanwhile would file its pixels under the old
     * content's key. */
    uint64_t size_after = 0, hash_after = 0;
    if (cached)
        *outcome = miss_outcome(
            found, hash_source(path, &size_after, &hash_after) && size_after == size &&
                           hash_after == hash
                       ? write_entry(&place, entry, &(struct entry_key){size, hash, NULL, 0}, img,
                                     mips)
                       : SCN_TEXCACHE_UNSAVED);
    return 0;
}

int scn_texcache_read_memory(const void *bytes, size_t byte_count, const char *name,
                             int max_side, struct scn_image *img, struct scn_mips *mips,
                             enum scn_texcache_outcome *outcome, struct scn_error *err)
{
    enum scn_texcache_outcome dummy;
    outcome = begin_read(outcome, &dummy, mips, &max_side);
    /* The key a file of these bytes has (hash_source): the same image
     * embedded in a model or in a file of its own is one entry. */
    struct scn_hash64 h;
    scn_hash64_begin(&h);
    scn_hash64_add(&h, bytes, byte_count);
    uint64_t size = h.total, hash = scn_hash64_end(&h);
    struct scn_texcache_place place;
    char entry[PATH_MAX + 64];
    enum found found = FOUND_NONE;
    bool cached = bytes && byte_count && scn_texcache_place(&place) == SCN_TEXCACHE_USE_ON;
    if (cached && (found = look_up(&place, size, hash, max_side, img, mips, entry,
                                   sizeof entry)) == FOUND_HIT) {
        *outcome = SCN_TEXCACHE_HIT;
        return 0;
    }
    if (scn_image_read_memory(bytes, byte_count, name, false, max_side, img, err) < 0)
        return -1;
    if (scn_mips_build(img, mips, err) < 0) {
        scn_image_free(img);
        return -1;
    }
    /* The bytes are ours and unchanged: no second hash, as for a file. */
    if (cached)
        *outcome = miss_outcome(
            found, write_entry(&place, entry, &(struct entry_key){size, hash, NULL, 0}, img, mips));
    return 0;
}

/* A generated image's key as bytes, in a fixed layout: the tag, the
 * generator's name and its terminating zero, width, height, the parameter
 * count and the parameters' bytes (bit for bit: -0.0 is not 0.0), the
 * build-id's size and bytes. 0 when the key cannot be kept (no build-id, a
 * name too long, too many parameters). */
size_t scn_texcache_generated_key(const struct scn_texcache_gen_key *key,
                                  unsigned char out[SCN_TEXCACHE_GEN_KEY_MAX])
{
    size_t name_size = key->generator ? strlen(key->generator) + 1 : 0;
    if (name_size == 0 || name_size > 65 || key->param_count < 0 ||
        key->param_count > SCN_TEXCACHE_MAX_PARAMS || key->code_id_size == 0 ||
        key->code_id_size > SCN_BUILD_ID_MAX)
        return 0;
    size_t at = 0;
    memcpy(out + at, gen_key_tag, sizeof gen_key_tag);
    at += sizeof gen_key_tag;
    memcpy(out + at, key->generator, name_size);
    at += name_size;
    int32_t numbers[4] = {key->width, key->height, key->param_count,
                          (int32_t)key->code_id_size};
    memcpy(out + at, numbers, sizeof numbers);
    at += sizeof numbers;
    if (key->param_count > 0) {
        memcpy(out + at, key->params, (size_t)key->param_count * sizeof(double));
        at += (size_t)key->param_count * sizeof(double);
    }
    memcpy(out + at, key->code_id, key->code_id_size);
    return at + key->code_id_size;
}

/* The image made, its levels built: what a miss (or no cache) gives. */
static int generate_with_levels(scn_texcache_generate_fn generate, const void *context,
                                struct scn_image *img, struct scn_mips *mips,
                                struct scn_error *err)
{
    if (generate(context, img, err) < 0)
        return -1;
    if (scn_mips_build(img, mips, err) < 0) {
        scn_image_free(img);
        return -1;
    }
    return 0;
}

int scn_texcache_generated(const struct scn_texcache_gen_key *key,
                           scn_texcache_generate_fn generate, const void *context,
                           struct scn_image *img, struct scn_mips *mips,
                           enum scn_texcache_outcome *outcome, struct scn_error *err)
{
    enum scn_texcache_outcome dummy;
    if (!outcome)
        outcome = &dummy;
    *outcome = SCN_TEXCACHE_OFF;
    memset(mips, 0, sizeof *mips);
    struct scn_texcache_place place;
    char entry[PATH_MAX + 64];
    if (scn_texcache_place(&place) != SCN_TEXCACHE_USE_ON)
        return generate_with_levels(generate, context, img, mips, err);
    unsigned char bytes[SCN_TEXCACHE_GEN_KEY_MAX];
    size_t size = scn_texcache_generated_key(key, bytes);
    if (size == 0) {
        *outcome = SCN_TEXCACHE_UNKEYED;
        return generate_with_levels(generate, context, img, mips, err);
    }
    struct scn_hash64 h;
    scn_hash64_begin(&h);
    scn_hash64_add(&h, bytes, size);
    struct entry_key ek = {size, scn_hash64_end(&h), bytes, size};
    snprintf(entry, sizeof entry, "%s/%016" PRIx64 "-%s.gen", place.dir, ek.hash,
             key->generator);
    enum found found = read_entry(entry, &ek, SCN_IMAGE_MAX_SIDE, img, mips);
    if (found == FOUND_HIT) {
        *outcome = SCN_TEXCACHE_HIT;
        return 0;
    }
    if (generate_with_levels(generate, context, img, mips, err) < 0)
        return -1;
    *outcome = miss_outcome(found, write_entry(&place, entry, &ek, img, mips));
    return 0;
}
