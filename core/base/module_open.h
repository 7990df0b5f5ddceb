/* module_open.h -- the one home of dlopen() and dlsym() in the core: every
 * shared object the core loads (the image, model and backend modules, the
 * effect plugins, a batch's kept libraries) goes through here.
 *
 * scn_module_open() loads one of the core's own modules by file name in a
 * folder and looks up its one entry symbol, with one-line errors; the
 * caller checks the table the entry returns (its ABI number). Callers with
 * messages of their own (effects, backends) use the two primitives below
 * it, which leave the wording to them. */
#ifndef SCN_MODULE_OPEN_H
#define SCN_MODULE_OPEN_H

#include "error.h"

/* dir: the module folder (NULL or "": SCENE_MODULE_DIR). what: "model
 * module" and the like, for messages. On success *handle and *entry (the
 * symbol's address as a function pointer, to be cast to the module's entry
 * type) are set. Errors: "cannot load the WHAT PATH: dlerror" and the like. */
int scn_module_open(const char *dir, const char *file, const char *symbol, const char *what,
                    void **handle, void (**entry)(void), struct scn_error *err);

/* dlopen(path, RTLD_NOW | RTLD_LOCAL | extra_flags). RTLD_NOW: an
 * unresolved symbol is an error here, not a crash mid-frame; RTLD_LOCAL:
 * two plugins may use the same static names. NULL on failure, with *why
 * set to dlerror()'s text (never NULL). */
void *scn_dl_open(const char *path, int extra_flags, const char **why);

/* The address of `symbol` in handle as a function pointer, to be cast to
 * its entry type (POSIX: a data pointer from dlsym converts to a function
 * pointer). -1 when the library has no such symbol (*why set as above;
 * why may be NULL when only the answer matters). */
int scn_dl_entry(void *handle, const char *symbol, void (**entry)(void), const char **why);

#endif /* SCN_MODULE_OPEN_H */
