// bump_analytic.frag -- test reference effect, fragment stage: the exact
// normal of h(u, v) = 0.5 + 0.5 sin(2 pi k u) sin(2 pi k v) (core/image/texgen.c's
// "bumps"), n = normalize(-S s dh/du, -S s dh/dv, 1) in the frame
// (+u, +v, normal), taken to EYE space with the hand-given directions and
// lit there with the bump effect's formula (bump.frag):
//   c = (ambient k_a b + ramp light (k_d b max(N.L,0) + k_s max(R.V,0)^n)) a
// with ramp = clamp(8 L.N_geometric, 0, 1) and a = 1, b = the texture.
// Every vector below is in eye space.
#include "common.glsl"
#include "phong.glsl"

in vec3 v_position_eye;
in vec3 v_normal_eye;
in vec3 v_along_u_eye;
in vec3 v_along_v_eye;
in vec2 v_uv;

uniform vec3 u_light_position;   // eye space
uniform vec3 u_light_color;
uniform int u_light_count;
uniform vec3 u_ambient;
uniform vec3 u_material_ambient;
uniform vec3 u_material_diffuse;
uniform vec3 u_material_specular;
uniform float u_material_shininess;
uniform sampler2D u_texture;
uniform float strength;
uniform float slope_scale;
uniform float frequency;

layout(location = 0) out vec4 frag_color;

const float PI = 3.14159265358979;

void main()
{
    vec3 b = texture(u_texture, v_uv).rgb;
    float w = 2.0 * PI * frequency;
    // The exact partial derivatives of h (texture space).
    float dhdu = 0.5 * w * cos(w * v_uv.x) * sin(w * v_uv.y);
    float dhdv = 0.5 * w * sin(w * v_uv.x) * cos(w * v_uv.y);
    vec3 n = normalize(vec3(-slope_scale * strength * dhdu, -slope_scale * strength * dhdv, 1.0));

    vec3 Ng = normalize(v_normal_eye);       // geometric normal
    vec3 Tu = normalize(v_along_u_eye);      // +u on the surface
    vec3 Tv = normalize(v_along_v_eye);      // +v on the surface
    vec3 N = normalize(n.x * Tu + n.y * Tv + n.z * Ng);

    vec3 color = u_ambient * u_material_ambient * b;
    if (u_light_count > 0) {
        vec3 L = normalize(u_light_position - v_position_eye);
        vec3 V = normalize(-v_position_eye);
        vec2 terms = scn_phong_terms(N, L, V, u_material_shininess);
        float ramp = clamp(8.0 * dot(L, Ng), 0.0, 1.0);
        color += ramp * u_light_color * u_material_diffuse * b * terms.x;
        color += ramp * u_light_color * u_material_specular * terms.y;
    }
    frag_color = vec4(color, 1.0);
}
