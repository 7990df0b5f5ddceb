/* scene_check.h -- typed reads of scene-tree values with the parser's error
 * messages (internal to scene.c, scene_materials.c, scene_objects.c).
 *
 * Every reader checks one value and, when it is wrong, writes the one-line
 * message "file:line:col: key.path: what is wrong" (or "--set k=v: key.path:
 * ..." for a value from the command line) and returns -1. Numbers must be
 * finite and within +-SCN_MAX_ABS_VALUE; strings hold no NUL.
 */
#ifndef SCN_SCENE_CHECK_H
#define SCN_SCENE_CHECK_H

#include <stdbool.h>
#include <stddef.h>

#include "error.h"
#include "scene.h"
#include "scene_doc.h"
#include "scene_schema.h"

/* Longest key path kept for messages ("objects[12].waves[3].origin"). */
#define SCN_CHECK_PATH_SIZE 256
/* Longest name (material, texture, effect, parameter) and file path. */
#define SCN_CHECK_MAX_NAME 255
/* The longest effect name (the folder and .so name; plugin.c's
 * scn_effect_name_valid takes the same). */
#define SCN_MAX_EFFECT_NAME 63
#define SCN_CHECK_MAX_PATH 4095

struct scn_check {
    const char *file; /* the scene's name in messages */
    const char *dir;  /* relative paths are joined to it */
    const struct scn_override *overrides;
    int override_count;
    struct scn_error *err;
    const char *quality_preset; /* --quality NAME, NULL when none (quality.h) */
};

/* The position to keep in the scene for n: {0, 0} for a `--set` value. */
struct scn_pos scn_chk_pos(const struct scn_doc_node *n);

/* "parent.key" (or "key" at the top) and "parent[i]", truncated to fit. */
void scn_chk_path_key(char out[SCN_CHECK_PATH_SIZE], const char *parent, const char *key);
void scn_chk_path_index(char out[SCN_CHECK_PATH_SIZE], const char *parent, int index);

/* The message for node n (at its key when at_key, else at its value);
 * path may be "" for the top level. Always returns -1. */
int scn_chk_fail(const struct scn_check *c, const struct scn_doc_node *n, bool at_key,
                 const char *path, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

/* n must be a mapping whose keys are all in `allowed` (NULL-terminated, at
 * most 32), none repeated. An unknown key close to an allowed one gets "did
 * you mean" (suggest.h). */
int scn_chk_keys(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                 const char *const *allowed);
/* The same with the keys of a section's table (its common keys first). */
int scn_chk_section_keys(const struct scn_check *c, const struct scn_doc_node *n,
                         const char *path, const struct scn_section *section);

/* The key `key` of `section`'s table read from the mapping map (path is the
 * mapping's) as the table says: its type, its range, whether required.
 * *out takes the value (double for a number, int for an integer or a name's
 * index among names, bool, double[dim] for a vector or colour, const char *
 * for a string or a name); an absent key writes the table's default, if it
 * has one. Returns 1 when the key is there, 0 when it is not, -1 (message
 * written) when it is wrong or required and missing. SCN_KEY_OTHER keys are
 * only looked up (their section's code reads them). */
int scn_chk_key(const struct scn_check *c, const struct scn_doc_node *map, const char *path,
                const struct scn_section *section, const char *key, void *out);
/* The names a key of type SCN_KEY_ENUM takes, NULL-terminated, into
 * names[max]: its own, or the object types'. */
const char *const *scn_chk_key_names(const struct scn_key *k, const char **names, int max);
/* The value of a key that must be there: NULL and the message "path:
 * missing required key 'key'" at the mapping when it is not. */
const struct scn_doc_node *scn_chk_required(const struct scn_check *c,
                                            const struct scn_doc_node *map, const char *path,
                                            const char *key);

int scn_chk_number(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                   double *out);
/* A number > 0. */
int scn_chk_positive(const struct scn_check *c, const struct scn_doc_node *n,
                     const char *path, double *out);
/* An integral number in [lo, hi]. */
int scn_chk_int(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                int lo, int hi, int *out);
/* An array of exactly `count` numbers. */
int scn_chk_vec(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                int count, double *out);
/* An [r, g, b] array, each component >= 0. */
int scn_chk_color(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                  double out[3]);
int scn_chk_bool(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                 bool *out);
/* A non-empty string of at most max_len bytes; *out points into the tree. */
int scn_chk_string(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                   size_t max_len, const char **out);
/* One of names (NULL-terminated); *out is its index. */
int scn_chk_enum(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                 const char *const *names, int *out);
/* A string matching [a-z0-9_]+ (effect, generator names); `what` names it
 * in the message: "effect name '../x' must match [a-z0-9_]+". */
int scn_chk_ident(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                  const char *what, const char **out);
bool scn_chk_is_ident(const char *s, size_t len);

/* A malloc'd copy of s for the scene; NULL (message written) when out of
 * memory. */
char *scn_chk_keep(const struct scn_check *c, const struct scn_doc_node *n, const char *path,
                   const char *s);

/* A copy of a path from the scene, joined to the scene's folder unless it
 * is absolute; NULL (message written) when out of memory. */
char *scn_chk_join_path(const struct scn_check *c, const struct scn_doc_node *n,
                        const char *path, const char *file);

/* A model file and, optionally, a node of it: the value `file` (a mesh
 * object's "file", a texture's "model") of the mapping `map`, a non-empty
 * path joined like scn_chk_join_path, and map's "node", a non-empty name
 * (*node stays NULL without one). */
int scn_chk_model_ref(const struct scn_check *c, const struct scn_doc_node *map,
                      const struct scn_doc_node *file, const char *path, char **model_path,
                      char **node);

/* Names of materials or textures, sorted for lookup. */
struct scn_chk_names {
    struct scn_chk_name {
        const char *name;
        int index;
    } *entries;
    int count;
};
/* Returns 0, or -1 when out of memory. *duplicate is the index of the
 * later of two equal names, or -1 when all differ. */
int scn_chk_names_build(struct scn_chk_names *out, const char *const *names, int count,
                        int *duplicate);
/* The index of name, or -1. */
int scn_chk_names_find(const struct scn_chk_names *names, const char *name);
void scn_chk_names_free(struct scn_chk_names *names);
/* "no WHAT named 'NAME'", with "(did you mean 'X'?)" when one of the known
 * names is close. Always returns -1. */
int scn_chk_unknown_name(const struct scn_check *c, const struct scn_doc_node *n,
                         const char *path, const char *what, const char *name,
                         const struct scn_chk_names *known);

/* scene_materials.c: the named sections, each into its scene arrays; the
 * names of textures and materials come back sorted for lookups. */
int scn_scene_check_textures(const struct scn_check *c, const struct scn_doc_node *n,
                             struct scene *s, struct scn_chk_names *names);
int scn_scene_check_environments(const struct scn_check *c, const struct scn_doc_node *n,
                                 struct scene *s);
int scn_scene_check_materials(const struct scn_check *c, const struct scn_doc_node *n,
                              const struct scn_chk_names *textures, struct scene *s,
                              struct scn_chk_names *names);
/* An effect written as a mapping: `name_key` names it (a material's "name",
 * the background's "effect"), every other key is a raw parameter. */
int scn_scene_check_effect_map(const struct scn_check *c, const struct scn_doc_node *n,
                               const char *path, const char *name_key,
                               struct scn_effect_ref *ref);

/* scene_objects.c: "objects", an array of spheres, triangles, quads and
 * water, into scene->objects (materials must already be in scene). */
int scn_scene_check_objects(const struct scn_check *c, const struct scn_doc_node *objects,
                            const struct scn_chk_names *materials, struct scene *scene);

#endif /* SCN_SCENE_CHECK_H */
