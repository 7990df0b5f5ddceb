/* png_encode.h -- RGBA images encoded as PNG through libpng, in memory.
 *
 * Every `scene render` writes a PNG, and OpenImageIO (image_oiio.so) costs
 * a process about 0.3 s of dynamic loading and 117 MB of its ~260 libraries
 * before it encodes a byte: more than the whole rest of a render. libpng
 * alone, the library OpenImageIO's own PNG writer calls, loads in a
 * millisecond, so image.c encodes .png here and keeps OpenImageIO for the
 * other formats. The pixels written are the same: 8-bit RGBA as stored
 * (straight alpha), float converted by the rule image.h states (clamp to
 * [0,1], round half up, NaN to 0).
 */
#ifndef SCN_PNG_ENCODE_H
#define SCN_PNG_ENCODE_H

#include <stddef.h>

#include "error.h"
#include "image_buffer.h"

/* *bytes (malloc'd, the caller frees) holds *size bytes of a complete PNG
 * file: 8-bit RGBA, non-interlaced. level: -1 the default, 0 (fastest) ..
 * 9 (smallest), as scn_encode_options says. Safe from several threads. */
int scn_png_encode(const struct scn_image *img, int level, void **bytes, size_t *size,
                   struct scn_error *err);

/* The encoder's choices: a libpng row filter set (PNG_FILTER_*), a zlib
 * strategy (Z_*) and level; scn_png_encode picks them per level, the
 * measurement (tools/png-levels) tries others. */
struct scn_png_choice {
    int filter, strategy, zlib_level;
};
int scn_png_encode_with(const struct scn_image *img, const struct scn_png_choice *c, void **bytes,
                        size_t *size, struct scn_error *err);

#endif /* SCN_PNG_ENCODE_H */
