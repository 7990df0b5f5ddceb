/* program_key.c -- a program variant's key: equality, hash and the GLSL
 * #defines it stands for (program_key.h). */
#include "program_key.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene.h" /* SCN_MAX_LIGHTS */

bool scn_program_key_equal(const struct scn_program_key *a, const struct scn_program_key *b)
{
    return a->features == b->features && a->env_kinds == b->env_kinds;
}

/* FNV-1a over the two fields' bytes, in a fixed order so the hash does not
 * depend on the struct's padding or the host's byte order. */
uint32_t scn_program_key_hash(const struct scn_program_key *key)
{
    const uint32_t fields[2] = {key->features, key->env_kinds};
    uint32_t h = 2166136261u;
    for (int f = 0; f < 2; f++)
        for (int byte = 0; byte < 4; byte++) {
            h ^= (fields[f] >> (8 * byte)) & 0xffu;
            h *= 16777619u;
        }
    return h;
}

/* snprintf onto the end of what is written so far; with a NULL buffer only
 * counts, so one function measures the string and then fills it. */
struct define_writer {
    char *buf;
    size_t size, length;
};

static void put(struct define_writer *w, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void put(struct define_writer *w, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *at = w->buf ? w->buf + w->length : NULL;
    size_t room = w->buf ? w->size - w->length : 0;
    int n = vsnprintf(at, room, fmt, ap);
    va_end(ap);
    if (n > 0)
        w->length += (size_t)n;
}

static void write_defines(const struct scn_program_key *key, struct define_writer *w)
{
    uint32_t f = key->features;
    put(w, "#define SCN_LIGHTING_PER_VERTEX %d\n", (f & SCN_PROGRAM_LIGHTING_PER_VERTEX) != 0);
    put(w, "#define SCN_FRESNEL_EXACT %d\n", (f & SCN_PROGRAM_FRESNEL_EXACT) != 0);
    put(w, "#define SCN_MAX_LIGHTS %d\n", SCN_MAX_LIGHTS);
    /* Every program sees SCN_SPHERE_IMPOSTOR and SCN_WATER_PER_PIXEL
     * defined (0 or 1), so an effect may test them with #if whatever its
     * capabilities. */
    bool impostor = (f & SCN_PROGRAM_SPHERE_IMPOSTOR) != 0;
    put(w, "#define SCN_SPHERE_IMPOSTOR %d\n", impostor);
    if (impostor)
        put(w, "#define SCN_IMPOSTOR_COVERAGE %d\n", (f & SCN_PROGRAM_IMPOSTOR_COVERAGE) != 0);
    put(w, "#define SCN_WATER_PER_PIXEL %d\n", (f & SCN_PROGRAM_WATER_PER_PIXEL) != 0);
    if (key->env_kinds != SCN_PROGRAM_ENV_KINDS_ALL)
        put(w, "#define SCN_ENV_KINDS %u\n", (unsigned)key->env_kinds);
}

int scn_program_key_defines(const struct scn_program_key *key, char **out,
                            struct scn_error *err)
{
    struct define_writer measure = {NULL, 0, 0};
    write_defines(key, &measure);
    struct define_writer fill = {malloc(measure.length + 1), measure.length + 1, 0};
    if (!fill.buf)
        return scn_fail(err, "out of memory writing a program's defines");
    fill.buf[0] = '\0';
    write_defines(key, &fill);
    *out = fill.buf;
    return 0;
}
