/* render_effect_traits.c -- what an effect asks of the renderer: its
 * descriptor's flags and capabilities, and whether an object of it is drawn
 * as a ray-cast impostor. Both the program builder (render_programs.c) and
 * the mesh builder (render_meshes.c) ask, so the answers live below them
 * both. */
#include "render_internal.h"

/* ABI 1.1's flags: 0 for a 1.0 plugin, whose copied descriptor is zero
 * past its size (plugin.h). */
uint32_t scn_render_effect_flags(const struct scn_plugin *plugin)
{
    return plugin->fx.flags;
}

/* Its capabilities: a plugin built before 1.3 could not declare
 * FX_CAP_WATER_PER_PIXEL, yet every effect drawing per-pixel water got
 * SCN_WATER_PER_PIXEL 1 then, so it keeps that program. */
uint32_t scn_render_effect_caps(const struct scn_plugin *plugin)
{
    uint32_t caps = scn_render_effect_flags(plugin);
    if (plugin->fx.abi_minor < FX_ABI_MINOR_CAPABILITIES)
        caps |= FX_CAP_WATER_PER_PIXEL;
    return caps;
}

/* Is this object drawn as a ray-cast impostor? A sphere, with the quality
 * knob on, of an effect whose GLSL supports it. */
bool scn_render_object_is_impostor(const struct scn_renderer *r, int index)
{
    const struct scn_object *o = &r->scene->objects[index];
    if (!r->scene->quality.sphere_impostor || o->type != SCN_OBJECT_SPHERE)
        return false;
    int e = r->plan->materials[o->material].effect;
    return e >= 0 && (scn_render_effect_flags(&r->plan->effects[e]) & FX_FLAG_SPHERE_IMPOSTOR);
}
