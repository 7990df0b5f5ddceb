/* optics.c -- reference Fresnel reflectance, reflection and normalisation
 * (see optics.h). */
#include "optics.h"

#include <math.h>

#include "vec3.h"

static int valid_index(double n)
{
    return isfinite(n) && n > 0.0;
}

double scn_fresnel_r0(double n1, double n2)
{
    if (!valid_index(n1) || !valid_index(n2))
        return 1.0;
    double q = (n1 - n2) / (n1 + n2);
    return q * q;
}

double scn_schlick(double r0, double cos_theta)
{
    r0 = isnan(r0) ? 1.0 : scn_clamp01(r0);
    double m = 1.0 - scn_clamp01(cos_theta);
    double m2 = m * m;
    return r0 + (1.0 - r0) * m2 * m2 * m;
}

double scn_fresnel_exact(double n1, double n2, double cos_theta)
{
    if (!valid_index(n1) || !valid_index(n2))
        return 1.0;
    if (n1 == n2)
        return 0.0;
    double cos_i = scn_clamp01(cos_theta);
    /* 1 - cos^2 loses nothing that matters here: near normal incidence the
     * reflectance depends on sin^2 only to second order. */
    double sin2_i = fmax(0.0, 1.0 - cos_i * cos_i);
    double eta = n1 / n2;
    double sin2_t = eta * eta * sin2_i;
    if (sin2_t >= 1.0)
        return 1.0;
    double cos_t = sqrt(1.0 - sin2_t);
    /* Neither denominator can be zero: cos_t > 0 here and both indices are
     * positive. */
    double rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
    double rp = (n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i);
    double r = 0.5 * (rs * rs + rp * rp);
    return scn_clamp01(r);
}

void scn_reflect(const double i[3], const double n[3], double r[3])
{
    double d = 2.0 * (n[0] * i[0] + n[1] * i[1] + n[2] * i[2]);
    double n0 = n[0], n1 = n[1], n2 = n[2];
    r[0] = i[0] - d * n0;
    r[1] = i[1] - d * n1;
    r[2] = i[2] - d * n2;
}

int scn_normalize3(const double v[3], double out[3])
{
    double x = v[0], y = v[1], z = v[2];
    double m = fmax(fabs(x), fmax(fabs(y), fabs(z)));
    /* fmax drops NaNs, so test the components themselves. */
    if (!isfinite(x) || !isfinite(y) || !isfinite(z) || m == 0.0) {
        out[0] = out[1] = out[2] = 0.0;
        return -1;
    }
    x /= m;
    y /= m;
    z /= m;
    /* Now the largest component is +-1, so the length is in [1, sqrt 3]. */
    double len = sqrt(x * x + y * y + z * z);
    out[0] = x / len;
    out[1] = y / len;
    out[2] = z / len;
    return 0;
}
