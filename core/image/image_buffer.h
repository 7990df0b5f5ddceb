/* image_buffer.h -- an image in memory: the type every image file,
 * codec, generator and texture shares, and its allocation. Below the
 * codecs (png_*.c, exr_*.c), the image module and the dispatcher
 * (image.c) that calls them, so that each of those depends on it and none
 * on another.
 *
 * Memory layout: rows top first (as in files), RGBA, either 8-bit or 32-bit
 * float, linear values. Texture coordinate v = 0 is the bottom row, so the
 * row for v is (height - 1) - floor(v * height).
 */
#ifndef SCN_IMAGE_BUFFER_H
#define SCN_IMAGE_BUFFER_H

#include <stdbool.h>
#include <stdint.h>

#include "error.h"

struct scn_image {
    int width, height;   /* pixels */
    bool is_float;       /* float32 RGBA when true, else uint8 RGBA */
    uint8_t *pixels8;    /* 4 * width * height, or NULL */
    float *pixelsf;      /* 4 * width * height, or NULL */
};

/* The largest width or height anything here allocates, reads or makes. */
#define SCN_IMAGE_MAX_SIDE 16384

/* Zeroed pixels; width and height in [1, SCN_IMAGE_MAX_SIDE]. */
int scn_image_alloc(struct scn_image *img, int width, int height, bool is_float,
                    struct scn_error *err);
void scn_image_free(struct scn_image *img);

#endif /* SCN_IMAGE_BUFFER_H */
