/* hash64.c -- see hash64.h. */
#include "hash64.h"

#include <string.h>

#define PRIME1 0x9E3779B185EBCA87ull
#define PRIME2 0xC2B2AE3D27D4EB4Full
#define PRIME3 0x165667B19E3779F9ull

static uint64_t rotl(uint64_t x, int r)
{
    return (x << r) | (x >> (64 - r));
}

static uint64_t read64(const unsigned char *p)
{
    uint64_t v;
    memcpy(&v, p, sizeof v); /* unaligned, native order: the cache is local */
    return v;
}

static uint64_t round64(uint64_t lane, uint64_t word)
{
    return rotl(lane + word * PRIME2, 31) * PRIME1;
}

static void block(struct scn_hash64 *h, const unsigned char *p)
{
    for (int i = 0; i < 4; i++)
        h->lane[i] = round64(h->lane[i], read64(p + 8 * i));
}

void scn_hash64_begin(struct scn_hash64 *h)
{
    memset(h, 0, sizeof *h);
    h->lane[0] = PRIME1 + PRIME2;
    h->lane[1] = PRIME2;
    h->lane[2] = 0;
    h->lane[3] = 0 - PRIME1;
}

void scn_hash64_add(struct scn_hash64 *h, const void *bytes, size_t size)
{
    const unsigned char *p = bytes;
    h->total += size;
    if (h->pending_size) {
        size_t take = 32 - h->pending_size < size ? 32 - h->pending_size : size;
        memcpy(h->pending + h->pending_size, p, take);
        h->pending_size += take;
        p += take;
        size -= take;
        if (h->pending_size < 32)
            return;
        block(h, h->pending);
        h->pending_size = 0;
    }
    for (; size >= 32; p += 32, size -= 32)
        block(h, p);
    memcpy(h->pending, p, size);
    h->pending_size = size;
}

uint64_t scn_hash64_end(const struct scn_hash64 *h)
{
    uint64_t v = rotl(h->lane[0], 1) + rotl(h->lane[1], 7) + rotl(h->lane[2], 12) +
                 rotl(h->lane[3], 18);
    for (int i = 0; i < 4; i++)
        v = (v ^ round64(0, h->lane[i])) * PRIME1 + PRIME3;
    v += h->total;
    /* The tail, a byte at a time: at most 31 of them. */
    for (size_t i = 0; i < h->pending_size; i++)
        v = rotl(v ^ (h->pending[i] * PRIME3), 11) * PRIME1;
    v ^= v >> 33;
    v *= PRIME2;
    v ^= v >> 29;
    v *= PRIME3;
    v ^= v >> 32;
    return v;
}
