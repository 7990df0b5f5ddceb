/* test_optics.c -- the reference Fresnel functions, reflection and robust
 * normalisation (core/geom/optics.h). */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "optics.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static void assert_near(double actual, double expected, double tol)
{
    if (!(fabs(actual - expected) <= tol))
        fail_msg("got %.17g, expected %.17g (tolerance %g)", actual, expected, tol);
}

static void test_r0(void **state)
{
    assert_near(scn_fresnel_r0(1.0, 1.33), 0.0200593, 1e-6);
    assert_near(scn_fresnel_r0(1.0, 1.333), 0.0203734, 1e-6);
    assert_near(scn_fresnel_r0(1.0, 1.5), 0.04, 1e-15);
    /* Symmetric in the two media, zero for equal ones. */
    assert_near(scn_fresnel_r0(1.5, 1.0), scn_fresnel_r0(1.0, 1.5), 1e-16);
    assert_near(scn_fresnel_r0(1.2, 1.2), 0.0, 0.0);
    /* Bad indices: a documented 1, never NaN. */
    assert_near(scn_fresnel_r0(0.0, 1.5), 1.0, 0.0);
    assert_near(scn_fresnel_r0(-1.0, 1.5), 1.0, 0.0);
    assert_near(scn_fresnel_r0(NAN, 1.5), 1.0, 0.0);
    assert_near(scn_fresnel_r0(1.0, INFINITY), 1.0, 0.0);
}

static void test_endpoints(void **state)
{
    const double ns[] = {1.33, 1.333, 1.5, 2.4};
    for (size_t k = 0; k < sizeof ns / sizeof ns[0]; k++) {
        double r0 = scn_fresnel_r0(1.0, ns[k]);
        assert_near(scn_fresnel_exact(1.0, ns[k], 1.0), r0, 1e-14);
        assert_near(scn_schlick(r0, 1.0), r0, 1e-15);
        assert_near(scn_fresnel_exact(1.0, ns[k], 0.0), 1.0, 1e-14);
        assert_near(scn_schlick(r0, 0.0), 1.0, 1e-15);
    }
    assert_near(scn_fresnel_exact(1.3, 1.3, 0.4), 0.0, 0.0);
}

/* At Brewster's angle the p reflectance vanishes and the s reflectance is
 * sin^2(i - t) (the Fresnel equations' sine form), an independent check. */
static void test_brewster(void **state)
{
    double n = 1.5;
    double ti = atan(n), tt = asin(sin(ti) / n);
    double expected = 0.5 * pow(sin(ti - tt), 2.0);
    assert_near(scn_fresnel_exact(1.0, n, cos(ti)), expected, 1e-14);
    assert_near(expected, 0.0739645, 1e-6);
}

static void test_total_internal_reflection(void **state)
{
    /* From glass into air: critical angle asin(1/1.5) = 41.8 degrees. */
    assert_near(scn_fresnel_exact(1.5, 1.0, cos(60.0 * DEG)), 1.0, 0.0);
    assert_near(scn_fresnel_exact(1.5, 1.0, cos(41.9 * DEG)), 1.0, 0.0);
    double below = scn_fresnel_exact(1.5, 1.0, cos(41.7 * DEG));
    assert_true(below < 1.0 && below > 0.5);
    /* Reciprocity: the same ray path either way reflects the same. */
    double ti = 30.0 * DEG, tt = asin(1.5 * sin(ti));
    assert_near(scn_fresnel_exact(1.5, 1.0, cos(ti)), scn_fresnel_exact(1.0, 1.5, cos(tt)),
                1e-14);
}

/* The design notes' figure: for water (1.333) Schlick is off by at most
 * ~0.059, near 84 degrees. */
static void test_schlick_error_scan(void **state)
{
    double r0 = scn_fresnel_r0(1.0, 1.333);
    double worst = 0.0, worst_deg = -1.0;
    for (int k = 0; k <= 90000; k++) {
        double deg = k * 0.001;
        double c = cos(deg * DEG);
        double d = fabs(scn_schlick(r0, c) - scn_fresnel_exact(1.0, 1.333, c));
        if (d > worst) {
            worst = d;
            worst_deg = deg;
        }
    }
    print_message("max |Schlick - exact| = %.5f at %.2f degrees\n", worst, worst_deg);
    assert_near(worst, 0.059, 0.001);
    assert_near(worst_deg, 84.0, 3.0);
}

static void test_no_nan(void **state)
{
    const double cs[] = {1.0 + 1e-7, -1e-7, 0.0, 1.0, -1.0, 2.0, NAN, INFINITY, -INFINITY, 1e-300};
    const double r0 = scn_fresnel_r0(1.0, 1.333);
    for (size_t k = 0; k < sizeof cs / sizeof cs[0]; k++) {
        double pairs[][2] = {{1.0, 1.333}, {1.333, 1.0}, {1.0, 1.5}};
        for (size_t p = 0; p < 3; p++) {
            double e = scn_fresnel_exact(pairs[p][0], pairs[p][1], cs[k]);
            assert_true(isfinite(e) && e >= 0.0 && e <= 1.0);
        }
        double s = scn_schlick(r0, cs[k]);
        assert_true(isfinite(s) && s >= 0.0 && s <= 1.0);
    }
    /* Clamped, not extrapolated: past 1 is normal incidence, below 0 grazing. */
    assert_near(scn_schlick(r0, 1.0 + 1e-7), r0, 0.0);
    assert_near(scn_schlick(r0, -1e-7), 1.0, 0.0);
    assert_near(scn_fresnel_exact(1.0, 1.333, 1.0 + 1e-7), r0, 1e-14);
    assert_near(scn_fresnel_exact(1.0, 1.333, -1e-7), 1.0, 0.0);
    assert_true(isfinite(scn_schlick(NAN, 0.5)));
}

static void test_reflect(void **state)
{
    double s = sqrt(0.5);
    double i[3] = {s, -s, 0.0}, n[3] = {0.0, 1.0, 0.0}, r[3];
    scn_reflect(i, n, r);
    assert_near(r[0], s, 1e-16);
    assert_near(r[1], s, 1e-16);
    assert_near(r[2], 0.0, 0.0);
    /* Reflecting twice gives the original; aliasing the output works. */
    double a[3] = {0.3, -0.5, 0.81}, m[3] = {0.0, 0.6, 0.8}, b[3];
    scn_reflect(a, m, b);
    assert_near(sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]),
                sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), 1e-15);
    scn_reflect(b, m, b);
    for (int c = 0; c < 3; c++)
        assert_near(b[c], a[c], 1e-15);
}

static void check_normalize(double x, double y, double z, double ex, double ey, double ez,
                            double tol)
{
    double v[3] = {x, y, z}, out[3] = {9, 9, 9};
    assert_int_equal(scn_normalize3(v, out), 0);
    assert_near(out[0], ex, tol);
    assert_near(out[1], ey, tol);
    assert_near(out[2], ez, tol);
    assert_near(out[0] * out[0] + out[1] * out[1] + out[2] * out[2], 1.0, 4e-16);
}

static void test_normalize(void **state)
{
    check_normalize(3.0, 4.0, 0.0, 0.6, 0.8, 0.0, 1e-16);
    check_normalize(0.0, 0.0, -7.0, 0.0, 0.0, -1.0, 0.0);
    /* Denormal and huge: a naive x / sqrt(x*x + ...) gives 0/0 or inf/inf. */
    check_normalize(1e-310, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0);
    check_normalize(3e-310, 4e-310, 0.0, 0.6, 0.8, 0.0, 1e-12);
    check_normalize(1e300, 1e300, 1e300, 1.0 / sqrt(3.0), 1.0 / sqrt(3.0), 1.0 / sqrt(3.0),
                    1e-15);
    check_normalize(-3e300, 0.0, 4e300, -0.6, 0.0, 0.8, 1e-15);
    check_normalize(1e300, 1e-300, 0.0, 1.0, 0.0, 0.0, 1e-300);
    check_normalize(DBL_MAX, DBL_MAX, 0.0, sqrt(0.5), sqrt(0.5), 0.0, 1e-15);

    /* In place. */
    double v[3] = {0.0, 2.0, 0.0};
    assert_int_equal(scn_normalize3(v, v), 0);
    assert_near(v[1], 1.0, 0.0);

    /* Failures: -1 and a zero vector, never garbage. */
    const double bad[][3] = {
        {0.0, 0.0, 0.0}, {-0.0, 0.0, 0.0}, {NAN, 1.0, 0.0}, {INFINITY, 0.0, 0.0},
        {1.0, -INFINITY, 1.0}, {0.0, 0.0, NAN},
    };
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        double out[3] = {5, 5, 5};
        assert_int_equal(scn_normalize3(bad[k], out), -1);
        assert_true(out[0] == 0.0 && out[1] == 0.0 && out[2] == 0.0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_r0),
        cmocka_unit_test(test_endpoints),
        cmocka_unit_test(test_brewster),
        cmocka_unit_test(test_total_internal_reflection),
        cmocka_unit_test(test_schlick_error_scan),
        cmocka_unit_test(test_no_nan),
        cmocka_unit_test(test_reflect),
        cmocka_unit_test(test_normalize),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
