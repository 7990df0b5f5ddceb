// phong.vert -- textured Phong, vertex stage.
//
// Inputs (effect.h's fixed locations):
//   a_position  object space
//   a_normal    object space, unit length
//   a_uv        texture space, v = 0 at the image's bottom row
// Uniforms (provided by the core):
//   u_model_view     object -> eye
//   u_projection     eye -> clip
//   u_normal_matrix  object -> eye for normals (inverse transpose of u_model_view)
// Outputs:
//   v_position_eye   eye space (the camera at the origin, looking down -z)
//   v_normal_eye     eye space, not yet renormalised
//   v_uv             texture space
//   v_primary        (per-vertex lighting only) fixed-function GL's lit
//                    colour at the vertex, clamped to [0, 1]: the scene
//                    ambient and diffuse terms, plus the specular unless
//                    separate_specular (GL_SINGLE_COLOR)
//   v_secondary      (per-vertex lighting only) the specular term, clamped,
//                    with separate_specular (GL_SEPARATE_SPECULAR_COLOR);
//                    0 otherwise
//
// With SCN_SPHERE_IMPOSTOR 1 (the core's second program, effect.h's
// FX_FLAG_SPHERE_IMPOSTOR) the input is the sphere's bounding cube, a_position
// only, and the outputs are what the fragment stage needs to ray-cast it:
//   v_position_object  the cube vertex, object space (interpolated
//                      perspective-correctly, so each fragment gets the exact
//                      point of the cube face it lies on)
//   v_eye_object       the camera, object space: inverse(u_model_view) * (0,0,0,1),
//                      the same at every vertex (flat)
//   v_clip_z, v_clip_w rows 2 and 3 of object -> clip (u_projection *
//                      u_model_view), for the hit's depth (flat)
#include "common.glsl"
#include "phong.glsl"
#include "lights.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
// RGBA: a model's vertex colour under its file's material (glTF COLOR_0),
// else the core's constant white (effect.h, FX_LOCATION_COLOR).
layout(location = 4) in vec4 a_color;
// Texture space: a model's second uv set, (0, 0) without (FX_LOCATION_UV1).
layout(location = 5) in vec2 a_uv1;

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;
uniform vec3 u_light_position;     // eye space
uniform vec3 u_light_color;
uniform int u_light_count;
uniform vec3 u_ambient;            // the scene's: GL_LIGHT_MODEL_AMBIENT
uniform vec3 u_material_ambient;
uniform vec3 u_material_diffuse;
uniform vec3 u_material_specular;
uniform float u_material_shininess;
uniform bool separate_specular;    // parameter: GL_SEPARATE_SPECULAR_COLOR

#if SCN_SPHERE_IMPOSTOR
out vec3 v_position_object;
flat out vec3 v_eye_object;
flat out vec4 v_clip_z;
flat out vec4 v_clip_w;

void main()
{
    v_position_object = a_position;
    // The eye is the origin of eye space; mapped back to object space it is
    // the inverse model-view's translation column. Computed once per vertex
    // (8 per sphere), not per fragment.
    v_eye_object = (inverse(u_model_view) * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
    // Column-major: m[c][r]. (impostor.glsl is fragment-only: derivatives.)
    mat4 m = u_projection * u_model_view;
    v_clip_z = vec4(m[0][2], m[1][2], m[2][2], m[3][2]);
    v_clip_w = vec4(m[0][3], m[1][3], m[2][3], m[3][3]);
    gl_Position = m * vec4(a_position, 1.0);
}
#else
out vec3 v_position_eye;
out vec3 v_normal_eye;
out vec2 v_uv;
out vec3 v_primary;
out vec3 v_secondary;
out vec3 v_position_object;   // object space, for water.glsl's per-pixel water normal
out vec4 v_color;             // the vertex colour, interpolated
out vec2 v_uv1;               // texture space: the second uv set

void main()
{
    v_color = a_color;
    v_uv1 = a_uv1;
    vec4 position_eye = u_model_view * vec4(a_position, 1.0);
    v_position_eye = position_eye.xyz;
    // Normals transform with the inverse transpose so they stay
    // perpendicular under non-uniform (and mirroring) scales.
    v_normal_eye = u_normal_matrix * a_normal;
    v_uv = a_uv;
    v_position_object = a_position;
    v_primary = vec3(0.0);
    v_secondary = vec3(0.0);
#if SCN_LIGHTING_PER_VERTEX
    // Fixed-function GL's per-vertex lighting (OpenGL 2.1 section 2.14.1),
    // term by term, summed over the lights, with GL's defaults otherwise:
    // emission 0, light ambient 0, non-local viewer.
    //   c = a_cm * a_cs + sum_i att_i spot_i ((n (.) VP) d_cm * d_cl + f (n (.) h)^s s_cm * s_cl)
    // with a_cs = GL_LIGHT_MODEL_AMBIENT (the scene's ambient), a_cm, d_cm,
    // s_cm the material's ambient, diffuse and specular, d_cl = s_cl the
    // light's colour, s the shininess. Every vector in EYE space. The sum
    // is clamped to [0, 1] here, at the vertex, as GL clamps the lit
    // colour before interpolating it; the fragment stage multiplies the
    // interpolated colour by the texture (GL_MODULATE).
    //
    // n: the inverse-transposed normal renormalised -- what GL does with
    // GL_NORMALIZE enabled. (Without it GL would light a sphere scaled by
    // 3 with normals of length 1/3; GL_RESCALE_NORMAL agrees with this only
    // for uniform scales.)
    vec3 n = scn_safe_normalize(v_normal_eye, vec3(0.0, 0.0, 1.0));
    vec3 ambient = u_ambient * u_material_ambient;
    vec3 diffuse = vec3(0.0), specular = vec3(0.0);
    // Every light (lights.glsl), summed as GL sums its lights, each with
    // its falloff (GL's attenuation factor) and, for a spot, the cone of
    // lights.glsl (KHR_lights_punctual's, not GL's spot exponent).
    for (int i = 0; i < u_light_count && i < SCN_MAX_LIGHTS; i++) {
        scn_light_ray ray = scn_light_ray_at(i, v_position_eye);
        // VP: the unit vector from the vertex to the light.
        vec3 VP = scn_safe_normalize(ray.to_light, n);
        vec2 terms = scn_fixed_function_terms(n, VP, u_material_shininess, ray.gate);
        diffuse += ray.color * u_material_diffuse * terms.x;
        specular += ray.color * u_material_specular * terms.y;
    }
    if (separate_specular) {
        v_primary = min(ambient + diffuse, 1.0);
        v_secondary = min(specular, 1.0);
    } else {
        v_primary = min(ambient + diffuse + specular, 1.0);
    }
#endif
    gl_Position = u_projection * position_eye;
}
#endif
