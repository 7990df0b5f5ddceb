/* png_decode.h -- PNG files read through libpng, without OpenImageIO.
 *
 * Loading OpenImageIO's ~260 libraries costs a process 0.3-0.5 s and about
 * 120 MB (docs/tradeoffs.md, "Start-up"), more than a whole render of a
 * scene whose textures are PNG. So image.c sends every file that starts
 * with the PNG signature here and only other formats to the module.
 *
 * The pixels are exactly those OpenImageIO's PNG reader delivered to
 * scn_image_read (tests/unit/test_png_decode.c compares the two for every
 * kind of PNG): palette expanded to RGB, tRNS to an alpha channel, gray of
 * 1, 2 and 4 bits scaled to 8 (libpng's png_set_expand, as OpenImageIO
 * sets it), then widened to RGBA as image.h says (gray replicated, missing
 * alpha 1). Colour is as stored: gAMA, sRGB, cHRM and iCCP change nothing
 * (OpenImageIO only records them as attributes, which scn_image_read never
 * passed on), so they are not even parsed; neither is alpha premultiplied.
 * 16-bit samples become 8-bit or float by OpenImageIO's rules (see
 * png_decode.c).
 *
 * Memory: the RGBA image (what budget.c counts for a texture file) and one
 * row of the file's samples; an interlaced file is put together pass by
 * pass straight into the image, with no full-size copy of its own.
 */
#ifndef SCN_PNG_DECODE_H
#define SCN_PNG_DECODE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "error.h"
#include "image_buffer.h"

/* True when the n bytes (n >= 8 to be true) start with PNG's signature. */
bool scn_png_has_signature(const unsigned char *bytes, size_t n);

/* Decode the PNG read from f (at its start) into *out, RGBA, 8-bit or float
 * as as_float asks; images wider or taller than max_side (1..
 * SCN_IMAGE_MAX_SIDE) are refused before any pixel memory is allocated.
 * name is the file's name for messages. -1 with one line "NAME: ..." and
 * *out untouched on failure; libpng's own errors and warnings never reach
 * stderr. */
int scn_png_decode(FILE *f, const char *name, bool as_float, int max_side,
                   struct scn_image *out, struct scn_error *err);

#endif /* SCN_PNG_DECODE_H */
