/* oiio_oracle.c -- see oiio_oracle.h. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "oiio_oracle.h"

const struct scn_image_module *oiio_oracle(void)
{
    static const struct scn_image_module *table;
    if (table)
        return table;
    const char *dir = getenv("SCENE_MODULE_DIR");
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir && *dir ? dir : "build/lib/scene/modules",
             SCN_IMAGE_MODULE_FILE);
    void *handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!handle)
        fail_msg("cannot load %s: %s", path, dlerror());
    void *sym = dlsym(handle, SCN_IMAGE_MODULE_SYMBOL);
    assert_non_null(sym);
    scn_image_module_entry entry;
    /* POSIX guarantees a data pointer from dlsym converts to a function. */
    memcpy(&entry, &sym, sizeof entry);
    table = entry();
    assert_non_null(table);
    assert_int_equal(table->abi, SCN_IMAGE_MODULE_ABI);
    return table;
}
