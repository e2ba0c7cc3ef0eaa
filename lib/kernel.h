/* kernel.h - PIXEL mode's per-point pipeline and its bulk fills.
 *
 * Point q of a dimension (q counts samples, or samples * n + element for
 * arrays, in a 2^bits range):
 *   j = nested uniform permutation of q within 2^bits   (key perm; shuffle)
 *   x = Van der Corput of j, y = second Sobol' coordinate of j
 *   each scrambled: Owen (keys x, y), XOR, or none
 *   float = top 24 bits, truncated
 * The scalar functions here define the values; the bulk fills compute the
 * very same bits, eight points at a time where the CPU has AVX2. */
#ifndef ZT_KERNEL_H
#define ZT_KERNEL_H

#include <stdint.h>

#include "convert.h"
#include "owen.h"
#include "zerotwo.h"

typedef struct zt_keys {
    uint32_t perm, x, y;
} zt_keys;

/* How one dimension (or array) maps indices to points. */
typedef struct zt_pattern {
    zt_keys k;
    unsigned bits; /* the permutation acts on [0, 2^bits), 0..32 */
    int shuffle;   /* 0: identity permutation (ZT_FLAG_NO_SHUFFLE) */
    int scramble;  /* ZT_SCRAMBLE_OWEN, _XOR or _NONE */
} zt_pattern;

/* The sequence index of q: bit b of the result is q's bit b flipped by a
 * function of q's bits above b (within 2^bits). */
static inline uint32_t zt_pattern_index(const zt_pattern *p, uint32_t q)
{
    if (!p->shuffle)
        return q;
    return zt_index_perm(q, p->k.perm, p->bits);
}

/* The scrambled 32-bit value whose bit-reversed unscrambled form is r. */
static inline uint32_t zt_pattern_scramble(int scramble, uint32_t r, uint32_t key)
{
    if (scramble == ZT_SCRAMBLE_OWEN)
        return zt_reverse32(zt_owen_rev(r, key));
    if (scramble == ZT_SCRAMBLE_XOR)
        return zt_reverse32(r) ^ key;
    return zt_reverse32(r);
}

static inline float zt_pattern_1d(const zt_pattern *p, uint32_t q)
{
    /* Van der Corput of j, bit-reversed, is j itself. */
    uint32_t j = zt_pattern_index(p, q);
    return zt_float_exact(zt_pattern_scramble(p->scramble, j, p->k.x));
}

static inline zt_float2 zt_pattern_2d(const zt_pattern *p, uint32_t q)
{
    uint32_t j = zt_pattern_index(p, q);
    zt_float2 v;
    v.x = zt_float_exact(zt_pattern_scramble(p->scramble, j, p->k.x));
    v.y = zt_float_exact(zt_pattern_scramble(p->scramble, zt_sobol1_rev(j), p->k.y));
    return v;
}

/* out[e] = point base + e, e < n (base + n <= 2^bits). */
void zt_fill_1d(const zt_pattern *p, uint32_t base, uint32_t n, float *out);
void zt_fill_2d(const zt_pattern *p, uint32_t base, uint32_t n, zt_float2 *out);

/* The same with x and y written to separate arrays. */
void zt_fill_2d_split(const zt_pattern *p, uint32_t base, uint32_t n, float *xs,
                      float *ys);

/* The two implementations behind the fills, for the tests that prove they
 * agree.  zt_fill_*_simd return 0 (and write nothing) without AVX2. */
void zt_fill_1d_scalar(const zt_pattern *p, uint32_t base, uint32_t n, float *out);
void zt_fill_2d_scalar(const zt_pattern *p, uint32_t base, uint32_t n, zt_float2 *out);
int zt_fill_1d_simd(const zt_pattern *p, uint32_t base, uint32_t n, float *out);
int zt_fill_2d_simd(const zt_pattern *p, uint32_t base, uint32_t n, zt_float2 *out);
void zt_fill_2d_split_scalar(const zt_pattern *p, uint32_t base, uint32_t n, float *xs,
                             float *ys);
int zt_fill_2d_split_simd(const zt_pattern *p, uint32_t base, uint32_t n, float *xs,
                          float *ys);

#endif
