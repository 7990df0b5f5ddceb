/* optics.h -- double-precision reference optics: Fresnel reflectance (exact
 * and Schlick's approximation), reflection and robust normalisation.
 *
 * These are the references the shaders are measured against (tests, the
 * bench's error tables, a CPU reference renderer), so they favour being
 * right and total over being fast: every function gives a finite, documented
 * result for every input, NaN and infinities included.
 *
 * Angles are given by their cosine, cos_theta = dot(N, V) for unit vectors,
 * measured in the medium the light arrives from (index n1).
 */
#ifndef SCN_OPTICS_H
#define SCN_OPTICS_H

/* Reflectance at normal incidence between media of indices n1 and n2:
 * R0 = ((n1 - n2) / (n1 + n2))^2 (0.04 for glass, ~0.0201 for water 1.33).
 * Indices must be finite and > 0; anything else gives 1 (a perfect mirror,
 * so a bad index shows up in a picture instead of vanishing). */
double scn_fresnel_r0(double n1, double n2);

/* Schlick's approximation (Schlick 1994; Shirley, Fundamentals of Computer
 * Graphics, p. 214): R = R0 + (1 - R0) (1 - cos_theta)^5. cos_theta is
 * clamped to [0, 1] (NaN counts as 0, grazing), r0 to [0, 1] (NaN as 1). */
double scn_schlick(double r0, double cos_theta);

/* The exact Fresnel equations for unpolarised light from medium n1 into n2:
 * the mean of the s- and p-polarised reflectances,
 *   Rs = ((n1 cos_i - n2 cos_t) / (n1 cos_i + n2 cos_t))^2,
 *   Rp = ((n1 cos_t - n2 cos_i) / (n1 cos_t + n2 cos_i))^2,
 * with Snell's law for cos_t; 1 under total internal reflection (n1 > n2
 * past the critical angle). cos_theta is clamped to [0, 1] (NaN as 0); bad
 * indices as in scn_fresnel_r0. */
double scn_fresnel_exact(double n1, double n2, double cos_theta);

/* Mirror reflection of the incident direction i (pointing toward the
 * surface) about the normal n: r = i - 2 (n . i) n, as GLSL's reflect().
 * n should be unit length; r may alias i or n. */
void scn_reflect(const double i[3], const double n[3], double r[3]);

/* out = v / |v|. The vector is first divided by its largest absolute
 * component, so denormal (1e-310) and huge (1e300) vectors normalise as
 * accurately as ordinary ones instead of underflowing or overflowing.
 * Returns 0, or -1 when v is zero or has a NaN or infinite component; out is
 * then set to (0, 0, 0), never left holding garbage. out may alias v. */
int scn_normalize3(const double v[3], double out[3]);

#endif /* SCN_OPTICS_H */
