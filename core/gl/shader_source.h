/* shader_source.h -- one stage's GLSL source from an effect's files, and a
 * driver's compile log mapped back to them (the part of shader.h that needs
 * no GL context). */
#ifndef SCN_SHADER_SOURCE_H
#define SCN_SHADER_SOURCE_H

#include "error.h"
#include "shader.h"

/* "#version 330 core", then `defines`, then effect_dir/file with every
 * `#include "name.glsl"` pasted in (effect_dir first, then snippet_dir; each
 * file once; nesting at most 8) and each file's lines numbered by #line so a
 * log maps back (see scn_shader_map_log). The file's own #version line is
 * blanked. Every file read is added to `files`. Returns the malloc()ed
 * source, or NULL with err set ("path:line:1: error: ..." for a bad
 * #include). */
char *scn_shader_source_assemble(const char *effect_dir, const char *snippet_dir,
                                 const char *file, const char *defines,
                                 struct scn_shader_files *files, struct scn_error *err);

/* The first error of a driver log (Mesa "N:L(C): error: ..." or NVIDIA
 * "N(L) : error ...") as "path:line:col: text" through the #line numbering
 * of scn_shader_source_assemble; "GLSL: <line>" when it names no file. */
void scn_shader_map_log(const char *log, const struct scn_shader_files *files,
                        struct scn_error *err);

#endif /* SCN_SHADER_SOURCE_H */
