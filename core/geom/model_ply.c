/* model_ply.c -- a strict check of a PLY file's header before Assimp reads
 * it (model.h).
 *
 * Assimp 5.2's PLY reader loops forever on some malformed headers (found by
 * tests/fuzz/fuzz_model.c: an "element" line of NUL bytes keeps it seeking
 * and reading without end), so a header that is not exactly the grammar of
 * the PLY format (Turk's 1994 description, as every exporter writes it) is
 * refused here in one line with its line number:
 *
 *   ply
 *   format ascii|binary_little_endian|binary_big_endian 1.0
 *   { comment ... | obj_info ... | element NAME COUNT
 *     | property TYPE NAME | property list TYPE TYPE NAME }
 *   end_header
 */
#include "model.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "file_read.h"

/* Longer headers are refused: real ones are a few hundred bytes. */
#define MAX_HEADER 65536

static bool is_type(const char *t)
{
    static const char *const types[] = {"char", "uchar", "short", "ushort", "int", "uint",
                                        "float", "double", "int8", "uint8", "int16",
                                        "uint16", "int32", "uint32", "float32", "float64",
                                        NULL};
    for (int i = 0; types[i]; i++)
        if (strcmp(t, types[i]) == 0)
            return true;
    return false;
}

static bool is_name(const char *s)
{
    if (!*s)
        return false;
    for (; *s; s++)
        if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') ||
              *s == '_' || *s == '-' || *s == '.'))
            return false;
    return true;
}

static bool is_count(const char *s)
{
    if (!*s || strlen(s) > 10)
        return false;
    for (const char *p = s; *p; p++)
        if (*p < '0' || *p > '9')
            return false;
    return strtoul(s, NULL, 10) <= 2147483647ul;
}

static unsigned type_size(const char *t)
{
    static const char *const one[] = {"char", "uchar", "int8", "uint8", NULL};
    static const char *const two[] = {"short", "ushort", "int16", "uint16", NULL};
    for (int i = 0; one[i]; i++)
        if (strcmp(t, one[i]) == 0)
            return 1;
    for (int i = 0; two[i]; i++)
        if (strcmp(t, two[i]) == 0)
            return 2;
    return strcmp(t, "double") == 0 || strcmp(t, "float64") == 0 ? 8 : 4;
}

/* The bytes the elements need at the least, against those after the
 * header: Assimp 5.2 believes an element's count (a 9-line ASCII header
 * saying 2 000 000 000 vertices took 23 GB and was still reading after
 * 10 minutes; the same in binary 1 GB in 7 s), so a count the file cannot
 * hold is refused with its line. An instance takes at least its
 * properties' sizes in binary (a list: its count), at least two bytes a
 * property in ASCII (a digit and a separator). */
struct ply_sizes {
    bool binary;
    unsigned long long count, least, total; /* the element being read; all so far */
    int line;
    char name[64];
    unsigned long long body; /* bytes after the header */
};

/* The element being read counted in; -1 with *why when it cannot fit. */
static int finish_element(struct ply_sizes *z, const char **why, int *line)
{
    static char message[200];
    unsigned long long need =
        z->least && z->count > ULLONG_MAX / z->least ? ULLONG_MAX : z->count * z->least;
    z->total = need > ULLONG_MAX - z->total ? ULLONG_MAX : z->total + need;
    if (z->total > z->body) {
        snprintf(message, sizeof message, "element %s %llu needs at least %llu bytes, the file "
                 "has %llu after its header", z->name, z->count, z->total, z->body);
        *why = message;
        *line = z->line;
        return -1;
    }
    z->count = z->least = 0;
    return 0;
}

/* One header line (after the first two), split into at most 5 words.
 * Returns 1 for end_header, 0 for a good line, -1 for a bad one. */
static int check_line(char *line, bool *in_element, struct ply_sizes *z, int line_no,
                      const char **why, int *bad_line)
{
    char *w[6] = {0};
    int n = 0;
    for (char *tok = strtok(line, " \t"); tok && n < 6; tok = strtok(NULL, " \t"))
        w[n++] = tok;
    *why = "not a PLY header line";
    if (n == 0)
        return -1;
    if (strcmp(w[0], "comment") == 0 || strcmp(w[0], "obj_info") == 0)
        return 0;
    if (strcmp(w[0], "end_header") == 0) {
        if (n != 1)
            return -1;
        return *in_element && finish_element(z, why, bad_line) < 0 ? -1 : 1;
    }
    if (strcmp(w[0], "element") == 0) {
        *why = "expected 'element NAME COUNT'";
        if (n != 3 || !is_name(w[1]) || !is_count(w[2]))
            return -1;
        if (*in_element && finish_element(z, why, bad_line) < 0)
            return -1;
        *in_element = true;
        z->count = strtoull(w[2], NULL, 10);
        z->least = 0;
        z->line = line_no;
        snprintf(z->name, sizeof z->name, "%s", w[1]);
        return 0;
    }
    if (strcmp(w[0], "property") == 0) {
        *why = "a property before any element";
        if (!*in_element)
            return -1;
        *why = "expected 'property TYPE NAME' or 'property list TYPE TYPE NAME'";
        if (n == 3 && is_type(w[1]) && is_name(w[2])) {
            z->least += z->binary ? type_size(w[1]) : 2;
            return 0;
        }
        if (n == 5 && strcmp(w[1], "list") == 0 && is_type(w[2]) && is_type(w[3]) &&
            is_name(w[4])) {
            z->least += z->binary ? type_size(w[2]) : 2;
            return 0;
        }
        return -1;
    }
    return -1;
}

int scn_model_check_ply_header(const char *path, struct scn_error *err)
{
    FILE *f = scn_file_open_regular(path, err);
    if (!f)
        return -1;
    char *buf = malloc(MAX_HEADER + 1);
    if (!buf) {
        fclose(f);
        return scn_fail(err, "out of memory");
    }
    size_t size = fread(buf, 1, MAX_HEADER, f);
    struct stat st;
    unsigned long long file_size = fstat(fileno(f), &st) == 0 ? (unsigned long long)st.st_size
                                                              : ULLONG_MAX;
    fclose(f);
    struct ply_sizes z = {0};
    /* The bytes after the header: after the line that starts with
     * end_header (the grammar below ends the header at that line). */
    buf[size] = '\0';
    const char *end = strstr(buf, "\nend_header");
    const char *after = end ? strchr(end + 1, '\n') : NULL;
    z.body = after && file_size != ULLONG_MAX ? file_size - (unsigned long long)(after + 1 - buf)
                                             : ULLONG_MAX;
    buf[size] = '\0';
    int line_no = 0, rc = -1;
    bool in_element = false;
    const char *why = "";
    for (char *p = buf;; ) {
        char *nl = memchr(p, '\n', size - (size_t)(p - buf));
        line_no++;
        if (!nl) {
            scn_fail(err, "%s: a PLY header without 'end_header' in its first %d bytes", path,
                     MAX_HEADER);
            break;
        }
        size_t len = (size_t)(nl - p);
        if (len > 0 && p[len - 1] == '\r')
            len--;
        bool control = false;
        for (size_t i = 0; i < len; i++)
            control = control || ((unsigned char)p[i] < 0x20 && p[i] != '\t');
        if (control) {
            scn_fail(err, "%s:%d: a control character or NUL in the PLY header", path, line_no);
            break;
        }
        p[len] = '\0';
        if (line_no == 1 && strcmp(p, "ply") != 0) {
            scn_fail(err, "%s:1: not a PLY file (expected 'ply')", path);
            break;
        }
        if (line_no == 2)
            z.binary = strcmp(p, "format ascii 1.0") != 0;
        if (line_no == 2 && strcmp(p, "format ascii 1.0") != 0 &&
            strcmp(p, "format binary_little_endian 1.0") != 0 &&
            strcmp(p, "format binary_big_endian 1.0") != 0) {
            scn_fail(err, "%s:2: expected 'format ascii|binary_little_endian|binary_big_endian "
                     "1.0'", path);
            break;
        }
        if (line_no > 2) {
            int bad_line = line_no;
            int r = check_line(p, &in_element, &z, line_no, &why, &bad_line);
            if (r < 0) {
                scn_fail(err, "%s:%d: %s", path, bad_line, why);
                break;
            }
            if (r == 1) {
                rc = 0;
                break;
            }
        }
        p = nl + 1;
    }
    free(buf);
    return rc;
}
