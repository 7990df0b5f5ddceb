/* hash64.h -- a 64-bit hash of bytes fed in pieces, for the texture
 * cache's content checks (texcache.h): four independent lanes of
 * multiply-rotate rounds over 32-byte blocks, then a final avalanche, so it
 * runs at several bytes a cycle over a decoded texture. Not cryptographic:
 * it tells a changed or damaged file from the one that was cached, not a
 * forgery made to collide. */
#ifndef SCN_HASH64_H
#define SCN_HASH64_H

#include <stddef.h>
#include <stdint.h>

struct scn_hash64 {
    uint64_t lane[4];
    unsigned char pending[32]; /* a block not yet full */
    size_t pending_size;
    uint64_t total;
};

void scn_hash64_begin(struct scn_hash64 *h);
void scn_hash64_add(struct scn_hash64 *h, const void *bytes, size_t size);
/* The same value whatever the pieces' sizes were. */
uint64_t scn_hash64_end(const struct scn_hash64 *h);

#endif /* SCN_HASH64_H */
