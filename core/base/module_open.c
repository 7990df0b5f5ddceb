/* module_open.c -- see module_open.h. */
#include "module_open.h"

#include <dlfcn.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int scn_module_open(const char *dir, const char *file, const char *symbol, const char *what,
                    void **handle, void (**entry)(void), struct scn_error *err)
{
    if (!dir || !*dir)
        dir = getenv("SCENE_MODULE_DIR");
    if (!dir || !*dir)
        return scn_fail(err, "cannot load the %s %s: no module folder (set SCENE_MODULE_DIR)",
                        what, file);
    char path[PATH_MAX];
    int n = snprintf(path, sizeof path, "%s/%s", dir, file);
    if (n < 0 || (size_t)n >= sizeof path)
        return scn_fail(err, "cannot load the %s: the path in %s is too long", what, dir);
    const char *why;
    void *h = scn_dl_open(path, 0, &why);
    if (!h)
        return scn_fail(err, "cannot load the %s %s: %s", what, path, why);
    if (scn_dl_entry(h, symbol, entry, &why) != 0) {
        scn_fail(err, "%s %s: %s", what, path, why);
        dlclose(h);
        return -1;
    }
    *handle = h;
    return 0;
}

void *scn_dl_open(const char *path, int extra_flags, const char **why)
{
    dlerror(); /* a stale message must not be taken for this one's */
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL | extra_flags);
    if (!h) {
        const char *text = dlerror();
        *why = text ? text : "unknown error";
    }
    return h;
}

int scn_dl_entry(void *handle, const char *symbol, void (**entry)(void), const char **why)
{
    dlerror();
    void *sym = dlsym(handle, symbol);
    if (!sym) {
        if (why) {
            const char *text = dlerror();
            *why = text ? text : "symbol missing";
        }
        return -1;
    }
    /* POSIX guarantees a data pointer from dlsym converts to a function. */
    memcpy(entry, &sym, sizeof *entry);
    return 0;
}
