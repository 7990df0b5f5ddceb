/* image_compare.h -- the pixel arithmetic of comparing two images, in C:
 * the numbers OpenImageIO's ImageBufAlgo::compare gives, the amplified
 * difference image and the side-by-side sheet, so that `scene compare` of
 * two PNGs never loads image_oiio.so (its libraries cost more than the
 * comparison). image.c validates every argument first: these assume
 * images of equal size (compare, difference), 1 <= width, height, pixel
 * pointers that match is_float, and outputs already allocated. */
#ifndef SCN_IMAGE_COMPARE_H
#define SCN_IMAGE_COMPARE_H

#include "image_buffer.h"
#include "image_module.h"

/* ImageBufAlgo::compare(a, b, (float)fail_threshold, (float)warn_threshold)
 * on two 4-channel images, field for field. */
void scn_compare_pixels(const struct scn_image *a, const struct scn_image *b,
                        double fail_threshold, double warn_threshold,
                        struct scn_image_module_compare *out);

/* out (a's size; float, or 8-bit only when both inputs are) gets
 * clamp(|a - b| * (float)gain, 0, 1) with alpha 1, as absdiff, mul, clamp
 * and fill in OpenImageIO gave it. */
void scn_difference_pixels(const struct scn_image *a, const struct scn_image *b, double gain,
                           struct scn_image *out);

/* out (the sum of the widths by the largest height) gets the images pasted
 * left to right, top-aligned, opaque black elsewhere. */
void scn_side_by_side_pixels(const struct scn_image *images, int count, struct scn_image *out);

#endif /* SCN_IMAGE_COMPARE_H */
