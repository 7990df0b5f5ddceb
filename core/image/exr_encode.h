/* exr_encode.h -- RGBA images encoded as OpenEXR through OpenEXRCore, in
 * memory.
 *
 * Every float render writes an EXR, and loading OpenImageIO (image_oiio.so)
 * costs a process about 0.5 s of CPU in the dynamic linker before it
 * encodes a byte (docs/tradeoffs.md, "Start-up"). OpenEXRCore, OpenEXR 3's
 * C library (the one OpenImageIO's EXR writer sits on, through the C++
 * one), needs only libz and libc and loads in a fraction of a millisecond,
 * so image.c encodes .exr here, as it encodes .png through libpng
 * (png_encode.h). The file is the one image_oiio.cc wrote: one scanline
 * part, channels R, G, B, A as HALF, straight alpha as stored, 8-bit input
 * scaled by 1/255 first (OpenImageIO's uint8 -> float rule).
 */
#ifndef SCN_EXR_ENCODE_H
#define SCN_EXR_ENCODE_H

#include <stddef.h>

#include "error.h"
#include "image_buffer.h"

/* *bytes (malloc'd, the caller frees) holds *size bytes of a complete EXR
 * file. level as scn_encode_options says: -1 ZIP at OpenEXR's default zlib
 * level (what OpenImageIO wrote when asked for nothing), 0 none, 1 RLE,
 * 2..9 ZIP at that zlib level. No global state: safe from several threads
 * at once. -1 with "cannot encode: ..." on failure. */
int scn_exr_encode(const struct scn_image *img, int level, void **bytes, size_t *size,
                   struct scn_error *err);

#endif /* SCN_EXR_ENCODE_H */
