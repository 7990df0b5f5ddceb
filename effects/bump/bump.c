/* bump.c -- tangent-space normal mapping (docs/spec.md §3): per-pixel
 * Phong from the first light with the normal read from a normal map. Pure
 * data: the core compiles bump.vert/bump.frag, builds the tangent attribute
 * and binds each parameter to the uniform of the same name. Its one
 * callback is its CPU twin for `scene reference` (effect.h, ABI 1.2). */
#include "effect.h"

/* The parameters' places in the table, which the CPU twin reads them by. */
enum { BUMP_NORMAL_MAP, BUMP_FLIP_GREEN, BUMP_STRENGTH, BUMP_ATTENUATION, BUMP_SELF_SHADOW };

static const struct fx_param bump_params[] = {
    [BUMP_NORMAL_MAP] = {.name = "normal_map", .type = FX_PARAM_TEXTURE2D, .required = 1,
     .doc = "tangent-space normal map, encoded 0.5 + 0.5 n (red +u, green +v, blue out)"},
    [BUMP_FLIP_GREEN] = {.name = "flip_green", .type = FX_PARAM_BOOL, .def = {0}, .min = 0, .max = 1,
     .doc = "true for DirectX-convention maps (green points down the image, -v)"},
    [BUMP_STRENGTH] = {.name = "strength", .type = FX_PARAM_FLOAT, .def = {1}, .min = 0, .max = 4,
     .doc = "scales the map's x and y before renormalising (0 flat, 1 as stored)"},
    [BUMP_ATTENUATION] = {.name = "attenuation", .type = FX_PARAM_FLOAT, .def = {1}, .min = 0, .max = 1,
     .doc = "the light attenuation factor a of docs/spec.md §4 multiplying the whole colour (1: none)"},
    [BUMP_SELF_SHADOW] = {.name = "self_shadow", .type = FX_PARAM_FLOAT, .def = {8}, .min = 0, .max = 1000,
     .doc = "slope k of the self-shadow ramp clamp(k L.z, 0, 1) on the direct light "
            "(0: none, docs/spec.md §4's formula exactly)"},
};

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* fmin's and fmax's answers, without libm (plugins link only libc). */
static double min_of(double a, double b)
{
    return b < a || a != a ? b : a;
}

static double max_of(double a, double b)
{
    return b > a || a != a ? b : a;
}

/* The CPU twin (world space, double precision), docs/spec.md §4:
 * c = (v_a b + s (v_d b + v_s)) a, unclamped (the framebuffer clamps), with
 * Phong's v_d, v_s for the normal read from the map: its texel n = 2c - 1
 * (red +u, green +v, blue out of the surface), its tilt scaled by
 * strength, in the tangent frame (T, B, N); s = clamp(self_shadow L.N, 0, 1)
 * on the geometric normal N, or 1 with self_shadow 0. */
static void bump_reference(const struct fx_reference_input *in, double rgb[3])
{
    const struct fx_reference_host *host = in->host;
    double b[3] = {1, 1, 1};
    if (in->material_texture)
        host->sample_texture(in, in->material_texture, in->uv[0], in->uv[1], b);
    double ambient[3], diffuse[3] = {0, 0, 0}, specular[3] = {0, 0, 0};
    for (int i = 0; i < 3; i++)
        ambient[i] = in->ambient[i] * in->material_ambient[i];
    if (in->light_count > 0) {
        double nc[3];
        host->sample_texture(in, in->values[BUMP_NORMAL_MAP].texture, in->uv[0], in->uv[1], nc);
        double n[3] = {2.0 * nc[0] - 1.0, 2.0 * nc[1] - 1.0, 2.0 * nc[2] - 1.0};
        if (in->values[BUMP_FLIP_GREEN].v[0] != 0.0)
            n[1] = -n[1];
        double strength = in->values[BUMP_STRENGTH].v[0];
        n[0] *= strength;
        n[1] *= strength;
        n[2] = max_of(n[2], 0.0);
        const double flat[3] = {0, 0, 1};
        double nt[3];
        host->unit_or(n, flat, nt);
        const double *T = in->tangent, *B = in->bitangent;
        double nw[3], N[3];
        for (int i = 0; i < 3; i++)
            nw[i] = nt[0] * T[i] + nt[1] * B[i] + nt[2] * in->normal[i];
        host->unit_or(nw, in->normal, N);
        /* Every light (ABI 1.5; light 0 alone from an older host), each
         * with the self-shadow ramp on the geometric N.L (README). */
        int all = FX_REFERENCE_HAS_LIGHTS(in);
        int lights = all ? in->lights_count : 1;
        double self_shadow = in->values[BUMP_SELF_SHADOW].v[0];
        for (int l = 0; l < lights; l++) {
            const double *toward = all ? in->lights_toward[l] : in->light;
            const double *color = all ? in->lights_color[l] : in->light_color;
            double gate = all ? in->lights_gate[l] : in->light_gate;
            double shadow = 1.0, lz = dot3(toward, in->normal);
            if (self_shadow > 0.0)
                shadow = lz > gate ? min_of(max_of(lz * self_shadow, 0.0), 1.0) : 0.0;
            double d, sp;
            host->light_terms(N, toward, in->view, in->material_shininess, gate, &d, &sp);
            for (int i = 0; i < 3; i++) {
                diffuse[i] += shadow * color[i] * in->material_diffuse[i] * d;
                specular[i] += shadow * color[i] * in->material_specular[i] * sp;
            }
        }
    }
    for (int i = 0; i < 3; i++)
        rgb[i] = ((ambient[i] + diffuse[i]) * b[i] + specular[i]) *
                 in->values[BUMP_ATTENUATION].v[0];
}

static const struct fx_effect bump_effect = FX_EFFECT_DESCRIPTOR(
    .name = "bump",
    .summary = "tangent-space normal mapping: per-pixel Phong in tangent space, "
               "c = (ambient*tex + diffuse*tex + specular) * a",
    .kind = FX_KIND_SURFACE,
    .attributes = FX_ATTR_NORMAL | FX_ATTR_UV | FX_ATTR_TANGENT,
    .params = bump_params,
    .param_count = sizeof bump_params / sizeof bump_params[0],
    .vertex_shader = "bump.vert",
    .fragment_shader = "bump.frag",
    .reference = bump_reference);

FX_EXPORT const struct fx_effect *fx_effect_v1(void)
{
    return &bump_effect;
}
