/* png_encode.c -- PNG encoding through libpng (see png_encode.h). */
#include "png_encode.h"

#include "float_u8.h"

#include <png.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

/* The encoded file grows in one buffer, doubled as needed. */
struct png_buffer {
    unsigned char *data;
    size_t size, capacity;
    bool out_of_memory;
};

static void buffer_write(png_structp png, png_bytep chunk, png_size_t length)
{
    struct png_buffer *b = png_get_io_ptr(png);
    if (b->size + length > b->capacity) {
        size_t capacity = b->capacity ? b->capacity : 1 << 16;
        while (capacity < b->size + length)
            capacity *= 2;
        unsigned char *grown = realloc(b->data, capacity);
        if (!grown) {
            b->out_of_memory = true;
            png_error(png, "out of memory");
        }
        b->data = grown;
        b->capacity = capacity;
    }
    memcpy(b->data + b->size, chunk, length);
    b->size += length;
}

static void buffer_flush(png_structp png)
{
    (void)png;
}

/* libpng reports through longjmp; the message is kept for our one line
 * instead of libpng's default print to stderr. */
struct png_failure {
    char message[200];
};

static void on_error(png_structp png, png_const_charp message)
{
    struct png_failure *f = png_get_error_ptr(png);
    snprintf(f->message, sizeof f->message, "%s", message ? message : "libpng error");
    png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp message)
{
    (void)png;
    (void)message; /* a warning leaves a valid file: nothing to say */
}

/* The row filter and zlib strategy of each --compression level; -1 is
 * the default of a single image. Measured with tools/png-levels on the pool
 * and earth frames (800x600; docs/tradeoffs.md, "PNG levels"): 0 stores
 * (no filter, 2 ms); 1..3 take Sub + Z_RLE, as fast as any filtered choice
 * (~40 ms pool) and the smallest of them (486 KiB pool, where Up + Z_RLE
 * writes 541, the adaptive filter at level 1 492 in 66 ms); Z_RLE ignores
 * the level, so 1..3 write the same file. 4..9 are for size: the adaptive
 * filter and zlib's search (level 6: 434 KiB in 200 ms, 9: 422 in 1.2 s).
 * The default stays start-up's Up + Z_RLE: as fast as Sub + Z_RLE, and a
 * single render's bytes do not change under it. */
static void choose_filter(int level, int *filter, int *strategy, int *zlib_level)
{
    if (level < 0) {
        *filter = PNG_FILTER_UP;
        *strategy = Z_RLE;
        *zlib_level = Z_DEFAULT_COMPRESSION;
    } else if (level == 0) {
        *filter = PNG_FILTER_NONE;
        *strategy = Z_DEFAULT_STRATEGY;
        *zlib_level = 0;
    } else if (level <= 3) {
        *filter = PNG_FILTER_SUB;
        *strategy = Z_RLE;
        *zlib_level = level;
    } else {
        *filter = PNG_ALL_FILTERS;
        *strategy = Z_DEFAULT_STRATEGY;
        *zlib_level = level;
    }
}

int scn_png_encode(const struct scn_image *img, int level, void **bytes, size_t *size,
                   struct scn_error *err)
{
    /* One row filter (Up) instead of libpng's default of trying all five on
     * every row, and zlib's run-length strategy instead of its level-6
     * search: renders are mostly runs of equal bytes after the Up filter.
     * The encode of an 800x600 render took a third of a cached render's
     * CPU; this makes it 4 to 6 times faster for files 10% (earth) to 25%
     * (pool) larger than OpenImageIO wrote (docs/tradeoffs.md, "Start-up").
     * --compression picks others (choose_filter). */
    struct scn_png_choice c;
    choose_filter(level, &c.filter, &c.strategy, &c.zlib_level);
    return scn_png_encode_with(img, &c, bytes, size, err);
}

int scn_png_encode_with(const struct scn_image *img, const struct scn_png_choice *c, void **bytes,
                        size_t *size, struct scn_error *err)
{
    size_t row = (size_t)img->width * 4;
    /* volatile: read after a longjmp out of libpng. */
    uint8_t *volatile converted = NULL;
    png_bytep *volatile rows = NULL;
    struct png_buffer buffer = { 0 };
    struct png_failure failure = { "" };
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &failure, on_error,
                                              on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        png_destroy_write_struct(&png, &info);
        return scn_fail(err, "cannot encode: out of memory");
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        free(buffer.data);
        free(converted);
        free(rows);
        return scn_fail(err, "cannot encode: %s",
                        buffer.out_of_memory ? "out of memory" : failure.message);
    }
    const uint8_t *pixels = img->pixels8;
    if (img->is_float) {
        converted = malloc(row * (size_t)img->height);
        if (!converted)
            png_error(png, "out of memory");
        for (size_t i = 0; i < row * (size_t)img->height; i++)
            converted[i] = scn_float_to_u8(img->pixelsf[i]);
        pixels = converted;
    }
    rows = malloc(sizeof *rows * (size_t)img->height);
    if (!rows)
        png_error(png, "out of memory");
    for (int y = 0; y < img->height; y++)
        rows[y] = (png_bytep)(uintptr_t)(pixels + row * (size_t)y);
    png_set_write_fn(png, &buffer, buffer_write, buffer_flush);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, c->filter);
    png_set_compression_strategy(png, c->strategy);
    png_set_compression_level(png, c->zlib_level);
    png_set_IHDR(png, info, (png_uint_32)img->width, (png_uint_32)img->height, 8,
                 PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_rows(png, info, rows);
    png_write_png(png, info, PNG_TRANSFORM_IDENTITY, NULL);
    png_destroy_write_struct(&png, &info);
    free(converted);
    free(rows);
    *bytes = buffer.data;
    *size = buffer.size;
    return 0;
}
