/* test_texcache_trust.c -- what the texture cache (core/image/texcache.h)
 * trusts (core/image/texcache_folder.h): entries written 0600 and folders made
 * 0700 whatever the umask; an entry another user planted, with other
 * pixels and hashes that check out, is not read (nor one others may
 * write, nor a link); a folder that is not the user's, or that others may
 * write (a shared 1777 one), is not used at all; and no folder is made in
 * another user's HOME or under another user's folder.
 *
 * "Another user" is uid 65534 (nobody): files are given to it with chown,
 * and one test runs a forked child as that user (setresuid), which
 * reaches its folders through /proc/self/fd (its parents' scratch folder
 * is the test runner's, 0700). Either needs root; without it those tests
 * are skipped, saying so.
 */
#define _GNU_SOURCE /* setresuid, setresgid */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <grp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "build_id.h"
#include "hash64.h"
#include "image.h"
#include "mipmap.h"
#include "scratch.h"
#include "texcache.h"
#include "texcache_folder.h"

#define OTHER 65534 /* nobody */

static char tmpdir[256];
static char file_a[300];
static struct scn_image image_a;

static void make_image(struct scn_image *img, int w, int h, unsigned seed)
{
    struct scn_error err;
    assert_int_equal(scn_image_alloc(img, w, h, false, &err), 0);
    for (size_t i = 0; i < (size_t)w * h * 4; i++)
        img->pixels8[i] = (uint8_t)((i * 2654435761u + seed) >> 13);
}

/* file_a read through the cache: the outcome, its pixels compared with
 * image_a's (*same). */
static enum scn_texcache_outcome read_a(bool *same)
{
    struct scn_image img = {0};
    struct scn_mips mips;
    struct scn_error err = {{0}};
    enum scn_texcache_outcome got;
    assert_int_equal(scn_texcache_read(file_a, 0, &img, &mips, &got, &err), 0);
    *same = img.width == image_a.width && img.height == image_a.height &&
            memcmp(img.pixels8, image_a.pixels8, (size_t)img.width * img.height * 4) == 0;
    scn_mips_free(&mips);
    scn_image_free(&img);
    return got;
}

static void expect_a(enum scn_texcache_outcome want)
{
    bool same;
    assert_int_equal(read_a(&same), want);
    assert_true(same);
}

/* chown, or skip the test when this process may not give files away. */
static void give_away(const char *path)
{
    if (chown(path, OTHER, OTHER) != 0) {
        print_message("skipped: chown to uid %d needs root (%s)\n", OTHER, strerror(errno));
        skip();
    }
}

static void use_folder(const char *dir)
{
    setenv("SCENE_TEXTURE_CACHE", dir, 1);
}

static void sub(char *out, size_t size, const char *name)
{
    snprintf(out, size, "%s/%s", tmpdir, name);
}

/* The one entry of file_a's content in dir. */
static void entry_path(const char *dir, char *out, size_t size)
{
    uint64_t bytes = 0;
    struct scn_hash64 h;
    scn_hash64_begin(&h);
    FILE *f = fopen(file_a, "rb");
    assert_non_null(f);
    unsigned char buf[4096];
    for (size_t n; (n = fread(buf, 1, sizeof buf, f)) > 0; bytes += n)
        scn_hash64_add(&h, buf, n);
    fclose(f);
    snprintf(out, size, "%s/%016llx-%llu.tex", dir, (unsigned long long)scn_hash64_end(&h),
             (unsigned long long)bytes);
}

/* What a forger does: other pixels in the entry, and the pixel hash in
 * its header (the 8 bytes at 56) made to match them, so that every check
 * of content passes. */
static void forge(const char *entry)
{
    FILE *f = fopen(entry, "r+b");
    assert_non_null(f);
    assert_int_equal(fseek(f, 0, SEEK_END), 0);
    long size = ftell(f);
    assert_true(size > 64);
    unsigned char *bytes = malloc((size_t)size);
    assert_non_null(bytes);
    rewind(f);
    assert_int_equal(fread(bytes, 1, (size_t)size, f), (size_t)size);
    for (long i = 64; i < size; i++) /* a file's entry: no key bytes */
        bytes[i] ^= 0x5a;
    struct scn_hash64 h;
    scn_hash64_begin(&h);
    scn_hash64_add(&h, bytes + 64, (size_t)size - 64);
    uint64_t hash = scn_hash64_end(&h);
    memcpy(bytes + 56, &hash, sizeof hash);
    rewind(f);
    assert_int_equal(fwrite(bytes, 1, (size_t)size, f), (size_t)size);
    assert_int_equal(fclose(f), 0);
    free(bytes);
}

static mode_t mode_of(const char *path)
{
    struct stat st;
    assert_int_equal(lstat(path, &st), 0);
    return st.st_mode & 07777;
}

static void test_written_private_whatever_the_umask(void **state)
{
    (void)state;
    char dir[400], mid[300], entry[600];
    sub(mid, sizeof mid, "private");
    snprintf(dir, sizeof dir, "%s/made/here", mid);
    use_folder(dir);
    mode_t old = umask(0);
    expect_a(SCN_TEXCACHE_STORED);
    umask(old);
    entry_path(dir, entry, sizeof entry);
    assert_int_equal(mode_of(entry), 0600);
    assert_int_equal(mode_of(dir), 0700);
    snprintf(mid, sizeof mid, "%s/private/made", tmpdir);
    assert_int_equal(mode_of(mid), 0700);
    /* A umask that would shut the user out: still exactly 0700 and 0600. */
    sub(dir, sizeof dir, "private2/x");
    use_folder(dir);
    old = umask(0777);
    expect_a(SCN_TEXCACHE_STORED);
    umask(old);
    entry_path(dir, entry, sizeof entry);
    assert_int_equal(mode_of(entry), 0600);
    assert_int_equal(mode_of(dir), 0700);
    expect_a(SCN_TEXCACHE_HIT);
}

static void test_a_planted_entry_is_not_read(void **state)
{
    (void)state;
    char dir[300], entry[600], copy[600];
    bool same;
    sub(dir, sizeof dir, "planted");
    use_folder(dir);
    expect_a(SCN_TEXCACHE_STORED);
    entry_path(dir, entry, sizeof entry);
    /* The forgery passes every content check: as the user's own file it is
     * read, other pixels and all. This is what ownership must stop. */
    forge(entry);
    assert_int_equal(read_a(&same), SCN_TEXCACHE_HIT);
    assert_false(same);
    forge(entry); /* undone */
    expect_a(SCN_TEXCACHE_HIT);

    /* Another user's entry: not read; the user's own replaces it. */
    forge(entry);
    give_away(entry);
    expect_a(SCN_TEXCACHE_DISTRUSTED);
    struct stat st;
    assert_int_equal(stat(entry, &st), 0);
    assert_int_equal(st.st_uid, geteuid());
    assert_int_equal(st.st_mode & 07777, 0600);
    expect_a(SCN_TEXCACHE_HIT);

    /* The user's own, but writable by the group or by others. */
    const mode_t open_modes[] = {0666, 0620, 0602};
    for (size_t i = 0; i < sizeof open_modes / sizeof open_modes[0]; i++) {
        forge(entry);
        assert_int_equal(chmod(entry, open_modes[i]), 0);
        expect_a(SCN_TEXCACHE_DISTRUSTED);
        assert_int_equal(mode_of(entry), 0600);
    }
    /* A link where the entry belongs, to a forgery the user owns. */
    snprintf(copy, sizeof copy, "%s/forged", tmpdir);
    assert_int_equal(rename(entry, copy), 0);
    forge(copy);
    assert_int_equal(symlink(copy, entry), 0);
    expect_a(SCN_TEXCACHE_DISTRUSTED);
    assert_int_equal(lstat(entry, &st), 0);
    assert_true(S_ISREG(st.st_mode));
    expect_a(SCN_TEXCACHE_HIT);
}

static void test_a_folder_not_the_users_is_not_used(void **state)
{
    (void)state;
    char dir[300], entry[600];
    struct scn_texcache_place p;
    /* A shared folder, 1777: the user's or not, anyone may plant in it. */
    sub(dir, sizeof dir, "shared");
    use_folder(dir);
    expect_a(SCN_TEXCACHE_STORED);
    entry_path(dir, entry, sizeof entry);
    forge(entry);
    assert_int_equal(chmod(dir, 01777), 0);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_REFUSED);
    assert_non_null(strstr(p.note, "is writable by its group or others"));
    assert_non_null(strstr(p.note, dir));
    assert_null(strchr(p.note, '\n'));
    expect_a(SCN_TEXCACHE_OFF); /* decoded: the forgery never read */
    char text[64];
    assert_false(scn_texcache_dir(text, sizeof text));
    assert_int_equal(chmod(dir, 0770), 0);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_REFUSED);
    /* Readable by others is fine: only writing is a threat. */
    assert_int_equal(chmod(dir, 0755), 0);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_ON);
    forge(entry); /* undone */
    expect_a(SCN_TEXCACHE_HIT);
    /* A file where the folder should be. */
    use_folder(file_a);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_REFUSED);
    assert_non_null(strstr(p.note, "is not a folder"));
    /* Another user's folder, however closed. */
    sub(dir, sizeof dir, "theirs");
    assert_int_equal(mkdir(dir, 0700), 0);
    use_folder(dir);
    give_away(dir);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_REFUSED);
    assert_non_null(strstr(p.note, "is owned by uid 65534"));
    expect_a(SCN_TEXCACHE_OFF);
}

static void test_no_folder_made_in_another_users_home(void **state)
{
    (void)state;
    char home[300], below[400];
    struct scn_texcache_place p;
    struct stat st;
    unsetenv("SCENE_TEXTURE_CACHE");
    unsetenv("XDG_CACHE_HOME");
    /* The user's own HOME: the default folder is made there, 0700. */
    sub(home, sizeof home, "my_home");
    assert_int_equal(mkdir(home, 0755), 0);
    setenv("HOME", home, 1);
    expect_a(SCN_TEXCACHE_STORED);
    snprintf(below, sizeof below, "%s/.cache", home);
    assert_int_equal(mode_of(below), 0700);
    snprintf(below, sizeof below, "%s/.cache/scene/textures", home);
    assert_int_equal(mode_of(below), 0700);
    /* HOME missing: nothing made (no /nonexistent/.cache as root). */
    sub(home, sizeof home, "no_such_home");
    setenv("HOME", home, 1);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_REFUSED);
    expect_a(SCN_TEXCACHE_OFF);
    assert_int_not_equal(stat(home, &st), 0);
    /* Another user's HOME (root rendering with it): nothing made there,
     * not even with a cache folder of ours already in it. */
    sub(home, sizeof home, "their_home");
    assert_int_equal(mkdir(home, 0755), 0);
    setenv("HOME", home, 1);
    give_away(home);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_REFUSED);
    assert_non_null(strstr(p.note, "HOME ("));
    assert_non_null(strstr(p.note, "is owned by uid 65534"));
    expect_a(SCN_TEXCACHE_OFF);
    snprintf(below, sizeof below, "%s/.cache", home);
    assert_int_not_equal(stat(below, &st), 0);
    assert_int_equal(mkdir(below, 0700), 0);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_REFUSED);
    /* XDG_CACHE_HOME in another user's folder: refused by its nearest
     * existing folder. */
    snprintf(below, sizeof below, "%s/xdg", home);
    setenv("XDG_CACHE_HOME", below, 1);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_REFUSED);
    assert_non_null(strstr(p.note, "which is owned by uid 65534"));
    expect_a(SCN_TEXCACHE_OFF);
    assert_int_not_equal(stat(below, &st), 0);
    /* Nor under a folder others may write to, unless it is sticky (as
     * /tmp is: nobody else may move what we make there). */
    sub(below, sizeof below, "open");
    assert_int_equal(mkdir(below, 0700), 0);
    assert_int_equal(chmod(below, 0777), 0);
    strcat(below, "/xdg");
    setenv("XDG_CACHE_HOME", below, 1);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_REFUSED);
    assert_non_null(strstr(p.note, "which others may write to"));
    sub(below, sizeof below, "open");
    assert_int_equal(chmod(below, 01777), 0);
    strcat(below, "/xdg");
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_ON);
    expect_a(SCN_TEXCACHE_STORED);
    unsetenv("XDG_CACHE_HOME");
    unsetenv("HOME");
}

static int copy_image(const void *context, struct scn_image *img, struct scn_error *err)
{
    const struct scn_image *src = context;
    if (scn_image_alloc(img, src->width, src->height, false, err) < 0)
        return -1;
    memcpy(img->pixels8, src->pixels8, (size_t)src->width * src->height * 4);
    return 0;
}

/* The child's checks, as uid OTHER, with folders by descriptor (see
 * above); its exit status: 0 passed, 99 could not become OTHER, else the
 * number of the check that failed. */
static int as_other_user(int root_dir, int own_dir)
{
    char root_path[64], own_path[64];
    snprintf(root_path, sizeof root_path, "/proc/self/fd/%d", root_dir);
    snprintf(own_path, sizeof own_path, "/proc/self/fd/%d", own_dir);
    if (setgroups(0, NULL) != 0 || setresgid(OTHER, OTHER, OTHER) != 0 ||
        setresuid(OTHER, OTHER, OTHER) != 0)
        return 99;
    /* Changing user made the process undumpable, which shuts its own
     * /proc/self/fd to it on some kernels. */
    prctl(PR_SET_DUMPABLE, 1);
    struct scn_texcache_place p;
    /* Root's folder, and root's HOME: not this user's. */
    setenv("SCENE_TEXTURE_CACHE", root_path, 1);
    if (scn_texcache_place(&p) != SCN_TEXCACHE_USE_REFUSED || !strstr(p.note, "owned by uid 0"))
        return 1;
    unsetenv("SCENE_TEXTURE_CACHE");
    unsetenv("XDG_CACHE_HOME");
    setenv("HOME", root_path, 1);
    if (scn_texcache_place(&p) != SCN_TEXCACHE_USE_REFUSED || !strstr(p.note, "HOME ("))
        return 2;
    setenv("HOME", own_path, 1);
    if (scn_texcache_place(&p) != SCN_TEXCACHE_USE_ON)
        return 3;
    /* Its own folder: used; stored once, then hit. */
    setenv("SCENE_TEXTURE_CACHE", own_path, 1);
    unsigned char id[SCN_BUILD_ID_MAX];
    struct scn_texcache_gen_key key = {"trust_test", 16, 8, NULL, 0, id,
                                       scn_build_id_of((const void *)make_image, id)};
    struct scn_image src, img = {0};
    struct scn_mips mips;
    struct scn_error err;
    enum scn_texcache_outcome got;
    if (scn_image_alloc(&src, 16, 8, false, &err) < 0)
        return 4;
    memset(src.pixels8, 7, 16 * 8 * 4);
    for (int round = 0; round < 2; round++) {
        if (scn_texcache_generated(&key, copy_image, &src, &img, &mips, &got, &err) < 0 ||
            got != (round == 0 ? SCN_TEXCACHE_STORED : SCN_TEXCACHE_HIT) ||
            memcmp(img.pixels8, src.pixels8, 16 * 8 * 4) != 0)
            return 5 + round;
        scn_mips_free(&mips);
        scn_image_free(&img);
    }
    scn_image_free(&src);
    return 0;
}

static void test_another_user_process(void **state)
{
    (void)state;
    if (geteuid() != 0) {
        print_message("skipped: running as another user needs root\n");
        skip();
    }
    char root_dir[300], own_dir[300];
    sub(root_dir, sizeof root_dir, "root_owned");
    sub(own_dir, sizeof own_dir, "nobody_owned");
    assert_int_equal(mkdir(root_dir, 0755), 0);
    assert_int_equal(mkdir(own_dir, 0700), 0);
    give_away(own_dir);
    int root_fd = open(root_dir, O_RDONLY | O_DIRECTORY);
    int own_fd = open(own_dir, O_RDONLY | O_DIRECTORY);
    assert_true(root_fd >= 0 && own_fd >= 0);
    pid_t child = fork();
    assert_true(child >= 0);
    if (child == 0)
        _exit(as_other_user(root_fd, own_fd));
    int status;
    assert_int_equal(waitpid(child, &status, 0), child);
    close(root_fd);
    close(own_fd);
    assert_true(WIFEXITED(status));
    if (WEXITSTATUS(status) == 99) {
        print_message("skipped: cannot become uid %d\n", OTHER);
        skip();
    }
    assert_int_equal(WEXITSTATUS(status), 0);
    /* Its entry is its own and private; to us, its folder is not ours. */
    DIR *d = opendir(own_dir);
    assert_non_null(d);
    int entries = 0;
    for (struct dirent *e; (e = readdir(d));) {
        char path[600];
        struct stat st;
        snprintf(path, sizeof path, "%s/%s", own_dir, e->d_name);
        if (e->d_name[0] == '.' || lstat(path, &st) != 0)
            continue;
        entries++;
        assert_int_equal(st.st_uid, OTHER);
        assert_int_equal(st.st_mode & 07777, 0600);
    }
    closedir(d);
    assert_int_equal(entries, 1);
    struct scn_texcache_place p;
    use_folder(own_dir);
    assert_int_equal(scn_texcache_place(&p), SCN_TEXCACHE_USE_REFUSED);
}

static int setup(void **state)
{
    (void)state;
    setenv("SCENE_MODULE_DIR", "build/lib/scene/modules", 0);
    const char *tmp = getenv("TMPDIR");
    snprintf(tmpdir, sizeof tmpdir, "%s/scn_test_texcache_trust_XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(tmpdir))
        return -1;
    snprintf(file_a, sizeof file_a, "%s/a.png", tmpdir);
    struct scn_error err;
    make_image(&image_a, 16, 8, 1);
    return scn_image_write(file_a, &image_a, &err);
}

static int teardown(void **state)
{
    (void)state;
    scn_image_free(&image_a);
    scratch_remove_tree(tmpdir);
    return 0;
}

int main(void)
{
    unsetenv("SCENE_TEXTURE_CACHE_MAX");
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_written_private_whatever_the_umask),
        cmocka_unit_test(test_a_planted_entry_is_not_read),
        cmocka_unit_test(test_a_folder_not_the_users_is_not_used),
        cmocka_unit_test(test_no_folder_made_in_another_users_home),
        cmocka_unit_test(test_another_user_process),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
