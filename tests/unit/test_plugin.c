/* test_plugin.c -- the plugin checks of core/plugin/plugin.h on descriptors built
 * in memory (no .so): what scn_descriptor_validate accepts and refuses, and
 * how scn_plugin_bind_params resolves a scene's values (defaults, ranges,
 * types, resources by name, required ones, unknown keys). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "plugin.h"
#include "scene.h"

static const struct fx_param good_params[] = {
    {.name = "gain", .type = FX_PARAM_FLOAT, .def = {0.5f}, .min = 0, .max = 1, .doc = "a gain"},
    {.name = "steps", .type = FX_PARAM_INT, .def = {2}, .min = 1, .max = 8, .doc = "a count"},
    {.name = "flip", .type = FX_PARAM_BOOL, .def = {0}, .min = 0, .max = 1, .doc = "a switch"},
    {.name = "tint", .type = FX_PARAM_COLOR, .def = {1, 0.5f, 0.25f}, .min = 0, .max = 1,
     .doc = "a colour"},
    {.name = "map", .type = FX_PARAM_TEXTURE2D, .doc = "a texture"},
    {.name = "sky", .type = FX_PARAM_ENVIRONMENT, .env_kinds = FX_ENV_ACCEPTS_ANALYTIC,
     .doc = "an environment"},
};

static struct fx_effect good_effect(void)
{
    struct fx_effect fx = {
        .size = sizeof(struct fx_effect),
        .abi_minor = FX_ABI_MINOR,
        .name = "probe",
        .summary = "a descriptor for the tests",
        .kind = FX_KIND_SURFACE,
        .attributes = FX_ATTR_NORMAL | FX_ATTR_UV | FX_ATTR_TANGENT,
        .params = good_params,
        .param_count = sizeof good_params / sizeof good_params[0],
        .vertex_shader = "probe.vert",
        .fragment_shader = "probe.frag",
    };
    return fx;
}

/* Validates fx (no folder: the file checks are skipped) and expects a
 * refusal whose message holds `expected`. */
static void expect_refused(const struct fx_effect *fx, const char *expected)
{
    struct scn_error err = {{0}};
    assert_int_equal(scn_descriptor_validate(fx, sizeof *fx, NULL, &err), -1);
    if (!strstr(err.message, expected))
        fail_msg("message \"%s\" does not contain \"%s\"", err.message, expected);
}

static void test_valid_descriptor(void **state)
{
    struct fx_effect fx = good_effect();
    struct scn_error err = {{0}};
    assert_int_equal(scn_descriptor_validate(&fx, sizeof fx, NULL, &err), 0);
    /* With a folder, the shader files must exist there. */
    assert_int_equal(scn_descriptor_validate(&fx, sizeof fx, "/nonexistent", &err), -1);
    assert_non_null(strstr(err.message, "no such shader file"));
}

static void test_refused_descriptors(void **state)
{
    struct fx_effect fx = good_effect();
    fx.size = 8;
    expect_refused(&fx, "descriptor size 8");

    fx = good_effect();
    fx.name = "Bad-Name";
    expect_refused(&fx, "descriptor name must match");

    fx = good_effect();
    fx.summary = "two\nlines";
    expect_refused(&fx, "summary");

    fx = good_effect();
    fx.kind = (enum fx_kind)7;
    expect_refused(&fx, "unknown kind 7");

    fx = good_effect();
    fx.attributes = 1u << 9;
    expect_refused(&fx, "unknown attribute bits");

    fx = good_effect();
    fx.attributes = FX_ATTR_TANGENT | FX_ATTR_NORMAL;
    expect_refused(&fx, "tangents need normals and uvs");

    fx = good_effect();
    fx.param_count = SCN_MAX_PARAMS + 1;
    expect_refused(&fx, "parameters (at most");

    fx = good_effect();
    fx.params = NULL;
    expect_refused(&fx, "but no table");

    fx = good_effect();
    fx.vertex_shader = "../elsewhere.vert";
    expect_refused(&fx, "vertex shader must be a file name");
    fx = good_effect();
    fx.fragment_shader = NULL;
    expect_refused(&fx, "fragment shader must be a file name");
}

static void test_refused_parameters(void **state)
{
    struct fx_param p[2];
    struct fx_effect fx = good_effect();
    fx.params = p;
    fx.param_count = 1;

    const struct fx_param base = {.name = "ok", .type = FX_PARAM_FLOAT, .def = {0.5f},
                                  .min = 0, .max = 1, .doc = "fine"};
    p[0] = base;
    struct scn_error err = {{0}};
    assert_int_equal(scn_descriptor_validate(&fx, sizeof fx, NULL, &err), 0);

    p[0].name = "u_reserved";
    expect_refused(&fx, "not start with u_");

    p[0] = base;
    p[0].type = (enum fx_param_type)42;
    expect_refused(&fx, "unknown type 42");

    p[0] = base;
    p[0].def[0] = 2;
    expect_refused(&fx, "default 2 outside [0, 1]");

    /* min > max means "no range": any finite default passes. */
    p[0] = base;
    p[0].min = 1;
    p[0].max = 0;
    p[0].def[0] = 1e6f;
    assert_int_equal(scn_descriptor_validate(&fx, sizeof fx, NULL, &err), 0);
    p[0].def[0] = (float)(1.0 / 0.0);
    expect_refused(&fx, "default is not finite");

    p[0] = base;
    p[0].type = FX_PARAM_COLOR;
    p[0].def[2] = -1;
    expect_refused(&fx, "default -1 outside");

    p[0] = base;
    p[0].type = FX_PARAM_ENVIRONMENT;
    p[0].env_kinds = 0;
    expect_refused(&fx, "env_kinds must name");
    p[0].env_kinds = 1u << 0; /* no such kind */
    expect_refused(&fx, "env_kinds must name");

    p[0] = base;
    p[1] = base;
    fx.param_count = 2;
    expect_refused(&fx, "parameter 'ok' declared twice");
}

/* A scene whose one material refers to the in-memory "probe" effect. */
static const char probe_scene[] =
    "{\n"
    "  \"camera\": { \"position\": [0, 0, 5], \"look_at\": [0, 0, 0], \"up\": [0, 1, 0] },\n"
    "  \"textures\": { \"grid\": { \"generate\": \"uvgrid\" } },\n"
    "  \"environments\": { \"sky\": { \"generate\": \"sky\" } },\n"
    "  \"materials\": { \"m\": { \"effect\": { \"name\": \"probe\", %s } } },\n"
    "  \"objects\": [ { \"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1,\n"
    "                 \"material\": \"m\" } ]\n"
    "}\n";

struct bound {
    struct scene *scene;
    struct scn_param_binding out[SCN_MAX_PARAMS];
    int rc;
    struct scn_error err;
};

static void bind(const char *params_json, struct bound *b)
{
    char text[2048];
    snprintf(text, sizeof text, probe_scene, params_json);
    b->scene = NULL;
    struct scn_error err = {{0}};
    if (scn_scene_parse(text, strlen(text), "probe.json", ".", NULL, 0, &b->scene, &err) != 0)
        fail_msg("scene does not parse: %s", err.message);
    struct scn_plugin plugin;
    memset(&plugin, 0, sizeof plugin);
    plugin.name = "probe";
    plugin.fx = good_effect();
    memset(&b->err, 0, sizeof b->err);
    for (int i = 0; i < SCN_MAX_PARAMS; i++)
        b->out[i].texture = 12345; /* must stay untouched on failure */
    b->rc = scn_plugin_bind_params(&plugin, &b->scene->materials[0].effect, b->scene,
                                   "materials.m.effect", b->out, &b->err);
}

static void test_bind_defaults_and_values(void **state)
{
    struct bound b;
    bind("\"steps\": 5", &b);
    assert_int_equal(b.rc, 0);
    /* Unset numbers take the descriptor's defaults. */
    assert_true(b.out[0].v[0] == 0.5f);
    assert_true(b.out[1].v[0] == 5.0f);
    assert_true(b.out[2].v[0] == 0.0f);
    assert_true(b.out[3].v[0] == 1.0f && b.out[3].v[1] == 0.5f && b.out[3].v[2] == 0.25f);
    /* Unset resources are -1. */
    assert_int_equal(b.out[4].texture, -1);
    assert_int_equal(b.out[5].environment, -1);
    scn_scene_free(b.scene);

    bind("\"gain\": 0.25, \"flip\": true, \"tint\": [0, 1, 0.5], \"map\": \"grid\", "
         "\"sky\": \"sky\"",
         &b);
    assert_int_equal(b.rc, 0);
    assert_true(b.out[0].v[0] == 0.25f);
    assert_true(b.out[2].v[0] == 1.0f);
    assert_true(b.out[3].v[0] == 0.0f && b.out[3].v[1] == 1.0f && b.out[3].v[2] == 0.5f);
    assert_int_equal(b.out[4].texture, 0);
    assert_int_equal(b.out[5].environment, 0);
    /* The only kind this parameter accepts. */
    assert_int_equal(b.out[5].env_kind, FX_ENV_ANALYTIC);
    scn_scene_free(b.scene);
}

static void expect_bind_error(const char *params_json, const char *expected)
{
    struct bound b;
    bind(params_json, &b);
    assert_int_equal(b.rc, -1);
    if (!strstr(b.err.message, expected))
        fail_msg("message \"%s\" does not contain \"%s\"", b.err.message, expected);
    /* Errors name the file and the key's place in it. */
    assert_non_null(strstr(b.err.message, "probe.json:"));
    assert_non_null(strstr(b.err.message, "effect 'probe'"));
    assert_int_equal(b.out[0].texture, 12345);
    scn_scene_free(b.scene);
}

static void test_bind_errors(void **state)
{
    expect_bind_error("\"gian\": 1", "unknown parameter (did you mean 'gain'? expected one of: "
                                     "gain, steps, flip, tint, map, sky)");
    /* nothing close: the list alone */
    expect_bind_error("\"volume\": 1", "unknown parameter (expected one of: gain, steps, flip, "
                                       "tint, map, sky)");
    expect_bind_error("\"gain\": 2", "2 is outside [0, 1]");
    expect_bind_error("\"gain\": \"loud\"", "expected a number");
    expect_bind_error("\"steps\": 2.5", "expected an integer, got 2.5");
    expect_bind_error("\"flip\": 1", "expected true or false");
    expect_bind_error("\"tint\": [0, 1]", "expected an array of 3 numbers");
    expect_bind_error("\"tint\": [0, 1, 3]", "component 2: 3 is outside [0, 1]");
    expect_bind_error("\"map\": \"nothing\"", "no texture named 'nothing'");
    expect_bind_error("\"sky\": \"nothing\"", "no environment named 'nothing'");
    expect_bind_error("\"map\": 3", "expected a texture name");
}

static void test_bind_required(void **state)
{
    static const struct fx_param p[1] = {
        {.name = "map", .type = FX_PARAM_TEXTURE2D, .required = 1, .doc = "needed"}};
    static const char no_params[] =
        "{ \"camera\": { \"position\": [0, 0, 5], \"look_at\": [0, 0, 0], \"up\": [0, 1, 0] },\n"
        "  \"materials\": { \"m\": { \"effect\": { \"name\": \"probe\" } } },\n"
        "  \"objects\": [ { \"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1,\n"
        "                 \"material\": \"m\" } ] }\n";
    struct scene *scene = NULL;
    struct scn_error err = {{0}};
    if (scn_scene_parse(no_params, strlen(no_params), "probe.json", ".", NULL, 0, &scene, &err) !=
        0)
        fail_msg("scene does not parse: %s", err.message);
    struct scn_plugin plugin;
    memset(&plugin, 0, sizeof plugin);
    plugin.name = "probe";
    plugin.fx = good_effect();
    plugin.fx.params = p;
    plugin.fx.param_count = 1;
    struct scn_param_binding out[SCN_MAX_PARAMS];
    assert_int_equal(scn_plugin_bind_params(&plugin, &scene->materials[0].effect, scene,
                                            "materials.m.effect", out, &err),
                     -1);
    assert_non_null(strstr(err.message, "missing required parameter 'map'"));
    /* Without `required`, leaving it out is fine. */
    static const struct fx_param optional[1] = {
        {.name = "map", .type = FX_PARAM_TEXTURE2D, .doc = "optional"}};
    plugin.fx.params = optional;
    assert_int_equal(scn_plugin_bind_params(&plugin, &scene->materials[0].effect, scene,
                                            "materials.m.effect", out, &err),
                     0);
    assert_int_equal(out[0].texture, -1);
    scn_scene_free(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_valid_descriptor),
        cmocka_unit_test(test_refused_descriptors),
        cmocka_unit_test(test_refused_parameters),
        cmocka_unit_test(test_bind_defaults_and_values),
        cmocka_unit_test(test_bind_errors),
        cmocka_unit_test(test_bind_required),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
