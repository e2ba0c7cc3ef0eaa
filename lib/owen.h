/* owen.h - hash-based Owen (nested uniform) scrambling, the nested index
 * permutation (the shuffle), and the hashes of PIXEL mode. */
#ifndef ZT_OWEN_H
#define ZT_OWEN_H

#include <stdint.h>

#include "bits.h"
#include "low3.h"

/* A 64-bit finalizer (splitmix64's): a bijection whose every output bit
 * depends on every input bit.  PIXEL mode makes its seed words with it
 * (keys.h), and zt_sobol02_owen its two keys. */
static inline uint64_t zt_mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/*
 * Nested uniform scrambling in the bit-reversed domain.  Here bit 0 is the
 * most significant digit of the point, so Owen's rule "digit k is flipped
 * by a random function of digits 1..k-1" becomes "bit c is flipped by a
 * function of bits 0..c-1 only", which is what multiplication by an even
 * constant, addition and multiplication by an odd constant do: carries
 * only move upward.  The constants are Vegdahl's improved Laine-Karras hash
 * ("Building a Better LK Hash", 2021); the original LK constants leave
 * about half of the low-8-bit outcomes unreachable, this one does not
 * (tests/test_owen.c checks per-bit uniformity across keys).
 */
static inline uint32_t zt_owen_rev(uint32_t x, uint32_t key)
{
    x ^= x * 0x3d20adeau;
    x += key;
    x *= (key >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return x;
}

/* Owen scrambling of a point's 32-bit value v (bit 31 most significant). */
static inline uint32_t zt_owen32(uint32_t v, uint32_t key)
{
    return zt_reverse32(zt_owen_rev(zt_reverse32(v), key));
}

/* A 32-bit integer hash, a bijection with full avalanche (the "lowbias32"
 * constants of Chris Wellons' hash-prospector, a published search for
 * such hashes).  The keys of PIXEL mode and the flips of the shuffle's
 * low levels come from it: 32-bit words, so that eight of them are
 * hashed at once in an AVX2 register. */
static inline uint32_t zt_hash32(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

/*
 * The nested hash of the sample-order shuffle, in the bit-reversed domain
 * (bit c flipped by a function of bits 0..c-1 only): zt_owen_rev's steps
 * with the key added first.  The difference matters for indices: a small
 * index, bit-reversed, has its digits at the top of the word and zeros
 * below, and an x ^= x * c on zeros is zero, so in zt_owen_rev the first
 * step does nothing there and two keys give related permutations.  Adding
 * the key first puts key bits under the digits, which every later step
 * carries upward.  Measured (tests/test_shuffle.c builds the model): the
 * pairs of dimensions whose points fill few cells of a grid occur as often
 * as with independent random flips, where zt_owen_rev's order gave 2.6x to
 * 5x as many.
 */
static inline uint32_t zt_nest_rev(uint32_t x, uint32_t key)
{
    x += key;
    x ^= x * 0x3d20adeau;
    x *= (key >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return x;
}

/* The nested permutation of the L <= 3 low bits of an index: level t
 * (bit L-1-t) is flipped by bit (2^t - 1 + the t bits above it) of f.
 * With L = 3 that is the 7 flip decisions of a 3-level binary tree. */
static inline uint32_t zt_low3_perm(uint32_t l, uint32_t f, unsigned L)
{
    uint32_t out = 0;
    unsigned t;
    for (t = 0; t < L; ++t) {
        unsigned bit = L - 1u - t;
        unsigned node = (1u << t) - 1u + (l >> (L - t));
        out |= (((l >> bit) ^ (f >> node)) & 1u) << bit;
    }
    return out;
}

/* The flip decisions of the low three levels below prefix hi: 7 bits of a
 * strong hash of hi ^ key. */
static inline uint32_t zt_low3_flips(uint32_t hi, uint32_t key)
{
    return zt_hash32(hi ^ key) & 0x7fu;
}

/* The bits above the low three: the nested hash of hi (0 <= hi < 2^nb,
 * 1 <= nb <= 29), its digits moved to the top of the word so that the
 * garbage bits below fall off again. */
static inline uint32_t zt_index_high(uint32_t hi, uint32_t key, unsigned nb)
{
    return zt_reverse32(zt_nest_rev(zt_reverse32(hi << (32u - nb)), key)) >> (32u - nb);
}

/*
 * The sample-order shuffle: a nested uniform permutation of [0, 2^bits)
 * (Burley 2020's "shuffle"), so every aligned block of 2^m indices maps
 * onto an aligned block of 2^m indices.  Two parts, so that the eight
 * indices of an aligned block share the dearer one:
 *   the bits above the low L = min(bits, 3): zt_index_high (key kp);
 *   the low L bits: zt_low3_perm with flips hashed from (hi, kl).
 * Each flip decision depends only on the bits above it, as nesting asks.
 * 0 <= bits <= 32; i < 2^bits.
 */
static inline uint32_t zt_index_perm(uint32_t i, uint32_t kp, uint32_t kl, unsigned bits)
{
    unsigned L = bits < 3u ? bits : 3u;
    uint32_t hi = i >> L; /* L <= 3 */
    uint32_t high = bits > L ? zt_index_high(hi, kp, bits - L) : 0u;
    uint32_t f = zt_low3_flips(hi, kl);
    if (L == 3u) /* the table is zt_low3_perm's (tests/test_kernel.c) */
        return (high << 3) | zt_low3_table[f][i & 7u];
    return (high << L) | zt_low3_perm(i & ((1u << L) - 1u), f, L);
}

/* Second Sobol' coordinate of index i, in the bit-reversed domain.  Its
 * bit j is the XOR of i's bits k over every k whose bits contain j's
 * (k & j == j): a superset-sum over GF(2) on 5-bit positions, done in five
 * shift-mask-xor steps, one per position bit t (bit k takes bit k + t for
 * every k without bit t).  zt_reverse32 of this is the Gray-code loop's
 * y for natural-order index i. */
static inline uint32_t zt_sobol1_rev(uint32_t i)
{
    i ^= (i >> 1) & 0x55555555u;
    i ^= (i >> 2) & 0x33333333u;
    i ^= (i >> 4) & 0x0f0f0f0fu;
    i ^= (i >> 8) & 0x00ff00ffu;
    i ^= (i >> 16) & 0x0000ffffu;
    return i;
}

#endif
