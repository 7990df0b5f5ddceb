/* cubemap.c -- the fresnel effect's mix with a cube-map environment (an
 * optional part of the assignment, docs/spec.md §9): c = c_e R + c_d (1 - R) with c_e looked up in a
 * samplerCube along the world-space reflected eye vector.
 *
 * Callbacks: the core does not enable seamless cube-map filtering, and
 * without it GL filters each face on its own, clamping at the face's edge,
 * so every cube edge shows as a line in the reflection (worst at coarse mip
 * levels, where one texel spans a large angle). GL_TEXTURE_CUBE_MAP_SEAMLESS
 * (core since GL 3.2) makes the filter read across faces. It is context
 * state, so it is looked up once through the host's gl_proc (the plugin
 * links no GL) and enabled before each material's draw, in case anything
 * else turned it off. The third callback is its CPU twin for `scene
 * reference` (effect.h, ABI 1.2). */
#include <stddef.h>
#include <string.h>

#include "../fresnel/fresnel_mix.h"

/* GL 3.2 core, glcorearb.h; the plugin includes no GL header. */
#define CUBEMAP_GL_TEXTURE_CUBE_MAP_SEAMLESS 0x884F

typedef void (*cubemap_enable_fn)(unsigned int cap);
_Static_assert(sizeof(cubemap_enable_fn) == sizeof(void *),
               "a GL entry point must fit the host's void * (POSIX)");

struct cubemap_state {
    cubemap_enable_fn enable; /* glEnable, or NULL when the backend lacks it */
};

static struct cubemap_state cubemap_the_state;

static void *cubemap_create(const struct fx_host *host, unsigned int program, char *err,
                            size_t err_size)
{
    /* One GL context per process (effect.h: gl_proc has no context), so one
     * state serves every program built from this effect. */
    struct cubemap_state *s = &cubemap_the_state;
    s->enable = NULL;
    void *proc = host->gl_proc ? host->gl_proc("glEnable") : NULL;
    /* POSIX lets a data pointer from a get-proc be converted to a function
     * pointer; memcpy does it without ISO C's complaint about the cast. */
    if (proc)
        memcpy(&s->enable, &proc, sizeof s->enable);
    if (!s->enable)
        host->log(host, "glEnable not found: cube-map filtering stays per face (seams may show)");
    return s;
}

static void cubemap_bind(void *state, const struct fx_host *host, const struct fx_draw *draw)
{
    const struct cubemap_state *s = state;
    if (s && s->enable)
        s->enable(CUBEMAP_GL_TEXTURE_CUBE_MAP_SEAMLESS);
}

/* The environment row is this effect's; the rest, and the CPU twin, are
 * the Fresnel mix's (fresnel_mix.h). */
static const struct fx_param cubemap_params[] = {
    [FRESNEL_ENVIRONMENT] = {.name = "environment", .type = FX_PARAM_ENVIRONMENT,
     .env_kinds = FX_ENV_ACCEPTS_CUBEMAP | FX_ENV_ACCEPTS_ANALYTIC, .required = 1,
     .doc = "the environment reflected: its cube map (six faces, GL conventions), or the "
            "analytic sky with quality.environment=analytic"},
    FRESNEL_MIX_PARAMS,
};

static const struct fx_effect cubemap_effect = FX_EFFECT_DESCRIPTOR(
    .name = "cubemap",
    .summary = "cube-map reflection mixed with the diffuse colour by Fresnel "
               "(c = c_e R + c_d (1 - R), Schlick or exact), lights ignored",
    .kind = FX_KIND_SURFACE,
    .attributes = FX_ATTR_NORMAL,
    .params = cubemap_params,
    .param_count = sizeof cubemap_params / sizeof cubemap_params[0],
    .vertex_shader = "cubemap.vert",
    .fragment_shader = "cubemap.frag",
    .create = cubemap_create,
    .bind = cubemap_bind,
    .flags = FX_CAP_WATER_PER_PIXEL, /* cubemap.frag calls water.glsl */
    .reference = fresnel_mix_reference);

FX_EXPORT const struct fx_effect *fx_effect_v1(void)
{
    return &cubemap_effect;
}
