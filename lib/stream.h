/* stream.h - pbrt-v3's RNG draws as PBRT3 mode's loops make them: the
 * generator's state in a local variable (a register) for the length of a
 * loop, the bounded draw without division, and jumps over draws whose
 * value is known.  The draws are the very same as pbrt-v3's, in the same
 * order; only how they are computed differs. */
#ifndef ZT_STREAM_H
#define ZT_STREAM_H

#include <stdint.h>

#include "pcg32.h"

/* One draw: the output of *s, which steps once (inc is the stream's
 * increment).  Called on a local copy of the state, it stays in a
 * register. */
static inline uint32_t zt_draw(uint64_t *s, uint64_t inc)
{
    uint64_t old = *s;
    *s = old * ZT_PCG32_MULT + inc;
    return zt_pcg32_output(old);
}

/* ------------------------------------------------ bounded draws, fast */

/* Lemire, Kaser and Kurz (2019), "Faster remainder by direct computation":
 * with M = floor((2^64 - 1) / b) + 1, a % b == ((M * a mod 2^64) * b) >> 64
 * for every 32-bit a and b >= 1.  M is computed once per bound (the
 * shuffles use the same bounds every pixel), so the draw has no division.
 * b = 1 gives M = 0 and the right answer 0. */
static inline uint64_t zt_fastmod_magic(uint32_t b)
{
    return UINT64_MAX / b + 1u;
}

/* (lo * b) >> 64, which is < b.  The result is 64 bits wide so that a
 * caller adding it to a pointer needs no zero-extension. */
static inline uint64_t zt_mulhi64_32(uint64_t lo, uint32_t b)
{
#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__)
    /* One mulq.  (Written as (unsigned __int128)lo * b, GCC 12 turns the
     * falling bound of a shuffle loop into a 128-bit induction variable:
     * three more instructions per draw.) */
    uint64_t hi, low;
    __asm__("mulq %3" : "=a"(low), "=d"(hi) : "0"(lo), "rm"((uint64_t)b) : "cc");
    (void)low;
    return hi;
#elif defined(__SIZEOF_INT128__)
    /* One 64x64 -> 128 multiply. */
    __extension__ typedef unsigned __int128 zt_u128;
    return (uint64_t)(((zt_u128)lo * b) >> 64);
#else
    /* (lo * b) >> 64 in two 32x32 halves. */
    uint64_t p0 = (lo & 0xffffffffu) * b;
    uint64_t p1 = (lo >> 32) * b;
    return (p1 + (p0 >> 32)) >> 32;
#endif
}

static inline uint64_t zt_fastmod(uint32_t a, uint64_t magic, uint32_t b)
{
    return zt_mulhi64_32(magic * a, b);
}

/* pbrt-v3's UniformUInt32(b): threshold = 2^32 mod b; draw r until
 * r >= threshold; return r % b (< b, in 64 bits as above).  threshold < b,
 * so r >= b passes without computing it: the rejection test costs one
 * compare in all but a b / 2^32 fraction of draws.
 * magic = zt_fastmod_magic(b). */
static inline uint64_t zt_draw_bounded(uint64_t *s, uint64_t inc, uint32_t b,
                                       uint64_t magic)
{
    uint32_t r = zt_draw(s, inc);
    if (r < b) {
        uint32_t threshold = (uint32_t)zt_fastmod(0u - b, magic, b);
        while (r < threshold)
            r = zt_draw(s, inc);
    }
    return zt_fastmod(r, magic, b);
}

/* The same for bounds without a precomputed magic: the remainder by
 * division (one per draw, and one more on the rare r < b). */
static inline uint32_t zt_draw_bounded_div(uint64_t *s, uint64_t inc, uint32_t b)
{
    uint32_t r = zt_draw(s, inc);
    if (r < b) {
        uint32_t threshold = (0u - b) % b;
        while (r < threshold)
            r = zt_draw(s, inc);
    }
    return r % b;
}

/* ------------------------------------------------------------- jumps */

/* k steps of the LCG as one affine map: s -> mult * s + plus. */
typedef struct zt_jump {
    uint64_t mult, plus;
} zt_jump;

/* The map of k steps for increment inc, in O(log k) (Brown, "Random
 * number generation with arbitrary strides", 1994). */
zt_jump zt_jump_of(uint64_t inc, uint64_t k);

static inline uint64_t zt_jump_apply(zt_jump j, uint64_t s)
{
    return j.mult * s + j.plus;
}

#endif
