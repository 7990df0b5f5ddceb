/* image_compare.c -- comparison, difference and side-by-side sheet of two
 * images, computed the way OpenImageIO 2.4's ImageBufAlgo computed them
 * for image.c until now, to the last bit (tests/unit/test_image_compare.c
 * runs both on many pairs). See image_compare.h. */
#include "image_compare.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "float_u8.h"

/* Pixels per partial sum: OpenImageIO sums each run of 4096 pixels on its
 * own before adding it to the total (to limit cancellation), and a double
 * sum depends on that order, so the same grouping is kept here. */
#define COMPARE_BATCH 4096

/* OpenImageIO reads an 8-bit level k as (float)k * (1.0f / 255): float
 * arithmetic, not k / 255.0 rounded to float (they differ for some k). */
static float level_to_float(uint8_t k)
{
    return (float)k * (1.0f / 255.0f);
}

static void fill_level_table(float table[256])
{
    for (int k = 0; k < 256; k++)
        table[k] = level_to_float((uint8_t)k);
}

static float channel(const struct scn_image *img, const float *levels, size_t i)
{
    return img->is_float ? img->pixelsf[i] : levels[img->pixels8[i]];
}

/* std::max(x, y) is (x < y) ? y : x: with a NaN it keeps the first
 * argument unless the comparison holds, and fmaxf would not. */
static float max_like_std(float x, float y)
{
    return x < y ? y : x;
}

struct compare_state {
    struct scn_image_module_compare *out;
    float maxval;        /* the PSNR's peak: 1, or the largest value seen */
    double batch_error, batch_sqr_error;
    float fail_t, warn_t;
};

/* One channel of one pixel, as OpenImageIO's compare_value does it:
 * - a NaN or Inf on either side that matches the other side's kind (NaN
 *   against NaN, Inf against Inf of either sign) is no error at all;
 * - a mismatched one, while the max error is still finite, makes the max
 *   error infinite at this pixel and is otherwise ignored (no sum, no
 *   count);
 * - once the max error is not finite, a mismatched one falls through and
 *   is summed and counted like any value (its NaN or Inf difference then
 *   poisons the sums);
 * - the max error is replaced when !(f <= max), so a NaN difference
 *   replaces it (and, being NaN, is replaced by the next value); but the
 *   thresholds are tested as f > t, so a NaN difference counts neither as
 *   a warning nor as a failure (OpenImageIO 2.4.7, checked against it by
 *   the unit test). */
static void compare_value(struct compare_state *s, int x, int y, float av, float bv, bool *warned,
                          bool *failed)
{
    struct scn_image_module_compare *r = s->out;
    if (!isfinite(av) || !isfinite(bv)) {
        if ((isnan(av) != 0) == (isnan(bv) != 0) && (isinf(av) != 0) == (isinf(bv) != 0))
            return;
        if (isfinite(r->max_error)) {
            r->max_error = (double)INFINITY;
            r->max_x = x;
            r->max_y = y;
            return;
        }
    }
    s->maxval = max_like_std(s->maxval, max_like_std(av, bv));
    /* The difference is taken in float, then widened. */
    double f = (double)fabsf(av - bv);
    s->batch_error += f;
    s->batch_sqr_error += f * f;
    if (!(f <= r->max_error)) {
        r->max_error = f;
        r->max_x = x;
        r->max_y = y;
    }
    if (!*warned && f > s->warn_t) {
        r->nwarn++;
        *warned = true;
    }
    if (!*failed && f > s->fail_t) {
        r->nfail++;
        *failed = true;
    }
}

void scn_compare_pixels(const struct scn_image *a, const struct scn_image *b,
                        double fail_threshold, double warn_threshold,
                        struct scn_image_module_compare *out)
{
    float levels[256];
    fill_level_table(levels);
    *out = (struct scn_image_module_compare){ 0 };
    struct compare_state s = {
        .out = out,
        .maxval = 1.0f,
        /* The thresholds reach OpenImageIO as float. */
        .fail_t = (float)fail_threshold,
        .warn_t = (float)warn_threshold,
    };
    size_t pixels = (size_t)a->width * (size_t)a->height;
    double total_error = 0.0, total_sqr_error = 0.0;
    /* Scan order: rows top to bottom, each left to right. */
    size_t p = 0;
    while (p < pixels) {
        s.batch_error = 0.0;
        s.batch_sqr_error = 0.0;
        for (int i = 0; i < COMPARE_BATCH && p < pixels; i++, p++) {
            int x = (int)(p % (size_t)a->width), y = (int)(p / (size_t)a->width);
            bool warned = false, failed = false;
            for (int c = 0; c < 4; c++)
                compare_value(&s, x, y, channel(a, levels, 4 * p + c), channel(b, levels, 4 * p + c),
                              &warned, &failed);
        }
        total_error += s.batch_error;
        total_sqr_error += s.batch_sqr_error;
    }
    double values = (double)(4 * pixels);
    out->mean_error = total_error / values;
    out->rms_error = sqrt(total_sqr_error / values);
    out->psnr = 20.0 * log10((double)s.maxval / out->rms_error);
}

/* OpenImageIO's clamp: a NaN becomes the low bound. */
static float clamp_like_oiio(float v, float lo, float hi)
{
    if (!(lo <= v))
        v = lo;
    if (v > hi)
        v = hi;
    return v;
}

void scn_difference_pixels(const struct scn_image *a, const struct scn_image *b, double gain,
                           struct scn_image *out)
{
    float levels[256];
    fill_level_table(levels);
    float g = (float)gain;
    size_t n = 4 * (size_t)a->width * (size_t)a->height;
    for (size_t i = 0; i < n; i++) {
        float v;
        if (i % 4 == 3) {
            v = 1.0f; /* opaque: a transparent difference would hide in viewers */
        } else {
            /* absdiff, mul and clamp were three float passes: same rounding. */
            float d = fabsf(channel(a, levels, i) - channel(b, levels, i));
            v = clamp_like_oiio(d * g, 0.0f, 1.0f);
        }
        if (out->is_float)
            out->pixelsf[i] = v;
        else
            out->pixels8[i] = scn_float_to_u8(v);
    }
}

void scn_side_by_side_pixels(const struct scn_image *images, int count, struct scn_image *out)
{
    float levels[256];
    fill_level_table(levels);
    size_t n = 4 * (size_t)out->width * (size_t)out->height;
    for (size_t i = 0; i < n; i++) {
        bool alpha = i % 4 == 3;
        if (out->is_float)
            out->pixelsf[i] = alpha ? 1.0f : 0.0f;
        else
            out->pixels8[i] = alpha ? 255 : 0;
    }
    size_t x0 = 0;
    for (int k = 0; k < count; k++) {
        const struct scn_image *src = &images[k];
        size_t row = 4 * (size_t)src->width;
        for (int y = 0; y < src->height; y++) {
            size_t from = (size_t)y * row, to = 4 * ((size_t)y * (size_t)out->width + x0);
            if (!out->is_float)
                memcpy(out->pixels8 + to, src->pixels8 + from, row);
            else if (src->is_float)
                memcpy(out->pixelsf + to, src->pixelsf + from, row * sizeof(float));
            else
                for (size_t i = 0; i < row; i++)
                    out->pixelsf[to + i] = levels[src->pixels8[from + i]];
        }
        x0 += (size_t)src->width;
    }
}
