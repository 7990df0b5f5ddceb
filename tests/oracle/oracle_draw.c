/* oracle_draw.c -- the oracle's picture: an OSMesa compatibility-profile
 * context, glLight/glMaterial per-vertex lighting (GL 2.1 §2.14.1),
 * GL_MODULATE texturing (§3.8.13, texture environments), GL_SPHERE_MAP
 * and GL_REFLECTION_MAP texture-coordinate generation (§2.11.4), its own
 * sphere tessellation
 * (seed 5.2) and its own camera matrices. Section numbers are those of the
 * OpenGL 2.1 specification; tests/oracle/README.md says why each state is
 * set as it is. */
#include "oracle_draw.h"

#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Framebuffer objects and glGenerateMipmap are GL 3.0: not exported by
 * libOSMesa's static interface, so looked up (linking -lGL beside -lOSMesa
 * would mix two dispatch tables). */
struct gl3 {
    PFNGLGENFRAMEBUFFERSPROC GenFramebuffers;
    PFNGLBINDFRAMEBUFFERPROC BindFramebuffer;
    PFNGLFRAMEBUFFERRENDERBUFFERPROC FramebufferRenderbuffer;
    PFNGLCHECKFRAMEBUFFERSTATUSPROC CheckFramebufferStatus;
    PFNGLGENRENDERBUFFERSPROC GenRenderbuffers;
    PFNGLBINDRENDERBUFFERPROC BindRenderbuffer;
    PFNGLRENDERBUFFERSTORAGEPROC RenderbufferStorage;
    PFNGLGENERATEMIPMAPPROC GenerateMipmap;
};

static int load_gl3(struct gl3 *g)
{
#define LOOKUP(field, name)                                                       \
    if (!(g->field = (void *)OSMesaGetProcAddress(name))) {                         \
        fprintf(stderr, "ffp_oracle: the GL context lacks %s\n", name);            \
        return -1;                                                                  \
    }
    LOOKUP(GenFramebuffers, "glGenFramebuffers")
    LOOKUP(BindFramebuffer, "glBindFramebuffer")
    LOOKUP(FramebufferRenderbuffer, "glFramebufferRenderbuffer")
    LOOKUP(CheckFramebufferStatus, "glCheckFramebufferStatus")
    LOOKUP(GenRenderbuffers, "glGenRenderbuffers")
    LOOKUP(BindRenderbuffer, "glBindRenderbuffer")
    LOOKUP(RenderbufferStorage, "glRenderbufferStorage")
    LOOKUP(GenerateMipmap, "glGenerateMipmap")
#undef LOOKUP
    return 0;
}

/* ---------------------------------------------------------- matrices */

/* Column-major 4x4, as glLoadMatrixd takes it: m[col * 4 + row]. */
static void identity(double m[16])
{
    memset(m, 0, 16 * sizeof *m);
    m[0] = m[5] = m[10] = m[15] = 1;
}

static void normalize3(double v[3])
{
    double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; i++)
        v[i] /= len;
}

static void cross3(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* The camera's axes in world space: right, up and backward (the eye looks
 * down its -z), from look_at/up as gluLookAt defines them, or from the
 * unit quaternion q = [w, x, y, z] that rotates the default view. */
static void camera_axes(const struct orc_scene *s, double right[3], double up[3],
                        double back[3])
{
    if (s->has_orientation) {
        double w = s->orientation[0], x = s->orientation[1], y = s->orientation[2],
               z = s->orientation[3];
        /* The columns of the quaternion's rotation matrix: the images of
         * the x, y and z axes. */
        double rot[3][3] = {
            {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)},
            {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)},
            {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)},
        };
        memcpy(right, rot[0], sizeof rot[0]);
        memcpy(up, rot[1], sizeof rot[1]);
        memcpy(back, rot[2], sizeof rot[2]);
        return;
    }
    double f[3];
    for (int i = 0; i < 3; i++)
        f[i] = s->look_at[i] - s->position[i];
    normalize3(f);
    cross3(f, s->up, right);
    normalize3(right);
    cross3(right, f, up);
    for (int i = 0; i < 3; i++)
        back[i] = -f[i];
}

/* world -> eye: the rows of the rotation are the camera's axes, then the
 * eye moves to the origin. */
static void view_matrix(const struct orc_scene *s, double m[16])
{
    double r[3], u[3], b[3];
    camera_axes(s, r, u, b);
    identity(m);
    for (int c = 0; c < 3; c++) {
        m[c * 4 + 0] = r[c];
        m[c * 4 + 1] = u[c];
        m[c * 4 + 2] = b[c];
    }
    for (int row = 0; row < 3; row++)
        m[12 + row] = -(m[row] * s->position[0] + m[4 + row] * s->position[1] +
                        m[8 + row] * s->position[2]);
}

/* eye -> world for directions: the inverse (transpose) of the view's
 * rotation, so GL_REFLECTION_MAP's eye-space vector reads a world-space
 * cube map (§2.11.4 generates in eye coordinates; the texture matrix is
 * applied after generation, §2.11.2). */
static void eye_to_world_rotation(const struct orc_scene *s, double m[16])
{
    double r[3], u[3], b[3];
    camera_axes(s, r, u, b);
    identity(m);
    memcpy(&m[0], r, sizeof r);
    memcpy(&m[4], u, sizeof u);
    memcpy(&m[8], b, sizeof b);
}

/* ---------------------------------------------------------- textures */

static GLint min_filter(enum orc_filter f)
{
    return f == ORC_NEAREST    ? GL_NEAREST_MIPMAP_NEAREST
           : f == ORC_BILINEAR ? GL_LINEAR_MIPMAP_NEAREST
                               : GL_LINEAR_MIPMAP_LINEAR;
}

/* Rows bottom first, as glTexImage2D reads them: texture t = 0 is the
 * image's bottom row (§3.8.1, texture image specification), the
 * convention of the course's textures. */
static unsigned char *bottom_up(const struct orc_image *img)
{
    size_t row = (size_t)img->width * 4;
    unsigned char *p = malloc(row * (size_t)img->height);
    if (p)
        for (int y = 0; y < img->height; y++)
            memcpy(p + row * (size_t)y, img->rgba + row * (size_t)(img->height - 1 - y), row);
    return p;
}

static int upload_2d(const struct gl3 *g, const char *path, enum orc_filter filter,
                     GLuint *out)
{
    struct orc_image img;
    if (orc_png_read(path, &img) != 0)
        return -1;
    unsigned char *rows = bottom_up(&img);
    if (!rows) {
        fprintf(stderr, "%s: out of memory\n", path);
        orc_image_free(&img);
        return -1;
    }
    glGenTextures(1, out);
    glBindTexture(GL_TEXTURE_2D, *out);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, rows);
    g->GenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter(filter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                    filter == ORC_NEAREST ? GL_NEAREST : GL_LINEAR);
    free(rows);
    orc_image_free(&img);
    return 0;
}

/* The six faces +x, -x, +y, -y, +z, -z as the files store them, top row
 * first: a face's t runs downward in the table of §3.8.6 (cube map
 * texture selection; for +x, t = (-ry/|rx| + 1)/2), so its first row is
 * t = 0 and no flip is wanted. */
static int upload_cube(const struct gl3 *g, const struct orc_environment *e,
                       enum orc_filter filter, GLuint *out)
{
    glGenTextures(1, out);
    glBindTexture(GL_TEXTURE_CUBE_MAP, *out);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    int side = 0;
    for (int f = 0; f < 6; f++) {
        struct orc_image img;
        if (orc_png_read(e->cubemap[f], &img) != 0)
            return -1;
        if (img.width != img.height || (f > 0 && img.width != side)) {
            fprintf(stderr, "%s: cube-map faces must be square and of one size\n",
                    e->cubemap[f]);
            orc_image_free(&img);
            return -1;
        }
        side = img.width;
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)f, 0, GL_RGBA8, img.width,
                     img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba);
        orc_image_free(&img);
    }
    g->GenerateMipmap(GL_TEXTURE_CUBE_MAP);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, min_filter(filter));
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER,
                    filter == ORC_NEAREST ? GL_NEAREST : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    return 0;
}

/* ---------------------------------------------------------- geometry */

static void set4(GLfloat out[4], const double rgb[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = (GLfloat)rgb[i];
    out[3] = 1;
}

/* The seed's 5.2 parametrisation: theta in [0, 2 pi] round y, phi in
 * [0, pi] from the south pole (n = -y at phi = 0),
 * n = [sin phi cos theta, -cos phi, sin phi sin theta], v = r n,
 * uv = [theta / 2 pi, phi / pi]. One strip per stack; the seam column and
 * each pole row have their own vertices, so u never wraps inside a
 * triangle. The seed leaves each quad's diagonal free; Gouraud shading
 * shows it, and this one, (i + 1, j) to (i, j + 1), is the renderer's
 * (found by measurement: the other scores 53 dB against it on the earth
 * where this one scores 83), so the per-vertex comparison is left to judge
 * the lighting alone. */
static void sphere_vertex(double radius, int i, int j, int slices, int stacks)
{
    double theta = 2 * M_PI * i / slices, phi = M_PI * j / stacks;
    double n[3] = {sin(phi) * cos(theta), -cos(phi), sin(phi) * sin(theta)};
    glNormal3d(n[0], n[1], n[2]);
    glTexCoord2d((double)i / slices, (double)j / stacks);
    glVertex3d(radius * n[0], radius * n[1], radius * n[2]);
}

static void draw_sphere(const struct orc_scene *s, const struct orc_object *o,
                        const double view[16])
{
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(view);
    glTranslated(o->center[0], o->center[1], o->center[2]);
    glScaled(o->scale[0], o->scale[1], o->scale[2]);
    for (int j = 0; j < s->stacks; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= s->slices; i++) {
            sphere_vertex(o->radius, i, j, s->slices, s->stacks);
            sphere_vertex(o->radius, i, j + 1, s->slices, s->stacks);
        }
        glEnd();
    }
}

static void draw_triangles(const struct orc_object *o, const double view[16])
{
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(view);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3 * o->triangle_count; k++) {
        glNormal3dv(o->normals[k]);
        glTexCoord2dv(o->uvs[k]);
        glVertex3dv(o->positions[k]);
    }
    glEnd();
}

/* ---------------------------------------------------------- state */

struct gpu_textures {
    GLuint *material; /* per scene texture */
    GLuint *sphere;   /* per environment, its sphere map */
    GLuint *cube;     /* per environment, its cube map */
};

static int upload_all(const struct gl3 *g, const struct orc_scene *s, struct gpu_textures *t)
{
    t->material = calloc((size_t)s->texture_count + 1, sizeof *t->material);
    t->sphere = calloc((size_t)s->environment_count + 1, sizeof *t->sphere);
    t->cube = calloc((size_t)s->environment_count + 1, sizeof *t->cube);
    if (!t->material || !t->sphere || !t->cube) {
        fprintf(stderr, "ffp_oracle: out of memory\n");
        return -1;
    }
    for (int i = 0; i < s->texture_count; i++) {
        const struct orc_texture *tex = &s->textures[i];
        if (upload_2d(g, tex->path, tex->has_filter ? tex->filter : s->filter,
                      &t->material[i]) != 0)
            return -1;
    }
    for (int i = 0; i < s->environment_count; i++) {
        const struct orc_environment *e = &s->environments[i];
        if (e->has_spheremap) {
            if (upload_2d(g, e->spheremap, s->filter, &t->sphere[i]) != 0)
                return -1;
            /* The map is one disc; nothing lies beyond its square. */
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        if (e->has_cubemap && upload_cube(g, e, s->filter, &t->cube[i]) != 0)
            return -1;
    }
    return 0;
}

static void disable_texturing(void)
{
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
}

/* A lit material: GL_SINGLE_COLOR (the default light model, §2.14.1) sums
 * emission 0, ambient, diffuse and specular, clamps (§2.14.6), and
 * GL_MODULATE multiplies that by the texel (§3.8.13). */
static void bind_lit(const struct orc_material *m, const struct gpu_textures *t,
                     bool sphere)
{
    GLfloat c[4];
    glEnable(GL_LIGHTING);
    set4(c, m->ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, c);
    set4(c, m->diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, c);
    set4(c, m->specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, c);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, (GLfloat)m->shininess);
    if (m->texture < 0)
        return;
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, t->material[m->texture]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    /* A latitude/longitude texture repeats round the sphere (u) but not
     * across the poles (v): GL_REPEAT in v would filter the north pole's
     * row with the south pole's. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, sphere ? GL_CLAMP_TO_EDGE : GL_REPEAT);
}

/* A perfect mirror: the environment's colour alone, unlit. GL_SPHERE_MAP
 * reflects the unit eye-space vertex direction u about the eye-space
 * normal n', r = u - 2 n'(n'.u), and takes s = rx/m + 1/2, t = ry/m + 1/2,
 * m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2) (§2.11.4, the seed's 7.1).
 * GL_REFLECTION_MAP gives r itself as (s, t, r); the texture matrix turns
 * it from eye to world space. */
static void bind_mirror(const struct orc_scene *s, const struct orc_material *m,
                        const struct gpu_textures *t)
{
    glDisable(GL_LIGHTING);
    glColor4f(1, 1, 1, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    if (m->kind == ORC_SPHEREMAP_MIRROR) {
        glEnable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, t->sphere[m->environment]);
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
        return;
    }
    double rot[16];
    eye_to_world_rotation(s, rot);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glBindTexture(GL_TEXTURE_CUBE_MAP, t->cube[m->environment]);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixd(rot);
}

/* One positional light whose diffuse and specular colour is the scene's
 * light colour and whose own ambient is 0; the scene's ambient is the
 * light model's (GL_LIGHT_MODEL_AMBIENT). Everything else keeps GL's
 * initial state: a non-local viewer, GL_SINGLE_COLOR, one-sided, no
 * attenuation, no spot (§2.14.2's initial values). The position is given under the view
 * matrix, so GL stores it in eye space (§2.14.2). */
static void set_lights(const struct orc_scene *s, const double view[16])
{
    GLfloat c[4];
    set4(c, s->ambient);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, c);
    if (s->light_count == 0)
        return;
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(view);
    const GLfloat pos[4] = {(GLfloat)s->light_position[0], (GLfloat)s->light_position[1],
                            (GLfloat)s->light_position[2], 1};
    const GLfloat none[4] = {0, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_AMBIENT, none);
    set4(c, s->light_color);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
    glLightfv(GL_LIGHT0, GL_SPECULAR, c);
    glEnable(GL_LIGHT0);
}

static int make_target(const struct gl3 *g, int w, int h)
{
    GLuint fbo, rb[2];
    g->GenFramebuffers(1, &fbo);
    g->BindFramebuffer(GL_FRAMEBUFFER, fbo);
    g->GenRenderbuffers(2, rb);
    g->BindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    g->RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    g->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    g->BindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    g->RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    g->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    if (g->CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        fprintf(stderr, "ffp_oracle: the %dx%d framebuffer is incomplete\n", w, h);
        return -1;
    }
    return 0;
}

static void draw_scene(const struct orc_scene *s, const struct gpu_textures *t)
{
    double view[16];
    view_matrix(s, view);
    glViewport(0, 0, s->width, s->height);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    /* A scaled sphere's modelview is not a rotation: renormalise the
     * transformed normals before lighting and texgen (§2.11.3, normal
     * transformation). */
    glEnable(GL_NORMALIZE);
    /* GL 3.2's seamless filter: without it each cube face is filtered
     * alone and clamps at its edges, a line along every edge that a
     * cube map of the world does not have. */
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    double top = s->near_plane * tan(s->fov_degrees * M_PI / 360);
    double right = top * s->width / s->height;
    glFrustum(-right, right, -top, top, s->near_plane, s->far_plane);
    set_lights(s, view);

    for (int i = 0; i < s->object_count; i++) {
        const struct orc_object *o = &s->objects[i];
        const struct orc_material *m = &s->materials[o->material];
        disable_texturing();
        if (m->kind == ORC_LIT)
            bind_lit(m, t, o->kind == ORC_SPHERE);
        else
            bind_mirror(s, m, t);
        if (o->kind == ORC_SPHERE)
            draw_sphere(s, o, view);
        else
            draw_triangles(o, view);
    }
}

int orc_draw(const struct orc_scene *s, struct orc_image *out)
{
    /* A compatibility profile keeps the fixed-function pipeline; Mesa 22.3's
     * llvmpipe answers a request for 2.1 with 4.5 compatibility. */
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                           OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 2,
                           OSMESA_CONTEXT_MINOR_VERSION, 1, 0};
    size_t bytes = (size_t)s->width * (size_t)s->height * 4;
    unsigned char *window = malloc(bytes), *pixels = malloc(bytes);
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, NULL);
    struct gl3 g;
    struct gpu_textures t = {0};
    int rc = -1;
    if (!window || !pixels)
        fprintf(stderr, "ffp_oracle: out of memory\n");
    else if (!ctx)
        fprintf(stderr, "ffp_oracle: OSMesa gives no compatibility-profile context\n");
    else if (!OSMesaMakeCurrent(ctx, window, GL_UNSIGNED_BYTE, s->width, s->height))
        fprintf(stderr, "ffp_oracle: cannot make the OSMesa context current\n");
    else if (load_gl3(&g) == 0 && make_target(&g, s->width, s->height) == 0 &&
             upload_all(&g, s, &t) == 0) {
        draw_scene(s, &t);
        glFinish();
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, s->width, s->height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
        GLenum err = glGetError();
        if (err != GL_NO_ERROR) {
            fprintf(stderr, "ffp_oracle: GL error 0x%x\n", err);
        } else {
            /* glReadPixels gives the bottom row first; files store the top. */
            struct orc_image flipped = {s->width, s->height, pixels};
            unsigned char *top_first = bottom_up(&flipped);
            if (!top_first) {
                fprintf(stderr, "ffp_oracle: out of memory\n");
            } else {
                for (size_t p = 3; p < bytes; p += 4)
                    top_first[p] = 255;
                out->width = s->width;
                out->height = s->height;
                out->rgba = top_first;
                rc = 0;
            }
        }
    }
    free(t.material);
    free(t.sphere);
    free(t.cube);
    if (ctx)
        OSMesaDestroyContext(ctx);
    free(window);
    free(pixels);
    return rc;
}
