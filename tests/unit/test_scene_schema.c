/* test_scene_schema.c -- the tables of the scene format
 * (core/scene/scene_schema.c): every row sound (a doc line, a unique name, what
 * its type needs, a default within its own range), the defaults the parser
 * applies are the tables', every object type of the table has code that
 * parses it, and a type not in the table is refused with the table's
 * names. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene.h"
#include "scene_schema.h"

static const struct scn_section *const sections[] = {
    &scn_schema_top,         &scn_schema_camera,         &scn_schema_image,
    &scn_schema_background,  &scn_schema_light,          &scn_schema_texture,
    &scn_schema_environment, &scn_schema_spheremap_axes, &scn_schema_material,
    &scn_schema_effect,      &scn_schema_object_common,  &scn_schema_wave,
};

static void check_default_in_range(const struct scn_section *s, const struct scn_key *k)
{
    if (!k->has_default)
        return;
    int n = k->type == SCN_KEY_VEC ? k->dim : k->type == SCN_KEY_COLOR ? 3 : 1;
    for (int i = 0; i < n; i++) {
        double d = k->dflt[i];
        bool ok = true;
        if (k->type == SCN_KEY_COLOR)
            ok = d >= 0;
        else if (k->type == SCN_KEY_INT)
            ok = d >= k->min && d <= k->max && d == (double)(int)d;
        else if (k->type == SCN_KEY_NUMBER)
            ok = k->range == SCN_RANGE_ANY || (k->range == SCN_RANGE_POSITIVE && d > 0 &&
                                                d >= k->min) ||
                 (k->range == SCN_RANGE_NONNEGATIVE && d >= 0) ||
                 (k->range == SCN_RANGE_CLOSED && d >= k->min && d <= k->max) ||
                 (k->range == SCN_RANGE_HALF_OPEN && d >= k->min && d < k->max);
        if (!ok)
            fail_msg("%s.%s: default %g outside its own range", s->name, k->name, d);
    }
}

static void check_section(const struct scn_section *s)
{
    assert_non_null(s->name);
    assert_non_null(s->path);
    assert_non_null(s->doc);
    assert_true(s->key_count > 0);
    for (int i = 0; i < s->key_count; i++) {
        const struct scn_key *k = &s->keys[i];
        if (!k->doc || !k->doc[0])
            fail_msg("%s.%s: no doc line", s->name, k->name);
        assert_ptr_equal(scn_schema_key(s, k->name), k);
        for (int j = i + 1; j < s->key_count; j++)
            assert_string_not_equal(k->name, s->keys[j].name);
        for (int j = 0; s->common && j < s->common->key_count; j++)
            assert_string_not_equal(k->name, s->common->keys[j].name);
        if (k->type == SCN_KEY_VEC && !(k->dim >= 1 && k->dim <= 4))
            fail_msg("%s.%s: a vector of %d numbers", s->name, k->name, k->dim);
        if (k->type == SCN_KEY_ENUM && !k->names && !k->object_types)
            fail_msg("%s.%s: a name without its names", s->name, k->name);
        if (k->type == SCN_KEY_NAME && !k->refers)
            fail_msg("%s.%s: a name of nothing", s->name, k->name);
        if (k->type == SCN_KEY_OTHER && !k->shape)
            fail_msg("%s.%s: no shape for the doc", s->name, k->name);
        if (k->required && (k->has_default || k->default_text))
            fail_msg("%s.%s: required, and a default", s->name, k->name);
        check_default_in_range(s, k);
    }
}

static void test_rows_sound(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof sections / sizeof sections[0]; i++)
        check_section(sections[i]);
    assert_true(scn_schema_object_type_count > 0);
    for (int i = 0; i < scn_schema_object_type_count; i++) {
        const struct scn_section *t = &scn_schema_object_types[i];
        check_section(t);
        assert_ptr_equal(t->common, &scn_schema_object_common);
        assert_ptr_equal(scn_schema_object_type(t->name), t);
        /* the common keys are found through the type */
        assert_ptr_equal(scn_schema_key(t, "material"),
                         scn_schema_key(&scn_schema_object_common, "material"));
    }
    assert_null(scn_schema_object_type("nosuch"));
    assert_null(scn_schema_key(&scn_schema_camera, "nosuch"));
}

static struct scene *parse(const char *text)
{
    struct scene *s = NULL;
    struct scn_error err = {{0}};
    if (scn_scene_parse(text, strlen(text), "x.yaml", ".", NULL, 0, &s, &err) != 0)
        fail_msg("%s", err.message);
    return s;
}

static double dflt(const struct scn_section *s, const char *key, int i)
{
    const struct scn_key *k = scn_schema_key(s, key);
    if (!k || !k->has_default)
        fail_msg("%s.%s: no default in the table", s->name, key);
    return k->dflt[i];
}

static void expect_vec(const struct scn_section *s, const char *key, const double *got, int n)
{
    for (int i = 0; i < n; i++)
        if (got[i] != dflt(s, key, i))
            fail_msg("%s.%s[%d]: the parser gives %g, the table says %g", s->name, key, i,
                     got[i], dflt(s, key, i));
}

/* A scene that leaves every defaulted key out: what the parser fills in is
 * what the tables say. */
static void test_defaults_are_the_tables(void **state)
{
    (void)state;
    struct scene *s = parse("camera: {position: [0, 0, 5]}\n"
                            "lights: [{position: [1, 1, 1]}]\n"
                            "materials: {m: {}}\n"
                            "objects:\n"
                            "  - {type: sphere, radius: 1, material: m}\n"
                            "  - {type: water, material: m, waves: [{amplitude: 1, "
                            "frequency: 2}]}\n");
    const struct scn_camera *cam = &s->camera;
    expect_vec(&scn_schema_camera, "look_at", cam->look_at, 3);
    expect_vec(&scn_schema_camera, "up", cam->up, 3);
    expect_vec(&scn_schema_camera, "fov", &cam->fov_degrees, 1);
    expect_vec(&scn_schema_camera, "near", &cam->near_plane, 1);
    expect_vec(&scn_schema_camera, "far", &cam->far_plane, 1);
    assert_int_equal(s->width, (int)dflt(&scn_schema_image, "width", 0));
    assert_int_equal(s->height, (int)dflt(&scn_schema_image, "height", 0));
    expect_vec(&scn_schema_top, "ambient", s->ambient, 3);
    expect_vec(&scn_schema_top, "ior", &s->ior, 1);
    expect_vec(&scn_schema_top, "time", &s->time, 1);
    expect_vec(&scn_schema_light, "color", s->lights[0].color, 3);
    const struct scn_material *m = &s->materials[0];
    expect_vec(&scn_schema_material, "ambient", m->ambient, 3);
    expect_vec(&scn_schema_material, "diffuse", m->diffuse, 3);
    expect_vec(&scn_schema_material, "specular", m->specular, 3);
    expect_vec(&scn_schema_material, "shininess", &m->shininess, 1);
    expect_vec(&scn_schema_material, "ior", &m->ior, 1);
    const struct scn_section *sphere = scn_schema_object_type("sphere");
    const struct scn_section *water = scn_schema_object_type("water");
    expect_vec(sphere, "center", s->objects[0].center, 3);
    expect_vec(sphere, "scale", s->objects[0].scale, 3);
    expect_vec(water, "position", s->objects[1].position, 3);
    expect_vec(water, "scale", s->objects[1].scale, 3);
    const struct scn_wave *w = &s->objects[1].waves[0];
    expect_vec(&scn_schema_wave, "origin", w->origin, 2);
    expect_vec(&scn_schema_wave, "falloff", &w->falloff, 1);
    expect_vec(&scn_schema_wave, "time_rate", &w->time_rate, 1);
    scn_scene_free(s);
}

/* One object of each type with its required keys; a type added to the
 * table needs its example here (and its code in scene_objects.c). */
static const struct {
    const char *type, *object;
} examples[] = {
    {"sphere", "{type: sphere, material: m, radius: 1}"},
    {"triangle", "{type: triangle, material: m, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}"},
    {"quad", "{type: quad, material: m, corner: [0, 0, 0], edge_u: [1, 0, 0], "
             "edge_v: [0, 1, 0]}"},
    {"water", "{type: water, material: m}"},
    /* the file is read by assets.c, not by the parser */
    {"mesh", "{type: mesh, material: m, file: model.obj}"},
};

static void test_every_type_parses(void **state)
{
    (void)state;
    for (int i = 0; i < scn_schema_object_type_count; i++) {
        const char *name = scn_schema_object_types[i].name, *object = NULL;
        for (size_t e = 0; e < sizeof examples / sizeof examples[0]; e++)
            if (strcmp(examples[e].type, name) == 0)
                object = examples[e].object;
        if (!object)
            fail_msg("object type '%s': no example in this test", name);
        char text[512];
        snprintf(text, sizeof text,
                 "camera: {position: [0, 0, 5]}\nmaterials: {m: {}}\nobjects: [%s]\n", object);
        scn_scene_free(parse(text));
    }
}

static void test_unknown_type(void **state)
{
    (void)state;
    static const char text[] = "camera: {position: [0, 0, 5]}\nmaterials: {m: {}}\n"
                               "objects: [{type: sphear, material: m}]\n";
    struct scene *s = NULL;
    struct scn_error err = {{0}};
    assert_int_equal(scn_scene_parse(text, strlen(text), "x.yaml", ".", NULL, 0, &s, &err), -1);
    char expected[512] = "x.yaml:3:18: objects[0].type: must be one of: ";
    for (int i = 0; i < scn_schema_object_type_count; i++)
        snprintf(expected + strlen(expected), sizeof expected - strlen(expected), "%s%s",
                 i ? ", " : "", scn_schema_object_types[i].name);
    strncat(expected, "; got 'sphear' (did you mean 'sphere'?)",
            sizeof expected - strlen(expected) - 1);
    assert_string_equal(err.message, expected);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rows_sound),
        cmocka_unit_test(test_defaults_are_the_tables),
        cmocka_unit_test(test_every_type_parses),
        cmocka_unit_test(test_unknown_type),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
