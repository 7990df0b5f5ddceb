/* quality.h -- the table of quality knobs: one row per key under "quality"
 * (its type, its field in struct scn_quality, its range or names, its
 * default, each preset's value, the bench sweep's values, one line of doc).
 * The parser, the defaults, the presets, -v, the bench sweep and `scene
 * quality` read it; adding a knob is a row here, its field in struct
 * scn_quality, and the code that uses the field.
 *
 *     const struct scn_quality_knob *k = scn_quality_knob_find("msaa");
 *     int samples = scn_quality_knob_get(k, &scene->quality);
 */
#ifndef SCN_QUALITY_H
#define SCN_QUALITY_H

#include <limits.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "scene.h"

enum scn_knob_type {
    SCN_KNOB_INT,  /* an integer in [min, max] (or `word`, stored as word_value) */
    SCN_KNOB_BOOL, /* true or false */
    SCN_KNOB_ENUM  /* one of names; stored as enum_base + the name's index */
};

/* The presets, in the order of --quality's message and `scene view`'s Q. */
enum scn_preset { SCN_PRESET_DRAFT, SCN_PRESET_DEFAULT, SCN_PRESET_HIGH, SCN_PRESET_REFERENCE };
#define SCN_PRESET_COUNT 4
extern const char *const scn_preset_names[SCN_PRESET_COUNT];

/* A preset's value for a knob it leaves alone. */
#define SCN_KNOB_KEEP INT_MIN
#define SCN_KNOB_MAX_SWEEP 8

/* What a knob changes in a frame: the bench sweep times its rows only on
 * scenes that have it (bench_sweep.h's SCN_SWEEP_HAS_* are these bits). */
enum {
    SCN_KNOB_AFFECTS_SPHERE = 1u << 0,
    SCN_KNOB_AFFECTS_WATER = 1u << 1,
    SCN_KNOB_AFFECTS_ENV = 1u << 2,
    SCN_KNOB_AFFECTS_SKY = 1u << 3,
    SCN_KNOB_AFFECTS_FRESNEL = 1u << 4,
    SCN_KNOB_AFFECTS_LIGHTING = 1u << 5,
    SCN_KNOB_AFFECTS_TANGENTS = 1u << 6,
    SCN_KNOB_AFFECTS_TEXTURE = 1u << 7,
};

struct scn_quality_knob {
    const char *name; /* the key under "quality" */
    enum scn_knob_type type;
    size_t field;     /* offsetof(struct scn_quality, ...): an int, an enum or a bool */
    int min, max;     /* SCN_KNOB_INT */
    int power_of_two; /* SCN_KNOB_INT: only 0 and powers of two */
    const char *word; /* SCN_KNOB_INT: a name also allowed ("object"), or NULL */
    int word_value;
    const char *const *names; /* SCN_KNOB_ENUM, NULL-terminated */
    int enum_base;            /* the field's value for names[0] */
    /* The value a field left at 0 (unset) resolves to; default_of, when set,
     * computes it from the knobs before this one instead. */
    int dflt;
    int (*default_of)(const struct scn_quality *q);
    /* 0 is a value of its own, not "unset": whether the knob is set is
     * its bit in scn_quality.given. */
    bool zero_is_a_value;
    /* Set by a preset: the renderer may choose a sounder value for its
     * driver (scn_quality.filter_from_preset); given by name: it may not. */
    bool preset_is_a_hint;
    int preset[SCN_PRESET_COUNT]; /* each preset's value, or SCN_KNOB_KEEP */
    /* The bench sweep's values (as --set writes them) and when it sweeps. */
    const char *sweep[SCN_KNOB_MAX_SWEEP + 1];
    unsigned affects; /* SCN_KNOB_AFFECTS_* */
    /* The knob matters to the frame only when this says so (NULL: always). */
    bool (*matters)(const struct scn_quality *q);
    const char *doc;
};

extern const struct scn_quality_knob scn_quality_knobs[];
extern const int scn_quality_knob_count;

/* The row named name, or NULL. */
const struct scn_quality_knob *scn_quality_knob_find(const char *name);
/* The knob's value in q (for an enum, the field's enum value). */
int scn_quality_knob_get(const struct scn_quality_knob *k, const struct scn_quality *q);
void scn_quality_knob_set(const struct scn_quality_knob *k, struct scn_quality *q, int value);
/* value as a scene file writes it ("per_pixel", "true", "object", "30"),
 * into buf; returns buf. */
const char *scn_quality_knob_format(const struct scn_quality_knob *k, int value, char *buf,
                                    size_t size);
/* Whether value is one the parser accepts for k. */
bool scn_quality_knob_valid(const struct scn_quality_knob *k, int value);

struct scn_check;
struct scn_doc_node;
/* The scene's quality, in one pass and one order: the scene file's own
 * "quality" keys, then the preset (`--quality NAME`; NULL: none), then
 * every `--set quality.*` (whatever their order on the command line), then
 * each knob still unset at its default (a default_of reads the knobs as
 * they end up). n is the document's "quality" mapping, NULL when it has
 * none; a key's origin (scene_doc.h: -1 the file, i >= 0 overrides[i],
 * inherited from the mapping a --set wrote whole) says which pass it
 * belongs to. Messages: scene_check.h's; an unknown preset is "--quality
 * NAME: unknown preset (expected draft, default, high or reference)". */
int scn_quality_resolve(const struct scn_check *c, const struct scn_doc_node *n,
                        const char *preset, struct scn_quality *q);

/* -v's line: "quality: sphere_slices=48 sphere_stacks=24 ..." (every knob
 * of q, as --set quality.KEY=VALUE takes it), a newline after. */
void scn_quality_describe(const struct scn_quality *q, FILE *out);

/* The table as Markdown (`scene quality`): a row per knob. */
void scn_quality_write_doc(FILE *out);

#endif
