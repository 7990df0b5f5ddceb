// water.glsl -- the water's exact surface normal, evaluated per fragment
// (quality.water_normals = per_pixel). The mesh then only has to carry the
// water's silhouette and parallax: the shading no longer depends on how
// finely the height field is tessellated, so a coarse grid shades like a
// fine one (docs/tradeoffs.md measures how coarse).
//
// The height field (docs/spec.md §8; core/geom/mesh.c scn_water_height, the
// double-precision twin of this function), in the water's OBJECT space,
// where x and z run over [-1, 1] and y is the height before the object's
// scale:
//   h(x, z, t) = sum_w  a_w exp(-f_w r_w) sin(k_w r_w + omega_w t),
//   r_w = |(x, z) - o_w|
// Its gradient, by the chain rule with dr/dx = (x - o_x) / r:
//   dh/dr = a exp(-f r) (-f sin(phase) + k cos(phase))
//   (dh/dx, dh/dz) = sum_w dh/dr_w (x - o_x, z - o_z) / r_w
// and the normal of the graph y = h(x, z) is (-dh/dx, 1, -dh/dz), object
// space. At a wave's origin (r = 0) the surface has a cone tip and the
// wave adds no gradient, as in the C function.
//
// The core sets, for every object it draws with a program that uses this:
//   u_water_wave_count  the number of waves, or 0 for anything that is not
//                       a water surface shaded per pixel (then the
//                       interpolated vertex normal is returned unchanged)
//   u_water_wave[w]     (o_x, o_z, f, a)             object space
//   u_water_phase[w]    (k, omega t mod 2 pi, 0, 0)  the time phase reduced
//                       in double on the CPU, so a large t keeps its
//                       precision in float
// A uniform loop bound and branch: uniform control flow throughout, so
// the caller may take derivatives of the result.
#ifndef SCN_WATER_GLSL
#define SCN_WATER_GLSL

// The core defines SCN_WATER_PER_PIXEL 1 only in the programs of effects
// with FX_CAP_WATER_PER_PIXEL drawing water with per-pixel normals;
// elsewhere the function below is the identity and costs nothing.
#ifndef SCN_WATER_PER_PIXEL
#define SCN_WATER_PER_PIXEL 0
#endif

#define SCN_WATER_MAX_WAVES 64      // scene.h SCN_MAX_WAVES

uniform int u_water_wave_count;
uniform vec4 u_water_wave[SCN_WATER_MAX_WAVES];
uniform vec4 u_water_phase[SCN_WATER_MAX_WAVES];

// Height and gradient of the field at one OBJECT-space (x, z):
// (h, dh/dx, dh/dz).
vec3 scn_water_height_gradient(vec2 xz)
{
    vec3 hg = vec3(0.0);
    for (int w = 0; w < u_water_wave_count && w < SCN_WATER_MAX_WAVES; w++) {
        vec4 wave = u_water_wave[w];
        vec2 d = xz - wave.xy;                  // from the wave's origin, object space
        float r = length(d);
        // d / r, the direction away from the origin; 0 at the cone tip. A
        // select rather than a branch: every fragment runs the same code.
        vec2 direction = r > 0.0 ? d / r : vec2(0.0);
        float phase = u_water_phase[w].x * r + u_water_phase[w].y;
        // a exp(-f r); a silent wave (a = 0) gives exactly 0, as in C.
        float e = wave.w == 0.0 ? 0.0 : wave.w * exp(-wave.z * r);
        float s = sin(phase), c = cos(phase);
        float dh_dr = e * (-wave.z * s + u_water_phase[w].x * c);
        hg += vec3(e * s, dh_dr * direction);
    }
    return hg;
}

// The surface normal in EYE space at the fragment whose interpolated
// OBJECT-space position is position_object, not unit length. For objects
// that are not per-pixel water, normal_eye (the interpolated vertex normal,
// eye space) comes back unchanged.
//
// The fragment lies on the mesh's flat facet, which is up to the mesh's
// interpolation error above or below the true surface; seen at an angle
// that shifts the point the pixel shows (parallax). So the point is first
// moved along the eye ray onto the height field by Newton's method on
//   g(t) = y(t) - h(x(t), z(t)),  p(t) = e + t d  (e the eye, d the unit
//   ray direction, object space),   g'(t) = d_y - grad h . d_xz,
// starting from the facet's point (a good start: the mesh is exact at its
// vertices), each step limited to one mesh cell along the water so a
// grazing ray (g' near 0) cannot jump to a far wave. u_water_refine steps
// (quality.water_refine); the normal is then the field's exact one there,
// (-dh/dx, 1, -dh/dz) in object space, taken to eye space by normal_matrix
// (the object -> eye inverse transpose, u_normal_matrix).
uniform vec4 u_water_eye_object;   // the camera in the water's object space (w unused)
uniform float u_water_cell;        // one mesh cell, object-space x/z units
uniform int u_water_refine;        // Newton steps onto the surface

vec3 scn_water_normal_eye(mat3 normal_matrix, vec3 position_object, vec3 normal_eye)
{
#if !SCN_WATER_PER_PIXEL
    // This program draws no per-pixel water: nothing is compiled in.
    return normal_eye;
#else
    if (u_water_wave_count <= 0)
        return normal_eye;
    vec3 e = u_water_eye_object.xyz;
    vec3 ray = position_object - e;
    float t = length(ray);
    vec3 d = t > 0.0 ? ray / t : vec3(0.0, -1.0, 0.0);
    // The largest step in t that moves one cell along the water.
    float max_step = u_water_cell / max(length(d.xz), 1e-6);
    vec3 hg = scn_water_height_gradient(position_object.xz);
    for (int i = 0; i < u_water_refine; i++) {
        vec3 p = e + t * d;
        float g = p.y - hg.x;
        float slope = d.y - dot(hg.yz, d.xz);
        float step = abs(slope) > 1e-6 ? g / slope : 0.0;
        t -= clamp(step, -max_step, max_step);
        hg = scn_water_height_gradient((e + t * d).xz);
    }
    // Normal of the graph, object space, then to eye space as a normal.
    return normal_matrix * vec3(-hg.y, 1.0, -hg.z);
#endif
}

#endif
