/* plugin_share.c -- effect libraries held for a batch (plugin_share.h). */
#include "plugin_share.h"

#include "module_open.h"

#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

struct library {
    char *path;
    void *handle; /* the share's own reference */
    dev_t dev;
    ino_t ino;
    off_t size;
    struct timespec mtime;
};

struct scn_plugin_share {
    struct library *items;
    int count, capacity;
};

struct scn_plugin_share *scn_plugin_share_new(void)
{
    return calloc(1, sizeof(struct scn_plugin_share));
}

void scn_plugin_share_free(struct scn_plugin_share *share)
{
    if (!share)
        return;
    for (int i = 0; i < share->count; i++) {
        dlclose(share->items[i].handle);
        free(share->items[i].path);
    }
    free(share->items);
    free(share);
}

static bool same_file(const struct library *lib, const struct stat *st)
{
    return lib->dev == st->st_dev && lib->ino == st->st_ino && lib->size == st->st_size &&
           lib->mtime.tv_sec == st->st_mtim.tv_sec && lib->mtime.tv_nsec == st->st_mtim.tv_nsec;
}

bool scn_plugin_share_holds(struct scn_plugin_share *share, const char *so_path)
{
    for (int i = 0; i < share->count; i++) {
        struct library *lib = &share->items[i];
        if (strcmp(lib->path, so_path) != 0)
            continue;
        struct stat st;
        if (stat(so_path, &st) == 0 && same_file(lib, &st))
            return true;
        /* Rebuilt (or gone): while the share holds it, dlopen() of this
         * path would hand back the old code. */
        dlclose(lib->handle);
        free(lib->path);
        *lib = share->items[--share->count];
        return false;
    }
    return false;
}

int scn_plugin_share_keep(struct scn_plugin_share *share, const char *so_path,
                          struct scn_error *err)
{
    struct stat st;
    if (stat(so_path, &st) != 0)
        return scn_fail(err, "%s: cannot identify the effect library", so_path);
    if (share->count == share->capacity) {
        int capacity = share->capacity ? 2 * share->capacity : 16;
        struct library *grown = realloc(share->items, (size_t)capacity * sizeof *grown);
        if (!grown)
            return scn_fail(err, "out of memory");
        share->items = grown;
        share->capacity = capacity;
    }
    char *path = strdup(so_path);
    if (!path)
        return scn_fail(err, "out of memory");
    /* Already loaded by the caller: this only counts one more reference. */
    const char *why;
    void *handle = scn_dl_open(so_path, 0, &why);
    if (!handle) {
        free(path);
        return scn_fail(err, "%s: cannot keep loaded: %s", so_path, why);
    }
    share->items[share->count++] = (struct library){
        path, handle, st.st_dev, st.st_ino, st.st_size, st.st_mtim};
    return 0;
}
