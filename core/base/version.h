/* version.h -- the one place the version of scene is written, and the ABI
 * numbers a build speaks (`scene --version` prints them). */
#ifndef SCN_VERSION_H
#define SCN_VERSION_H

#define SCN_VERSION "0.16.0"

struct scn_version_info {
    const char *version;                   /* SCN_VERSION */
    int effect_abi_major, effect_abi_minor; /* effect.h: what plugins are built against */
    int image_module_abi;                  /* image_module.h: what image_oiio.so must match */
};

void scn_version_get(struct scn_version_info *v);

#endif /* SCN_VERSION_H */
