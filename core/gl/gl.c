/* gl.c -- loading the GL function table from a backend (see gl.h). */
#include "gl.h"

#include <stdio.h>
#include <string.h>

struct scn_gl_table scn_gl;

int scn_gl_load(void *(*get_proc)(void *ctx, const char *name), void *ctx,
                struct scn_error *err)
{
    struct scn_gl_table table;
    memset(&table, 0, sizeof table);
    /* Converting a void * to a function pointer is what every GL loader does;
     * POSIX guarantees it for dlsym, and the backends' get-proc functions
     * return entry points the same way. */
#define SCN_GL_LOAD(ret, name, params)                                          \
    {                                                                           \
        void *p = get_proc(ctx, "gl" #name);                                    \
        if (!p)                                                                 \
            return scn_fail(err, "the GL context has no entry point gl%s", #name); \
        memcpy(&table.name, &p, sizeof p);                                      \
    }
    SCN_GL_FUNCTIONS(SCN_GL_LOAD)
#undef SCN_GL_LOAD
    scn_gl = table;
    return 0;
}

const char *scn_gl_renderer(void)
{
    static char text[512];
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    const char *version = (const char *)glGetString(GL_VERSION);
    snprintf(text, sizeof text, "%s / %s", renderer ? renderer : "?", version ? version : "?");
    return text;
}

/* Identified by name rather than measured with a probe render at start-up:
 * the defect is a property of llvmpipe's sampler (every version this
 * project has run on), a probe would cost every start a render of its own
 * plus a threshold to tune, and a name check cannot misfire on a loaded
 * machine. The figures that justify it are in docs/tradeoffs.md. */
bool scn_gl_anisotropic_is_sound(void)
{
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    return !(renderer && strstr(renderer, "llvmpipe"));
}

int scn_gl_check(const char *what, struct scn_error *err)
{
    GLenum e = glGetError();
    if (e == GL_NO_ERROR)
        return 0;
    while (glGetError() != GL_NO_ERROR) {
    }
    return scn_fail(err, "%s: GL error 0x%04x", what, (unsigned)e);
}
