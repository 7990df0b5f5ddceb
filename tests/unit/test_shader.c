/* test_shader.c -- a stage's GLSL source from an effect's files
 * (core/gl/shader_source.h): #include from the effect's folder and the
 * snippets, each file once, the #line numbering, #version blanked, include
 * errors by file:line, and driver logs mapped back to the file. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "shader_source.h"
#include "scratch.h"

/* The encoding of shader_source.c: line L of file i is (i + 1) * 2^21 + L. */
#define STRIDE (1 << 21)

struct dirs {
    char root[256];
    char effect[300];
    char snippets[300];
};

static void write_file(const char *dir, const char *name, const char *text)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    assert_int_equal(fputs(text, f) >= 0, 1);
    assert_int_equal(fclose(f), 0);
}

static int make_dirs(void **state)
{
    struct dirs *d = calloc(1, sizeof *d);
    if (!d)
        return -1;
    if (scratch_make_dir(d->root, sizeof d->root, "test_shader") != 0)
        return -1;
    snprintf(d->effect, sizeof d->effect, "%s/effect", d->root);
    snprintf(d->snippets, sizeof d->snippets, "%s/glsl", d->root);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "mkdir -p '%s' '%s'", d->effect, d->snippets);
    if (system(cmd) != 0)
        return -1;
    *state = d;
    return 0;
}

static int remove_dirs(void **state)
{
    struct dirs *d = *state;
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d->root);
    int rc = system(cmd);
    free(d);
    return rc == 0 ? 0 : -1;
}

static int count(const char *haystack, const char *needle)
{
    int n = 0;
    for (const char *p = strstr(haystack, needle); p; p = strstr(p + 1, needle))
        n++;
    return n;
}

static void test_prelude_and_version(void **state)
{
    struct dirs *d = *state;
    write_file(d->effect, "a.frag", "#version 330 core\nvoid main() {}\n");
    struct scn_shader_files files = {0};
    struct scn_error err = {{0}};
    char *src = scn_shader_source_assemble(d->effect, d->snippets, "a.frag", "#define X 1",
                                           &files, &err);
    assert_non_null(src);
    /* The core's #version comes first, once; the effect's own is blanked. */
    assert_int_equal(strncmp(src, "#version 330 core\n#define X 1\n", 30), 0);
    assert_int_equal(count(src, "#version"), 1);
    char line[64];
    snprintf(line, sizeof line, "#line %d 0\n", STRIDE + 1);
    assert_non_null(strstr(src, line));
    assert_non_null(strstr(src, "void main() {}\n"));
    assert_int_equal(files.count, 1);
    free(src);
    scn_shader_files_free(&files);
}

static void test_include_once_and_line_numbers(void **state)
{
    struct dirs *d = *state;
    /* local.glsl is found beside the effect, shared.glsl among the snippets;
     * shared.glsl is included twice but pasted once. */
    write_file(d->snippets, "shared.glsl", "float shared_fn() { return 1.0; }\n");
    write_file(d->effect, "local.glsl", "#include \"shared.glsl\"\nfloat local_fn();\n");
    write_file(d->effect, "b.frag",
               "// top\n#include \"local.glsl\"\n#include \"shared.glsl\"\nvoid main() {}\n");
    struct scn_shader_files files = {0};
    struct scn_error err = {{0}};
    char *src = scn_shader_source_assemble(d->effect, d->snippets, "b.frag", NULL, &files,
                                           &err);
    assert_non_null(src);
    assert_int_equal(count(src, "float shared_fn()"), 1);
    assert_int_equal(count(src, "float local_fn();"), 1);
    assert_int_equal(count(src, "#include"), 0);
    /* Files are numbered in the order they were first read. */
    assert_int_equal(files.count, 3);
    assert_non_null(strstr(files.paths[0], "/effect/b.frag"));
    assert_non_null(strstr(files.paths[1], "/effect/local.glsl"));
    assert_non_null(strstr(files.paths[2], "/glsl/shared.glsl"));
    /* After the include on line 2 of b.frag, numbering resumes at line 3. */
    char line[64];
    snprintf(line, sizeof line, "#line %d 0\n", STRIDE + 3);
    assert_non_null(strstr(src, line));
    snprintf(line, sizeof line, "#line %d 2\n", 3 * STRIDE + 1);
    assert_non_null(strstr(src, line));
    free(src);
    scn_shader_files_free(&files);
}

static void test_include_errors(void **state)
{
    struct dirs *d = *state;
    struct scn_shader_files files = {0};
    struct scn_error err = {{0}};

    write_file(d->effect, "missing.frag", "void f();\n#include \"nowhere.glsl\"\n");
    assert_null(scn_shader_source_assemble(d->effect, d->snippets, "missing.frag", NULL, &files,
                                           &err));
    assert_non_null(strstr(err.message, "missing.frag:2:1: error: #include \"nowhere.glsl\": "
                                        "not found"));
    scn_shader_files_free(&files);

    /* A path in an include is refused: only plain file names. */
    memset(&files, 0, sizeof files);
    write_file(d->effect, "path.frag", "#include \"../x.glsl\"\n");
    assert_null(scn_shader_source_assemble(d->effect, d->snippets, "path.frag", NULL, &files,
                                           &err));
    assert_non_null(strstr(err.message, "path.frag:1:1: error: malformed #include"));
    scn_shader_files_free(&files);

    /* Nesting deeper than 8 ends with a message, not a stack overflow. */
    memset(&files, 0, sizeof files);
    for (int i = 0; i < 12; i++) {
        char name[32], text[64];
        snprintf(name, sizeof name, "n%d.glsl", i);
        snprintf(text, sizeof text, "#include \"n%d.glsl\"\n", i + 1);
        write_file(d->effect, name, text);
    }
    write_file(d->effect, "deep.frag", "#include \"n0.glsl\"\n");
    assert_null(scn_shader_source_assemble(d->effect, d->snippets, "deep.frag", NULL, &files,
                                           &err));
    assert_non_null(strstr(err.message, "#include nested deeper than 8"));
    scn_shader_files_free(&files);

    memset(&files, 0, sizeof files);
    assert_null(scn_shader_source_assemble(d->effect, d->snippets, "absent.frag", NULL, &files,
                                           &err));
    assert_non_null(strstr(err.message, "absent.frag"));
    scn_shader_files_free(&files);
}

static void test_map_log(void **state)
{
    struct scn_shader_files files = {0};
    files.paths[0] = "fx/a.frag";
    files.paths[1] = "glsl/shared.glsl";
    files.count = 2;
    struct scn_error err = {{0}};
    char log[256];

    /* Mesa: the first error line wins over a warning before it. */
    snprintf(log, sizeof log, "0:%d(7): warning: w\n0:%d(5): error: `x' undeclared\n",
             STRIDE + 1, 2 * STRIDE + 12);
    scn_shader_map_log(log, &files, &err);
    assert_string_equal(err.message, "glsl/shared.glsl:12:5: error: `x' undeclared");

    /* NVIDIA gives no column. */
    snprintf(log, sizeof log, "0(%d) : error C1008: undefined variable\n", STRIDE + 4);
    scn_shader_map_log(log, &files, &err);
    assert_string_equal(err.message, "fx/a.frag:4:1: error C1008: undefined variable");

    /* A line in the core's prelude (below the stride) names no effect file. */
    scn_shader_map_log("0:2(1): error: bad define\n", &files, &err);
    assert_string_equal(err.message, "GLSL: 0:2(1): error: bad define");

    scn_shader_map_log("something else entirely", &files, &err);
    assert_string_equal(err.message, "GLSL: something else entirely");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_prelude_and_version, make_dirs, remove_dirs),
        cmocka_unit_test_setup_teardown(test_include_once_and_line_numbers, make_dirs,
                                        remove_dirs),
        cmocka_unit_test_setup_teardown(test_include_errors, make_dirs, remove_dirs),
        cmocka_unit_test(test_map_log),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
