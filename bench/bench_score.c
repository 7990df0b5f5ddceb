/* bench_score.c -- image error figures, the Pareto front and the analytic
 * predictions of the speed/accuracy sweep (bench_score.h). */
#include "bench_score.h"

#include <math.h>
#include <stdlib.h>

#include "libscene.h"

#define PI 3.14159265358979323846

/* Channel c of pixel i as displayed: in [0, 1], NaN as 0 (what a PNG of
 * it would hold). */
static double channel(const struct scn_image *img, size_t i, int c)
{
    if (!img->is_float)
        return img->pixels8[4 * i + (size_t)c] / 255.0;
    double v = img->pixelsf[4 * i + (size_t)c];
    if (!(v > 0.0))
        return 0.0; /* negative or NaN */
    return v < 1.0 ? v : 1.0;
}

/* The k-th smallest of v[0..n) (0-based), reordering v: Hoare's selection
 * with a middle pivot, linear on average and on the sorted or constant
 * arrays error images mostly are. Values must not be NaN. */
static float select_kth(float *v, long n, long k)
{
    long lo = 0, hi = n - 1;
    while (lo < hi) {
        float pivot = v[lo + (hi - lo) / 2];
        long i = lo, j = hi;
        while (i <= j) {
            while (v[i] < pivot)
                i++;
            while (v[j] > pivot)
                j--;
            if (i <= j) {
                float t = v[i];
                v[i++] = v[j];
                v[j--] = t;
            }
        }
        /* Now v[lo..j] <= pivot <= v[i..hi] and v[j+1..i-1] == pivot. */
        if (k <= j)
            hi = j;
        else if (k >= i)
            lo = i;
        else
            return v[k];
    }
    return v[k];
}

int bench_score_image(const struct scn_image *reference, const struct scn_image *image,
                    struct bench_score *out, struct scn_error *err)
{
    if (!reference || !image || !out)
        return scn_fail(err, "score: invalid arguments");
    if (reference->width != image->width || reference->height != image->height)
        return scn_fail(err, "score: the image is %dx%d, the reference %dx%d", image->width,
                        image->height, reference->width, reference->height);
    if (reference->width < 1 || reference->height < 1 ||
        reference->width > SCN_IMAGE_MAX_SIDE || reference->height > SCN_IMAGE_MAX_SIDE)
        return scn_fail(err, "score: bad image size %dx%d", reference->width,
                        reference->height);
    if ((reference->is_float ? !reference->pixelsf : !reference->pixels8) ||
        (image->is_float ? !image->pixelsf : !image->pixels8))
        return scn_fail(err, "score: an image has no pixels");
    /* Both sides are at most SCN_IMAGE_MAX_SIDE (2^14), so n fits in 2^28. */
    size_t n = (size_t)reference->width * (size_t)reference->height;
    float *worst = malloc(n * sizeof *worst);
    if (!worst)
        return scn_fail(err, "score: out of memory for %zu pixels", n);
    double sum_sq = 0.0, sum_abs = 0.0, max_abs = 0.0;
    size_t over = 0;
    const double threshold = BENCH_SCORE_OVER_THRESHOLD / 255.0 + 1e-6;
    for (size_t i = 0; i < n; i++) {
        double pixel_max = 0.0;
        for (int c = 0; c < 3; c++) {
            double d = fabs(channel(image, i, c) - channel(reference, i, c));
            sum_sq += d * d;
            sum_abs += d;
            if (d > pixel_max)
                pixel_max = d;
        }
        if (pixel_max > max_abs)
            max_abs = pixel_max;
        over += pixel_max > threshold;
        worst[i] = (float)(pixel_max * 255.0);
    }
    double samples = 3.0 * (double)n;
    struct bench_score s;
    s.rmse = sqrt(sum_sq / samples) * 255.0;
    s.psnr = s.rmse > 0.0 ? 20.0 * log10(255.0 / s.rmse) : INFINITY;
    s.mean_abs = sum_abs / samples * 255.0;
    s.max_abs = max_abs * 255.0;
    s.pct_over_3 = 100.0 * (double)over / (double)n;
    /* Nearest rank: the smallest value with at least 99% of pixels at or
     * below it, the ceil(0.99 n)-th. */
    size_t rank = (size_t)ceil(0.99 * (double)n);
    if (rank < 1)
        rank = 1;
    s.p99_abs = select_kth(worst, (long)n, (long)rank - 1);
    free(worst);
    *out = s;
    return 0;
}

int bench_pareto_mark(const double *cost, const double *error, int n, bool *on_front)
{
    if (n < 0 || (n > 0 && (!cost || !error || !on_front)))
        return -1;
    for (int i = 0; i < n; i++) {
        bool front = !isnan(cost[i]) && !isnan(error[i]);
        for (int j = 0; j < n && front; j++) {
            if (j == i || isnan(cost[j]) || isnan(error[j]))
                continue;
            if (cost[j] < cost[i] && error[j] < error[i])
                front = false;
        }
        on_front[i] = front;
    }
    return 0;
}

double bench_chordal_error(double radius, int n)
{
    if (!(radius >= 0.0) || n < 3)
        return NAN;
    /* 1 - cos x = 2 sin^2(x / 2), without the cancellation for large n. */
    double s = sin(PI / (2.0 * n));
    return 2.0 * radius * s * s;
}

double bench_silhouette_pixels_per_unit(double radius, double distance, double fov_degrees,
                                      int height)
{
    if (!(radius > 0.0) || !(distance > radius) || !isfinite(distance) ||
        !(fov_degrees > 0.0 && fov_degrees < 180.0) || height < 1)
        return NAN;
    double f = 0.5 * height / tan(0.5 * fov_degrees * PI / 180.0);
    double s = sqrt((distance - radius) * (distance + radius));
    return f * distance * distance / (s * s * s);
}

static double schlick_error(double n1, double n2, double r0, double degrees)
{
    double c = cos(degrees * PI / 180.0);
    return fabs(scn_schlick(r0, c) - scn_fresnel_exact(n1, n2, c));
}

int bench_schlick_worst_error(double n1, double n2, int steps, double *max_error,
                            double *angle_degrees)
{
    if (!(n1 > 0.0) || !(n2 > 0.0) || !isfinite(n1) || !isfinite(n2) || steps < 2 ||
        steps > 100000000 || !max_error || !angle_degrees)
        return -1;
    double r0 = scn_fresnel_r0(n1, n2);
    double best = -1.0, best_angle = 0.0, step = 90.0 / (steps - 1);
    for (int i = 0; i < steps; i++) {
        double a = i * step;
        double e = schlick_error(n1, n2, r0, a);
        if (e > best) {
            best = e;
            best_angle = a;
        }
    }
    /* Refine: a finer scan around the coarse maximum, repeatedly. */
    for (int round = 0; round < 4; round++) {
        double lo = fmax(0.0, best_angle - step), hi = fmin(90.0, best_angle + step);
        step = (hi - lo) / 100.0;
        for (int i = 0; i <= 100; i++) {
            double a = lo + i * step;
            double e = schlick_error(n1, n2, r0, a);
            if (e > best) {
                best = e;
                best_angle = a;
            }
        }
    }
    *max_error = best;
    *angle_degrees = best_angle;
    return 0;
}
