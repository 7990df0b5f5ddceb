/* exr_decode.c -- OpenEXR files read through OpenEXRCore (exr_decode.h).
 *
 * The steps are OpenEXRCore's read sequence (openexr_decode.h): the header
 * is parsed by exr_start_read, then each scanline chunk is located
 * (exr_read_scanline_chunk_info: its place from the offset table), read,
 * decompressed and unpacked by a decode pipeline straight into the RGBA
 * rows, each channel at its offset with a 4-float pixel stride.
 * OpenEXRCore reads through our callback (pread-like: an offset with every
 * call) from the caller's FILE, and its size callback lets it check every
 * offset and size in the file against the file's length before it reads
 * or allocates for them.
 */
#include "exr_decode.h"

#include "float_u8.h"

#include <openexr.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

static const unsigned char exr_magic[4] = { 0x76, 0x2f, 0x31, 0x01 };

bool scn_exr_has_signature(const unsigned char *bytes, size_t n)
{
    return n >= sizeof exr_magic && memcmp(bytes, exr_magic, sizeof exr_magic) == 0;
}

/* The file being read, and the first error OpenEXRCore reported. */
struct exr_source {
    FILE *file;
    char message[SCN_ERROR_SIZE / 2];
};

static int64_t source_read(exr_const_context_t ctxt, void *user, void *buffer, uint64_t sz,
                           uint64_t offset, exr_stream_error_func_ptr_t error_cb)
{
    struct exr_source *s = user;
    if (offset > (uint64_t)INT64_MAX || fseeko(s->file, (off_t)offset, SEEK_SET) != 0) {
        error_cb(ctxt, EXR_ERR_READ_IO, "cannot seek to byte %llu", (unsigned long long)offset);
        return -1;
    }
    /* Short at the end of the file: OpenEXRCore checks the count. */
    return (int64_t)fread(buffer, 1, (size_t)sz, s->file);
}

static int64_t source_size(exr_const_context_t ctxt, void *user)
{
    (void)ctxt;
    struct exr_source *s = user;
    if (fseeko(s->file, 0, SEEK_END) != 0)
        return -1;
    off_t end = ftello(s->file);
    return end < 0 ? -1 : (int64_t)end;
}

/* OpenEXRCore's default handler prints to stderr; this one keeps the
 * first message for our one line. */
static void on_exr_error(exr_const_context_t ctxt, exr_result_t code, const char *msg)
{
    void *user = NULL;
    if (exr_get_user_data(ctxt, &user) != EXR_ERR_SUCCESS || !user)
        return;
    struct exr_source *s = user;
    if (!s->message[0])
        snprintf(s->message, sizeof s->message, "%s",
                 msg ? msg : exr_get_default_error_message(code));
}

static const char *why(const struct exr_source *s, exr_result_t rc)
{
    return s->message[0] ? s->message : exr_get_default_error_message(rc);
}

static exr_result_t start_read(exr_context_t *ctx, struct exr_source *source, FILE *f,
                               const char *name)
{
    memset(source, 0, sizeof *source);
    source->file = f;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = on_exr_error;
    init.user_data = source;
    init.read_fn = source_read;
    init.size_fn = source_size;
    *ctx = NULL;
    return exr_start_read(ctx, name, &init);
}

/* Where each channel of the file goes in an RGBA pixel. */
struct channel_map {
    int count;
    int rgba[4];      /* per channel of the file, in its (alphabetical) order: 0..3,
                         or 4 for grey, replicated to R, G and B; without
                         an alpha channel A is 1 */
};

#define GREY 4

/* The channel sets OpenImageIO widened as image.h says (exr_decode.h);
 * the file lists its channels sorted by name. false: another set. */
static bool map_channels(const exr_attr_chlist_t *list, struct channel_map *map)
{
    static const struct {
        int count;
        const char *names[4];
        int rgba[4];
    } sets[] = {
        { 1, { "Y" }, { GREY } },
        { 2, { "A", "Y" }, { 3, GREY } },
        { 2, { "A", "R" }, { 3, GREY } },
        { 3, { "B", "G", "R" }, { 2, 1, 0 } },
        { 4, { "A", "B", "G", "R" }, { 3, 2, 1, 0 } },
    };
    if (!list)
        return false;
    for (size_t s = 0; s < sizeof sets / sizeof sets[0]; s++) {
        if (list->num_channels != sets[s].count)
            continue;
        bool same = true;
        for (int c = 0; c < sets[s].count && same; c++) {
            const exr_attr_chlist_entry_t *e = &list->entries[c];
            same = e->name.str && strcmp(e->name.str, sets[s].names[c]) == 0 &&
                   (e->pixel_type == EXR_PIXEL_HALF || e->pixel_type == EXR_PIXEL_FLOAT) &&
                   e->x_sampling == 1 && e->y_sampling == 1;
        }
        if (!same)
            continue;
        map->count = sets[s].count;
        memcpy(map->rgba, sets[s].rgba, sizeof map->rgba);
        return true;
    }
    return false;
}

/* A kind of file this reads (exr_decode.h), from its header. DWAA and
 * DWAB are left to the module too: OpenEXRCore 3.1 has no decoder for
 * them ("DWA/A decompression not yet implemented in C"; OpenEXR's C++
 * library, under OpenImageIO, has). */
static bool decodable(exr_context_t ctx, struct channel_map *map)
{
    int parts = 0;
    exr_storage_t storage = EXR_STORAGE_LAST_TYPE;
    exr_compression_t compression = EXR_COMPRESSION_LAST_TYPE;
    const exr_attr_chlist_t *list = NULL;
    return exr_get_count(ctx, &parts) == EXR_ERR_SUCCESS && parts == 1 &&
           exr_get_storage(ctx, 0, &storage) == EXR_ERR_SUCCESS &&
           storage == EXR_STORAGE_SCANLINE &&
           exr_get_compression(ctx, 0, &compression) == EXR_ERR_SUCCESS &&
           compression != EXR_COMPRESSION_DWAA && compression != EXR_COMPRESSION_DWAB &&
           exr_get_channels(ctx, 0, &list) == EXR_ERR_SUCCESS && map_channels(list, map);
}

/* The data window's size; false when it is empty or inverted. */
static bool window_size(exr_context_t ctx, exr_attr_box2i_t *box, int64_t *w, int64_t *h)
{
    if (exr_get_data_window(ctx, 0, box) != EXR_ERR_SUCCESS)
        return false;
    *w = (int64_t)box->max.x - box->min.x + 1;
    *h = (int64_t)box->max.y - box->min.y + 1;
    return *w >= 1 && *h >= 1;
}

/* Every chunk into img: each channel is decoded as float into its own
 * plane of `planes` (map->count planes of lines rows), then the planes are
 * interleaved into RGBA (grey replicated, alpha 1 where there is none) and
 * stored as float or 8-bit. Planes, not OpenEXRCore decoding straight into
 * RGBA with a pixel stride: OpenEXRCore 3.1.5 put the four channels of an
 * RGBA file into such a pixel in reverse order (R where A belongs; seen in
 * tests/unit/test_exr.c's first version), while one channel a plane is its
 * plainest path. */
static exr_result_t read_chunks(exr_context_t ctx, const exr_attr_box2i_t *box,
                                const struct channel_map *map, float *planes, int lines,
                                struct scn_image *img)
{
    exr_decode_pipeline_t decoder;
    memset(&decoder, 0, sizeof decoder);
    bool started = false;
    exr_result_t rc = EXR_ERR_SUCCESS;
    size_t row_floats = 4 * (size_t)img->width;
    for (int64_t y = box->min.y; y <= box->max.y && rc == EXR_ERR_SUCCESS; y += lines) {
        exr_chunk_info_t chunk;
        rc = exr_read_scanline_chunk_info(ctx, 0, (int)y, &chunk);
        if (rc != EXR_ERR_SUCCESS)
            break;
        int64_t first = (int64_t)chunk.start_y - box->min.y;
        if (first < 0 || chunk.height < 1 || chunk.height > lines ||
            first + chunk.height > img->height || chunk.width != img->width) {
            rc = EXR_ERR_CORRUPT_CHUNK;
            break;
        }
        rc = started ? exr_decoding_update(ctx, 0, &chunk, &decoder)
                     : exr_decoding_initialize(ctx, 0, &chunk, &decoder);
        if (rc != EXR_ERR_SUCCESS)
            break;
        started = true;
        if (decoder.channel_count != map->count) {
            rc = EXR_ERR_CORRUPT_CHUNK;
            break;
        }
        size_t plane = (size_t)lines * (size_t)img->width;
        for (int c = 0; c < decoder.channel_count; c++) {
            exr_coding_channel_info_t *ch = &decoder.channels[c];
            ch->decode_to_ptr = (uint8_t *)(planes + (size_t)c * plane);
            ch->user_data_type = EXR_PIXEL_FLOAT;
            ch->user_bytes_per_element = sizeof(float);
            ch->user_pixel_stride = sizeof(float);
            ch->user_line_stride = (int32_t)((size_t)img->width * sizeof(float));
        }
        /* The channel table and the routines are set for every chunk,
         * not the first only: the last chunk may have fewer rows, and
         * this relies on nothing exr_decoding_update keeps. */
        rc = exr_decoding_choose_default_routines(ctx, 0, &decoder);
        if (rc == EXR_ERR_SUCCESS)
            rc = exr_decoding_run(ctx, 0, &decoder);
        if (rc != EXR_ERR_SUCCESS)
            break;
        size_t n = (size_t)chunk.height * (size_t)img->width;
        size_t at = (size_t)first * row_floats;
        for (size_t i = 0; i < n; i++) {
            float p[4] = { 0.0f, 0.0f, 0.0f, 1.0f };
            for (int c = 0; c < map->count; c++) {
                float v = planes[(size_t)c * plane + i];
                if (map->rgba[c] == GREY)
                    p[0] = p[1] = p[2] = v;
                else
                    p[map->rgba[c]] = v;
            }
            if (img->is_float)
                memcpy(img->pixelsf + at + 4 * i, p, sizeof p);
            else
                for (int c = 0; c < 4; c++)
                    img->pixels8[at + 4 * i + c] = scn_float_to_u8(p[c]);
        }
    }
    if (started)
        exr_decoding_destroy(ctx, &decoder);
    return rc;
}

int scn_exr_decode(FILE *f, const char *name, bool as_float, int max_side,
                   struct scn_image *out, struct scn_error *err)
{
    if (!name)
        name = "EXR";
    if (!f || !out)
        return scn_fail(err, "%s: no file or no image to decode into", name);
    if (max_side <= 0 || max_side > SCN_IMAGE_MAX_SIDE)
        max_side = SCN_IMAGE_MAX_SIDE;
    struct exr_source source;
    exr_context_t ctx;
    exr_result_t rc = start_read(&ctx, &source, f, name);
    if (rc != EXR_ERR_SUCCESS) {
        scn_fail(err, "%s: cannot read the EXR header: %s", name, why(&source, rc));
        exr_finish(&ctx);
        return -1;
    }
    struct channel_map map;
    if (!decodable(ctx, &map)) {
        exr_finish(&ctx);
        return 1;
    }
    exr_attr_box2i_t box;
    int64_t w, h;
    int result = -1;
    struct scn_image img = { 0 };
    float *planes = NULL;
    int lines = 0;
    if (!window_size(ctx, &box, &w, &h)) {
        scn_fail(err, "%s: corrupt EXR (an empty or inverted data window)", name);
    } else if (w > max_side || h > max_side) {
        scn_fail(err, "%s: %lldx%lld exceeds the %d limit", name, (long long)w, (long long)h,
                 max_side);
    } else if ((rc = exr_get_scanlines_per_chunk(ctx, 0, &lines)) != EXR_ERR_SUCCESS ||
               lines < 1 || lines > 256) {
        scn_fail(err, "%s: cannot read the EXR header: %s", name,
                 rc != EXR_ERR_SUCCESS ? why(&source, rc) : "bad scanlines per chunk");
    } else if (scn_image_alloc(&img, (int)w, (int)h, as_float, err) != 0) {
        scn_fail_prefix(err, "%s", name);
    } else if (!(planes = malloc((size_t)lines * (size_t)map.count * (size_t)w *
                                 sizeof *planes))) {
        scn_fail(err, "%s: out of memory for %d rows", name, lines);
    } else if ((rc = read_chunks(ctx, &box, &map, planes, lines, &img)) != EXR_ERR_SUCCESS) {
        scn_fail(err, "%s: cannot read the pixels: %s", name, why(&source, rc));
    } else {
        result = 0;
    }
    free(planes);
    exr_finish(&ctx);
    if (result != 0) {
        scn_image_free(&img);
        return -1;
    }
    *out = img;
    return 0;
}

bool scn_exr_decodes(FILE *f, const char *name)
{
    if (!f)
        return true;
    struct exr_source source;
    exr_context_t ctx;
    struct channel_map map;
    bool here = start_read(&ctx, &source, f, name ? name : "EXR") != EXR_ERR_SUCCESS ||
                decodable(ctx, &map);
    exr_finish(&ctx);
    return here;
}

int scn_exr_header_size(FILE *f, const char *name, int *width, int *height,
                        struct scn_error *err)
{
    if (!name)
        name = "EXR";
    if (!f || !width || !height)
        return scn_fail(err, "%s: no file to read", name);
    struct exr_source source;
    exr_context_t ctx;
    exr_result_t rc = start_read(&ctx, &source, f, name);
    exr_attr_box2i_t box;
    int64_t w = 0, h = 0;
    int result = 0;
    if (rc != EXR_ERR_SUCCESS)
        result = scn_fail(err, "%s: cannot read the EXR header: %s", name, why(&source, rc));
    else if (!window_size(ctx, &box, &w, &h) || w > INT32_MAX || h > INT32_MAX)
        result = scn_fail(err, "%s: corrupt EXR (an empty or inverted data window)", name);
    exr_finish(&ctx);
    if (result != 0)
        return -1;
    *width = (int)w;
    *height = (int)h;
    return 0;
}
