/* test_texshare.c -- decoded image files shared between a batch's scenes
 * (core/image/texshare.h): a copy comes back for the same file, the same file
 * under another spelling matches, and a rewritten file does not. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "image.h"
#include "mipmap.h"
#include "scratch.h"
#include "texshare.h"

static char dir[256];
static char path[300];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/test_texshare.XXXXXX");
    if (!mkdtemp(dir))
        return -1;
    snprintf(path, sizeof path, "%s/tex.png", dir);
    scratch_write_text(path, "the bytes of a first version");
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    return scratch_remove_tree(dir);
}

static void make_image(struct scn_image *img, struct scn_mips *mips)
{
    struct scn_error err;
    assert_int_equal(scn_image_alloc(img, 4, 2, false, &err), 0);
    for (int i = 0; i < 4 * 4 * 2; i++)
        img->pixels8[i] = (uint8_t)(i * 7);
    assert_int_equal(scn_mips_build(img, mips, &err), 0);
    assert_true(mips->count > 0);
}

static void test_same_file_shared_as_a_copy(void **state)
{
    (void)state;
    struct scn_error err;
    struct scn_texshare *share = scn_texshare_new();
    assert_non_null(share);
    struct scn_image img, got;
    struct scn_mips mips, got_mips;
    make_image(&img, &mips);
    struct scn_texshare_key key, again;
    assert_int_equal(scn_texshare_identify(path, &key, &err), 0);
    assert_int_equal(scn_texshare_find(share, &key, &got, &got_mips, &err), 0);
    assert_int_equal(scn_texshare_add(share, &key, &img, &mips, &err), 0);
    /* Another spelling of the same file. */
    char other[400];
    snprintf(other, sizeof other, "%s/./tex.png", dir);
    assert_int_equal(scn_texshare_identify(other, &again, &err), 0);
    assert_int_equal(scn_texshare_find(share, &again, &got, &got_mips, &err), 1);
    assert_int_equal(got.width, 4);
    assert_memory_equal(got.pixels8, img.pixels8, 4 * 4 * 2);
    assert_ptr_not_equal(got.pixels8, img.pixels8);
    assert_int_equal(got_mips.count, mips.count);
    assert_memory_equal(got_mips.level[0].pixels8, mips.level[0].pixels8,
                        4 * (size_t)mips.level[0].width * (size_t)mips.level[0].height);
    scn_image_free(&got);
    scn_mips_free(&got_mips);
    scn_image_free(&img);
    scn_mips_free(&mips);
    scn_texshare_free(share);
}

static void test_rewritten_file_not_shared(void **state)
{
    (void)state;
    struct scn_error err;
    struct scn_texshare *share = scn_texshare_new();
    struct scn_image img, got;
    struct scn_mips mips, got_mips;
    make_image(&img, &mips);
    struct scn_texshare_key key, later;
    assert_int_equal(scn_texshare_identify(path, &key, &err), 0);
    assert_int_equal(scn_texshare_add(share, &key, &img, &mips, &err), 0);
    /* Replaced by another file under the same name (a new inode). */
    char tmp[400];
    snprintf(tmp, sizeof tmp, "%s/new", dir);
    scratch_write_text(tmp, "a second version, longer than the first");
    assert_int_equal(rename(tmp, path), 0);
    assert_int_equal(scn_texshare_identify(path, &later, &err), 0);
    assert_int_equal(scn_texshare_find(share, &later, &got, &got_mips, &err), 0);
    scn_image_free(&img);
    scn_mips_free(&mips);
    scn_texshare_free(share);
}

static void test_missing_file_not_identified(void **state)
{
    (void)state;
    struct scn_error err;
    struct scn_texshare_key key;
    char missing[400];
    snprintf(missing, sizeof missing, "%s/none.png", dir);
    assert_int_equal(scn_texshare_identify(missing, &key, &err), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_same_file_shared_as_a_copy, setup, teardown),
        cmocka_unit_test_setup_teardown(test_rewritten_file_not_shared, setup, teardown),
        cmocka_unit_test_setup_teardown(test_missing_file_not_identified, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
