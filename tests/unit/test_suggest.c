/* test_suggest.c -- "did you mean" (core/scene/suggest.c): the edit distance
 * (insertions, deletions, substitutions, neighbour swaps), the threshold
 * that keeps far names from being suggested, ties, known names, and the
 * variant over records. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <string.h>

#include "suggest.h"

static void test_distance(void **state)
{
    (void)state;
    assert_int_equal(scn_edit_distance("", ""), 0);
    assert_int_equal(scn_edit_distance("glass", "glass"), 0);
    assert_int_equal(scn_edit_distance("glas", "glass"), 1);        /* insertion */
    assert_int_equal(scn_edit_distance("glasss", "glass"), 1);      /* deletion */
    assert_int_equal(scn_edit_distance("glaes", "glass"), 1);       /* substitution */
    assert_int_equal(scn_edit_distance("attenuatoin", "attenuation"), 1); /* swap */
    assert_int_equal(scn_edit_distance("", "abc"), 3);
    assert_int_equal(scn_edit_distance("kitten", "sitting"), 3);
    assert_int_equal(scn_edit_distance("abc", "xyz"), 3);
    /* symmetric */
    assert_int_equal(scn_edit_distance("sitting", "kitten"), 3);
    char long_name[SCN_SUGGEST_MAX_LEN + 2];
    memset(long_name, 'a', sizeof long_name - 1);
    long_name[sizeof long_name - 1] = '\0';
    assert_true(scn_edit_distance(long_name, "a") == SIZE_MAX);
}

static void test_threshold(void **state)
{
    (void)state;
    assert_int_equal(scn_suggest_threshold(1), 1);
    assert_int_equal(scn_suggest_threshold(4), 1);
    assert_int_equal(scn_suggest_threshold(6), 2);
    assert_int_equal(scn_suggest_threshold(11), 3);
}

static void test_suggest(void **state)
{
    (void)state;
    static const char *const materials[] = {"gold", "glass", "water", NULL};
    assert_string_equal(scn_suggest_list("glas", materials), "glass");
    assert_string_equal(scn_suggest_list("Glass", materials), "glass");
    assert_string_equal(scn_suggest_list("watr", materials), "water");
    /* two edits from "gold" and from "glass": too far for four letters */
    assert_null(scn_suggest_list("gals", materials));
    assert_null(scn_suggest_list("stone", materials));
    assert_null(scn_suggest_list("nosuch", materials));
    /* a known name needs no suggestion */
    assert_null(scn_suggest_list("glass", materials));
    /* of equally close names, the first */
    static const char *const ab[] = {"cat", "bat", NULL};
    assert_string_equal(scn_suggest_list("hat", ab), "cat");
    /* NULL entries are skipped, an empty list suggests nothing */
    const char *const holes[] = {NULL, "camera", NULL};
    assert_string_equal(scn_suggest("camra", holes, 3), "camera");
    assert_null(scn_suggest("camra", holes, 0));
    assert_null(scn_suggest(NULL, holes, 3));
}

static void test_records(void **state)
{
    (void)state;
    struct record {
        int id;
        const char *name;
        double weight;
    } records[] = {{1, "sky", 0}, {2, "bricks", 0}, {3, "bricks_normal", 0}};
    assert_string_equal(scn_suggest_in("brick", &records[0].name, sizeof records[0], 3),
                        "bricks");
    assert_string_equal(scn_suggest_in("brick_normal", &records[0].name, sizeof records[0], 3),
                        "bricks_normal");
    assert_null(scn_suggest_in("clouds", &records[0].name, sizeof records[0], 3));
}

static void test_text(void **state)
{
    (void)state;
    char buf[64];
    assert_string_equal(scn_suggest_text("glass", buf, sizeof buf), "did you mean 'glass'? ");
    assert_string_equal(scn_suggest_text(NULL, buf, sizeof buf), "");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_distance), cmocka_unit_test(test_threshold),
        cmocka_unit_test(test_suggest),  cmocka_unit_test(test_records),
        cmocka_unit_test(test_text),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
