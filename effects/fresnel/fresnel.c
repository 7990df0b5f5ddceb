/* fresnel.c -- the water shader (docs/spec.md §5-§7): the environment seen in
 * the reflected eye vector, from a sphere map (or the analytic sky), mixed
 * with the material's diffuse colour by the Fresnel coefficient (Schlick's
 * approximation, or the exact equations). Pure data for the GL path: the
 * core compiles fresnel.vert/fresnel.frag and binds each parameter to its
 * uniform. Its one callback is its CPU twin for `scene reference`
 * (effect.h, ABI 1.2). */
#include "fresnel_mix.h"

static const struct fx_param fresnel_params[] = {
    [FRESNEL_ENVIRONMENT] = {.name = "environment", .type = FX_PARAM_ENVIRONMENT,
     .env_kinds = FX_ENV_ACCEPTS_SPHEREMAP | FX_ENV_ACCEPTS_ANALYTIC, .required = 1,
     .doc = "the environment reflected: its sphere map (docs/spec.md §5), or the analytic sky "
            "with quality.environment=analytic"},
    FRESNEL_MIX_PARAMS,
};

static const struct fx_effect fresnel_effect = FX_EFFECT_DESCRIPTOR(
    .name = "fresnel",
    .summary = "sphere-map reflection mixed with the diffuse colour by Fresnel "
               "(c = c_e R + c_d (1 - R), Schlick or exact), lights ignored",
    .kind = FX_KIND_SURFACE,
    .attributes = FX_ATTR_NORMAL,
    .params = fresnel_params,
    .param_count = sizeof fresnel_params / sizeof fresnel_params[0],
    .vertex_shader = "fresnel.vert",
    .fragment_shader = "fresnel.frag",
    .flags = FX_CAP_WATER_PER_PIXEL, /* fresnel.frag calls water.glsl */
    .reference = fresnel_mix_reference);

FX_EXPORT const struct fx_effect *fx_effect_v1(void)
{
    return &fresnel_effect;
}
