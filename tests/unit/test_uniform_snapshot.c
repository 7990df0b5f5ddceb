/* test_uniform_snapshot.c -- a linked program's uniforms put back as they
 * were after link (core/gl/uniform_snapshot.h), on an OSMesa context: every
 * row of the type table that GLSL 3.30 initialisers can give a value
 * (floats, vectors, ints, unsigned, bools, square and non-square matrices,
 * each element of an array, a sampler's unit) is changed, then restored
 * and read back equal to its initialiser; a program with a uniform block
 * is reported unshareable.
 *
 * Needs the OSMesa backend beside the runner (build/lib/scene). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

#include "gl.h"
#include "session.h"
#include "uniform_snapshot.h"

static const struct scn_backend_api *api;
static void *handle, *ctx;

static void *get_proc(void *c, const char *name)
{
    return api->get_proc(c, name);
}

static int setup(void **state)
{
    (void)state;
    struct scn_error err = {{0}};
    if (scn_backend_load("osmesa", &api, &handle, &err) < 0) {
        fprintf(stderr, "test_uniform_snapshot: %s\n", err.message);
        return -1;
    }
    char msg[512] = "";
    struct scn_backend_options bo = {16, 16, "test_uniform_snapshot", 0};
    ctx = api->create(&bo, msg, sizeof msg);
    if (!ctx || scn_gl_load(get_proc, ctx, &err) < 0) {
        fprintf(stderr, "test_uniform_snapshot: %s%s\n", msg, err.message);
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    if (ctx)
        api->destroy(ctx);
    if (handle)
        dlclose(handle);
    return 0;
}

static GLuint link(const char *fragment)
{
    const char *vertex = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
    const char *sources[2] = {vertex, fragment};
    const GLenum stages[2] = {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER};
    GLuint program = glCreateProgram();
    for (int s = 0; s < 2; s++) {
        GLuint shader = glCreateShader(stages[s]);
        glShaderSource(shader, 1, &sources[s], NULL);
        glCompileShader(shader);
        GLint ok = 0;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char log[2048] = "";
            glGetShaderInfoLog(shader, sizeof log, NULL, log);
            fprintf(stderr, "%s\n", log);
        }
        assert_true(ok);
        glAttachShader(program, shader);
        glDeleteShader(shader);
    }
    glLinkProgram(program);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    assert_true(ok);
    return program;
}

static const char *every_type =
    "#version 330 core\n"
    "uniform float f = 0.25;\n"
    "uniform vec2 v2 = vec2(1.0, 2.0);\n"
    "uniform vec3 v3 = vec3(3.0, 4.0, 5.0);\n"
    "uniform vec4 v4 = vec4(6.0, 7.0, 8.0, 9.0);\n"
    "uniform int i = -3;\n"
    "uniform ivec2 i2 = ivec2(-4, 5);\n"
    "uniform uint u = 7u;\n"
    "uniform uvec3 u3 = uvec3(8u, 9u, 10u);\n"
    "uniform bool b = true;\n"
    "uniform mat3 m3 = mat3(2.0);\n"
    "uniform mat2x3 m23 = mat2x3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);\n"
    "uniform mat4 m4 = mat4(0.5);\n"
    "uniform float arr[3] = float[3](0.5, 1.5, 2.5);\n"
    "uniform sampler2D tex;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "    float s = f + v2.y + v3.z + v4.w + float(i) + float(i2.y) + float(u) + float(u3.z)\n"
    "        + (b ? 1.0 : 0.0) + m3[1][1] + m23[1][2] + m4[3][3] + arr[0] + arr[1] + arr[2];\n"
    "    colour = vec4(s) + texture(tex, vec2(0.5));\n"
    "}\n";

static GLint at(GLuint p, const char *name)
{
    GLint l = glGetUniformLocation(p, name);
    assert_true(l >= 0);
    return l;
}

static float get_f(GLuint p, const char *name, int component)
{
    GLfloat v[16];
    glGetUniformfv(p, at(p, name), v);
    return v[component];
}

static GLint get_i(GLuint p, const char *name, int component)
{
    GLint v[4];
    glGetUniformiv(p, at(p, name), v);
    return v[component];
}

static GLuint get_u(GLuint p, const char *name, int component)
{
    GLuint v[4];
    glGetUniformuiv(p, at(p, name), v);
    return v[component];
}

/* The values as linked (the initialisers; a sampler's unit 0). */
static void expect_initial(GLuint p)
{
    assert_true(get_f(p, "f", 0) == 0.25f);
    assert_true(get_f(p, "v2", 1) == 2.0f);
    assert_true(get_f(p, "v3", 2) == 5.0f);
    assert_true(get_f(p, "v4", 3) == 9.0f);
    assert_int_equal(get_i(p, "i", 0), -3);
    assert_int_equal(get_i(p, "i2", 1), 5);
    assert_int_equal(get_u(p, "u", 0), 7);
    assert_int_equal(get_u(p, "u3", 2), 10);
    assert_int_equal(get_i(p, "b", 0), 1);
    assert_true(get_f(p, "m3", 4) == 2.0f && get_f(p, "m3", 1) == 0.0f);
    assert_true(get_f(p, "m23", 5) == 6.0f && get_f(p, "m23", 0) == 1.0f);
    assert_true(get_f(p, "m4", 15) == 0.5f);
    assert_true(get_f(p, "arr[0]", 0) == 0.5f);
    assert_true(get_f(p, "arr[1]", 0) == 1.5f);
    assert_true(get_f(p, "arr[2]", 0) == 2.5f);
    assert_int_equal(get_i(p, "tex", 0), 0);
}

static void test_every_type_restored(void **state)
{
    (void)state;
    GLuint p = link(every_type);
    expect_initial(p);
    struct scn_uniform_snapshot *snap = NULL;
    struct scn_error err = {{0}};
    assert_int_equal(scn_uniform_snapshot_take(p, &snap, &err), 1);
    assert_non_null(snap);

    /* What a scene's draws could leave behind. */
    const GLfloat nine[9] = {9, 9, 9, 9, 9, 9, 9, 9, 9};
    const GLfloat sixteen[16] = {3};
    const GLint ints[2] = {40, 50};
    const GLuint uints[3] = {70, 80, 90};
    glUseProgram(p);
    glUniform1f(at(p, "f"), 9.0f);
    glUniform2f(at(p, "v2"), 9.0f, 9.0f);
    glUniform3fv(at(p, "v3"), 1, nine);
    glUniform4f(at(p, "v4"), 9.0f, 9.0f, 9.0f, 9.0f);
    glUniform1i(at(p, "i"), 30);
    glUniform2iv(at(p, "i2"), 1, ints);
    glUniform1uiv(at(p, "u"), 1, uints);
    glUniform3uiv(at(p, "u3"), 1, uints);
    glUniform1i(at(p, "b"), 0);
    glUniformMatrix3fv(at(p, "m3"), 1, GL_FALSE, nine);
    glUniformMatrix2x3fv(at(p, "m23"), 1, GL_FALSE, nine);
    glUniformMatrix4fv(at(p, "m4"), 1, GL_FALSE, sixteen);
    glUniform1f(at(p, "arr[1]"), 9.0f);
    glUniform1f(at(p, "arr[2]"), 9.0f);
    glUniform1i(at(p, "tex"), 3);
    glUseProgram(0);
    assert_int_equal(glGetError(), GL_NO_ERROR);
    /* The control: the changes took (else the restore would prove nothing). */
    assert_true(get_f(p, "f", 0) == 9.0f);
    assert_true(get_f(p, "arr[2]", 0) == 9.0f);
    assert_int_equal(get_u(p, "u3", 2), 90);
    assert_int_equal(get_i(p, "b", 0), 0);
    assert_int_equal(get_i(p, "tex", 0), 3);

    scn_uniform_snapshot_restore(p, snap);
    assert_int_equal(glGetError(), GL_NO_ERROR);
    expect_initial(p);
    GLint current = -1;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    assert_int_equal(current, 0);
    scn_uniform_snapshot_free(snap);
    glDeleteProgram(p);
}

static void test_uniform_block_not_shared(void **state)
{
    (void)state;
    GLuint p = link("#version 330 core\n"
                    "layout(std140) uniform Block { vec4 tint; };\n"
                    "out vec4 colour;\n"
                    "void main() { colour = tint; }\n");
    struct scn_uniform_snapshot *snap = NULL;
    struct scn_error err = {{0}};
    assert_int_equal(scn_uniform_snapshot_take(p, &snap, &err), 0);
    assert_null(snap);
    glDeleteProgram(p);
    scn_uniform_snapshot_free(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_type_restored),
        cmocka_unit_test(test_uniform_block_not_shared),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
