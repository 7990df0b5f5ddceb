/* model_internal.h -- between model.c (the module, the checks, the build
 * of a mesh) and model_share.c (one import per model file, shared). */
#ifndef SCN_MODEL_INTERNAL_H
#define SCN_MODEL_INTERNAL_H

#include "model.h"
#include "model_module.h"

/* path through our checks (model.h) and the module's open(), on the
 * import thread: 0 with the module and its import, else -1 with
 * "PATH: ..." in err. */
int scn_model_import_file(const char *path, const struct scn_model_module **mod,
                          struct scn_model_import **out, struct scn_error *err);

/* The mesh from the module's parts, checked, placed and completed (model.h's
 * scn_model_load without the import); *out untouched on failure. */
int scn_model_build(const char *path, const struct scn_model_data *d, uint32_t attributes,
                    enum scn_tangents mode, struct scn_mesh *out,
                    struct scn_model_report *report, struct scn_error *err);

#endif /* SCN_MODEL_INTERNAL_H */
