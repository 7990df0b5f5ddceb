/* program_cache.c -- programs by (effect, variant key) (program_cache.h).
 * A scene has a handful of programs, so a linear scan with the hash as the
 * quick rejection is all the lookup needs. */
#include "program_cache.h"

#include <stdlib.h>

static int find_index(const struct scn_program_cache *cache, int effect,
                      const struct scn_program_key *key)
{
    uint32_t hash = scn_program_key_hash(key);
    for (int i = 0; i < cache->count; i++) {
        const struct scn_program_entry *entry = &cache->entries[i];
        if (entry->hash == hash && entry->effect == effect &&
            scn_program_key_equal(&entry->key, key))
            return i;
    }
    return -1;
}

void *scn_program_cache_find(const struct scn_program_cache *cache, int effect,
                             const struct scn_program_key *key)
{
    int i = find_index(cache, effect, key);
    return i < 0 ? NULL : cache->entries[i].value;
}

int scn_program_cache_add(struct scn_program_cache *cache, int effect,
                          const struct scn_program_key *key, void *value, struct scn_error *err)
{
    if (find_index(cache, effect, key) >= 0)
        return scn_fail(err, "program variant of effect %d stored twice", effect);
    if (cache->count == cache->capacity) {
        int capacity = cache->capacity ? 2 * cache->capacity : 8;
        struct scn_program_entry *grown =
            realloc(cache->entries, (size_t)capacity * sizeof *grown);
        if (!grown)
            return scn_fail(err, "out of memory caching a program");
        cache->entries = grown;
        cache->capacity = capacity;
    }
    cache->entries[cache->count++] = (struct scn_program_entry){
        .effect = effect, .key = *key, .hash = scn_program_key_hash(key), .value = value};
    return 0;
}

void scn_program_cache_clear(struct scn_program_cache *cache,
                             void (*free_value)(const struct scn_program_entry *entry, void *ctx),
                             void *ctx)
{
    for (int i = 0; free_value && i < cache->count; i++)
        free_value(&cache->entries[i], ctx);
    free(cache->entries);
    cache->entries = NULL;
    cache->count = cache->capacity = 0;
}
