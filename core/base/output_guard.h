/* output_guard.h -- refusing an output file that is one of the inputs.
 *
 * `scene render earth.json -o textures/earth.png` would replace the texture
 * it reads; with --frames a pattern may hit the scene file itself. The
 * comparison is by device and inode (stat), so another spelling of the same
 * path, a symbolic link or a hard link is caught alike; an output that does
 * not exist yet cannot be an input.
 */
#ifndef SCN_OUTPUT_GUARD_H
#define SCN_OUTPUT_GUARD_H

#include <stdbool.h>

#include "error.h"
#include "scene.h"

/* True when both name one existing file. */
bool scn_same_file(const char *a, const char *b);

/* -1 with "OUTPUT: would overwrite WHAT (INPUT), an input; choose another
 * output" when output is `input`; `what` names it ("the scene file"). */
int scn_output_not(const char *output, const char *input, const char *what,
                   struct scn_error *err);

/* -1 when output is the scene file, a texture file or an environment's
 * sphere map or cube face of sc (every one the scene declares). */
int scn_output_not_scene_input(const char *output, const struct scene *sc,
                               struct scn_error *err);

/* The same for a batch, where one scene's output may be another's input:
 * each input named "... of SCENE" (sc->path) so the message says whose
 * it is ("out/b.png: would overwrite texture 't' of a.json, an input"). */
int scn_output_not_batch_input(const char *output, const struct scene *sc,
                               struct scn_error *err);

#endif /* SCN_OUTPUT_GUARD_H */
