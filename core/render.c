/* render.c -- the scene on the GPU and one frame of it (see render.h). */
#include "render.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "effect.h"
#include "envmap.h"
#include "gl.h"
#include "mesh.h"
#include "shader.h"
#include "textures.h"

/* Uniforms the core provides to every program (effects/README.md lists
 * them with their spaces). A location of -1 means the GLSL does not use it. */
struct core_uniforms {
    GLint model, view, projection, model_view, normal_matrix, eye_to_world;
    GLint inverse_view_projection, camera_position;
    GLint light_position, light_color, light_count, ambient;
    GLint material_ambient, material_diffuse, material_specular, material_shininess;
    GLint material_ior, scene_ior, texture, has_texture, time, viewport;
    GLint sphere_radius; /* impostor programs: the sphere's object-space radius */
    GLint water_wave_count, water_wave, water_phase; /* water.glsl, per-pixel water normals */
    GLint water_eye_object, water_cell, water_refine;
};

struct param_uniforms {
    GLint value;     /* the parameter's own uniform (numbers, texture2d) */
    GLint spheremap, cube, kind, from_eye; /* environment parameters */
    int unit, cube_unit;
};

struct gpu_program {
    GLuint program;
    struct core_uniforms u;
    struct param_uniforms p[SCN_MAX_PARAMS];
    struct scn_shader_files files;
    void *state; /* the plugin's, from its create callback */
};

struct gpu_mesh {
    GLuint vao, buffers[4], index_buffer;
    GLsizei index_count;
    struct scn_mesh cpu; /* kept for water, which changes every frame */
    double model[16];
    double last_time;
    bool impostor;       /* a sphere drawn as its ray-cast bounding cube */
    double radius;       /* the sphere's, for u_sphere_radius */
};

struct scn_renderer {
    const struct scene *scene;
    const struct scn_plan *plan;
    struct scn_render_options options;
    char snippet_dir[4096]; /* a copy: options.snippet_dir may not outlive create */
    char defines[1024];          /* the quality defines, SCN_SPHERE_IMPOSTOR 0 */
    char impostor_defines[1100]; /* the same with SCN_SPHERE_IMPOSTOR 1 */
    char water_defines[1100];    /* defines with SCN_WATER_PER_PIXEL 1 */
    const char *compile_defines; /* what fx_host.compile uses right now */
    struct gpu_program programs[SCN_MAX_EFFECTS];
    /* Per effect: its SCN_SPHERE_IMPOSTOR 1 program, built only when some
     * sphere of the scene is drawn as an impostor with it. */
    bool effect_impostor[SCN_MAX_EFFECTS];
    bool effect_water[SCN_MAX_EFFECTS]; /* draws water with per-pixel normals */
    struct gpu_program impostors[SCN_MAX_EFFECTS];
    double near_plane;           /* of the camera of the frame being drawn */
    GLuint *textures;    /* per scene texture (0 when unused) */
    GLuint *env_sphere;  /* per environment */
    GLuint *env_cube;
    GLuint white;        /* bound for materials without a texture */
    struct gpu_mesh *meshes; /* per object */
    GLuint fbo, color, depth;           /* resolved target */
    GLuint msaa_fbo, msaa_color, msaa_depth;
    int samples;
    GLuint empty_vao;    /* for the background's full-screen triangle */
    double compile_seconds, upload_seconds;
    struct scn_view_matrices view;
    struct fx_host host;
};

/* fx_host.gl_proc has no context argument: one context per process. */
static void *(*host_get_proc)(void *, const char *);
static void *host_ctx;

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* --- host services for plugins ------------------------------------------ */

static void *host_gl_proc(const char *name)
{
    return host_get_proc ? host_get_proc(host_ctx, name) : NULL;
}

static void host_log(const struct fx_host *host, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "effect (%s): ", host->effect_dir);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static unsigned int host_compile(const struct fx_host *host, const char *vertex_file,
                                 const char *fragment_file, char *err, size_t err_size)
{
    const struct scn_renderer *r = host->host_data;
    struct scn_error e;
    unsigned int program = 0;
    if (scn_shader_build(host->effect_dir, r->options.snippet_dir, vertex_file, fragment_file,
                         r->compile_defines, &program, NULL, &e) < 0) {
        snprintf(err, err_size, "%s", e.message);
        return 0;
    }
    return program;
}

/* --- programs ------------------------------------------------------------ */

static void lookup_uniforms(struct gpu_program *gp, const struct scn_plugin *plugin)
{
    GLuint p = gp->program;
    struct core_uniforms *u = &gp->u;
    u->model = glGetUniformLocation(p, "u_model");
    u->view = glGetUniformLocation(p, "u_view");
    u->projection = glGetUniformLocation(p, "u_projection");
    u->model_view = glGetUniformLocation(p, "u_model_view");
    u->normal_matrix = glGetUniformLocation(p, "u_normal_matrix");
    u->eye_to_world = glGetUniformLocation(p, "u_eye_to_world");
    u->inverse_view_projection = glGetUniformLocation(p, "u_inverse_view_projection");
    u->camera_position = glGetUniformLocation(p, "u_camera_position");
    u->light_position = glGetUniformLocation(p, "u_light_position");
    u->light_color = glGetUniformLocation(p, "u_light_color");
    u->light_count = glGetUniformLocation(p, "u_light_count");
    u->ambient = glGetUniformLocation(p, "u_ambient");
    u->material_ambient = glGetUniformLocation(p, "u_material_ambient");
    u->material_diffuse = glGetUniformLocation(p, "u_material_diffuse");
    u->material_specular = glGetUniformLocation(p, "u_material_specular");
    u->material_shininess = glGetUniformLocation(p, "u_material_shininess");
    u->material_ior = glGetUniformLocation(p, "u_material_ior");
    u->scene_ior = glGetUniformLocation(p, "u_scene_ior");
    u->texture = glGetUniformLocation(p, "u_texture");
    u->has_texture = glGetUniformLocation(p, "u_has_texture");
    u->time = glGetUniformLocation(p, "u_time");
    u->viewport = glGetUniformLocation(p, "u_viewport");
    u->sphere_radius = glGetUniformLocation(p, "u_sphere_radius");
    u->water_wave_count = glGetUniformLocation(p, "u_water_wave_count");
    u->water_wave = glGetUniformLocation(p, "u_water_wave");
    u->water_phase = glGetUniformLocation(p, "u_water_phase");
    u->water_eye_object = glGetUniformLocation(p, "u_water_eye_object");
    u->water_cell = glGetUniformLocation(p, "u_water_cell");
    u->water_refine = glGetUniformLocation(p, "u_water_refine");

    /* Unit 0 is the material's texture; parameters take the next ones, an
     * environment two (sphere map and cube map: samplers of different types
     * must never share a unit, even when one of them is unused). */
    int unit = 1;
    for (uint32_t i = 0; i < plugin->fx.param_count; i++) {
        const struct fx_param *fp = &plugin->fx.params[i];
        struct param_uniforms *pu = &gp->p[i];
        char name[160];
        pu->value = glGetUniformLocation(p, fp->name);
        pu->spheremap = pu->cube = pu->kind = pu->from_eye = -1;
        pu->unit = pu->cube_unit = -1;
        if (fp->type == FX_PARAM_TEXTURE2D) {
            pu->unit = unit++;
        } else if (fp->type == FX_PARAM_ENVIRONMENT) {
            snprintf(name, sizeof name, "%s_spheremap", fp->name);
            pu->spheremap = glGetUniformLocation(p, name);
            snprintf(name, sizeof name, "%s_cube", fp->name);
            pu->cube = glGetUniformLocation(p, name);
            snprintf(name, sizeof name, "%s_kind", fp->name);
            pu->kind = glGetUniformLocation(p, name);
            snprintf(name, sizeof name, "%s_from_eye", fp->name);
            pu->from_eye = glGetUniformLocation(p, name);
            pu->unit = unit++;
            pu->cube_unit = unit++;
        }
    }
    /* Sampler units never change: set them once. */
    glUseProgram(p);
    if (u->texture >= 0)
        glUniform1i(u->texture, 0);
    for (uint32_t i = 0; i < plugin->fx.param_count; i++) {
        struct param_uniforms *pu = &gp->p[i];
        if (plugin->fx.params[i].type == FX_PARAM_TEXTURE2D && pu->value >= 0)
            glUniform1i(pu->value, pu->unit);
        if (pu->spheremap >= 0)
            glUniform1i(pu->spheremap, pu->unit);
        if (pu->cube >= 0)
            glUniform1i(pu->cube, pu->cube_unit);
    }
    glUseProgram(0);
}

/* ABI 1.1's flags, read only when the plugin's descriptor is big enough to
 * hold them (a 1.0 plugin: no flags). */
static uint32_t effect_flags(const struct scn_plugin *plugin)
{
    if (plugin->fx.size < offsetof(struct fx_effect, flags) + sizeof plugin->fx.flags)
        return 0;
    return plugin->fx.flags;
}

/* The effect's normal program, or (impostor) its SCN_SPHERE_IMPOSTOR 1
 * variant. Each gets its own create state: the callback looks up uniforms
 * in the program it is given. */
static int build_program(struct scn_renderer *r, int e, bool impostor, struct gpu_program *out,
                         struct scn_error *err)
{
    const struct scn_plugin *plugin = &r->plan->effects[e];
    const char *what = impostor ? " (sphere impostor program)" : "";
    struct gpu_program gp;
    memset(&gp, 0, sizeof gp);
    r->compile_defines = impostor              ? r->impostor_defines
                         : r->effect_water[e] ? r->water_defines
                                              : r->defines;
    if (scn_shader_build(plugin->dir, r->options.snippet_dir, plugin->fx.vertex_shader,
                         plugin->fx.fragment_shader, r->compile_defines, &gp.program, &gp.files,
                         err) < 0) {
        r->compile_defines = r->defines;
        return scn_fail_prefix(err, "effect '%s'%s", plugin->name, what);
    }
    lookup_uniforms(&gp, plugin);
    if (plugin->fx.size >= offsetof(struct fx_effect, create) + sizeof(void *) &&
        plugin->fx.create) {
        char msg[512] = "";
        r->host.effect_dir = plugin->dir;
        gp.state = plugin->fx.create(&r->host, gp.program, msg, sizeof msg);
        if (!gp.state && msg[0]) {
            r->compile_defines = r->defines;
            glDeleteProgram(gp.program);
            scn_shader_files_free(&gp.files);
            return scn_fail(err, "effect '%s'%s: create refused: %s", plugin->name, what, msg);
        }
    }
    r->compile_defines = r->defines;
    *out = gp;
    return 0;
}

static void destroy_program(struct scn_renderer *r, int e, struct gpu_program *gp)
{
    const struct scn_plugin *plugin = &r->plan->effects[e];
    if (gp->state && plugin->fx.size >= offsetof(struct fx_effect, destroy) + sizeof(void *) &&
        plugin->fx.destroy) {
        r->host.effect_dir = plugin->dir;
        plugin->fx.destroy(gp->state, &r->host);
    }
    if (gp->program)
        glDeleteProgram(gp->program);
    scn_shader_files_free(&gp->files);
    memset(gp, 0, sizeof *gp);
}

/* --- meshes -------------------------------------------------------------- */

static void upload_attribute(GLuint buffer, GLuint location, int components,
                             const float *data, uint32_t count, bool dynamic)
{
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)((size_t)count * (size_t)components * sizeof(float)),
                 data, dynamic ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, NULL);
}

static void upload_mesh(struct gpu_mesh *gm, bool dynamic)
{
    const struct scn_mesh *m = &gm->cpu;
    glGenVertexArrays(1, &gm->vao);
    glBindVertexArray(gm->vao);
    glGenBuffers(4, gm->buffers);
    upload_attribute(gm->buffers[0], FX_LOCATION_POSITION, 3, m->positions, m->vertex_count,
                     dynamic);
    if (m->normals)
        upload_attribute(gm->buffers[1], FX_LOCATION_NORMAL, 3, m->normals, m->vertex_count,
                         dynamic);
    if (m->uvs)
        upload_attribute(gm->buffers[2], FX_LOCATION_UV, 2, m->uvs, m->vertex_count, false);
    if (m->tangents)
        upload_attribute(gm->buffers[3], FX_LOCATION_TANGENT, 4, m->tangents, m->vertex_count,
                         dynamic);
    glGenBuffers(1, &gm->index_buffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gm->index_buffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)((size_t)m->index_count * sizeof(uint32_t)),
                 m->indices, GL_STATIC_DRAW);
    gm->index_count = (GLsizei)m->index_count;
    glBindVertexArray(0);
}

static void update_water(struct scn_renderer *r, const struct scn_object *o, struct gpu_mesh *gm,
                         double t)
{
    if (gm->last_time == t)
        return;
    int rx, rz;
    scn_water_cells(&r->scene->quality, o, &rx, &rz);
    scn_mesh_water_update(&gm->cpu, rx, rz, o->waves, o->wave_count, t,
                          r->scene->quality.water_normals);
    if (gm->cpu.tangents && r->scene->quality.tangents == SCN_TANGENTS_PER_FACE)
        scn_mesh_compute_tangents(&gm->cpu, SCN_TANGENTS_PER_FACE, NULL);
    const struct scn_mesh *m = &gm->cpu;
    size_t n = m->vertex_count;
    glBindBuffer(GL_ARRAY_BUFFER, gm->buffers[0]);
    glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)(n * 3 * sizeof(float)), m->positions);
    if (m->normals) {
        glBindBuffer(GL_ARRAY_BUFFER, gm->buffers[1]);
        glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)(n * 3 * sizeof(float)), m->normals);
    }
    if (m->tangents) {
        glBindBuffer(GL_ARRAY_BUFFER, gm->buffers[3]);
        glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)(n * 4 * sizeof(float)), m->tangents);
    }
    gm->last_time = t;
}

/* The bounding cube [-r, r]^3 of a sphere of radius r, object space:
 * 8 corners (corner i has x = +r when bit 0 of i is set, y bit 1, z bit 2),
 * 12 triangles wound counter-clockwise seen from outside. Positions only:
 * the impostor program computes everything else from the ray. */
static int impostor_cube(struct scn_mesh *m, double radius, struct scn_error *err)
{
    static const uint32_t cube_indices[36] = {
        4, 6, 2, 4, 2, 0, /* -x */ 1, 3, 7, 1, 7, 5, /* +x */
        0, 1, 5, 0, 5, 4, /* -y */ 6, 7, 3, 6, 3, 2, /* +y */
        2, 3, 1, 2, 1, 0, /* -z */ 4, 5, 7, 4, 7, 6, /* +z */
    };
    memset(m, 0, sizeof *m);
    m->positions = malloc(8 * 3 * sizeof *m->positions);
    m->indices = malloc(sizeof cube_indices);
    if (!m->positions || !m->indices) {
        scn_mesh_free(m);
        return scn_fail(err, "out of memory building a sphere impostor");
    }
    for (int i = 0; i < 8; i++)
        for (int k = 0; k < 3; k++)
            m->positions[i * 3 + k] = (float)((i >> k) & 1 ? radius : -radius);
    memcpy(m->indices, cube_indices, sizeof cube_indices);
    m->vertex_count = 8;
    m->index_count = 36;
    return 0;
}

/* Is this object drawn as a ray-cast impostor? A sphere, with the quality
 * knob on, of an effect whose GLSL supports it. */
static bool object_is_impostor(const struct scn_renderer *r, int index)
{
    const struct scn_object *o = &r->scene->objects[index];
    if (!r->scene->quality.sphere_impostor || o->type != SCN_OBJECT_SPHERE)
        return false;
    int e = r->plan->materials[o->material].effect;
    return e >= 0 && (effect_flags(&r->plan->effects[e]) & FX_FLAG_SPHERE_IMPOSTOR);
}

static int build_mesh(struct scn_renderer *r, int index, struct scn_error *err)
{
    const struct scene *s = r->scene;
    const struct scn_object *o = &s->objects[index];
    struct gpu_mesh *gm = &r->meshes[index];
    uint32_t fx_attrs = r->plan->object_attributes[index];
    uint32_t attrs = 0;
    if (fx_attrs & FX_ATTR_NORMAL)
        attrs |= SCN_MESH_NORMALS;
    if (fx_attrs & FX_ATTR_UV)
        attrs |= SCN_MESH_UVS;
    if (fx_attrs & FX_ATTR_TANGENT)
        attrs |= SCN_MESH_TANGENTS;
    int rc = 0;
    const double unit[3] = {1, 1, 1}, origin[3] = {0, 0, 0};
    switch (o->type) {
    case SCN_OBJECT_SPHERE:
        gm->impostor = object_is_impostor(r, index);
        gm->radius = o->radius;
        if (gm->impostor) {
            rc = impostor_cube(&gm->cpu, o->radius, err);
            attrs = 0; /* no tangents to compute */
        } else {
            rc = scn_mesh_sphere(&gm->cpu, s->quality.sphere_slices, s->quality.sphere_stacks,
                                 o->radius, attrs, err);
        }
        scn_mat4_translate_scale(o->center, o->scale, gm->model);
        break;
    case SCN_OBJECT_TRIANGLES:
        rc = scn_mesh_triangles(&gm->cpu, o->triangle_count,
                                (const double(*)[3])o->positions,
                                (const double(*)[3])o->normals, (const double(*)[2])o->uvs,
                                attrs, err);
        scn_mat4_translate_scale(origin, unit, gm->model);
        break;
    case SCN_OBJECT_WATER: {
        int rx, rz;
        scn_water_cells(&s->quality, o, &rx, &rz);
        rc = scn_mesh_water(&gm->cpu, rx, rz, attrs, err);
        if (rc == 0)
            scn_mesh_water_update(&gm->cpu, rx, rz, o->waves, o->wave_count, s->time,
                                  s->quality.water_normals);
        scn_mat4_translate_scale(o->position, o->scale, gm->model);
        gm->last_time = s->time;
        break;
    }
    }
    /* The water's update already wrote exact per-vertex frames from the
     * height field's gradient (and rewrites them every frame); averaging
     * them here would make the first frame differ from every later one. */
    bool water_frames_done = o->type == SCN_OBJECT_WATER &&
                             s->quality.tangents == SCN_TANGENTS_PER_VERTEX;
    if (rc == 0 && (attrs & SCN_MESH_TANGENTS) && !water_frames_done)
        rc = scn_mesh_compute_tangents(&gm->cpu, s->quality.tangents, err);
    if (rc < 0)
        return scn_fail_prefix(err, "%s:%d:%d: objects[%d]", s->path, o->pos.line, o->pos.col,
                               index);
    upload_mesh(gm, o->type == SCN_OBJECT_WATER);
    return 0;
}

/* --- framebuffers -------------------------------------------------------- */

static int create_targets(struct scn_renderer *r, struct scn_error *err)
{
    int w = r->options.width, h = r->options.height;
    GLenum color_format = r->options.float_target ? GL_RGBA32F : GL_RGBA8;
    glGenFramebuffers(1, &r->fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, r->fbo);
    glGenRenderbuffers(1, &r->color);
    glBindRenderbuffer(GL_RENDERBUFFER, r->color);
    glRenderbufferStorage(GL_RENDERBUFFER, color_format, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r->color);
    glGenRenderbuffers(1, &r->depth);
    glBindRenderbuffer(GL_RENDERBUFFER, r->depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, r->depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return scn_fail(err, "the %dx%d framebuffer is incomplete", w, h);

    int samples = r->scene->quality.msaa;
    if (samples > 1) {
        GLint max_samples = 0;
        glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
        if (samples > max_samples)
            samples = max_samples;
    }
    r->samples = samples > 1 ? samples : 0;
    if (r->samples) {
        glGenFramebuffers(1, &r->msaa_fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, r->msaa_fbo);
        glGenRenderbuffers(1, &r->msaa_color);
        glBindRenderbuffer(GL_RENDERBUFFER, r->msaa_color);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, r->samples, color_format, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  r->msaa_color);
        glGenRenderbuffers(1, &r->msaa_depth);
        glBindRenderbuffer(GL_RENDERBUFFER, r->msaa_depth);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, r->samples, GL_DEPTH_COMPONENT24, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                  r->msaa_depth);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            return scn_fail(err, "the %dx%d %d-sample framebuffer is incomplete", w, h,
                            r->samples);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return scn_gl_check("framebuffer", err);
}

/* --- create / destroy ---------------------------------------------------- */

static void make_defines(struct scn_renderer *r)
{
    const struct scn_quality *q = &r->scene->quality;
    char base[900];
    snprintf(base, sizeof base,
             "#define SCN_LIGHTING_PER_VERTEX %d\n"
             "#define SCN_FRESNEL_EXACT %d\n"
             "#define SCN_MAX_LIGHTS %d\n",
             q->lighting == SCN_LIGHTING_PER_VERTEX, q->fresnel == SCN_FRESNEL_EXACT,
             SCN_MAX_LIGHTS);
    /* Every program sees SCN_SPHERE_IMPOSTOR defined (0 or 1), so an effect
     * may test it with #if whatever its flags. */
    snprintf(r->defines, sizeof r->defines,
             "%s#define SCN_SPHERE_IMPOSTOR 0\n#define SCN_WATER_PER_PIXEL 0\n", base);
    /* water.glsl's per-pixel normal is compiled in only for the effects
     * that draw water with quality.water_normals = per_pixel: every other
     * program keeps the interpolated normal at no cost (llvmpipe runs both
     * sides of a uniform branch under a mask). */
    snprintf(r->water_defines, sizeof r->water_defines,
             "%s#define SCN_SPHERE_IMPOSTOR 0\n#define SCN_WATER_PER_PIXEL 1\n", base);
    /* On a multisampled target the impostor's alpha is its coverage of the
     * pixel (alpha-to-coverage, impostor.glsl): needs r->samples, so this
     * runs after create_targets. */
    snprintf(r->impostor_defines, sizeof r->impostor_defines,
             "%s#define SCN_SPHERE_IMPOSTOR 1\n#define SCN_IMPOSTOR_COVERAGE %d\n"
             "#define SCN_WATER_PER_PIXEL 0\n", base,
             r->samples ? 1 : 0);
    r->compile_defines = r->defines;
}

int scn_renderer_create(const struct scene *scene, const struct scn_plan *plan,
                        const struct scn_assets *assets, const struct scn_render_options *options,
                        struct scn_renderer **out, struct scn_error *err)
{
    struct scn_renderer *r = calloc(1, sizeof *r);
    if (!r)
        return scn_fail(err, "out of memory");
    r->scene = scene;
    r->plan = plan;
    r->options = *options;
    snprintf(r->snippet_dir, sizeof r->snippet_dir, "%s",
             options->snippet_dir ? options->snippet_dir : "");
    r->options.snippet_dir = r->snippet_dir;
    host_get_proc = options->get_proc;
    host_ctx = options->backend_ctx;
    r->host.size = sizeof r->host;
    r->host.gl_proc = host_gl_proc;
    r->host.log = host_log;
    r->host.compile = host_compile;
    r->host.host_data = r;
    r->textures = calloc((size_t)scene->texture_count + 1, sizeof *r->textures);
    r->env_sphere = calloc((size_t)scene->environment_count + 1, sizeof *r->env_sphere);
    r->env_cube = calloc((size_t)scene->environment_count + 1, sizeof *r->env_cube);
    r->meshes = calloc((size_t)scene->object_count + 1, sizeof *r->meshes);
    if (!r->textures || !r->env_sphere || !r->env_cube || !r->meshes) {
        scn_renderer_destroy(r);
        return scn_fail(err, "out of memory");
    }
    double t0 = now_seconds();
    /* Filter cube maps across face edges (GL 3.2+); every cube-map lookup,
     * the background's included, needs it from the first frame. */
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    int rc = create_targets(r, err);
    make_defines(r);
    static const unsigned char white[4] = {255, 255, 255, 255};
    if (rc == 0) {
        glGenTextures(1, &r->white);
        glBindTexture(GL_TEXTURE_2D, r->white);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    for (int t = 0; t < scene->texture_count && rc == 0; t++)
        if (plan->texture_used[t])
            rc = scn_texture_upload_2d(&assets->textures[t], scene->textures[t].filter,
                                       &scene->quality, &r->textures[t], err);
    for (int e = 0; e < scene->environment_count && rc == 0; e++) {
        if (plan->environment_kinds[e] & (1u << FX_ENV_SPHEREMAP))
            rc = scn_texture_upload_spheremap(&assets->environments[e].spheremap,
                                              &scene->quality, &r->env_sphere[e], err);
        if (rc == 0 && (plan->environment_kinds[e] & (1u << FX_ENV_CUBEMAP)))
            rc = scn_texture_upload_cubemap(assets->environments[e].faces, &scene->quality,
                                            &r->env_cube[e], err);
    }
    for (int o = 0; o < scene->object_count && rc == 0; o++) {
        rc = build_mesh(r, o, err);
        int e = plan->materials[scene->objects[o].material].effect;
        if (rc == 0 && r->meshes[o].impostor)
            r->effect_impostor[e] = true;
        if (scene->objects[o].type == SCN_OBJECT_WATER &&
            scene->quality.water_normals == SCN_WATER_NORMALS_PER_PIXEL)
            r->effect_water[e] = true;
    }
    if (rc == 0)
        glGenVertexArrays(1, &r->empty_vao);
    r->upload_seconds = now_seconds() - t0;
    double t1 = now_seconds();
    for (int e = 0; e < plan->effect_count && rc == 0; e++) {
        rc = build_program(r, e, false, &r->programs[e], err);
        if (rc == 0 && r->effect_impostor[e])
            rc = build_program(r, e, true, &r->impostors[e], err);
    }
    r->compile_seconds = now_seconds() - t1;
    if (rc == 0)
        rc = scn_gl_check("scene setup", err);
    if (rc < 0) {
        scn_renderer_destroy(r);
        return -1;
    }
    *out = r;
    return 0;
}

void scn_renderer_destroy(struct scn_renderer *r)
{
    if (!r)
        return;
    for (int e = 0; e < r->plan->effect_count; e++) {
        destroy_program(r, e, &r->programs[e]);
        destroy_program(r, e, &r->impostors[e]);
    }
    if (r->textures)
        for (int t = 0; t < r->scene->texture_count; t++)
            if (r->textures[t])
                glDeleteTextures(1, &r->textures[t]);
    for (int e = 0; r->env_sphere && e < r->scene->environment_count; e++) {
        if (r->env_sphere[e])
            glDeleteTextures(1, &r->env_sphere[e]);
        if (r->env_cube[e])
            glDeleteTextures(1, &r->env_cube[e]);
    }
    if (r->meshes)
        for (int o = 0; o < r->scene->object_count; o++) {
            struct gpu_mesh *gm = &r->meshes[o];
            if (gm->vao) {
                glDeleteVertexArrays(1, &gm->vao);
                glDeleteBuffers(4, gm->buffers);
                glDeleteBuffers(1, &gm->index_buffer);
            }
            scn_mesh_free(&gm->cpu);
        }
    if (r->white)
        glDeleteTextures(1, &r->white);
    if (r->empty_vao)
        glDeleteVertexArrays(1, &r->empty_vao);
    if (r->fbo) {
        glDeleteFramebuffers(1, &r->fbo);
        glDeleteRenderbuffers(1, &r->color);
        glDeleteRenderbuffers(1, &r->depth);
    }
    if (r->msaa_fbo) {
        glDeleteFramebuffers(1, &r->msaa_fbo);
        glDeleteRenderbuffers(1, &r->msaa_color);
        glDeleteRenderbuffers(1, &r->msaa_depth);
    }
    free(r->textures);
    free(r->env_sphere);
    free(r->env_cube);
    free(r->meshes);
    free(r);
}

/* --- drawing ------------------------------------------------------------- */

static void uniform_mat4(GLint loc, const double m[16])
{
    if (loc < 0)
        return;
    float f[16];
    scn_mat4_to_float(m, f);
    glUniformMatrix4fv(loc, 1, GL_FALSE, f);
}

static void uniform_mat3(GLint loc, const double m[9])
{
    if (loc < 0)
        return;
    float f[9];
    for (int i = 0; i < 9; i++)
        f[i] = (float)m[i];
    glUniformMatrix3fv(loc, 1, GL_FALSE, f);
}

static void uniform_vec3(GLint loc, const double v[3])
{
    if (loc >= 0)
        glUniform3f(loc, (float)v[0], (float)v[1], (float)v[2]);
}

/* The rotation part of eye -> world (column-major 3x3). */
static void eye_to_world3(const struct scn_view_matrices *v, double out[9])
{
    for (int c = 0; c < 3; c++)
        for (int row = 0; row < 3; row++)
            out[c * 3 + row] = v->view_inverse[c * 4 + row];
}

/* Eye space -> an environment's own frame: world space for cube maps and
 * the analytic sky; for sphere maps the map frame of envmap.h (map x =
 * world x, map y = world -z, map z = world y). */
static void env_from_eye(const struct scn_view_matrices *v, int kind, double out[9])
{
    double e2w[9];
    eye_to_world3(v, e2w);
    if (kind != FX_ENV_SPHEREMAP) {
        memcpy(out, e2w, sizeof e2w);
        return;
    }
    for (int c = 0; c < 3; c++) {
        double wx = e2w[c * 3 + 0], wy = e2w[c * 3 + 1], wz = e2w[c * 3 + 2];
        out[c * 3 + 0] = wx;
        out[c * 3 + 1] = -wz;
        out[c * 3 + 2] = wy;
    }
}

static void bind_frame_uniforms(struct scn_renderer *r, const struct gpu_program *gp, double t)
{
    const struct scene *s = r->scene;
    const struct core_uniforms *u = &gp->u;
    uniform_mat4(u->view, r->view.view);
    uniform_mat4(u->projection, r->view.projection);
    double e2w[9];
    eye_to_world3(&r->view, e2w);
    uniform_mat3(u->eye_to_world, e2w);
    if (u->inverse_view_projection >= 0) {
        double vp[16], inv[16];
        scn_mat4_multiply(r->view.projection, r->view.view, vp);
        if (scn_mat4_invert(vp, inv) == 0)
            uniform_mat4(u->inverse_view_projection, inv);
    }
    uniform_vec3(u->camera_position, r->view.eye_world);
    if (s->light_count > 0) {
        double eye[3];
        scn_mat4_apply(r->view.view, s->lights[0].position, 1.0, eye);
        uniform_vec3(u->light_position, eye);
        uniform_vec3(u->light_color, s->lights[0].color);
    } else {
        const double zero[3] = {0, 0, 0};
        uniform_vec3(u->light_position, zero);
        uniform_vec3(u->light_color, zero);
    }
    if (u->light_count >= 0)
        glUniform1i(u->light_count, s->light_count);
    uniform_vec3(u->ambient, s->ambient);
    if (u->scene_ior >= 0)
        glUniform1f(u->scene_ior, (float)s->ior);
    if (u->time >= 0)
        glUniform1f(u->time, (float)t);
    if (u->viewport >= 0)
        glUniform2f(u->viewport, (float)r->options.width, (float)r->options.height);
}

static void bind_params(struct scn_renderer *r, const struct scn_plugin *plugin,
                        const struct gpu_program *gp, const struct scn_param_binding *params)
{
    for (uint32_t i = 0; i < plugin->fx.param_count; i++) {
        const struct fx_param *fp = &plugin->fx.params[i];
        const struct param_uniforms *pu = &gp->p[i];
        const struct scn_param_binding *b = &params[i];
        switch (fp->type) {
        case FX_PARAM_FLOAT:
            if (pu->value >= 0)
                glUniform1f(pu->value, b->v[0]);
            break;
        case FX_PARAM_INT:
        case FX_PARAM_BOOL:
            if (pu->value >= 0)
                glUniform1i(pu->value, (GLint)b->v[0]);
            break;
        case FX_PARAM_VEC3:
        case FX_PARAM_COLOR:
            if (pu->value >= 0)
                glUniform3f(pu->value, b->v[0], b->v[1], b->v[2]);
            break;
        case FX_PARAM_TEXTURE2D:
            glActiveTexture((GLenum)(GL_TEXTURE0 + pu->unit));
            glBindTexture(GL_TEXTURE_2D, b->texture >= 0 ? r->textures[b->texture] : r->white);
            break;
        case FX_PARAM_ENVIRONMENT: {
            int e = b->environment;
            glActiveTexture((GLenum)(GL_TEXTURE0 + pu->unit));
            glBindTexture(GL_TEXTURE_2D, e >= 0 ? r->env_sphere[e] : 0);
            glActiveTexture((GLenum)(GL_TEXTURE0 + pu->cube_unit));
            glBindTexture(GL_TEXTURE_CUBE_MAP, e >= 0 ? r->env_cube[e] : 0);
            if (pu->kind >= 0)
                glUniform1i(pu->kind, b->env_kind);
            if (pu->from_eye >= 0) {
                double m[9];
                env_from_eye(&r->view, b->env_kind, m);
                uniform_mat3(pu->from_eye, m);
            }
            break;
        }
        }
    }
    glActiveTexture(GL_TEXTURE0);
}

static void call_bind(struct scn_renderer *r, const struct scn_plugin *plugin,
                      const struct gpu_program *gp, const struct scn_param_binding *params,
                      double t)
{
    if (plugin->fx.size < offsetof(struct fx_effect, bind) + sizeof(void *) || !plugin->fx.bind)
        return;
    struct fx_value values[SCN_MAX_PARAMS];
    for (uint32_t i = 0; i < plugin->fx.param_count; i++) {
        memcpy(values[i].v, params[i].v, sizeof values[i].v);
        values[i].texture = 0;
        if (params[i].texture >= 0)
            values[i].texture = r->textures[params[i].texture];
        if (params[i].environment >= 0)
            values[i].texture = params[i].env_kind == FX_ENV_CUBEMAP
                                    ? r->env_cube[params[i].environment]
                                    : r->env_sphere[params[i].environment];
        values[i].env_kind = params[i].env_kind;
    }
    struct fx_draw draw = {gp->program, values, (float)t, r->options.width, r->options.height};
    r->host.effect_dir = plugin->dir;
    plugin->fx.bind(gp->state, &r->host, &draw);
}

static void draw_background(struct scn_renderer *r, double t)
{
    int e = r->plan->background_effect;
    const struct gpu_program *gp = &r->programs[e];
    glUseProgram(gp->program);
    bind_frame_uniforms(r, gp, t);
    bind_params(r, &r->plan->effects[e], gp, r->plan->background_params);
    call_bind(r, &r->plan->effects[e], gp, r->plan->background_params, t);
    /* Drawn after the objects, at the far plane: glDepthRange(1, 1) puts
     * every fragment of the triangle at depth 1 whatever z the effect's
     * vertex shader writes, so GL_LEQUAL passes exactly where the clear's
     * 1.0 is still there (no object) and the pixels the objects cover are
     * never shaded for the background only to be painted over. */
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glDepthRange(1.0, 1.0);
    glBindVertexArray(r->empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3); /* one triangle covering the screen */
    glDepthRange(0.0, 1.0);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}

/* Determinant of the upper 3x3 of a column-major 4x4: negative when the
 * transform mirrors, which turns a triangle's winding around on screen. */
static double det3(const double m[16])
{
    return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
           m[8] * (m[1] * m[6] - m[5] * m[2]);
}

/* GL state of the impostor pass. Depth clamping turns the near and far
 * clip planes off for the cubes (the fragment shader clips the sphere
 * itself, exactly where a mesh would be clipped: a cube face in front of
 * the near plane can hold sphere points behind it). Culling the faces that
 * look at the eye leaves the far ones, which cover every ray through the
 * cube whether the eye is outside it or inside: one fragment per pixel. */
static void impostor_state(struct scn_renderer *r, bool on)
{
    /* Multisampled: the fragment's alpha (its coverage of the pixel) picks
     * the samples it writes; the alpha channel itself stays as it was. */
    if (r->samples) {
        if (on) {
            glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
        } else {
            glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        }
    }
    if (on) {
        glEnable(GL_DEPTH_CLAMP);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
    } else {
        glDisable(GL_DEPTH_CLAMP);
        glDisable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
    }
}

/* water.glsl's uniforms for one object: its waves when it is water shaded
 * with per-pixel normals, else a wave count of 0 (the interpolated vertex
 * normal). The time phase omega t is reduced modulo 2 pi in double here so
 * the shader's float keeps its precision however long the scene runs. */
static void bind_water_waves(struct scn_renderer *r, const struct gpu_program *gp,
                             const struct scn_object *obj, const struct gpu_mesh *gm, double t)
{
    if (gp->u.water_wave_count < 0)
        return;
    bool per_pixel = obj->type == SCN_OBJECT_WATER &&
                     r->scene->quality.water_normals == SCN_WATER_NORMALS_PER_PIXEL;
    int n = per_pixel ? obj->wave_count : 0;
    if (n > SCN_MAX_WAVES)
        n = SCN_MAX_WAVES;
    if (n > 0) {
        float wave[4 * SCN_MAX_WAVES], phase[4 * SCN_MAX_WAVES];
        for (int w = 0; w < n; w++) {
            const struct scn_wave *wv = &obj->waves[w];
            wave[4 * w + 0] = (float)wv->origin[0];
            wave[4 * w + 1] = (float)wv->origin[1];
            wave[4 * w + 2] = (float)wv->falloff;
            wave[4 * w + 3] = (float)wv->amplitude;
            phase[4 * w + 0] = (float)wv->frequency;
            phase[4 * w + 1] = (float)fmod(wv->time_rate * t, 6.283185307179586);
            phase[4 * w + 2] = phase[4 * w + 3] = 0.0f;
        }
        if (gp->u.water_wave >= 0)
            glUniform4fv(gp->u.water_wave, n, wave);
        if (gp->u.water_phase >= 0)
            glUniform4fv(gp->u.water_phase, n, phase);
        /* The camera in the water's object space, for the ray that the
         * refinement follows onto the surface. */
        double inv[16], eye[3] = {0, 0, 0};
        if (scn_mat4_invert(gm->model, inv) == 0)
            scn_mat4_apply(inv, r->view.eye_world, 1.0, eye);
        if (gp->u.water_eye_object >= 0)
            glUniform4f(gp->u.water_eye_object, (float)eye[0], (float)eye[1], (float)eye[2],
                        1.0f);
        int rx, rz;
        scn_water_cells(&r->scene->quality, obj, &rx, &rz);
        int coarse = rx < rz ? rx : rz;
        if (gp->u.water_cell >= 0)
            glUniform1f(gp->u.water_cell, 2.0f / (float)(coarse > 0 ? coarse : 1));
        if (gp->u.water_refine >= 0)
            glUniform1i(gp->u.water_refine, r->scene->quality.water_refine);
    }
    glUniform1i(gp->u.water_wave_count, n);
}

/* Whether a sphere mesh may be drawn with its back faces culled: only
 * when all of it lies beyond the near plane. Then the eye is outside it and
 * sees only its outside, and culling changes no pixel -- it only skips the
 * far half's triangles, which llvmpipe would otherwise set up and, where
 * they come first in the index order, shade before the near half hides
 * them. A sphere the near plane cuts open shows its inner far side through
 * the cut, as the impostor does too: drawn without culling. mv: object ->
 * eye. */
static bool sphere_cull_safe(const struct scn_renderer *r, const double mv[16], double radius)
{
    double scale = 0.0;
    for (int c = 0; c < 3; c++) {
        double len = sqrt(mv[4 * c] * mv[4 * c] + mv[4 * c + 1] * mv[4 * c + 1] +
                          mv[4 * c + 2] * mv[4 * c + 2]);
        if (len > scale)
            scale = len;
    }
    double bound = radius * scale;   /* eye-space radius of a sphere holding the object */
    double depth = -mv[14];          /* the centre's distance in front of the eye */
    return isfinite(bound) && isfinite(depth) && depth - bound > r->near_plane;
}

/* One effect's objects: the meshes with its normal program, or (impostor)
 * the impostor spheres with its SCN_SPHERE_IMPOSTOR program. */
static void draw_objects(struct scn_renderer *r, int e, bool impostor, double t)
{
    const struct scene *s = r->scene;
    const struct gpu_program *gp = impostor ? &r->impostors[e] : &r->programs[e];
    const struct scn_plugin *plugin = &r->plan->effects[e];
    if (!gp->program)
        return;
    glUseProgram(gp->program);
    bind_frame_uniforms(r, gp, t);
    if (impostor)
        impostor_state(r, true);
    int bound_material = -1;
    for (int o = 0; o < s->object_count; o++) {
        const struct scn_object *obj = &s->objects[o];
        int m = obj->material;
        if (r->plan->materials[m].effect != e)
            continue;
        struct gpu_mesh *gm = &r->meshes[o];
        if (gm->impostor != impostor)
            continue;
        if (obj->type == SCN_OBJECT_WATER)
            update_water(r, obj, gm, t);
        if (m != bound_material) {
            const struct scn_material *mat = &s->materials[m];
            const struct core_uniforms *u = &gp->u;
            uniform_vec3(u->material_ambient, mat->ambient);
            uniform_vec3(u->material_diffuse, mat->diffuse);
            uniform_vec3(u->material_specular, mat->specular);
            if (u->material_shininess >= 0)
                glUniform1f(u->material_shininess, (float)mat->shininess);
            if (u->material_ior >= 0)
                glUniform1f(u->material_ior, (float)mat->ior);
            if (u->has_texture >= 0)
                glUniform1i(u->has_texture, mat->texture >= 0);
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, mat->texture >= 0 ? r->textures[mat->texture] : r->white);
            bind_params(r, plugin, gp, r->plan->materials[m].params);
            call_bind(r, plugin, gp, r->plan->materials[m].params, t);
            bound_material = m;
        }
        double mv[16], nm[9];
        scn_mat4_multiply(r->view.view, gm->model, mv);
        scn_mat3_normal(mv, nm);
        uniform_mat4(gp->u.model, gm->model);
        uniform_mat4(gp->u.model_view, mv);
        uniform_mat3(gp->u.normal_matrix, nm);
        if (gp->u.sphere_radius >= 0)
            glUniform1f(gp->u.sphere_radius, (float)gm->radius);
        bind_water_waves(r, gp, obj, gm, t);
        /* A mirroring model-view reverses the cube's on-screen winding. */
        if (impostor)
            glFrontFace(det3(mv) < 0 ? GL_CW : GL_CCW);
        glBindVertexArray(gm->vao);
        /* Attributes the effect did not ask for were never built: give the
         * shader defined constants instead of stale state. */
        if (!gm->cpu.normals)
            glVertexAttrib4f(FX_LOCATION_NORMAL, 0, 0, 1, 0);
        if (!gm->cpu.uvs)
            glVertexAttrib4f(FX_LOCATION_UV, 0, 0, 0, 1);
        if (!gm->cpu.tangents)
            glVertexAttrib4f(FX_LOCATION_TANGENT, 1, 0, 0, 1);
        bool cull = !impostor && obj->type == SCN_OBJECT_SPHERE &&
                    sphere_cull_safe(r, mv, obj->radius);
        if (cull) {
            /* The sphere mesh winds counter-clockwise seen from outside; a
             * mirroring model-view turns that around on screen. */
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
            glFrontFace(det3(mv) < 0 ? GL_CW : GL_CCW);
        }
        glDrawElements(GL_TRIANGLES, gm->index_count, GL_UNSIGNED_INT, NULL);
        if (cull) {
            glDisable(GL_CULL_FACE);
            glFrontFace(GL_CCW);
        }
    }
    glBindVertexArray(0);
    if (impostor)
        impostor_state(r, false);
}

int scn_renderer_draw(struct scn_renderer *r, double t, const struct scn_camera *camera,
                      struct scn_error *err)
{
    const struct scene *s = r->scene;
    scn_camera_matrices(camera ? camera : &s->camera,
                        (double)r->options.width / (double)r->options.height, &r->view);
    r->near_plane = (camera ? camera : &s->camera)->near_plane;
    glBindFramebuffer(GL_FRAMEBUFFER, r->samples ? r->msaa_fbo : r->fbo);
    glViewport(0, 0, r->options.width, r->options.height);
    const double *bg = s->background.color;
    glClearColor((float)bg[0], (float)bg[1], (float)bg[2], 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    /* No culling: the course's triangles do not agree on a winding, and a
     * mirrored sphere (scale -1) turns its own inside out. */
    glDisable(GL_CULL_FACE);
    if (r->samples)
        glEnable(GL_MULTISAMPLE);
    for (int e = 0; e < r->plan->effect_count; e++)
        if (e != r->plan->background_effect) {
            draw_objects(r, e, false, t);
            if (r->effect_impostor[e])
                draw_objects(r, e, true, t);
        }
    if (r->plan->background_effect >= 0)
        draw_background(r, t);
    glUseProgram(0);
    if (r->samples) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, r->msaa_fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, r->fbo);
        glBlitFramebuffer(0, 0, r->options.width, r->options.height, 0, 0, r->options.width,
                          r->options.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return scn_gl_check("drawing the frame", err);
}

int scn_renderer_read(struct scn_renderer *r, struct scn_image *img, struct scn_error *err)
{
    int w = r->options.width, h = r->options.height;
    struct scn_image out;
    if (scn_image_alloc(&out, w, h, r->options.float_target, err) < 0)
        return -1;
    size_t row = (size_t)w * 4 * (out.is_float ? sizeof(float) : 1);
    unsigned char *tmp = malloc(row * (size_t)h);
    if (!tmp) {
        scn_image_free(&out);
        return scn_fail(err, "out of memory reading back the frame");
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, r->fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, out.is_float ? GL_FLOAT : GL_UNSIGNED_BYTE, tmp);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    unsigned char *dst = out.is_float ? (unsigned char *)out.pixelsf : out.pixels8;
    /* GL's row 0 is the bottom; images are top first. */
    for (int y = 0; y < h; y++)
        memcpy(dst + row * (size_t)y, tmp + row * (size_t)(h - 1 - y), row);
    free(tmp);
    if (scn_gl_check("reading the frame", err) < 0) {
        scn_image_free(&out);
        return -1;
    }
    *img = out;
    return 0;
}

int scn_renderer_readback_loop(struct scn_renderer *r, double t, double time_step, int frames,
                               double *seconds, double *total, struct scn_error *err)
{
    int w = r->options.width, h = r->options.height;
    GLsizeiptr size = (GLsizeiptr)w * h * 4;
    GLuint pbo[2];
    glGenBuffers(2, pbo);
    for (int i = 0; i < 2; i++) {
        glBindBuffer(GL_PIXEL_PACK_BUFFER, pbo[i]);
        glBufferData(GL_PIXEL_PACK_BUFFER, size, NULL, GL_STREAM_READ);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    volatile unsigned char sink = 0;
    int rc = 0;
    double start = now_seconds();
    for (int i = 0; i <= frames && rc == 0; i++) {
        double t0 = now_seconds();
        if (i < frames) {
            rc = scn_renderer_draw(r, t + time_step * i, NULL, err);
            /* Start this frame's copy into a PBO; it completes asynchronously. */
            glBindFramebuffer(GL_READ_FRAMEBUFFER, r->fbo);
            glReadBuffer(GL_COLOR_ATTACHMENT0);
            glBindBuffer(GL_PIXEL_PACK_BUFFER, pbo[i % 2]);
            glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        }
        if (i > 0) {
            /* Map the previous frame's pixels: by now its copy is done. */
            glBindBuffer(GL_PIXEL_PACK_BUFFER, pbo[(i - 1) % 2]);
            const unsigned char *px = glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, size,
                                                       GL_MAP_READ_BIT);
            if (px) {
                sink ^= px[0] ^ px[size - 1];
                glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
            }
            seconds[i - 1] = now_seconds() - t0;
        }
    }
    *total = now_seconds() - start;
    (void)sink;
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glDeleteBuffers(2, pbo);
    if (rc == 0)
        rc = scn_gl_check("read-back loop", err);
    return rc;
}

unsigned int scn_renderer_framebuffer(const struct scn_renderer *r)
{
    return r->fbo;
}

int scn_renderer_reload_changed(struct scn_renderer *r, struct scn_error *err)
{
    int rebuilt = 0, failed = 0;
    for (int e = 0; e < r->plan->effect_count; e++) {
        struct gpu_program *gp = &r->programs[e];
        struct gpu_program *ip = &r->impostors[e];
        bool with_impostor = r->effect_impostor[e];
        /* Both programs come from the same files (and the impostor one may
         * include impostor.glsl besides): either changing rebuilds both. */
        if (!scn_shader_files_changed(&gp->files) &&
            !(with_impostor && scn_shader_files_changed(&ip->files)))
            continue;
        struct gpu_program fresh, fresh_impostor;
        memset(&fresh_impostor, 0, sizeof fresh_impostor);
        int rc = build_program(r, e, false, &fresh, err);
        if (rc == 0 && with_impostor) {
            rc = build_program(r, e, true, &fresh_impostor, err);
            if (rc < 0)
                destroy_program(r, e, &fresh);
        }
        if (rc < 0) {
            /* Keep drawing with the old programs; remember the new file
             * times so one broken save is reported once, not every frame. */
            scn_shader_files_refresh(&gp->files);
            if (with_impostor)
                scn_shader_files_refresh(&ip->files);
            failed = 1;
            continue;
        }
        destroy_program(r, e, gp);
        *gp = fresh;
        rebuilt++;
        if (with_impostor) {
            destroy_program(r, e, ip);
            *ip = fresh_impostor;
            rebuilt++;
        }
    }
    return failed ? -1 : rebuilt;
}

double scn_renderer_compile_seconds(const struct scn_renderer *r)
{
    return r->compile_seconds;
}

double scn_renderer_upload_seconds(const struct scn_renderer *r)
{
    return r->upload_seconds;
}
