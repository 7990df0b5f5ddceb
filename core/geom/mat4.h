/* mat4.h -- column-major 4x4 matrices (GL's layout, double precision):
 * the one home of the core's matrix maths (camera, renderer, reference). */
#ifndef SCN_MAT4_H
#define SCN_MAT4_H

void scn_mat4_identity(double m[16]);
void scn_mat4_multiply(const double a[16], const double b[16], double out[16]);
/* Model matrix translate(t) * scale(s). */
void scn_mat4_translate_scale(const double t[3], const double s[3], double out[16]);
/* Model matrix translate(t) * Rz * Ry * Rx * scale(s): the rotation about
 * x first, then y, then z, angles in degrees (right-handed, counter-
 * clockwise looking down the axis). */
void scn_mat4_translate_rotate_scale(const double t[3], const double degrees[3],
                                     const double s[3], double out[16]);
/* Inverse-transpose of the upper 3x3 of m (for normals), column-major 3x3. */
void scn_mat3_normal(const double m[16], double out[9]);
void scn_mat4_to_float(const double m[16], float out[16]);
/* Transform a point (w = 1) or a direction (w = 0). */
void scn_mat4_apply(const double m[16], const double v[3], double w, double out[3]);
/* Returns -1 (out untouched) for a singular matrix. */
int scn_mat4_invert(const double m[16], double out[16]);

#endif /* SCN_MAT4_H */
