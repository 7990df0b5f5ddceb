/* bench_score.h -- the arithmetic of the speed/accuracy sweep: an image's
 * error against a reference, the Pareto front of (time, error) pairs, and
 * the analytic predictions the measured errors are set beside.
 *
 * Nothing here touches GL or files; `scene bench --sweep` (bench_sweep.c)
 * feeds it rendered frames and timings.
 */
#ifndef BENCH_SCORE_H
#define BENCH_SCORE_H

#include <stdbool.h>

#include "libscene.h"

/* An image's error against a reference, over the R, G and B channels (alpha
 * is 1 in both and would only dilute the figures). Both images are taken as
 * they would be displayed: float values clamped to [0, 1], 8-bit ones
 * divided by 255, so a reference brighter than white (a specular highlight
 * above 1) does not count against an 8-bit frame that saturates. Every
 * figure but psnr and pct_over_3 is in 1/255 units. */
struct bench_score {
    double rmse;       /* root mean square channel difference */
    double psnr;       /* 20 log10(255 / rmse) dB; INFINITY when rmse is 0 */
    double mean_abs;   /* mean absolute channel difference */
    double p99_abs;    /* 99th percentile (nearest rank) of each pixel's
                        * largest channel difference */
    double max_abs;    /* the largest channel difference */
    double pct_over_3; /* percent of pixels with a channel more than 3/255 off
                        * (a difference within 1e-6 of 3/255 is not over) */
};

/* The threshold of pct_over_3, in 1/255 units. */
#define BENCH_SCORE_OVER_THRESHOLD 3.0

/* Score `image` against `reference`: same width and height (either may be
 * 8-bit or float). On failure returns -1 and *out is untouched. */
int bench_score_image(const struct scn_image *reference, const struct scn_image *image,
                    struct bench_score *out, struct scn_error *err);

/* Mark the Pareto front of n (cost, error) pairs, lower being better in
 * both: on_front[i] is true unless some other pair j dominates i, that is
 * is both cheaper and more accurate: cost[j] < cost[i] and error[j] <
 * error[i]. Ties do not dominate: of two rows with the same error (the same
 * picture, say) the slower stays on the front too, so timing noise between
 * equal pictures cannot knock either off. A pair with a NaN is never on the
 * front and dominates nothing. n may be 0; n < 0 or NULL arrays with n > 0
 * return -1. */
int bench_pareto_mark(const double *cost, const double *error, int n, bool *on_front);

/* The chordal error (sagitta) of a circle of radius r drawn with n
 * segments: r (1 - cos(pi / n)), the largest distance between an edge of
 * the regular n-gon inscribed in the circle and the circle. A lat-long
 * sphere of n slices and n/2 stacks has the same angular step 2 pi / n both
 * ways, so this is its edges' error; the centre of a quad lies up to about
 * twice as far inside. NaN when r < 0 or n < 3. */
double bench_chordal_error(double radius, int n);

/* Pixels per world unit of a small displacement perpendicular to the line
 * of sight at the silhouette of a sphere of radius r whose centre is at
 * distance d from the eye on the view axis, through a perspective camera of
 * vertical field of view fov_degrees onto an image `height` pixels tall.
 * The tangent ray makes angle a with the axis, sin a = r / d, and reaches
 * the silhouette after s = sqrt(d^2 - r^2); the image position is
 * y = f tan a with f = (height / 2) / tan(fov / 2), so a displacement delta
 * across the ray turns a by delta / s and moves y by f delta / (s cos^2 a)
 * = f delta d^2 / s^3. NaN when d <= r or the arguments are out of range. */
double bench_silhouette_pixels_per_unit(double radius, double distance, double fov_degrees,
                                      int height);

/* Schlick's approximation against the exact Fresnel equations for light
 * from index n1 into n2 (core/geom/optics.h): the largest |R_schlick - R_exact|
 * over incidence angles 0..90 degrees by a scan of `steps` angles (>= 2,
 * refined around the worst one), and the angle where it occurs (degrees).
 * Returns -1 for bad arguments (outputs untouched). */
int bench_schlick_worst_error(double n1, double n2, int steps, double *max_error,
                            double *angle_degrees);

#endif /* BENCH_SCORE_H */
