/* phong.c -- textured Phong from the first light, as fixed-function OpenGL
 * draws the staff scenes (docs/spec.md §1, README.md): the default effect of a
 * material that names none. Pure data: the core compiles
 * phong.vert/phong.frag and binds each parameter to its uniform; its GLSL
 * also ray-casts sphere impostors (FX_FLAG_SPHERE_IMPOSTOR). Its one
 * callback is its CPU twin for `scene reference` (effect.h, ABI 1.2). */
#include "effect.h"

/* The parameters' places in the table, which the CPU twin reads them by. */
enum { PHONG_ATTENUATION, PHONG_SEPARATE_SPECULAR };

static const struct fx_param phong_params[] = {
    [PHONG_ATTENUATION] = {.name = "attenuation", .type = FX_PARAM_FLOAT, .def = {1}, .min = 0, .max = 1,
     .doc = "the light attenuation factor a of docs/spec.md §4 multiplying the whole colour (1: none)"},
    [PHONG_SEPARATE_SPECULAR] = {.name = "separate_specular", .type = FX_PARAM_BOOL, .def = {0}, .min = 0, .max = 1,
     .doc = "GL_SEPARATE_SPECULAR_COLOR: the specular added after the texture "
            "(false: GL_SINGLE_COLOR, the lit colour clamped, then times the texture)"},
};

static double min_of(double a, double b)
{
    return b < a || a != a ? b : a; /* fmin's answer, without libm */
}

/* The CPU twin, from the formula above (world space, double precision):
 * c = min(ambient k_a + sum over lights of (light k_d N.L + light k_s (R.V)^n), 1) b
 * (GL_SINGLE_COLOR), or with separate_specular
 * c = min(min(ambient k_a + light k_d N.L, 1) b + min(light k_s (R.V)^n, 1), 1),
 * either times the attenuation a; b the material's texture (white without). */
static void phong_reference(const struct fx_reference_input *in, double rgb[3])
{
    double b[3] = {1, 1, 1};
    if (in->material_texture)
        in->host->sample_texture(in, in->material_texture, in->uv[0], in->uv[1], b);
    double ambient[3], diffuse[3] = {0, 0, 0}, specular[3] = {0, 0, 0};
    for (int i = 0; i < 3; i++)
        ambient[i] = in->ambient[i] * in->material_ambient[i];
    /* Every light (ABI 1.5), summed before the clamp as the GLSL sums
     * them; a host without the arrays gives light 0 alone. */
    int lights = FX_REFERENCE_HAS_LIGHTS(in) ? in->lights_count : in->light_count > 0;
    for (int l = 0; l < lights; l++) {
        const double *toward = FX_REFERENCE_HAS_LIGHTS(in) ? in->lights_toward[l] : in->light;
        const double *color = FX_REFERENCE_HAS_LIGHTS(in) ? in->lights_color[l] : in->light_color;
        double gate = FX_REFERENCE_HAS_LIGHTS(in) ? in->lights_gate[l] : in->light_gate;
        double d, sp;
        in->host->light_terms(in->normal, toward, in->view, in->material_shininess, gate, &d,
                              &sp);
        for (int i = 0; i < 3; i++) {
            diffuse[i] += color[i] * in->material_diffuse[i] * d;
            specular[i] += color[i] * in->material_specular[i] * sp;
        }
    }
    int separate = in->values[PHONG_SEPARATE_SPECULAR].v[0] != 0.0;
    for (int i = 0; i < 3; i++) {
        if (separate)
            rgb[i] = min_of(min_of(ambient[i] + diffuse[i], 1.0) * b[i] +
                            min_of(specular[i], 1.0), 1.0);
        else
            rgb[i] = min_of(ambient[i] + diffuse[i] + specular[i], 1.0) * b[i];
        rgb[i] *= in->values[PHONG_ATTENUATION].v[0];
    }
}

static const struct fx_effect phong_effect = FX_EFFECT_DESCRIPTOR(
    .name = "phong",
    .summary = "textured Phong from the first light as fixed-function GL: "
               "min(ambient + diffuse*N.L + specular*(R.V)^n, 1) * tex",
    .kind = FX_KIND_SURFACE,
    .attributes = FX_ATTR_NORMAL | FX_ATTR_UV,
    .params = phong_params,
    .param_count = sizeof phong_params / sizeof phong_params[0],
    .vertex_shader = "phong.vert",
    .fragment_shader = "phong.frag",
    /* phong.vert/.frag have the SCN_SPHERE_IMPOSTOR path (ray-cast spheres). */
    .flags = FX_CAP_SPHERE_IMPOSTOR,
    .reference = phong_reference);

FX_EXPORT const struct fx_effect *fx_effect_v1(void)
{
    return &phong_effect;
}
