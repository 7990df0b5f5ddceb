/* budget.h -- how much memory a scene will take, estimated from the scene
 * and its plan before anything big is allocated, and the budget it must
 * fit in; and how much baking its generated environments will cost.
 *
 * The estimate counts what grows with the scene: each object's mesh (the
 * attributes its effect asked for, kept on the CPU and copied once by the
 * GL driver), every texture and environment (the decoded or baked image
 * plus the GL copy with its full mip chain, both alive while uploading),
 * and the render targets (colour and depth, MSAA copies, read-back). The
 * libraries' own fixed cost (Mesa, OpenImageIO: ~100-200 MB) is not in it.
 */
#ifndef SCN_BUDGET_H
#define SCN_BUDGET_H

#include <stdbool.h>
#include <stdint.h>

#include "error.h"
#include "plan.h"
#include "scene.h"

struct scn_estimate {
    uint64_t meshes, textures, environments, targets;
    uint64_t total;
    /* Texels the generated environments bake (each the analytic sky at
     * 2x2 samples): the CPU time a scene asks for before its first frame. */
    uint64_t bake_texels;
    /* The mesh object whose model file counts most (NULL: none), for the
     * message: its path is the scene's. */
    const char *largest_model;
    uint64_t largest_model_bytes;
};

enum scn_estimate_mode {
    SCN_ESTIMATE_GL = 0,   /* render, check, bench, view: meshes and GL targets */
    SCN_ESTIMATE_REFERENCE /* the CPU ray-cast reference: no meshes, a float image */
};

/* A mesh object of an OBJ or PLY file counts SCN_MODEL_BYTES_PER_FILE_BYTE
 * times its model file's size: its vertex count is unknown before Assimp
 * has read it (a glTF counts what it says it holds, external buffers and
 * all: model_estimate.c). Measured
 * (peak RSS over a one-sphere scene, OSMesa): a 40.7 MB OBJ sphere of 180k
 * vertices +150 MB (3.7 times the file); the 0.94 MB glTF knot +15 MB, most
 * of it Assimp's own library, a fixed cost this estimate leaves out like
 * Mesa's and OpenImageIO's. */
#define SCN_MODEL_BYTES_PER_FILE_BYTE 8
/* Texture files are asked for their size (headers only, scn_image_probe);
 * one whose header cannot be read counts as nothing (loading it fails next,
 * with its own message). Returns -1 only when err is filled. */
int scn_estimate_scene(const struct scene *scene, const struct scn_plan *plan, int width,
                       int height, bool float_target, enum scn_estimate_mode mode,
                       struct scn_estimate *out, struct scn_error *err);

/* The default budget: three quarters of the machine's physical memory, or
 * the address-space limit (ulimit -v) when that is smaller. 0 if unknown. */
uint64_t scn_memory_default_budget(void);

/* "512M", "2G", "1.5GiB", "3000000000": a size in bytes (K, M, G, T are
 * powers of 1024, with or without a trailing "B" or "iB"). -1 for
 * anything else, zero, or more than 2^62. */
int scn_parse_memory_size(const char *text, uint64_t *bytes);

/* "1.9 GiB": bytes for a message. */
void scn_format_bytes(uint64_t bytes, char *out, size_t size);

/* -1 with one line ("SCENE: needs about X of memory (...), over the budget
 * of Y; ...") when e->total exceeds budget (0: no budget known). */
int scn_budget_check(const struct scn_estimate *e, uint64_t budget, const char *scene_path,
                     struct scn_error *err);

/* Before a model's textures are looked up by role (which imports the
 * model: assets.c), and so before scn_estimate_scene can see their files:
 * -1 with one line when importing a used texture's model alone would pass
 * the budget (its reader cost, model_estimate.c). */
int scn_budget_check_model_textures(const struct scene *scene, const struct scn_plan *plan,
                                    uint64_t budget, struct scn_error *err);

/* Bakes above this many texels take more than about half a minute of one
 * core (measured: ~2.5M texels in 13 s on a loaded 2-core machine). */
#define SCN_BAKE_TEXELS_WARN (8u << 20)

#endif /* SCN_BUDGET_H */
