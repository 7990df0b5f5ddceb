/* utf8.c -- UTF-8 validity and printable text (utf8.h). */
#include "utf8.h"

size_t scn_utf8_length(const unsigned char *s, size_t n)
{
    if (s[0] < 0x80)
        return 1;
    size_t len;
    unsigned int cp, min;
    if ((s[0] & 0xE0) == 0xC0) {
        len = 2, cp = s[0] & 0x1F, min = 0x80;
    } else if ((s[0] & 0xF0) == 0xE0) {
        len = 3, cp = s[0] & 0x0F, min = 0x800;
    } else if ((s[0] & 0xF8) == 0xF0) {
        len = 4, cp = s[0] & 0x07, min = 0x10000;
    } else {
        return 0;
    }
    if (len > n)
        return 0;
    for (size_t i = 1; i < len; i++) {
        if ((s[i] & 0xC0) != 0x80)
            return 0;
        cp = (cp << 6) | (s[i] & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return 0;
    return len;
}

size_t scn_utf8_invalid_at(const char *text, size_t len)
{
    const unsigned char *s = (const unsigned char *)text;
    size_t i = 0;
    while (i < len) {
        size_t n = scn_utf8_length(s + i, len - i);
        if (n == 0)
            return i;
        i += n;
    }
    return len;
}

void scn_utf8_printable(char *text, int keep_newlines)
{
    unsigned char *s = (unsigned char *)text;
    size_t len = 0;
    while (s[len])
        len++;
    size_t in = 0, out = 0;
    while (in < len) {
        size_t n = scn_utf8_length(s + in, len - in);
        int control = n == 0 || (n == 1 && (s[in] < 0x20 || s[in] == 0x7f) &&
                                 !(keep_newlines && s[in] == '\n')) ||
                      (n == 2 && s[in] == 0xC2 && s[in + 1] < 0xA0);
        if (control) {
            s[out++] = '?';
            in += n ? n : 1;
        } else {
            for (size_t k = 0; k < n; k++)
                s[out++] = s[in++];
        }
    }
    s[out] = '\0';
}
