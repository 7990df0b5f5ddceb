/* assets.h -- the pixels a scene needs, read or generated on the CPU before
 * any GL: only textures the plan marks used, and only the environment kinds
 * an effect will sample. */
#ifndef SCN_ASSETS_H
#define SCN_ASSETS_H

#include "image.h"
#include "mipmap.h"
#include "plan.h"
#include "scene.h"

struct scn_env_assets {
    struct scn_image spheremap; /* width 0 when not loaded */
    struct scn_image faces[6];  /* +x -x +y -y +z -z; width 0 when not loaded */
    /* Their levels below level 0 where made on the CPU (mipmap.h: files
     * only, with sides that halve evenly); count 0 otherwise. */
    struct scn_mips spheremap_mips, face_mips[6];
};

struct scn_assets {
    struct scn_image *textures;     /* per scene texture; width 0 when unused */
    struct scn_mips *texture_mips;  /* per scene texture, as the environments' */
    struct scn_env_assets *environments; /* per scene environment */
    double load_seconds;            /* wall time spent reading/generating */
    int cache_hits, cache_misses;   /* image files from / not from texcache.h */
    /* With a share (a batch): the image files read and the textures
     * generated, and how many of each an earlier scene had made already. */
    int files_read, files_shared, generated, generated_shared;
    struct scn_texshare *share;     /* during the load only */
};

struct scn_texshare;

int scn_assets_load(const struct scene *scene, const struct scn_plan *plan,
                    struct scn_assets *assets, struct scn_error *err);
/* The same, image files taken from and given to share (texshare.h; NULL:
 * none), as a batch's scenes do. */
int scn_assets_load_shared(const struct scene *scene, const struct scn_plan *plan,
                           struct scn_texshare *share, struct scn_assets *assets,
                           struct scn_error *err);
/* What `scene check` runs: every image file the plan uses read and checked
 * exactly as scn_assets_load does (so check and render give the same
 * message), one at a time and dropped; generated images are not made (their
 * names and sizes were checked with the scene). */
int scn_assets_check_files(const struct scene *scene, const struct scn_plan *plan,
                           struct scn_error *err);
void scn_assets_free(struct scn_assets *assets, const struct scene *scene);

#endif /* SCN_ASSETS_H */
