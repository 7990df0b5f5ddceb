/* test_program_contract.c -- the parts of the GLSL-side contract check
 * that need no GL context: finding a uniform's declaration in GLSL source
 * (what tells "misspelt" from "optimised out"), and effects/README.md's
 * parameter table documenting the uniform types program_contract.c
 * accepts. The checks against linked programs are tests/cli/
 * effect_contract.sh. Run from the repository root (reads effects/README.md). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "program_contract.h"

static void test_declaration_found(void **state)
{
    assert_true(scn_glsl_declares_uniform("uniform int bands;\n", "bands"));
    /* Any declarator of a list, arrays, qualifiers. */
    assert_true(scn_glsl_declares_uniform("uniform vec3 a, bands, c;", "bands"));
    assert_true(scn_glsl_declares_uniform("uniform float bands[4];", "bands"));
    assert_true(scn_glsl_declares_uniform("layout(location = 3) uniform highp int bands;",
                                          "bands"));
    /* Inside a uniform block: the first member's ';' does not end it. */
    assert_true(scn_glsl_declares_uniform("uniform Block { float a; int bands; };", "bands"));
    /* In an #if branch: declared, if perhaps not in this variant. */
    assert_true(scn_glsl_declares_uniform("#if X\nuniform int bands;\n#endif\n", "bands"));
}

static void test_declaration_not_found(void **state)
{
    /* Misspelt, or a longer name that starts with it. */
    assert_false(scn_glsl_declares_uniform("uniform int bandz;", "bands"));
    assert_false(scn_glsl_declares_uniform("uniform int bands2;", "bands"));
    assert_false(scn_glsl_declares_uniform("uniform int my_bands;", "bands"));
    /* Comments do not declare. */
    assert_false(scn_glsl_declares_uniform("// uniform int bands;\nuniform int b;", "bands"));
    assert_false(scn_glsl_declares_uniform("/* uniform int bands; */ uniform int b;", "bands"));
    assert_false(scn_glsl_declares_uniform("uniform int b; // bands", "bands"));
    /* Used, but not as a uniform: a local, an input, after the ';'. */
    assert_false(scn_glsl_declares_uniform("int bands = 3;", "bands"));
    assert_false(scn_glsl_declares_uniform("in float bands;", "bands"));
    assert_false(scn_glsl_declares_uniform("uniform int b; float f() { return bands; }",
                                           "bands"));
    /* After a block closes, its name is no declarator. */
    assert_false(scn_glsl_declares_uniform("uniform B { float a; }; float bands;", "bands"));
    /* An unterminated comment ends the text. */
    assert_false(scn_glsl_declares_uniform("/* uniform int bands;", "bands"));
}

/* The README's parameter table names, for each type, exactly the uniform
 * types the check accepts, so the documented contract is the checked one. */
static void test_readme_documents_types(void **state)
{
    FILE *f = fopen("effects/README.md", "rb");
    if (!f)
        fail_msg("cannot open effects/README.md (run from the repository root)");
    static char text[1 << 17];
    size_t n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = '\0';
    static const struct {
        enum fx_param_type type;
        const char *row;
    } rows[] = {
        {FX_PARAM_FLOAT, "| `FX_PARAM_FLOAT` |"},
        {FX_PARAM_INT, "| `FX_PARAM_INT` |"},
        {FX_PARAM_BOOL, "| `FX_PARAM_BOOL` |"},
        {FX_PARAM_VEC3, "| `FX_PARAM_VEC3` |"},
        {FX_PARAM_COLOR, "| `FX_PARAM_COLOR` |"},
        {FX_PARAM_TEXTURE2D, "| `FX_PARAM_TEXTURE2D` |"},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const char *at = strstr(text, rows[i].row);
        if (!at)
            fail_msg("effects/README.md has no row %s", rows[i].row);
        size_t len = strcspn(at, "\n");
        char line[512];
        snprintf(line, sizeof line, "%.*s", (int)len, at);
        /* "bool or int": each type as `uniform TYPE NAME;` in the row. */
        char types[64];
        snprintf(types, sizeof types, "%s", scn_param_glsl_types(rows[i].type));
        for (char *t = strtok(types, " "); t; t = strtok(NULL, " ")) {
            if (strcmp(t, "or") == 0)
                continue;
            char want[96];
            snprintf(want, sizeof want, "`uniform %s NAME;`", t);
            if (!strstr(line, want))
                fail_msg("effects/README.md's row lacks %s: %s", want, line);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_declaration_found),
        cmocka_unit_test(test_declaration_not_found),
        cmocka_unit_test(test_readme_documents_types),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
