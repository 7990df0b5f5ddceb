/* program_share.c -- a batch's linked programs by their sources
 * (program_share.h). A batch has a few dozen programs, so a linear scan
 * with a hash of both sources as the quick rejection is all lookup needs;
 * the sources themselves are compared in full, so a hash collision can
 * never hand out a wrong program. */
#include "program_share.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "hash64.h"

struct entry {
    char *vertex, *fragment;
    uint64_t hash;
    struct scn_shared_program p;
    bool held;
};

struct scn_program_share {
    struct entry *entries;
    int count, capacity;
};

static uint64_t sources_hash(const char *vertex, const char *fragment)
{
    struct scn_hash64 h;
    scn_hash64_begin(&h);
    /* The terminator too: ("ab", "c") and ("a", "bc") differ. */
    scn_hash64_add(&h, vertex, strlen(vertex) + 1);
    scn_hash64_add(&h, fragment, strlen(fragment) + 1);
    return scn_hash64_end(&h);
}

struct scn_program_share *scn_program_share_new(void)
{
    return calloc(1, sizeof(struct scn_program_share));
}

void scn_program_share_free(struct scn_program_share *share,
                            void (*delete_program)(const struct scn_shared_program *p, void *ctx),
                            void *ctx)
{
    if (!share)
        return;
    for (int i = 0; i < share->count; i++) {
        if (delete_program)
            delete_program(&share->entries[i].p, ctx);
        free(share->entries[i].vertex);
        free(share->entries[i].fragment);
    }
    free(share->entries);
    free(share);
}

int scn_program_share_take(struct scn_program_share *share, const char *vertex_source,
                           const char *fragment_source, struct scn_shared_program *out)
{
    uint64_t hash = sources_hash(vertex_source, fragment_source);
    for (int i = 0; i < share->count; i++) {
        struct entry *e = &share->entries[i];
        if (e->held || e->hash != hash || strcmp(e->vertex, vertex_source) != 0 ||
            strcmp(e->fragment, fragment_source) != 0)
            continue;
        e->held = true;
        *out = e->p;
        return 1;
    }
    return 0;
}

static struct entry *find_program(struct scn_program_share *share, unsigned int program)
{
    for (int i = 0; i < share->count; i++)
        if (share->entries[i].p.program == program)
            return &share->entries[i];
    return NULL;
}

int scn_program_share_put(struct scn_program_share *share, const char *vertex_source,
                          const char *fragment_source, const struct scn_shared_program *p,
                          struct scn_error *err)
{
    if (p->program == 0 || find_program(share, p->program))
        return scn_fail(err, "program %u kept twice in the batch's share", p->program);
    if (share->count == share->capacity) {
        int capacity = share->capacity ? 2 * share->capacity : 16;
        struct entry *grown = realloc(share->entries, (size_t)capacity * sizeof *grown);
        if (!grown)
            return scn_fail(err, "out of memory sharing a program");
        share->entries = grown;
        share->capacity = capacity;
    }
    char *vertex = strdup(vertex_source), *fragment = strdup(fragment_source);
    if (!vertex || !fragment) {
        free(vertex);
        free(fragment);
        return scn_fail(err, "out of memory sharing a program");
    }
    share->entries[share->count++] = (struct entry){
        .vertex = vertex, .fragment = fragment,
        .hash = sources_hash(vertex_source, fragment_source), .p = *p, .held = true};
    return 0;
}

bool scn_program_share_release(struct scn_program_share *share, unsigned int program)
{
    struct entry *e = share ? find_program(share, program) : NULL;
    if (!e)
        return false;
    e->held = false;
    return true;
}

int scn_program_share_count(const struct scn_program_share *share)
{
    return share ? share->count : 0;
}
