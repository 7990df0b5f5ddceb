/* shader.h -- GLSL programs from effect files: #include of snippets, the
 * core's prelude and defines, driver logs mapped back to file:line, and
 * the programs a batch's scenes share. */
#ifndef SCN_SHADER_H
#define SCN_SHADER_H

#include <stddef.h>
#include <time.h>

#include "error.h"

#define SCN_SHADER_MAX_FILES 32

/* The files a program was built from, with their modification times, so
 * `scene view` can rebuild it when one changes. */
struct scn_shader_files {
    char *paths[SCN_SHADER_MAX_FILES];
    struct timespec mtimes[SCN_SHADER_MAX_FILES];
    int count;
};

/* Build a program from vertex and fragment files in effect_dir. `#include
 * "name.glsl"` is looked up in effect_dir, then snippet_dir (nesting depth
 * at most 8); each file is pasted at most once per stage. The core prepends
 * "#version 330 core" and `defines` (lines "#define NAME VALUE"); an
 * effect's own #version line is blanked. Attributes are bound to the fixed
 * locations of effect.h (a_position, a_normal, a_uv, a_tangent) in addition
 * to any layout qualifiers. On a compile or link error returns -1 with the
 * first error as "path:line:col: error: text" (line from the driver's log,
 * mapped through #line to the file it came from). */
int scn_shader_build(const char *effect_dir, const char *snippet_dir, const char *vertex_file,
                     const char *fragment_file, const char *defines, unsigned int *program,
                     struct scn_shader_files *files, struct scn_error *err);

/* --- programs shared by a batch's scenes (program_share.h) ------------- */

struct scn_program_share;

/* Where scn_shader_build_shared's program came from, and so who frees it. */
enum scn_shader_origin {
    SCN_SHADER_LINKED, /* linked now, the caller's: glDeleteProgram it */
    SCN_SHADER_KEPT,   /* linked now and kept by the share: scn_shader_share_release */
    SCN_SHADER_REUSED, /* an earlier scene's, its uniforms as after link: release too */
};

/* scn_shader_build, but a program the share keeps from byte-identical
 * sources (both stages, as assembled with these defines) and no renderer holds
 * now is reused, with every uniform set back to its value after link
 * (uniform_snapshot.h), instead of compiled and linked again; a newly
 * linked one is kept by the share unless its uniforms cannot be
 * snapshotted. share NULL: exactly scn_shader_build (SCN_SHADER_LINKED).
 * The files are those the sources were assembled from either way. */
int scn_shader_build_shared(const char *effect_dir, const char *snippet_dir,
                            const char *vertex_file, const char *fragment_file,
                            const char *defines, struct scn_program_share *share,
                            unsigned int *program, struct scn_shader_files *files,
                            enum scn_shader_origin *origin, struct scn_error *err);
/* A holder is done with a program of origin KEPT or REUSED: back to the
 * share for the next scene (or deleted, should the share not keep it). */
void scn_shader_share_release(struct scn_program_share *share, unsigned int program);
/* Delete every program the share keeps and free it, with the context that
 * made them still current; NULL: nothing. */
void scn_shader_share_free(struct scn_program_share *share);

/* True when any file's modification time differs from when it was built. */
int scn_shader_files_changed(const struct scn_shader_files *files);
/* Record the files' current modification times as seen. */
void scn_shader_files_refresh(struct scn_shader_files *files);
void scn_shader_files_free(struct scn_shader_files *files);


#endif /* SCN_SHADER_H */
