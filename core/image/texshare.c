/* texshare.c -- decoded texture files shared within a process
 * (texshare.h). */
#include "texshare.h"

#include <limits.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

struct shared_texture {
    struct scn_texshare_key id;
    struct scn_image img;
    struct scn_mips mips;
};

struct scn_texshare {
    struct shared_texture *items;
    int count, capacity;
};

struct scn_texshare *scn_texshare_new(void)
{
    return calloc(1, sizeof(struct scn_texshare));
}

void scn_texshare_free(struct scn_texshare *share)
{
    if (!share)
        return;
    for (int i = 0; i < share->count; i++) {
        scn_image_free(&share->items[i].img);
        scn_mips_free(&share->items[i].mips);
    }
    free(share->items);
    free(share);
}

int scn_texshare_identify(const char *path, struct scn_texshare_key *id, struct scn_error *err)
{
    memset(id, 0, sizeof *id);
    struct stat st;
    if (!realpath(path, id->path) || stat(id->path, &st) != 0)
        return scn_fail(err, "%s: cannot identify the file", path);
    id->dev = st.st_dev;
    id->ino = st.st_ino;
    id->size = st.st_size;
    id->mtime_ns = (long long)st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec;
    return 0;
}

void scn_texshare_generated_key(const char *generator, int width, int height,
                                struct scn_texshare_key *key)
{
    memset(key, 0, sizeof *key);
    snprintf(key->path, sizeof key->path, "{\"generate\": \"%s\", %dx%d}", generator, width,
             height);
}

static bool same_file(const struct scn_texshare_key *a, const struct scn_texshare_key *b)
{
    return a->dev == b->dev && a->ino == b->ino && a->size == b->size &&
           a->mtime_ns == b->mtime_ns && strcmp(a->path, b->path) == 0;
}

static int copy_image(const struct scn_image *from, struct scn_image *to, struct scn_error *err)
{
    if (scn_image_alloc(to, from->width, from->height, from->is_float, err) < 0)
        return -1;
    size_t n = 4 * (size_t)from->width * (size_t)from->height;
    if (from->is_float)
        memcpy(to->pixelsf, from->pixelsf, n * sizeof(float));
    else
        memcpy(to->pixels8, from->pixels8, n);
    return 0;
}

static int copy_mips(const struct scn_mips *from, struct scn_mips *to, struct scn_error *err)
{
    memset(to, 0, sizeof *to);
    for (int i = 0; i < from->count; i++) {
        if (copy_image(&from->level[i], &to->level[i], err) < 0) {
            scn_mips_free(to);
            return -1;
        }
        to->count = i + 1;
    }
    return 0;
}

int scn_texshare_find(const struct scn_texshare *share, const struct scn_texshare_key *key,
                      struct scn_image *img, struct scn_mips *mips, struct scn_error *err)
{
    for (int i = 0; i < share->count; i++) {
        const struct shared_texture *t = &share->items[i];
        if (!same_file(&t->id, key))
            continue;
        if (copy_image(&t->img, img, err) < 0)
            return -1;
        if (copy_mips(&t->mips, mips, err) < 0) {
            scn_image_free(img);
            return -1;
        }
        return 1;
    }
    return 0;
}

int scn_texshare_add(struct scn_texshare *share, const struct scn_texshare_key *key,
                     const struct scn_image *img, const struct scn_mips *mips,
                     struct scn_error *err)
{
    if (share->count == share->capacity) {
        int capacity = share->capacity ? 2 * share->capacity : 8;
        void *grown = realloc(share->items, (size_t)capacity * sizeof *share->items);
        if (!grown)
            return scn_fail(err, "out of memory");
        share->items = grown;
        share->capacity = capacity;
    }
    struct shared_texture *t = &share->items[share->count];
    t->id = *key;
    if (copy_image(img, &t->img, err) < 0)
        return -1;
    if (copy_mips(mips, &t->mips, err) < 0) {
        scn_image_free(&t->img);
        return -1;
    }
    share->count++;
    return 0;
}
