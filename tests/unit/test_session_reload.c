/* test_session_reload.c -- scn_session_reload_scene, the window's reload of
 * its scene file on save, on an OSMesa session: a valid new file replaces
 * the scene (a new picture, a new effect set, a new image size); a refused
 * one (a syntax error, a wrong type, a missing texture) leaves the session
 * drawing the old scene byte for byte, with the error naming file:line:col.
 *
 * Needs the OSMesa backend and the built-in effects beside the runner
 * (build/lib/scene); run from the repository root, as make does.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "error.h"
#include "image.h"
#include "render.h"
#include "scene.h"
#include "session.h"
#include "scratch.h"

static char tmpdir[64];
static char scene_path[128];

static int setup(void **state)
{
    (void)state;
    snprintf(tmpdir, sizeof tmpdir, "/tmp/scene-session-reload-XXXXXX");
    if (!mkdtemp(tmpdir))
        return -1;
    snprintf(scene_path, sizeof scene_path, "%s/scene.json", tmpdir);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    scratch_remove_tree(tmpdir);
    return 0;
}

/* A sphere of the given diffuse colour, at width x height; `extra`, when
 * not NULL, adds objects, which may use material x (fresnel on a
 * generated sky). */
static void write_scene(const char *colour, int width, int height, const char *extra)
{
    char text[2048];
    snprintf(text, sizeof text,
             "{ \"camera\": { \"position\": [0, 0, 10], \"look_at\": [0, 0, 0] },\n"
             "  \"image\": { \"width\": %d, \"height\": %d },\n"
             "  \"lights\": [ { \"position\": [40, 70, 80] } ],\n"
             "%s"
             "  \"materials\": { \"m\": { \"diffuse\": %s }%s },\n"
             "  \"objects\": [ { \"type\": \"sphere\", \"radius\": 3, \"material\": \"m\" }%s ] }\n",
             width, height,
             extra ? "  \"environments\": { \"sky\": { \"generate\": \"sky\", \"size\": 32 } },\n"
                   : "",
             colour,
             extra ? ", \"x\": { \"effect\": { \"name\": \"fresnel\", \"environment\": \"sky\" } }"
                   : "",
             extra ? extra : "");
    scratch_write_text(scene_path, text);
}

static void draw_read(struct scn_session *s, struct scn_image *img)
{
    struct scn_error err;
    if (scn_renderer_draw(s->renderer, s->scene->time, NULL, &err) != 0 ||
        scn_renderer_read(s->renderer, img, &err) != 0)
        fail_msg("draw: %s", err.message);
}

static bool same_pixels(const struct scn_image *a, const struct scn_image *b)
{
    return a->width == b->width && a->height == b->height &&
           memcmp(a->pixels8, b->pixels8, (size_t)a->width * (size_t)a->height * 4) == 0;
}

static void open_session(struct scn_session *s, struct scn_session_options *o)
{
    memset(o, 0, sizeof *o);
    o->scene_path = scene_path;
    o->backend = "osmesa";
    o->keep_assets = true;
    struct scn_error err;
    if (scn_session_open(s, o, &err) != 0)
        fail_msg("open: %s", err.message);
}

static void test_valid_reload_replaces_the_scene(void **state)
{
    (void)state;
    write_scene("[0.8, 0.8, 0.8]", 64, 48, NULL);
    struct scn_session s;
    struct scn_session_options o;
    open_session(&s, &o);
    struct scn_image grey, red, wide;
    draw_read(&s, &grey);
    assert_int_equal(s.plan.effect_count, 1);

    write_scene("[0.9, 0.1, 0.1]", 64, 48, NULL);
    struct scn_error err;
    if (scn_session_reload_scene(&s, &o, &err) != 0)
        fail_msg("reload: %s", err.message);
    draw_read(&s, &red);
    assert_false(same_pixels(&grey, &red));

    /* A new effect and a new size: the plan moved into the session with
     * the renderer reading it there (two effects drawn). */
    write_scene("[0.9, 0.1, 0.1]", 80, 40,
                ", { \"type\": \"sphere\", \"center\": [3, 0, 0], \"radius\": 1, "
                "\"material\": \"x\" }");
    if (scn_session_reload_scene(&s, &o, &err) != 0)
        fail_msg("reload with fresnel: %s", err.message);
    assert_int_equal(s.plan.effect_count, 2);
    assert_int_equal(s.width, 80);
    draw_read(&s, &wide);
    assert_int_equal(wide.width, 80);
    assert_int_equal(wide.height, 40);
    scn_image_free(&grey);
    scn_image_free(&red);
    scn_image_free(&wide);
    scn_session_close(&s);
}

/* A reload of a scene whose mesh is drawn with its file's material and
 * that material's texture (an OBJ, its .mtl naming a PNG by role): the
 * texture is resolved for the new scene as at the start, so the reload
 * draws what a fresh session draws, byte for byte. */
static void test_reload_with_file_materials(void **state)
{
    (void)state;
    char png[4096], obj[160], mtl[160];
    if (!realpath("scenes/textures/checker.png", png))
        fail_msg("run from the repository root: no scenes/textures/checker.png");
    snprintf(obj, sizeof obj, "%s/quad.obj", tmpdir);
    snprintf(mtl, sizeof mtl, "%s/quad.mtl", tmpdir);
    char text[4400];
    snprintf(text, sizeof text, "newmtl painted\nKd 0.9 0.6 0.3\nmap_Kd %s\n", png);
    scratch_write_text(mtl, text);
    scratch_write_text(obj, "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                            "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl painted\n"
                            "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n");
    scratch_write_text(scene_path,
                       "{ \"camera\": { \"position\": [0, 0, 4], \"look_at\": [0, 0, 0] },\n"
                       "  \"image\": { \"width\": 48, \"height\": 32 },\n"
                       "  \"lights\": [ { \"position\": [1, 2, 3] } ],\n"
                       "  \"objects\": [ { \"type\": \"mesh\", \"file\": \"quad.obj\" } ] }\n");
    struct scn_session s;
    struct scn_session_options o;
    open_session(&s, &o);
    struct scn_image first, again;
    draw_read(&s, &first);
    struct scn_error err;
    if (scn_session_reload_scene(&s, &o, &err) != 0)
        fail_msg("reload with the file's material: %s", err.message);
    draw_read(&s, &again);
    assert_true(same_pixels(&first, &again));
    scn_image_free(&first);
    scn_image_free(&again);
    scn_session_close(&s);
}

static void test_refused_reload_keeps_the_old_scene(void **state)
{
    (void)state;
    write_scene("[0.9, 0.1, 0.1]", 64, 48, NULL);
    struct scn_session s;
    struct scn_session_options o;
    open_session(&s, &o);
    struct scn_image before, after;
    draw_read(&s, &before);
    const struct scn_renderer *renderer = s.renderer;
    const struct scene *scene = s.scene;
    static const struct {
        const char *text, *expect;
    } refused[] = {
        {"{ \"camera\": {\n  \"fov\": 40,, } }\n", "scene.json:2:"},
        {"{ \"camera\": { \"position\": [0, 0, 10], \"look_at\": [0, 0, 0] },\n"
         "  \"materials\": { \"m\": { \"diffuse\": [1, 1, 1] } },\n"
         "  \"objects\": [ { \"type\": \"sphere\", \"radius\": \"big\", \"material\": \"m\" } ] }\n",
         "scene.json:3:"},
        {"{ \"camera\": { \"position\": [0, 0, 10], \"look_at\": [0, 0, 0] },\n"
         "  \"textures\": { \"t\": \"no_such.png\" },\n"
         "  \"materials\": { \"m\": { \"texture\": \"t\" } },\n"
         "  \"objects\": [ { \"type\": \"sphere\", \"radius\": 1, \"material\": \"m\" } ] }\n",
         "no_such.png: cannot open"},
    };
    for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++) {
        scratch_write_text(scene_path, refused[i].text);
        struct scn_error err;
        assert_int_equal(scn_session_reload_scene(&s, &o, &err), -1);
        print_message("refused: %s\n", err.message);
        assert_non_null(strstr(err.message, refused[i].expect));
        assert_ptr_equal(s.renderer, renderer);
        assert_ptr_equal(s.scene, scene);
        draw_read(&s, &after);
        assert_true(same_pixels(&before, &after));
        scn_image_free(&after);
    }
    scn_image_free(&before);
    scn_session_close(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_valid_reload_replaces_the_scene),
        cmocka_unit_test(test_refused_reload_keeps_the_old_scene),
        cmocka_unit_test(test_reload_with_file_materials),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
