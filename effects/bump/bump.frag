// bump.frag -- tangent-space normal mapping, fragment stage: per-pixel
// Phong from light 0 with the normal read from the normal map (docs/spec.md
// §4):
//
//   c = (v_a b + s (v_d b + v_s)) a
//   v_a = u_ambient * k_a                       (the scene's ambient term)
//   v_d = k_d * light * max(N.L, 0)             (Lambert)
//   v_s = k_s * light * max(R.V, 0)^shininess   (Phong, R = reflect(-L, N);
//                                                0 unless N.L > the gate)
//   s   = clamp(self_shadow * L.z, 0, 1), or 1 with self_shadow = 0
//
// k_a, k_d, k_s the material's ambient, diffuse and specular colours, light
// the light's colour, b the diffuse map (the material's texture), a the
// `attenuation` parameter. The specular is not textured, as docs/spec.md §4's
// formula has it. With `self_shadow` 0 this is docs/spec.md §4 exactly;
// the default ramp (README.md) darkens a bump that faces a light which is
// below the geometric surface. Every vector below is in TANGENT space: x
// along +u (T), y along +v (B), z along the geometric normal (N).
//
// Normal map convention: OpenGL ("green up"): a texel c encodes
// n = 2c - 1 with red = +u, green = +v (up the image, since v = 0 is the
// bottom row), blue = out of the surface. `flip_green` reads DirectX-style
// maps (green = -v).
//
// Inputs (from bump.vert):
//   v_light_tangent  surface -> light, tangent space, unnormalised
//   v_view_tangent   surface -> eye, tangent space, unnormalised
//   v_uv             texture space, v = 0 at the bottom row
//   v_light_gate     the cosine N.L must exceed (phong.glsl's rounding margin)
// Uniforms (core): u_light_color, u_light_count, u_ambient,
//   u_material_ambient/diffuse/specular/shininess, u_texture (unit 0, 1x1
//   white without a texture). Parameters: normal_map, flip_green, strength,
//   attenuation, self_shadow.
// Output: linear RGB, alpha 1.
#include "common.glsl"
#include "phong.glsl"
#include "lights.glsl"

in vec3 v_light_tangent;
in vec3 v_position_eye;          // eye space
in vec3 v_frame_t, v_frame_b, v_frame_n; // eye space: T, B, N (interpolated)
in vec3 v_view_tangent;
in vec2 v_uv;
in vec4 v_color;                 // the vertex colour (white unless a model gives one)
in vec2 v_uv1;                   // texture space: a model's second uv set
in float v_light_gate;

uniform vec3 u_light_color;
uniform int u_light_count;
uniform vec3 u_ambient;
uniform vec3 u_material_ambient;
uniform vec3 u_material_diffuse;
uniform vec3 u_material_specular;
uniform float u_material_shininess;
uniform sampler2D u_texture;     // the diffuse map b
uniform mat3 u_texture_transform; // texture space -> texture space: its uv transform
uniform int u_texture_uv_set;    // 1: the diffuse map reads the second uv set
uniform vec3 u_material_emission; // added after the texture (phong.frag's rule)
uniform float u_material_alpha;  // the material's opacity, times the texture's alpha
uniform int u_alpha_mode;        // 0 opaque, 1 mask, 2 blend (phong.frag's rule)
uniform float u_alpha_cutoff;    // mask: the least alpha drawn
uniform bool u_double_sided;     // a back face lit with the reversed normal
uniform sampler2D normal_map;    // parameter: tangent-space normals, 0.5 + 0.5 n
uniform bool flip_green;         // parameter: DirectX-convention map
uniform float strength;          // parameter: scales the map's x, y
uniform float attenuation;       // parameter: docs/spec.md §4's a, 1 = none
uniform float self_shadow;       // parameter: the ramp's slope, 0 = none (docs/spec.md §4)

layout(location = 0) out vec4 frag_color;

// self_shadow: how far above the geometric surface the light must be
// before it counts fully. A perturbed normal may face a light that is
// behind the real surface (a brick edge on a wall lit from behind); such a
// surface is in its own shadow. With slope k the direct light fades in over
// the first 1/k of L.z (k = 8, the default: about 7 degrees of elevation);
// a ramp instead of a step keeps a curved surface's terminator free of a
// hard edge. k = 0 switches it off: docs/spec.md §4 exactly.

void main()
{
    // glTF: factor x texture x COLOR_0; the texture at its transformed uv
    // (KHR_texture_transform; the normal map keeps the plain uv).
    vec2 texture_uv = u_texture_uv_set == 1 ? v_uv1 : v_uv; // texture space
    vec4 texel = texture(u_texture, (u_texture_transform * vec3(texture_uv, 1.0)).xy) * v_color;
    vec3 b = texel.rgb;
    // Alpha and emission as phong.frag (scene-format.md alpha_mode,
    // emission; glTF 2.0 §3.9.3-4).
    float material_alpha = u_material_alpha * texel.a;
    if (u_alpha_mode == 1 && material_alpha < u_alpha_cutoff)
        discard;

    // The perturbed normal, tangent space: decode 2c - 1.
    vec3 n = texture(normal_map, v_uv).rgb * 2.0 - 1.0;
    if (flip_green)
        n.y = -n.y;              // DirectX maps store -v in green
    // strength scales the tilt (x, y) only; renormalising after keeps a
    // unit normal. A tangent-space normal never points into the surface,
    // so a negative z (an invalid texel) is clamped: strength 0 then gives
    // exactly the flat normal (0, 0, 1).
    n = vec3(n.xy * strength, max(n.z, 0.0));
    // (0.5, 0.5, 0.5) decodes to the zero vector, and filtering between
    // opposite normals can too: fall back to the unperturbed normal.
    vec3 N = scn_safe_normalize(n, vec3(0.0, 0.0, 1.0));
    // The back of a double-sided surface (glTF 2.0 §3.9.5: lit with the
    // reversed normal and tangent frame): in tangent space the reversed
    // frame's normal is -z, and the map's tilt turns with it, so the whole
    // perturbed normal is negated -- while L and V, made against the front
    // frame in bump.vert, stay as they are.
    if (u_double_sided && !gl_FrontFacing)
        N = -N;

    vec3 color = u_ambient * u_material_ambient * b;    // v_a b
    // V tangent space, unit. The geometric normal is (0, 0, 1) here, which
    // is the fallback where a vector vanishes.
    vec3 V = scn_safe_normalize(v_view_tangent, vec3(0.0, 0.0, 1.0));
    // Every light (lights.glsl), summed. A positional light 0 keeps the
    // vertex shader's tangent-space vector and gate (the pictures drawn
    // before the other lights existed, bit for bit); every other light,
    // and a directional light 0, is taken to tangent space here: its
    // eye-space vector's dot products with the interpolated frame.
    for (int i = 0; i < u_light_count && i < SCN_MAX_LIGHTS; i++) {
        scn_light_ray ray = scn_light_ray_at(i, v_position_eye);
        bool vertex_light = i == 0 && u_lights_position[0].w != 0.0;
        vec3 to_light = vertex_light ? v_light_tangent
                                     : vec3(dot(ray.to_light, v_frame_t),
                                            dot(ray.to_light, v_frame_b),
                                            dot(ray.to_light, v_frame_n));
        float gate = vertex_light ? v_light_gate : ray.gate;
        // L tangent space, unit.
        vec3 L = scn_safe_normalize(to_light, vec3(0.0, 0.0, 1.0));
        // (max(N.L, 0), max(R.V, 0)^shininess), with N, L, V all tangent space.
        vec2 terms = scn_phong_terms(N, L, V, u_material_shininess, gate);
        // L.z is the cosine between the light and the GEOMETRIC normal
        // (0, 0, 1); behind or in the plane of the real surface (up to the
        // rounding gate) the ramp is 0 and only the ambient term is left.
        // On the back of a double-sided surface its geometric normal is -z.
        float lz = u_double_sided && !gl_FrontFacing ? -L.z : L.z;
        float ramp = self_shadow > 0.0
                         ? (lz > gate ? clamp(lz * self_shadow, 0.0, 1.0) : 0.0)
                         : 1.0;
        color += ramp * ray.color * u_material_diffuse * b * terms.x;  // s v_d b
        color += ramp * ray.color * u_material_specular * terms.y;     // s v_s
    }
    color += u_material_emission;
    frag_color = vec4(color * attenuation, u_alpha_mode == 2 ? material_alpha : 1.0);
}
