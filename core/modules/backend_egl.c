/* backend_egl.c -- headless GL 3.3 core contexts from EGL, on a GPU or on Mesa.
 *
 * Built alone into modules/backend_egl.so, linked with libEGL only. Displays
 * are tried in this order, the first that yields a current context wins:
 *   1. the device platform (EGL_EXT_device_enumeration + EGL_EXT_platform_device):
 *      a GPU with no X or Wayland (NVIDIA, Mesa on /dev/dri); software
 *      devices (EGL_MESA_device_software) are tried after the hardware ones;
 *   2. Mesa's surfaceless platform (EGL_MESA_platform_surfaceless);
 *   3. eglGetDisplay(EGL_DEFAULT_DISPLAY).
 * The environment variable SCENE_EGL_PLATFORM=device|surfaceless|default
 * restricts the search to one of them, to see why a machine picks what it does.
 *
 * Only standard EGL calls are used, so the same code runs on NVIDIA's EGL and
 * on Mesa's (both usually behind the GLVND dispatcher). The core renders into
 * its own FBO, so the context is made current without a surface where
 * EGL_KHR_surfaceless_context allows, else on a 1x1 pbuffer.
 */
#include "backend.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* More GPUs than any one host carries; bounds the device query. */
#define MAX_DEVICES 32
#define WHY_SIZE 200

struct egl_ctx {
    EGLDisplay display;
    EGLContext context;
    EGLSurface surface; /* EGL_NO_SURFACE when current surfaceless */
    char description[200];
};

/* Extension entry points, looked up once per create. */
struct egl_ext {
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display;
    PFNEGLQUERYDEVICESEXTPROC query_devices;
    PFNEGLQUERYDEVICESTRINGEXTPROC query_device_string;
    int device_platform; /* enumeration and the device platform are both there */
    int surfaceless_platform;
};

enum { PATH_DEVICE = 1, PATH_SURFACELESS = 2, PATH_DEFAULT = 4, PATH_ALL = 7 };

static const char *egl_error_name(EGLint code)
{
    static const struct {
        EGLint code;
        const char *name;
    } names[] = {
        {EGL_SUCCESS, "EGL_SUCCESS"},
        {EGL_NOT_INITIALIZED, "EGL_NOT_INITIALIZED"},
        {EGL_BAD_ACCESS, "EGL_BAD_ACCESS"},
        {EGL_BAD_ALLOC, "EGL_BAD_ALLOC"},
        {EGL_BAD_ATTRIBUTE, "EGL_BAD_ATTRIBUTE"},
        {EGL_BAD_CONFIG, "EGL_BAD_CONFIG"},
        {EGL_BAD_CONTEXT, "EGL_BAD_CONTEXT"},
        {EGL_BAD_CURRENT_SURFACE, "EGL_BAD_CURRENT_SURFACE"},
        {EGL_BAD_DISPLAY, "EGL_BAD_DISPLAY"},
        {EGL_BAD_MATCH, "EGL_BAD_MATCH"},
        {EGL_BAD_NATIVE_PIXMAP, "EGL_BAD_NATIVE_PIXMAP"},
        {EGL_BAD_NATIVE_WINDOW, "EGL_BAD_NATIVE_WINDOW"},
        {EGL_BAD_PARAMETER, "EGL_BAD_PARAMETER"},
        {EGL_BAD_SURFACE, "EGL_BAD_SURFACE"},
        {EGL_CONTEXT_LOST, "EGL_CONTEXT_LOST"},
        {EGL_BAD_DEVICE_EXT, "EGL_BAD_DEVICE_EXT"},
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (names[i].code == code)
            return names[i].name;
    return "unknown EGL error";
}

/* Whole-word match in a space-separated extension list (a plain strstr would
 * take "EGL_EXT_device_base" for "EGL_EXT_device_bas"). */
static int has_extension(const char *list, const char *name)
{
    size_t len = strlen(name);
    for (const char *p = list; p && (p = strstr(p, name)) != NULL; p += len) {
        int starts = p == list || p[-1] == ' ';
        int ends = p[len] == ' ' || p[len] == '\0';
        if (starts && ends)
            return 1;
    }
    return 0;
}

static void find_extensions(struct egl_ext *ext)
{
    memset(ext, 0, sizeof *ext);
    /* NULL (and EGL_BAD_DISPLAY) where client extensions are not supported. */
    const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    eglGetError();
    if (!client || !has_extension(client, "EGL_EXT_platform_base"))
        return;
    ext->get_platform_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!ext->get_platform_display)
        return;
    int enumeration = has_extension(client, "EGL_EXT_device_enumeration") ||
                      has_extension(client, "EGL_EXT_device_base");
    if (enumeration && has_extension(client, "EGL_EXT_platform_device")) {
        ext->query_devices = (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
        /* optional: only used to try software devices last */
        ext->query_device_string =
            (PFNEGLQUERYDEVICESTRINGEXTPROC)eglGetProcAddress("eglQueryDeviceStringEXT");
        ext->device_platform = ext->query_devices != NULL;
    }
    ext->surfaceless_platform = has_extension(client, "EGL_MESA_platform_surfaceless");
}

/* Initialise dpy and make a 3.3 core context current on it. On failure the
 * display is terminated again, nothing is left behind, why says what failed. */
static int open_display(struct egl_ctx *c, EGLDisplay dpy, char *why, size_t why_size)
{
    static const EGLint config_attribs[] = {
        EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
        EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
        EGL_DEPTH_SIZE, 24,
        EGL_NONE,
    };
    static const EGLint context_attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION, 3,
        EGL_CONTEXT_MINOR_VERSION, 3,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
        EGL_NONE,
    };
    static const EGLint pbuffer_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};

    if (dpy == EGL_NO_DISPLAY) {
        scn_backend_set_err(why, why_size, "no display (%s)", egl_error_name(eglGetError()));
        return -1;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(dpy, &major, &minor)) {
        scn_backend_set_err(why, why_size, "eglInitialize failed (%s)", egl_error_name(eglGetError()));
        return -1;
    }
    EGLConfig config = NULL;
    EGLint count = 0;
    if (!eglChooseConfig(dpy, config_attribs, &config, 1, &count) || count < 1) {
        scn_backend_set_err(why, why_size, "no pbuffer OpenGL RGBA8/depth24 config (%s)",
                egl_error_name(eglGetError()));
        goto fail;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        scn_backend_set_err(why, why_size, "desktop OpenGL not supported (%s)", egl_error_name(eglGetError()));
        goto fail;
    }
    c->context = eglCreateContext(dpy, config, EGL_NO_CONTEXT, context_attribs);
    if (c->context == EGL_NO_CONTEXT) {
        scn_backend_set_err(why, why_size, "no GL 3.3 core context (%s)", egl_error_name(eglGetError()));
        goto fail;
    }
    c->surface = EGL_NO_SURFACE;
    const char *exts = eglQueryString(dpy, EGL_EXTENSIONS);
    int current = has_extension(exts, "EGL_KHR_surfaceless_context") &&
                  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, c->context);
    if (!current) {
        eglGetError();
        c->surface = eglCreatePbufferSurface(dpy, config, pbuffer_attribs);
        if (c->surface == EGL_NO_SURFACE) {
            scn_backend_set_err(why, why_size, "no 1x1 pbuffer (%s)", egl_error_name(eglGetError()));
            goto fail;
        }
        if (!eglMakeCurrent(dpy, c->surface, c->surface, c->context)) {
            scn_backend_set_err(why, why_size, "eglMakeCurrent failed (%s)", egl_error_name(eglGetError()));
            goto fail;
        }
    }
    c->display = dpy;
    return 0;

fail:
    if (c->surface != EGL_NO_SURFACE)
        eglDestroySurface(dpy, c->surface);
    if (c->context != EGL_NO_CONTEXT)
        eglDestroyContext(dpy, c->context);
    c->surface = EGL_NO_SURFACE;
    c->context = EGL_NO_CONTEXT;
    eglTerminate(dpy);
    return -1;
}

static int is_software_device(const struct egl_ext *ext, EGLDeviceEXT dev)
{
    if (!ext->query_device_string)
        return 0;
    const char *exts = ext->query_device_string(dev, EGL_EXTENSIONS);
    eglGetError();
    return has_extension(exts, "EGL_MESA_device_software");
}

/* Hardware devices first, then software ones; the first that works wins. */
static int open_device_platform(struct egl_ctx *c, const struct egl_ext *ext, char *why, size_t why_size)
{
    if (!ext->device_platform) {
        scn_backend_set_err(why, why_size, "EGL_EXT_device_enumeration/EGL_EXT_platform_device not supported");
        return -1;
    }
    EGLDeviceEXT devices[MAX_DEVICES];
    EGLint count = 0;
    if (!ext->query_devices(MAX_DEVICES, devices, &count) || count < 1) {
        scn_backend_set_err(why, why_size, "no devices (%s)", egl_error_name(eglGetError()));
        return -1;
    }
    if (count > MAX_DEVICES)
        count = MAX_DEVICES;
    for (int pass = 0; pass < 2; pass++) {
        for (EGLint i = 0; i < count; i++) {
            int software = is_software_device(ext, devices[i]);
            if (software != pass)
                continue;
            EGLDisplay dpy = ext->get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], NULL);
            char reason[WHY_SIZE];
            if (open_display(c, dpy, reason, sizeof reason) == 0) {
                snprintf(c->description, sizeof c->description, "EGL device platform (%s%d of %d)",
                         software ? "software device, " : "device ", (int)i + 1, (int)count);
                return 0;
            }
            /* the last reason is kept: with one device that is the only one */
            scn_backend_set_err(why, why_size, "device %d of %d: %s", (int)i + 1, (int)count, reason);
        }
    }
    return -1;
}

static int open_surfaceless_platform(struct egl_ctx *c, const struct egl_ext *ext, char *why, size_t why_size)
{
    if (!ext->surfaceless_platform) {
        scn_backend_set_err(why, why_size, "EGL_MESA_platform_surfaceless not supported");
        return -1;
    }
    EGLDisplay dpy = ext->get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (open_display(c, dpy, why, why_size) != 0)
        return -1;
    snprintf(c->description, sizeof c->description, "EGL Mesa surfaceless platform");
    return 0;
}

static int open_default_display(struct egl_ctx *c, char *why, size_t why_size)
{
    if (open_display(c, eglGetDisplay(EGL_DEFAULT_DISPLAY), why, why_size) != 0)
        return -1;
    snprintf(c->description, sizeof c->description, "EGL default display");
    return 0;
}

static int parse_paths(const char *value, int *paths)
{
    if (!value || !*value)
        *paths = PATH_ALL;
    else if (!strcmp(value, "device"))
        *paths = PATH_DEVICE;
    else if (!strcmp(value, "surfaceless"))
        *paths = PATH_SURFACELESS;
    else if (!strcmp(value, "default"))
        *paths = PATH_DEFAULT;
    else
        return -1;
    return 0;
}

/* ", vendor Mesa Project, EGL 1.5" on the description, and "surfaceless" or
 * "1x1 pbuffer" for how the context was made current. */
static void describe_display(struct egl_ctx *c)
{
    const char *vendor = eglQueryString(c->display, EGL_VENDOR);
    const char *version = eglQueryString(c->display, EGL_VERSION);
    size_t used = strlen(c->description);
    snprintf(c->description + used, sizeof c->description - used, ", %s, vendor %.40s, EGL %.40s",
             c->surface == EGL_NO_SURFACE ? "no surface" : "1x1 pbuffer",
             vendor ? vendor : "unknown", version ? version : "unknown");
}

static void *egl_create(const struct scn_backend_options *options, char *err, size_t err_size)
{
    int paths = PATH_ALL;
    const char *forced = getenv("SCENE_EGL_PLATFORM");
    if (parse_paths(forced, &paths) != 0) {
        scn_backend_set_err(err, err_size, "EGL: SCENE_EGL_PLATFORM=\"%.40s\" is not one of device, surfaceless, default",
                forced);
        return NULL;
    }
    struct egl_ctx *c = calloc(1, sizeof *c);
    if (!c) {
        scn_backend_set_err(err, err_size, "EGL: out of memory");
        return NULL;
    }
    c->display = EGL_NO_DISPLAY;
    c->context = EGL_NO_CONTEXT;
    c->surface = EGL_NO_SURFACE;

    struct egl_ext ext;
    find_extensions(&ext);
    char device_why[WHY_SIZE] = "not tried", surfaceless_why[WHY_SIZE] = "not tried",
         default_why[WHY_SIZE] = "not tried";
    if (((paths & PATH_DEVICE) && open_device_platform(c, &ext, device_why, sizeof device_why) == 0) ||
        ((paths & PATH_SURFACELESS) &&
         open_surfaceless_platform(c, &ext, surfaceless_why, sizeof surfaceless_why) == 0) ||
        ((paths & PATH_DEFAULT) && open_default_display(c, default_why, sizeof default_why) == 0)) {
        describe_display(c);
        return c;
    }
    scn_backend_set_err(err, err_size, "EGL: no display could be initialised (device: %s; surfaceless: %s; default: %s)",
            device_why, surfaceless_why, default_why);
    free(c);
    return NULL;
}

static void *egl_get_proc(void *ctx, const char *name)
{
    if (!name)
        return NULL;
    return (void *)eglGetProcAddress(name);
}

static const char *egl_describe(void *ctx)
{
    struct egl_ctx *c = ctx;
    return c ? c->description : "EGL";
}

static void egl_destroy(void *ctx)
{
    struct egl_ctx *c = ctx;
    if (!c)
        return;
    if (eglGetCurrentContext() == c->context)
        eglMakeCurrent(c->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (c->surface != EGL_NO_SURFACE)
        eglDestroySurface(c->display, c->surface);
    eglDestroyContext(c->display, c->context);
    /* EGL displays are not reference counted: one terminate ends every
     * context on it, so the core keeps one backend context per process. */
    eglTerminate(c->display);
    free(c);
}

static const struct scn_backend_api egl_api = {
    .name = "egl",
    .create = egl_create,
    .get_proc = egl_get_proc,
    .describe = egl_describe,
    .destroy = egl_destroy,
};

/* The one exported symbol (backend.h). */
SCN_BACKEND_EXPORT(egl_api)
