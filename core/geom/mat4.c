/* mat4.c -- column-major 4x4 matrix maths in double precision (see mat4.h). */
#include "mat4.h"

#include <math.h>
#include <string.h>

void scn_mat4_identity(double m[16])
{
    memset(m, 0, 16 * sizeof m[0]);
    m[0] = m[5] = m[10] = m[15] = 1.0;
}

void scn_mat4_multiply(const double a[16], const double b[16], double out[16])
{
    double r[16];
    for (int c = 0; c < 4; c++)
        for (int row = 0; row < 4; row++) {
            double s = 0;
            for (int k = 0; k < 4; k++)
                s += a[k * 4 + row] * b[c * 4 + k];
            r[c * 4 + row] = s;
        }
    memcpy(out, r, sizeof r);
}

void scn_mat4_translate_scale(const double t[3], const double s[3], double out[16])
{
    scn_mat4_identity(out);
    out[0] = s[0];
    out[5] = s[1];
    out[10] = s[2];
    out[12] = t[0];
    out[13] = t[1];
    out[14] = t[2];
}

void scn_mat4_translate_rotate_scale(const double t[3], const double degrees[3],
                                     const double s[3], double out[16])
{
    const double origin[3] = {0, 0, 0}, unit[3] = {1, 1, 1};
    double m[16];
    scn_mat4_translate_scale(origin, s, m);
    /* Each axis in turn, x first: the rotation about axis a mixes the two
     * other axes (b, c) = ((a + 1) % 3, (a + 2) % 3) by the angle. */
    for (int a = 0; a < 3; a++) {
        double r[16], th = degrees[a] * (M_PI / 180.0);
        int b = (a + 1) % 3, c = (a + 2) % 3;
        scn_mat4_identity(r);
        r[b * 4 + b] = cos(th);
        r[b * 4 + c] = sin(th);
        r[c * 4 + b] = -sin(th);
        r[c * 4 + c] = cos(th);
        scn_mat4_multiply(r, m, m);
    }
    double tr[16];
    scn_mat4_translate_scale(t, unit, tr);
    scn_mat4_multiply(tr, m, out);
}

void scn_mat4_apply(const double m[16], const double v[3], double w, double out[3])
{
    double r[3];
    for (int i = 0; i < 3; i++)
        r[i] = m[i] * v[0] + m[4 + i] * v[1] + m[8 + i] * v[2] + m[12 + i] * w;
    memcpy(out, r, sizeof r);
}

void scn_mat3_normal(const double m[16], double out[9])
{
    /* a = upper 3x3 of m; the normal matrix is inverse(a)^T = cofactor(a)/det. */
    double a[3][3];
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++)
            a[r][c] = m[c * 4 + r];
    double cof[3][3];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
            cof[r][c] = a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1];
        }
    double det = a[0][0] * cof[0][0] + a[0][1] * cof[0][1] + a[0][2] * cof[0][2];
    /* A singular model matrix (a zero scale) is refused by the parser; keep
     * the result finite regardless. */
    double inv = fabs(det) > 1e-300 ? 1.0 / det : 0.0;
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++)
            out[c * 3 + r] = cof[r][c] * inv;
}

void scn_mat4_to_float(const double m[16], float out[16])
{
    for (int i = 0; i < 16; i++)
        out[i] = (float)m[i];
}

int scn_mat4_invert(const double m[16], double out[16])
{
    /* Gauss-Jordan with partial pivoting on [m | I]. */
    double a[4][8];
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            a[r][c] = m[c * 4 + r];
            a[r][c + 4] = r == c ? 1.0 : 0.0;
        }
    for (int c = 0; c < 4; c++) {
        int p = c;
        for (int r = c + 1; r < 4; r++)
            if (fabs(a[r][c]) > fabs(a[p][c]))
                p = r;
        if (fabs(a[p][c]) < 1e-300)
            return -1;
        if (p != c)
            for (int k = 0; k < 8; k++) {
                double t = a[c][k];
                a[c][k] = a[p][k];
                a[p][k] = t;
            }
        double d = a[c][c];
        for (int k = 0; k < 8; k++)
            a[c][k] /= d;
        for (int r = 0; r < 4; r++)
            if (r != c) {
                double f = a[r][c];
                for (int k = 0; k < 8; k++)
                    a[r][k] -= f * a[c][k];
            }
    }
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            out[c * 4 + r] = a[r][c + 4];
    return 0;
}
