/* suggest.h -- "did you mean" for a mistyped name: the closest of the
 * known names by edit distance, when one is close enough to be the name
 * meant.
 *
 *     const char *near = scn_suggest("glas", names, count);   // "glass"
 *     scn_suggest_text(near, buf, sizeof buf);  // "did you mean 'glass'? "
 */
#ifndef SCN_SUGGEST_H
#define SCN_SUGGEST_H

#include <stddef.h>

/* Names longer than this are never compared (the distance table is
 * bounded); no scene name or key is near it. */
#define SCN_SUGGEST_MAX_LEN 64

/* The optimal string alignment distance of a and b: insertions, deletions,
 * substitutions and swaps of two neighbouring characters each count one
 * ("attenuatoin" is one from "attenuation"). SIZE_MAX when either is longer
 * than SCN_SUGGEST_MAX_LEN. */
size_t scn_edit_distance(const char *a, const char *b);

/* The most edits a name of `length` bytes may be from a suggestion: one per
 * three characters, at least one ("glas" -> "glass", not "gold"). */
size_t scn_suggest_threshold(size_t length);

/* Of names[0..count) (NULL entries skipped), the one closest to name within
 * the threshold, the first of equally close ones; NULL when none is close
 * or name is itself among them. */
const char *scn_suggest(const char *name, const char *const *names, int count);

/* The same over names kept in records: first points at the name field of
 * the first of count records, stride bytes apart (an array of structs). */
const char *scn_suggest_in(const char *name, const char *const *first, size_t stride,
                           int count);

/* The same for a NULL-terminated list. */
const char *scn_suggest_list(const char *name, const char *const *names);

/* "did you mean 'NEAR'? " into buf, or "" when near is NULL: the start of a
 * message's parenthesis, "(did you mean 'glass'? expected one of: ...)".
 * Returns buf. */
const char *scn_suggest_text(const char *near, char *buf, size_t size);

#endif /* SCN_SUGGEST_H */
