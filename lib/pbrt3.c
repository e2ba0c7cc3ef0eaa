/* pbrt3.c - ZT_MODE_PBRT3: pbrt-v3's ZeroTwoSequenceSampler, bit for bit.
 *
 * Per pixel, in pbrt-v3's order: each of the D 1D dimensions
 * VanDerCorput(1, spp), each 2D dimension Sobol2D(1, spp), each 1D array
 * VanDerCorput(n, spp), each 2D array Sobol2D(n, spp).  Each draws its
 * scramble(s), fills n*spp values with the Gray-code loop, shuffles each
 * sample's n values, then shuffles the spp blocks of n.  The RNG stream
 * runs across pixels.  What differs from pbrt-v3 is only how the same
 * draws are computed (stream.h) and that errors are returned, not aborts.
 */
#include <stdlib.h>
#include <string.h>

#include "graycode.h"
#include "internal.h"
#include "stream.h"

typedef struct pbrt3_data {
    zt_stream rng;
    int32_t dims;    /* D = sampled_dimensions */
    uint32_t spp;    /* <= 2^31 */
    float *s1d;      /* D * spp */
    zt_float2 *s2d;  /* D * spp */
    float **a1d;     /* per 1D array: spp * n (at least 1 element) */
    zt_float2 **a2d;
    int32_t cap[2];  /* capacity of a1d / a2d */
    uint64_t *magic; /* magic[b] for bounds b = 1 .. n_magic - 1 */
    uint32_t n_magic;
} pbrt3_data;

/* The table covers bounds up to 2^16 (512 KiB at most); larger bounds,
 * whose shuffles are bound by memory traffic anyway, compute theirs. */
#define ZT_MAGIC_TABLE_MAX ((uint32_t)1 << 16)

static inline uint64_t magic_of(const pbrt3_data *p, uint32_t b)
{
    return b < p->n_magic ? p->magic[b] : zt_fastmod_magic(b);
}

/* --------------------------------------------------------------- shuffle */

/* pbrt-v3's Shuffle(samp, count, k): for i < count, other = i +
 * UniformUInt32(count - i), swap the k-element blocks at i and other.  It
 * always spends count bounded draws; with no_shuffle the draws are kept
 * and the swaps skipped. */
#define ZT_DEFINE_SHUFFLE(name, T)                                         \
    static void name(pbrt3_data *p, T *samp, uint32_t count, uint32_t k,   \
                     int swap)                                             \
    {                                                                      \
        uint32_t i, j;                                                     \
        for (i = 0; i < count; ++i) {                                      \
            uint32_t b = count - i;                                        \
            uint32_t other = i + zt_stream_bounded(&p->rng, b, magic_of(p, b)); \
            if (swap && other != i) {                                      \
                T *a = samp + (size_t)k * i, *c = samp + (size_t)k * other; \
                for (j = 0; j < k; ++j) {                                  \
                    T t = a[j];                                            \
                    a[j] = c[j];                                           \
                    c[j] = t;                                              \
                }                                                          \
            }                                                              \
        }                                                                  \
    }
ZT_DEFINE_SHUFFLE(shuffle_1d, float)
ZT_DEFINE_SHUFFLE(shuffle_2d, zt_float2)

/* ----------------------------------------------------- VanDerCorput/Sobol2D */

static void van_der_corput(pbrt3_data *p, uint32_t n, float *out, int swap)
{
    uint32_t scramble = zt_stream_next(&p->rng), i;
    zt_gray_vdc_float(n * p->spp, scramble, out);
    if (n == 1) {
        /* Shuffle(out + i, 1, 1) is one draw of bound 1 (never rejected,
         * result 0): spp draws to skip, nothing to move. */
        zt_stream_skip(&p->rng, p->spp);
    } else {
        for (i = 0; i < p->spp; ++i)
            shuffle_1d(p, out + (size_t)i * n, n, 1, swap);
    }
    shuffle_1d(p, out, p->spp, n, swap);
}

static void sobol_2d(pbrt3_data *p, uint32_t n, zt_float2 *out, int swap)
{
    uint32_t sx = zt_stream_next(&p->rng);
    uint32_t sy = zt_stream_next(&p->rng), i;
    zt_gray_sobol_float(n * p->spp, sx, sy, out);
    if (n == 1) {
        zt_stream_skip(&p->rng, p->spp);
    } else {
        for (i = 0; i < p->spp; ++i)
            shuffle_2d(p, out + (size_t)i * n, n, 1, swap);
    }
    shuffle_2d(p, out, p->spp, n, swap);
}

/* ------------------------------------------------------------ the mode */

/* Make magic[b] exist for every b < want. */
static zt_status grow_magic(pbrt3_data *p, uint32_t want)
{
    uint64_t *m;
    uint32_t b;
    size_t bytes;
    if (want > ZT_MAGIC_TABLE_MAX + 1u)
        want = ZT_MAGIC_TABLE_MAX + 1u;
    if (want <= p->n_magic)
        return ZT_OK;
    if (!zt_mul_size(want, sizeof *m, &bytes))
        return ZT_ERR_TOO_LARGE;
    m = (uint64_t *)realloc(p->magic, bytes);
    if (!m)
        return ZT_ERR_OUT_OF_MEMORY;
    for (b = p->n_magic ? p->n_magic : 1u; b < want; ++b)
        m[b] = zt_fastmod_magic(b);
    m[0] = 0;
    p->magic = m;
    p->n_magic = want;
    return ZT_OK;
}

static void pbrt3_free(pbrt3_data *p, int32_t n1, int32_t n2)
{
    int32_t i;
    if (!p)
        return;
    for (i = 0; i < n1; ++i)
        free(p->a1d[i]);
    for (i = 0; i < n2; ++i)
        free(p->a2d[i]);
    free(p->a1d);
    free(p->a2d);
    free(p->s1d);
    free(p->s2d);
    free(p->magic);
    free(p);
}

static zt_status pbrt3_create(zt_sampler *s)
{
    pbrt3_data *p;
    size_t count, b1, b2;
    zt_pcg32 rng;
    zt_status st;

    p = (pbrt3_data *)calloc(1, sizeof *p);
    if (!p)
        return ZT_ERR_OUT_OF_MEMORY;
    p->dims = s->opt.sampled_dimensions;
    p->spp = (uint32_t)s->opt.samples_per_pixel;
    zt_pcg32_default(&rng);
    zt_stream_reset(&p->rng, &rng);
    if (!zt_mul_size((size_t)p->dims, p->spp, &count) ||
        !zt_mul_size(count, sizeof(float), &b1) ||
        !zt_mul_size(count, sizeof(zt_float2), &b2)) {
        free(p);
        return ZT_ERR_TOO_LARGE;
    }
    p->s1d = (float *)malloc(b1 ? b1 : 1);
    p->s2d = (zt_float2 *)malloc(b2 ? b2 : 1);
    if (!p->s1d || !p->s2d) {
        pbrt3_free(p, 0, 0);
        return ZT_ERR_OUT_OF_MEMORY;
    }
    /* Bounds of the outer shuffle: spp, spp - 1, ..., 1. */
    st = grow_magic(p, p->spp + 1u);
    if (st != ZT_OK) {
        pbrt3_free(p, 0, 0);
        return st;
    }
    s->data = p;
    return ZT_OK;
}

static void pbrt3_destroy(zt_sampler *s)
{
    pbrt3_free((pbrt3_data *)s->data, s->n_arrays[0], s->n_arrays[1]);
    s->data = NULL;
}

static void *dup_bytes(const void *src, size_t bytes)
{
    void *d = malloc(bytes ? bytes : 1);
    if (d && bytes)
        memcpy(d, src, bytes);
    return d;
}

static size_t array_bytes(const pbrt3_data *p, int kind, int32_t n)
{
    /* Checked against the limit at request time: spp * n <= 2^31. */
    size_t elem = kind == 1 ? sizeof(float) : sizeof(zt_float2);
    return (size_t)p->spp * (size_t)n * elem;
}

static zt_status pbrt3_clone(const zt_sampler *src, zt_sampler *dst,
                             uint64_t seed)
{
    const pbrt3_data *p = (const pbrt3_data *)src->data;
    pbrt3_data *q;
    size_t count = (size_t)p->dims * p->spp;
    int32_t i, n1 = src->n_arrays[0], n2 = src->n_arrays[1];
    zt_pcg32 rng;

    q = (pbrt3_data *)calloc(1, sizeof *q);
    if (!q)
        return ZT_ERR_OUT_OF_MEMORY;
    q->dims = p->dims;
    q->spp = p->spp;
    q->s1d = (float *)dup_bytes(p->s1d, count * sizeof(float));
    q->s2d = (zt_float2 *)dup_bytes(p->s2d, count * sizeof(zt_float2));
    q->magic = (uint64_t *)dup_bytes(p->magic, (size_t)p->n_magic * sizeof(uint64_t));
    q->n_magic = p->n_magic;
    q->a1d = (float **)calloc((size_t)(n1 ? n1 : 1), sizeof(float *));
    q->a2d = (zt_float2 **)calloc((size_t)(n2 ? n2 : 1), sizeof(zt_float2 *));
    q->cap[0] = n1;
    q->cap[1] = n2;
    if (!q->s1d || !q->s2d || !q->magic || !q->a1d || !q->a2d) {
        pbrt3_free(q, 0, 0);
        return ZT_ERR_OUT_OF_MEMORY;
    }
    for (i = 0; i < n1; ++i) {
        q->a1d[i] = (float *)dup_bytes(p->a1d[i], array_bytes(p, 1, src->array_size[0][i]));
        if (!q->a1d[i]) {
            pbrt3_free(q, i, 0);
            return ZT_ERR_OUT_OF_MEMORY;
        }
    }
    for (i = 0; i < n2; ++i) {
        q->a2d[i] = (zt_float2 *)dup_bytes(p->a2d[i], array_bytes(p, 2, src->array_size[1][i]));
        if (!q->a2d[i]) {
            pbrt3_free(q, n1, i);
            return ZT_ERR_OUT_OF_MEMORY;
        }
    }
    /* pbrt-v3's Clone(int seed): rng.SetSequence(seed), the int
     * sign-extended to 64 bits. */
    rng.state = 0;
    rng.inc = 0;
    zt_pcg32_set_sequence(&rng, (uint64_t)(int64_t)(int32_t)(uint32_t)seed);
    zt_stream_reset(&q->rng, &rng);
    dst->data = q;
    return ZT_OK;
}

static zt_status pbrt3_request_array(zt_sampler *s, int kind, int32_t n)
{
    pbrt3_data *p = (pbrt3_data *)s->data;
    int32_t idx = s->n_arrays[kind - 1];
    void *mem;
    zt_status st;

    /* spp * max(n, 1) <= 2^31 per array. */
    if ((int64_t)p->spp * (n > 1 ? n : 1) > ZT_PBRT3_MAX_TOTAL)
        return ZT_ERR_TOO_LARGE;
    if (idx >= p->cap[kind - 1]) {
        int32_t cap = p->cap[kind - 1] ? p->cap[kind - 1] * 2 : 4;
        void **list = kind == 1 ? (void **)p->a1d : (void **)p->a2d;
        list = (void **)realloc(list, (size_t)cap * sizeof(void *));
        if (!list)
            return ZT_ERR_OUT_OF_MEMORY;
        if (kind == 1)
            p->a1d = (float **)list;
        else
            p->a2d = (zt_float2 **)list;
        p->cap[kind - 1] = cap;
    }
    /* Inner shuffle bounds: n, n - 1, ..., 1.  A larger table is harmless
     * if the allocation below fails. */
    st = grow_magic(p, (uint32_t)n + 1u);
    if (st != ZT_OK)
        return st;
    mem = malloc(array_bytes(p, kind, n) ? array_bytes(p, kind, n) : 1);
    if (!mem)
        return ZT_ERR_OUT_OF_MEMORY;
    if (kind == 1)
        p->a1d[idx] = (float *)mem;
    else
        p->a2d[idx] = (zt_float2 *)mem;
    return ZT_OK;
}

static void pbrt3_start_pixel(zt_sampler *s)
{
    pbrt3_data *p = (pbrt3_data *)s->data;
    int swap = !(s->opt.flags & ZT_FLAG_NO_SHUFFLE);
    int32_t i;
    for (i = 0; i < p->dims; ++i)
        van_der_corput(p, 1, p->s1d + (size_t)i * p->spp, swap);
    for (i = 0; i < p->dims; ++i)
        sobol_2d(p, 1, p->s2d + (size_t)i * p->spp, swap);
    for (i = 0; i < s->n_arrays[0]; ++i)
        van_der_corput(p, (uint32_t)s->array_size[0][i], p->a1d[i], swap);
    for (i = 0; i < s->n_arrays[1]; ++i)
        sobol_2d(p, (uint32_t)s->array_size[1][i], p->a2d[i], swap);
}

static float pbrt3_get_1d(zt_sampler *s, int32_t dim)
{
    pbrt3_data *p = (pbrt3_data *)s->data;
    if (dim < p->dims)
        return p->s1d[(size_t)dim * p->spp + (size_t)s->index];
    return zt_stream_float(&p->rng);
}

static zt_float2 pbrt3_get_2d(zt_sampler *s, int32_t dim)
{
    pbrt3_data *p = (pbrt3_data *)s->data;
    zt_float2 v;
    if (dim < p->dims)
        return p->s2d[(size_t)dim * p->spp + (size_t)s->index];
    /* Point2f(rng.UniformFloat(), rng.UniformFloat()): GCC evaluates the
     * arguments right to left (y first), clang left to right. */
    if (s->opt.flags & ZT_FLAG_FALLBACK_X_FIRST) {
        v.x = zt_stream_float(&p->rng);
        v.y = zt_stream_float(&p->rng);
    } else {
        v.y = zt_stream_float(&p->rng);
        v.x = zt_stream_float(&p->rng);
    }
    return v;
}

static const void *pbrt3_get_array(zt_sampler *s, int kind, int32_t index)
{
    pbrt3_data *p = (pbrt3_data *)s->data;
    size_t off = (size_t)s->index * (size_t)s->array_size[kind - 1][index];
    if (kind == 1)
        return p->a1d[index] + off;
    return p->a2d[index] + off;
}

static zt_status pbrt3_pixel_1d(zt_sampler *s, int32_t dim, float *out)
{
    pbrt3_data *p = (pbrt3_data *)s->data;
    if (dim >= p->dims)
        return ZT_ERR_INVALID_ARGUMENT;
    memcpy(out, p->s1d + (size_t)dim * p->spp, (size_t)p->spp * sizeof *out);
    return ZT_OK;
}

static zt_status pbrt3_pixel_2d(zt_sampler *s, int32_t dim, zt_float2 *out)
{
    pbrt3_data *p = (pbrt3_data *)s->data;
    if (dim >= p->dims)
        return ZT_ERR_INVALID_ARGUMENT;
    memcpy(out, p->s2d + (size_t)dim * p->spp, (size_t)p->spp * sizeof *out);
    return ZT_OK;
}

const zt_mode zt_mode_pbrt3 = {
    pbrt3_create,  pbrt3_destroy,  pbrt3_clone,     pbrt3_request_array,
    pbrt3_start_pixel, pbrt3_get_1d, pbrt3_get_2d, pbrt3_get_array,
    pbrt3_pixel_1d, pbrt3_pixel_2d,
};
