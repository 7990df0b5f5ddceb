// lights.glsl -- every light of the scene (scene-format.md lights[i]), for
// the effects that light with all of them (phong, bump). Include after
// phong.glsl (it uses scn_safe_normalize's neighbour SCN_LIGHT_GATE_RELATIVE
// and scn_light_gate).
//
// The core sets, for every program that declares them, light i of the
// scene's u_light_count (at most SCN_MAX_LIGHTS), all in EYE space:
//   u_lights_position[i]     (x, y, z, 1): a point or spot light's position;
//                            (x, y, z, 0): a directional light, xyz the unit
//                            direction TOWARD it (the opposite of the way
//                            its light travels)
//   u_lights_color[i]        its colour times its intensity
//   u_lights_attenuation[i]  GL's (kc, kl, kq): the light is divided by
//                            kc + kl d + kq d^2 at distance d (OpenGL 2.1
//                            §2.14.1; (1, 0, 0) for directional lights)
//   u_lights_spot[i]         xyz: a spot's axis, the unit direction its light
//                            travels; w unused
//   u_lights_cone[i]         (s, o) with s = 1 / (cos inner - cos outer),
//                            o = -cos(outer) s for a spot, so that the
//                            cone factor is clamp(cos(angle) s + o, 0, 1)^2
//                            (KHR_lights_punctual's "angularAttenuation");
//                            (0, 1) for every other light: a factor of 1
// A light's factors that are 1 (no falloff, no cone) multiply exactly, so a
// scene of point lights of intensity 1 draws what the single-light
// formulas drew before these existed, bit for bit.
#ifndef SCN_LIGHTS_GLSL
#define SCN_LIGHTS_GLSL

#define SCN_MAX_LIGHTS 8          // scene.h SCN_MAX_LIGHTS

uniform vec4 u_lights_position[SCN_MAX_LIGHTS];
uniform vec3 u_lights_color[SCN_MAX_LIGHTS];
uniform vec3 u_lights_attenuation[SCN_MAX_LIGHTS];
uniform vec4 u_lights_spot[SCN_MAX_LIGHTS];
uniform vec2 u_lights_cone[SCN_MAX_LIGHTS];

// Light i as seen from the eye-space point `position`:
//   to_light  eye space, from the point toward the light, NOT unit (the
//             caller normalises it with the fallback it needs)
//   color     the light arriving there: colour x intensity / falloff x cone
//   gate      phong.glsl's rounding margin for N.L (scn_light_gate) for a
//             positional light; for a directional one its direction is a
//             uniform, not a difference of rounded points, so the relative
//             margin alone
struct scn_light_ray {
    vec3 to_light;
    vec3 color;
    float gate;
};

scn_light_ray scn_light_ray_at(int i, vec3 position)
{
    scn_light_ray r;
    vec4 p = u_lights_position[i];
    if (p.w == 0.0) {
        r.to_light = p.xyz;
        r.color = u_lights_color[i];
        r.gate = SCN_LIGHT_GATE_RELATIVE;
        return r;
    }
    r.to_light = p.xyz - position;
    float d = length(r.to_light);
    vec3 k = u_lights_attenuation[i];
    // The cone: the cosine between the spot's axis and the way from the
    // light to the point.
    vec3 from_light = d > 0.0 ? -r.to_light / d : -u_lights_spot[i].xyz;
    float cone = clamp(dot(u_lights_spot[i].xyz, from_light) * u_lights_cone[i].x +
                       u_lights_cone[i].y, 0.0, 1.0);
    r.color = u_lights_color[i] / (k.x + k.y * d + k.z * d * d) * (cone * cone);
    r.gate = scn_light_gate(p.xyz, position);
    return r;
}

#endif
