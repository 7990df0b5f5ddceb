/* fuzz_memory.h -- the fuzz targets that decode from a FILE * (the PNG and
 * OpenEXR decoders): libFuzzer's input opened as a read-only stream. */
#ifndef SCN_FUZZ_MEMORY_H
#define SCN_FUZZ_MEMORY_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* data[0..size) as a stream, or NULL. fmemopen takes a writable pointer
 * even for "rb", so the stream reads a copy (libFuzzer's buffer stays
 * const), returned in *copy for fuzz_memory_close. */
static inline FILE *fuzz_memory_open(const uint8_t *data, size_t size, unsigned char **copy)
{
    *copy = malloc(size ? size : 1);
    if (!*copy)
        return NULL;
    memcpy(*copy, data, size);
    FILE *f = fmemopen(*copy, size, "rb");
    if (!f) {
        free(*copy);
        *copy = NULL;
    }
    return f;
}

static inline void fuzz_memory_close(FILE *f, unsigned char *copy)
{
    fclose(f);
    free(copy);
}

#endif /* SCN_FUZZ_MEMORY_H */
