// cubemap.frag -- the fresnel effect's mix with a cube-map environment:
// the environment seen in the reflected eye vector, looked up in a cube map
// in WORLD space, mixed with the material's diffuse colour by the Fresnel
// coefficient; the scene's lights are ignored (docs/spec.md §7).
//
//   I   = normalize(position_eye)        eye -> surface        (eye space)
//   N   = normalize(normal_eye), turned to face the viewer     (eye space)
//   R   = reflect(I, N) = I - 2 (N . I) N                      (eye space)
//   R_w = environment_from_eye R          eye -> world (a rotation)
//   c_e = the cube map at R_w: the face of R_w's largest component,
//         (s, t) = ((sc / |ma| + 1) / 2, (tc / |ma| + 1) / 2) by the GL
//         face table (GL 3.3 spec, table 3.19; core/image/envmap.h), filtered
//         across face edges (seamless: cubemap.c enables it)
//   R0  = ((n1 - n2) / (n1 + n2))^2,  n1 = u_scene_ior (air), n2 = u_material_ior
//   F   = R0 + (1 - R0) (1 - cos theta)^5,  cos theta = N . (-I)
//         (Schlick 1994, "An inexpensive BRDF model for physically-based
//         rendering"; Shirley, Fundamentals of Computer Graphics, p. 214),
//         or the exact unpolarised Fresnel equations (Born & Wolf,
//         Principles of Optics 1.5.2; Hecht, Optics 4.6) when `exact` or
//         the core's SCN_FRESNEL_EXACT (quality.fresnel = exact) is set
//   c   = c_e F + c_d (1 - F)   (docs/spec.md §7.1; c_d = u_material_diffuse)
// (docs/spec.md's R for the Fresnel coefficient is F here, so it is not confused
// with the reflected vector R.) A cube map has no singular direction and no
// uv jump except at face edges, where the seamless filter reads across, so
// the hardware's own derivatives pick the mip level.
//
// Inputs (from cubemap.vert):
//   v_position_eye  eye space
//   v_normal_eye    eye space, interpolated (renormalised here)
//   v_position_object  object space; on water shaded per pixel
//                   (quality.water_normals = per_pixel) water.glsl replaces
//                   the interpolated normal by the height field's exact one
//                   at this point
// Uniforms (core): u_material_diffuse (linear RGB), u_material_ior,
//   u_scene_ior; from the `environment` parameter: environment_kind (2 cube
//   map, 3 analytic), environment_from_eye (eye -> world for both kinds),
//   environment_cube.
// Parameters: exact, r0_override, environment_intensity.
// Output: linear RGB, alpha 1.
#include "common.glsl"
#include "water.glsl"
#include "fresnel.glsl"
#include "sky.glsl"

in vec3 v_position_eye;
in vec3 v_normal_eye;
in vec3 v_position_object;

uniform mat3 u_normal_matrix;          // object -> eye for normals (water.glsl)
uniform vec3 u_material_diffuse;       // c_d, the diffuse colour as a uniform (docs/spec.md §7.1)
uniform float u_material_ior;          // n2, the surface's medium (water 1.33)
uniform float u_scene_ior;             // n1, the medium the eye is in (air 1)
uniform int environment_kind;          // 2 cube map, 3 analytic (effect.h FX_ENV_*)
uniform mat3 environment_from_eye;     // eye -> world
uniform samplerCube environment_cube;
uniform bool exact;                    // parameter: exact Fresnel instead of Schlick
uniform float r0_override;             // parameter: R0 when >= 0
uniform float environment_intensity;   // parameter: scales c_e

layout(location = 0) out vec4 frag_color;

void main()
{
    // Reflection geometry, eye space (fresnel.glsl): R is the reflected
    // eye vector, N the unit normal facing the viewer, cos_theta = N . V.
    vec3 N;
    float cos_theta;
    vec3 normal_eye = scn_water_normal_eye(u_normal_matrix, v_position_object,
                                           v_normal_eye);   // eye space, not unit
    vec3 R = scn_reflection_eye(v_position_eye, normal_eye, N, cos_theta);

    // Eye -> world: the cube map's faces are world axes.
    vec3 R_world = environment_from_eye * R;

    // c_e, the environment colour in the mirror direction. The kind is a
    // uniform, so this branch is uniform control flow and texture()'s
    // implicit derivatives (for the mip level) are defined. SCN_ENV_MAY_BE
    // (common.glsl) compiles the sky out where the scene binds no analytic
    // environment to this effect.
    vec3 c_e;
    if (SCN_ENV_MAY_BE(3) && environment_kind == 3)
        c_e = scn_sky_radiance(R_world);
    else
        c_e = texture(environment_cube, R_world).rgb;
    c_e *= environment_intensity;

    // F, the Fresnel coefficient, from n1 (the eye's medium) into n2.
    bool use_exact = exact || SCN_FRESNEL_EXACT != 0;
    float F = scn_fresnel_reflectance(u_scene_ior, u_material_ior, cos_theta, use_exact,
                                      r0_override);

    // c = c_e F + c_d (1 - F).
    frag_color = vec4(scn_fresnel_mix(c_e, u_material_diffuse, F), 1.0);
}
