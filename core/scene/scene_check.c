/* scene_check.c -- typed reads of scene-tree values, each with its error
 * message (see scene_check.h). All the parser's wording lives here. */
#include "scene_check.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "suggest.h"

struct scn_pos scn_chk_pos(const struct scn_doc_node *n)
{
    /* A value from --set has no place in the file: it keeps which --set. */
    return n->origin >= 0 ? (struct scn_pos){.set_index = n->origin + 1} : n->pos;
}

void scn_chk_path_key(char out[SCN_CHECK_PATH_SIZE], const char *parent, const char *key)
{
    if (parent && *parent)
        snprintf(out, SCN_CHECK_PATH_SIZE, "%s.%s", parent, key);
    else
        snprintf(out, SCN_CHECK_PATH_SIZE, "%s", key);
}

void scn_chk_path_index(char out[SCN_CHECK_PATH_SIZE], const char *parent, int index)
{
    snprintf(out, SCN_CHECK_PATH_SIZE, "%s[%d]", parent ? parent : "", index);
}

int scn_chk_fail(const struct scn_check *c, const struct scn_doc_node *n, bool at_key,
                 const char *path, const char *fmt, ...)
{
    if (!c->err)
        return -1;
    char msg[SCN_ERROR_SIZE];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);

    char where[SCN_ERROR_SIZE];
    struct scn_pos pos = n ? (at_key ? n->key_pos : n->pos) : (struct scn_pos){0};
    if (n && n->origin >= 0 && n->origin < c->override_count) {
        const struct scn_override *o = &c->overrides[n->origin];
        snprintf(where, sizeof where, "--set %s=%s", o->key_path ? o->key_path : "",
                 o->value ? o->value : "");
    } else if (pos.line > 0) {
        snprintf(where, sizeof where, "%s:%d:%d", c->file, pos.line, pos.col);
    } else {
        snprintf(where, sizeof where, "%s", c->file);
    }
    if (path && *path)
        scn_fail(c->err, "%s: %s: %s", where, path, msg);
    else
        scn_fail(c->err, "%s: %s", where, msg);
    scn_doc_one_line(c->err->message);
    return -1;
}

static int expected(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                    const char *what)
{
    return scn_chk_fail(c, n, false, path, "expected %s, got %s", what,
                        scn_doc_kind_name(scn_doc_kind(n)));
}

int scn_chk_keys(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                 const char *const *allowed)
{
    if (n->type != SCN_DOC_MAP)
        return expected(c, n, path, "a mapping");
    uint32_t seen = 0;
    for (const struct scn_doc_node *k = n->first; k; k = k->next) {
        int i = 0;
        while (allowed[i] && !(strlen(allowed[i]) == k->key_len &&
                               memcmp(allowed[i], k->key, k->key_len) == 0))
            i++;
        if (!allowed[i]) {
            char list[SCN_ERROR_SIZE] = "";
            size_t used = 0;
            for (int j = 0; allowed[j] && used < sizeof list; j++)
                used += (size_t)snprintf(list + used, sizeof list - used, "%s%s",
                                         j ? ", " : "", allowed[j]);
            char sub[SCN_CHECK_PATH_SIZE], hint[SCN_CHECK_PATH_SIZE];
            scn_chk_path_key(sub, path, k->key);
            scn_suggest_text(scn_suggest_list(k->key, allowed), hint, sizeof hint);
            return scn_chk_fail(c, k, true, sub, "unknown key (%sexpected one of: %s)", hint,
                                list);
        }
        if (i < 32 && (seen & (UINT32_C(1) << i)))
            return scn_chk_fail(c, k, true, path, "duplicate key '%s'", k->key);
        if (i < 32)
            seen |= UINT32_C(1) << i;
    }
    return 0;
}

const struct scn_doc_node *scn_chk_required(const struct scn_check *c,
                                            const struct scn_doc_node *map, const char *path,
                                            const char *key)
{
    const struct scn_doc_node *v = scn_doc_get(map, key);
    if (!v)
        scn_chk_fail(c, map, false, path, "missing required key '%s'", key);
    return v;
}

int scn_chk_number(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                   double *out)
{
    if (scn_doc_kind(n) != SCN_KIND_NUMBER)
        return expected(c, n, path, "a number");
    double v = scn_doc_number(n);
    if (!isfinite(v))
        return scn_chk_fail(c, n, false, path, "not a finite number: %s", n->text);
    if (fabs(v) > SCN_MAX_ABS_VALUE)
        return scn_chk_fail(c, n, false, path, "absurd value %s (limit +-%g)", n->text,
                            SCN_MAX_ABS_VALUE);
    *out = v;
    return 0;
}

int scn_chk_positive(const struct scn_check *c, const struct scn_doc_node *n,
                     const char *path, double *out)
{
    if (scn_chk_number(c, n, path, out) != 0)
        return -1;
    if (!(*out > 0))
        return scn_chk_fail(c, n, false, path, "must be > 0, got %s", n->text);
    return 0;
}

int scn_chk_int(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                int lo, int hi, int *out)
{
    double v;
    if (scn_chk_number(c, n, path, &v) != 0)
        return -1;
    if (v != floor(v) || v < lo || v > hi)
        return scn_chk_fail(c, n, false, path, "must be an integer in [%d, %d], got %s", lo,
                            hi, n->text);
    *out = (int)v;
    return 0;
}

int scn_chk_vec(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                int count, double *out)
{
    if (n->type != SCN_DOC_SEQ) {
        return scn_chk_fail(c, n, false, path, "expected an array of %d numbers, got %s",
                            count, scn_doc_kind_name(scn_doc_kind(n)));
    }
    if (n->count != count)
        return scn_chk_fail(c, n, false, path,
                            "expected an array of %d numbers, got %d value%s", count,
                            n->count, n->count == 1 ? "" : "s");
    int i = 0;
    for (const struct scn_doc_node *e = n->first; e; e = e->next, i++) {
        char sub[SCN_CHECK_PATH_SIZE];
        scn_chk_path_index(sub, path, i);
        if (scn_chk_number(c, e, sub, &out[i]) != 0)
            return -1;
    }
    return 0;
}

int scn_chk_color(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                  double out[3])
{
    double v[3];
    if (scn_chk_vec(c, n, path, 3, v) != 0)
        return -1;
    int i = 0;
    for (const struct scn_doc_node *e = n->first; e; e = e->next, i++)
        if (v[i] < 0) {
            char sub[SCN_CHECK_PATH_SIZE];
            scn_chk_path_index(sub, path, i);
            return scn_chk_fail(c, e, false, sub, "a colour must be >= 0, got %s", e->text);
        }
    memcpy(out, v, sizeof v);
    return 0;
}

int scn_chk_bool(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                 bool *out)
{
    if (scn_doc_kind(n) != SCN_KIND_BOOL)
        return expected(c, n, path, "true or false");
    *out = strcmp(n->text, "true") == 0;
    return 0;
}

int scn_chk_string(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                   size_t max_len, const char **out)
{
    if (scn_doc_kind(n) != SCN_KIND_STRING)
        return expected(c, n, path, "a string");
    if (strlen(n->text) != n->len)
        return scn_chk_fail(c, n, false, path, "a string must not contain a NUL character");
    if (n->len == 0)
        return scn_chk_fail(c, n, false, path, "must not be empty");
    if (n->len > max_len)
        return scn_chk_fail(c, n, false, path, "longer than %zu bytes", max_len);
    *out = n->text;
    return 0;
}

int scn_chk_enum(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                 const char *const *names, int *out)
{
    const char *s;
    if (scn_chk_string(c, n, path, SCN_CHECK_MAX_NAME, &s) != 0)
        return -1;
    for (int i = 0; names[i]; i++)
        if (strcmp(names[i], s) == 0) {
            *out = i;
            return 0;
        }
    char list[SCN_ERROR_SIZE] = "";
    size_t used = 0;
    for (int j = 0; names[j] && used < sizeof list; j++)
        used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", j ? ", " : "",
                                 names[j]);
    const char *near = scn_suggest_list(s, names);
    if (near)
        return scn_chk_fail(c, n, false, path, "must be one of: %s; got '%s' (did you mean "
                            "'%s'?)", list, s, near);
    return scn_chk_fail(c, n, false, path, "must be one of: %s; got '%s'", list, s);
}

char *scn_chk_keep(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                   const char *s)
{
    size_t len = strlen(s) + 1;
    char *p = malloc(len);
    if (!p) {
        scn_chk_fail(c, n, false, path, "out of memory");
        return NULL;
    }
    memcpy(p, s, len);
    return p;
}

bool scn_chk_is_ident(const char *s, size_t len)
{
    if (len == 0)
        return false;
    for (size_t i = 0; i < len; i++) {
        char ch = s[i];
        if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_'))
            return false;
    }
    return true;
}

int scn_chk_ident(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                  const char *what, const char **out)
{
    const char *s;
    if (scn_chk_string(c, n, path, SCN_CHECK_MAX_NAME, &s) != 0)
        return -1;
    if (!scn_chk_is_ident(s, strlen(s)))
        return scn_chk_fail(c, n, false, path, "%s '%s' must match [a-z0-9_]+", what, s);
    *out = s;
    return 0;
}

char *scn_chk_join_path(const struct scn_check *c, const struct scn_doc_node *n,
                        const char *path, const char *file)
{
    size_t flen = strlen(file);
    bool relative = file[0] != '/' && c->dir && *c->dir;
    size_t dlen = relative ? strlen(c->dir) : 0;
    /* no second slash after a folder "/" */
    size_t slash = relative && c->dir[dlen - 1] != '/' ? 1 : 0;
    char *p = malloc(dlen + slash + flen + 1);
    if (!p) {
        scn_chk_fail(c, n, false, path, "out of memory");
        return NULL;
    }
    memcpy(p, c->dir, dlen);
    if (slash)
        p[dlen] = '/';
    memcpy(p + dlen + slash, file, flen + 1);
    return p;
}

int scn_chk_model_ref(const struct scn_check *c, const struct scn_doc_node *map,
                      const struct scn_doc_node *file, const char *path, char **model_path,
                      char **node)
{
    char sub[SCN_CHECK_PATH_SIZE];
    const char *s;
    scn_chk_path_key(sub, path, file->key);
    if (scn_chk_string(c, file, sub, SCN_CHECK_MAX_PATH, &s) != 0)
        return -1;
    if (!*s)
        return scn_chk_fail(c, file, false, sub, "must not be empty");
    if (!(*model_path = scn_chk_join_path(c, file, sub, s)))
        return -1;
    const struct scn_doc_node *v = scn_doc_get(map, "node");
    if (!v)
        return 0;
    scn_chk_path_key(sub, path, "node");
    if (scn_chk_string(c, v, sub, SCN_CHECK_MAX_NAME, &s) != 0)
        return -1;
    if (!*s)
        return scn_chk_fail(c, v, false, sub, "must not be empty");
    return (*node = scn_chk_keep(c, v, sub, s)) ? 0 : -1;
}

static int compare_names(const void *a, const void *b)
{
    const struct scn_chk_name *x = a, *y = b;
    int r = strcmp(x->name, y->name);
    if (r)
        return r;
    return (x->index > y->index) - (x->index < y->index);
}

int scn_chk_names_build(struct scn_chk_names *out, const char *const *names, int count,
                        int *duplicate)
{
    *duplicate = -1;
    out->entries = NULL;
    out->count = 0;
    if (count <= 0)
        return 0;
    out->entries = calloc((size_t)count, sizeof *out->entries);
    if (!out->entries)
        return -1;
    for (int i = 0; i < count; i++)
        out->entries[i] = (struct scn_chk_name){names[i], i};
    qsort(out->entries, (size_t)count, sizeof *out->entries, compare_names);
    out->count = count;
    /* Of equal names, the earliest later one in the file is reported. */
    for (int i = 1; i < count; i++)
        if (strcmp(out->entries[i - 1].name, out->entries[i].name) == 0 &&
            (*duplicate < 0 || out->entries[i].index < *duplicate))
            *duplicate = out->entries[i].index;
    return 0;
}

int scn_chk_names_find(const struct scn_chk_names *names, const char *name)
{
    int lo = 0, hi = names->count - 1;
    while (lo <= hi) {
        int mid = lo + (hi - lo) / 2;
        int r = strcmp(names->entries[mid].name, name);
        if (r == 0) {
            /* the first of equal names (duplicates are rejected anyway) */
            while (mid > 0 && strcmp(names->entries[mid - 1].name, name) == 0)
                mid--;
            return names->entries[mid].index;
        }
        if (r < 0)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

void scn_chk_names_free(struct scn_chk_names *names)
{
    free(names->entries);
    names->entries = NULL;
    names->count = 0;
}

int scn_chk_unknown_name(const struct scn_check *c, const struct scn_doc_node *n,
                         const char *path, const char *what, const char *name,
                         const struct scn_chk_names *known)
{
    /* sorted by name: of equally close names, the first alphabetically */
    const char *near = known->count > 0
                           ? scn_suggest_in(name, &known->entries[0].name,
                                            sizeof known->entries[0], known->count)
                           : NULL;
    if (near)
        return scn_chk_fail(c, n, false, path, "no %s named '%s' (did you mean '%s'?)", what,
                            name, near);
    return scn_chk_fail(c, n, false, path, "no %s named '%s'", what, name);
}

/* ------------------------------------------------------ the tables' keys */

int scn_chk_section_keys(const struct scn_check *c, const struct scn_doc_node *n,
                         const char *path, const struct scn_section *section)
{
    const char *keys[33];
    int count = 0;
    const struct scn_section *both[2] = {section->common, section};
    for (int b = 0; b < 2; b++)
        for (int i = 0; both[b] && i < both[b]->key_count && count < 32; i++)
            keys[count++] = both[b]->keys[i].name;
    keys[count] = NULL;
    return scn_chk_keys(c, n, path, keys);
}

const char *const *scn_chk_key_names(const struct scn_key *k, const char **names, int max)
{
    if (!k->object_types)
        return k->names;
    int count = 0;
    for (int i = 0; i < scn_schema_object_type_count && count < max - 1; i++)
        names[count++] = scn_schema_object_types[i].name;
    names[count] = NULL;
    return names;
}

/* A number within the key's range, each range with its message. */
static int check_range(const struct scn_check *c, const struct scn_doc_node *n,
                       const char *path, const struct scn_key *k, double v)
{
    const char *sp = k->unit ? " " : "", *unit = k->unit ? k->unit : "";
    switch (k->range) {
    case SCN_RANGE_ANY:
        return 0;
    case SCN_RANGE_POSITIVE:
        if (!(v > 0))
            return scn_chk_fail(c, n, false, path, "must be > 0, got %s", n->text);
        if (k->min > 0 && v < k->min)
            return scn_chk_fail(c, n, false, path, "must be at least %g, got %s", k->min,
                                n->text);
        return 0;
    case SCN_RANGE_NONNEGATIVE:
        if (!(v >= 0))
            return scn_chk_fail(c, n, false, path, "must be >= 0, got %s", n->text);
        return 0;
    case SCN_RANGE_CLOSED:
        if (!(v >= k->min && v <= k->max))
            return scn_chk_fail(c, n, false, path, "must be in [%g, %g]%s%s, got %s", k->min,
                                k->max, sp, unit, n->text);
        return 0;
    case SCN_RANGE_HALF_OPEN:
        if (!(v >= k->min && v < k->max))
            return scn_chk_fail(c, n, false, path, "must be in [%g, %g)%s%s, got %s", k->min,
                                k->max, sp, unit, n->text);
        return 0;
    }
    return 0;
}

static void write_default(const struct scn_key *k, void *out)
{
    if (!k->has_default)
        return;
    switch (k->type) {
    case SCN_KEY_NUMBER:
        *(double *)out = k->dflt[0];
        break;
    case SCN_KEY_INT:
        *(int *)out = (int)k->dflt[0];
        break;
    case SCN_KEY_BOOL:
        *(bool *)out = k->dflt[0] != 0;
        break;
    case SCN_KEY_VEC:
    case SCN_KEY_COLOR:
        memcpy(out, k->dflt, (size_t)(k->type == SCN_KEY_COLOR ? 3 : k->dim) * sizeof(double));
        break;
    default:
        break;
    }
}

int scn_chk_key(const struct scn_check *c, const struct scn_doc_node *map, const char *path,
                const struct scn_section *section, const char *key, void *out)
{
    const struct scn_key *k = scn_schema_key(section, key);
    if (!k) /* a key the code reads that its table lacks: the table is wrong */
        return scn_chk_fail(c, map, false, path, "internal error: '%s' is not in the "
                            "table of %s", key, section->name);
    const struct scn_doc_node *v = scn_doc_get(map, key);
    if (!v) {
        if (k->required) {
            scn_chk_required(c, map, path, key); /* the "missing required key" message */
            return -1;
        }
        write_default(k, out);
        return 0;
    }
    char sub[SCN_CHECK_PATH_SIZE];
    scn_chk_path_key(sub, path, key);
    int rc = 0;
    switch (k->type) {
    case SCN_KEY_NUMBER:
        rc = scn_chk_number(c, v, sub, out);
        if (rc == 0)
            rc = check_range(c, v, sub, k, *(double *)out);
        break;
    case SCN_KEY_INT:
        rc = scn_chk_int(c, v, sub, (int)k->min, (int)k->max, out);
        break;
    case SCN_KEY_BOOL:
        rc = scn_chk_bool(c, v, sub, out);
        break;
    case SCN_KEY_VEC:
        rc = scn_chk_vec(c, v, sub, k->dim, out);
        break;
    case SCN_KEY_COLOR:
        rc = scn_chk_color(c, v, sub, out);
        break;
    case SCN_KEY_STRING:
        rc = scn_chk_string(c, v, sub, k->max > 0 ? (size_t)k->max : SCN_CHECK_MAX_PATH, out);
        break;
    case SCN_KEY_NAME:
        rc = scn_chk_string(c, v, sub, SCN_CHECK_MAX_NAME, out);
        break;
    case SCN_KEY_ENUM: {
        const char *names[SCN_SCHEMA_MAX_OBJECT_TYPES + 1];
        rc = scn_chk_enum(c, v, sub, scn_chk_key_names(k, names, SCN_SCHEMA_MAX_OBJECT_TYPES + 1),
                          out);
        break;
    }
    case SCN_KEY_OTHER:
        break;
    }
    return rc != 0 ? -1 : 1;
}
