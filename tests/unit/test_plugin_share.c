/* test_plugin_share.c -- effect libraries kept loaded for a batch
 * (core/plugin/plugin_share.h): a kept library stays mapped after its scene let
 * it go, is reported held while its file is unchanged, and is let go when
 * the file changes (so the next load maps the new one) or the batch ends.
 * A copy of the built-in phong library in a scratch folder stands in for an
 * effect, so that rewriting it touches nothing of the build. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dlfcn.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "plugin_share.h"
#include "scratch.h"

static char dir[256];
static char lib[300];

static int copy_file(const char *from, const char *to)
{
    FILE *in = fopen(from, "rb"), *out = in ? fopen(to, "wb") : NULL;
    char buf[65536];
    size_t n;
    int rc = in && out ? 0 : -1;
    while (rc == 0 && (n = fread(buf, 1, sizeof buf, in)) > 0)
        if (fwrite(buf, 1, n, out) != n)
            rc = -1;
    if (in)
        fclose(in);
    if (out && fclose(out) != 0)
        rc = -1;
    return rc;
}

static int setup(void **state)
{
    (void)state;
    const char *build = getenv("SCENE_BUILD");
    char phong[512];
    snprintf(phong, sizeof phong, "%s/lib/scene/effects/phong/phong.so",
             build && *build ? build : "build");
    const char *tmp = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/test_plugin_share.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(dir))
        return -1;
    snprintf(lib, sizeof lib, "%s/probe.so", dir);
    if (copy_file(phong, lib) < 0) {
        fprintf(stderr, "test_plugin_share: cannot copy %s\n", phong);
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    return scratch_remove_tree(dir);
}

/* Whether lib is mapped in this process now (RTLD_NOLOAD loads nothing). */
static int is_loaded(void)
{
    void *h = dlopen(lib, RTLD_NOW | RTLD_LOCAL | RTLD_NOLOAD);
    if (h)
        dlclose(h);
    return h != NULL;
}

static void test_kept_then_released_when_the_file_changes(void **state)
{
    (void)state;
    struct scn_plugin_share *share = scn_plugin_share_new();
    assert_non_null(share);
    assert_false(scn_plugin_share_holds(share, lib));
    /* A scene loads the library, the share keeps it, the scene ends. */
    void *scene_handle = dlopen(lib, RTLD_NOW | RTLD_LOCAL);
    assert_non_null(scene_handle);
    struct scn_error err;
    assert_int_equal(scn_plugin_share_keep(share, lib, &err), 0);
    dlclose(scene_handle);
    assert_true(is_loaded());
    assert_true(scn_plugin_share_holds(share, lib));
    /* Rebuilt: another modification time. The share lets it go, so a
     * dlopen of this path would map the new file. */
    struct timespec times[2] = {{0, UTIME_OMIT}, {1000000000, 0}};
    assert_int_equal(utimensat(AT_FDCWD, lib, times, 0), 0);
    assert_false(scn_plugin_share_holds(share, lib));
    assert_false(is_loaded());
    scn_plugin_share_free(share);
}

static void test_free_lets_go(void **state)
{
    (void)state;
    struct scn_plugin_share *share = scn_plugin_share_new();
    void *scene_handle = dlopen(lib, RTLD_NOW | RTLD_LOCAL);
    assert_non_null(scene_handle);
    struct scn_error err;
    assert_int_equal(scn_plugin_share_keep(share, lib, &err), 0);
    dlclose(scene_handle);
    assert_true(is_loaded());
    scn_plugin_share_free(share);
    assert_false(is_loaded());
    scn_plugin_share_free(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_kept_then_released_when_the_file_changes),
        cmocka_unit_test(test_free_lets_go),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
