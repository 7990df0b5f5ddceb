/* shader_source.c -- a stage's GLSL source put together from an effect's
 * files (#include, #line, the core's prelude and defines), and a driver's
 * log mapped back to those files. No GL here, so it is unit-tested alone. */
#include "shader_source.h"

#include "file_read.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define MAX_SOURCE (4u << 20)
#define MAX_INCLUDE_DEPTH 8
/* Mesa (22.3) ignores the source-string number N of `#line L N` and prints
 * 0 for every file, so the file is encoded in the line number as well: line
 * L of file i is numbered (i + 1) * LINE_STRIDE + L. A file holds at most
 * 1 MiB, so fewer than LINE_STRIDE lines; 32 files stay far below INT_MAX. */
#define LINE_STRIDE (1 << 21)


/* A growing output buffer. */
struct buffer {
    char *data;
    size_t length, capacity;
    int failed;
};

static void buffer_append(struct buffer *b, const char *s, size_t n)
{
    if (b->failed)
        return;
    if (b->length + n + 1 > MAX_SOURCE) {
        b->failed = 1;
        return;
    }
    if (b->length + n + 1 > b->capacity) {
        size_t cap = b->capacity ? b->capacity * 2 : 8192;
        while (cap < b->length + n + 1)
            cap *= 2;
        char *d = realloc(b->data, cap);
        if (!d) {
            b->failed = 1;
            return;
        }
        b->data = d;
        b->capacity = cap;
    }
    memcpy(b->data + b->length, s, n);
    b->length += n;
    b->data[b->length] = '\0';
}

static void buffer_printf(struct buffer *b, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void buffer_printf(struct buffer *b, const char *fmt, ...)
{
    char tmp[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    if (n > 0)
        buffer_append(b, tmp, (size_t)n < sizeof tmp ? (size_t)n : sizeof tmp - 1);
}

static int files_add(struct scn_shader_files *files, const char *path)
{
    for (int i = 0; i < files->count; i++)
        if (strcmp(files->paths[i], path) == 0)
            return i;
    if (files->count >= SCN_SHADER_MAX_FILES)
        return -1;
    char *copy = strdup(path);
    if (!copy)
        return -1;
    struct stat st;
    memset(&files->mtimes[files->count], 0, sizeof files->mtimes[0]);
    if (stat(path, &st) == 0)
        files->mtimes[files->count] = st.st_mtim;
    files->paths[files->count] = copy;
    return files->count++;
}

/* `#include "name"` -> the name, or NULL when the line is no include. */
static int parse_include(const char *line, size_t n, char *name, size_t name_size)
{
    size_t i = 0;
    while (i < n && (line[i] == ' ' || line[i] == '\t'))
        i++;
    if (n - i < 8 || strncmp(line + i, "#include", 8) != 0)
        return 0;
    i += 8;
    while (i < n && (line[i] == ' ' || line[i] == '\t'))
        i++;
    if (i >= n || line[i] != '"')
        return -1;
    size_t start = ++i;
    while (i < n && line[i] != '"')
        i++;
    if (i >= n || i - start == 0 || i - start >= name_size)
        return -1;
    memcpy(name, line + start, i - start);
    name[i - start] = '\0';
    if (strchr(name, '/') || name[0] == '.')
        return -1;
    return 1;
}

static int is_version_line(const char *line, size_t n)
{
    size_t i = 0;
    while (i < n && (line[i] == ' ' || line[i] == '\t'))
        i++;
    return n - i >= 8 && strncmp(line + i, "#version", 8) == 0;
}

static int append_file(struct buffer *out, const char *path, const char *effect_dir,
                       const char *snippet_dir, struct scn_shader_files *files, int depth,
                       unsigned *included, struct scn_error *err)
{
    if (depth > MAX_INCLUDE_DEPTH)
        return scn_fail(err, "%s: #include nested deeper than %d", path, MAX_INCLUDE_DEPTH);
    int id = files_add(files, path);
    if (id < 0)
        return scn_fail(err, "%s: too many shader files", path);
    /* Each file is pasted at most once per stage (like #pragma once), so
     * snippets may include what they need without guards. */
    if (*included & (1u << id))
        return 0;
    *included |= 1u << id;
    char *text = scn_read_text_file(path, NULL, err);
    if (!text)
        return -1;
    /* #line L N: GLSL's source-string number N names the file in the
     * driver's log, so errors map back to it. */
    buffer_printf(out, "#line %d %d\n", (id + 1) * LINE_STRIDE + 1, id);
    int line_no = 0;
    const char *p = text;
    int rc = 0;
    while (*p && rc == 0) {
        const char *end = strchr(p, '\n');
        size_t n = end ? (size_t)(end - p) : strlen(p);
        line_no++;
        char name[256];
        int inc = parse_include(p, n, name, sizeof name);
        if (inc < 0) {
            rc = scn_fail(err, "%s:%d:1: error: malformed #include (expected #include "
                          "\"file.glsl\", a plain file name)", path, line_no);
        } else if (inc > 0) {
            char inc_path[4096];
            struct stat st;
            snprintf(inc_path, sizeof inc_path, "%s/%s", effect_dir, name);
            if (stat(inc_path, &st) != 0 && snippet_dir)
                snprintf(inc_path, sizeof inc_path, "%s/%s", snippet_dir, name);
            if (stat(inc_path, &st) != 0) {
                rc = scn_fail(err, "%s:%d:1: error: #include \"%s\": not found in %s or %s",
                              path, line_no, name, effect_dir, snippet_dir ? snippet_dir : "-");
            } else {
                rc = append_file(out, inc_path, effect_dir, snippet_dir, files, depth + 1, included,
                                 err);
                buffer_printf(out, "#line %d %d\n", (id + 1) * LINE_STRIDE + line_no + 1, id);
            }
        } else if (is_version_line(p, n)) {
            buffer_append(out, "\n", 1);
        } else {
            buffer_append(out, p, n);
            buffer_append(out, "\n", 1);
        }
        p = end ? end + 1 : p + n;
    }
    free(text);
    if (rc == 0 && out->failed)
        rc = scn_fail(err, "%s: shader source too large", path);
    return rc;
}

/* Turn the first error of a driver log into "file:line:col: error: text".
 * Mesa writes "N:L(C): error: ..." and NVIDIA "N(L) : error ...", N being
 * the source-string number set by #line (always 0 with Mesa) and L the line
 * number that encodes the file (LINE_STRIDE). */
void scn_shader_map_log(const char *log, const struct scn_shader_files *files,
                        struct scn_error *err)
{
    const char *line = log;
    const char *chosen = NULL;
    for (const char *p = log; p && *p;) {
        const char *end = strchr(p, '\n');
        if (strstr(p, "error") && (!end || strstr(p, "error") < end)) {
            chosen = p;
            break;
        }
        p = end ? end + 1 : NULL;
    }
    if (!chosen)
        chosen = line;
    char first[512];
    const char *end = strchr(chosen, '\n');
    size_t n = end ? (size_t)(end - chosen) : strlen(chosen);
    if (n >= sizeof first)
        n = sizeof first - 1;
    memcpy(first, chosen, n);
    first[n] = '\0';

    int file = -1, lineno = 0, col = 0, used = 0;
    if (sscanf(first, "%d:%d(%d):%n", &file, &lineno, &col, &used) == 3 && used > 0) {
        /* Mesa */
    } else if (sscanf(first, "%d(%d) :%n", &file, &lineno, &used) == 2 && used > 0) {
        col = 1; /* NVIDIA gives no column */
    } else {
        file = -1;
    }
    /* The file from the line number (see LINE_STRIDE); a line below the
     * stride is in the core's prelude, which is no effect file. */
    if (file >= 0 && lineno >= LINE_STRIDE) {
        file = lineno / LINE_STRIDE - 1;
        lineno %= LINE_STRIDE;
    } else {
        file = -1;
    }
    if (file >= 0 && file < files->count) {
        const char *rest = first + used;
        while (*rest == ' ')
            rest++;
        scn_fail(err, "%s:%d:%d: %s", files->paths[file], lineno, col ? col : 1, rest);
    } else {
        scn_fail(err, "GLSL: %s", first);
    }
}

char *scn_shader_source_assemble(const char *effect_dir, const char *snippet_dir,
                                 const char *file, const char *defines,
                                 struct scn_shader_files *files, struct scn_error *err)
{
    struct buffer src = {0};
    buffer_printf(&src, "#version 330 core\n%s\n", defines ? defines : "");
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", effect_dir, file);
    unsigned included = 0;
    if (append_file(&src, path, effect_dir, snippet_dir, files, 0, &included, err) != 0) {
        free(src.data);
        return NULL;
    }
    return src.data;
}
