/* fresnel_mix.h -- what the fresnel and cubemap effects share, written
 * once: the Fresnel mix c = c_e intensity F + c_d (1 - F) of docs/spec.md
 * §5-§7, as a parameter table (all but the environment, whose kinds and
 * doc differ) and as the CPU twin for `scene reference`. The two effects
 * differ only in where c_e comes from (a sphere map or a cube map), which
 * is the host's sample_environment's business, so the twin is the same.
 * Included by effects/fresnel/fresnel.c and effects/cubemap/cubemap.c;
 * like them it sees effect.h alone, and links no libm. */
#ifndef FRESNEL_MIX_H
#define FRESNEL_MIX_H

#include "effect.h"

/* The parameters' places in the table, which the CPU twin reads them by. */
enum { FRESNEL_ENVIRONMENT, FRESNEL_EXACT, FRESNEL_R0_OVERRIDE, FRESNEL_ENVIRONMENT_INTENSITY };

/* The table's rows after FRESNEL_ENVIRONMENT's, which each effect writes:
 * static const struct fx_param p[] = {[FRESNEL_ENVIRONMENT] = {...},
 * FRESNEL_MIX_PARAMS}; */
#define FRESNEL_MIX_PARAMS \
    [FRESNEL_EXACT] = {.name = "exact", .type = FX_PARAM_BOOL, .def = {0}, \
     .doc = "use the exact unpolarised Fresnel equations instead of Schlick's " \
            "approximation (quality.fresnel=exact turns it on for every material)"}, \
    [FRESNEL_R0_OVERRIDE] = {.name = "r0_override", .type = FX_PARAM_FLOAT, .def = {-1}, .min = -1, \
     .max = 1, \
     .doc = "reflectance at normal incidence R0 used instead of the one from the indices " \
            "when >= 0 (always through Schlick; 1: a perfect mirror)"}, \
    [FRESNEL_ENVIRONMENT_INTENSITY] = {.name = "environment_intensity", .type = FX_PARAM_FLOAT, \
     .def = {1}, .min = 0, .max = 1e6f, \
     .doc = "multiplies the environment colour c_e before the mix (1: as stored)"}

static inline double fresnel_mix_clamp01(double x)
{
    return x > 0.0 ? (x < 1.0 ? x : 1.0) : 0.0; /* fmin(fmax(x, 0), 1) without libm: NaN gives 0 */
}

/* The CPU twin (world space, double precision): the environment (a sphere
 * map, a cube map or the analytic sky, as the material names it) in the
 * mirror direction R = reflect(I, N) mixed with the diffuse colour by
 * Fresnel's reflectance, c = c_e intensity F + c_d (1 - F); lights play no
 * part. The normal is turned to face the viewer, so a surface seen from
 * behind reflects like its front. F is Schlick's with r0_override when that
 * is >= 0, else the exact equations when asked (the parameter or
 * quality.fresnel = exact), else Schlick's with R0 from the two indices. */
static inline void fresnel_mix_reference(const struct fx_reference_input *in, double rgb[3])
{
    const struct fx_reference_host *host = in->host;
    const double *I = in->incident;
    double N[3] = {in->normal[0], in->normal[1], in->normal[2]};
    double cos_theta = -(N[0] * I[0] + N[1] * I[1] + N[2] * I[2]);
    if (cos_theta < 0.0) {
        for (int i = 0; i < 3; i++)
            N[i] = -N[i];
        cos_theta = -cos_theta;
    }
    cos_theta = fresnel_mix_clamp01(cos_theta);
    double R[3], ce[3];
    host->reflect(I, N, R);
    host->sample_environment(in, in->values[FRESNEL_ENVIRONMENT].environment, R, ce);
    double n1 = in->scene_ior, n2 = in->material_ior;
    double r0_override = in->values[FRESNEL_R0_OVERRIDE].v[0];
    int exact = in->values[FRESNEL_EXACT].v[0] != 0.0 || in->quality_fresnel_exact;
    double F = r0_override >= 0.0 ? host->schlick(r0_override, cos_theta)
               : exact            ? host->fresnel_exact(n1, n2, cos_theta)
                                  : host->schlick(host->fresnel_r0(n1, n2), cos_theta);
    double intensity = in->values[FRESNEL_ENVIRONMENT_INTENSITY].v[0];
    for (int i = 0; i < 3; i++)
        rgb[i] = ce[i] * intensity * F + in->material_diffuse[i] * (1.0 - F);
}

#endif /* FRESNEL_MIX_H */
