/* test_image_compare.c -- the comparison, difference and side-by-side
 * sheet computed in the core (image_compare.c) give exactly what
 * OpenImageIO's ImageBufAlgo gave through image_oiio.so: every field of
 * the comparison (max error and its first position, mean, RMSE, PSNR,
 * nwarn, nfail) and every byte of the difference and of the sheet, on many
 * generated pairs: random 8-bit and float, HDR and negative values, NaN and
 * Inf on either side, identical images, one-pixel differences, mixed 8-bit
 * and float, sizes across the 4096-pixel summing batch, thresholds on and
 * beside the differences present. Also: none of it loads the module.
 *
 * The OpenImageIO side calls image_oiio.so's compare(), difference() and
 * side_by_side() directly (from SCENE_MODULE_DIR), the entries image.c
 * used before; they stay in the module as this test's oracle.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image.h"
#include "image_compare.h"
#include "image_module.h"
#include "oiio_oracle.h"


/* --- generated images ---------------------------------------------------- */

static uint64_t rng_state = 0x9e3779b97f4a7c15ull;

static uint32_t rnd(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (uint32_t)(rng_state >> 16);
}

static float rnd_unit(void)
{
    return (float)(rnd() & 0xffffff) / (float)0xffffff;
}

static struct scn_image make(int w, int h, bool is_float)
{
    struct scn_image img;
    struct scn_error err = {{0}};
    if (scn_image_alloc(&img, w, h, is_float, &err) != 0)
        fail_msg("alloc: %s", err.message);
    return img;
}

static size_t values(const struct scn_image *img)
{
    return 4 * (size_t)img->width * (size_t)img->height;
}

static struct scn_image copy_of(const struct scn_image *src)
{
    struct scn_image img = make(src->width, src->height, src->is_float);
    if (src->is_float)
        memcpy(img.pixelsf, src->pixelsf, values(src) * sizeof(float));
    else
        memcpy(img.pixels8, src->pixels8, values(src));
    return img;
}

static void fill_random(struct scn_image *img, float lo, float hi)
{
    for (size_t i = 0; i < values(img); i++) {
        if (img->is_float)
            img->pixelsf[i] = lo + (hi - lo) * rnd_unit();
        else
            img->pixels8[i] = (uint8_t)(rnd() & 255);
    }
}

/* Nudge a fraction (per 1024) of b's values by up to `levels` 8-bit levels
 * (or that much in float). */
static void perturb(struct scn_image *img, unsigned per_1024, int levels)
{
    for (size_t i = 0; i < values(img); i++) {
        if ((rnd() & 1023) >= per_1024)
            continue;
        int d = (int)(rnd() % (unsigned)(2 * levels + 1)) - levels;
        if (img->is_float) {
            img->pixelsf[i] += (float)d / 255.0f;
        } else {
            int v = img->pixels8[i] + d;
            img->pixels8[i] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
        }
    }
}

static const float special[] = { NAN, -NAN, INFINITY, -INFINITY };

static void sprinkle_specials(struct scn_image *img, unsigned per_1024)
{
    for (size_t i = 0; i < values(img); i++)
        if ((rnd() & 1023) < per_1024)
            img->pixelsf[i] = special[rnd() % 4];
}

/* --- equality ------------------------------------------------------------- */

static bool same_double(double x, double y)
{
    if (isnan(x) || isnan(y))
        return isnan(x) && isnan(y);
    return x == y && signbit(x) == signbit(y);
}

static int pairs_checked;

static void check_compare(const struct scn_image *a, const struct scn_image *b, double fail_t,
                          double warn_t, const char *what)
{
    struct scn_image_module_compare mine, theirs;
    struct scn_error err = {{0}};
    memset(&theirs, 0, sizeof theirs);
    if (oiio_oracle()->compare(a, b, fail_t, warn_t, &theirs, &err) != 0)
        fail_msg("%s: OpenImageIO compare: %s", what, err.message);
    scn_compare_pixels(a, b, fail_t, warn_t, &mine);
    if (!same_double(mine.max_error, theirs.max_error) || mine.max_x != theirs.max_x ||
        mine.max_y != theirs.max_y || !same_double(mine.mean_error, theirs.mean_error) ||
        !same_double(mine.rms_error, theirs.rms_error) || !same_double(mine.psnr, theirs.psnr) ||
        mine.nwarn != theirs.nwarn || mine.nfail != theirs.nfail)
        fail_msg("%s (fail %.17g, warn %.17g): core max %.17g at (%d,%d) mean %.17g rms %.17g "
                 "psnr %.17g warn %lld fail %lld; OpenImageIO max %.17g at (%d,%d) mean %.17g "
                 "rms %.17g psnr %.17g warn %lld fail %lld",
                 what, fail_t, warn_t, mine.max_error, mine.max_x, mine.max_y, mine.mean_error,
                 mine.rms_error, mine.psnr, mine.nwarn, mine.nfail, theirs.max_error,
                 theirs.max_x, theirs.max_y, theirs.mean_error, theirs.rms_error, theirs.psnr,
                 theirs.nwarn, theirs.nfail);
    pairs_checked++;
}

static void check_difference(const struct scn_image *a, const struct scn_image *b, double gain,
                             const char *what)
{
    bool is_float = a->is_float || b->is_float;
    struct scn_image mine = make(a->width, a->height, is_float);
    struct scn_image theirs = make(a->width, a->height, is_float);
    struct scn_error err = {{0}};
    if (oiio_oracle()->difference(a, b, gain, &theirs, &err) != 0)
        fail_msg("%s: OpenImageIO difference: %s", what, err.message);
    scn_difference_pixels(a, b, gain, &mine);
    size_t bytes = values(a) * (is_float ? sizeof(float) : 1);
    const void *pm = is_float ? (const void *)mine.pixelsf : mine.pixels8;
    const void *pt = is_float ? (const void *)theirs.pixelsf : theirs.pixels8;
    if (memcmp(pm, pt, bytes) != 0) {
        for (size_t i = 0; i < values(a); i++) {
            double vm = is_float ? mine.pixelsf[i] : mine.pixels8[i];
            double vt = is_float ? theirs.pixelsf[i] : theirs.pixels8[i];
            if (memcmp(is_float ? (const void *)&mine.pixelsf[i] : &mine.pixels8[i],
                       is_float ? (const void *)&theirs.pixelsf[i] : &theirs.pixels8[i],
                       is_float ? sizeof(float) : 1) != 0)
                fail_msg("%s: difference (gain %g) value %zu: core %.9g, OpenImageIO %.9g", what,
                         gain, i, vm, vt);
        }
    }
    scn_image_free(&mine);
    scn_image_free(&theirs);
}

/* Every threshold worth trying on this pair: fixed ones, the effective
 * ones scn_image_compare makes, and the pair's own differences (exactly,
 * and one float step either side). */
static void check_pair(const struct scn_image *a, const struct scn_image *b, const char *what)
{
    static const double fixed[] = { 0.0, 1.0 / 255, 3.0 / 255, 3.5 / 255, 32.0 / 255,
                                    32.5 / 255, 1e-6, 0.5, 1.0, 2.0 };
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++)
        check_compare(a, b, fixed[i], fixed[sizeof fixed / sizeof fixed[0] - 1 - i], what);
    /* Differences present in the pair, as thresholds. */
    size_t n = values(a);
    for (int k = 0; k < 6; k++) {
        size_t i = rnd() % n;
        float av = a->is_float ? a->pixelsf[i] : (float)a->pixels8[i] * (1.0f / 255.0f);
        float bv = b->is_float ? b->pixelsf[i] : (float)b->pixels8[i] * (1.0f / 255.0f);
        float d = fabsf(av - bv);
        if (!isfinite(d))
            continue;
        check_compare(a, b, d, d, what);
        check_compare(a, b, nextafterf(d, 0.0f), nextafterf(d, INFINITY), what);
        check_compare(a, b, nextafterf(d, INFINITY), nextafterf(d, 0.0f), what);
    }
    check_difference(a, b, 8.0, what);
    check_difference(a, b, 1.0, what);
    check_difference(a, b, 255.0, what);
}

/* --- tests ---------------------------------------------------------------- */

/* What scene compare calls: no module. */
static void test_compare_loads_no_openimageio(void **state)
{
    (void)state;
    struct scn_image a = make(9, 7, false), b = make(9, 7, true);
    fill_random(&a, 0, 1);
    fill_random(&b, 0, 1);
    struct scn_compare_result r;
    struct scn_error err = {{0}};
    assert_int_equal(scn_image_compare(&a, &b, NULL, &r, &err), 0);
    struct scn_image d, s;
    assert_int_equal(scn_image_difference(&a, &b, 8.0, &d, &err), 0);
    struct scn_image parts[3] = { a, b, d };
    assert_int_equal(scn_image_side_by_side(parts, 3, &s, &err), 0);
    assert_false(scn_image_module_loaded());
    scn_image_free(&s);
    scn_image_free(&d);
    scn_image_free(&a);
    scn_image_free(&b);
}

static const int sizes[][2] = { { 1, 1 }, { 3, 2 }, { 64, 64 }, { 97, 61 }, { 128, 80 }, { 200, 41 } };
#define NSIZES ((int)(sizeof sizes / sizeof sizes[0]))

static void test_random_8bit(void **state)
{
    oiio_oracle_required();
    (void)state;
    for (int s = 0; s < NSIZES; s++)
        for (int round = 0; round < 3; round++) {
            struct scn_image a = make(sizes[s][0], sizes[s][1], false);
            fill_random(&a, 0, 1);
            struct scn_image b = copy_of(&a);
            perturb(&b, round == 0 ? 1024 : round == 1 ? 40 : 2, round == 0 ? 255 : 5);
            check_pair(&a, &b, "8-bit");
            struct scn_image c = make(sizes[s][0], sizes[s][1], false);
            fill_random(&c, 0, 1);
            check_pair(&a, &c, "8-bit, unrelated");
            scn_image_free(&a);
            scn_image_free(&b);
            scn_image_free(&c);
        }
}

static void test_random_float(void **state)
{
    oiio_oracle_required();
    (void)state;
    static const float range[][2] = { { 0, 1 }, { -0.5f, 4 }, { 0, 1000 } };
    for (int s = 0; s < NSIZES; s++)
        for (int r = 0; r < 3; r++) {
            struct scn_image a = make(sizes[s][0], sizes[s][1], true);
            fill_random(&a, range[r][0], range[r][1]);
            struct scn_image b = copy_of(&a);
            perturb(&b, 30, 6);
            check_pair(&a, &b, "float");
            struct scn_image c = make(sizes[s][0], sizes[s][1], true);
            fill_random(&c, range[r][0], range[r][1]);
            check_pair(&a, &c, "float, unrelated");
            scn_image_free(&a);
            scn_image_free(&b);
            scn_image_free(&c);
        }
}

static void test_mixed_8bit_and_float(void **state)
{
    oiio_oracle_required();
    (void)state;
    for (int s = 0; s < NSIZES; s++) {
        struct scn_image a = make(sizes[s][0], sizes[s][1], false);
        fill_random(&a, 0, 1);
        struct scn_image f = make(sizes[s][0], sizes[s][1], true);
        /* The same levels as float, as the PNG reader gives them, then nudged. */
        for (size_t i = 0; i < values(&a); i++)
            f.pixelsf[i] = (float)a.pixels8[i] / 255.0f;
        check_pair(&a, &f, "8-bit against its float levels");
        perturb(&f, 60, 4);
        check_pair(&a, &f, "8-bit against float");
        check_pair(&f, &a, "float against 8-bit");
        scn_image_free(&a);
        scn_image_free(&f);
    }
}

static void test_nan_and_inf(void **state)
{
    oiio_oracle_required();
    (void)state;
    for (int s = 0; s < NSIZES; s++)
        for (unsigned density = 1; density <= 64; density *= 4) {
            struct scn_image a = make(sizes[s][0], sizes[s][1], true);
            fill_random(&a, 0, 1);
            struct scn_image b = copy_of(&a);
            perturb(&b, 50, 3);
            sprinkle_specials(&a, density);
            check_pair(&a, &b, "NaN/Inf in the first");
            check_pair(&b, &a, "NaN/Inf in the second");
            sprinkle_specials(&b, density);
            check_pair(&a, &b, "NaN/Inf in both");
            /* The same specials on both sides: they match. */
            struct scn_image c = copy_of(&a);
            check_pair(&a, &c, "the same NaN/Inf");
            perturb(&c, 100, 2);
            check_pair(&a, &c, "the same NaN/Inf, values nudged");
            scn_image_free(&a);
            scn_image_free(&b);
            scn_image_free(&c);
        }
    /* Hand-made: NaN vs NaN, +Inf vs -Inf, NaN vs Inf, NaN vs finite, then
     * finite differences after the max error became infinite or NaN. */
    static const float firsts[] = { NAN, INFINITY, NAN, NAN, 0.5f, INFINITY, 0.25f };
    static const float seconds[] = { NAN, -INFINITY, INFINITY, 0.5f, NAN, 0.0f, 0.75f };
    int n = (int)(sizeof firsts / sizeof firsts[0]);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            struct scn_image a = make(3, 2, true), b = make(3, 2, true);
            fill_random(&a, 0, 1);
            struct scn_image c = copy_of(&a);
            scn_image_free(&b);
            b = c;
            a.pixelsf[1] = firsts[i];
            b.pixelsf[1] = seconds[i];
            a.pixelsf[9] = firsts[j];
            b.pixelsf[9] = seconds[j];
            b.pixelsf[17] += 0.125f;
            check_pair(&a, &b, "hand-made NaN/Inf");
            scn_image_free(&a);
            scn_image_free(&b);
        }
}

static void test_identical_and_one_pixel(void **state)
{
    oiio_oracle_required();
    (void)state;
    for (int s = 0; s < NSIZES; s++)
        for (int is_float = 0; is_float < 2; is_float++) {
            struct scn_image a = make(sizes[s][0], sizes[s][1], is_float);
            fill_random(&a, 0, 1);
            struct scn_image b = copy_of(&a);
            check_pair(&a, &b, "identical");
            /* One value off, at the first, the last and a random place, by
             * 1, 3, 4, 32 and 33 levels. */
            static const int levels[] = { 1, 3, 4, 32, 33 };
            size_t n = values(&a);
            size_t where[] = { 0, n - 1, rnd() % n };
            for (int w = 0; w < 3; w++)
                for (int l = 0; l < 5; l++) {
                    struct scn_image c = copy_of(&a);
                    size_t i = where[w];
                    if (is_float)
                        c.pixelsf[i] += (float)levels[l] / 255.0f;
                    else
                        c.pixels8[i] = (uint8_t)((c.pixels8[i] + levels[l]) & 255);
                    check_pair(&a, &c, "one value off");
                    scn_image_free(&c);
                }
            /* Two pixels with the same largest difference: the first wins. */
            struct scn_image d = copy_of(&a);
            if (is_float) {
                d.pixelsf[0] = a.pixelsf[0] + 0.5f;
                d.pixelsf[n - 2] = a.pixelsf[n - 2] + 0.5f;
            } else {
                d.pixels8[0] = (uint8_t)(a.pixels8[0] ^ 0x80);
                d.pixels8[n - 2] = (uint8_t)(a.pixels8[n - 2] ^ 0x80);
            }
            check_pair(&a, &d, "two equal maxima");
            scn_image_free(&d);
            scn_image_free(&a);
            scn_image_free(&b);
        }
}

/* The public thresholds as scn_image_compare moves them, on pairs whose
 * differences sit exactly on whole levels. */
static void test_policy_thresholds(void **state)
{
    oiio_oracle_required();
    (void)state;
    for (int k = 0; k <= 40; k++) {
        struct scn_image a = make(16, 16, false);
        fill_random(&a, 0, 1);
        struct scn_image b = copy_of(&a);
        for (size_t i = 0; i < values(&a); i += 3)
            b.pixels8[i] = (uint8_t)(a.pixels8[i] < 128 ? a.pixels8[i] + k : a.pixels8[i] - k);
        double t = k / 255.0;
        double both = (floor(t * 255.0 + 1e-6) + 0.5) / 255.0;
        check_compare(&a, &b, t, t, "levels");
        check_compare(&a, &b, both, both, "levels, moved threshold");
        check_compare(&a, &b, t + 1e-6, t + 1e-6, "levels, float tolerance");
        scn_image_free(&a);
        scn_image_free(&b);
    }
}

static void test_side_by_side(void **state)
{
    oiio_oracle_required();
    (void)state;
    static const int dims[][2] = { { 5, 3 }, { 7, 9 }, { 1, 1 }, { 40, 12 } };
    for (int mask = 0; mask < 16; mask++) {
        struct scn_image in[4];
        long width = 0;
        int height = 0;
        bool any_float = false;
        for (int i = 0; i < 4; i++) {
            in[i] = make(dims[i][0], dims[i][1], (mask >> i) & 1);
            fill_random(&in[i], -0.5f, 2.0f);
            if (in[i].is_float)
                sprinkle_specials(&in[i], 20);
            width += in[i].width;
            height = in[i].height > height ? in[i].height : height;
            any_float |= in[i].is_float;
        }
        for (int count = 1; count <= 4; count++) {
            struct scn_image mine = make((int)width, height, any_float);
            struct scn_image theirs = make((int)width, height, any_float);
            struct scn_error err = {{0}};
            if (oiio_oracle()->side_by_side(in, 4, &theirs, &err) != 0)
                fail_msg("OpenImageIO side by side: %s", err.message);
            scn_side_by_side_pixels(in, 4, &mine);
            size_t bytes = values(&mine) * (any_float ? sizeof(float) : 1);
            assert_memory_equal(any_float ? (void *)mine.pixelsf : (void *)mine.pixels8,
                                any_float ? (void *)theirs.pixelsf : (void *)theirs.pixels8,
                                bytes);
            scn_image_free(&mine);
            scn_image_free(&theirs);
        }
        for (int i = 0; i < 4; i++)
            scn_image_free(&in[i]);
    }
}

static int report(void **state)
{
    (void)state;
    printf("# %d comparisons equal to OpenImageIO's, field for field\n", pairs_checked);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_compare_loads_no_openimageio),
        cmocka_unit_test(test_random_8bit),
        cmocka_unit_test(test_random_float),
        cmocka_unit_test(test_mixed_8bit_and_float),
        cmocka_unit_test(test_nan_and_inf),
        cmocka_unit_test(test_identical_and_one_pixel),
        cmocka_unit_test(test_policy_thresholds),
        cmocka_unit_test(test_side_by_side),
    };
    return cmocka_run_group_tests(tests, NULL, report);
}
