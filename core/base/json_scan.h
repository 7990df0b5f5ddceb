/* json_scan.h -- a bounded, non-recursive JSON scanner (RFC 8259), for
 * looking at untrusted JSON before a library that recurses on it does.
 *
 * Assimp's glTF reader (rapidjson) and its importer recurse once per level
 * of nesting, so a 400 KB file of 200 000 nested arrays overflows the
 * stack. This scanner keeps its own stack of at most max_depth frames
 * (allocated once), refuses deeper nesting with the byte offset where it
 * starts, and hands every value to a callback together with the path of
 * containers that hold it. It checks the grammar (strings, escapes,
 * numbers, literals, one root value) and keeps nothing of the text: the
 * caller picks what it needs.
 */
#ifndef SCN_JSON_SCAN_H
#define SCN_JSON_SCAN_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Member names longer than this (decoded) are kept truncated, marked long:
 * such a name matches no name a caller looks for. */
#define SCN_JSON_KEY_MAX 47

enum scn_json_token {
    SCN_JSON_OBJECT, /* '{': the frames that follow are inside it */
    SCN_JSON_ARRAY,  /* '[' */
    SCN_JSON_END,    /* the '}' or ']' closing the container at this depth */
    SCN_JSON_STRING,
    SCN_JSON_NUMBER,
    SCN_JSON_LITERAL /* true, false, null */
};

/* One open container. For an object, key is the name of the member being
 * read (decoded from its escapes), index how many members came before it;
 * for an array, index is the element's. */
struct scn_json_frame {
    bool object;
    bool key_long;
    uint64_t index;
    char key[SCN_JSON_KEY_MAX + 1];
    size_t key_len;
    size_t key_at, key_size; /* the name's raw token, quotes included */
};

struct scn_json_value {
    enum scn_json_token token;
    size_t at, size; /* the token in the text (a container: its bracket) */
    int depth;       /* containers around the value */
    const struct scn_json_frame *frames; /* [0, depth), outermost first */
};

/* Returns 0 to go on, anything else to stop the scan with that value. */
typedef int (*scn_json_visit)(const struct scn_json_value *v, void *user);

struct scn_json_fault {
    size_t at; /* byte offset in the text */
    char what[120];
};

/* Scan text[0, len): one JSON value (optionally followed by whitespace,
 * and ended early by a NUL byte, as a reader that NUL-terminates its buffer
 * sees it). Containers may nest max_depth deep (>= 1). Returns 0, -1 with
 * *fault filled (bad syntax, too deep, out of memory), or the callback's
 * non-zero value. */
int scn_json_scan(const char *text, size_t len, int max_depth, scn_json_visit visit, void *user,
                  struct scn_json_fault *fault);

/* The string token text[at, at + size) (quotes included, as the scanner
 * checked it) decoded into out (NUL-terminated); false when it did not
 * fit (out then holds the start). */
bool scn_json_decode_string(const char *text, size_t at, size_t size, char *out,
                            size_t out_size, size_t *out_len);

/* The number token as a non-negative integer: true only for a plain
 * integer literal (no sign, fraction or exponent) of at most 2^64 - 1,
 * the numbers a reader's "is an unsigned integer" test accepts. */
bool scn_json_uint(const char *text, size_t at, size_t size, uint64_t *out);

/* 1-based line and column (in bytes) of offset `at`. */
void scn_json_line_col(const char *text, size_t len, size_t at, unsigned long *line,
                       unsigned long *col);

#endif /* SCN_JSON_SCAN_H */
