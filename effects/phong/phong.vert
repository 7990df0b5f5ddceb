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
//   v_terms          (per-vertex lighting only) Phong's diffuse and specular
//                    factors evaluated at the vertex (Gouraud shading)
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

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;
uniform vec3 u_light_position;     // eye space
uniform float u_material_shininess;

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
out vec2 v_terms;
out vec3 v_position_object;   // object space, for water.glsl's per-pixel water normal

void main()
{
    vec4 position_eye = u_model_view * vec4(a_position, 1.0);
    v_position_eye = position_eye.xyz;
    // Normals transform with the inverse transpose so they stay
    // perpendicular under non-uniform (and mirroring) scales.
    v_normal_eye = u_normal_matrix * a_normal;
    v_uv = a_uv;
    v_position_object = a_position;
    v_terms = vec2(0.0);
#if SCN_LIGHTING_PER_VERTEX
    // Gouraud: the light terms once per vertex, interpolated; cheaper, and
    // highlights smaller than a triangle are lost (the quality study
    // measures by how much).
    vec3 N = scn_safe_normalize(v_normal_eye, vec3(0.0, 0.0, 1.0));
    vec3 L = scn_safe_normalize(u_light_position - v_position_eye, N);
    vec3 V = scn_safe_normalize(-v_position_eye, N);   // the eye is at the origin
    v_terms = scn_phong_terms(N, L, V, u_material_shininess);
#endif
    gl_Position = u_projection * position_eye;
}
#endif
