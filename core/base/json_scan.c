/* json_scan.c -- the bounded JSON scanner (json_scan.h): a state machine
 * over the text with an explicit stack, so that the depth of the input
 * never becomes the depth of our own call stack. */
#include "json_scan.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* What may come next. */
enum state {
    S_VALUE,        /* a value (at the root, after ':' or after ',' in an array) */
    S_ARRAY_FIRST,  /* after '[': a value or ']' */
    S_OBJECT_FIRST, /* after '{': a name or '}' */
    S_NAME,         /* after ',' in an object */
    S_COLON,        /* after a name */
    S_AFTER,        /* after a value: ',' or the closing bracket, or the end */
};

static int fault_at(struct scn_json_fault *f, size_t at, const char *what)
{
    f->at = at;
    snprintf(f->what, sizeof f->what, "%s", what);
    return -1;
}

static bool is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

static int hex(char c)
{
    return c >= '0' && c <= '9' ? c - '0'
           : c >= 'a' && c <= 'f' ? c - 'a' + 10
           : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                  : -1;
}

/* The string starting at text[i] == '"': its size with both quotes, or 0
 * with *fault filled. A NUL ends the text (see scn_json_scan). */
static size_t scan_string(const char *text, size_t len, size_t i, struct scn_json_fault *fault)
{
    size_t start = i++;
    while (i < len && text[i] != '\0') {
        unsigned char c = (unsigned char)text[i];
        if (c == '"')
            return i + 1 - start;
        if (c < 0x20) {
            fault_at(fault, i, "a control character inside a string (escape it)");
            return 0;
        }
        if (c == '\\') {
            if (i + 1 >= len) {
                break;
            }
            char e = text[i + 1];
            if (e == 'u') {
                for (int k = 2; k < 6; k++)
                    if (i + (size_t)k >= len || hex(text[i + (size_t)k]) < 0) {
                        fault_at(fault, i, "\\u needs four hexadecimal digits");
                        return 0;
                    }
                i += 6;
                continue;
            }
            if (!strchr("\"\\/bfnrt", e) || e == '\0') {
                fault_at(fault, i, "an unknown escape in a string");
                return 0;
            }
            i += 2;
            continue;
        }
        i++;
    }
    fault_at(fault, start, "a string that does not end");
    return 0;
}

static bool digit(const char *text, size_t len, size_t i)
{
    return i < len && text[i] >= '0' && text[i] <= '9';
}

/* RFC 8259 §6: -? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)? */
static size_t scan_number(const char *text, size_t len, size_t i, struct scn_json_fault *fault)
{
    size_t start = i;
    if (text[i] == '-')
        i++;
    if (!digit(text, len, i)) {
        fault_at(fault, start, "a number needs a digit");
        return 0;
    }
    if (text[i] == '0')
        i++;
    else
        while (digit(text, len, i))
            i++;
    if (i < len && text[i] == '.') {
        i++;
        if (!digit(text, len, i)) {
            fault_at(fault, start, "a number needs a digit after '.'");
            return 0;
        }
        while (digit(text, len, i))
            i++;
    }
    if (i < len && (text[i] == 'e' || text[i] == 'E')) {
        i++;
        if (i < len && (text[i] == '+' || text[i] == '-'))
            i++;
        if (!digit(text, len, i)) {
            fault_at(fault, start, "a number needs a digit in its exponent");
            return 0;
        }
        while (digit(text, len, i))
            i++;
    }
    return i - start;
}

static size_t scan_literal(const char *text, size_t len, size_t i)
{
    static const char *const words[] = {"true", "false", "null"};
    for (int w = 0; w < 3; w++) {
        size_t n = strlen(words[w]);
        if (len - i >= n && memcmp(text + i, words[w], n) == 0)
            return n;
    }
    return 0;
}

int scn_json_scan(const char *text, size_t len, int max_depth, scn_json_visit visit, void *user,
                  struct scn_json_fault *fault)
{
    if (max_depth < 1)
        max_depth = 1;
    struct scn_json_frame *frames = malloc((size_t)max_depth * sizeof *frames);
    if (!frames)
        return fault_at(fault, 0, "out of memory");
    int depth = 0, rc = 0;
    enum state state = S_VALUE;
    size_t i = 0;
    for (;;) {
        while (i < len && is_space(text[i]))
            i++;
        bool end = i >= len || text[i] == '\0';
        if (state == S_AFTER && depth == 0) {
            /* The root is complete: only the end may follow. */
            if (!end)
                rc = fault_at(fault, i, "more text after the value");
            break;
        }
        if (end) {
            rc = fault_at(fault, i, "the text ends before the value is complete");
            break;
        }
        char c = text[i];
        struct scn_json_frame *top = depth > 0 ? &frames[depth - 1] : NULL;
        if ((state == S_ARRAY_FIRST && c == ']') || (state == S_OBJECT_FIRST && c == '}') ||
            (state == S_AFTER && c == (top->object ? '}' : ']'))) {
            depth--;
            struct scn_json_value v = {SCN_JSON_END, i, 1, depth, frames};
            if ((rc = visit(&v, user)) != 0)
                break;
            i++;
            state = S_AFTER;
            continue;
        }
        if (state == S_AFTER) {
            if (c != ',') {
                rc = fault_at(fault, i, top->object ? "expected ',' or '}'" : "expected ',' or ']'");
                break;
            }
            top->index++;
            i++;
            state = top->object ? S_NAME : S_VALUE;
            continue;
        }
        if (state == S_OBJECT_FIRST || state == S_NAME) {
            if (c != '"') {
                rc = fault_at(fault, i, "expected a member name in double quotes");
                break;
            }
            size_t n = scan_string(text, len, i, fault);
            if (n == 0) {
                rc = -1;
                break;
            }
            top->key_at = i;
            top->key_size = n;
            top->key_long = !scn_json_decode_string(text, i, n, top->key, sizeof top->key,
                                                    &top->key_len);
            i += n;
            state = S_COLON;
            continue;
        }
        if (state == S_COLON) {
            if (c != ':') {
                rc = fault_at(fault, i, "expected ':' after a member name");
                break;
            }
            i++;
            state = S_VALUE;
            continue;
        }
        /* S_VALUE or S_ARRAY_FIRST: a value. */
        struct scn_json_value v = {SCN_JSON_LITERAL, i, 0, depth, frames};
        if (c == '{' || c == '[') {
            if (depth >= max_depth) {
                char what[120];
                snprintf(what, sizeof what, "nested deeper than %d levels", max_depth);
                rc = fault_at(fault, i, what);
                break;
            }
            v.token = c == '{' ? SCN_JSON_OBJECT : SCN_JSON_ARRAY;
            v.size = 1;
            if ((rc = visit(&v, user)) != 0)
                break;
            struct scn_json_frame *f = &frames[depth++];
            memset(f, 0, sizeof *f);
            f->object = c == '{';
            i++;
            state = c == '{' ? S_OBJECT_FIRST : S_ARRAY_FIRST;
            continue;
        }
        if (c == '"') {
            v.token = SCN_JSON_STRING;
            v.size = scan_string(text, len, i, fault);
        } else if (c == '-' || (c >= '0' && c <= '9')) {
            v.token = SCN_JSON_NUMBER;
            v.size = scan_number(text, len, i, fault);
        } else {
            v.size = scan_literal(text, len, i);
            if (v.size == 0)
                fault_at(fault, i, "expected a value");
        }
        if (v.size == 0) {
            rc = -1;
            break;
        }
        if ((rc = visit(&v, user)) != 0)
            break;
        i += v.size;
        state = S_AFTER;
    }
    free(frames);
    return rc;
}

static size_t utf8(uint32_t cp, char out[4])
{
    if (cp < 0x80) {
        out[0] = (char)cp;
        return 1;
    }
    if (cp < 0x800) {
        out[0] = (char)(0xC0 | cp >> 6);
        out[1] = (char)(0x80 | (cp & 0x3F));
        return 2;
    }
    if (cp < 0x10000) {
        out[0] = (char)(0xE0 | cp >> 12);
        out[1] = (char)(0x80 | (cp >> 6 & 0x3F));
        out[2] = (char)(0x80 | (cp & 0x3F));
        return 3;
    }
    out[0] = (char)(0xF0 | cp >> 18);
    out[1] = (char)(0x80 | (cp >> 12 & 0x3F));
    out[2] = (char)(0x80 | (cp >> 6 & 0x3F));
    out[3] = (char)(0x80 | (cp & 0x3F));
    return 4;
}

static uint32_t hex4(const char *p)
{
    return (uint32_t)(hex(p[0]) << 12 | hex(p[1]) << 8 | hex(p[2]) << 4 | hex(p[3]));
}

bool scn_json_decode_string(const char *text, size_t at, size_t size, char *out,
                            size_t out_size, size_t *out_len)
{
    size_t n = 0, end = at + size - 1; /* the closing quote */
    bool fits = true;
    for (size_t i = at + 1; i < end;) {
        char piece[4];
        size_t k = 1;
        if (text[i] != '\\') {
            piece[0] = text[i++];
        } else if (text[i + 1] != 'u') {
            static const char from[] = "\"\\/bfnrt", to[] = "\"\\/\b\f\n\r\t";
            piece[0] = to[strchr(from, text[i + 1]) - from];
            i += 2;
        } else {
            uint32_t cp = hex4(text + i + 2);
            i += 6;
            /* A surrogate pair is one code point. */
            if (cp >= 0xD800 && cp < 0xDC00 && i + 6 <= end && text[i] == '\\' &&
                text[i + 1] == 'u') {
                uint32_t lo = hex4(text + i + 2);
                if (lo >= 0xDC00 && lo < 0xE000) {
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                    i += 6;
                }
            }
            k = utf8(cp, piece);
        }
        if (n + k >= out_size) {
            fits = false;
            break;
        }
        memcpy(out + n, piece, k);
        n += k;
    }
    if (out_size > 0)
        out[n < out_size ? n : out_size - 1] = '\0';
    if (out_len)
        *out_len = n;
    return fits;
}

bool scn_json_uint(const char *text, size_t at, size_t size, uint64_t *out)
{
    uint64_t v = 0;
    if (size == 0)
        return false;
    for (size_t i = at; i < at + size; i++) {
        if (text[i] < '0' || text[i] > '9')
            return false;
        unsigned d = (unsigned)(text[i] - '0');
        if (v > (UINT64_MAX - d) / 10)
            return false;
        v = v * 10 + d;
    }
    *out = v;
    return true;
}

void scn_json_line_col(const char *text, size_t len, size_t at, unsigned long *line,
                       unsigned long *col)
{
    unsigned long l = 1;
    size_t start = 0;
    for (size_t i = 0; i < at && i < len; i++)
        if (text[i] == '\n') {
            l++;
            start = i + 1;
        }
    *line = l;
    *col = (unsigned long)(at - start) + 1;
}
