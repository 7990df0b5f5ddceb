/* test_files.c -- the file-system edges of the core: atomic replacement
 * (core/base/file_write.h), non-blocking regular-file opens (core/base/file_read.h)
 * and outputs that are inputs (core/base/output_guard.h). */
#include <dirent.h>
#include <errno.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "error.h"
#include "file_read.h"
#include "file_write.h"
#include "output_guard.h"
#include "scratch.h"

/* A fresh folder for each test, removed with what it holds. */
static int make_dir(void **state)
{
    static char dir[256];
    if (scratch_make_dir(dir, sizeof dir, "test_files") != 0)
        return -1;
    *state = dir;
    return 0;
}

static int remove_dir(void **state)
{
    return scratch_remove_tree(*state);
}

static int entries(const char *dir)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d)) != NULL)
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0)
            n++;
    if (d)
        closedir(d);
    return n;
}

static void read_whole(const char *path, char *buf, size_t size)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    size_t n = fread(buf, 1, size - 1, f);
    buf[n] = '\0';
    fclose(f);
}

static void test_replace_writes_and_replaces(void **state)
{
    const char *dir = *state;
    char path[256], got[64];
    struct scn_error err;
    snprintf(path, sizeof path, "%s/out.txt", dir);
    assert_int_equal(scn_file_replace(path, "first", 5, &err), 0);
    read_whole(path, got, sizeof got);
    assert_string_equal(got, "first");
    const void *parts[2] = { "sec", "ond" };
    const size_t sizes[2] = { 3, 3 };
    assert_int_equal(scn_file_replace_parts(path, parts, sizes, 2, &err), 0);
    read_whole(path, got, sizeof got);
    assert_string_equal(got, "second");
    /* No temporary file is left beside it. */
    assert_int_equal(entries(dir), 1);
}

static void test_replace_refuses_bad_targets(void **state)
{
    const char *dir = *state;
    char path[256];
    struct scn_error err;
    snprintf(path, sizeof path, "%s/no_such_folder/out.txt", dir);
    assert_int_equal(scn_file_replace(path, "x", 1, &err), -1);
    assert_non_null(strstr(err.message, "cannot use the folder"));
    assert_non_null(strstr(err.message, "No such file or directory"));

    snprintf(path, sizeof path, "%s/", dir);
    assert_int_equal(scn_file_replace(path, "x", 1, &err), -1);
    assert_non_null(strstr(err.message, "no file name after the folder"));

    snprintf(path, sizeof path, "%s/fifo", dir);
    assert_int_equal(mkfifo(path, 0600), 0);
    assert_int_equal(scn_file_replace(path, "x", 1, &err), -1);
    assert_non_null(strstr(err.message, "not a regular file"));
    assert_int_equal(entries(dir), 1); /* the FIFO alone */
}

static void test_replace_in_unwritable_folder_keeps_old(void **state)
{
    if (geteuid() == 0)
        skip(); /* root writes anywhere; tests/cli/failure_paths.sh covers it */
    const char *dir = *state;
    char path[256], got[64];
    struct scn_error err;
    snprintf(path, sizeof path, "%s/out.txt", dir);
    assert_int_equal(scn_file_replace(path, "old", 3, &err), 0);
    assert_int_equal(chmod(dir, 0555), 0);
    int rc = scn_file_replace(path, "new", 3, &err);
    chmod(dir, 0755);
    assert_int_equal(rc, -1);
    assert_non_null(strstr(err.message, "Permission denied"));
    read_whole(path, got, sizeof got);
    assert_string_equal(got, "old");
}

static void test_open_regular_refuses_without_blocking(void **state)
{
    const char *dir = *state;
    char path[256];
    struct scn_error err;
    snprintf(path, sizeof path, "%s/fifo", dir);
    assert_int_equal(mkfifo(path, 0600), 0);
    /* Without O_NONBLOCK this would wait for a writer forever. */
    assert_null(scn_file_open_regular(path, &err));
    assert_non_null(strstr(err.message, "is a FIFO, not a regular file"));
    assert_int_equal(scn_file_check_regular(path, &err), -1);

    assert_null(scn_file_open_regular("/dev/null", &err));
    assert_non_null(strstr(err.message, "is a character device"));

    assert_null(scn_file_open_regular(dir, &err));
    assert_non_null(strstr(err.message, "Is a directory"));
    assert_int_equal(errno, EISDIR);

    snprintf(path, sizeof path, "%s/missing", dir);
    assert_null(scn_file_open_regular(path, &err));
    assert_int_equal(errno, ENOENT);

    /* A regular file opens, and reads block as usual (O_NONBLOCK cleared). */
    snprintf(path, sizeof path, "%s/plain", dir);
    assert_int_equal(scn_file_replace(path, "text", 4, &err), 0);
    FILE *f = scn_file_open_regular(path, &err);
    assert_non_null(f);
    char buf[8] = { 0 };
    assert_int_equal(fread(buf, 1, sizeof buf - 1, f), 4);
    assert_string_equal(buf, "text");
    fclose(f);
}

static void test_output_guard_sees_links(void **state)
{
    const char *dir = *state;
    char input[256], hard[256], soft[256], other[256], spelled[300];
    struct scn_error err;
    snprintf(input, sizeof input, "%s/in.png", dir);
    snprintf(hard, sizeof hard, "%s/hard.png", dir);
    snprintf(soft, sizeof soft, "%s/soft.png", dir);
    snprintf(other, sizeof other, "%s/other.png", dir);
    snprintf(spelled, sizeof spelled, "%s/./in.png", dir);
    assert_int_equal(scn_file_replace(input, "i", 1, &err), 0);
    assert_int_equal(scn_file_replace(other, "o", 1, &err), 0);
    assert_int_equal(link(input, hard), 0);
    assert_int_equal(symlink("in.png", soft), 0);

    assert_true(scn_same_file(input, hard));
    assert_true(scn_same_file(input, soft));
    assert_true(scn_same_file(input, spelled));
    assert_false(scn_same_file(input, other));
    assert_false(scn_same_file(input, "/no/such/file"));

    assert_int_equal(scn_output_not(soft, input, "texture 't'", &err), -1);
    assert_non_null(strstr(err.message, "would overwrite texture 't'"));
    assert_int_equal(scn_output_not(other, input, "texture 't'", &err), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_replace_writes_and_replaces, make_dir, remove_dir),
        cmocka_unit_test_setup_teardown(test_replace_refuses_bad_targets, make_dir, remove_dir),
        cmocka_unit_test_setup_teardown(test_replace_in_unwritable_folder_keeps_old, make_dir,
                                        remove_dir),
        cmocka_unit_test_setup_teardown(test_open_regular_refuses_without_blocking, make_dir,
                                        remove_dir),
        cmocka_unit_test_setup_teardown(test_output_guard_sees_links, make_dir, remove_dir),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
