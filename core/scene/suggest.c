/* suggest.c -- edit distance and the closest known name (suggest.h). */
#include "suggest.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

static size_t min2(size_t a, size_t b)
{
    return a < b ? a : b;
}

size_t scn_edit_distance(const char *a, const char *b)
{
    size_t n = strlen(a), m = strlen(b);
    if (n > SCN_SUGGEST_MAX_LEN || m > SCN_SUGGEST_MAX_LEN)
        return SIZE_MAX;
    /* d[i][j]: the distance of a's first i and b's first j characters. */
    size_t d[SCN_SUGGEST_MAX_LEN + 1][SCN_SUGGEST_MAX_LEN + 1];
    for (size_t i = 0; i <= n; i++)
        d[i][0] = i;
    for (size_t j = 0; j <= m; j++)
        d[0][j] = j;
    for (size_t i = 1; i <= n; i++)
        for (size_t j = 1; j <= m; j++) {
            size_t cost = a[i - 1] != b[j - 1];
            size_t best = min2(min2(d[i - 1][j] + 1, d[i][j - 1] + 1), d[i - 1][j - 1] + cost);
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                best = min2(best, d[i - 2][j - 2] + 1);
            d[i][j] = best;
        }
    return d[n][m];
}

size_t scn_suggest_threshold(size_t length)
{
    return length / 3 > 1 ? length / 3 : 1;
}

const char *scn_suggest_in(const char *name, const char *const *first, size_t stride,
                           int count)
{
    if (!name || !first)
        return NULL;
    size_t limit = scn_suggest_threshold(strlen(name));
    const char *best = NULL;
    size_t best_d = SIZE_MAX;
    const char *record = (const char *)first;
    for (int i = 0; i < count; i++, record += stride) {
        const char *candidate;
        memcpy(&candidate, record, sizeof candidate);
        if (!candidate)
            continue;
        size_t d = scn_edit_distance(name, candidate);
        if (d == 0)
            return NULL; /* known: nothing to suggest */
        if (d <= limit && d < best_d) {
            best = candidate;
            best_d = d;
        }
    }
    return best;
}

const char *scn_suggest(const char *name, const char *const *names, int count)
{
    return scn_suggest_in(name, names, sizeof *names, count);
}

const char *scn_suggest_list(const char *name, const char *const *names)
{
    int count = 0;
    while (names[count])
        count++;
    return scn_suggest(name, names, count);
}

const char *scn_suggest_text(const char *near, char *buf, size_t size)
{
    if (near)
        snprintf(buf, size, "did you mean '%s'? ", near);
    else if (size > 0)
        buf[0] = '\0';
    return buf;
}
