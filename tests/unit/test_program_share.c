/* test_program_share.c -- the table of a batch's linked programs
 * (core/gl/program_share.h): a program is found only by byte-identical
 * sources of both stages, handed to one holder at a time, found again once
 * released, and every kept program reaches the delete callback once. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "program_share.h"

static const char *vert = "#version 330 core\nvoid main() {}\n";
static const char *frag = "#version 330 core\n#define SCN_FRESNEL_EXACT 0\nvoid main() {}\n";

static void test_miss_then_put_then_held(void **state)
{
    (void)state;
    struct scn_program_share *share = scn_program_share_new();
    assert_non_null(share);
    struct scn_shared_program p;
    assert_int_equal(scn_program_share_take(share, vert, frag, &p), 0);
    struct scn_error err;
    struct scn_shared_program kept = {7, NULL};
    assert_int_equal(scn_program_share_put(share, vert, frag, &kept, &err), 0);
    assert_int_equal(scn_program_share_count(share), 1);
    /* Held by whoever put it: a second effect with the same sources in the
     * same scene must link its own. */
    assert_int_equal(scn_program_share_take(share, vert, frag, &p), 0);
    assert_true(scn_program_share_release(share, 7));
    assert_int_equal(scn_program_share_take(share, vert, frag, &p), 1);
    assert_int_equal(p.program, 7);
    scn_program_share_free(share, NULL, NULL);
}

static void test_one_byte_differs_misses(void **state)
{
    (void)state;
    struct scn_program_share *share = scn_program_share_new();
    struct scn_error err;
    struct scn_shared_program kept = {3, NULL}, p;
    assert_int_equal(scn_program_share_put(share, vert, frag, &kept, &err), 0);
    assert_true(scn_program_share_release(share, 3));
    const char *other = "#version 330 core\n#define SCN_FRESNEL_EXACT 1\nvoid main() {}\n";
    assert_int_equal(scn_program_share_take(share, vert, other, &p), 0);
    assert_int_equal(scn_program_share_take(share, other, frag, &p), 0);
    /* The stages are not interchangeable. */
    assert_int_equal(scn_program_share_take(share, frag, vert, &p), 0);
    assert_int_equal(scn_program_share_take(share, vert, frag, &p), 1);
    scn_program_share_free(share, NULL, NULL);
}

static void test_two_programs_same_sources(void **state)
{
    (void)state;
    struct scn_program_share *share = scn_program_share_new();
    struct scn_error err;
    struct scn_shared_program a = {1, NULL}, b = {2, NULL}, p, q;
    assert_int_equal(scn_program_share_put(share, vert, frag, &a, &err), 0);
    assert_int_equal(scn_program_share_put(share, vert, frag, &b, &err), 0);
    assert_true(scn_program_share_release(share, 1));
    assert_true(scn_program_share_release(share, 2));
    /* Two holders get two different programs, a third none. */
    assert_int_equal(scn_program_share_take(share, vert, frag, &p), 1);
    assert_int_equal(scn_program_share_take(share, vert, frag, &q), 1);
    assert_int_not_equal(p.program, q.program);
    assert_int_equal(scn_program_share_take(share, vert, frag, &p), 0);
    scn_program_share_free(share, NULL, NULL);
}

static void test_unknown_and_twice(void **state)
{
    (void)state;
    struct scn_program_share *share = scn_program_share_new();
    struct scn_error err;
    struct scn_shared_program a = {5, NULL}, zero = {0, NULL};
    /* Not the table's: the caller deletes it. */
    assert_false(scn_program_share_release(share, 5));
    assert_int_equal(scn_program_share_put(share, vert, frag, &a, &err), 0);
    assert_int_equal(scn_program_share_put(share, vert, "other", &a, &err), -1);
    assert_int_equal(scn_program_share_put(share, vert, frag, &zero, &err), -1);
    assert_int_equal(scn_program_share_count(share), 1);
    assert_false(scn_program_share_release(NULL, 5));
    scn_program_share_free(share, NULL, NULL);
}

static void count_deleted(const struct scn_shared_program *p, void *ctx)
{
    unsigned int *sum = ctx;
    *sum += p->program;
}

static void test_free_deletes_each_once(void **state)
{
    (void)state;
    struct scn_program_share *share = scn_program_share_new();
    struct scn_error err;
    struct scn_shared_program a = {1, NULL}, b = {10, NULL}, c = {100, NULL};
    assert_int_equal(scn_program_share_put(share, vert, frag, &a, &err), 0);
    assert_int_equal(scn_program_share_put(share, frag, vert, &b, &err), 0);
    assert_int_equal(scn_program_share_put(share, vert, vert, &c, &err), 0);
    assert_true(scn_program_share_release(share, 10));
    /* Held or not, every program the table keeps is deleted at the end. */
    unsigned int sum = 0;
    scn_program_share_free(share, count_deleted, &sum);
    assert_int_equal(sum, 111);
    scn_program_share_free(NULL, count_deleted, &sum);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_miss_then_put_then_held),
        cmocka_unit_test(test_one_byte_differs_misses),
        cmocka_unit_test(test_two_programs_same_sources),
        cmocka_unit_test(test_unknown_and_twice),
        cmocka_unit_test(test_free_deletes_each_once),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
