/* model_ply_read.c -- our own reading of a PLY file that has triangle
 * strips (model.h: scn_model_ply_has_strips, scn_model_read_ply).
 *
 * Why not Assimp: Assimp 5.2's PLY reader writes every triangle of a
 * `tristrips` element into the same face slot (the element has one
 * instance, so it makes one face and overwrites it; the other index arrays
 * leak), and swaps the first triangle of each strip, so a file of strips
 * (the Stanford igea.ply, Cyberware scans) drew as one triangle, wound the
 * wrong way. The strip is what the PLY format's authors and every tool that
 * writes it mean: a list of vertex indices, -1 restarting the strip, the
 * triangles alternating in winding as OpenGL's GL_TRIANGLE_STRIP (and glTF
 * 2.0 §3.7.2.1's TRIANGLE_STRIP: triangle i is v_i, v_{i+(1+i%2)},
 * v_{i+(2-i%2)}), so all of them face the way the first one does.
 *
 * Only files with a `tristrips` element come here; others go to Assimp as
 * before. The header has already passed scn_model_check_ply_header (its
 * grammar, and element counts the file's size can hold). We read:
 *   vertex:    x y z (required), nx ny nz (all three, else none), the uv
 *              pair u v, s t, texture_u texture_v or texture_s texture_t,
 *              as given (Assimp's PLY reading, which the face files get,
 *              does not flip v either);
 *   face:      the list vertex_indices (or vertex_index), a polygon made
 *              a fan of triangles from its first corner;
 *   tristrips: the list vertex_indices (or the element's first list).
 * Any other element or property is read past. A triangle with a repeated
 * corner (strips are joined by such degenerate ones) has no area and is
 * dropped.
 */
#include "model.h"

#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "file_read.h"
#include "model_module.h"

#define MAX_HEADER 65536
#define MAX_ELEMENTS 64
#define MAX_PROPERTIES 64

enum ply_type { T_I8, T_U8, T_I16, T_U16, T_I32, T_U32, T_F32, T_F64, T_BAD };
enum ply_format { F_ASCII, F_LE, F_BE };

struct ply_property {
    char name[64];
    enum ply_type type;       /* the item type for a list */
    enum ply_type count_type; /* lists only */
    bool list;
};
struct ply_element {
    char name[64];
    unsigned long count;
    struct ply_property props[MAX_PROPERTIES];
    int prop_count;
};

static enum ply_type type_of(const char *t)
{
    static const struct {
        const char *name;
        enum ply_type type;
    } types[] = {{"char", T_I8},     {"int8", T_I8},     {"uchar", T_U8},   {"uint8", T_U8},
                 {"short", T_I16},   {"int16", T_I16},   {"ushort", T_U16}, {"uint16", T_U16},
                 {"int", T_I32},     {"int32", T_I32},   {"uint", T_U32},   {"uint32", T_U32},
                 {"float", T_F32},   {"float32", T_F32}, {"double", T_F64}, {"float64", T_F64}};
    for (size_t i = 0; i < sizeof types / sizeof types[0]; i++)
        if (strcmp(t, types[i].name) == 0)
            return types[i].type;
    return T_BAD;
}

static const unsigned type_bytes[] = {1, 1, 2, 2, 4, 4, 4, 8};

struct reader {
    FILE *f;
    enum ply_format format;
    bool failed;
};

/* One value of type t as a double (every PLY type fits one exactly). */
static double read_value(struct reader *r, enum ply_type t)
{
    if (r->failed)
        return 0;
    if (r->format == F_ASCII) {
        char tok[80];
        int c, n = 0;
        while ((c = getc(r->f)) != EOF && isspace(c))
            ;
        while (c != EOF && !isspace(c) && n < (int)sizeof tok - 1) {
            tok[n++] = (char)c;
            c = getc(r->f);
        }
        tok[n] = '\0';
        char *end;
        double v = strtod(tok, &end);
        if (n == 0 || *end || n == (int)sizeof tok - 1) {
            r->failed = true;
            return 0;
        }
        return v;
    }
    unsigned char b[8];
    unsigned size = type_bytes[t];
    if (fread(b, 1, size, r->f) != size) {
        r->failed = true;
        return 0;
    }
    uint64_t u = 0;
    for (unsigned i = 0; i < size; i++)
        u |= (uint64_t)b[r->format == F_LE ? i : size - 1 - i] << (8 * i);
    switch (t) {
    case T_I8: return (double)(int8_t)u;
    case T_U8: return (double)(uint8_t)u;
    case T_I16: return (double)(int16_t)u;
    case T_U16: return (double)(uint16_t)u;
    case T_I32: return (double)(int32_t)(uint32_t)u;
    case T_U32: return (double)(uint32_t)u;
    case T_F32: {
        uint32_t w = (uint32_t)u;
        float f;
        memcpy(&f, &w, sizeof f);
        return (double)f;
    }
    case T_F64: {
        double d;
        memcpy(&d, &u, sizeof d);
        return d;
    }
    default: r->failed = true; return 0;
    }
}

/* The header again (it passed the grammar check): the elements in order,
 * and the reader left at the first byte after end_header. */
static int read_header(const char *path, FILE *f, struct ply_element *el, int *count,
                       enum ply_format *format, struct scn_error *err)
{
    char line[1024];
    int n = -1;
    long read = 0;
    *format = F_ASCII;
    while (fgets(line, sizeof line, f)) {
        read += (long)strlen(line);
        if (read > MAX_HEADER)
            break;
        char *w[6] = {0};
        int k = 0;
        for (char *t = strtok(line, " \t\r\n"); t && k < 6; t = strtok(NULL, " \t\r\n"))
            w[k++] = t;
        if (k == 0)
            continue;
        if (strcmp(w[0], "end_header") == 0) {
            *count = n + 1;
            return 0;
        }
        if (strcmp(w[0], "format") == 0 && k >= 2)
            *format = strcmp(w[1], "binary_little_endian") == 0 ? F_LE
                      : strcmp(w[1], "binary_big_endian") == 0  ? F_BE
                                                                : F_ASCII;
        if (strcmp(w[0], "element") == 0 && k == 3) {
            if (++n >= MAX_ELEMENTS)
                return scn_fail(err, "%s: more than %d PLY elements", path, MAX_ELEMENTS);
            snprintf(el[n].name, sizeof el[n].name, "%s", w[1]);
            el[n].count = strtoul(w[2], NULL, 10);
            el[n].prop_count = 0;
        }
        if (strcmp(w[0], "property") == 0 && n >= 0) {
            struct ply_element *e = &el[n];
            if (e->prop_count >= MAX_PROPERTIES)
                return scn_fail(err, "%s: PLY element %s has more than %d properties", path,
                                e->name, MAX_PROPERTIES);
            struct ply_property *p = &e->props[e->prop_count++];
            p->list = k == 5;
            p->count_type = p->list ? type_of(w[2]) : T_BAD;
            p->type = type_of(p->list ? w[3] : w[1]);
            snprintf(p->name, sizeof p->name, "%s", p->list ? w[4] : w[2]);
        }
    }
    return scn_fail(err, "%s: cannot read the PLY header", path);
}

bool scn_model_ply_has_strips(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return false;
    struct ply_element *el = malloc(MAX_ELEMENTS * sizeof *el);
    int count = 0;
    enum ply_format format;
    struct scn_error ignored;
    bool strips = false;
    if (el && read_header(path, f, el, &count, &format, &ignored) == 0)
        for (int i = 0; i < count; i++)
            strips = strips || strcmp(el[i].name, "tristrips") == 0;
    free(el);
    fclose(f);
    return strips;
}

/* Growable triangle list. */
struct tris {
    uint32_t *idx;
    size_t n, cap;
    bool too_many, no_memory;
};

static void add_triangle(struct tris *t, long a, long b, long c)
{
    if (a == b || b == c || a == c)
        return; /* no area: a strip's joint, or a degenerate face */
    if (t->n + 3 > SCN_MODEL_MAX_INDICES) {
        t->too_many = true;
        return;
    }
    if (t->n + 3 > t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 3 * 1024;
        uint32_t *grown = realloc(t->idx, cap * sizeof *grown);
        if (!grown) {
            t->no_memory = true;
            return;
        }
        t->idx = grown;
        t->cap = cap;
    }
    t->idx[t->n++] = (uint32_t)a;
    t->idx[t->n++] = (uint32_t)b;
    t->idx[t->n++] = (uint32_t)c;
}

static int find(const struct ply_element *e, const char *name)
{
    for (int i = 0; i < e->prop_count; i++)
        if (strcmp(e->props[i].name, name) == 0 && !e->props[i].list)
            return i;
    return -1;
}

/* The index list of a face or tristrips element: vertex_indices, else
 * vertex_index, else (strips only) the first list. */
static int index_list(const struct ply_element *e, bool any)
{
    for (int i = 0; i < e->prop_count; i++)
        if (e->props[i].list && (strcmp(e->props[i].name, "vertex_indices") == 0 ||
                                 strcmp(e->props[i].name, "vertex_index") == 0))
            return i;
    for (int i = 0; any && i < e->prop_count; i++)
        if (e->props[i].list)
            return i;
    return -1;
}

/* An index as the file stores it; -1 (or an unsigned type's all-ones,
 * which is -1 written unsigned) is the restart mark. Beyond the vertex
 * count is left for check_parts to refuse with the mesh named. */
static long as_index(double v, enum ply_type t)
{
    if (t == T_U32 && v == 4294967295.0)
        return -1;
    if (t == T_U16 && v == 65535.0)
        return -1;
    if (!(v >= -1 && v <= 4294967294.0) || v != floor(v))
        return -2;
    return (long)v;
}

int scn_model_read_ply(const char *path, struct scn_model_data *out, struct scn_error *err)
{
    memset(out, 0, sizeof *out);
    FILE *f = scn_file_open_regular(path, err);
    if (!f)
        return -1;
    struct ply_element *el = malloc(MAX_ELEMENTS * sizeof *el);
    struct scn_model_part *part = calloc(1, sizeof *part);
    struct tris t = {0};
    int count = 0, rc = -1;
    enum ply_format format;
    if (!el || !part) {
        scn_fail(err, "%s: out of memory", path);
        goto done;
    }
    if (read_header(path, f, el, &count, &format, err) < 0)
        goto done;
    struct reader r = {f, format, false};
    for (int c = 0; c < 16; c++)
        part->transform[c] = c % 5 == 0;
    bool have_vertices = false;
    for (int ei = 0; ei < count; ei++) {
        const struct ply_element *e = &el[ei];
        bool is_vertex = strcmp(e->name, "vertex") == 0;
        bool is_face = strcmp(e->name, "face") == 0, is_strip = strcmp(e->name, "tristrips") == 0;
        int px = -1, py = -1, pz = -1, nx = -1, ny = -1, nz = -1, pu = -1, pv = -1;
        if (is_vertex) {
            if (have_vertices || e->count > SCN_MODEL_MAX_VERTICES) {
                scn_fail(err, "%s: more than one vertex element, or more than %u vertices", path,
                         SCN_MODEL_MAX_VERTICES);
                goto done;
            }
            px = find(e, "x"), py = find(e, "y"), pz = find(e, "z");
            nx = find(e, "nx"), ny = find(e, "ny"), nz = find(e, "nz");
            static const char *const uv_names[][2] = {
                {"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
            for (int k = 0; k < 4 && (pu < 0 || pv < 0); k++)
                pu = find(e, uv_names[k][0]), pv = find(e, uv_names[k][1]);
            if (px < 0 || py < 0 || pz < 0) {
                scn_fail(err, "%s: the PLY vertex element has no x, y and z", path);
                goto done;
            }
            have_vertices = true;
            part->vertex_count = (uint32_t)e->count;
            part->positions = malloc((size_t)e->count * 3 * sizeof(float) + 1);
            if (nx >= 0 && ny >= 0 && nz >= 0)
                part->normals = malloc((size_t)e->count * 3 * sizeof(float) + 1);
            if (pu >= 0 && pv >= 0)
                part->uvs = malloc((size_t)e->count * 2 * sizeof(float) + 1);
            if (!part->positions || (nx >= 0 && ny >= 0 && nz >= 0 && !part->normals) ||
                (pu >= 0 && pv >= 0 && !part->uvs)) {
                scn_fail(err, "%s: out of memory", path);
                goto done;
            }
        }
        int list = is_face ? index_list(e, false) : is_strip ? index_list(e, true) : -1;
        for (unsigned long i = 0; i < e->count && !r.failed; i++) {
            for (int pi = 0; pi < e->prop_count && !r.failed; pi++) {
                const struct ply_property *p = &e->props[pi];
                if (!p->list) {
                    double v = read_value(&r, p->type);
                    float fv = (float)v;
                    if (pi == px || pi == py || pi == pz)
                        part->positions[3 * i + (pi == px ? 0 : pi == py ? 1 : 2)] = fv;
                    else if (part->normals && (pi == nx || pi == ny || pi == nz))
                        part->normals[3 * i + (pi == nx ? 0 : pi == ny ? 1 : 2)] = fv;
                    else if (part->uvs && (pi == pu || pi == pv))
                        part->uvs[2 * i + (pi == pu ? 0 : 1)] = fv;
                    continue;
                }
                double len = read_value(&r, p->count_type);
                if (!(len >= 0 && len <= (double)INT_MAX) || len != floor(len)) {
                    r.failed = true;
                    break;
                }
                /* A strip's last two indices, or a face's first and last. */
                long first = -1, a = -1, b = -1;
                long strip_at = 0; /* triangles since the strip (re)started */
                for (long k = 0; k < (long)len && !r.failed && !t.too_many && !t.no_memory;
                     k++) {
                    long x = as_index(read_value(&r, p->type), p->type);
                    if (pi != list)
                        continue;
                    if (x == -2 || (x == -1 && !is_strip)) {
                        scn_fail(err, "%s: PLY %s %lu: index %ld is not a vertex index", path,
                                 e->name, i, k);
                        goto done;
                    }
                    if (is_face) {
                        if (k == 0)
                            first = x;
                        else if (k >= 2)
                            add_triangle(&t, first, b, x);
                        b = x;
                        continue;
                    }
                    if (x == -1) {
                        a = b = -1;
                        strip_at = 0;
                        continue;
                    }
                    if (a < 0) {
                        a = x;
                    } else if (b < 0) {
                        b = x;
                    } else {
                        /* glTF §3.7.2.1: even i (a, b, x), odd i (a, x, b). */
                        if (strip_at % 2 == 0)
                            add_triangle(&t, a, b, x);
                        else
                            add_triangle(&t, a, x, b);
                        strip_at++;
                        a = b;
                        b = x;
                    }
                }
            }
        }
        if (r.failed) {
            scn_fail(err, "%s: the PLY file ends early or has a malformed value in element %s",
                     path, e->name);
            goto done;
        }
        if (t.too_many || t.no_memory) {
            if (t.no_memory)
                scn_fail(err, "%s: out of memory", path);
            else
                scn_fail(err, "%s: more than %u indices", path, SCN_MODEL_MAX_INDICES);
            goto done;
        }
    }
    if (!have_vertices) {
        scn_fail(err, "%s: the PLY file has no vertex element", path);
        goto done;
    }
    if (t.n == 0) {
        scn_fail(err, "%s: no triangles in the file", path);
        goto done;
    }
    part->indices = t.idx;
    part->index_count = (uint32_t)t.n;
    t.idx = NULL;
    snprintf(part->mesh_name, sizeof part->mesh_name, "%s", "tristrips");
    out->parts = part;
    out->part_count = 1;
    part = NULL;
    rc = 0;
done:
    fclose(f);
    free(el);
    free(t.idx);
    if (part)
        scn_model_free_own(&(struct scn_model_data){part, 1});
    return rc;
}

void scn_model_free_own(struct scn_model_data *d)
{
    for (int i = 0; i < d->part_count; i++) {
        struct scn_model_part *p = &d->parts[i];
        free(p->positions);
        free(p->normals);
        free(p->uvs);
        free(p->tangents);
        free(p->indices);
    }
    free(d->parts);
    memset(d, 0, sizeof *d);
}
