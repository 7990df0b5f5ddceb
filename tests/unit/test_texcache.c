/* test_texcache.c -- mip levels made on the CPU (core/image/mipmap.h), the
 * content hash (core/base/hash64.h) and the decoded-texture cache
 * (core/image/texcache.h): its key, its checks, its opt-out, for files and for
 * generated images (keyed by name, size, parameters and build-id,
 * core/base/build_id.h).
 *
 * Needs image_oiio.so for the decodes of a miss: from SCENE_MODULE_DIR,
 * else build/lib/scene/modules (tests run from the repository root).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "build_id.h"
#include "hash64.h"
#include "image.h"
#include "mipmap.h"
#include "scratch.h"
#include "texcache.h"

static char tmpdir[256];

static void make_image(struct scn_image *img, int w, int h, unsigned seed)
{
    struct scn_error err;
    assert_int_equal(scn_image_alloc(img, w, h, false, &err), 0);
    for (size_t i = 0; i < (size_t)w * h * 4; i++)
        img->pixels8[i] = (uint8_t)((i * 2654435761u + seed) >> 13);
}

static void test_levels_where_a_box_is_exact(void **state)
{
    (void)state;
    assert_int_equal(scn_mips_count(2048, 1024), 11);
    assert_int_equal(scn_mips_count(1, 1), 0);
    assert_int_equal(scn_mips_count(5, 3), 2);
    assert_true(scn_mips_box_exact(2048, 1024, false));
    assert_true(scn_mips_box_exact(1, 8, false));
    assert_false(scn_mips_box_exact(2048, 1024, true));
    assert_false(scn_mips_box_exact(6, 4, false)); /* 6 -> 3: odd */
    struct scn_image odd;
    struct scn_mips mips;
    struct scn_error err;
    make_image(&odd, 6, 4, 1);
    assert_int_equal(scn_mips_build(&odd, &mips, &err), 0);
    assert_int_equal(mips.count, 0); /* glGenerateMipmap's job */
    scn_image_free(&odd);
}

static void test_levels_round_as_llvmpipe(void **state)
{
    (void)state;
    /* 4x2 -> 2x1 -> 1x1: each row pair's mean rounded half up, then the
     * rows' mean rounded half up (what llvmpipe's glGenerateMipmap gives). */
    struct scn_image img;
    struct scn_error err;
    assert_int_equal(scn_image_alloc(&img, 4, 2, false, &err), 0);
    const uint8_t red[8] = {0, 1, 10, 11, 1, 1, 200, 201};
    for (int i = 0; i < 8; i++)
        img.pixels8[4 * i] = red[i];
    struct scn_mips mips;
    assert_int_equal(scn_mips_build(&img, &mips, &err), 0);
    assert_int_equal(mips.count, 2);
    assert_int_equal(mips.level[0].width, 2);
    assert_int_equal(mips.level[0].height, 1);
    /* (0+1+1)>>1 = 1, (1+1+1)>>1 = 1, (1+1+1)>>1 = 1 */
    assert_int_equal(mips.level[0].pixels8[0], 1);
    /* (10+11+1)>>1 = 11, (200+201+1)>>1 = 201, (11+201+1)>>1 = 106 */
    assert_int_equal(mips.level[0].pixels8[4], 106);
    /* 2x1 -> 1x1: one pair, (1+106+1)>>1 = 54 */
    assert_int_equal(mips.level[1].pixels8[0], 54);
    scn_mips_free(&mips);
    scn_image_free(&img);
}

static void test_hash_ignores_how_bytes_are_split(void **state)
{
    (void)state;
    unsigned char bytes[1000];
    for (int i = 0; i < 1000; i++)
        bytes[i] = (unsigned char)(i * 7 + 3);
    struct scn_hash64 whole, pieces;
    scn_hash64_begin(&whole);
    scn_hash64_add(&whole, bytes, sizeof bytes);
    scn_hash64_begin(&pieces);
    for (size_t at = 0, step = 1; at < sizeof bytes; at += step, step = step * 3 % 41 + 1)
        scn_hash64_add(&pieces, bytes + at, at + step > sizeof bytes ? sizeof bytes - at : step);
    assert_true(scn_hash64_end(&whole) == scn_hash64_end(&pieces));
    bytes[999] ^= 1;
    scn_hash64_begin(&pieces);
    scn_hash64_add(&pieces, bytes, sizeof bytes);
    assert_true(scn_hash64_end(&whole) != scn_hash64_end(&pieces));
}

/* The one entry in the cache folder, or "" when none. */
static void only_entry(const char *dir, char *path, size_t size)
{
    path[0] = '\0';
    DIR *d = opendir(dir);
    if (!d)
        return;
    int n = 0;
    for (struct dirent *e; (e = readdir(d));)
        if (e->d_name[0] != '.') {
            snprintf(path, size, "%s/%s", dir, e->d_name);
            n++;
        }
    closedir(d);
    assert_int_equal(n, 1);
}

static void read_expect(const char *file, enum scn_texcache_outcome want,
                        const struct scn_image *src)
{
    struct scn_image img = { 0 };
    struct scn_mips mips;
    struct scn_error err = { { 0 } };
    enum scn_texcache_outcome got;
    assert_int_equal(scn_texcache_read(file, 0, &img, &mips, &got, &err), 0);
    assert_int_equal(got, want);
    assert_int_equal(img.width, src->width);
    assert_int_equal(img.height, src->height);
    assert_memory_equal(img.pixels8, src->pixels8, (size_t)src->width * src->height * 4);
    struct scn_mips made;
    assert_int_equal(scn_mips_build(src, &made, &err), 0);
    assert_int_equal(mips.count, made.count);
    for (int i = 0; i < made.count; i++)
        assert_memory_equal(mips.level[i].pixels8, made.level[i].pixels8,
                            (size_t)made.level[i].width * made.level[i].height * 4);
    scn_mips_free(&made);
    scn_mips_free(&mips);
    scn_image_free(&img);
}

static void test_cache_hits_only_the_same_content(void **state)
{
    (void)state;
    char cache[300], file[300], entry[600];
    struct scn_error err;
    snprintf(cache, sizeof cache, "%s/cache/made/here", tmpdir);
    snprintf(file, sizeof file, "%s/a.png", tmpdir);
    setenv("SCENE_TEXTURE_CACHE", cache, 1);
    struct scn_image a, b;
    make_image(&a, 16, 8, 1);
    make_image(&b, 16, 8, 2);
    assert_int_equal(scn_image_write(file, &a, &err), 0);

    read_expect(file, SCN_TEXCACHE_STORED, &a); /* the folder is made */
    read_expect(file, SCN_TEXCACHE_HIT, &a);
    only_entry(cache, entry, sizeof entry);

    /* A damaged entry (one pixel byte) fails its check: decoded again. */
    FILE *f = fopen(entry, "r+b");
    assert_non_null(f);
    assert_int_equal(fseek(f, -1, SEEK_END), 0);
    int last = fgetc(f);
    assert_int_not_equal(last, EOF);
    assert_int_equal(fseek(f, -1, SEEK_END), 0);
    assert_int_not_equal(fputc(last ^ 0xff, f), EOF);
    assert_int_equal(fclose(f), 0);
    read_expect(file, SCN_TEXCACHE_STORED, &a);
    read_expect(file, SCN_TEXCACHE_HIT, &a);
    /* So does a cut one. */
    assert_int_equal(truncate(entry, 100), 0);
    read_expect(file, SCN_TEXCACHE_STORED, &a);

    /* New content under the same name misses: the key is the bytes. */
    assert_int_equal(scn_image_write(file, &b, &err), 0);
    read_expect(file, SCN_TEXCACHE_STORED, &b);
    read_expect(file, SCN_TEXCACHE_HIT, &b);

    /* Off: decoded, nothing kept. */
    setenv("SCENE_TEXTURE_CACHE", "off", 1);
    read_expect(file, SCN_TEXCACHE_OFF, &b);
    /* A folder that cannot be made: decoded all the same. */
    char blocked[300];
    snprintf(blocked, sizeof blocked, "%s/a.png/below", tmpdir);
    setenv("SCENE_TEXTURE_CACHE", blocked, 1);
    read_expect(file, SCN_TEXCACHE_UNSAVED, &b);
    scn_image_free(&a);
    scn_image_free(&b);
    setenv("SCENE_TEXTURE_CACHE", "off", 1);
}

static void test_cache_keeps_the_decoders_messages(void **state)
{
    (void)state;
    char cache[300], file[300];
    snprintf(cache, sizeof cache, "%s/cache2", tmpdir);
    snprintf(file, sizeof file, "%s/missing.png", tmpdir);
    setenv("SCENE_TEXTURE_CACHE", cache, 1);
    struct scn_image img = { 0 }, direct = { 0 };
    struct scn_mips mips;
    struct scn_error err = { { 0 } }, err_direct = { { 0 } };
    assert_int_equal(scn_texcache_read(file, 0, &img, &mips, NULL, &err), -1);
    assert_int_equal(scn_image_read(file, false, 0, &direct, &err_direct), -1);
    assert_string_equal(err.message, err_direct.message);
    /* Too large for max_side: refused as a decode refuses it, hit or not. */
    struct scn_image a;
    make_image(&a, 16, 8, 3);
    snprintf(file, sizeof file, "%s/wide.png", tmpdir);
    assert_int_equal(scn_image_write(file, &a, &err), 0);
    assert_int_equal(scn_texcache_read(file, 0, &img, &mips, NULL, &err), 0);
    scn_mips_free(&mips);
    scn_image_free(&img);
    assert_int_equal(scn_texcache_read(file, 8, &img, &mips, NULL, &err), -1);
    assert_non_null(strstr(err.message, "exceeds the 8 limit"));
    scn_image_free(&a);
    setenv("SCENE_TEXTURE_CACHE", "off", 1);
}

/* A stand-in generator: a 16x8 image from a seed, counting its calls so a
 * test can tell a hit (not called) from a miss. */
static int generated_calls;
static int make_seeded(const void *context, struct scn_image *img, struct scn_error *err)
{
    (void)err;
    generated_calls++;
    make_image(img, 16, 8, *(const unsigned *)context);
    return 0;
}

static enum scn_texcache_outcome generate_expect(const struct scn_texcache_gen_key *key,
                                                 unsigned seed, int calls)
{
    struct scn_image img = { 0 }, want;
    struct scn_mips mips;
    struct scn_error err = { { 0 } };
    enum scn_texcache_outcome got;
    generated_calls = 0;
    assert_int_equal(scn_texcache_generated(key, make_seeded, &seed, &img, &mips, &got, &err), 0);
    assert_int_equal(generated_calls, calls);
    make_image(&want, 16, 8, seed);
    assert_memory_equal(img.pixels8, want.pixels8, (size_t)16 * 8 * 4);
    assert_int_equal(mips.count, scn_mips_count(16, 8)); /* levels, as for files */
    scn_mips_free(&mips);
    scn_image_free(&img);
    scn_image_free(&want);
    return got;
}

static void copy_file(const char *from, const char *to)
{
    FILE *in = fopen(from, "rb"), *out = fopen(to, "wb");
    assert_non_null(in);
    assert_non_null(out);
    for (int c; (c = fgetc(in)) != EOF;)
        assert_int_not_equal(fputc(c, out), EOF);
    fclose(in);
    assert_int_equal(fclose(out), 0);
}

static void test_generated_keyed_by_everything_it_depends_on(void **state)
{
    (void)state;
    char cache[300], entry_a[600], entry_b[600], unkeyed_dir[700];
    snprintf(cache, sizeof cache, "%s/gen", tmpdir);
    setenv("SCENE_TEXTURE_CACHE", cache, 1);
    /* This test's own build-id: the runner is linked with one. */
    unsigned char id_a[SCN_BUILD_ID_MAX], id_b[SCN_BUILD_ID_MAX];
    size_t id_size = scn_build_id_of((const void *)copy_file, id_a);
    assert_true(id_size >= 8);
    memcpy(id_b, id_a, id_size);
    id_b[id_size - 1] ^= 1; /* another build */
    double frame[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    struct scn_texcache_gen_key a = {"stand_in", 16, 8, frame, 9, id_a, id_size};

    assert_int_equal(generate_expect(&a, 1, 1), SCN_TEXCACHE_STORED);
    assert_int_equal(generate_expect(&a, 1, 0), SCN_TEXCACHE_HIT);
    only_entry(cache, entry_a, sizeof entry_a);

    /* Another build-id: its own entry, never the first build's pixels. */
    struct scn_texcache_gen_key b = a;
    b.code_id = id_b;
    assert_int_equal(generate_expect(&b, 2, 1), SCN_TEXCACHE_STORED);
    assert_int_equal(generate_expect(&b, 2, 0), SCN_TEXCACHE_HIT);
    assert_int_equal(generate_expect(&a, 1, 0), SCN_TEXCACHE_HIT);
    /* The entry of build a put under build b's name: its stored key (the
     * build-id in it) is a's, so it is not used, and b's is made again. */
    unsigned char bytes_b[SCN_TEXCACHE_GEN_KEY_MAX];
    assert_true(scn_texcache_generated_key(&b, bytes_b) > 0);
    DIR *d = opendir(cache);
    assert_non_null(d);
    entry_b[0] = '\0';
    for (struct dirent *e; (e = readdir(d));)
        if (e->d_name[0] != '.' && strcmp(strrchr(entry_a, '/') + 1, e->d_name) != 0)
            snprintf(entry_b, sizeof entry_b, "%s/%s", cache, e->d_name);
    closedir(d);
    assert_true(entry_b[0] != '\0');
    copy_file(entry_a, entry_b);
    assert_int_equal(generate_expect(&b, 2, 1), SCN_TEXCACHE_STORED);
    assert_int_equal(generate_expect(&b, 2, 0), SCN_TEXCACHE_HIT);

    /* Every part of the key counts: the name, each side, a parameter's
     * bits (-0.0 is not 0.0), the parameter count. */
    struct scn_texcache_gen_key k = a;
    k.generator = "stand_in2";
    assert_int_equal(generate_expect(&k, 3, 1), SCN_TEXCACHE_STORED);
    k = a;
    k.width = 17;
    assert_int_equal(generate_expect(&k, 3, 1), SCN_TEXCACHE_STORED);
    k = a;
    k.height = 9;
    assert_int_equal(generate_expect(&k, 3, 1), SCN_TEXCACHE_STORED);
    double flipped[9] = {1, -0.0, 0, 0, 1, 0, 0, 0, 1};
    k = a;
    k.params = flipped;
    assert_int_equal(generate_expect(&k, 3, 1), SCN_TEXCACHE_STORED);
    k = a;
    k.param_count = 8;
    assert_int_equal(generate_expect(&k, 3, 1), SCN_TEXCACHE_STORED);
    assert_int_equal(generate_expect(&a, 1, 0), SCN_TEXCACHE_HIT);

    /* A damaged entry is made again and rewritten. */
    FILE *f = fopen(entry_a, "r+b");
    assert_non_null(f);
    assert_int_equal(fseek(f, -1, SEEK_END), 0);
    int last = fgetc(f);
    assert_int_equal(fseek(f, -1, SEEK_END), 0);
    assert_int_not_equal(fputc(last ^ 0xff, f), EOF);
    assert_int_equal(fclose(f), 0);
    assert_int_equal(generate_expect(&a, 1, 1), SCN_TEXCACHE_STORED);
    assert_int_equal(generate_expect(&a, 1, 0), SCN_TEXCACHE_HIT);

    /* No build-id: made every time, nothing written. */
    snprintf(unkeyed_dir, sizeof unkeyed_dir, "%s/unkeyed", tmpdir);
    setenv("SCENE_TEXTURE_CACHE", unkeyed_dir, 1);
    k = a;
    k.code_id_size = 0;
    assert_int_equal(generate_expect(&k, 4, 1), SCN_TEXCACHE_UNKEYED);
    assert_int_equal(generate_expect(&k, 4, 1), SCN_TEXCACHE_UNKEYED);
    struct stat st;
    assert_int_not_equal(stat(unkeyed_dir, &st), 0);
    /* Off: made, nothing kept. */
    setenv("SCENE_TEXTURE_CACHE", "off", 1);
    assert_int_equal(generate_expect(&a, 1, 1), SCN_TEXCACHE_OFF);
}

static int setup(void **state)
{
    (void)state;
    setenv("SCENE_MODULE_DIR", "build/lib/scene/modules", 0);
    /* Under the runner's scratch folder when it gives one (run-all.sh). */
    const char *tmp = getenv("TMPDIR");
    snprintf(tmpdir, sizeof tmpdir, "%s/scn_test_texcache_XXXXXX", tmp && *tmp ? tmp : "/tmp");
    return mkdtemp(tmpdir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    scratch_remove_tree(tmpdir);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_levels_where_a_box_is_exact),
        cmocka_unit_test(test_levels_round_as_llvmpipe),
        cmocka_unit_test(test_hash_ignores_how_bytes_are_split),
        cmocka_unit_test(test_cache_hits_only_the_same_content),
        cmocka_unit_test(test_cache_keeps_the_decoders_messages),
        cmocka_unit_test(test_generated_keyed_by_everything_it_depends_on),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
