// impostor.glsl -- ray-cast sphere impostors: the exact sphere |x| = r found
// per fragment of its bounding cube, with its true depth, normal and
// texture coordinates. Shared by every effect that declares
// FX_CAP_SPHERE_IMPOSTOR (core/effect.h): #include it in the fragment
// shader, and call it where SCN_SPHERE_IMPOSTOR is 1. Include it outside
// any #if: the #line directives the core puts around an included file
// would be skipped inside an inactive block, and every later error line
// reported off by this file's length.
//
// How the core draws an impostor: the sphere's bounding cube [-r, r]^3 in
// OBJECT space (centre at the origin, radius r = u_sphere_radius; the model
// matrix may move, scale -- non-uniformly or mirrored -- the object), only
// its faces turned away from the eye (so every pixel runs once, and the
// faces exist whether the eye is outside or inside the cube), with depth
// clamping on (the cube's faces are not clipped by the near and far planes;
// this code clips the sphere itself, as the clipper would clip a mesh).
//
// Spaces used below:
//   object  the sphere's own frame; the ray is traced here, so any affine
//           model transform (an ellipsoid in the world) is exact
//   eye     camera at the origin looking down -z (u_model_view's output)
//   clip    u_projection's output; ndc = clip.xyz / clip.w
//
// Multisampling: a cube covers whole pixels, so MSAA alone would leave the
// sphere's outline jagged (one hit-or-miss decision per pixel). When the
// target is multisampled the core defines SCN_IMPOSTOR_COVERAGE 1 and turns
// alpha-to-coverage on: the fragment's alpha becomes the share of the
// pixel's samples it covers. `coverage` below is that share, from the
// pixel's distance to the outline; pixels just outside the outline that it
// still half-covers are kept (hit) and shaded at the outline's point.
//
// Everything a pixel needs comes out of scn_impostor_intersect() and
// scn_impostor_uv_analytic(). Call the first in uniform control flow
// (before any discard): it takes screen-space derivatives. The second
// takes none (it uses the first's) and may follow the discard.

struct scn_impostor_hit {
    bool hit;            // false: discard the fragment
    vec3 point_object;   // P, on |P| = r (object space); defined even on a miss
    vec3 normal_object;  // P / r, unit (object space); defined even on a miss
    float depth;         // window-space depth of P, for gl_FragDepth
    vec3 dir_object;     // d, the unit ray direction (object space)
    vec3 ddir_dx;        // d's change to the next pixel along window x (object space)
    vec3 ddir_dy;        // ... and along window y
    float t;             // P = eye + t d (object-space distance)
    float coverage;      // share of the pixel inside the outline, [0, 1]
};

#ifndef SCN_IMPOSTOR_COVERAGE
#define SCN_IMPOSTOR_COVERAGE 0
#endif

// The two rows of object -> clip (M = projection * model_view) that depth
// needs: clip.z = dot(z, (P, 1)), clip.w = dot(w, (P, 1)), i.e. (GLSL
// matrices are column-major, M[c][r]) z = (M[0][2], M[1][2], M[2][2],
// M[3][2]) and w the same with row 3. The same for every fragment of a
// sphere: the vertex stage computes them and passes them flat (see
// effects/phong/phong.vert; this file is fragment-only, for its derivatives).
struct scn_impostor_clip_rows {
    vec4 z, w;
};

// Window-space depth of an object-space point, and whether the clipper
// would keep it (inside the near and far planes, in front of the eye).
// clip = projection * model_view * (P, 1); ndc_z = clip.z / clip.w (the
// perspective divide); window z = (far - near)/2 * ndc_z + (far + near)/2
// with glDepthRange's near/far (the viewport transformation of the GL 3.3
// core specification, "Controlling the Viewport"; with the default range
// [0, 1] this is 0.5 ndc_z + 0.5).
bool scn_impostor_depth(vec3 p_object, scn_impostor_clip_rows rows, out float depth)
{
    vec4 p = vec4(p_object, 1.0);
    vec2 clip = vec2(dot(rows.z, p), dot(rows.w, p));   // (clip.z, clip.w)
    depth = 0.0;
    if (!(clip.y > 0.0))
        return false;                      // behind (or at) the eye
    float ndc_z = clip.x / clip.y;
    if (!(ndc_z >= -1.0 && ndc_z <= 1.0))  // NaN fails too
        return false;                      // clipped by the near or far plane
    depth = 0.5 * gl_DepthRange.diff * ndc_z + 0.5 * (gl_DepthRange.near + gl_DepthRange.far);
    return true;
}

// The ray from the eye through one point of the cube's surface, against
// the sphere |x| = r. All inputs in object space:
//   eye_object    the camera, inverse(model_view) * (0, 0, 0, 1)
//   point_object  the cube point this fragment lies on (interpolated)
//   radius        r > 0
//   rows          rows 2 and 3 of object -> clip (scn_impostor_clip_rows)
//
// Ray x(t) = e + t d with d = normalize(point - e) (|d| = 1, so t is an
// object-space distance): |e + t d|^2 = r^2 gives
//   t^2 + 2 b t + c = 0,   b = e.d,   c = |e|^2 - r^2.
// The discriminant b^2 - c is computed in the geometric form of Haines,
// Guenther and Akenine-Moeller ("Precision Improvements for Ray/Sphere
// Intersection", Ray Tracing Gems, 2019, ch. 7): with f = e - b d, the
// vector from the centre to the ray's point of closest approach,
//   b^2 - c = r^2 - |f|^2 = (r - |f|)(r + |f|),
// which never subtracts two huge, nearly equal numbers (b^2 and c are both
// ~|e|^2 for a small or far sphere), so it stays accurate for radii 1e-4 and
// 1e6 alike. The roots then follow the cancellation-free quadratic of
// Numerical Recipes (3rd ed., section 5.6):
//   q = -(b + sign(b) sqrt(disc)),  t0 = q,  t1 = c / q   (t0 t1 = c).
// c itself is formed as (|e| - r)(|e| + r) for the same reason (the eye
// close to the surface).
//
// Which root: the nearer one in front of the eye that the near and far
// planes keep; else the farther one -- the camera inside the sphere (the
// near root is behind it), or the near plane cutting the sphere open, where
// a mesh drawn without culling shows its inner, far side too.
scn_impostor_hit scn_impostor_intersect(vec3 eye_object, vec3 point_object, float radius,
                                        scn_impostor_clip_rows rows)
{
    scn_impostor_hit h;
    vec3 e = eye_object;
    vec3 to_point = point_object - e;
    float len = length(to_point);
    // The fragment's own point is never at the eye (it was rasterised in
    // front of it); the fallback only keeps a degenerate case finite.
    vec3 d = len > 0.0 ? to_point / len : vec3(0.0, 0.0, -1.0);
    float b = dot(e, d);
    vec3 f = e - b * d;                              // closest approach (object space)
    float fl = length(f);
    float disc = (radius - fl) * (radius + fl);      // b^2 - c, geometric form
    bool ray_hits = radius > 0.0 && disc >= 0.0;
    float s = sqrt(max(disc, 0.0));
    float el = length(e);
    float c = (el - radius) * (el + radius);         // |e|^2 - r^2
    float q = -(b + (b >= 0.0 ? s : -s));            // sign(0) taken as +1
    float t0 = q;
    // q = 0 only when b = 0 and disc = 0: the eye on the sphere, looking
    // along its tangent plane (then c = 0 as well: a double root at 0).
    float t1 = abs(q) > 0.0 ? c / q : 0.0;
    float t_near = min(t0, t1), t_far = max(t0, t1);

    // The ray direction's screen derivatives (uniform control flow): d is
    // exact in every pixel of the 2x2 quad, helpers included -- their
    // interpolated cube point still lies on their own pixel's ray.
    h.ddir_dx = dFdx(d);
    h.ddir_dy = dFdy(d);
    // The outline's distance in pixels: the ray passes |f| from the centre,
    // |f| - r outside the sphere (negative inside), measured across the ray
    // at its closest approach, t = -b along it, where one pixel spans about
    // t |dd| (|dd| the angle between neighbouring pixels' rays).
    float pixel = max(abs(b) * 0.5 * (length(h.ddir_dx) + length(h.ddir_dy)), 1e-30);
    h.coverage = radius > 0.0 ? clamp(0.5 - (fl - radius) / pixel, 0.0, 1.0) : 0.0;

    float depth_near = 0.0, depth_far = 0.0;
    vec3 p_near = e + t_near * d, p_far = e + t_far * d;
    // (&& short-circuits: a miss projects nothing, and the far root only
    // when the near one is not taken.)
    bool ok_near = ray_hits && t_near > 0.0 && scn_impostor_depth(p_near, rows, depth_near);
    bool ok_far = !ok_near && ray_hits && t_far > 0.0 &&
                  scn_impostor_depth(p_far, rows, depth_far);

    // On a miss P is the ray's point of closest approach (t = -b): never
    // shaded, only kept defined and finite.
    h.hit = ok_near || ok_far;
    h.point_object = ok_near ? p_near : (ok_far ? p_far : f);
    h.depth = ok_near ? depth_near : depth_far;
    h.dir_object = d;
    h.t = ok_near ? t_near : (ok_far ? t_far : -b);
#if SCN_IMPOSTOR_COVERAGE
    // A ray that misses by less than half a pixel: its pixel is partly
    // inside the outline. Shade it at the outline point nearest the ray
    // (f scaled onto the sphere), if the near and far planes keep that.
    if (!h.hit && h.coverage > 0.0 && fl > 0.0 && -b > 0.0) {
        vec3 p_edge = f * (radius / fl);
        float depth_edge;
        if (scn_impostor_depth(p_edge, rows, depth_edge)) {
            h.hit = true;
            h.point_object = p_edge;
            h.depth = depth_edge;
            h.t = -b;
        }
    }
#endif
    if (!h.hit)
        h.coverage = 0.0;
    // n = P / r on the sphere; normalised anyway so a miss (|P| > r) and
    // float rounding keep it unit. Object space.
    float pl = length(h.point_object);
    h.normal_object = pl > 0.0 ? h.point_object / pl : vec3(0.0, 1.0, 0.0);
    return h;
}

// Texture coordinates of the hit and their screen-space derivatives.
//
// uv: the sphere parametrisation (docs/spec.md §2, core/geom/mesh.h)
//   n = [sin(phi) cos(theta), -cos(phi), sin(phi) sin(theta)],
//   uv = [theta / 2pi, phi / pi],  theta in [0, 2pi), phi in [0, pi],
// inverted: phi = acos(-n.y), theta = atan(n.z, n.x) wrapped to [0, 2pi)
// (v = 0 at the bottom row, as on the mesh).
//
// Derivatives, for textureGrad(): not by differencing u between pixels --
// u jumps from 1 back to 0 across the seam (theta = 0), and a difference of
// ~1 there would pick the coarsest mip level, a line of blurred pixels --
// but analytically, from ray differentials (H. Igehy, "Tracing Ray
// Differentials", SIGGRAPH 1999): the ray direction's change between
// neighbouring pixels, dd = dFdx(d) (taken in scn_impostor_intersect),
// moves the hit point on the tangent plane at P (normal n) by
//   dP = t dd + dt d,   dt = -t (dd . n) / (d . n)
// (differentiating P = e + t d under (P - P0) . n = 0: Igehy's transfer of
// a ray differential to the surface it hits), and on the sphere
// dn = dP / |P| (dP is tangent). Then, from
//   theta = atan(n_z, n_x):  dtheta = (n_x dn_z - n_z dn_x) / (n_x^2 + n_z^2)
//   phi = acos(-n_y):        dphi = dn_y / sqrt(n_x^2 + n_z^2)   (= dn_y / sin(phi))
// du = dtheta / 2pi, dv = dphi / pi. Nothing here differences u itself,
// so the seam (u jumping 1 -> 0) needs no special case, and a pixel at the
// silhouette gets the large footprint it really has (d . n -> 0), as an
// edge-on mesh triangle gets.
void scn_impostor_uv_analytic(scn_impostor_hit h, out vec2 uv, out vec2 duv_dx,
                              out vec2 duv_dy)
{
    const float pi = 3.14159265358979;
    vec3 n = h.normal_object;
    vec3 d = h.dir_object;
    vec3 dd_x = h.ddir_dx, dd_y = h.ddir_dy;  // per window pixel, object space
    float phi = acos(clamp(-n.y, -1.0, 1.0));
    float rho2 = n.x * n.x + n.z * n.z;    // sin(phi)^2
    bool pole = !(rho2 > 1e-30);
    float theta = pole ? 0.0 : atan(n.z, n.x);
    if (theta < 0.0)
        theta += 2.0 * pi;
    float u = theta / (2.0 * pi);
    uv = vec2(u >= 1.0 ? 0.0 : u, phi / pi);

    // d . n < 0 on the side of the sphere facing the eye, > 0 on the far
    // side (the eye inside); |d . n| -> 0 at the silhouette. Kept away from
    // 0 so the footprint is huge there but finite.
    float dn = dot(d, n);
    dn = abs(dn) < 1e-6 ? (dn < 0.0 ? -1e-6 : 1e-6) : dn;
    float inv_len = 1.0 / max(length(h.point_object), 1e-30);  // 1 / r
    float inv_rho2 = pole ? 0.0 : 1.0 / rho2;
    float inv_rho = pole ? 0.0 : inversesqrt(rho2);
    vec2 g[2];
    for (int k = 0; k < 2; k++) {
        vec3 dd = k == 0 ? dd_x : dd_y;
        vec3 dP = h.t * (dd - (dot(dd, n) / dn) * d);  // t dd + dt d
        vec3 dN = dP * inv_len;
        float dtheta = (n.x * dN.z - n.z * dN.x) * inv_rho2;
        float dphi = dN.y * inv_rho;
        // At most one texture's width per pixel (larger adds nothing to the
        // mip choice) so the gradients stay finite.
        g[k] = clamp(vec2(dtheta / (2.0 * pi), dphi / pi), vec2(-1.0), vec2(1.0));
    }
    duv_dx = g[0];
    duv_dy = g[1];
}

// Keep a lat/long footprint inside one hemisphere: scale the gradients
// (texture space, per pixel) down so that the mip level they select has at
// least two rows. Near a pole the longitude's gradient grows without bound
// and would select the last level, one row averaging the whole map -- the
// other pole included. The core's lat/long sampler stops there too
// (GL_TEXTURE_MAX_LOD, core/gl/textures.c), but with explicit gradients
// llvmpipe was seen to go past it; this is the same limit, in the shader.
// size: the texture's level-0 size in texels (textureSize(t, 0)).
void scn_impostor_limit_footprint(vec2 size, inout vec2 duv_dx, inout vec2 duv_dy)
{
    // GL's isotropic level of detail: log2 of the largest texel extent.
    float extent = max(length(duv_dx * size), length(duv_dy * size));
    // Level log2(height) - 1 has two rows: an extent of height / 2 texels.
    float limit = max(0.5 * size.y, 1.0);
    if (extent > limit) {
        duv_dx *= limit / extent;
        duv_dy *= limit / extent;
    }
}
