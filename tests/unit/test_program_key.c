/* test_program_key.c -- a program variant's key (core/gl/program_key.h):
 * equality and hash, the #defines each key stands for, and the cache
 * (core/gl/program_cache.h) holding one program per (effect, key). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "program_cache.h"
#include "program_key.h"

static const struct scn_program_key plain = {0, 0};
static const struct scn_program_key water = {SCN_PROGRAM_WATER_PER_PIXEL, 0};
static const struct scn_program_key sky = {0, 1u << 3};

static void test_equal_and_hash(void **state)
{
    (void)state;
    struct scn_program_key copy = plain;
    assert_true(scn_program_key_equal(&plain, &copy));
    assert_int_equal(scn_program_key_hash(&plain), scn_program_key_hash(&copy));
    /* A feature bit or an environment kind makes another program. */
    assert_false(scn_program_key_equal(&plain, &water));
    assert_false(scn_program_key_equal(&plain, &sky));
    assert_false(scn_program_key_equal(&water, &sky));
    assert_int_not_equal(scn_program_key_hash(&plain), scn_program_key_hash(&water));
    assert_int_not_equal(scn_program_key_hash(&plain), scn_program_key_hash(&sky));
    /* The two fields are not interchangeable. */
    struct scn_program_key a = {2, 4}, b = {4, 2};
    assert_false(scn_program_key_equal(&a, &b));
    assert_int_not_equal(scn_program_key_hash(&a), scn_program_key_hash(&b));
}

static void expect_defines(struct scn_program_key key, const char *expected)
{
    char *defines = NULL;
    struct scn_error err;
    assert_int_equal(scn_program_key_defines(&key, &defines, &err), 0);
    assert_non_null(defines);
    assert_string_equal(defines, expected);
    free(defines);
}

static void test_defines(void **state)
{
    (void)state;
    /* The plain program of an effect bound to no environment. */
    expect_defines(plain, "#define SCN_LIGHTING_PER_VERTEX 0\n"
                          "#define SCN_FRESNEL_EXACT 0\n"
                          "#define SCN_MAX_LIGHTS 8\n"
                          "#define SCN_SPHERE_IMPOSTOR 0\n"
                          "#define SCN_WATER_PER_PIXEL 0\n"
                          "#define SCN_ENV_KINDS 0\n");
    /* Quality switches, per-pixel water and two environment kinds. */
    struct scn_program_key k = {SCN_PROGRAM_LIGHTING_PER_VERTEX | SCN_PROGRAM_FRESNEL_EXACT |
                                    SCN_PROGRAM_WATER_PER_PIXEL,
                                (1u << 1) | (1u << 3)};
    expect_defines(k, "#define SCN_LIGHTING_PER_VERTEX 1\n"
                      "#define SCN_FRESNEL_EXACT 1\n"
                      "#define SCN_MAX_LIGHTS 8\n"
                      "#define SCN_SPHERE_IMPOSTOR 0\n"
                      "#define SCN_WATER_PER_PIXEL 1\n"
                      "#define SCN_ENV_KINDS 10\n");
    /* An impostor program says whether alpha is coverage... */
    k = (struct scn_program_key){SCN_PROGRAM_SPHERE_IMPOSTOR | SCN_PROGRAM_IMPOSTOR_COVERAGE,
                                 1u << 1};
    expect_defines(k, "#define SCN_LIGHTING_PER_VERTEX 0\n"
                      "#define SCN_FRESNEL_EXACT 0\n"
                      "#define SCN_MAX_LIGHTS 8\n"
                      "#define SCN_SPHERE_IMPOSTOR 1\n"
                      "#define SCN_IMPOSTOR_COVERAGE 1\n"
                      "#define SCN_WATER_PER_PIXEL 0\n"
                      "#define SCN_ENV_KINDS 2\n");
    k.features = SCN_PROGRAM_SPHERE_IMPOSTOR;
    expect_defines(k, "#define SCN_LIGHTING_PER_VERTEX 0\n"
                      "#define SCN_FRESNEL_EXACT 0\n"
                      "#define SCN_MAX_LIGHTS 8\n"
                      "#define SCN_SPHERE_IMPOSTOR 1\n"
                      "#define SCN_IMPOSTOR_COVERAGE 0\n"
                      "#define SCN_WATER_PER_PIXEL 0\n"
                      "#define SCN_ENV_KINDS 2\n");
    /* ...which no other program defines, and "every kind" is left to
     * common.glsl's default. */
    k = (struct scn_program_key){SCN_PROGRAM_IMPOSTOR_COVERAGE, SCN_PROGRAM_ENV_KINDS_ALL};
    expect_defines(k, "#define SCN_LIGHTING_PER_VERTEX 0\n"
                      "#define SCN_FRESNEL_EXACT 0\n"
                      "#define SCN_MAX_LIGHTS 8\n"
                      "#define SCN_SPHERE_IMPOSTOR 0\n"
                      "#define SCN_WATER_PER_PIXEL 0\n");
}

/* A stand-in for the renderer's compile: counts the programs it makes. */
struct compiler {
    struct scn_program_cache cache;
    int compiles, freed;
};

static int *program_for(struct compiler *c, int effect, const struct scn_program_key *key)
{
    int *program = scn_program_cache_find(&c->cache, effect, key);
    if (program)
        return program;
    program = malloc(sizeof *program);
    assert_non_null(program);
    *program = ++c->compiles;
    struct scn_error err;
    assert_int_equal(scn_program_cache_add(&c->cache, effect, key, program, &err), 0);
    return program;
}

static void free_program(const struct scn_program_entry *entry, void *ctx)
{
    ((struct compiler *)ctx)->freed++;
    free(entry->value);
}

static void test_cache_one_program_per_key(void **state)
{
    (void)state;
    struct compiler c = {{NULL, 0, 0}, 0, 0};
    int *first = program_for(&c, 0, &plain);
    int *with_water = program_for(&c, 0, &water);
    assert_ptr_not_equal(first, with_water);
    /* Asking again, with an equal key built anew, compiles nothing. */
    struct scn_program_key again = {0, 0};
    assert_ptr_equal(program_for(&c, 0, &again), first);
    assert_ptr_equal(program_for(&c, 0, &water), with_water);
    assert_int_equal(c.compiles, 2);
    /* The same key of another effect is another program. */
    int *other_effect = program_for(&c, 1, &plain);
    assert_ptr_not_equal(other_effect, first);
    assert_int_equal(c.compiles, 3);
    for (int i = 0; i < 20; i++)
        program_for(&c, i % 2, (i % 3) ? &plain : &water);
    assert_int_equal(c.compiles, 4); /* only (1, water) was new */
    assert_int_equal(c.cache.count, 4);

    /* A key stored twice is refused and leaves the cache as it was. */
    struct scn_error err;
    int dummy = 0;
    assert_int_equal(scn_program_cache_add(&c.cache, 0, &plain, &dummy, &err), -1);
    assert_non_null(strstr(err.message, "stored twice"));
    assert_int_equal(c.cache.count, 4);
    assert_null(scn_program_cache_find(&c.cache, 2, &plain));
    assert_null(scn_program_cache_find(&c.cache, 0, &sky));

    scn_program_cache_clear(&c.cache, free_program, &c);
    assert_int_equal(c.freed, 4);
    assert_int_equal(c.cache.count, 0);
    assert_null(scn_program_cache_find(&c.cache, 0, &plain));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_equal_and_hash),
        cmocka_unit_test(test_defines),
        cmocka_unit_test(test_cache_one_program_per_key),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
