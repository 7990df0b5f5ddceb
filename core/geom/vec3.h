/* vec3.h -- the few double-precision scalar and 3-vector operations the
 * core's C geometry, generators and CPU shading share (mesh, scene checks,
 * camera, environments, texture generators, reference renderer), once. */
#ifndef SCN_VEC3_H
#define SCN_VEC3_H

#include <math.h>

#include "optics.h"

/* x clamped to [0, 1]; fmin/fmax return the non-NaN argument, so NaN
 * becomes 0 (a NaN cosine shades as 0, never as NaN). */
static inline double scn_clamp01(double x)
{
    return fmin(fmax(x, 0.0), 1.0);
}

/* GLSL's smoothstep (GLSL 4.50 spec, 8.3): the Hermite step t*t*(3 - 2t) of
 * t = clamp((x - e0) / (e1 - e0), 0, 1). */
static inline double scn_smoothstep(double e0, double e1, double x)
{
    double t = scn_clamp01((x - e0) / (e1 - e0));
    return t * t * (3.0 - 2.0 * t);
}

/* GLSL's mix for 3-vectors: a + (b - a) * t. */
static inline void scn_mix3(const double a[3], const double b[3], double t, double out[3])
{
    for (int c = 0; c < 3; c++)
        out[c] = a[c] + (b[c] - a[c]) * t;
}

static inline int scn_finite3(const double v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

/* The largest |component|. */
static inline double scn_max_abs3(const double v[3])
{
    double m = fabs(v[0]);
    if (fabs(v[1]) > m)
        m = fabs(v[1]);
    if (fabs(v[2]) > m)
        m = fabs(v[2]);
    return m;
}

static inline double scn_length3(const double a[3])
{
    return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

static inline double scn_dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* out may alias a or b. */
static inline void scn_cross3(const double a[3], const double b[3], double out[3])
{
    double x = a[1] * b[2] - a[2] * b[1];
    double y = a[2] * b[0] - a[0] * b[2];
    double z = a[0] * b[1] - a[1] * b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

static inline void scn_sub3(const double a[3], const double b[3], double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = a[i] - b[i];
}

/* Unit vector along v, or `fallback` (assumed unit) when v has no direction
 * (zero, denormal-small or not finite: scn_normalize3's rules). */
static inline void scn_unit_or(const double v[3], const double fallback[3], double out[3])
{
    double u[3];
    const double *src = scn_normalize3(v, u) == 0 ? u : fallback;
    for (int i = 0; i < 3; i++)
        out[i] = src[i];
}

/* Scale v to unit length in place (scn_normalize3's arithmetic, so no
 * overflow or underflow); returns -1 and leaves v as it was when v has no
 * direction. */
static inline int scn_normalize3_in_place(double v[3])
{
    double u[3];
    if (scn_normalize3(v, u) != 0)
        return -1;
    for (int i = 0; i < 3; i++)
        v[i] = u[i];
    return 0;
}

/* Any unit vector perpendicular to the unit vector n: the cross product with
 * the coordinate axis least aligned with n (never close to parallel). */
static inline void scn_perpendicular3(const double n[3], double out[3])
{
    double axis[3] = {0.0, 0.0, 0.0};
    int k = 0;
    if (fabs(n[1]) < fabs(n[k]))
        k = 1;
    if (fabs(n[2]) < fabs(n[k]))
        k = 2;
    axis[k] = 1.0;
    scn_cross3(n, axis, out);
    if (scn_normalize3_in_place(out) != 0) {
        out[0] = 1.0;
        out[1] = 0.0;
        out[2] = 0.0;
    }
}

#endif /* SCN_VEC3_H */
