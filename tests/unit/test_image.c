/* test_image.c -- image memory, file I/O through the OpenImageIO module,
 * atomic writes, and the snapshot comparison policy.
 *
 * Needs image_oiio.so: from SCENE_MODULE_DIR, else build/lib/scene/modules
 * (tests run from the repository root). Input files with 1, 2 or 3
 * channels are made by a tiny PNG writer here (stored deflate blocks), so
 * reading is checked against bytes OpenImageIO did not write itself.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "error.h"
#include "image.h"
#include "scratch.h"

static char tmpdir[256];

static void pathf(char *buf, size_t size, const char *name)
{
    snprintf(buf, size, "%s/%s", tmpdir, name);
}


/* Entries in tmpdir, and how many of them look like leftover temporaries. */
static int count_entries(int *temporaries)
{
    DIR *d = opendir(tmpdir);
    assert_non_null(d);
    int n = 0, t = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        n++;
        if (strstr(e->d_name, ".tmp-"))
            t++;
    }
    closedir(d);
    if (temporaries)
        *temporaries = t;
    return n;
}

static void write_bytes(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(data, 1, n, f), n);
    assert_int_equal(fclose(f), 0);
}

static size_t read_bytes(const char *path, uint8_t *buf, size_t cap)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    size_t n = fread(buf, 1, cap, f);
    fclose(f);
    return n;
}

/* --- a minimal PNG writer (no compression) ---------------------------- */

static void put_be32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

static uint32_t crc32_update(uint32_t crc, const uint8_t *p, size_t n)
{
    crc = ~crc;
    for (size_t i = 0; i < n; i++) {
        crc ^= p[i];
        for (int k = 0; k < 8; k++)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

static void png_chunk(FILE *f, const char *type, const uint8_t *data, size_t n)
{
    uint8_t b[4];
    put_be32(b, (uint32_t)n);
    fwrite(b, 1, 4, f);
    fwrite(type, 1, 4, f);
    if (n)
        fwrite(data, 1, n, f);
    uint32_t crc = crc32_update(0, (const uint8_t *)type, 4);
    crc = crc32_update(crc, data, n);
    put_be32(b, crc);
    fwrite(b, 1, 4, f);
}

/* rows: height rows of row_bytes each, top first, no filter bytes. */
static void write_png(const char *path, int w, int h, int color_type, int depth,
                      const uint8_t *rows, size_t row_bytes)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    static const uint8_t sig[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
    fwrite(sig, 1, 8, f);
    uint8_t ihdr[13] = { 0 };
    put_be32(ihdr, (uint32_t)w);
    put_be32(ihdr + 4, (uint32_t)h);
    ihdr[8] = (uint8_t)depth;
    ihdr[9] = (uint8_t)color_type;
    png_chunk(f, "IHDR", ihdr, sizeof ihdr);

    size_t raw_n = (size_t)h * (row_bytes + 1);
    uint8_t *raw = malloc(raw_n);
    assert_non_null(raw);
    for (int y = 0; y < h; y++) {
        raw[(size_t)y * (row_bytes + 1)] = 0; /* filter: none */
        memcpy(raw + (size_t)y * (row_bytes + 1) + 1, rows + (size_t)y * row_bytes, row_bytes);
    }
    size_t blocks = raw_n / 65535 + 1;
    uint8_t *z = malloc(2 + raw_n + 5 * blocks + 4);
    assert_non_null(z);
    size_t zn = 0;
    z[zn++] = 0x78;
    z[zn++] = 0x01;
    uint32_t a = 1, b = 0;
    for (size_t off = 0; off < raw_n || off == 0;) {
        size_t len = raw_n - off > 65535 ? 65535 : raw_n - off;
        z[zn++] = off + len == raw_n ? 1 : 0;
        z[zn++] = (uint8_t)len;
        z[zn++] = (uint8_t)(len >> 8);
        z[zn++] = (uint8_t)~len;
        z[zn++] = (uint8_t)(~len >> 8);
        memcpy(z + zn, raw + off, len);
        zn += len;
        off += len;
        if (len == 0)
            break;
    }
    for (size_t i = 0; i < raw_n; i++) {
        a = (a + raw[i]) % 65521;
        b = (b + a) % 65521;
    }
    put_be32(z + zn, (b << 16) | a);
    zn += 4;
    png_chunk(f, "IDAT", z, zn);
    png_chunk(f, "IEND", NULL, 0);
    assert_int_equal(fclose(f), 0);
    free(raw);
    free(z);
}

/* --- helpers ---------------------------------------------------------- */

static void make_pattern8(struct scn_image *img, int w, int h)
{
    struct scn_error err;
    assert_int_equal(scn_image_alloc(img, w, h, false, &err), 0);
    for (size_t i = 0; i < (size_t)4 * w * h; i++)
        img->pixels8[i] = (uint8_t)((i * 37 + 11) % 251);
}

static uint8_t *px8(struct scn_image *img, int x, int y)
{
    return img->pixels8 + 4 * ((size_t)y * img->width + x);
}

static void copy8(struct scn_image *dst, const struct scn_image *src)
{
    struct scn_error err;
    assert_int_equal(scn_image_alloc(dst, src->width, src->height, false, &err), 0);
    memcpy(dst->pixels8, src->pixels8, (size_t)4 * src->width * src->height);
}

/* --- memory ------------------------------------------------------------ */

static void test_alloc_bounds(void **state)
{
    struct scn_error err = { { 0 } };
    struct scn_image img = { 0 };
    /* nothing so far may have needed OpenImageIO */
    assert_false(scn_image_module_loaded());

    assert_int_equal(scn_image_alloc(&img, 0, 5, false, &err), -1);
    assert_non_null(strstr(err.message, "0x5"));
    assert_null(img.pixels8);
    assert_int_equal(scn_image_alloc(&img, 16385, 1, true, &err), -1);
    assert_int_equal(scn_image_alloc(&img, 1, -3, true, &err), -1);
    assert_int_equal(scn_image_alloc(NULL, 1, 1, true, &err), -1);

    assert_int_equal(scn_image_alloc(&img, 3, 2, true, &err), 0);
    assert_true(img.is_float);
    assert_non_null(img.pixelsf);
    assert_null(img.pixels8);
    for (int i = 0; i < 24; i++)
        assert_true(img.pixelsf[i] == 0.0f);
    scn_image_free(&img);
    assert_null(img.pixelsf);
    assert_int_equal(img.width, 0);
    scn_image_free(&img); /* twice is harmless */
    scn_image_free(NULL);

    assert_int_equal(scn_image_alloc(&img, 16384, 1, false, &err), 0);
    assert_non_null(img.pixels8);
    assert_false(img.is_float);
    scn_image_free(&img);
    assert_false(scn_image_module_loaded());
}

static void test_module_missing(void **state)
{
    struct scn_error err = { { 0 } };
    struct scn_image img;
    char p[512];
    make_pattern8(&img, 4, 4);
    pathf(p, sizeof p, "never.tif");
    int before = count_entries(NULL);

    scn_image_set_module_dir("/nonexistent-scene-modules");
    assert_int_equal(scn_image_write(p, &img, &err), -1);
    assert_non_null(strstr(err.message, "/nonexistent-scene-modules/image_oiio.so"));
    assert_non_null(strstr(err.message, "never.tif"));
    assert_false(scn_image_module_loaded());
    assert_int_equal(count_entries(NULL), before);
    /* PNG is written through libpng alone (core/image/png_encode.h), EXR through
     * OpenEXRCore (core/image/exr_encode.h), and their sizes read from their
     * headers: none of it needs the module. */
    static const char *const without[] = { "without_module.png", "without_module.exr" };
    for (int i = 0; i < 2; i++) {
        int w = 0, h = 0;
        pathf(p, sizeof p, without[i]);
        assert_int_equal(scn_image_write(p, &img, &err), 0);
        assert_int_equal(scn_image_probe(p, &w, &h, &err), 0);
        assert_int_equal(w, 4);
        assert_int_equal(h, 4);
        assert_false(scn_image_module_loaded());
        assert_int_equal(unlink(p), 0);
    }
    scn_image_set_module_dir(NULL); /* back to SCENE_MODULE_DIR */
    scn_image_free(&img);
}

/* --- files ------------------------------------------------------------- */

static void test_png_roundtrip_8bit(void **state)
{
    struct scn_error err = { { 0 } };
    struct scn_image img, back = { 0 }, backf = { 0 };
    char p[512];
    make_pattern8(&img, 37, 23);
    pathf(p, sizeof p, "rt.png");
    assert_int_equal(scn_image_write(p, &img, &err), 0);

    uint8_t head[8];
    assert_int_equal(read_bytes(p, head, 8), 8);
    assert_memory_equal(head, "\x89PNG\r\n\x1a\n", 8);

    /* Written and read back by libpng (png_encode.h, png_decode.h), with
     * no OpenImageIO loaded: the same bytes. */
    assert_int_equal(scn_image_read(p, false, 0, &back, &err), 0);
    assert_false(scn_image_module_loaded());
    assert_int_equal(back.width, 37);
    assert_int_equal(back.height, 23);
    assert_false(back.is_float);
    assert_memory_equal(back.pixels8, img.pixels8, 4 * 37 * 23);

    assert_int_equal(scn_image_read(p, true, 0, &backf, &err), 0);
    assert_true(backf.is_float);
    for (int i = 0; i < 4 * 37 * 23; i++)
        assert_true(fabsf(backf.pixelsf[i] - img.pixels8[i] / 255.0f) < 1e-6f);

    /* the same image written twice gives the same bytes (stable goldens) */
    char q[512];
    pathf(q, sizeof q, "rt2.png");
    assert_int_equal(scn_image_write(q, &img, &err), 0);
    static uint8_t b1[65536], b2[65536];
    size_t n1 = read_bytes(p, b1, sizeof b1), n2 = read_bytes(q, b2, sizeof b2);
    assert_true(n1 > 8 && n1 < sizeof b1);
    assert_int_equal(n1, n2);
    assert_memory_equal(b1, b2, n1);

    scn_image_free(&img);
    scn_image_free(&back);
    scn_image_free(&backf);
}

static void test_png_from_float_clamps_and_rounds(void **state)
{
    struct scn_error err = { { 0 } };
    struct scn_image img, back = { 0 };
    char p[512];
    assert_int_equal(scn_image_alloc(&img, 3, 1, true, &err), 0);
    const float in[12] = { -0.5f, 0.0f, 0.2f, 0.5f, 0.498f, 1.0f, 1.7f, NAN,
                           INFINITY, -INFINITY, 0.25f, 0.75f };
    const uint8_t want[12] = { 0, 0, 51, 128, 127, 255, 255, 0, 255, 0, 64, 191 };
    memcpy(img.pixelsf, in, sizeof in);
    pathf(p, sizeof p, "clamp.png");
    assert_int_equal(scn_image_write(p, &img, &err), 0);
    assert_int_equal(scn_image_read(p, false, 0, &back, &err), 0);
    assert_memory_equal(back.pixels8, want, 12);
    scn_image_free(&img);
    scn_image_free(&back);
}

static void test_exr_roundtrip_half(void **state)
{
    struct scn_error err = { { 0 } };
    struct scn_image img, back = { 0 };
    char p[512];
    assert_int_equal(scn_image_alloc(&img, 16, 9, true, &err), 0);
    for (int i = 0; i < 4 * 16 * 9; i++)
        img.pixelsf[i] = (float)((i % 17) * 0.173 - 0.9) * (i % 3 == 0 ? 7.0f : 1.0f);
    img.pixelsf[0] = 0.1f; /* not representable in half */
    pathf(p, sizeof p, "rt.exr");
    assert_int_equal(scn_image_write(p, &img, &err), 0);
    uint8_t head[4];
    assert_int_equal(read_bytes(p, head, 4), 4);
    assert_memory_equal(head, "\x76\x2f\x31\x01", 4);

    assert_int_equal(scn_image_read(p, true, 0, &back, &err), 0);
    assert_int_equal(back.width, 16);
    assert_int_equal(back.height, 9);
    for (int i = 0; i < 4 * 16 * 9; i++) {
        float v = img.pixelsf[i];
        assert_true(fabsf(back.pixelsf[i] - v) <= fabsf(v) / 2048.0f + 1e-7f);
    }
    /* stored as half, as documented, not as float */
    assert_true(back.pixelsf[0] != 0.1f);
    scn_image_free(&back);
    scn_image_free(&img);

    /* 8-bit into EXR is scaled to 0..1 */
    make_pattern8(&img, 5, 5);
    img.pixels8[0] = 51;
    assert_int_equal(scn_image_write(p, &img, &err), 0);
    assert_int_equal(scn_image_read(p, true, 0, &back, &err), 0);
    assert_true(fabsf(back.pixelsf[0] - 0.2f) < 0.2f / 2048.0f);
    scn_image_free(&back);
    scn_image_free(&img);
}

static void test_read_channel_layouts(void **state)
{
    struct scn_error err = { { 0 } };
    struct scn_image img = { 0 };
    char p[512];

    /* grey 3x2: replicated, alpha opaque; rows top first */
    const uint8_t grey[6] = { 10, 20, 30, 200, 210, 220 };
    pathf(p, sizeof p, "grey.png");
    write_png(p, 3, 2, 0, 8, grey, 3);
    assert_int_equal(scn_image_read(p, false, 0, &img, &err), 0);
    assert_int_equal(img.width, 3);
    assert_int_equal(img.height, 2);
    for (int i = 0; i < 6; i++) {
        const uint8_t *q = img.pixels8 + 4 * i;
        assert_int_equal(q[0], grey[i]);
        assert_int_equal(q[1], grey[i]);
        assert_int_equal(q[2], grey[i]);
        assert_int_equal(q[3], 255);
    }
    scn_image_free(&img);
    assert_int_equal(scn_image_read(p, true, 0, &img, &err), 0);
    assert_true(fabsf(img.pixelsf[4 * 4 + 2] - 210 / 255.0f) < 1e-6f);
    assert_true(img.pixelsf[4 * 4 + 3] == 1.0f);
    scn_image_free(&img);

    /* grey + alpha */
    const uint8_t ga[4] = { 100, 7, 250, 128 };
    pathf(p, sizeof p, "greyalpha.png");
    write_png(p, 2, 1, 4, 8, ga, 4);
    assert_int_equal(scn_image_read(p, false, 0, &img, &err), 0);
    const uint8_t want_ga[8] = { 100, 100, 100, 7, 250, 250, 250, 128 };
    assert_memory_equal(img.pixels8, want_ga, 8);
    scn_image_free(&img);

    /* RGB: alpha opaque (as float) */
    const uint8_t rgb[6] = { 255, 0, 51, 1, 2, 3 };
    pathf(p, sizeof p, "rgb.png");
    write_png(p, 1, 2, 2, 8, rgb, 3);
    assert_int_equal(scn_image_read(p, true, 0, &img, &err), 0);
    assert_true(img.pixelsf[0] == 1.0f);
    assert_true(img.pixelsf[1] == 0.0f);
    assert_true(fabsf(img.pixelsf[2] - 0.2f) < 1e-6f);
    assert_true(img.pixelsf[3] == 1.0f);
    assert_true(fabsf(img.pixelsf[6] - 3 / 255.0f) < 1e-6f);
    assert_true(img.pixelsf[7] == 1.0f);
    scn_image_free(&img);

    /* 16-bit grey */
    const uint8_t g16[4] = { 0xff, 0xff, 0x80, 0x80 };
    pathf(p, sizeof p, "grey16.png");
    write_png(p, 2, 1, 0, 16, g16, 4);
    assert_int_equal(scn_image_read(p, true, 0, &img, &err), 0);
    assert_true(img.pixelsf[0] == 1.0f);
    assert_true(fabsf(img.pixelsf[4] - 0x8080 / 65535.0f) < 1e-6f);
    assert_true(img.pixelsf[6] == img.pixelsf[4]);
    assert_true(img.pixelsf[7] == 1.0f);
    scn_image_free(&img);
    assert_int_equal(scn_image_read(p, false, 0, &img, &err), 0);
    assert_int_equal(img.pixels8[0], 255);
    assert_int_equal(img.pixels8[4], 128);
    scn_image_free(&img);
}

static void test_read_size_limits(void **state)
{
    struct scn_error err = { { 0 } };
    struct scn_image img = { .width = 777 };
    char p[512];
    pathf(p, sizeof p, "wide.png");
    uint8_t *rows = calloc(40000, 10);
    assert_non_null(rows);
    write_png(p, 40000, 10, 0, 8, rows, 40000);
    free(rows);
    assert_int_equal(scn_image_read(p, false, 0, &img, &err), -1);
    assert_non_null(strstr(err.message, "wide.png: 40000x10 exceeds the 16384 limit"));
    assert_int_equal(img.width, 777); /* untouched on failure */
    assert_int_equal(scn_image_read(p, false, 100000, &img, &err), -1);
    assert_non_null(strstr(err.message, "exceeds the 16384 limit"));

    uint8_t small[32] = { 0 };
    pathf(p, sizeof p, "small.png");
    write_png(p, 8, 4, 0, 8, small, 8);
    assert_int_equal(scn_image_read(p, false, 4, &img, &err), -1);
    assert_non_null(strstr(err.message, "8x4 exceeds the 4 limit"));
    assert_int_equal(scn_image_read(p, false, 8, &img, &err), 0);
    assert_int_equal(img.width, 8);
    scn_image_free(&img);
}

static void test_read_bad_files(void **state)
{
    struct scn_error err = { { 0 } };
    struct scn_image img = { .width = 4242 };
    char p[512];

    pathf(p, sizeof p, "absent.png");
    assert_int_equal(scn_image_read(p, false, 0, &img, &err), -1);
    assert_non_null(strstr(err.message, "absent.png: cannot open"));
    assert_non_null(strstr(err.message, "No such file"));

    pathf(p, sizeof p, "adir.png");
    assert_int_equal(mkdir(p, 0755), 0);
    assert_int_equal(scn_image_read(p, false, 0, &img, &err), -1);
    assert_non_null(strstr(err.message, "adir.png: is a folder"));
    rmdir(p);

    /* text named .png */
    pathf(p, sizeof p, "text.png");
    char text[2000];
    for (size_t i = 0; i < sizeof text; i++)
        text[i] = "not an image at all\n"[i % 20];
    write_bytes(p, text, sizeof text);
    assert_int_equal(scn_image_read(p, false, 0, &img, &err), -1);
    assert_non_null(strstr(err.message, "text.png: "));
    assert_null(strchr(err.message, '\n'));

    /* empty file */
    pathf(p, sizeof p, "empty.exr");
    write_bytes(p, "", 0);
    assert_int_equal(scn_image_read(p, true, 0, &img, &err), -1);
    assert_non_null(strstr(err.message, "empty.exr: empty file"));

    /* a valid PNG cut in half: header fine, pixels missing */
    struct scn_image good;
    make_pattern8(&good, 64, 64);
    pathf(p, sizeof p, "cut.png");
    assert_int_equal(scn_image_write(p, &good, &err), 0);
    struct stat st;
    assert_int_equal(stat(p, &st), 0);
    assert_int_equal(truncate(p, st.st_size / 2), 0);
    assert_int_equal(scn_image_read(p, false, 0, &img, &err), -1);
    assert_non_null(strstr(err.message, "cut.png: "));
    assert_null(strchr(err.message, '\n'));
    assert_int_equal(scn_image_read(p, true, 0, &img, &err), -1);

    /* a truncated EXR */
    pathf(p, sizeof p, "cut.exr");
    assert_int_equal(scn_image_write(p, &good, &err), 0);
    assert_int_equal(stat(p, &st), 0);
    assert_int_equal(truncate(p, st.st_size / 2), 0);
    assert_int_equal(scn_image_read(p, true, 0, &img, &err), -1);
    assert_non_null(strstr(err.message, "cut.exr: "));

    assert_int_equal(img.width, 4242); /* never touched */
    assert_int_equal(scn_image_read(NULL, false, 0, &img, &err), -1);
    scn_image_free(&good);
}

static void test_write_is_atomic(void **state)
{
    struct scn_error err = { { 0 } };
    struct scn_image img, back = { 0 };
    char p[512];
    uint8_t buf[64];
    int tmps;
    make_pattern8(&img, 8, 8);

    /* an unknown extension: error first, existing file unchanged */
    pathf(p, sizeof p, "keep.xyz");
    write_bytes(p, "keep", 4);
    int before = count_entries(NULL);
    assert_int_equal(scn_image_write(p, &img, &err), -1);
    assert_non_null(strstr(err.message, "keep.xyz"));
    assert_non_null(strstr(err.message, ".xyz"));
    assert_int_equal(read_bytes(p, buf, sizeof buf), 4);
    assert_memory_equal(buf, "keep", 4);
    assert_int_equal(count_entries(&tmps), before);
    assert_int_equal(tmps, 0);

    /* no extension at all */
    pathf(p, sizeof p, "noext");
    assert_int_equal(scn_image_write(p, &img, &err), -1);
    assert_non_null(strstr(err.message, "extension"));
    assert_int_equal(access(p, F_OK), -1);

    /* a missing folder */
    pathf(p, sizeof p, "missing/sub/x.png");
    assert_int_equal(scn_image_write(p, &img, &err), -1);
    assert_non_null(strstr(err.message, "missing/sub"));
    assert_non_null(strstr(err.message, "No such file"));
    assert_int_equal(count_entries(&tmps), before);
    assert_int_equal(tmps, 0);

    /* a target that is a folder */
    pathf(p, sizeof p, "folder.png");
    assert_int_equal(mkdir(p, 0755), 0);
    assert_int_equal(scn_image_write(p, &img, &err), -1);
    assert_non_null(strstr(err.message, "is a folder"));
    rmdir(p);

    /* a format that refuses the image once the output is opened (ICO is
     * at most 256 wide): no temporary file is left behind */
    struct scn_image big;
    make_pattern8(&big, 300, 2);
    pathf(p, sizeof p, "big.ico");
    assert_int_equal(scn_image_write(p, &big, &err), -1);
    assert_non_null(strstr(err.message, "big.ico: "));
    assert_int_equal(access(p, F_OK), -1);
    assert_int_equal(count_entries(&tmps), before);
    assert_int_equal(tmps, 0);
    scn_image_free(&big);

    /* a bad image is refused before anything is written */
    pathf(p, sizeof p, "bad.png");
    struct scn_image empty = { .width = 4, .height = 4 };
    assert_int_equal(scn_image_write(p, &empty, &err), -1);
    assert_int_equal(access(p, F_OK), -1);

    /* success replaces an existing file */
    pathf(p, sizeof p, "over.png");
    write_bytes(p, "old", 3);
    assert_int_equal(scn_image_write(p, &img, &err), 0);
    assert_int_equal(scn_image_read(p, false, 0, &back, &err), 0);
    assert_memory_equal(back.pixels8, img.pixels8, 4 * 8 * 8);
    assert_int_equal(count_entries(&tmps), before + 1);
    assert_int_equal(tmps, 0);

    scn_image_free(&back);
    scn_image_free(&img);
}

/* --- comparison -------------------------------------------------------- */

static void compare_ok(const struct scn_image *a, const struct scn_image *b,
                       struct scn_compare_result *r)
{
    struct scn_error err = { { 0 } };
    struct scn_compare_policy pol;
    scn_compare_policy_default(&pol);
    int rc = scn_image_compare(a, b, &pol, r, &err);
    if (rc != 0)
        fail_msg("compare: %s", err.message);
}

static void test_compare_policy_default(void **state)
{
    struct scn_compare_policy pol;
    scn_compare_policy_default(&pol);
    assert_true(fabs(pol.warn_threshold - 3.0 / 255) < 1e-12);
    assert_true(fabs(pol.fail_fraction - 0.001) < 1e-12);
    assert_true(fabs(pol.fail_threshold - 32.0 / 255) < 1e-12);
}

static void test_compare_identical(void **state)
{
    struct scn_image a, b;
    struct scn_compare_result r;
    make_pattern8(&a, 100, 100);
    copy8(&b, &a);
    compare_ok(&a, &b, &r);
    assert_true(r.identical);
    assert_true(r.pass);
    assert_true(r.max_error == 0.0);
    assert_true(isinf(r.psnr) && r.psnr > 0);
    assert_int_equal(r.pixels_over, 0);
    assert_true(r.mean_error == 0.0 && r.rmse == 0.0);
    scn_image_free(&a);
    scn_image_free(&b);
}

static void test_compare_small_differences(void **state)
{
    struct scn_image a, b;
    struct scn_compare_result r;
    make_pattern8(&a, 100, 100);

    /* one pixel 2/255 off: passes, not identical, located */
    copy8(&b, &a);
    px8(&b, 17, 42)[1] = (uint8_t)(px8(&a, 17, 42)[1] + 2);
    compare_ok(&a, &b, &r);
    assert_false(r.identical);
    assert_true(r.pass);
    assert_int_equal(r.max_x, 17);
    assert_int_equal(r.max_y, 42);
    assert_true(fabs(r.max_error - 2.0 / 255) < 1e-6);
    assert_int_equal(r.pixels_over, 0);
    assert_true(r.psnr > 40 && isfinite(r.psnr));
    assert_true(r.mean_error > 0 && r.rmse > r.mean_error);
    scn_image_free(&b);

    /* exactly 3 levels is not "more than 3/255", whatever the values */
    copy8(&b, &a);
    for (int i = 0; i < 60; i++) {
        uint8_t *q = px8(&b, i, i % 100);
        q[0] = (uint8_t)(q[0] < 128 ? q[0] + 3 : q[0] - 3);
    }
    compare_ok(&a, &b, &r);
    assert_int_equal(r.pixels_over, 0);
    assert_true(r.pass);
    scn_image_free(&b);

    /* 4 levels in all channels of one pixel counts one pixel */
    copy8(&b, &a);
    for (int c = 0; c < 4; c++) {
        uint8_t *q = px8(&b, 3, 99);
        q[c] = (uint8_t)(q[c] < 128 ? q[c] + 4 : q[c] - 4);
    }
    compare_ok(&a, &b, &r);
    assert_int_equal(r.pixels_over, 1);
    assert_int_equal(r.pixels_over_fail, 0);
    assert_true(fabs(r.fraction_over - 1e-4) < 1e-12);
    assert_true(r.pass);
    assert_int_equal(r.max_y, 99);
    scn_image_free(&b);
    scn_image_free(&a);
}

static void offset_pixels(struct scn_image *b, const struct scn_image *a, int count, int levels)
{
    copy8(b, a);
    for (int i = 0; i < count; i++) {
        uint8_t *q = b->pixels8 + 4 * ((size_t)i * 397 % ((size_t)a->width * a->height));
        q[2] = (uint8_t)(q[2] < 128 ? q[2] + levels : q[2] - levels);
    }
}

static void test_compare_fraction(void **state)
{
    struct scn_image a, b;
    struct scn_compare_result r;
    make_pattern8(&a, 100, 100);

    /* 0.2% of the pixels 10/255 off: too many */
    offset_pixels(&b, &a, 20, 10);
    compare_ok(&a, &b, &r);
    assert_int_equal(r.pixels_over, 20);
    assert_int_equal(r.pixels_over_fail, 0);
    assert_true(fabs(r.fraction_over - 0.002) < 1e-12);
    assert_false(r.pass);
    assert_false(r.identical);
    scn_image_free(&b);

    /* exactly 0.1%: allowed */
    offset_pixels(&b, &a, 10, 10);
    compare_ok(&a, &b, &r);
    assert_int_equal(r.pixels_over, 10);
    assert_true(r.pass);
    scn_image_free(&b);

    /* one pixel 40/255 off (in alpha): fails at once */
    copy8(&b, &a);
    uint8_t *q = px8(&b, 63, 7);
    q[3] = (uint8_t)(q[3] < 128 ? q[3] + 40 : q[3] - 40);
    compare_ok(&a, &b, &r);
    assert_false(r.pass);
    assert_int_equal(r.pixels_over, 1);
    assert_int_equal(r.pixels_over_fail, 1);
    assert_int_equal(r.max_x, 63);
    assert_int_equal(r.max_y, 7);
    assert_true(fabs(r.max_error - 40.0 / 255) < 1e-6);
    scn_image_free(&b);

    /* 32 levels is still allowed, 33 is not */
    offset_pixels(&b, &a, 1, 32);
    compare_ok(&a, &b, &r);
    assert_int_equal(r.pixels_over_fail, 0);
    assert_true(r.pass);
    scn_image_free(&b);
    offset_pixels(&b, &a, 1, 33);
    compare_ok(&a, &b, &r);
    assert_int_equal(r.pixels_over_fail, 1);
    assert_false(r.pass);
    scn_image_free(&b);
    scn_image_free(&a);
}

static void test_compare_errors_and_types(void **state)
{
    struct scn_error err = { { 0 } };
    struct scn_image a, b, f;
    struct scn_compare_result r = { .max_x = -5 };
    make_pattern8(&a, 100, 100);
    make_pattern8(&b, 100, 99);
    assert_int_equal(scn_image_compare(&a, &b, NULL, &r, &err), -1);
    assert_string_equal(err.message, "sizes differ: 100x100 vs 100x99");
    assert_int_equal(r.max_x, -5);

    struct scn_compare_policy bad;
    scn_compare_policy_default(&bad);
    bad.warn_threshold = -1;
    assert_int_equal(scn_image_compare(&a, &a, &bad, &r, &err), -1);
    assert_non_null(strstr(err.message, "warn_threshold"));
    bad.warn_threshold = NAN;
    assert_int_equal(scn_image_compare(&a, &a, &bad, &r, &err), -1);

    /* 8-bit against the same values in float: equal within rounding */
    assert_int_equal(scn_image_alloc(&f, 100, 100, true, &err), 0);
    for (int i = 0; i < 4 * 100 * 100; i++)
        f.pixelsf[i] = a.pixels8[i] / 255.0f;
    assert_int_equal(scn_image_compare(&a, &f, NULL, &r, &err), 0);
    assert_true(r.pass);
    assert_true(r.max_error < 1e-6);
    assert_int_equal(r.pixels_over, 0);

    /* a NaN against a number never passes */
    struct scn_image g;
    assert_int_equal(scn_image_alloc(&g, 100, 100, true, &err), 0);
    memcpy(g.pixelsf, f.pixelsf, sizeof(float) * 4 * 100 * 100);
    g.pixelsf[4 * (5 * 100 + 6)] = NAN;
    assert_int_equal(scn_image_compare(&f, &g, NULL, &r, &err), 0);
    assert_false(r.identical);
    assert_false(r.pass);
    assert_int_equal(r.max_x, 6);
    assert_int_equal(r.max_y, 5);

    scn_image_free(&a);
    scn_image_free(&b);
    scn_image_free(&f);
    scn_image_free(&g);
}

static void test_difference(void **state)
{
    struct scn_error err = { { 0 } };
    struct scn_image a, b, d = { 0 };
    make_pattern8(&a, 10, 6);
    copy8(&b, &a);
    uint8_t *q = px8(&b, 4, 2);
    q[0] = (uint8_t)(q[0] < 128 ? q[0] + 3 : q[0] - 3);
    q[1] = (uint8_t)(q[1] < 128 ? q[1] + 30 : q[1] - 30);
    assert_int_equal(scn_image_difference(&a, &b, 10.0, &d, &err), 0);
    assert_false(d.is_float);
    assert_int_equal(d.width, 10);
    assert_int_equal(d.height, 6);
    for (int y = 0; y < 6; y++)
        for (int x = 0; x < 10; x++) {
            const uint8_t *o = px8(&d, x, y);
            bool hit = x == 4 && y == 2;
            assert_int_equal(o[0], hit ? 30 : 0);
            assert_int_equal(o[1], hit ? 255 : 0); /* 300 clamped */
            assert_int_equal(o[2], 0);
            assert_int_equal(o[3], 255);
        }
    scn_image_free(&d);

    /* float when either input is float */
    struct scn_image f;
    assert_int_equal(scn_image_alloc(&f, 10, 6, true, &err), 0);
    for (int i = 0; i < 4 * 60; i++)
        f.pixelsf[i] = a.pixels8[i] / 255.0f;
    f.pixelsf[4 * (2 * 10 + 4) + 2] += 0.01f;
    assert_int_equal(scn_image_difference(&a, &f, 4.0, &d, &err), 0);
    assert_true(d.is_float);
    assert_true(fabsf(d.pixelsf[4 * (2 * 10 + 4) + 2] - 0.04f) < 1e-5f);
    assert_true(d.pixelsf[4 * (2 * 10 + 4) + 3] == 1.0f);
    assert_true(fabsf(d.pixelsf[0]) < 1e-6f);
    scn_image_free(&d);

    struct scn_image c;
    make_pattern8(&c, 10, 5);
    assert_int_equal(scn_image_difference(&a, &c, 1.0, &d, &err), -1);
    assert_non_null(strstr(err.message, "sizes differ: 10x6 vs 10x5"));
    assert_int_equal(scn_image_difference(&a, &b, 0.0, &d, &err), -1);
    assert_int_equal(scn_image_difference(&a, &b, NAN, &d, &err), -1);
    assert_null(d.pixels8);

    scn_image_free(&a);
    scn_image_free(&b);
    scn_image_free(&c);
    scn_image_free(&f);
}

static void test_side_by_side(void **state)
{
    struct scn_error err = { { 0 } };
    struct scn_image in[3], out = { 0 };
    make_pattern8(&in[0], 3, 2);
    make_pattern8(&in[1], 2, 4);
    make_pattern8(&in[2], 4, 1);
    assert_int_equal(scn_image_side_by_side(in, 3, &out, &err), 0);
    assert_int_equal(out.width, 9);
    assert_int_equal(out.height, 4);
    assert_false(out.is_float);
    int x0 = 0;
    for (int i = 0; i < 3; i++) {
        for (int y = 0; y < 4; y++)
            for (int x = 0; x < in[i].width; x++) {
                const uint8_t *o = px8(&out, x0 + x, y);
                if (y < in[i].height) {
                    assert_memory_equal(o, px8(&in[i], x, y), 4);
                } else {
                    const uint8_t black[4] = { 0, 0, 0, 255 };
                    assert_memory_equal(o, black, 4);
                }
            }
        x0 += in[i].width;
    }
    scn_image_free(&out);

    /* a float input makes the sheet float */
    struct scn_image f;
    assert_int_equal(scn_image_alloc(&f, 1, 1, true, &err), 0);
    f.pixelsf[0] = 2.5f;
    struct scn_image mix[2] = { in[0], f };
    assert_int_equal(scn_image_side_by_side(mix, 2, &out, &err), 0);
    assert_true(out.is_float);
    assert_int_equal(out.width, 4);
    assert_int_equal(out.height, 2);
    assert_true(out.pixelsf[4 * 3] == 2.5f);
    assert_true(fabsf(out.pixelsf[1] - in[0].pixels8[1] / 255.0f) < 1e-6f);
    assert_true(out.pixelsf[4 * (4 + 3) + 3] == 1.0f); /* padding opaque */
    scn_image_free(&out);

    assert_int_equal(scn_image_side_by_side(in, 0, &out, &err), -1);
    assert_int_equal(scn_image_side_by_side(NULL, 2, &out, &err), -1);
    struct scn_image wide[2];
    make_pattern8(&wide[0], 9000, 1);
    make_pattern8(&wide[1], 9000, 1);
    assert_int_equal(scn_image_side_by_side(wide, 2, &out, &err), -1);
    assert_non_null(strstr(err.message, "18000"));
    assert_null(out.pixels8);

    for (int i = 0; i < 3; i++)
        scn_image_free(&in[i]);
    scn_image_free(&wide[0]);
    scn_image_free(&wide[1]);
    scn_image_free(&f);
}

/* --- runner ------------------------------------------------------------ */

/* OpenImageIO 2.4's PNG reader leaks one std::string per truncated file
 * (libpng's longjmp skips its destructor, in PNGInput::PngReadCallback);
 * under `make test SANITIZE=1` LeakSanitizer would fail the run for it.
 * These hooks are read only by the sanitizer runtime; the slow unwinder is
 * needed to see that frame through libstdc++ (built without frame
 * pointers). */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:PngReadCallback\n";
}
const char *__asan_default_options(void);
const char *__asan_default_options(void)
{
    return "fast_unwind_on_malloc=0";
}

static int setup(void **state)
{
    /* from the repository root, as the Makefile runs tests */
    setenv("SCENE_MODULE_DIR", "build/lib/scene/modules", 0);
    snprintf(tmpdir, sizeof tmpdir, "/tmp/scn_test_image_XXXXXX");
    return mkdtemp(tmpdir) ? 0 : -1;
}

static int teardown(void **state)
{
    scratch_remove_tree(tmpdir);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        /* these two first: they check that the module is not loaded yet */
        cmocka_unit_test(test_alloc_bounds),
        cmocka_unit_test(test_module_missing),
        cmocka_unit_test(test_png_roundtrip_8bit),
        cmocka_unit_test(test_png_from_float_clamps_and_rounds),
        cmocka_unit_test(test_exr_roundtrip_half),
        cmocka_unit_test(test_read_channel_layouts),
        cmocka_unit_test(test_read_size_limits),
        cmocka_unit_test(test_read_bad_files),
        cmocka_unit_test(test_write_is_atomic),
        cmocka_unit_test(test_compare_policy_default),
        cmocka_unit_test(test_compare_identical),
        cmocka_unit_test(test_compare_small_differences),
        cmocka_unit_test(test_compare_fraction),
        cmocka_unit_test(test_compare_errors_and_types),
        cmocka_unit_test(test_difference),
        cmocka_unit_test(test_side_by_side),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
