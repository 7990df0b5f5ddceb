/* program_share.h -- linked GL programs shared by the scenes of a batch
 * (`scene render a.json b.json -o DIR/`), keyed by the exact assembled
 * sources of both stages (shader_source.h, defines included): a program is
 * reused exactly when its sources are byte-identical, so an edited file,
 * another quality switch or another variant key simply misses.
 *
 * The table only keeps names: it calls no GL, so its logic is testable
 * without a context. The caller compiles, snapshots uniforms
 * (uniform_snapshot.h) and deletes (scn_program_share_free's callback,
 * called while the context that made the programs is current).
 *
 * A program is handed to one holder at a time: two effects of one scene
 * could have identical sources, and each sets its own uniforms. Not
 * thread-safe (one batch's render thread). */
#ifndef SCN_PROGRAM_SHARE_H
#define SCN_PROGRAM_SHARE_H

#include <stdbool.h>

#include "error.h"

struct scn_program_share;

/* What the table keeps for one program besides its sources. */
struct scn_shared_program {
    unsigned int program; /* the GL name; never 0 */
    void *snapshot;       /* the caller's (its uniforms' values after link) */
};

/* NULL when out of memory. */
struct scn_program_share *scn_program_share_new(void);
/* Hand every program to delete_program (NULL: forget them), then free the
 * table; NULL share: nothing. */
void scn_program_share_free(struct scn_program_share *share,
                            void (*delete_program)(const struct scn_shared_program *p, void *ctx),
                            void *ctx);

/* A program linked from exactly these sources that nobody holds: 1 with
 * *out filled and the program now held by the caller; 0 when there is
 * none (a miss, or every match held). */
int scn_program_share_take(struct scn_program_share *share, const char *vertex_source,
                           const char *fragment_source, struct scn_shared_program *out);
/* Keep a newly linked program under its sources, held by the caller until
 * released; -1 (out of memory, or program already kept) with err filled
 * and the table unchanged: the caller still owns the program. */
int scn_program_share_put(struct scn_program_share *share, const char *vertex_source,
                          const char *fragment_source, const struct scn_shared_program *p,
                          struct scn_error *err);
/* Give a held program back for the next holder: true when the table keeps
 * it (it deletes it at the end), false when it does not (the caller owns
 * it and deletes it). */
bool scn_program_share_release(struct scn_program_share *share, unsigned int program);

/* How many programs the table keeps (held or not). */
int scn_program_share_count(const struct scn_program_share *share);

#endif /* SCN_PROGRAM_SHARE_H */
