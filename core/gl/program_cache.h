/* program_cache.h -- compiled programs by (effect, variant key): the
 * renderer asks for the program of a key and compiles only on a miss, so
 * each distinct key of an effect is compiled once however many objects or
 * passes use it. The cache owns nothing GL: it maps keys to the caller's
 * values (the renderer's struct gpu_program) and hands them back to free. */
#ifndef SCN_PROGRAM_CACHE_H
#define SCN_PROGRAM_CACHE_H

#include <stdint.h>

#include "error.h"
#include "program_key.h"

struct scn_program_entry {
    int effect;                 /* the plan's effect index */
    struct scn_program_key key;
    uint32_t hash;              /* scn_program_key_hash(&key) */
    void *value;                /* the caller's, owned by the cache's user */
};

struct scn_program_cache {
    struct scn_program_entry *entries;
    int count, capacity;
};

/* The value stored for (effect, key), or NULL. */
void *scn_program_cache_find(const struct scn_program_cache *cache, int effect,
                             const struct scn_program_key *key);
/* Store value for (effect, key), which must not be there yet; -1 (out of
 * memory, or the key already stored) with err filled, the cache unchanged. */
int scn_program_cache_add(struct scn_program_cache *cache, int effect,
                          const struct scn_program_key *key, void *value, struct scn_error *err);
/* Forget every entry, first handing each value to free_value (may be NULL). */
void scn_program_cache_clear(struct scn_program_cache *cache,
                             void (*free_value)(const struct scn_program_entry *entry, void *ctx),
                             void *ctx);

#endif /* SCN_PROGRAM_CACHE_H */
