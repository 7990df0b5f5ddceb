/* version.c -- the version and ABI numbers of this build (version.h). */
#include "version.h"

#include "effect.h"
#include "image_module.h"

void scn_version_get(struct scn_version_info *v)
{
    v->version = SCN_VERSION;
    v->effect_abi_major = FX_ABI_MAJOR;
    v->effect_abi_minor = FX_ABI_MINOR;
    v->image_module_abi = SCN_IMAGE_MODULE_ABI;
}
