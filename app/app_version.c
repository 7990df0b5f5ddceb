/* app_version.c -- what `--version` prints, for every command. */
#include <stdio.h>

#include "commands.h"
#include "libscene.h"

void app_print_version(FILE *out)
{
    struct scn_version_info v;
    scn_version_get(&v);
    fprintf(out, "scene %s\neffect ABI %d.%d\nimage module ABI %d\n", v.version,
            v.effect_abi_major, v.effect_abi_minor, v.image_module_abi);
}
