/* float_u8.h -- the float to 8-bit rule image.h promises every writer:
 * clamp to [0,1], round half up, NaN to 0. One definition for both PNG
 * writers (png_encode.c, and image_oiio.cc for the formats OpenImageIO
 * writes), so the bytes of a file never depend on which one wrote it. C
 * and C++. */
#ifndef SCN_FLOAT_U8_H
#define SCN_FLOAT_U8_H

#include <stdint.h>

static inline uint8_t scn_float_to_u8(float v)
{
    if (!(v > 0.0f))
        return 0;
    if (v >= 1.0f)
        return 255;
    return (uint8_t)(v * 255.0f + 0.5f);
}

#endif /* SCN_FLOAT_U8_H */
