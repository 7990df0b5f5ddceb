/* image_buffer.c -- see image_buffer.h. Plain C allocation: calloc, so
 * a new image is transparent black. */
#include "image_buffer.h"

#include <stdint.h>
#include <stdlib.h>

int scn_image_alloc(struct scn_image *img, int width, int height, bool is_float,
                    struct scn_error *err)
{
    if (!img)
        return scn_fail(err, "image: no image to allocate into");
    if (width < 1 || width > SCN_IMAGE_MAX_SIDE || height < 1 || height > SCN_IMAGE_MAX_SIDE)
        return scn_fail(err, "image size %dx%d is outside 1..%d", width, height,
                        SCN_IMAGE_MAX_SIDE);
    size_t elem = is_float ? sizeof(float) : sizeof(uint8_t);
    size_t pixels = (size_t)width * (size_t)height;
    if (pixels > SIZE_MAX / 4 / elem)
        return scn_fail(err, "image %dx%d does not fit in memory", width, height);
    void *mem = calloc(4 * pixels, elem);
    if (!mem)
        return scn_fail(err, "cannot allocate a %dx%d image (%zu MiB)", width, height,
                        (4 * pixels * elem) >> 20);
    *img = (struct scn_image){ .width = width, .height = height, .is_float = is_float };
    if (is_float)
        img->pixelsf = mem;
    else
        img->pixels8 = mem;
    return 0;
}

void scn_image_free(struct scn_image *img)
{
    if (!img)
        return;
    free(img->pixels8);
    free(img->pixelsf);
    *img = (struct scn_image){ 0 };
}
