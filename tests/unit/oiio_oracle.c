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
    /* A case that reaches the oracle without declaring it at its start
     * would be cut short here with its allocations unreleased; fail it by
     * name instead, so that the declaration is added. */
    const char *unavailable = getenv("SCENE_TEST_IMAGE_MODULE_SKIP");
    if (unavailable && *unavailable)
        fail_msg("this case uses the image module but does not call oiio_oracle_required() "
                 "first, and the module is unavailable here: %s", unavailable);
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

void oiio_oracle_required(void)
{
    /* tools/valgrind-unit.sh sets this when valgrind cannot run the
     * start-up code of the module's libraries on this host (libhwy's RDTSCP
     * on a CPU without the flag): the case is skipped before it allocates
     * anything. It runs natively in make test and under AddressSanitizer in
     * make test SANITIZE=1. */
    const char *unavailable = getenv("SCENE_TEST_IMAGE_MODULE_SKIP");
    if (unavailable && *unavailable) {
        print_message("skipped: the image module is unavailable here: %s\n", unavailable);
        skip();
    }
}
