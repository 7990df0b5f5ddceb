/* image_module.h -- the private C ABI between image.c and image_oiio.so.
 *
 * image_oiio.so exports exactly one extern "C" function, named by
 * SCN_IMAGE_MODULE_SYMBOL, that returns a constant table of plain C
 * function pointers. Nothing C++ crosses this boundary: every entry catches
 * its exceptions and reports failure as -1 with a one-line message written
 * into err->message (the module cannot call scn_fail: it is linked with
 * -z defs against OpenImageIO only).
 *
 * Division of work: image.c validates every argument (sizes, pointers,
 * paths, policy values), allocates outputs, and does all file-system work
 * (temporary names, every write, rename, clean-up); the module only talks to
 * OpenImageIO. So the module may assume its inputs are well formed:
 * images have 1 <= width, height <= SCN_IMAGE_MAX_SIDE and the pixel
 * pointer that matches is_float.
 *
 * Change SCN_IMAGE_MODULE_ABI whenever this table or a struct here changes;
 * image.c refuses a module whose number differs.
 */
#ifndef SCN_IMAGE_MODULE_H
#define SCN_IMAGE_MODULE_H

#include <stddef.h>

#include "image_buffer.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SCN_IMAGE_MODULE_ABI 5
#define SCN_IMAGE_MODULE_FILE "image_oiio.so"
#define SCN_IMAGE_MODULE_SYMBOL "scn_image_module_v1"

/* What the core lends the module: read() allocates its result through
 * these, so the caller frees it with scn_image_free like any other image. */
struct scn_image_host {
    int (*alloc)(struct scn_image *img, int width, int height, bool is_float,
                 struct scn_error *err);
    void (*free)(struct scn_image *img);
};

/* ImageBufAlgo::compare's numbers, unchanged. nwarn and nfail count
 * pixels (a pixel counts once however many of its channels exceed). */
struct scn_image_module_compare {
    double max_error, mean_error, rms_error, psnr;
    int max_x, max_y;
    long long nwarn, nfail;
};

struct scn_image_module {
    int abi; /* SCN_IMAGE_MODULE_ABI */

    /* Read path as RGBA (see scn_image_read); *out is set only on success.
     * max_side is already bounded by the caller. */
    int (*read)(const char *path, bool as_float, int max_side,
                const struct scn_image_host *host, struct scn_image *out,
                struct scn_error *err);

    /* Encode img in memory, in the format that `format_name`'s extension
     * names: *bytes (malloc'd; the caller frees it) and *size are set only
     * on success. The module never touches a file when writing: image.c
     * writes the bytes itself, so that every write, sync and close is
     * checked (OpenImageIO 2.4's PNG writer does not report a failed
     * fwrite, so a full disk gave a truncated file and success). */
    /* compression (ABI 4): -1 the format's default, else 0..9 as
     * scn_encode_options says. */
    int (*encode)(const char *format_name, const struct scn_image *img, int compression,
                  void **bytes, size_t *size, struct scn_error *err);

    /* compare, difference and side_by_side are no longer called by image.c
     * (image_compare.c computes the same in the core, without loading
     * OpenImageIO); they stay, unchanged, as the oracle that
     * tests/unit/test_image_compare.c checks the core against. */

    /* Images of equal size; thresholds as given to ImageBufAlgo::compare. */
    int (*compare)(const struct scn_image *a, const struct scn_image *b, double fail_threshold,
                   double warn_threshold, struct scn_image_module_compare *out,
                   struct scn_error *err);

    /* out is allocated by the caller (a's size, 8-bit or float). */
    int (*difference)(const struct scn_image *a, const struct scn_image *b, double gain,
                      struct scn_image *out, struct scn_error *err);

    /* out is allocated by the caller: the sum of the widths by the largest
     * height, float unless every input is 8-bit. */
    int (*side_by_side)(const struct scn_image *images, int count, struct scn_image *out,
                        struct scn_error *err);

    /* The size of the image in `path` from its header alone (ABI 3): no
     * pixels are decoded, so the memory estimate can ask before loading. */
    int (*probe)(const char *path, int *width, int *height, struct scn_error *err);

    /* ABI 4: whether the format that `format_name`'s extension names can be
     * encoded into memory, and whether it holds float pixels (*is_float);
     * -1 with the reason when it cannot. */
    int (*format_info)(const char *format_name, bool *is_float, struct scn_error *err);
    /* ABI 4: every extension format_info accepts, space separated, sorted. */
    int (*writable_extensions)(char *text, size_t size, struct scn_error *err);

    /* ABI 5: read() of an encoded image held in memory (a model's embedded
     * JPEG), in the format `extension` names ("jpg"), through OpenImageIO's
     * in-memory reader: no file is touched. `name` is for messages. */
    int (*read_memory)(const void *bytes, size_t size, const char *extension, const char *name,
                       bool as_float, int max_side, const struct scn_image_host *host,
                       struct scn_image *out, struct scn_error *err);
};

typedef const struct scn_image_module *(*scn_image_module_entry)(void);

/* The one symbol the module exports. */
const struct scn_image_module *scn_image_module_v1(void);

#ifdef __cplusplus
}
#endif

#endif /* SCN_IMAGE_MODULE_H */
