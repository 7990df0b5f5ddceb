// phong.frag -- textured Phong from the first light, as fixed-function
// OpenGL draws the staff scenes of docs/spec.md §1 (GL_MODULATE texturing, GL's
// default light model GL_SINGLE_COLOR; README.md):
//
//   c = min(ambient_scene * k_a + light * k_d * max(N.L, 0)
//           + light * k_s * max(R.V, 0)^shininess, 1) * b * a
//
// k_a, k_d, k_s the material's ambient, diffuse and specular colours; b the
// texture colour (white without a texture); a the `attenuation` parameter
// (docs/spec.md §4's factor). The lit colour, specular included, is
// clamped and then multiplied by the texture, so a highlight on a dark
// texel stays dark, as in the staff's pictures. With `separate_specular`
// (GL_SEPARATE_SPECULAR_COLOR) the specular is added after the texture:
//
//   c = min(min(ambient + diffuse, 1) * b + min(specular, 1), 1) * a
//
// The material's emission e (scene-format.md "emission"; glTF 2.0's
// emissiveFactor, §3.9.3, which the base colour texture does not multiply)
// is added after the texture, before the last clamp:
//
//   c = min(lit * b + secondary + e, 1) * a
//
// (lit and secondary as in the two formulas above). Alpha
// (scene-format.md alpha_mode; glTF 2.0 §3.9.4): alpha = the material's
// alpha times the texture's. mask: the fragment is discarded where alpha <
// u_alpha_cutoff, else drawn opaque; blend: written as the output alpha,
// which the core blends "over" what is behind; opaque: output alpha 1
// whatever the texture holds.
//
// Sides (scene-format.md double_sided; glTF 2.0 §3.9.5): on a double-sided
// material a back face (gl_FrontFacing false; the core sets the winding
// that says which side is the front) is lit with the reversed normal -N,
// as a front would be. Per pixel only: with per-vertex lighting both sides
// keep the front's Gouraud colour (a documented limit).
//
// Per pixel (the default), N, L, V are the interpolated normal, the unit
// vectors to the light and to the eye, and R = reflect(-L, N) (Phong
// 1975). With quality.lighting = per_vertex the lit colour is fixed-
// function GL's per-vertex one (phong.vert), interpolated; only the
// texture is applied here. No specular where N.L is not above the light
// gate (core/glsl/phong.glsl): a light in the surface's plane gives the
// ambient term only, whatever the rounding.
//
// Inputs (from phong.vert):
//   v_position_eye  eye space
//   v_normal_eye    eye space, interpolated (renormalised here)
//   v_uv            texture space, v = 0 at the bottom row
//   v_color         RGBA vertex colour: a model's COLOR_0 under its file's
//                   material, else white; it multiplies the texture's b
//                   and alpha (glTF 2.0 §3.9.2: factor x texture x COLOR_0)
//   v_primary, v_secondary  per-vertex lighting only: GL's clamped lit
//                   colour and (separate_specular) clamped specular
// Uniforms (core): u_light_position (eye space), u_light_color, u_light_count,
//   u_ambient (the scene's ambient light), u_material_* , u_texture.
//   u_material_emission, u_material_alpha, u_alpha_mode, u_alpha_cutoff,
//   u_double_sided (above).
// Output: linear RGB; alpha 1, or with alpha_mode blend the material's alpha.
//
// With SCN_SPHERE_IMPOSTOR 1 (the core's second program for spheres, see
// effect.h's FX_FLAG_SPHERE_IMPOSTOR) the fragment lies on the sphere's
// bounding cube instead: impostor.glsl traces the ray from the eye through
// it against the exact sphere |x| = u_sphere_radius (object space), discards
// misses, writes the hit's true depth, and gives the same position, normal
// and uv the mesh would interpolate -- without its facets. Lighting is then
// always per pixel: a cube's eight vertices carry no meaningful Gouraud terms.
// Inputs (from phong.vert, impostor program):
//   v_position_object  the cube point, object space
//   v_eye_object       the camera, object space
//   v_clip_z, v_clip_w rows 2 and 3 of object -> clip, for the depth
// Uniforms (core): u_sphere_radius (object space), u_model_view (object ->
//   eye), u_normal_matrix (object -> eye, normals).
#include "common.glsl"
#include "phong.glsl"
#include "lights.glsl"
// Included in both programs (the mesh one just leaves it unused): inside an
// inactive #if the driver would also skip the #line directives the core
// puts around an included file, and every error line after it would be
// reported off by the snippet's length.
#include "impostor.glsl"
// Per-pixel water normals (quality.water_normals = per_pixel); unconditional
// for the same reason.
#include "water.glsl"

#if SCN_SPHERE_IMPOSTOR
in vec3 v_position_object;
flat in vec3 v_eye_object;
flat in vec4 v_clip_z;           // rows 2 and 3 of object -> clip
flat in vec4 v_clip_w;
uniform float u_sphere_radius;   // object space
uniform mat4 u_model_view;       // object -> eye
uniform mat3 u_normal_matrix;    // object -> eye, for normals
#else
in vec3 v_position_eye;
in vec3 v_normal_eye;
in vec2 v_uv;
in vec3 v_primary;
in vec3 v_secondary;
in vec3 v_position_object;       // object space: on per-pixel water, water.glsl's normal
in vec4 v_color;                 // the vertex colour (white unless a model gives one)
in vec2 v_uv1;                   // texture space: a model's second uv set
uniform mat3 u_normal_matrix;    // object -> eye, for normals (water.glsl)
#endif

uniform vec3 u_light_position;   // eye space
uniform vec3 u_light_color;
uniform int u_light_count;
uniform vec3 u_ambient;
uniform vec3 u_material_ambient;
uniform vec3 u_material_diffuse;
uniform vec3 u_material_specular;
uniform float u_material_shininess;
uniform sampler2D u_texture;     // the material's texture, or 1x1 white
uniform mat3 u_texture_transform; // texture space -> texture space: its uv transform
uniform int u_texture_uv_set;    // 1: the texture reads the second uv set
uniform vec3 u_material_emission; // added after the texture (above)
uniform float u_material_alpha;  // the material's opacity, times the texture's alpha
uniform int u_alpha_mode;        // 0 opaque, 1 mask, 2 blend
uniform float u_alpha_cutoff;    // mask: the least alpha drawn
uniform bool u_double_sided;     // a back face lit with the reversed normal
uniform float attenuation;       // parameter: docs/spec.md §4's a, 1 = none
uniform bool separate_specular;  // parameter: GL_SEPARATE_SPECULAR_COLOR

layout(location = 0) out vec4 frag_color;

void main()
{
#if SCN_SPHERE_IMPOSTOR
    // The intersection first, for every fragment of the 2x2 quad (it takes
    // the ray's screen derivatives: uniform control flow); discard after.
    scn_impostor_clip_rows rows;
    rows.z = v_clip_z;
    rows.w = v_clip_w;
    scn_impostor_hit h = scn_impostor_intersect(v_eye_object, v_position_object,
                                                u_sphere_radius, rows);
    if (!h.hit)
        discard;
    // uv and its analytic gradients need no derivative op: after discard,
    // so the cube's pixels outside the sphere skip the trigonometry.
    vec2 uv, duv_dx, duv_dy;
    scn_impostor_uv_analytic(h, uv, duv_dx, duv_dy);
    gl_FragDepth = h.depth;
    // Multisampled target: alpha is the pixel's coverage (alpha-to-coverage,
    // see impostor.glsl); the core keeps the alpha channel itself unwritten.
    float alpha = SCN_IMPOSTOR_COVERAGE != 0 ? h.coverage : 1.0;
    // The hit point to eye space with the same matrix as a mesh vertex, the
    // object-space normal n = P/r with the normal matrix (inverse transpose).
    vec3 position_eye = (u_model_view * vec4(h.point_object, 1.0)).xyz;
    vec3 normal_eye = u_normal_matrix * h.normal_object;
    // Explicit gradients: the seam-free ones of scn_impostor_uv_analytic,
    // kept within one hemisphere at the poles (no bleed across them).
    // The texture's uv transform (KHR_texture_transform; the identity
    // without one), on the point and, linear part only, on its gradients.
    uv = (u_texture_transform * vec3(uv, 1.0)).xy;
    duv_dx = mat2(u_texture_transform) * duv_dx;
    duv_dy = mat2(u_texture_transform) * duv_dy;
    scn_impostor_limit_footprint(vec2(textureSize(u_texture, 0)), duv_dx, duv_dy);
    vec4 texel = textureGrad(u_texture, uv, duv_dx, duv_dy);
#else
    vec3 position_eye = v_position_eye;   // eye space
    // Eye space: interpolated, or on water shaded per pixel the height
    // field's exact normal where this pixel's ray meets it (water.glsl).
    vec3 normal_eye = scn_water_normal_eye(u_normal_matrix, v_position_object, v_normal_eye);
    // glTF 2.0 §3.9.2: the base colour is the factor times the texture
    // times COLOR_0; here the vertex colour joins the texture's b.
    vec2 texture_uv = u_texture_uv_set == 1 ? v_uv1 : v_uv; // texture space
    vec4 texel = texture(u_texture, (u_texture_transform * vec3(texture_uv, 1.0)).xy) * v_color;
    // Eye space still: the back of a double-sided surface faces the other way.
    if (u_double_sided && !gl_FrontFacing)
        normal_eye = -normal_eye;
#endif
    vec3 b = texel.rgb;
    float material_alpha = u_material_alpha * texel.a;
    if (u_alpha_mode == 1 && material_alpha < u_alpha_cutoff)
        discard;
#if SCN_LIGHTING_PER_VERTEX && !SCN_SPHERE_IMPOSTOR
    // GL's lit colours, clamped at the vertices and interpolated.
    vec3 primary = v_primary, secondary = v_secondary;
#else
    vec3 ambient = u_ambient * u_material_ambient;
    vec3 diffuse = vec3(0.0), specular = vec3(0.0);
    // Every light (lights.glsl), its terms summed before the clamp, as
    // fixed-function GL sums its lights (OpenGL 2.1 §2.14.1). All in eye
    // space: the camera sits at the origin.
    vec3 N = scn_safe_normalize(normal_eye, vec3(0.0, 0.0, 1.0));
    vec3 V = scn_safe_normalize(-position_eye, N);
    for (int i = 0; i < u_light_count && i < SCN_MAX_LIGHTS; i++) {
        scn_light_ray ray = scn_light_ray_at(i, position_eye);
        vec3 L = scn_safe_normalize(ray.to_light, N);
        vec2 terms = scn_phong_terms(N, L, V, u_material_shininess, ray.gate);
        diffuse += ray.color * u_material_diffuse * terms.x;
        specular += ray.color * u_material_specular * terms.y;
    }
    // GL_SINGLE_COLOR: one lit colour, clamped; GL_SEPARATE_SPECULAR_COLOR:
    // the specular kept apart, clamped on its own.
    vec3 primary = separate_specular ? min(ambient + diffuse, 1.0)
                                     : min(ambient + diffuse + specular, 1.0);
    vec3 secondary = separate_specular ? min(specular, 1.0) : vec3(0.0);
#endif
    // GL_MODULATE, then GL's colour sum (the secondary colour added and the
    // sum clamped; a no-op without separate_specular).
    vec3 color = min(primary * b + secondary + u_material_emission, 1.0);
    frag_color = vec4(color * attenuation, u_alpha_mode == 2 ? material_alpha : 1.0);
#if SCN_SPHERE_IMPOSTOR
    frag_color.a *= alpha;
#endif
}
