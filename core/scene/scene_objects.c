/* scene_objects.c -- the "objects" section of a scene: spheres, triangles,
 * quads (expanded to two triangles), water height fields and meshes from
 * model files (only named and placed here: model.c reads them). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scene_check.h"
#include "vec3.h"

/* Normalises n (vec3.h's one normaliser); returns -1 (n unchanged) when it
 * is zero, or tiny next to `scale` (the product of the lengths it was a
 * cross product of). */
static int normalize_unless_degenerate(double n[3], double scale)
{
    double len = scn_length3(n);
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

/* A scale read (n, NULL when absent) must have no zero component: a zero
 * would flatten the object and make its normal matrix singular. */
static int check_scale(const struct scn_check *c, const struct scn_doc_node *n,
                       const char *path, const double scale[3])
{
    if (n && (scale[0] == 0 || scale[1] == 0 || scale[2] == 0))
        return scn_chk_fail(c, n, false, path, "components must not be zero");
    return 0;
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
                        const char *path, const struct scn_section *S, struct scn_object *o)
{
    char sub[SCN_CHECK_PATH_SIZE];
    if (scn_chk_key(c, n, path, S, "center", o->center) < 0 ||
        scn_chk_key(c, n, path, S, "radius", &o->radius) < 0 ||
        scn_chk_key(c, n, path, S, "scale", o->scale) < 0)
        return -1;
    scn_chk_path_key(sub, path, "scale");
    return check_scale(c, scn_doc_get(n, "scale"), sub, o->scale);
}

static int check_triangle(const struct scn_check *c, const struct scn_doc_node *n,
                          const char *path, const struct scn_section *S, struct scn_object *o)
{
    char sub[SCN_CHECK_PATH_SIZE];
    if (alloc_triangles(c, n, path, 1, o) != 0 ||
        scn_chk_key(c, n, path, S, "vertices", NULL) < 0)
        return -1;
    const struct scn_doc_node *v = scn_doc_get(n, "vertices");
    scn_chk_path_key(sub, path, "vertices");
    if (check_vecs(c, v, sub, 3, 3, &o->positions[0][0]) != 0)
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
        if (normalize_unless_degenerate(f, scn_length3(e1) * scn_length3(e2)) != 0) {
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
                      const char *path, const struct scn_section *S, struct scn_object *o)
{
    char sub[SCN_CHECK_PATH_SIZE];
    double corner[3], a[3], b[3], scale[2] = {1, 1}, normal[3];
    if (scn_chk_key(c, n, path, S, "corner", corner) < 0 ||
        scn_chk_key(c, n, path, S, "edge_u", b) < 0 ||
        scn_chk_key(c, n, path, S, "edge_v", a) < 0)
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
    int given = scn_chk_key(c, n, path, S, "normal", normal);
    if (given < 0)
        return -1;
    if (given) {
        v = scn_doc_get(n, "normal");
        scn_chk_path_key(sub, path, "normal");
        if (normalize_unless_degenerate(normal, 0) != 0)
            return scn_chk_fail(c, v, false, sub, "a normal must not be zero");
    } else {
        scn_cross3(b, a, normal);
        if (normalize_unless_degenerate(normal, scn_length3(a) * scn_length3(b)) != 0) {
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
    const struct scn_section *S = &scn_schema_wave;
    if (scn_chk_section_keys(c, n, path, S) != 0 ||
        scn_chk_key(c, n, path, S, "origin", w->origin) < 0 ||
        scn_chk_key(c, n, path, S, "falloff", &w->falloff) < 0 ||
        scn_chk_key(c, n, path, S, "amplitude", &w->amplitude) < 0 ||
        scn_chk_key(c, n, path, S, "time_rate", &w->time_rate) < 0 ||
        scn_chk_key(c, n, path, S, "frequency", &w->frequency) < 0)
        return -1;
    return 0;
}

static int check_water(const struct scn_check *c, const struct scn_doc_node *n,
                       const char *path, const struct scn_section *S, struct scn_object *o)
{
    char sub[SCN_CHECK_PATH_SIZE];
    const struct scn_doc_node *v;
    o->resolution[0] = o->resolution[1] = SCN_DEFAULT_WATER_RESOLUTION;
    scn_chk_path_key(sub, path, "scale");
    if (scn_chk_key(c, n, path, S, "position", o->position) < 0 ||
        scn_chk_key(c, n, path, S, "scale", o->scale) < 0 ||
        check_scale(c, scn_doc_get(n, "scale"), sub, o->scale) != 0)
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

/* A mesh: "file" (required) and "node" name the model, placed by
 * "position", "rotation" and "scale". The file is not opened here
 * (assets.c reads it, `check` included). */
static int check_mesh(const struct scn_check *c, const struct scn_doc_node *n,
                      const char *path, const struct scn_section *S, struct scn_object *o)
{
    char sub[SCN_CHECK_PATH_SIZE];
    const char *s;
    if (scn_chk_key(c, n, path, S, "file", &s) < 0 ||
        scn_chk_key(c, n, path, S, "node", &s) < 0 ||
        scn_chk_model_ref(c, n, scn_doc_get(n, "file"), path, &o->model_path,
                          &o->model_select) != 0)
        return -1;
    scn_chk_path_key(sub, path, "scale");
    if (scn_chk_key(c, n, path, S, "position", o->position) < 0 ||
        scn_chk_key(c, n, path, S, "rotation", o->rotation) < 0 ||
        scn_chk_key(c, n, path, S, "scale", o->scale) < 0 ||
        check_scale(c, scn_doc_get(n, "scale"), sub, o->scale) != 0 ||
        scn_chk_key(c, n, path, S, "materials_effect", &o->file_effect) < 0)
        return -1;
    const struct scn_doc_node *e = scn_doc_get(n, "materials_effect");
    if (e && scn_doc_get(n, "material")) {
        scn_chk_path_key(sub, path, "materials_effect");
        return scn_chk_fail(c, e, true, sub, "only without 'material': it says how the file's "
                            "own materials are drawn");
    }
    return 0;
}

/* The code of each object type of scene_schema.c's table, by name: a new
 * type is its key table there and its row here. */
typedef int (*check_fn)(const struct scn_check *c, const struct scn_doc_node *n,
                        const char *path, const struct scn_section *keys, struct scn_object *o);
static const struct {
    const char *type;
    enum scn_object_type kind;
    check_fn check;
} handlers[] = {
    {"sphere", SCN_OBJECT_SPHERE, check_sphere},
    {"triangle", SCN_OBJECT_TRIANGLES, check_triangle},
    {"quad", SCN_OBJECT_TRIANGLES, check_quad},
    {"water", SCN_OBJECT_WATER, check_water},
    {"mesh", SCN_OBJECT_MESH, check_mesh},
};

static int check_object(const struct scn_check *c, const struct scn_doc_node *n,
                        const char *path, const struct scn_chk_names *materials,
                        struct scn_object *o)
{
    const struct scn_section *common = &scn_schema_object_common;
    o->pos = scn_chk_pos(n);
    o->scale[0] = o->scale[1] = o->scale[2] = 1;
    o->material = -1;
    if (n->type != SCN_DOC_MAP)
        return scn_chk_fail(c, n, false, path, "expected a mapping, got %s",
                            scn_doc_kind_name(scn_doc_kind(n)));
    int type;
    if (scn_chk_key(c, n, path, common, "type", &type) < 0)
        return -1;
    const struct scn_section *S = &scn_schema_object_types[type];
    if (scn_chk_section_keys(c, n, path, S) != 0)
        return -1;

    const char *s;
    int given;
    o->model_material = -1;
    if (scn_chk_key(c, n, path, common, "name", &s) < 0 ||
        (given = scn_chk_key(c, n, path, common, "material", &s)) < 0)
        return -1;
    /* A mesh without one is drawn with its file's materials (each gets an
     * object of its own once the file is read: model_materials.c). */
    if (!given && strcmp(S->name, "mesh") == 0)
        o->file_materials = true;
    else if (!given)
        return scn_chk_fail(c, n, false, path, "missing required key 'material'");
    else if ((o->material = scn_chk_names_find(materials, s)) < 0) {
        char sub[SCN_CHECK_PATH_SIZE];
        scn_chk_path_key(sub, path, "material");
        return scn_chk_unknown_name(c, scn_doc_get(n, "material"), sub, "material", s,
                                    materials);
    }

    for (size_t i = 0; i < sizeof handlers / sizeof handlers[0]; i++)
        if (strcmp(handlers[i].type, S->name) == 0) {
            o->type = handlers[i].kind;
            return handlers[i].check(c, n, path, S, o);
        }
    /* A type in the table without its code here. */
    return scn_chk_fail(c, n, false, path, "internal error: no code for object type '%s'",
                        S->name);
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
