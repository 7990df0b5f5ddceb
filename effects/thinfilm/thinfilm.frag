// thinfilm.frag -- thin-film interference, per pixel.
//
//   c = c_e * R_film + c_b * (1 - R_film)        (per colour channel)
//
// the Fresnel mix (docs/spec.md §7.1, c = c_e R + c_d (1 - R)) with the
// Fresnel coefficient replaced by the reflectance of a thin film, which
// depends on the wavelength and so is a colour:
//   c_e     the environment in the mirror direction (the film's reflection)
//   R_film  thinfilm.glsl's tf_film_rgb: Airy's formula for a film of index
//           film_ior and thickness d between the scene's medium
//           (u_scene_ior) and the substrate (u_material_ior), per
//           wavelength and polarisation, through the CIE observer
//   c_b     what lies under the film: the material's diffuse colour times
//           its texture (unlit, as docs/spec.md §7.2's Fresnel ignores the lights;
//           or, with `lit`, Phong's ambient + diffuse from the first light);
//           with `transmit` (a bubble: nothing under the film) the
//           environment straight through, along -V: a film a micrometre
//           thin does not bend the light it lets through
// The film's thickness swirls over the surface (nanometres):
//   d = max(0, thickness + variation * f(swirl * p_world, flow * t))
// with f a domain-warped sum of sines in [-1, 1] (see film_pattern).
//
// Inputs (from thinfilm.vert):
//   v_position_eye    eye space
//   v_normal_eye      eye space, interpolated (renormalised here)
//   v_position_world  world space
//   v_uv              texture space, v = 0 at the bottom row
// Uniforms (core): u_scene_ior, u_material_ior, u_material_diffuse,
//   u_material_ambient, u_ambient, u_light_position (eye space),
//   u_light_color, u_light_count, u_texture, u_time.
// Uniforms (parameters): environment_* (the environment, see
//   environment.glsl), film_ior, thickness, variation, swirl, flow,
//   wavelengths, lit, transmit.
// Output: linear RGB, alpha 1.
#include "common.glsl"
#include "water.glsl"
#include "environment.glsl"
#include "thinfilm.glsl"

in vec3 v_position_eye;
in vec3 v_normal_eye;
in vec3 v_position_world;
in vec2 v_uv;
in vec3 v_position_object;     // object space: on per-pixel water, water.glsl's normal

uniform mat3 u_normal_matrix;  // object -> eye for normals (water.glsl)

uniform float u_scene_ior;
uniform float u_material_ior;
uniform vec3 u_material_ambient;
uniform vec3 u_material_diffuse;
uniform vec3 u_ambient;
uniform vec3 u_light_position;   // eye space
uniform vec3 u_light_color;
uniform int u_light_count;
uniform sampler2D u_texture;     // the material's texture, or 1x1 white
uniform float u_time;            // seconds

uniform int environment_kind;    // 1 sphere map, 2 cube map
uniform mat3 environment_from_eye;   // eye -> the environment's frame: identity for
                                     // an eye-space sphere map (core/image/envframe.h)
uniform sampler2D environment_spheremap;
uniform samplerCube environment_cube;
uniform float film_ior;
uniform float thickness;         // nm
uniform float variation;         // nm
uniform float swirl;             // radians per world unit
uniform float flow;              // radians per second
uniform int wavelengths;
uniform bool lit;
uniform bool transmit;

layout(location = 0) out vec4 frag_color;

// A smooth pattern in [-1, 1] that looks like the swirls of a draining soap
// film or an oil slick: three plane waves in q, each bent by a second set of
// waves (domain warping: q + 0.9 w(q)), drifting with time. Incommensurate
// frequencies so it does not repeat visibly. q in radians (world position
// times `swirl`), s in radians (time times `flow`).
float film_pattern(vec3 q, float s)
{
    vec3 w = vec3(sin(1.7 * q.z + 0.9 * s), sin(1.3 * q.x - 0.7 * s), sin(1.1 * q.y + 0.5 * s));
    vec3 p = q + 0.9 * w;
    return (sin(p.x + 0.6 * p.y + s) + sin(1.3 * p.z - 0.4 * p.x) + sin(0.9 * (p.y + p.z) - 0.6 * s)) /
           3.0;
}

void main()
{
    // Eye space: the camera at the origin.
    vec3 V = scn_safe_normalize(-v_position_eye, vec3(0.0, 0.0, 1.0));
    // On water shaded per pixel, the height field's exact normal where this
    // pixel's ray meets it (water.glsl); elsewhere the interpolated one.
    vec3 normal_eye = scn_water_normal_eye(u_normal_matrix, v_position_object, v_normal_eye);
    vec3 N = scn_safe_normalize(normal_eye, V);
    // The core draws both faces (no culling) and mirrored objects turn
    // their normals inward: the film faces whoever looks at it.
    if (dot(N, V) < 0.0)
        N = -N;
    float cos1 = dot(N, V);

    // The environment in the mirror direction, in its own frame.
    vec3 r_env = environment_from_eye * reflect(-V, N);
    vec3 c_e = scn_environment_color(environment_kind, environment_spheremap, environment_cube,
                                     r_env, dFdx(r_env), dFdy(r_env), u_ambient);

    float d = max(0.0, thickness + variation * film_pattern(swirl * v_position_world, flow * u_time));
    tf_interfaces f = tf_interfaces_at(u_scene_ior, film_ior, u_material_ior, cos1, d);
    vec3 R = tf_film_rgb(f, wavelengths);

    vec3 b = texture(u_texture, v_uv).rgb;
    vec3 c_b = u_material_diffuse * b;
    if (transmit) {
        // Straight through: -V looks forward, which in an eye-space sphere
        // map is the singular rim (README.md: use a cube map, or a sphere
        // map fixed in the world by "spheremap_axes").
        vec3 t_env = environment_from_eye * (-V);
        c_b = scn_environment_color(environment_kind, environment_spheremap, environment_cube,
                                    t_env, dFdx(t_env), dFdy(t_env), u_ambient);
    } else if (lit) {
        c_b = u_ambient * u_material_ambient * b;
        if (u_light_count > 0) {
            vec3 L = scn_safe_normalize(u_light_position - v_position_eye, N);
            c_b += u_light_color * u_material_diffuse * b * max(dot(N, L), 0.0);
        }
    }
    frag_color = vec4(mix(c_b, c_e, R), 1.0);
}
