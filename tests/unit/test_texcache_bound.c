/* test_texcache_bound.c -- the texture cache's size bound
 * (core/image/texcache_evict.h, core/image/texcache_folder.h): SCENE_TEXTURE_CACHE_MAX
 * read as a size, least recently used entries evicted first (a hit counts
 * as a use), no entry over a quarter of the bound kept, abandoned
 * temporaries removed, and two processes storing and evicting in one
 * folder at once: every image either comes whole from the cache or is
 * made again, and the folder ends within its bound.
 *
 * Generated images only (a stand-in generator, as test_texcache.c's): the
 * bound treats file entries and generated ones alike, and no decoder is
 * needed.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "build_id.h"
#include "image.h"
#include "mipmap.h"
#include "scratch.h"
#include "texcache.h"
#include "texcache_folder.h"

static char tmpdir[256];
static unsigned char code_id[SCN_BUILD_ID_MAX];
static size_t code_id_size;

static void fill(struct scn_image *img, unsigned seed)
{
    for (size_t i = 0; i < (size_t)img->width * img->height * 4; i++)
        img->pixels8[i] = (uint8_t)((i * 2654435761u + seed) >> 13);
}

/* 16x8 pixels from the seed the key's width carries. */
static int make_seeded(const void *context, struct scn_image *img, struct scn_error *err)
{
    if (scn_image_alloc(img, 16, 8, false, err) < 0)
        return -1;
    fill(img, *(const unsigned *)context);
    return 0;
}

/* Image i: its key (width 100 + i) and pixels (seed i). Returns the
 * outcome, or -1 when the pixels or levels are not image i's. */
static int get(int i)
{
    struct scn_texcache_gen_key key = {"bound_test", 100 + i, 8, NULL, 0, code_id, code_id_size};
    unsigned seed = (unsigned)i;
    struct scn_image img = {0}, want = {0};
    struct scn_mips mips;
    struct scn_error err;
    enum scn_texcache_outcome got;
    if (scn_texcache_generated(&key, make_seeded, &seed, &img, &mips, &got, &err) < 0)
        return -1;
    int result = (int)got;
    if (scn_image_alloc(&want, 16, 8, false, &err) < 0)
        return -1;
    fill(&want, seed);
    struct scn_mips made;
    if (img.width != 16 || img.height != 8 || memcmp(img.pixels8, want.pixels8, 16 * 8 * 4) != 0 ||
        scn_mips_build(&want, &made, &err) < 0)
        result = -1;
    else {
        if (mips.count != made.count)
            result = -1;
        for (int l = 0; result >= 0 && l < made.count; l++)
            if (memcmp(mips.level[l].pixels8, made.level[l].pixels8,
                       (size_t)made.level[l].width * made.level[l].height * 4) != 0)
                result = -1;
        scn_mips_free(&made);
    }
    scn_mips_free(&mips);
    scn_image_free(&img);
    scn_image_free(&want);
    return result;
}

/* The entries in dir: how many, their total size, and the number of
 * hidden temporaries (".*.tmp-*"). */
static int scan(const char *dir, uint64_t *total, int *temps)
{
    int n = 0;
    *total = 0;
    if (temps)
        *temps = 0;
    DIR *d = opendir(dir);
    if (!d)
        return 0;
    for (struct dirent *e; (e = readdir(d));) {
        char path[600];
        struct stat st;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (e->d_name[0] == '.') {
            if (temps && strstr(e->d_name, ".tmp-"))
                (*temps)++;
            continue;
        }
        if (stat(path, &st) == 0) {
            *total += (uint64_t)st.st_size;
            n++;
        }
    }
    closedir(d);
    return n;
}

/* The path of image i's entry in dir ("" when there is none). */
static void entry_of(const char *dir, int i, char *path, size_t size)
{
    /* Store it alone in a scratch folder, whose only entry has the name. */
    char alone[400];
    snprintf(alone, sizeof alone, "%s/alone-%d", tmpdir, i);
    char *saved = strdup(getenv("SCENE_TEXTURE_CACHE"));
    setenv("SCENE_TEXTURE_CACHE", alone, 1);
    assert_true(get(i) >= 0);
    setenv("SCENE_TEXTURE_CACHE", saved, 1);
    free(saved);
    DIR *d = opendir(alone);
    assert_non_null(d);
    path[0] = '\0';
    for (struct dirent *e; (e = readdir(d));)
        if (e->d_name[0] != '.')
            snprintf(path, size, "%s/%s", dir, e->d_name);
    closedir(d);
    assert_true(path[0] != '\0');
}

/* The size of one entry (they are all the same here). */
static uint64_t entry_size(void)
{
    char dir[400];
    snprintf(dir, sizeof dir, "%s/one", tmpdir);
    setenv("SCENE_TEXTURE_CACHE", dir, 1);
    unsetenv("SCENE_TEXTURE_CACHE_MAX");
    assert_true(get(0) >= 0);
    uint64_t total;
    assert_int_equal(scan(dir, &total, NULL), 1);
    return total;
}

static void set_max(uint64_t bytes)
{
    char text[32];
    snprintf(text, sizeof text, "%llu", (unsigned long long)bytes);
    setenv("SCENE_TEXTURE_CACHE_MAX", text, 1);
}

static void age(const char *path, time_t seconds_ago)
{
    struct timespec t[2] = {{time(NULL) - seconds_ago, 0}, {time(NULL) - seconds_ago, 0}};
    assert_int_equal(utimensat(AT_FDCWD, path, t, 0), 0);
}

static void test_the_limit_is_read_as_a_size(void **state)
{
    (void)state;
    struct scn_texcache_place p;
    setenv("SCENE_TEXTURE_CACHE", tmpdir, 1);
    unsetenv("SCENE_TEXTURE_CACHE_MAX");
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_ON);
    assert_true(p.max_bytes == SCN_TEXCACHE_DEFAULT_MAX);
    assert_true(p.entry_max == SCN_TEXCACHE_DEFAULT_MAX / 4);
    setenv("SCENE_TEXTURE_CACHE_MAX", "64K", 1);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_ON);
    assert_true(p.max_bytes == 65536 && p.entry_max == 16384);
    setenv("SCENE_TEXTURE_CACHE_MAX", "2G", 1);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_ON);
    assert_true(p.max_bytes == (uint64_t)2 << 30);
    setenv("SCENE_TEXTURE_CACHE_MAX", "0", 1);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_OFF);
    /* Not understood: not used at all, rather than with a bound the user
     * did not ask for. */
    setenv("SCENE_TEXTURE_CACHE_MAX", "lots", 1);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_REFUSED);
    assert_non_null(strstr(p.note, "SCENE_TEXTURE_CACHE_MAX=lots: expected a size"));
    assert_int_equal(get(0), SCN_TEXCACHE_OFF);
    unsetenv("SCENE_TEXTURE_CACHE_MAX");
}

static void test_least_recently_used_go_first(void **state)
{
    (void)state;
    uint64_t size = entry_size();
    char dir[400], path[5][700];
    snprintf(dir, sizeof dir, "%s/lru", tmpdir);
    for (int i = 0; i < 5; i++)
        entry_of(dir, 10 + i, path[i], sizeof path[i]);
    setenv("SCENE_TEXTURE_CACHE", dir, 1);
    set_max(4 * size + size / 2); /* room for four */
    for (int i = 0; i < 4; i++)
        assert_int_equal(get(10 + i), SCN_TEXCACHE_STORED);
    /* Written at 400, 300, 200, 100 s ago; the oldest then used now. */
    for (int i = 0; i < 4; i++)
        age(path[i], 400 - 100 * i);
    assert_int_equal(get(10), SCN_TEXCACHE_HIT);
    struct stat st;
    assert_int_equal(stat(path[0], &st), 0);
    assert_true(st.st_mtime >= time(NULL) - 5); /* the hit recorded */
    /* A fifth entry: the least recently used one (11) goes, not the oldest
     * written (10). */
    assert_int_equal(get(14), SCN_TEXCACHE_STORED);
    uint64_t total;
    assert_int_equal(scan(dir, &total, NULL), 4);
    assert_true(total <= 4 * size + size / 2);
    assert_int_not_equal(stat(path[1], &st), 0);
    for (int i = 0; i < 5; i++)
        if (i != 1)
            assert_int_equal(stat(path[i], &st), 0);
    assert_int_equal(get(10), SCN_TEXCACHE_HIT);
    assert_int_equal(get(11), SCN_TEXCACHE_STORED); /* made again; 12 goes */
    assert_int_not_equal(stat(path[2], &st), 0);
    /* A smaller bound: the next write takes the folder down to it, by use
     * alone (times set, as a file system's coarse clock may give the last
     * few writes the same one): 13, written first, was used last. */
    age(path[3], 10);
    age(path[0], 50);
    age(path[4], 40);
    age(path[1], 30);
    set_max(4 * size);
    assert_int_equal(get(15), SCN_TEXCACHE_STORED);
    assert_int_equal(scan(dir, &total, NULL), 4);
    assert_int_not_equal(stat(path[0], &st), 0);
    assert_int_equal(get(13), SCN_TEXCACHE_HIT);
    assert_int_equal(get(15), SCN_TEXCACHE_HIT);
    unsetenv("SCENE_TEXTURE_CACHE_MAX");
}

static void test_an_image_over_a_quarter_is_not_kept(void **state)
{
    (void)state;
    uint64_t size = entry_size();
    char dir[400];
    snprintf(dir, sizeof dir, "%s/large", tmpdir);
    setenv("SCENE_TEXTURE_CACHE", dir, 1);
    set_max(4 * size - 4); /* a quarter is just short of one entry */
    assert_int_equal(get(20), SCN_TEXCACHE_TOO_LARGE);
    assert_int_equal(get(20), SCN_TEXCACHE_TOO_LARGE);
    struct stat st;
    assert_int_not_equal(stat(dir, &st), 0); /* nothing made, not even the folder */
    set_max(4 * size);
    assert_int_equal(get(20), SCN_TEXCACHE_STORED);
    assert_int_equal(get(20), SCN_TEXCACHE_HIT);
    unsetenv("SCENE_TEXTURE_CACHE_MAX");
}

static void test_abandoned_temporaries_are_removed(void **state)
{
    (void)state;
    char dir[400], stale[600], fresh[600];
    snprintf(dir, sizeof dir, "%s/temps", tmpdir);
    setenv("SCENE_TEXTURE_CACHE", dir, 1);
    assert_int_equal(get(30), SCN_TEXCACHE_STORED);
    /* What a writer killed mid-write leaves (file_write.h's names), and
     * one a live writer is writing now. */
    snprintf(stale, sizeof stale, "%s/.x.tex.tmp-999999-1", dir);
    snprintf(fresh, sizeof fresh, "%s/.y.tex.tmp-999999-2", dir);
    scratch_write_text(stale, "part");
    scratch_write_text(fresh, "part");
    age(stale, 2 * 3600);
    assert_int_equal(get(31), SCN_TEXCACHE_STORED);
    struct stat st;
    assert_int_not_equal(stat(stale, &st), 0);
    assert_int_equal(stat(fresh, &st), 0);
}

/* One of two processes: many passes over the images in its own order,
 * each image checked whole, whether from the cache or made. */
static int churn(int which, int images, int passes)
{
    for (int p = 0; p < passes; p++)
        for (int k = 0; k < images; k++) {
            int i = which ? images - 1 - (k * 7 + p) % images : (k * 3 + p) % images;
            int got = get(40 + i);
            if (got != SCN_TEXCACHE_HIT && got != SCN_TEXCACHE_STORED)
                return 1; /* wrong pixels, or a write that failed */
        }
    return 0;
}

static void test_two_processes_evicting_at_once(void **state)
{
    (void)state;
    uint64_t size = entry_size();
    char dir[400];
    snprintf(dir, sizeof dir, "%s/shared", tmpdir);
    setenv("SCENE_TEXTURE_CACHE", dir, 1);
    uint64_t max = 6 * size + size / 2; /* six of the 24 images */
    set_max(max);
    pid_t child[2];
    for (int c = 0; c < 2; c++) {
        child[c] = fork();
        assert_true(child[c] >= 0);
        if (child[c] == 0)
            _exit(churn(c, 24, 40));
    }
    for (int c = 0; c < 2; c++) {
        int status;
        assert_int_equal(waitpid(child[c], &status, 0), child[c]);
        assert_true(WIFEXITED(status));
        assert_int_equal(WEXITSTATUS(status), 0); /* every image right, every time */
    }
    uint64_t total;
    int temps, n = scan(dir, &total, &temps);
    print_message("two processes: %d entries, %llu of %llu bytes after 1920 reads\n", n,
                  (unsigned long long)total, (unsigned long long)max);
    assert_true(total <= max);
    assert_true(n >= 1 && n <= 6);
    assert_int_equal(temps, 0); /* no write left behind */
    /* What is left is whole: each image still comes back right. */
    for (int i = 0; i < 24; i++)
        assert_true(get(40 + i) >= 0);
    unsetenv("SCENE_TEXTURE_CACHE_MAX");
}

static int setup(void **state)
{
    (void)state;
    code_id_size = scn_build_id_of((const void *)fill, code_id);
    const char *tmp = getenv("TMPDIR");
    snprintf(tmpdir, sizeof tmpdir, "%s/scn_test_texcache_bound_XXXXXX", tmp && *tmp ? tmp : "/tmp");
    return code_id_size > 0 && mkdtemp(tmpdir) ? 0 : -1;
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
        cmocka_unit_test(test_the_limit_is_read_as_a_size),
        cmocka_unit_test(test_least_recently_used_go_first),
        cmocka_unit_test(test_an_image_over_a_quarter_is_not_kept),
        cmocka_unit_test(test_abandoned_temporaries_are_removed),
        cmocka_unit_test(test_two_processes_evicting_at_once),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
