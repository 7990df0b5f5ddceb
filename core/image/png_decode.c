/* png_decode.c -- PNG files read through libpng (png_decode.h).
 *
 * libpng reports a fatal error by calling our error function, which must
 * not return: it records the message and longjmp()s back to the setjmp()
 * in read_png(). C11 leaves a non-volatile automatic variable of the
 * function that called setjmp() indeterminate after the jump if it changed
 * in between, so that function changes none: everything it sets lives in
 * the caller's struct png_read, reached through a pointer fixed before the
 * setjmp(), and the caller frees what is left there.
 */
#include "png_decode.h"

#include <png.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static const unsigned char png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

bool scn_png_has_signature(const unsigned char *bytes, size_t n)
{
    return n >= sizeof png_signature && memcmp(bytes, png_signature, sizeof png_signature) == 0;
}

struct png_read {
    png_structp png;
    png_infop info;
    unsigned char *row;         /* one row of the file's samples */
    struct scn_image img;       /* the result while it is being filled */
    char message[SCN_ERROR_SIZE / 2]; /* libpng's error, when it gave one */
    bool size_refused;          /* our own refusal, already in *err */
    /* Where libpng stopped, for the message. */
    enum { READING_HEADER, READING_PIXELS, READING_END } stage;
    FILE *file;
    png_uint_32 height;
    bool interlaced;
    size_t after_last_row;      /* bytes libpng read once the rows were done */
};

/* libpng finishes the zlib stream inside the call that returns the last
 * row, inflating all the compressed data that is left before it merely
 * warns "Too much image data": a 1 MB file of surplus data made it inflate
 * 1 GB (2.7 s of CPU, measured, as it did for OpenImageIO). A real file
 * needs a few bytes there (the stream's end and checksum), so more than
 * this is refused as the decompression bomb it is, after about 64 MB of
 * inflating at most (deflate expands at most ~1032:1). */
#define MAX_BYTES_AFTER_LAST_ROW (64u << 10)

static bool rows_done(png_structp png, const struct png_read *r)
{
    return r->interlaced ? png_get_current_pass_number(png) >= 7
                         : png_get_current_row_number(png) >= r->height;
}

/* libpng's own reader (png_init_io's) with the count above. */
static void read_bytes(png_structp png, png_bytep data, size_t length)
{
    struct png_read *r = png_get_io_ptr(png);
    if (fread(data, 1, length, r->file) != length)
        png_error(png, "Read Error");
    if (r->stage == READING_PIXELS && rows_done(png, r)) {
        r->after_last_row += length;
        if (r->after_last_row > MAX_BYTES_AFTER_LAST_ROW)
            png_error(png, "more than 64 KiB of compressed data after the last row "
                           "(a decompression bomb)");
    }
}

/* libpng's text never goes to stderr: the error becomes part of our one
 * line, and warnings are dropped, as image.c drops those of any decoder
 * that read the image whole (with the image refused, the error says why). */
static void on_png_error(png_structp png, png_const_charp text)
{
    struct png_read *r = png_get_error_ptr(png);
    snprintf(r->message, sizeof r->message, "%s", text ? text : "unknown libpng error");
    png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp text)
{
    (void)png;
    (void)text;
}

/* The ancillary chunks libpng knows, all of them but tRNS: none of them
 * changes the pixels OpenImageIO delivered (png_decode.h), and skipped
 * unread they cost no memory and, for the compressed ones (iCCP, zTXt,
 * iTXt), no inflating of a possible decompression bomb. Their CRCs are
 * still checked. */
static const png_byte ignored_chunks[] = "bKGD\0cHRM\0eXIf\0gAMA\0hIST\0iCCP\0iTXt\0oFFs\0"
                                         "pCAL\0pHYs\0sBIT\0sCAL\0sPLT\0sRGB\0sTER\0tEXt\0"
                                         "tIME\0zTXt";
#define IGNORED_CHUNK_COUNT ((int)(sizeof ignored_chunks / 5))

/* OpenImageIO's conversions of a 16-bit sample (uint16 -> float by
 * multiplying with 1/65535, float -> uint8 by scaling with 255 and
 * rounding), kept to the same float operations so every one of the 65536
 * values lands where it did (test_png_decode.c tries them all). */
static inline float from_u16(unsigned v)
{
    return (float)v * (1.0f / 65535.0f);
}

static inline uint8_t u8_from_u16(unsigned v)
{
    return (uint8_t)(from_u16(v) * 255.0f + 0.5f);
}

static inline float from_u8(unsigned v)
{
    return (float)v * (1.0f / 255.0f);
}

/* One row of `count` pixels of `channels` samples (8 or 16 bits, big
 * endian as stored) into row y of img, pixel i at column x0 + i * dx (an
 * interlaced pass's pixels are spread over the row), widened to RGBA:
 * gray replicated, a missing alpha opaque. */
static void widen_row(const unsigned char *src, int channels, bool sixteen, int count,
                      struct scn_image *img, int y, int x0, int dx)
{
    size_t bytes = sixteen ? 2 : 1;
    for (int i = 0; i < count; i++) {
        const unsigned char *s = src + (size_t)i * (size_t)channels * bytes;
        unsigned v[4];
        for (int c = 0; c < channels; c++)
            v[c] = sixteen ? (unsigned)s[2 * c] << 8 | s[2 * c + 1] : s[c];
        /* Which stored sample goes to R, G, B, A; -1: opaque. */
        static const int source[5][4] = {
            {0, 0, 0, 0}, {0, 0, 0, -1}, {0, 0, 0, 1}, {0, 1, 2, -1}, {0, 1, 2, 3}};
        size_t at = 4 * ((size_t)y * (size_t)img->width + (size_t)(x0 + i * dx));
        for (int c = 0; c < 4; c++) {
            int k = source[channels][c];
            if (img->is_float) {
                img->pixelsf[at + c] =
                    k < 0 ? 1.0f : sixteen ? from_u16(v[k]) : from_u8(v[k]);
            } else {
                img->pixels8[at + c] =
                    k < 0 ? 255 : sixteen ? u8_from_u16(v[k]) : (uint8_t)v[k];
            }
        }
    }
}

/* Everything that libpng can longjmp() out of; see the top of the file. */
static int read_png(struct png_read *r, FILE *f, const char *name, bool as_float,
                    int max_side, struct scn_error *err)
{
    if (setjmp(png_jmpbuf(r->png)))
        return -1;
    r->file = f;
    png_set_read_fn(r->png, r, read_bytes);
    /* Our own size check below gives the message every reader gives, so
     * libpng's (1,000,000 by default) is only PNG's 2^31 - 1. */
    png_set_user_limits(r->png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
    /* No chunk kept in memory is large: PLTE is at most 768 bytes and tRNS
     * 256; IDAT is inflated as it streams. */
    png_set_chunk_malloc_max(r->png, 1u << 16);
    png_set_chunk_cache_max(r->png, 64);
    png_set_keep_unknown_chunks(r->png, PNG_HANDLE_CHUNK_NEVER, NULL, 0);
    png_set_keep_unknown_chunks(r->png, PNG_HANDLE_CHUNK_NEVER, ignored_chunks,
                                IGNORED_CHUNK_COUNT);
    png_read_info(r->png, r->info);
    r->stage = READING_PIXELS;

    png_uint_32 width = png_get_image_width(r->png, r->info);
    png_uint_32 height = png_get_image_height(r->png, r->info);
    if (width > (png_uint_32)max_side || height > (png_uint_32)max_side) {
        scn_fail(err, "%s: %lux%lu exceeds the %d limit", name, (unsigned long)width,
                 (unsigned long)height, max_side);
        r->size_refused = true;
        return -1;
    }
    /* Palette to RGB, tRNS to alpha, gray below 8 bits to 8: OpenImageIO's
     * one transform. 16-bit samples stay 16-bit (converted in widen_row). */
    png_set_expand(r->png);
    /* 8-bit samples read as 8-bit: libpng widens to RGBA itself (gray
     * replicated, an opaque alpha added where there is none, which is what
     * widen_row does), so the rows of a file that is not interlaced go
     * straight into the image, with no copy (planet.png, 2048x1024 RGBA:
     * 57-61 against 88-98 ms through widen_row, best of 9, alternated). */
    bool direct = !as_float && png_get_bit_depth(r->png, r->info) <= 8;
    if (direct) {
        png_set_gray_to_rgb(r->png);
        png_set_add_alpha(r->png, 0xff, PNG_FILLER_AFTER);
    }
    r->height = height;
    r->interlaced = png_get_interlace_type(r->png, r->info) != PNG_INTERLACE_NONE;
    png_read_update_info(r->png, r->info);
    int channels = png_get_channels(r->png, r->info);
    bool sixteen = png_get_bit_depth(r->png, r->info) == 16;
    if (channels < 1 || channels > 4)
        png_error(r->png, "unexpected channel count");

    if (scn_image_alloc(&r->img, (int)width, (int)height, as_float, err) != 0) {
        scn_fail_prefix(err, "%s", name);
        r->size_refused = true;
        return -1;
    }
    /* A row of the widest pass is at most the image's row. */
    r->row = malloc(png_get_rowbytes(r->png, r->info));
    if (!r->row)
        png_error(r->png, "out of memory for a row");

    if (!r->interlaced && direct) {
        for (png_uint_32 y = 0; y < height; y++)
            png_read_row(r->png, r->img.pixels8 + (size_t)y * 4 * width, NULL);
    } else if (!r->interlaced) {
        for (png_uint_32 y = 0; y < height; y++) {
            png_read_row(r->png, r->row, NULL);
            widen_row(r->row, channels, sixteen, (int)width, &r->img, (int)y, 0, 1);
        }
    } else {
        /* Without png_set_interlace_handling libpng hands over each Adam7
         * pass as the small image it is, row by row, and skips the empty
         * ones; each pixel goes straight to its place. */
        for (int pass = 0; pass < 7; pass++) {
            png_uint_32 cols = PNG_PASS_COLS(width, pass), rows = PNG_PASS_ROWS(height, pass);
            if (cols == 0 || rows == 0)
                continue;
            for (png_uint_32 py = 0; py < rows; py++) {
                png_read_row(r->png, r->row, NULL);
                widen_row(r->row, channels, sixteen, (int)cols, &r->img,
                          (int)PNG_ROW_FROM_PASS_ROW(py, pass), (int)PNG_PASS_START_COL(pass),
                          1 << PNG_PASS_COL_SHIFT(pass));
            }
        }
    }
    /* The chunks after the pixels, to IEND, as OpenImageIO read them (a
     * chunk out of place is refused); what follows IEND is never looked
     * at. */
    r->stage = READING_END;
    png_read_end(r->png, NULL);
    return 0;
}

int scn_png_decode(FILE *f, const char *name, bool as_float, int max_side,
                   struct scn_image *out, struct scn_error *err)
{
    if (!name)
        name = "PNG";
    if (!f || !out)
        return scn_fail(err, "%s: no file or no image to decode into", name);
    if (max_side <= 0 || max_side > SCN_IMAGE_MAX_SIDE)
        max_side = SCN_IMAGE_MAX_SIDE;
    struct png_read r;
    memset(&r, 0, sizeof r);
    r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r, on_png_error, on_png_warning);
    if (r.png)
        r.info = png_create_info_struct(r.png);
    if (!r.png || !r.info) {
        png_destroy_read_struct(r.png ? &r.png : NULL, NULL, NULL);
        return scn_fail(err, "%s: out of memory starting libpng", name);
    }
    int rc = read_png(&r, f, name, as_float, max_side, err);
    png_destroy_read_struct(&r.png, &r.info, NULL);
    free(r.row);
    if (rc != 0) {
        scn_image_free(&r.img);
        if (!r.size_refused)
            scn_fail(err, "%s: %s: %s", name,
                     r.stage == READING_HEADER   ? "cannot read the PNG header"
                     : r.stage == READING_PIXELS ? "cannot read the pixels"
                                                 : "corrupt PNG after the pixels",
                     r.message[0] ? r.message : "corrupt PNG");
        return -1;
    }
    *out = r.img;
    return 0;
}
