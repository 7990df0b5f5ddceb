// spheremap.glsl -- sphere-map coordinates of a direction (docs/spec.md §5)
// and their screen-space gradients, for a mip-mapped textureGrad lookup that
// stays right near the map's singular direction. The GLSL twin of
// scn_spheremap_uv in core/image/envmap.c: same formula, same guards, same limit
// at the singularity, so the shader and the C reference pick the same texel.
//
// Space: every vector here is in the SPHERE MAP'S FRAME (core/image/envmap.h,
// core/image/envframe.h): +z is the map's centre, -z its singular rim. By default
// that frame is EYE SPACE, as docs/spec.md §5 and GL_SPHERE_MAP define it (+z
// toward the viewer, so the singular direction is straight away from him,
// eye -z); a generated map is baked for the camera, a fixed one names its
// world axes ("spheremap_axes"). Effects get there from eye space with the
// core's `<param>_from_eye` matrix (the identity for an eye-space map).
// Shared by fresnel (reflections)
// and environment.glsl (backgrounds, thin film): one lookup, one set of
// guards, measured in tests/unit/test_fresnel_mirror.c.
#ifndef SCN_SPHEREMAP_GLSL
#define SCN_SPHEREMAP_GLSL

// Below this the denominator p is treated as zero: the direction is the
// singular -z to float precision (core/image/envmap.c uses the same 1e-12).
#define SCN_SPHEREMAP_P_EPS 1e-12

// Below this p the gradient is taken as zero (see scn_spheremap_uv_grad).
#define SCN_SPHEREMAP_GRAD_P_EPS 1e-6

// Sphere-map coordinates of a direction d (any length) in the map's frame:
//   p = 2 sqrt(x^2 + y^2 + (z + 1)^2),  u = x/p + 0.5,  v = y/p + 0.5
// (docs/spec.md §5) of the unit vector n = d / |d|. Outputs, for the gradient:
//   n    the unit direction (map frame)
//   zp1  1 + n.z, computed without cancellation
//   p    the denominator (0 at the singular direction)
// Guards, as scn_spheremap_uv:
//   - zero or non-finite d: the centre (0.5, 0.5) (n = +z);
//   - p < 1e-12 (n within ~5e-13 of -z): the limit, the rim point along n's
//     own xy; (1, 0.5) when xy is exactly zero too;
//   - rounding that puts a rim point a hair outside the disc of radius 0.5
//     is pulled back onto it.
// The result is always finite and inside the disc.
vec2 scn_spheremap_uv(vec3 d, out vec3 n, out float zp1, out float p)
{
    n = vec3(0.0, 0.0, 1.0);
    zp1 = 2.0;
    p = 4.0;
    if (any(isnan(d)) || any(isinf(d)))
        return vec2(0.5);
    // Divide by the largest component before normalising, so tiny or huge
    // vectors neither underflow nor overflow (as scn_normalize3).
    float m = max(abs(d.x), max(abs(d.y), abs(d.z)));
    if (!(m > 0.0))
        return vec2(0.5);
    vec3 s = d / m;                         // largest component is +-1, |s| in [1, sqrt 3]
    n = s * inversesqrt(dot(s, s));         // unit, map frame
    float r2 = n.x * n.x + n.y * n.y;       // x^2 + y^2
    // 1 + z cancels catastrophically near z = -1; for a unit vector it
    // equals (x^2 + y^2) / (1 - z) (since 1 - z^2 = x^2 + y^2), which does
    // not: there z < 0, so 1 - z is in (1, 2].
    zp1 = n.z >= 0.0 ? 1.0 + n.z : r2 / (1.0 - n.z);
    p = 2.0 * sqrt(r2 + zp1 * zp1);         // docs/spec.md §5.2's p
    vec2 ab;                                // (u, v) - 0.5
    if (p < SCN_SPHEREMAP_P_EPS) {
        // The singular direction: every rim point is its image; take the
        // one along n's own xy (the limit from that side), scaled first so
        // a denormal xy still has a direction.
        float mxy = max(abs(n.x), abs(n.y));
        ab = mxy > 0.0 ? 0.5 * normalize(n.xy / mxy) : vec2(0.5, 0.0);
    } else {
        ab = n.xy / p;                      // u - 0.5 = x/p, v - 0.5 = y/p
        float s2 = dot(ab, ab);
        if (s2 > 0.25)
            ab *= 0.5 * inversesqrt(s2);    // back onto the rim circle
    }
    return ab + 0.5;
}

// Screen-space gradient of (u, v) for a screen-space change dd of the
// (unnormalised) direction d, from the outputs of scn_spheremap_uv and
// |d|, for textureGrad's choice of mip level.
//
// The exact derivative, by the chain rule: the unit vector changes by
// dn = (dd - n (n . dd)) / |d|; with m = (x, y, 1 + z) and p = 2|m|,
// dp = 4 (m . dn) / p, and
//   du = (dn.x - x dp / p) / p,   dv = (dn.y - y dp / p) / p.
// Why not the hardware's dFdx(uv): the direction is smooth across the
// screen but (u, v) is not at the singular direction, where a 2x2 pixel
// quad can straddle it and see uv jump across the whole disc; the level
// from that jump is the map's 1x1 average, a wrong-coloured blob.
//
// Then the footprint's anisotropy is capped. For a direction at angle
// theta from the map's +z (p = 4 cos(theta/2)) the map stretches a small
// change of direction by p/16 (uv per radian) along the radius and by 1/p
// around it: anisotropy 16/p^2, 1 at the centre, 2 at the map's equator,
// unbounded toward the rim, which is all one direction. An isotropic filter
// takes the LONGER axis, so near the rim it blurs along the radius by the
// stretch around it, mixing directions tens of degrees apart (the whole
// disc, at the singular direction itself). So the component around the
// centre is scaled by min(1, p^2): the footprint is at most 16:1 (GL's usual
// maximum anisotropy, so an anisotropic filter loses nothing it would have
// used), and near the singular direction the level follows the radial
// resolution, the one the map actually has there. It changes nothing where
// p >= 1 (the 151 degrees of the map round its centre). Measured in
// tests/unit/test_fresnel_mirror.c against the C reference; see README.md.
// Near the singular direction both axes shrink to zero (p |dn| around,
// p |dn| / 16 along the radius), so below p = 1e-6 the gradient is zero.
// A non-finite result (from a non-finite input) becomes zero too.
vec2 scn_spheremap_uv_grad(vec3 n, float zp1, float p, float d_length, vec3 dd)
{
    if (!(p >= SCN_SPHEREMAP_GRAD_P_EPS))
        return vec2(0.0);
    vec3 dn = (dd - n * dot(n, dd)) / max(d_length, 1e-30);   // change of the unit vector
    vec3 m = vec3(n.xy, zp1);
    float dp = 4.0 * dot(m, dn) / p;                          // change of p
    vec2 g = (dn.xy - n.xy * (dp / p)) / p;                   // change of (u, v), exact
    // Radial and tangential unit vectors at this point of the disc: uv - 0.5
    // = n.xy / p points along n.xy.
    float r = length(n.xy);
    if (r > 1e-6) {
        vec2 e_r = n.xy / r;                                  // away from the centre
        vec2 e_t = vec2(-e_r.y, e_r.x);                       // around it
        g = e_r * dot(g, e_r) + e_t * (dot(g, e_t) * min(1.0, p * p));
    }
    return any(isnan(g)) || any(isinf(g)) ? vec2(0.0) : g;
}

// The sphere map's colour in direction d (map frame, any length), with d's
// screen-space derivatives d_dx = dFdx(d), d_dy = dFdy(d) taken by the
// caller in uniform control flow. Trilinear (or anisotropic: the core sets
// the map's filter from quality.filter) filtering over the analytic
// footprint.
vec3 scn_spheremap_lookup(sampler2D map, vec3 d, vec3 d_dx, vec3 d_dy)
{
    vec3 n;
    float zp1, p;
    vec2 uv = scn_spheremap_uv(d, n, zp1, p);
    float len = length(d);
    vec2 g_x = scn_spheremap_uv_grad(n, zp1, p, len, d_dx);
    vec2 g_y = scn_spheremap_uv_grad(n, zp1, p, len, d_dy);
    return textureGrad(map, uv, g_x, g_y).rgb;
}

#endif // SCN_SPHEREMAP_GLSL
