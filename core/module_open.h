/* module_open.h -- dlopen() of one of the core's own modules by file name in
 * a folder, and the lookup of its one entry symbol, with one-line errors.
 * The caller checks the table the entry returns (its ABI number). */
#ifndef SCN_MODULE_OPEN_H
#define SCN_MODULE_OPEN_H

#include "error.h"

/* dir: the module folder (NULL or "": SCENE_MODULE_DIR). what: "model
 * module" and the like, for messages. On success *handle and *entry (the
 * symbol's address as a function pointer, to be cast to the module's entry
 * type) are set. Errors: "cannot load the WHAT PATH: dlerror" and the like. */
int scn_module_open(const char *dir, const char *file, const char *symbol, const char *what,
                    void **handle, void (**entry)(void), struct scn_error *err);

#endif /* SCN_MODULE_OPEN_H */
