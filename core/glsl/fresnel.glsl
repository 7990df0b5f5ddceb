// fresnel.glsl -- Fresnel reflectance (Schlick's approximation and the exact
// unpolarised equations) and the environment-reflection mix, shared by the
// fresnel (sphere map) and cubemap effects. The GLSL twin of core/geom/optics.c:
// the same formulas, clamps and special cases, in float, so a shader and the
// C reference agree to float rounding.
//
// Angles are given by their cosine, cos_theta = dot(N, V) for unit vectors
// N (the surface normal) and V (toward the viewer), measured in the medium
// the light arrives from, of index n1. Nothing here depends on a space, as
// long as N and V are in the same one (scn_reflection_eye: eye space).
// Needs common.glsl (scn_safe_normalize) included first.
#ifndef SCN_FRESNEL_GLSL
#define SCN_FRESNEL_GLSL

// Reflectance at normal incidence between media of indices n1 and n2
// (Fresnel's equations at theta = 0; Hecht, "Optics", section 4.6.2):
//   R0 = ((n1 - n2) / (n1 + n2))^2
// 0.0201 for air (1.0) to water (1.33), 0.04 for glass (1.5). A non-positive
// or non-finite index gives 1 (a perfect mirror) as core/geom/optics.c does, so a
// bad index shows up in the picture instead of vanishing.
float scn_fresnel_r0(float n1, float n2)
{
    // !(n > 0.0) also catches NaN; isinf catches +inf.
    if (!(n1 > 0.0) || !(n2 > 0.0) || isinf(n1) || isinf(n2))
        return 1.0;
    float q = (n1 - n2) / (n1 + n2);   // the amplitude reflection coefficient at theta = 0
    return q * q;                      // reflectance is the squared amplitude
}

// Schlick's approximation (C. Schlick, "An inexpensive BRDF model for
// physically-based rendering", Computer Graphics Forum 13(3), 1994;
// Shirley, "Fundamentals of Computer Graphics", p. 214):
//   R(theta) = R0 + (1 - R0) (1 - cos theta)^5
// cos_theta is clamped to [0, 1] (a NaN counts as 0, grazing: clamp() of a
// NaN is undefined in GLSL, so it is tested first), r0 to [0, 1].
float scn_schlick(float r0, float cos_theta)
{
    float c = isnan(cos_theta) ? 0.0 : clamp(cos_theta, 0.0, 1.0);
    float r = isnan(r0) ? 1.0 : clamp(r0, 0.0, 1.0);
    float m = 1.0 - c;                 // 0 looking straight on, 1 at grazing
    float m2 = m * m;
    return r + (1.0 - r) * (m2 * m2 * m);   // (1 - cos)^5 without pow(): exact at m = 0
}

// The exact Fresnel equations for unpolarised light going from medium n1
// into n2 (Born & Wolf, "Principles of Optics", section 1.5.2; Hecht,
// "Optics", eq. 4.34 and 4.40): the mean of the s- and p-polarised
// reflectances,
//   Rs = ((n1 cos_i - n2 cos_t) / (n1 cos_i + n2 cos_t))^2
//   Rp = ((n1 cos_t - n2 cos_i) / (n1 cos_t + n2 cos_i))^2
//   R  = (Rs + Rp) / 2
// with Snell's law n1 sin_i = n2 sin_t giving cos_t; 1 under total internal
// reflection (n1 > n2 past the critical angle). cos_theta is clamped to
// [0, 1] (NaN as 0); bad indices as in scn_fresnel_r0.
float scn_fresnel_exact(float n1, float n2, float cos_theta)
{
    if (!(n1 > 0.0) || !(n2 > 0.0) || isinf(n1) || isinf(n2))
        return 1.0;
    if (n1 == n2)
        return 0.0;                    // no interface, no reflection
    float cos_i = isnan(cos_theta) ? 0.0 : clamp(cos_theta, 0.0, 1.0);
    float sin2_i = max(0.0, 1.0 - cos_i * cos_i);   // sin^2 of the incidence angle
    float eta = n1 / n2;
    float sin2_t = eta * eta * sin2_i;              // Snell: sin_t = (n1 / n2) sin_i
    if (sin2_t >= 1.0)
        return 1.0;                                 // total internal reflection
    float cos_t = sqrt(1.0 - sin2_t);               // > 0 here, so no denominator is 0
    float rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
    float rp = (n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i);
    return clamp(0.5 * (rs * rs + rp * rp), 0.0, 1.0);
}

// The reflectance both effects use: R0 from the two indices (or the
// override when it is >= 0), then Schlick's approximation, or the exact
// equations when `exact` is true. With an override the exact equations have
// no indices to use, so the override always goes through Schlick (R0 = 1
// then gives R = 1 at every angle: a perfect mirror).
//   n1         index of the medium the eye is in (u_scene_ior, air: 1)
//   n2         index of the surface's medium (u_material_ior, water: 1.33)
//   cos_theta  dot(N, V), N and V unit, V toward the viewer
float scn_fresnel_reflectance(float n1, float n2, float cos_theta, bool exact,
                              float r0_override)
{
    if (r0_override >= 0.0)
        return scn_schlick(r0_override, cos_theta);
    if (exact)
        return scn_fresnel_exact(n1, n2, cos_theta);
    return scn_schlick(scn_fresnel_r0(n1, n2), cos_theta);
}

// The final colour (docs/spec.md §7.1): the environment seen in the mirror
// direction weighted by the Fresnel coefficient, the surface's own diffuse
// colour by the rest; the scene's lights play no part (docs/spec.md §7.2).
//   c = c_e R + c_d (1 - R)
vec3 scn_fresnel_mix(vec3 c_e, vec3 c_d, float R)
{
    return mix(c_d, c_e, R);           // mix(a, b, t) = a (1 - t) + b t
}

// The reflection geometry at a surface point, all in EYE space (the camera
// at the origin looking down -z):
//   position_eye  the surface point
//   normal_eye    the interpolated surface normal, any length
// Returns R = reflect(I, N) = I - 2 (N . I) N, the reflected eye vector of
// docs/spec.md §5.1, unit length, with
//   I          normalize(position_eye): from the eye toward the surface
//   N (out)    the unit normal, turned to face the viewer: N = -N when
//              N . (-I) < 0
//   cos_theta  N . (-I) = N . V, in [0, 1]
// Why the turn: a surface seen from behind (a quad's back, the inside of a
// sphere) is then lit as its front, and at the silhouettes of waves, where
// an interpolated normal tips a little away from the eye, nothing jumps:
// reflect() is the same for N and -N (quadratic in N), and cos_theta is
// near 0 on both sides of the turn. Water seen from above never turns
// otherwise. Degenerate inputs have defined fallbacks: a point at the eye
// looks down -z, a zero normal faces the viewer.
vec3 scn_reflection_eye(vec3 position_eye, vec3 normal_eye, out vec3 N, out float cos_theta)
{
    vec3 I = scn_safe_normalize(position_eye, vec3(0.0, 0.0, -1.0));   // eye -> surface, eye space
    N = scn_safe_normalize(normal_eye, -I);                             // unit normal, eye space
    float c = dot(N, -I);                                               // cos theta, V = -I
    if (c < 0.0) {
        N = -N;                                                         // face the viewer
        c = -c;
    }
    cos_theta = clamp(c, 0.0, 1.0);
    // GLSL reflect(I, N) = I - 2 dot(N, I) N: I mirrored about the plane
    // perpendicular to N, leaving the surface on the viewer's side; unit
    // because I and N are. Renormalised against float rounding.
    return scn_safe_normalize(reflect(I, N), N);
}

#endif // SCN_FRESNEL_GLSL
