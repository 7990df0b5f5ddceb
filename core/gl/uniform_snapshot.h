/* uniform_snapshot.h -- the values of a linked program's default-block
 * uniforms, taken right after link and put back later, so that a program
 * reused by another scene of a batch (program_share.h) starts exactly as
 * a freshly linked one: GL keeps uniform values in the program object, and
 * a uniform one scene set but the next leaves alone would otherwise leak
 * into the second scene's image.
 *
 * Needs the program's context current. */
#ifndef SCN_UNIFORM_SNAPSHOT_H
#define SCN_UNIFORM_SNAPSHOT_H

#include "error.h"

struct scn_uniform_snapshot;

/* Every active uniform's values, each array element by its own location:
 * 1 with *out set; 0 when the program has something a snapshot cannot
 * restore (a uniform block, or a uniform of a type it does not handle),
 * *out untouched: such a program is simply not shared; -1 out of memory. */
int scn_uniform_snapshot_take(unsigned int program, struct scn_uniform_snapshot **out,
                              struct scn_error *err);
/* Set every uniform back to its snapshot value; leaves no program in use. */
void scn_uniform_snapshot_restore(unsigned int program, const struct scn_uniform_snapshot *snap);
void scn_uniform_snapshot_free(struct scn_uniform_snapshot *snap);

#endif /* SCN_UNIFORM_SNAPSHOT_H */
