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
    dlerror();
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char *why = dlerror();
        return scn_fail(err, "cannot load the %s %s: %s", what, path, why ? why : "unknown error");
    }
    void *sym = dlsym(h, symbol);
    if (!sym) {
        const char *why = dlerror();
        scn_fail(err, "%s %s: %s", what, path, why ? why : "symbol missing");
        dlclose(h);
        return -1;
    }
    /* POSIX guarantees a data pointer from dlsym converts to a function. */
    memcpy(entry, &sym, sizeof *entry);
    *handle = h;
    return 0;
}
