/* shader.c -- GLSL programs: each stage's source (shader_source.c) compiled
 * and linked, errors mapped back to the effect's files; in a batch, a
 * program of byte-identical sources taken from the share (program_share.h)
 * with its uniforms as after link (uniform_snapshot.h) instead. */
#include "shader.h"

#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "effect.h"
#include "file_read.h"
#include "gl.h"
#include "program_share.h"
#include "shader_source.h"
#include "uniform_snapshot.h"

/* Did a compile (a shader) or a link (a program) fail? Then log holds the
 * driver's log, NUL-terminated (empty when it gave none). The same steps
 * for either kind of object, with GL's two sets of calls. */
static bool failed_with_log(GLuint object, bool is_program, char *log, size_t size)
{
    GLint ok = 0;
    if (is_program)
        glGetProgramiv(object, GL_LINK_STATUS, &ok);
    else
        glGetShaderiv(object, GL_COMPILE_STATUS, &ok);
    if (ok)
        return false;
    log[0] = '\0';
    if (is_program)
        glGetProgramInfoLog(object, (GLsizei)size, NULL, log);
    else
        glGetShaderInfoLog(object, (GLsizei)size, NULL, log);
    log[size - 1] = '\0';
    return true;
}

static unsigned int compile_stage(GLenum stage, const char *source,
                                  const struct scn_shader_files *files, struct scn_error *err)
{
    GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, NULL);
    glCompileShader(shader);
    char log[4096];
    if (failed_with_log(shader, false, log, sizeof log)) {
        scn_shader_map_log(log, files, err);
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

/* Link two compiled stages, attributes at effect.h's fixed locations (in
 * addition to any layout qualifiers); -1 with the driver's first line. */
static int link_stages(const GLuint shaders[2], const char *effect_dir, const char *vertex_file,
                       const char *fragment_file, GLuint *program, struct scn_error *err)
{
    GLuint prog = glCreateProgram();
    glAttachShader(prog, shaders[0]);
    glAttachShader(prog, shaders[1]);
    glBindAttribLocation(prog, FX_LOCATION_POSITION, "a_position");
    glBindAttribLocation(prog, FX_LOCATION_NORMAL, "a_normal");
    glBindAttribLocation(prog, FX_LOCATION_UV, "a_uv");
    glBindAttribLocation(prog, FX_LOCATION_TANGENT, "a_tangent");
    glLinkProgram(prog);
    char log[4096];
    if (failed_with_log(prog, true, log, sizeof log)) {
        char *nl = strchr(log, '\n');
        if (nl)
            *nl = '\0';
        glDeleteProgram(prog);
        return scn_fail(err, "%s/%s + %s: link error: %s", effect_dir, vertex_file,
                        fragment_file, log);
    }
    *program = prog;
    return 0;
}

/* Link the two stages when both compiled (rc 0), then let them go either
 * way: a linked program keeps what it needs of them. Returns rc, or
 * link_stages's result. */
static int link_compiled(GLuint shaders[2], int rc, const char *effect_dir,
                         const char *vertex_file, const char *fragment_file, GLuint *program,
                         struct scn_error *err)
{
    if (rc == 0)
        rc = link_stages(shaders, effect_dir, vertex_file, fragment_file, program, err);
    for (int s = 0; s < 2; s++)
        if (shaders[s])
            glDeleteShader(shaders[s]);
    return rc;
}

int scn_shader_build(const char *effect_dir, const char *snippet_dir, const char *vertex_file,
                     const char *fragment_file, const char *defines, unsigned int *program,
                     struct scn_shader_files *files, struct scn_error *err)
{
    struct scn_shader_files local;
    memset(&local, 0, sizeof local);
    const char *names[2] = {vertex_file, fragment_file};
    const GLenum stages[2] = {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER};
    GLuint shaders[2] = {0, 0};
    int rc = 0;
    /* Stage by stage: a vertex stage that does not compile is reported
     * before the fragment stage's files are even read. */
    for (int s = 0; s < 2 && rc == 0; s++) {
        char *src = scn_shader_source_assemble(effect_dir, snippet_dir, names[s], defines,
                                               &local, err);
        if (!src) {
            rc = -1;
        } else {
            shaders[s] = compile_stage(stages[s], src, &local, err);
            if (!shaders[s])
                rc = -1;
        }
        free(src);
    }
    GLuint prog = 0;
    rc = link_compiled(shaders, rc, effect_dir, vertex_file, fragment_file, &prog, err);
    if (rc != 0) {
        scn_shader_files_free(&local);
        return -1;
    }
    *program = prog;
    if (files)
        *files = local;
    else
        scn_shader_files_free(&local);
    return 0;
}

/* --- programs shared by a batch's scenes --------------------------------- */

/* Compile and link sources already assembled; on success the program is
 * offered to the share with its uniforms' values after link. */
static int link_and_keep(struct scn_program_share *share, char *const sources[2],
                         const struct scn_shader_files *files, const char *effect_dir,
                         const char *vertex_file, const char *fragment_file, GLuint *program,
                         enum scn_shader_origin *origin, struct scn_error *err)
{
    const GLenum stages[2] = {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER};
    GLuint shaders[2] = {0, 0};
    int rc = 0;
    for (int s = 0; s < 2 && rc == 0; s++) {
        shaders[s] = compile_stage(stages[s], sources[s], files, err);
        if (!shaders[s])
            rc = -1;
    }
    GLuint prog = 0;
    rc = link_compiled(shaders, rc, effect_dir, vertex_file, fragment_file, &prog, err);
    if (rc < 0)
        return -1;
    struct scn_uniform_snapshot *snapshot = NULL;
    int shareable = scn_uniform_snapshot_take(prog, &snapshot, err);
    if (shareable < 0) {
        glDeleteProgram(prog);
        return -1;
    }
    *origin = SCN_SHADER_LINKED;
    if (shareable == 1) {
        struct scn_shared_program kept = {prog, snapshot};
        if (scn_program_share_put(share, sources[0], sources[1], &kept, err) < 0) {
            scn_uniform_snapshot_free(snapshot);
            glDeleteProgram(prog);
            return -1;
        }
        *origin = SCN_SHADER_KEPT;
    }
    *program = prog;
    return 0;
}

int scn_shader_build_shared(const char *effect_dir, const char *snippet_dir,
                            const char *vertex_file, const char *fragment_file,
                            const char *defines, struct scn_program_share *share,
                            unsigned int *program, struct scn_shader_files *files,
                            enum scn_shader_origin *origin, struct scn_error *err)
{
    if (!share) {
        *origin = SCN_SHADER_LINKED;
        return scn_shader_build(effect_dir, snippet_dir, vertex_file, fragment_file, defines,
                                program, files, err);
    }
    struct scn_shader_files local;
    memset(&local, 0, sizeof local);
    char *sources[2] = {NULL, NULL};
    sources[0] = scn_shader_source_assemble(effect_dir, snippet_dir, vertex_file, defines,
                                            &local, err);
    if (sources[0])
        sources[1] = scn_shader_source_assemble(effect_dir, snippet_dir, fragment_file,
                                                defines, &local, err);
    int rc = 0;
    if (!sources[1]) {
        /* Some file could not be read: the unshared build reports the
         * same first error a render alone would (a vertex stage's compile
         * error before a fragment file's). */
        *origin = SCN_SHADER_LINKED;
        rc = scn_shader_build(effect_dir, snippet_dir, vertex_file, fragment_file, defines,
                              program, files, err);
        scn_shader_files_free(&local);
        free(sources[0]);
        return rc;
    }
    struct scn_shared_program reused;
    if (scn_program_share_take(share, sources[0], sources[1], &reused) == 1) {
        scn_uniform_snapshot_restore(reused.program, reused.snapshot);
        *program = reused.program;
        *origin = SCN_SHADER_REUSED;
    } else {
        rc = link_and_keep(share, sources, &local, effect_dir, vertex_file, fragment_file,
                           program, origin, err);
    }
    free(sources[0]);
    free(sources[1]);
    if (rc == 0 && files)
        *files = local;
    else
        scn_shader_files_free(&local);
    return rc;
}

static void delete_shared(const struct scn_shared_program *p, void *ctx)
{
    (void)ctx;
    glDeleteProgram(p->program);
    scn_uniform_snapshot_free(p->snapshot);
}

void scn_shader_share_free(struct scn_program_share *share)
{
    scn_program_share_free(share, delete_shared, NULL);
}

void scn_shader_share_release(struct scn_program_share *share, unsigned int program)
{
    if (!scn_program_share_release(share, program))
        glDeleteProgram(program);
}

int scn_shader_files_changed(const struct scn_shader_files *files)
{
    for (int i = 0; i < files->count; i++) {
        struct stat st;
        if (stat(files->paths[i], &st) != 0)
            continue; /* an editor may be mid-save; look again next time */
        if (st.st_mtim.tv_sec != files->mtimes[i].tv_sec ||
            st.st_mtim.tv_nsec != files->mtimes[i].tv_nsec)
            return 1;
    }
    return 0;
}

void scn_shader_files_refresh(struct scn_shader_files *files)
{
    for (int i = 0; i < files->count; i++) {
        struct stat st;
        if (stat(files->paths[i], &st) == 0)
            files->mtimes[i] = st.st_mtim;
    }
}

void scn_shader_files_free(struct scn_shader_files *files)
{
    for (int i = 0; i < files->count; i++)
        free(files->paths[i]);
    memset(files, 0, sizeof *files);
}
