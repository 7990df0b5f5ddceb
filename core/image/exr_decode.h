/* exr_decode.h -- OpenEXR files read through OpenEXRCore, without
 * OpenImageIO.
 *
 * Loading OpenImageIO's ~260 libraries costs a process about 0.5 s of CPU
 * (docs/tradeoffs.md, "Start-up"); OpenEXRCore (OpenEXR 3's C library)
 * loads in a fraction of a millisecond. So image.c sends every file that
 * starts with OpenEXR's magic number here, and the module sees only what
 * this leaves to it.
 *
 * Decoded here: single-part scanline files whose channels are HALF or
 * FLOAT, unsampled (x and y sampling 1), and exactly one of the sets
 * OpenImageIO widened as image.h says: Y (grey, alpha 1), Y A, R A (grey
 * and alpha), R G B (alpha 1), R G B A; any compression OpenEXRCore
 * decodes. The pixels are those of the data window, rows top first, as
 * OpenImageIO delivered them (tests/unit/test_exr.c compares the two).
 * Anything else (tiled, multi-part or deep files, subsampled or UINT
 * channels, other channel names) is left to the module, which read it
 * before: no file that read stops reading.
 *
 * Memory: the RGBA image (checked against max_side before anything of the
 * size is allocated) and OpenEXRCore's buffers for one chunk (at most 256
 * rows of four channels).
 */
#ifndef SCN_EXR_DECODE_H
#define SCN_EXR_DECODE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "error.h"
#include "image_buffer.h"

/* True when the n bytes (n >= 4 to be true) start with OpenEXR's magic
 * number, 76 2f 31 01. */
bool scn_exr_has_signature(const unsigned char *bytes, size_t n);

/* Decode the EXR read from f (seekable) into *out, RGBA, 8-bit (float
 * clamped to [0,1], rounded: OpenImageIO's rule) or float as as_float
 * asks; images wider or taller than max_side (1..SCN_IMAGE_MAX_SIDE) are
 * refused before their pixels are allocated. name is the file's name for
 * messages. 0: decoded; 1: a file of a kind this does not decode (above),
 * *out and err untouched; -1: one line "NAME: ..." (OpenEXRCore's words)
 * and *out untouched. OpenEXRCore never writes to stderr. */
int scn_exr_decode(FILE *f, const char *name, bool as_float, int max_side,
                   struct scn_image *out, struct scn_error *err);

/* False when the EXR in f is of a kind scn_exr_decode leaves to the
 * module (its return 1), from the header only; true otherwise, a damaged
 * file included (scn_exr_decode refuses that itself). For -v's decoder
 * name. */
bool scn_exr_decodes(FILE *f, const char *name);

/* The width and height of the data window of the EXR in f (of its first
 * part), from the header only. 0, or -1 with one line "NAME: ...". */
int scn_exr_header_size(FILE *f, const char *name, int *width, int *height,
                        struct scn_error *err);

#endif /* SCN_EXR_DECODE_H */
