/* test_utf8.c -- core/base/utf8.c: where text stops being UTF-8 (the parser's
 * check of a scene file and of a --set key), and the printable form every
 * message quotes text in: C0, DEL and C1 controls, and bytes that are not
 * UTF-8, each one '?'; every other character kept as it was. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "utf8.h"

static void test_invalid_at(void **state)
{
    (void)state;
    assert_int_equal(scn_utf8_invalid_at("abc", 3), 3);
    assert_int_equal(scn_utf8_invalid_at("caf\xc3\xa9", 5), 5);
    assert_int_equal(scn_utf8_invalid_at("a\xff", 2), 1);
    assert_int_equal(scn_utf8_invalid_at("a\xc3", 2), 1);             /* cut short */
    assert_int_equal(scn_utf8_invalid_at("\xc0\x80", 2), 0);          /* overlong NUL */
    assert_int_equal(scn_utf8_invalid_at("\xed\xa0\x80", 3), 0);      /* a surrogate */
    assert_int_equal(scn_utf8_invalid_at("\xf4\x90\x80\x80", 4), 0);  /* past U+10FFFF */
    assert_int_equal(scn_utf8_invalid_at("\xf0\x9f\x98\x80", 4), 4);  /* U+1F600 */
}

/* What scn_utf8_printable makes of `in`. */
static void expect_printable(const char *in, int keep_newlines, const char *want)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%s", in);
    scn_utf8_printable(buf, keep_newlines);
    assert_string_equal(buf, want);
}

static void test_printable(void **state)
{
    (void)state;
    expect_printable("plain text", 0, "plain text");
    expect_printable("caf\xc3\xa9 \xe2\x82\xac", 0, "caf\xc3\xa9 \xe2\x82\xac"); /* é, € kept */
    expect_printable("a\nb\tc\rd\x1b[2J\x7f", 0, "a?b?c?d?[2J?");                /* C0, DEL */
    expect_printable("a\nb", 1, "a\nb");
    expect_printable("a\rb", 1, "a?b");
    /* C1 as UTF-8, U+0080..U+009F: one '?' each (U+009B is a CSI). */
    expect_printable("x\xc2\x9b" "1m\xc2\x80\xc2\x9fy", 0, "x?1m??y");
    expect_printable("\xc2\xa0", 0, "\xc2\xa0"); /* U+00A0, the first past C1 */
    /* Not UTF-8: a lone 0x9b (C1 to an 8-bit terminal), a cut sequence. */
    expect_printable("a\x9b" "b\xff", 0, "a?b?");
    expect_printable("ab\xe2\x82", 0, "ab??");
    expect_printable("", 0, "");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_invalid_at),
        cmocka_unit_test(test_printable),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
