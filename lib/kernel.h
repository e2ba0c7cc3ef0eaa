/* kernel.h - PIXEL mode's per-point pipeline and its bulk forms.
 *
 * Point q of a dimension (q counts samples, or samples * n + element for
 * arrays) is point g = base | q of a 2^bits range (base is 0, or under
 * ZT_FLAG_BLUE_NOISE the pixel's place in its tile):
 *   j = nested uniform permutation of g within 2^bits  (keys perm, low)
 *   x = Van der Corput of j, y = second Sobol' coordinate of j
 *   each scrambled: Owen (keys x, y), XOR, or none
 *   float = top 24 bits, truncated
 * The scalar functions here define the values.  The bulk forms compute
 * the very same bits eight at a time where the CPU has AVX2:
 *   zt_fill_*       one pattern, consecutive points (a block of samples)
 *   zt_fill_dims_*  one point, eight patterns (a sample's dimensions)
 *   zt_query_*      independent (pixel, sample, dimension) queries (keys.h)
 * tests/test_kernel.c holds every vector path to its scalar definition. */
#ifndef ZT_KERNEL_H
#define ZT_KERNEL_H

#include <stddef.h>
#include <stdint.h>

#include "convert.h"
#include "owen.h"
#include "zerotwo.h"

typedef struct zt_keys {
    uint32_t perm, low; /* the shuffle: bits above the low three, the low three */
    uint32_t x, y;      /* the scrambles of the two coordinates */
} zt_keys;

/* How one dimension (or array) maps indices to points. */
typedef struct zt_pattern {
    zt_keys k;
    uint32_t base; /* or'ed into the index (0 unless blue noise) */
    unsigned bits; /* the permutation acts on [0, 2^bits), 0..32 */
    int shuffle;   /* 0: identity permutation (ZT_FLAG_NO_SHUFFLE) */
    int scramble;  /* ZT_SCRAMBLE_OWEN, _XOR or _NONE */
} zt_pattern;

/* The sequence index of point q: bit b of the result is g's bit b flipped
 * by a function of g's bits above b (within 2^bits). */
static inline uint32_t zt_pattern_index(const zt_pattern *p, uint32_t q)
{
    uint32_t g = p->base | q;
    if (!p->shuffle)
        return g;
    return zt_index_perm(g, p->k.perm, p->k.low, p->bits);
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

/* ------------------------------------------- one pattern, many points */

/* out[e] = point base + e, e < n (base + n <= 2^bits; base is q, the
 * pattern's own base is added as always). */
void zt_fill_1d(const zt_pattern *p, uint32_t base, uint32_t n, float *out);
void zt_fill_2d(const zt_pattern *p, uint32_t base, uint32_t n, zt_float2 *out);
/* The same with x and y written to separate arrays. */
void zt_fill_2d_split(const zt_pattern *p, uint32_t base, uint32_t n, float *xs,
                      float *ys);

/* ----------------------------------------- one point, many patterns */

/* Eight patterns that share all but their keys (eight dimensions of a
 * pixel), the keys by field. */
typedef struct zt_dims {
    uint32_t perm[8], low[8], x[8], y[8];
    uint32_t base;
    unsigned bits;
    int shuffle, scramble;
} zt_dims;

/* The keys of lane d. */
static inline zt_pattern zt_dims_pattern(const zt_dims *p, unsigned d)
{
    zt_pattern pat;
    pat.k.perm = p->perm[d];
    pat.k.low = p->low[d];
    pat.k.x = p->x[d];
    pat.k.y = p->y[d];
    pat.base = p->base;
    pat.bits = p->bits;
    pat.shuffle = p->shuffle;
    pat.scramble = p->scramble;
    return pat;
}

/* out[d * stride] = point q of lane d's pattern, for the eight lanes (the
 * stride of the cache: one value of each of eight dimensions). */
void zt_fill_dims_1d(const zt_dims *p, uint32_t q, float *out, size_t stride);
void zt_fill_dims_2d(const zt_dims *p, uint32_t q, float *xs, float *ys, size_t stride);

/* ---------------------------------------------------------- the tests */

/* The implementations behind the bulk forms, for the tests that prove
 * they agree.  The _simd forms return 0 (and write nothing) without
 * AVX2. */
void zt_fill_1d_scalar(const zt_pattern *p, uint32_t base, uint32_t n, float *out);
void zt_fill_2d_scalar(const zt_pattern *p, uint32_t base, uint32_t n, zt_float2 *out);
void zt_fill_2d_split_scalar(const zt_pattern *p, uint32_t base, uint32_t n, float *xs,
                             float *ys);
int zt_fill_1d_simd(const zt_pattern *p, uint32_t base, uint32_t n, float *out);
int zt_fill_2d_simd(const zt_pattern *p, uint32_t base, uint32_t n, zt_float2 *out);
int zt_fill_2d_split_simd(const zt_pattern *p, uint32_t base, uint32_t n, float *xs,
                          float *ys);
void zt_fill_dims_1d_scalar(const zt_dims *p, uint32_t q, float *out, size_t stride);
void zt_fill_dims_2d_scalar(const zt_dims *p, uint32_t q, float *xs, float *ys, size_t stride);
int zt_fill_dims_1d_simd(const zt_dims *p, uint32_t q, float *out, size_t stride);
int zt_fill_dims_2d_simd(const zt_dims *p, uint32_t q, float *xs, float *ys, size_t stride);

#endif
