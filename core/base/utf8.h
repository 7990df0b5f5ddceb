/* utf8.h -- UTF-8 text: where it stops being valid, and making a line that
 * quotes untrusted text (a file name, a scene string, a command-line
 * argument, a library's message) safe to print on a terminal.
 *
 * One rule for every message: the scene parser refuses a file that is not
 * UTF-8 with the same check that refuses such a --set key, and every
 * control character a message quotes -- C0 and DEL, and C1 (U+0080 to
 * U+009F: U+009B is a CSI to a terminal, as ESC [ is) -- is shown as '?'. */
#ifndef SCN_UTF8_H
#define SCN_UTF8_H

#include <stddef.h>

/* The length of the valid UTF-8 sequence at s (at most n bytes, n >= 1),
 * or 0. Overlong forms, surrogates and code points past U+10FFFF are
 * invalid. */
size_t scn_utf8_length(const unsigned char *s, size_t n);

/* Where the text stops being UTF-8, or len if it never does. */
size_t scn_utf8_invalid_at(const char *text, size_t len);

/* The NUL-terminated text made printable in place: each control character
 * (C0, DEL, C1) becomes one '?', and so does each byte that is not part of
 * a valid UTF-8 sequence (to a terminal in an 8-bit locale, a lone 0x9b is
 * the C1 CSI itself). A '\n' goes too unless keep_newlines. The text can
 * only get shorter. */
void scn_utf8_printable(char *text, int keep_newlines);

#endif /* SCN_UTF8_H */
