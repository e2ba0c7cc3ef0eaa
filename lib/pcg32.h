/* pcg32.h - PCG32 (XSH RR 64/32) exactly as pbrt-v3's RNG uses it. */
#ifndef ZT_PCG32_H
#define ZT_PCG32_H

#include <stddef.h>
#include <stdint.h>

#define ZT_PCG32_DEFAULT_STATE 0x853c49e6748fea9bULL
#define ZT_PCG32_DEFAULT_INC   0xda3e39cb94b95bdbULL
#define ZT_PCG32_MULT          0x5851f42d4c957f2dULL

typedef struct zt_pcg32 {
    uint64_t state, inc;
} zt_pcg32;

/* pbrt-v3's default-constructed RNG. */
static inline void zt_pcg32_default(zt_pcg32 *r)
{
    r->state = ZT_PCG32_DEFAULT_STATE;
    r->inc = ZT_PCG32_DEFAULT_INC;
}

/* The output permutation of one state: xorshift high, random rotation. */
static inline uint32_t zt_pcg32_output(uint64_t old)
{
    uint32_t x = (uint32_t)(((old >> 18) ^ old) >> 27);
    uint32_t rot = (uint32_t)(old >> 59);
    return (x >> rot) | (x << ((0u - rot) & 31u));
}

static inline uint32_t zt_pcg32_next(zt_pcg32 *r)
{
    uint64_t old = r->state;
    r->state = old * ZT_PCG32_MULT + r->inc;
    return zt_pcg32_output(old);
}

/* pbrt-v3's UniformFloat: min(1 - 2^-24, next() * 2^-32) in float. */
static inline float zt_pcg32_float(zt_pcg32 *r)
{
    float f = (float)zt_pcg32_next(r) * 0x1p-32f;
    return f < 0x1.fffffep-1f ? f : 0x1.fffffep-1f;
}

/* pbrt-v3's SetSequence(seq): two draws. */
void zt_pcg32_set_sequence(zt_pcg32 *r, uint64_t seq);

#endif
