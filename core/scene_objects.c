/* scene_objects.c -- the "objects" section of a scene: spheres, triangles,
 * quads (expanded to two triangles), water height fields and meshes from
 * model files (only named and placed here: model.c reads them). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scene_check.h"
#include "vec3.h"

static double length3(const double a[3])
{
    return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

/* Normalises n (vec3.h's one normaliser); returns -1 (n unchanged) when it
 * is zero, or tiny next to `scale` (the product of the lengths it was a
 * cross product of). */
static int normalize_unless_degenerate(double n[3], double scale)
{
    double len = length3(n);
    if (!(len > 0) || len <= 1e-12 * scale)
        return -1;
    return scn_normalize3_in_place(n);
}

/* A value that is an array of `count` arrays of `dim` numbers. */
static int check_vecs(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                      int count, int dim, double *out)
{
    if (n->type != SCN_DOC_SEQ || n->count != count) {
        if (n->type == SCN_DOC_SEQ)
            return scn_chk_fail(c, n, false, path,
                                "expected an array of %d arrays of %d numbers, got %d value%s",
                                count, dim, n->count, n->count == 1 ? "" : "s");
        return scn_chk_fail(c, n, false, path,
                            "expected an array of %d arrays of %d numbers, got %s", count, dim,
                            scn_doc_kind_name(scn_doc_kind(n)));
    }
    int i = 0;
    for (const struct scn_doc_node *e = n->first; e; e = e->next, i++) {
        char sub[SCN_CHECK_PATH_SIZE];
        scn_chk_path_index(sub, path, i);
        if (scn_chk_vec(c, e, sub, dim, out + (size_t)i * (size_t)dim) != 0)
            return -1;
    }
    return 0;
}

/* A scale: three numbers, none zero (a zero would flatten the object and
 * make its normal matrix singular). */
static int check_scale(const struct scn_check *c, const struct scn_doc_node *n,
                       const char *path, double out[3])
{
    if (scn_chk_vec(c, n, path, 3, out) != 0)
        return -1;
    if (out[0] == 0 || out[1] == 0 || out[2] == 0)
        return scn_chk_fail(c, n, false, path, "components must not be zero");
    return 0;
}

static int optional_vec(const struct scn_check *c, const struct scn_doc_node *obj,
                        const char *path, const char *key, int dim, double *out)
{
    const struct scn_doc_node *v = scn_doc_get(obj, key);
    char sub[SCN_CHECK_PATH_SIZE];
    scn_chk_path_key(sub, path, key);
    return v ? scn_chk_vec(c, v, sub, dim, out) : 0;
}

static int required_vec(const struct scn_check *c, const struct scn_doc_node *obj,
                        const char *path, const char *key, int dim, double *out)
{
    const struct scn_doc_node *v = scn_chk_required(c, obj, path, key);
    char sub[SCN_CHECK_PATH_SIZE];
    scn_chk_path_key(sub, path, key);
    return v ? scn_chk_vec(c, v, sub, dim, out) : -1;
}

static int alloc_triangles(const struct scn_check *c, const struct scn_doc_node *n,
                           const char *path, int count, struct scn_object *o)
{
    size_t v = 3 * (size_t)count;
    o->positions = calloc(v, sizeof *o->positions);
    o->normals = calloc(v, sizeof *o->normals);
    o->uvs = calloc(v, sizeof *o->uvs);
    if (!o->positions || !o->normals || !o->uvs)
        return scn_chk_fail(c, n, false, path, "out of memory");
    o->triangle_count = count;
    return 0;
}

static int check_sphere(const struct scn_check *c, const struct scn_doc_node *n,
                        const char *path, struct scn_object *o)
{
    char sub[SCN_CHECK_PATH_SIZE];
    if (optional_vec(c, n, path, "center", 3, o->center) != 0)
        return -1;
    const struct scn_doc_node *v = scn_chk_required(c, n, path, "radius");
    scn_chk_path_key(sub, path, "radius");
    if (!v || scn_chk_number(c, v, sub, &o->radius) != 0)
        return -1;
    if (!(o->radius > 0))
        return scn_chk_fail(c, v, false, sub, "must be > 0, got %s", v->text);
    if (o->radius < SCN_MIN_SPHERE_RADIUS)
        return scn_chk_fail(c, v, false, sub, "must be at least %g, got %s",
                            SCN_MIN_SPHERE_RADIUS, v->text);
    scn_chk_path_key(sub, path, "scale");
    if ((v = scn_doc_get(n, "scale")) && check_scale(c, v, sub, o->scale) != 0)
        return -1;
    return 0;
}

static int check_triangle(const struct scn_check *c, const struct scn_doc_node *n,
                          const char *path, struct scn_object *o)
{
    char sub[SCN_CHECK_PATH_SIZE];
    if (alloc_triangles(c, n, path, 1, o) != 0)
        return -1;
    const struct scn_doc_node *v = scn_chk_required(c, n, path, "vertices");
    scn_chk_path_key(sub, path, "vertices");
    if (!v || check_vecs(c, v, sub, 3, 3, &o->positions[0][0]) != 0)
        return -1;

    if ((v = scn_doc_get(n, "normals"))) {
        scn_chk_path_key(sub, path, "normals");
        if (check_vecs(c, v, sub, 3, 3, &o->normals[0][0]) != 0)
            return -1;
        int i = 0;
        for (const struct scn_doc_node *e = v->first; e; e = e->next, i++)
            if (normalize_unless_degenerate(o->normals[i], 0) != 0) {
                char item[SCN_CHECK_PATH_SIZE];
                scn_chk_path_index(item, sub, i);
                return scn_chk_fail(c, e, false, item, "a normal must not be zero");
            }
    } else {
        double e1[3], e2[3], f[3];
        scn_sub3(o->positions[1], o->positions[0], e1);
        scn_sub3(o->positions[2], o->positions[0], e2);
        scn_cross3(e1, e2, f);
        /* A degenerate (colinear) triangle covers no pixel; any unit normal
         * keeps the data finite. */
        if (normalize_unless_degenerate(f, length3(e1) * length3(e2)) != 0) {
            f[0] = 0;
            f[1] = 1;
            f[2] = 0;
        }
        for (int i = 0; i < 3; i++)
            memcpy(o->normals[i], f, sizeof f);
    }

    if ((v = scn_doc_get(n, "uvs"))) {
        scn_chk_path_key(sub, path, "uvs");
        if (check_vecs(c, v, sub, 3, 2, &o->uvs[0][0]) != 0)
            return -1;
    } else {
        static const double uv[3][2] = {{0, 0}, {1, 0}, {0, 1}};
        memcpy(o->uvs, uv, sizeof uv);
    }
    return 0;
}

/* corner c, edge_u = b (u runs along it), edge_v = a (v runs along it):
 * the triangles (c+a+b, c, c+b) and (c, c+a+b, c+a), uv(c) = (0,0),
 * uv(c+b) = (su,0), uv(c+a) = (0,sv), uv(c+a+b) = (su,sv); one flat normal,
 * by default normalize(b x a), which is that winding's front face. */
static int check_quad(const struct scn_check *c, const struct scn_doc_node *n,
                      const char *path, struct scn_object *o)
{
    char sub[SCN_CHECK_PATH_SIZE];
    double corner[3], a[3], b[3], scale[2] = {1, 1}, normal[3];
    if (required_vec(c, n, path, "corner", 3, corner) != 0 ||
        required_vec(c, n, path, "edge_u", 3, b) != 0 ||
        required_vec(c, n, path, "edge_v", 3, a) != 0)
        return -1;
    const struct scn_doc_node *v;
    if ((v = scn_doc_get(n, "uv_scale"))) {
        scn_chk_path_key(sub, path, "uv_scale");
        if (v->type == SCN_DOC_SEQ) {
            if (scn_chk_vec(c, v, sub, 2, scale) != 0)
                return -1;
        } else if (scn_doc_kind(v) == SCN_KIND_NUMBER) {
            if (scn_chk_number(c, v, sub, &scale[0]) != 0)
                return -1;
            scale[1] = scale[0];
        } else {
            return scn_chk_fail(c, v, false, sub, "expected a number or [u, v], got %s",
                                scn_doc_kind_name(scn_doc_kind(v)));
        }
    }
    if ((v = scn_doc_get(n, "normal"))) {
        scn_chk_path_key(sub, path, "normal");
        if (scn_chk_vec(c, v, sub, 3, normal) != 0)
            return -1;
        if (normalize_unless_degenerate(normal, 0) != 0)
            return scn_chk_fail(c, v, false, sub, "a normal must not be zero");
    } else {
        scn_cross3(b, a, normal);
        if (normalize_unless_degenerate(normal, length3(a) * length3(b)) != 0) {
            v = scn_doc_get(n, "edge_v");
            scn_chk_path_key(sub, path, "edge_v");
            return scn_chk_fail(c, v, false, sub,
                                "edge_u and edge_v must be non-zero and not parallel");
        }
    }

    double cab[3], cb[3], ca[3];
    for (int i = 0; i < 3; i++) {
        cab[i] = corner[i] + a[i] + b[i];
        cb[i] = corner[i] + b[i];
        ca[i] = corner[i] + a[i];
    }
    const double *pos[6] = {cab, corner, cb, corner, cab, ca};
    const double uv_c[2] = {0, 0}, uv_b[2] = {scale[0], 0}, uv_a[2] = {0, scale[1]},
                 uv_ab[2] = {scale[0], scale[1]};
    const double *uv[6] = {uv_ab, uv_c, uv_b, uv_c, uv_ab, uv_a};
    if (alloc_triangles(c, n, path, 2, o) != 0)
        return -1;
    for (int i = 0; i < 6; i++) {
        memcpy(o->positions[i], pos[i], sizeof o->positions[i]);
        memcpy(o->normals[i], normal, sizeof o->normals[i]);
        memcpy(o->uvs[i], uv[i], sizeof o->uvs[i]);
    }
    return 0;
}

static int check_wave(const struct scn_check *c, const struct scn_doc_node *n,
                      const char *path, struct scn_wave *w)
{
    static const char *const keys[] = {"origin", "falloff", "amplitude", "time_rate",
                                       "frequency", NULL};
    char sub[SCN_CHECK_PATH_SIZE];
    if (scn_chk_keys(c, n, path, keys) != 0 ||
        optional_vec(c, n, path, "origin", 2, w->origin) != 0)
        return -1;
    const struct scn_doc_node *v;
    scn_chk_path_key(sub, path, "falloff");
    if ((v = scn_doc_get(n, "falloff"))) {
        if (scn_chk_number(c, v, sub, &w->falloff) != 0)
            return -1;
        if (!(w->falloff >= 0))
            return scn_chk_fail(c, v, false, sub, "must be >= 0, got %s", v->text);
    }
    scn_chk_path_key(sub, path, "amplitude");
    if (!(v = scn_chk_required(c, n, path, "amplitude")) ||
        scn_chk_number(c, v, sub, &w->amplitude) != 0)
        return -1;
    scn_chk_path_key(sub, path, "time_rate");
    if ((v = scn_doc_get(n, "time_rate")) && scn_chk_number(c, v, sub, &w->time_rate) != 0)
        return -1;
    scn_chk_path_key(sub, path, "frequency");
    if (!(v = scn_chk_required(c, n, path, "frequency")) ||
        scn_chk_number(c, v, sub, &w->frequency) != 0)
        return -1;
    if (!(w->frequency >= 0))
        return scn_chk_fail(c, v, false, sub, "must be >= 0, got %s", v->text);
    return 0;
}

static int check_water(const struct scn_check *c, const struct scn_doc_node *n,
                       const char *path, struct scn_object *o)
{
    char sub[SCN_CHECK_PATH_SIZE];
    const struct scn_doc_node *v;
    o->resolution[0] = o->resolution[1] = 64;
    if (optional_vec(c, n, path, "position", 3, o->position) != 0)
        return -1;
    scn_chk_path_key(sub, path, "scale");
    if ((v = scn_doc_get(n, "scale")) && check_scale(c, v, sub, o->scale) != 0)
        return -1;
    scn_chk_path_key(sub, path, "resolution");
    if ((v = scn_doc_get(n, "resolution"))) {
        if (v->type != SCN_DOC_SEQ)
            return scn_chk_fail(c, v, false, sub, "expected [nx, nz], got %s",
                                scn_doc_kind_name(scn_doc_kind(v)));
        if (v->count != 2)
            return scn_chk_fail(c, v, false, sub, "expected [nx, nz], got %d value%s",
                                v->count, v->count == 1 ? "" : "s");
        int i = 0;
        for (const struct scn_doc_node *e = v->first; e; e = e->next, i++) {
            char item[SCN_CHECK_PATH_SIZE];
            scn_chk_path_index(item, sub, i);
            if (scn_chk_int(c, e, item, 1, SCN_MAX_WATER_RESOLUTION, &o->resolution[i]) != 0)
                return -1;
        }
    }
    scn_chk_path_key(sub, path, "waves");
    if ((v = scn_doc_get(n, "waves"))) {
        if (v->type != SCN_DOC_SEQ)
            return scn_chk_fail(c, v, false, sub, "expected an array of waves, got %s",
                                scn_doc_kind_name(scn_doc_kind(v)));
        if (v->count > SCN_MAX_WAVES)
            return scn_chk_fail(c, v, false, sub, "more than %d waves (%d)", SCN_MAX_WAVES,
                                v->count);
        if (v->count > 0 && !(o->waves = calloc((size_t)v->count, sizeof *o->waves)))
            return scn_chk_fail(c, v, false, sub, "out of memory");
        int i = 0;
        for (const struct scn_doc_node *e = v->first; e; e = e->next, i++) {
            char item[SCN_CHECK_PATH_SIZE];
            scn_chk_path_index(item, sub, i);
            if (check_wave(c, e, item, &o->waves[i]) != 0)
                return -1;
            o->wave_count = i + 1;
        }
    }
    return 0;
}

/* A mesh: "file" (required), "node", "position", "rotation", "scale". The
 * file is not opened here (assets.c reads it, `check` included). */
static int check_mesh(const struct scn_check *c, const struct scn_doc_node *n,
                      const char *path, struct scn_object *o)
{
    char sub[SCN_CHECK_PATH_SIZE];
    const struct scn_doc_node *v = scn_chk_required(c, n, path, "file");
    if (!v || scn_chk_model_ref(c, n, v, path, &o->model_path, &o->model_select) != 0)
        return -1;
    if (optional_vec(c, n, path, "position", 3, o->position) != 0 ||
        optional_vec(c, n, path, "rotation", 3, o->rotation) != 0)
        return -1;
    scn_chk_path_key(sub, path, "scale");
    if ((v = scn_doc_get(n, "scale")) && check_scale(c, v, sub, o->scale) != 0)
        return -1;
    return 0;
}

enum { SPHERE = 0, TRIANGLE, QUAD, WATER, MESH };

static int check_object(const struct scn_check *c, const struct scn_doc_node *n,
                        const char *path, const struct scn_chk_names *materials,
                        struct scn_object *o)
{
    static const char *const types[] = {"sphere", "triangle", "quad", "water", "mesh", NULL};
    static const char *const keys[5][10] = {
        [SPHERE] = {"type", "name", "material", "center", "radius", "scale", NULL},
        [TRIANGLE] = {"type", "name", "material", "vertices", "normals", "uvs", NULL},
        [QUAD] = {"type", "name", "material", "corner", "edge_u", "edge_v", "uv_scale",
                  "normal", NULL},
        [WATER] = {"type", "name", "material", "position", "scale", "resolution", "waves",
                   NULL},
        [MESH] = {"type", "name", "material", "file", "node", "position", "rotation", "scale",
                  NULL},
    };
    char sub[SCN_CHECK_PATH_SIZE];
    o->pos = scn_chk_pos(n);
    o->scale[0] = o->scale[1] = o->scale[2] = 1;
    o->material = -1;
    if (n->type != SCN_DOC_MAP)
        return scn_chk_fail(c, n, false, path, "expected a mapping, got %s",
                            scn_doc_kind_name(scn_doc_kind(n)));
    const struct scn_doc_node *v = scn_chk_required(c, n, path, "type");
    int type;
    scn_chk_path_key(sub, path, "type");
    if (!v || scn_chk_enum(c, v, sub, types, &type) != 0)
        return -1;
    if (scn_chk_keys(c, n, path, keys[type]) != 0)
        return -1;

    const char *s;
    scn_chk_path_key(sub, path, "name");
    if ((v = scn_doc_get(n, "name")) && scn_chk_string(c, v, sub, SCN_CHECK_MAX_NAME, &s) != 0)
        return -1;
    scn_chk_path_key(sub, path, "material");
    if (!(v = scn_chk_required(c, n, path, "material")) ||
        scn_chk_string(c, v, sub, SCN_CHECK_MAX_NAME, &s) != 0)
        return -1;
    if ((o->material = scn_chk_names_find(materials, s)) < 0)
        return scn_chk_fail(c, v, false, sub, "no material named '%s'", s);

    switch (type) {
    case SPHERE:
        o->type = SCN_OBJECT_SPHERE;
        return check_sphere(c, n, path, o);
    case TRIANGLE:
        o->type = SCN_OBJECT_TRIANGLES;
        return check_triangle(c, n, path, o);
    case QUAD:
        o->type = SCN_OBJECT_TRIANGLES;
        return check_quad(c, n, path, o);
    case WATER:
        o->type = SCN_OBJECT_WATER;
        return check_water(c, n, path, o);
    default:
        o->type = SCN_OBJECT_MESH;
        return check_mesh(c, n, path, o);
    }
}

int scn_scene_check_objects(const struct scn_check *c, const struct scn_doc_node *objects,
                            const struct scn_chk_names *materials, struct scene *scene)
{
    if (objects->type != SCN_DOC_SEQ)
        return scn_chk_fail(c, objects, false, "objects", "expected an array of objects, got %s",
                            scn_doc_kind_name(scn_doc_kind(objects)));
    if (objects->count > SCN_MAX_OBJECTS)
        return scn_chk_fail(c, objects, false, "objects", "more than %d objects (%d)",
                            SCN_MAX_OBJECTS, objects->count);
    if (objects->count == 0)
        return 0;
    scene->objects = calloc((size_t)objects->count, sizeof *scene->objects);
    if (!scene->objects)
        return scn_chk_fail(c, objects, false, "objects", "out of memory");
    int i = 0;
    for (const struct scn_doc_node *n = objects->first; n; n = n->next, i++) {
        char path[SCN_CHECK_PATH_SIZE];
        scn_chk_path_index(path, "objects", i);
        scene->object_count = i + 1;
        if (check_object(c, n, path, materials, &scene->objects[i]) != 0)
            return -1;
    }
    return 0;
}
