/* oracle_scene.c -- reads the oracle's subset of a scene file with libfyaml
 * and refuses, with one file:line:col line, anything outside it: a key the
 * oracle would silently ignore would make its picture a different scene. */
#include "oracle_scene.h"

#include <errno.h>
#include <libfyaml.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct reader {
    const char *path;
    char dir[ORC_MAX_PATH]; /* the scene file's folder, "" for the cwd */
    struct orc_scene *s;
};

/* libfyaml keeps marks on scalar tokens only; a collection is placed at
 * its first scalar. Lines and columns print 1-based. */
static void node_mark(struct fy_node *n, int *line, int *col)
{
    *line = 0;
    *col = 0;
    while (n) {
        if (fy_node_is_scalar(n)) {
            struct fy_token *t = fy_node_get_scalar_token(n);
            const struct fy_mark *m = t ? fy_token_start_mark(t) : NULL;
            if (m) {
                *line = m->line;
                *col = m->column;
            }
            return;
        }
        if (fy_node_is_sequence(n)) {
            n = fy_node_sequence_get_by_index(n, 0);
        } else {
            void *it = NULL;
            struct fy_node_pair *p = fy_node_mapping_iterate(n, &it);
            n = p ? fy_node_pair_key(p) : NULL;
        }
    }
}

__attribute__((format(printf, 3, 4))) static int fail(const struct reader *r,
                                                     struct fy_node *at, const char *fmt, ...)
{
    int line, col;
    node_mark(at, &line, &col);
    fprintf(stderr, "%s:%d:%d: ", r->path, line + 1, col + 1);
    va_list ap;
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    return -1;
}

static struct fy_node *get(struct fy_node *map, const char *key)
{
    return fy_node_mapping_lookup_by_string(map, key, FY_NT);
}

/* Copies a scalar into buf (NUL-terminated); -1 when it is not a scalar
 * or does not fit. */
static int scalar(struct fy_node *n, char *buf, size_t size)
{
    size_t len;
    const char *text = fy_node_is_scalar(n) ? fy_node_get_scalar(n, &len) : NULL;
    if (!text || len + 1 > size)
        return -1;
    memcpy(buf, text, len);
    buf[len] = '\0';
    return 0;
}

static int require_map(const struct reader *r, struct fy_node *n, const char *what)
{
    if (!n || !fy_node_is_mapping(n))
        return fail(r, n, "%s: expected a mapping", what);
    return 0;
}

/* Every key of `map` must be one of `allowed` (NULL-terminated). */
static int check_keys(const struct reader *r, struct fy_node *map, const char *what,
                      const char *const *allowed)
{
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(map, &it)) != NULL) {
        char key[ORC_MAX_NAME];
        struct fy_node *k = fy_node_pair_key(p);
        if (scalar(k, key, sizeof key) != 0)
            return fail(r, k, "%s: a key must be a short string", what);
        bool known = false;
        for (int i = 0; allowed[i] && !known; i++)
            known = strcmp(key, allowed[i]) == 0;
        if (!known)
            return fail(r, k, "%s.%s: outside the oracle's subset of the scene format", what,
                        key);
    }
    return 0;
}

static int number(const struct reader *r, struct fy_node *n, const char *what, double *out)
{
    char buf[64], *end;
    if (!n || scalar(n, buf, sizeof buf) != 0)
        return fail(r, n, "%s: expected a number", what);
    double v = strtod(buf, &end);
    if (end == buf || *end != '\0' || !isfinite(v))
        return fail(r, n, "%s: expected a finite number, got '%s'", what, buf);
    *out = v;
    return 0;
}

static int integer(const struct reader *r, struct fy_node *n, const char *what, int lo, int hi,
                   int *out)
{
    double v;
    if (number(r, n, what, &v) != 0)
        return -1;
    if (v != floor(v) || v < lo || v > hi)
        return fail(r, n, "%s: expected an integer in [%d, %d]", what, lo, hi);
    *out = (int)v;
    return 0;
}

static int vec(const struct reader *r, struct fy_node *n, const char *what, int count,
               double *out)
{
    if (!n || !fy_node_is_sequence(n) || fy_node_sequence_item_count(n) != count)
        return fail(r, n, "%s: expected %d numbers", what, count);
    for (int i = 0; i < count; i++)
        if (number(r, fy_node_sequence_get_by_index(n, i), what, &out[i]) != 0)
            return -1;
    return 0;
}

static int optional_vec(const struct reader *r, struct fy_node *map, const char *key,
                        const char *what, int count, double *out)
{
    struct fy_node *n = get(map, key);
    return n ? vec(r, n, what, count, out) : 0;
}

static int string(const struct reader *r, struct fy_node *n, const char *what, char *buf,
                  size_t size)
{
    if (!n || scalar(n, buf, size) != 0 || buf[0] == '\0')
        return fail(r, n, "%s: expected a non-empty string (at most %zu bytes)", what,
                    size - 1);
    return 0;
}

/* A file named by the scene: relative paths are relative to its folder. */
static int file_path(const struct reader *r, struct fy_node *n, const char *what, char *out)
{
    char name[ORC_MAX_PATH];
    if (string(r, n, what, name, sizeof name) != 0)
        return -1;
    int len = name[0] == '/' ? snprintf(out, ORC_MAX_PATH, "%s", name)
                             : snprintf(out, ORC_MAX_PATH, "%s%s", r->dir, name);
    if (len < 0 || len >= ORC_MAX_PATH)
        return fail(r, n, "%s: path too long", what);
    return 0;
}

static int filter_of(const struct reader *r, struct fy_node *n, const char *what,
                     enum orc_filter *out)
{
    static const char *const names[] = {"nearest", "bilinear", "trilinear"};
    char buf[32];
    if (string(r, n, what, buf, sizeof buf) == 0)
        for (int i = 0; i < 3; i++)
            if (strcmp(buf, names[i]) == 0) {
                *out = (enum orc_filter)i;
                return 0;
            }
    return fail(r, n, "%s: the oracle knows nearest, bilinear and trilinear", what);
}

/* The position of `name` in a mapping section's keys, -1 when absent. */
static int index_of(struct fy_node *section, const char *name)
{
    void *it = NULL;
    struct fy_node_pair *p;
    char key[ORC_MAX_NAME];
    for (int i = 0; section && (p = fy_node_mapping_iterate(section, &it)) != NULL; i++)
        if (scalar(fy_node_pair_key(p), key, sizeof key) == 0 && strcmp(key, name) == 0)
            return i;
    return -1;
}

static int named_reference(const struct reader *r, struct fy_node *n, const char *what,
                           struct fy_node *section, int *out)
{
    char name[ORC_MAX_NAME];
    if (string(r, n, what, name, sizeof name) != 0)
        return -1;
    if ((*out = index_of(section, name)) < 0)
        return fail(r, n, "%s: no such name '%s'", what, name);
    return 0;
}

/* libfyaml's report of a syntax error, up to its first newline: "file:line:col:
 * error: message", then the source line and a caret, which are dropped. */
struct first_line {
    char text[512];
    size_t len;
    bool done;
};

static void keep_first_line(struct fy_diag *diag, void *user, const char *buf, size_t len)
{
    (void)diag;
    struct first_line *f = user;
    for (size_t i = 0; i < len && !f->done; i++) {
        if (buf[i] == '\n' && f->len > 0)
            f->done = true;
        else if (buf[i] != '\n' && f->len + 1 < sizeof f->text)
            f->text[f->len++] = buf[i];
    }
    f->text[f->len] = '\0';
}

static void cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* ------------------------------------------------------------ sections */

static int read_camera(const struct reader *r, struct fy_node *n)
{
    static const char *const keys[] = {"position", "look_at", "up", "orientation",
                                       "fov", "near", "far", NULL};
    struct orc_scene *s = r->s;
    if (require_map(r, n, "camera") != 0 || check_keys(r, n, "camera", keys) != 0 ||
        vec(r, get(n, "position"), "camera.position", 3, s->position) != 0 ||
        optional_vec(r, n, "look_at", "camera.look_at", 3, s->look_at) != 0 ||
        optional_vec(r, n, "up", "camera.up", 3, s->up) != 0)
        return -1;
    struct fy_node *v;
    if ((v = get(n, "orientation")) != NULL) {
        if (get(n, "look_at") || get(n, "up"))
            return fail(r, v, "camera.orientation: give it or look_at/up, not both");
        if (vec(r, v, "camera.orientation", 4, s->orientation) != 0)
            return -1;
        double *q = s->orientation;
        double len = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        if (fabs(len - 1) > 1e-3)
            return fail(r, v, "camera.orientation: not a unit quaternion (length %g)", len);
        for (int i = 0; i < 4; i++)
            q[i] /= len;
        s->has_orientation = true;
    }
    if ((v = get(n, "fov")) && number(r, v, "camera.fov", &s->fov_degrees) != 0)
        return -1;
    if ((v = get(n, "near")) && number(r, v, "camera.near", &s->near_plane) != 0)
        return -1;
    if ((v = get(n, "far")) && number(r, v, "camera.far", &s->far_plane) != 0)
        return -1;
    if (!s->has_orientation) {
        double d[3], x[3];
        for (int i = 0; i < 3; i++)
            d[i] = s->look_at[i] - s->position[i];
        cross(d, s->up, x);
        /* gluLookAt's frame needs a view direction and an up not along it. */
        if (!(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] > 0))
            return fail(r, n, "camera: look_at must differ from position and up must not be "
                              "parallel to the view");
    }
    if (!(s->fov_degrees > 0 && s->fov_degrees < 180 && s->near_plane > 0 &&
          s->far_plane > s->near_plane))
        return fail(r, n, "camera: needs 0 < fov < 180 and 0 < near < far");
    return 0;
}

static int read_image(const struct reader *r, struct fy_node *n)
{
    static const char *const keys[] = {"width", "height", NULL};
    struct fy_node *v;
    if (require_map(r, n, "image") != 0 || check_keys(r, n, "image", keys) != 0)
        return -1;
    if ((v = get(n, "width")) && integer(r, v, "image.width", 1, 8192, &r->s->width) != 0)
        return -1;
    if ((v = get(n, "height")) && integer(r, v, "image.height", 1, 8192, &r->s->height) != 0)
        return -1;
    return 0;
}

static int read_lights(const struct reader *r, struct fy_node *n)
{
    static const char *const keys[] = {"position", "color", NULL};
    if (!fy_node_is_sequence(n))
        return fail(r, n, "lights: expected a sequence");
    int count = fy_node_sequence_item_count(n);
    /* Every effect of the renderer lights with the first light only (the
     * seed's GL_LIGHT0); a second one would be drawn by GL and not by it. */
    if (count > 1)
        return fail(r, n, "lights: the oracle draws one light, this scene has %d", count);
    r->s->light_count = count;
    if (count == 0)
        return 0;
    struct fy_node *l = fy_node_sequence_get_by_index(n, 0);
    if (require_map(r, l, "lights[0]") != 0 || check_keys(r, l, "lights[0]", keys) != 0 ||
        vec(r, get(l, "position"), "lights[0].position", 3, r->s->light_position) != 0 ||
        optional_vec(r, l, "color", "lights[0].color", 3, r->s->light_color) != 0)
        return -1;
    return 0;
}

static int read_textures(const struct reader *r, struct fy_node *n)
{
    static const char *const keys[] = {"file", "filter", NULL};
    struct orc_scene *s = r->s;
    if (require_map(r, n, "textures") != 0)
        return -1;
    s->texture_count = fy_node_mapping_item_count(n);
    s->textures = calloc((size_t)s->texture_count + 1, sizeof *s->textures);
    if (!s->textures)
        return fail(r, n, "textures: out of memory");
    void *it = NULL;
    struct fy_node_pair *p;
    for (int i = 0; (p = fy_node_mapping_iterate(n, &it)) != NULL; i++) {
        struct orc_texture *t = &s->textures[i];
        struct fy_node *v = fy_node_pair_value(p);
        if (string(r, fy_node_pair_key(p), "textures", t->name, sizeof t->name) != 0)
            return -1;
        if (v && fy_node_is_mapping(v)) {
            if (check_keys(r, v, "textures entry", keys) != 0 ||
                file_path(r, get(v, "file"), "textures entry file", t->path) != 0)
                return -1;
            struct fy_node *f = get(v, "filter");
            if (f && filter_of(r, f, "textures entry filter", &t->filter) != 0)
                return -1;
            t->has_filter = f != NULL;
        } else if (file_path(r, v, "textures entry", t->path) != 0) {
            return -1;
        }
    }
    return 0;
}

static int read_environments(const struct reader *r, struct fy_node *n)
{
    static const char *const keys[] = {"spheremap", "cubemap", NULL};
    struct orc_scene *s = r->s;
    if (require_map(r, n, "environments") != 0)
        return -1;
    s->environment_count = fy_node_mapping_item_count(n);
    s->environments = calloc((size_t)s->environment_count + 1, sizeof *s->environments);
    if (!s->environments)
        return fail(r, n, "environments: out of memory");
    void *it = NULL;
    struct fy_node_pair *p;
    for (int i = 0; (p = fy_node_mapping_iterate(n, &it)) != NULL; i++) {
        struct orc_environment *e = &s->environments[i];
        struct fy_node *v = fy_node_pair_value(p), *f;
        if (string(r, fy_node_pair_key(p), "environments", e->name, sizeof e->name) != 0 ||
            require_map(r, v, "environments entry") != 0 ||
            check_keys(r, v, "environments entry", keys) != 0)
            return -1;
        if ((f = get(v, "spheremap")) != NULL) {
            if (file_path(r, f, "environments entry spheremap", e->spheremap) != 0)
                return -1;
            e->has_spheremap = true;
        }
        if ((f = get(v, "cubemap")) != NULL) {
            if (!fy_node_is_sequence(f) || fy_node_sequence_item_count(f) != 6)
                return fail(r, f, "cubemap: expected six files (+x, -x, +y, -y, +z, -z)");
            for (int j = 0; j < 6; j++)
                if (file_path(r, fy_node_sequence_get_by_index(f, j), "cubemap face",
                              e->cubemap[j]) != 0)
                    return -1;
            e->has_cubemap = true;
        }
    }
    return 0;
}

/* fresnel / cubemap with r0_override 1: c = c_e R + c_d (1 - R) with R = 1
 * at every angle (Schlick with R0 = 1), a perfect mirror. Any other R0
 * mixes in the diffuse colour, which fixed-function GL cannot draw. */
static int read_effect(const struct reader *r, struct fy_node *n, struct fy_node *environments,
                       struct orc_material *m)
{
    static const char *const keys[] = {"name", "environment", "r0_override", NULL};
    char name[ORC_MAX_NAME];
    if (fy_node_is_scalar(n)) {
        if (string(r, n, "effect", name, sizeof name) != 0)
            return -1;
        if (strcmp(name, "phong") == 0)
            return 0;
        return fail(r, n, "effect: '%s' is outside the oracle's subset", name);
    }
    if (require_map(r, n, "effect") != 0 || check_keys(r, n, "effect", keys) != 0 ||
        string(r, get(n, "name"), "effect.name", name, sizeof name) != 0)
        return -1;
    bool sphere = strcmp(name, "fresnel") == 0, cube = strcmp(name, "cubemap") == 0;
    if (!sphere && !cube) {
        if (strcmp(name, "phong") == 0 && !get(n, "environment") && !get(n, "r0_override"))
            return 0;
        return fail(r, n, "effect: '%s' with these parameters is outside the oracle's subset",
                    name);
    }
    double r0;
    struct fy_node *v = get(n, "r0_override");
    if (!v)
        return fail(r, n, "effect: the oracle draws %s only as a mirror (r0_override 1)", name);
    if (number(r, v, "effect.r0_override", &r0) != 0)
        return -1;
    if (r0 != 1)
        return fail(r, v, "effect.r0_override: the oracle draws only 1 (a mirror)");
    if (named_reference(r, get(n, "environment"), "effect.environment", environments,
                        &m->environment) != 0)
        return -1;
    const struct orc_environment *e = &r->s->environments[m->environment];
    if (sphere && !e->has_spheremap)
        return fail(r, get(n, "environment"), "effect.environment: no sphere map");
    if (cube && !e->has_cubemap)
        return fail(r, get(n, "environment"), "effect.environment: no cube map");
    m->kind = sphere ? ORC_SPHEREMAP_MIRROR : ORC_CUBEMAP_MIRROR;
    return 0;
}

static int read_materials(const struct reader *r, struct fy_node *n, struct fy_node *textures,
                          struct fy_node *environments)
{
    static const char *const keys[] = {"ambient", "diffuse", "specular", "shininess",
                                       "texture", "effect", NULL};
    struct orc_scene *s = r->s;
    if (require_map(r, n, "materials") != 0)
        return -1;
    s->material_count = fy_node_mapping_item_count(n);
    s->materials = calloc((size_t)s->material_count + 1, sizeof *s->materials);
    if (!s->materials)
        return fail(r, n, "materials: out of memory");
    void *it = NULL;
    struct fy_node_pair *p;
    for (int i = 0; (p = fy_node_mapping_iterate(n, &it)) != NULL; i++) {
        struct orc_material *m = &s->materials[i];
        struct fy_node *v = fy_node_pair_value(p), *f;
        /* OpenGL's initial material: ambient 0.2, diffuse 0.8, specular 0,
         * shininess 0 (GL 2.1 §2.14.2, initial values). */
        *m = (struct orc_material){.kind = ORC_LIT,
                                   .ambient = {0.2, 0.2, 0.2},
                                   .diffuse = {0.8, 0.8, 0.8},
                                   .texture = -1,
                                   .environment = -1};
        if (string(r, fy_node_pair_key(p), "materials", m->name, sizeof m->name) != 0 ||
            require_map(r, v, "materials entry") != 0 ||
            check_keys(r, v, "materials entry", keys) != 0 ||
            optional_vec(r, v, "ambient", "material ambient", 3, m->ambient) != 0 ||
            optional_vec(r, v, "diffuse", "material diffuse", 3, m->diffuse) != 0 ||
            optional_vec(r, v, "specular", "material specular", 3, m->specular) != 0)
            return -1;
        if ((f = get(v, "shininess")) != NULL) {
            if (number(r, f, "material shininess", &m->shininess) != 0)
                return -1;
            if (!(m->shininess >= 0 && m->shininess <= 128))
                return fail(r, f, "material shininess: GL allows [0, 128]");
        }
        if ((f = get(v, "texture")) &&
            named_reference(r, f, "material texture", textures, &m->texture) != 0)
            return -1;
        if ((f = get(v, "effect")) && read_effect(r, f, environments, m) != 0)
            return -1;
    }
    return 0;
}

static int read_sphere(const struct reader *r, struct fy_node *n, struct orc_object *o)
{
    o->kind = ORC_SPHERE;
    o->scale[0] = o->scale[1] = o->scale[2] = 1;
    if (optional_vec(r, n, "center", "sphere center", 3, o->center) != 0 ||
        optional_vec(r, n, "scale", "sphere scale", 3, o->scale) != 0 ||
        number(r, get(n, "radius"), "sphere radius", &o->radius) != 0)
        return -1;
    if (!(o->radius > 0))
        return fail(r, get(n, "radius"), "sphere radius: must be > 0");
    if (o->scale[0] == 0 || o->scale[1] == 0 || o->scale[2] == 0)
        return fail(r, get(n, "scale"), "sphere scale: no component may be 0");
    return 0;
}

static int normalize(double v[3])
{
    double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(len > 0))
        return -1;
    for (int i = 0; i < 3; i++)
        v[i] /= len;
    return 0;
}

/* The format's triangle: its normals default to the counter-clockwise
 * face normal (v1 - v0) x (v2 - v0), its uvs to (0,0), (1,0), (0,1). */
static int read_triangle(const struct reader *r, struct fy_node *n, struct orc_object *o)
{
    o->kind = ORC_TRIANGLES;
    o->triangle_count = 1;
    struct fy_node *v = get(n, "vertices");
    if (!v || !fy_node_is_sequence(v) || fy_node_sequence_item_count(v) != 3)
        return fail(r, v ? v : n, "triangle vertices: expected three points");
    for (int i = 0; i < 3; i++)
        if (vec(r, fy_node_sequence_get_by_index(v, i), "triangle vertex", 3,
                o->positions[i]) != 0)
            return -1;
    if ((v = get(n, "normals")) != NULL) {
        if (!fy_node_is_sequence(v) || fy_node_sequence_item_count(v) != 3)
            return fail(r, v, "triangle normals: expected three vectors");
        for (int i = 0; i < 3; i++)
            if (vec(r, fy_node_sequence_get_by_index(v, i), "triangle normal", 3,
                    o->normals[i]) != 0 ||
                normalize(o->normals[i]) != 0)
                return fail(r, v, "triangle normals: a normal must not be zero");
    } else {
        double e1[3], e2[3], f[3];
        for (int i = 0; i < 3; i++) {
            e1[i] = o->positions[1][i] - o->positions[0][i];
            e2[i] = o->positions[2][i] - o->positions[0][i];
        }
        cross(e1, e2, f);
        if (normalize(f) != 0)
            return fail(r, n, "triangle: degenerate (the oracle needs a face normal)");
        for (int i = 0; i < 3; i++)
            memcpy(o->normals[i], f, sizeof f);
    }
    if ((v = get(n, "uvs")) != NULL) {
        if (!fy_node_is_sequence(v) || fy_node_sequence_item_count(v) != 3)
            return fail(r, v, "triangle uvs: expected three pairs");
        for (int i = 0; i < 3; i++)
            if (vec(r, fy_node_sequence_get_by_index(v, i), "triangle uv", 2, o->uvs[i]) != 0)
                return -1;
    } else {
        static const double uv[3][2] = {{0, 0}, {1, 0}, {0, 1}};
        memcpy(o->uvs, uv, sizeof uv);
    }
    return 0;
}

/* The format's quad (docs/spec.md §1's squares): corner c, edge_u = b,
 * edge_v = a, triangles (c+a+b, c, c+b) and (c, c+a+b, c+a), uv(c) = (0,0),
 * uv(c+b) = (su,0), uv(c+a) = (0,sv); its normal defaults to b x a. */
static int read_quad(const struct reader *r, struct fy_node *n, struct orc_object *o)
{
    double c[3], a[3], b[3], scale[2] = {1, 1}, normal[3];
    o->kind = ORC_TRIANGLES;
    o->triangle_count = 2;
    struct fy_node *v;
    if (vec(r, get(n, "corner"), "quad corner", 3, c) != 0 ||
        vec(r, get(n, "edge_u"), "quad edge_u", 3, b) != 0 ||
        vec(r, get(n, "edge_v"), "quad edge_v", 3, a) != 0)
        return -1;
    if ((v = get(n, "uv_scale")) != NULL) {
        if (fy_node_is_sequence(v)) {
            if (vec(r, v, "quad uv_scale", 2, scale) != 0)
                return -1;
        } else if (number(r, v, "quad uv_scale", &scale[0]) != 0) {
            return -1;
        } else {
            scale[1] = scale[0];
        }
    }
    if ((v = get(n, "normal")) != NULL) {
        if (vec(r, v, "quad normal", 3, normal) != 0)
            return -1;
        if (normalize(normal) != 0)
            return fail(r, v, "quad normal: must not be zero");
    } else {
        cross(b, a, normal);
        if (normalize(normal) != 0)
            return fail(r, n, "quad: edge_u and edge_v must be non-zero and not parallel");
    }
    double corners[4][3]; /* c, c+b, c+a, c+a+b */
    for (int i = 0; i < 3; i++) {
        corners[0][i] = c[i];
        corners[1][i] = c[i] + b[i];
        corners[2][i] = c[i] + a[i];
        corners[3][i] = c[i] + a[i] + b[i];
    }
    const double corner_uv[4][2] = {{0, 0}, {scale[0], 0}, {0, scale[1]}, {scale[0], scale[1]}};
    static const int order[6] = {3, 0, 1, 0, 3, 2};
    for (int k = 0; k < 6; k++) {
        memcpy(o->positions[k], corners[order[k]], sizeof o->positions[k]);
        memcpy(o->normals[k], normal, sizeof o->normals[k]);
        memcpy(o->uvs[k], corner_uv[order[k]], sizeof o->uvs[k]);
    }
    return 0;
}

static int read_objects(const struct reader *r, struct fy_node *n, struct fy_node *materials)
{
    static const char *const sphere_keys[] = {"type", "name", "material", "center",
                                              "radius", "scale", NULL};
    static const char *const triangle_keys[] = {"type", "name", "material", "vertices",
                                                "normals", "uvs", NULL};
    static const char *const quad_keys[] = {"type", "name", "material", "corner", "edge_u",
                                            "edge_v", "uv_scale", "normal", NULL};
    struct orc_scene *s = r->s;
    if (!fy_node_is_sequence(n))
        return fail(r, n, "objects: expected a sequence");
    s->object_count = fy_node_sequence_item_count(n);
    s->objects = calloc((size_t)s->object_count + 1, sizeof *s->objects);
    if (!s->objects)
        return fail(r, n, "objects: out of memory");
    for (int i = 0; i < s->object_count; i++) {
        struct fy_node *o = fy_node_sequence_get_by_index(n, i);
        char type[16];
        if (require_map(r, o, "object") != 0 ||
            string(r, get(o, "type"), "object type", type, sizeof type) != 0)
            return -1;
        int rc;
        if (strcmp(type, "sphere") == 0)
            rc = check_keys(r, o, "sphere", sphere_keys) || read_sphere(r, o, &s->objects[i]);
        else if (strcmp(type, "triangle") == 0)
            rc = check_keys(r, o, "triangle", triangle_keys) ||
                 read_triangle(r, o, &s->objects[i]);
        else if (strcmp(type, "quad") == 0)
            rc = check_keys(r, o, "quad", quad_keys) || read_quad(r, o, &s->objects[i]);
        else
            return fail(r, get(o, "type"), "object type '%s': outside the oracle's subset",
                        type);
        if (rc != 0 || named_reference(r, get(o, "material"), "object material", materials,
                                       &s->objects[i].material) != 0)
            return -1;
    }
    return 0;
}

static int read_quality(const struct reader *r, struct fy_node *n)
{
    static const char *const keys[] = {"sphere_slices", "sphere_stacks", "filter", "msaa",
                                       "lighting", NULL};
    struct orc_scene *s = r->s;
    struct fy_node *v;
    if (require_map(r, n, "quality") != 0 || check_keys(r, n, "quality", keys) != 0)
        return -1;
    if ((v = get(n, "sphere_slices")) &&
        integer(r, v, "quality.sphere_slices", 3, 4096, &s->slices) != 0)
        return -1;
    if ((v = get(n, "sphere_stacks")) &&
        integer(r, v, "quality.sphere_stacks", 2, 4096, &s->stacks) != 0)
        return -1;
    if ((v = get(n, "filter")) && filter_of(r, v, "quality.filter", &s->filter) != 0)
        return -1;
    int msaa = 0;
    if ((v = get(n, "msaa")) && integer(r, v, "quality.msaa", 0, 0, &msaa) != 0)
        return -1;
    char lighting[32];
    /* Fixed-function lighting is evaluated per vertex (GL 2.1 §2.14.1). */
    if ((v = get(n, "lighting")) &&
        (string(r, v, "quality.lighting", lighting, sizeof lighting) != 0 ||
         strcmp(lighting, "per_vertex") != 0))
        return fail(r, v, "quality.lighting: fixed-function GL lights per_vertex only");
    return 0;
}

static void set_folder(struct reader *r)
{
    const char *slash = strrchr(r->path, '/');
    size_t len = slash ? (size_t)(slash - r->path) + 1 : 0;
    if (len >= sizeof r->dir)
        len = 0;
    memcpy(r->dir, r->path, len);
    r->dir[len] = '\0';
}

static int read_root(struct reader *r, struct fy_node *root)
{
    static const char *const keys[] = {"camera", "image", "ambient", "lights", "textures",
                                       "environments", "materials", "objects", "quality",
                                       NULL};
    struct fy_node *v, *textures, *environments, *materials;
    if (require_map(r, root, "the document") != 0 || check_keys(r, root, "scene", keys) != 0)
        return -1;
    if (!(v = get(root, "camera")))
        return fail(r, root, "camera: required");
    if (read_camera(r, v) != 0)
        return -1;
    if ((v = get(root, "image")) && read_image(r, v) != 0)
        return -1;
    if (optional_vec(r, root, "ambient", "ambient", 3, r->s->ambient) != 0)
        return -1;
    if ((v = get(root, "lights")) && read_lights(r, v) != 0)
        return -1;
    if ((textures = get(root, "textures")) && read_textures(r, textures) != 0)
        return -1;
    if ((environments = get(root, "environments")) && read_environments(r, environments) != 0)
        return -1;
    if (!(materials = get(root, "materials")))
        return fail(r, root, "materials: required");
    if (read_materials(r, materials, textures, environments) != 0)
        return -1;
    if (!(v = get(root, "objects")))
        return fail(r, root, "objects: required");
    if (read_objects(r, v, materials) != 0)
        return -1;
    if ((v = get(root, "quality")) && read_quality(r, v) != 0)
        return -1;
    return 0;
}

/* The document, or NULL after one line: libfyaml's own report of a syntax
 * error spans three (message, source line, caret); only the first is
 * printed. */
static struct fy_document *parse_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "%s: cannot open: %s\n", path, strerror(errno));
        return NULL;
    }
    fclose(f);
    struct first_line report = {.len = 0};
    struct fy_diag_cfg dcfg;
    fy_diag_cfg_default(&dcfg);
    dcfg.fp = NULL;
    dcfg.output_fn = keep_first_line;
    dcfg.user = &report;
    dcfg.colorize = false;
    struct fy_diag *diag = fy_diag_create(&dcfg);
    struct fy_parse_cfg cfg = {.flags = FYPCF_DEFAULT_PARSE, .diag = diag};
    struct fy_document *doc = diag ? fy_document_build_from_file(&cfg, path) : NULL;
    if (!doc) {
        if (report.len > 0)
            fprintf(stderr, "%s\n", report.text);
        else
            fprintf(stderr, "%s:1:1: cannot read it as JSON or YAML\n", path);
    }
    if (diag)
        fy_diag_unref(diag);
    return doc;
}

int orc_scene_load(const char *path, struct orc_scene *out)
{
    /* The scene format's documented defaults. */
    struct orc_scene s = {
        .up = {0, 1, 0},
        .fov_degrees = 60,
        .near_plane = 0.1,
        .far_plane = 100,
        .width = 800,
        .height = 600,
        .ambient = {0.2, 0.2, 0.2},
        .light_color = {1, 1, 1},
        .slices = 48,
        .stacks = 24,
        .filter = ORC_TRILINEAR,
    };
    struct reader r = {.path = path, .s = &s};
    set_folder(&r);
    struct fy_document *doc = parse_file(path);
    if (!doc)
        return -1;
    int rc = read_root(&r, fy_document_root(doc));
    fy_document_destroy(doc);
    if (rc != 0) {
        orc_scene_free(&s);
        return -1;
    }
    *out = s;
    return 0;
}

void orc_scene_free(struct orc_scene *s)
{
    free(s->textures);
    free(s->environments);
    free(s->materials);
    free(s->objects);
    s->textures = NULL;
    s->environments = NULL;
    s->materials = NULL;
    s->objects = NULL;
}
