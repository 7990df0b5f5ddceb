// thinfilm.vert -- thin-film interference, vertex stage: positions and
// normals into eye space, the position into world space for the film's
// thickness pattern.
//
// Inputs (effect.h's fixed locations):
//   a_position  object space
//   a_normal    object space, unit length
//   a_uv        texture space, v = 0 at the image's bottom row
// Uniforms (core):
//   u_model          object -> world
//   u_model_view     object -> eye
//   u_projection     eye -> clip
//   u_normal_matrix  object -> eye for normals (inverse transpose)
// Outputs:
//   v_position_eye    eye space (the camera at the origin, looking down -z)
//   v_normal_eye      eye space, not yet renormalised
//   v_position_world  world space: the thickness pattern is fixed to the
//                     world, so it flows over moving water consistently and
//                     two objects of one material do not repeat it
//   v_uv              texture space
//   v_position_object object space (water.glsl: the water's per-pixel normal)

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;

uniform mat4 u_model;
uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;

out vec3 v_position_eye;
out vec3 v_normal_eye;
out vec3 v_position_world;
out vec2 v_uv;
out vec3 v_position_object;   // object space, for water.glsl's per-pixel water normal

void main()
{
    vec4 position_eye = u_model_view * vec4(a_position, 1.0);
    v_position_eye = position_eye.xyz;
    // Inverse transpose: normals stay perpendicular under non-uniform and
    // mirroring scales (the water's (5, 0.4, 5), the earth's (-1, 1, 1)).
    v_normal_eye = u_normal_matrix * a_normal;
    v_position_world = (u_model * vec4(a_position, 1.0)).xyz;
    v_uv = a_uv;
    v_position_object = a_position;
    gl_Position = u_projection * position_eye;
}
