/* backend_osmesa.c -- headless GL 3.3 core contexts from Mesa's OSMesa (llvmpipe, CPU).
 *
 * The deterministic default for `scene render` and the tests. Built alone
 * into modules/backend_osmesa.so, linked with libOSMesa only: libOSMesa
 * carries its own GL, so libGL/libOpenGL must never be mapped beside it.
 */
#include "backend.h"

#include <GL/osmesa.h>

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct osmesa_ctx {
    OSMesaContext context;
    /* OSMesaMakeCurrent insists on a colour buffer, but the core renders into
     * its own FBO and never reads this one, so one pixel is enough. */
    unsigned char pixel[4];
    char description[96];
};

static void *osmesa_get_proc(void *ctx, const char *name)
{
    if (!name)
        return NULL;
    return (void *)OSMesaGetProcAddress(name);
}

/* "OSMesa (Mesa 22.3.6)" from a GL_VERSION like "4.5 (Core Profile) Mesa 22.3.6";
 * the GL string is fetched through the proc table like every other GL call. */
static void describe_version(struct osmesa_ctx *c)
{
    typedef const GLubyte *(APIENTRY *get_string_fn)(GLenum);
    get_string_fn get_string = (get_string_fn)osmesa_get_proc(c, "glGetString");
    const char *version = get_string ? (const char *)get_string(GL_VERSION) : NULL;
    const char *mesa = version ? strstr(version, "Mesa") : NULL;
    if (mesa)
        snprintf(c->description, sizeof c->description, "OSMesa (%.80s)", mesa);
    else
        snprintf(c->description, sizeof c->description, "OSMesa");
}

static void *osmesa_create(const struct scn_backend_options *options, char *err, size_t err_size)
{
    /* No depth or stencil on the context's own buffer: the core's FBO has its
     * own attachments and the default buffer is never drawn to. */
    static const int attribs[] = {
        OSMESA_FORMAT, OSMESA_RGBA,
        OSMESA_DEPTH_BITS, 0,
        OSMESA_STENCIL_BITS, 0,
        OSMESA_ACCUM_BITS, 0,
        OSMESA_PROFILE, OSMESA_CORE_PROFILE,
        OSMESA_CONTEXT_MAJOR_VERSION, 3,
        OSMESA_CONTEXT_MINOR_VERSION, 3,
        0,
    };

    struct osmesa_ctx *c = calloc(1, sizeof *c);
    if (!c) {
        scn_backend_set_err(err, err_size, "OSMesa: out of memory");
        return NULL;
    }
    c->context = OSMesaCreateContextAttribs(attribs, NULL);
    if (!c->context) {
        scn_backend_set_err(err, err_size, "OSMesa: could not create a GL 3.3 core context "
                "(OSMesaCreateContextAttribs failed)");
        free(c);
        return NULL;
    }
    if (!OSMesaMakeCurrent(c->context, c->pixel, GL_UNSIGNED_BYTE, 1, 1)) {
        scn_backend_set_err(err, err_size, "OSMesa: could not make the context current");
        OSMesaDestroyContext(c->context);
        free(c);
        return NULL;
    }
    describe_version(c);
    return c;
}

static const char *osmesa_describe(void *ctx)
{
    struct osmesa_ctx *c = ctx;
    return c ? c->description : "OSMesa";
}

static void osmesa_destroy(void *ctx)
{
    struct osmesa_ctx *c = ctx;
    if (!c)
        return;
    if (OSMesaGetCurrentContext() == c->context)
        OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(c->context);
    free(c);
}

static const struct scn_backend_api osmesa_api = {
    .name = "osmesa",
    .create = osmesa_create,
    .get_proc = osmesa_get_proc,
    .describe = osmesa_describe,
    .destroy = osmesa_destroy,
};

/* The one exported symbol (backend.h). */
SCN_BACKEND_EXPORT(osmesa_api)
