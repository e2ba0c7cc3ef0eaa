/* pbrt3.c - ZT_MODE_PBRT3: pbrt-v3's ZeroTwoSequenceSampler, bit for bit.
 *
 * Per pixel, in pbrt-v3's order: each of the D 1D dimensions
 * VanDerCorput(1, spp), each 2D dimension Sobol2D(1, spp), each 1D array
 * VanDerCorput(n, spp), each 2D array Sobol2D(n, spp).  Each draws its
 * scramble(s), fills n*spp values with the Gray-code loop, shuffles each
 * sample's n values, then shuffles the spp blocks of n.  The RNG stream
 * runs across pixels.  What differs from pbrt-v3 is only how the same
 * draws and values are computed, and that errors are returned, not
 * aborts.  How (each measured: bench/README.md, the commit messages):
 *   - the generator's state lives in a local of each loop, not behind a
 *     pointer, and every draw is made where it is used (no buffer);
 *   - a bounded draw divides by nothing (stream.h: a precomputed
 *     reciprocal per bound, the rejection test one compare);
 *   - the spp one-element inner shuffles of a sampled dimension are one
 *     jump of the generator (p->skip), the last draw of every shuffle a
 *     bare step;
 *   - shuffles are written per shape: floats, 2D points as one 8-byte
 *     move, the inner shuffles of an array as one loop (n = 2: r & 1),
 *     blocks as 8- or 16-byte moves;
 *   - the Gray-code fill works on blocks of 16 points (graycode.c).
 */
#include <stdlib.h>
#include <string.h>

#include "graycode.h"
#include "internal.h"
#include "stream.h"

typedef struct pbrt3_data {
    zt_pcg32 rng;
    zt_jump skip;    /* spp steps of rng: the draws of spp one-element shuffles */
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
 * whose shuffles are bound by memory traffic anyway, divide. */
#define ZT_MAGIC_TABLE_MAX ((uint32_t)1 << 16)

/* --------------------------------------------------------------- shuffle */

/* pbrt-v3's Shuffle(samp, count, k, rng): for i < count, other = i +
 * UniformUInt32(count - i), swap the k-element blocks at i and other.  It
 * always spends count bounded draws.  The loops below hold the state in a
 * local (*state is read once and written once); the last draw, of bound
 * 1, is never rejected and gives 0, so it is a bare step.  A draw of bound
 * b >= n_magic divides; those come first (the bounds fall from count). */

/* The draws of Shuffle(samp, count, k) without the swaps (and the whole
 * shuffle of zero-element blocks). */
static void draws_only(const pbrt3_data *p, uint64_t *state, uint32_t count)
{
    const uint64_t inc = p->rng.inc, *magic = p->magic;
    uint64_t s = *state;
    uint32_t b;
    for (b = count; b >= p->n_magic && b > 1u; --b)
        (void)zt_draw_bounded_div(&s, inc, b);
    for (; b > 1u; --b)
        (void)zt_draw_bounded(&s, inc, b, magic[b]);
    if (count)
        (void)zt_draw(&s, inc);
    *state = s;
}

/* Shuffle(samp, count, 1) on elements of type T (a zt_float2 moves as one
 * 8-byte value), on the local state s; inc, magic and n_magic are locals
 * too (a macro, not a function: the state must stay in a register).  p_
 * walks the positions i, q_ is other. */
#define ZT_SHUFFLE_LOOP(T, samp, count)                                     \
    do {                                                                    \
        T *p_ = (samp), *q_, t_;                                            \
        uint32_t b_ = (count);                                              \
        for (; b_ >= n_magic && b_ > 1u; --b_, ++p_) {                      \
            q_ = p_ + zt_draw_bounded_div(&s, inc, b_);                     \
            t_ = *p_;                                                       \
            *p_ = *q_;                                                      \
            *q_ = t_;                                                       \
        }                                                                   \
        for (; b_ > 1u; --b_, ++p_) {                                       \
            q_ = p_ + zt_draw_bounded(&s, inc, b_, magic[b_]);              \
            t_ = *p_;                                                       \
            *p_ = *q_;                                                      \
            *q_ = t_;                                                       \
        }                                                                   \
        if (count)                                                          \
            (void)zt_draw(&s, inc);                                         \
    } while (0)

/* name: one shuffle; name##_each: the inner shuffles of an array,
 * Shuffle(samp + k * n, n, 1) for each k < spp.  For n = 2 these are a
 * draw of bound 2 (a power of two: never rejected, r % 2 = r & 1) and one
 * of bound 1 per sample. */
#define ZT_DEFINE_SHUFFLE(name, T)                                          \
    static void name(const pbrt3_data *p, uint64_t *state, T *a,            \
                     uint32_t count)                                        \
    {                                                                       \
        const uint64_t inc = p->rng.inc, *magic = p->magic;                 \
        const uint32_t n_magic = p->n_magic;                                \
        uint64_t s = *state;                                                \
        ZT_SHUFFLE_LOOP(T, a, count);                                       \
        *state = s;                                                         \
    }                                                                       \
    static void name##_each(const pbrt3_data *p, uint64_t *state, T *a,     \
                            uint32_t n)                                     \
    {                                                                       \
        const uint64_t inc = p->rng.inc, *magic = p->magic;                 \
        const uint32_t n_magic = p->n_magic;                                \
        uint64_t s = *state;                                                \
        T *end = a + (size_t)p->spp * n;                                    \
        if (n == 2) {                                                       \
            for (; a != end; a += 2) {                                      \
                if (zt_draw(&s, inc) & 1u) {                                \
                    T t = a[0];                                             \
                    a[0] = a[1];                                            \
                    a[1] = t;                                               \
                }                                                           \
                (void)zt_draw(&s, inc);                                     \
            }                                                               \
        } else {                                                            \
            for (; a != end; a += n)                                        \
                ZT_SHUFFLE_LOOP(T, a, n);                                   \
        }                                                                   \
        *state = s;                                                         \
    }
ZT_DEFINE_SHUFFLE(shuffle_1d, float)
ZT_DEFINE_SHUFFLE(shuffle_2d, zt_float2)

/* Shuffle(samp, spp, n), the outer shuffle of an array: blocks of n
 * elements, `bytes` bytes each (8 for a 1D array of 2, else a multiple of
 * 16).  The blocks hold floats: they move as raw bytes through memcpy (no
 * other type touches them), 8 or 16 bytes per move, which compile to
 * plain loads and stores. */
static inline void swap8(unsigned char *x, unsigned char *y)
{
    unsigned char t[8];
    memcpy(t, x, 8);
    memcpy(x, y, 8);
    memcpy(y, t, 8);
}

static inline void swap16(unsigned char *x, unsigned char *y)
{
    unsigned char t[16];
    memcpy(t, x, 16);
    memcpy(x, y, 16);
    memcpy(y, t, 16);
}

/* The loop of Shuffle(samp, spp, n) with SWAP(x, y) moving one block
 * (bounds past the table first, as in ZT_SHUFFLE_LOOP). */
#define ZT_BLOCK_SHUFFLE(SWAP)                                              \
    do {                                                                    \
        unsigned char *p_ = a, *q_;                                         \
        uint32_t b_ = p->spp;                                               \
        for (; b_ >= n_magic && b_ > 1u; --b_, p_ += bytes) {               \
            q_ = p_ + bytes * zt_draw_bounded_div(&s, inc, b_);             \
            if (q_ != p_)                                                   \
                SWAP(p_, q_);                                               \
        }                                                                   \
        for (; b_ > 1u; --b_, p_ += bytes) {                                \
            q_ = p_ + bytes * zt_draw_bounded(&s, inc, b_, magic[b_]);      \
            if (q_ != p_)                                                   \
                SWAP(p_, q_);                                               \
        }                                                                   \
        (void)zt_draw(&s, inc);                                             \
    } while (0)

#define ZT_SWAP_WORDS16(x, y)                                               \
    do {                                                                    \
        size_t k_;                                                          \
        for (k_ = 0; k_ < bytes; k_ += 16)                                  \
            swap16((x) + k_, (y) + k_);                                     \
    } while (0)

static void shuffle_blocks(const pbrt3_data *p, uint64_t *state, void *samp,
                           size_t bytes)
{
    const uint64_t inc = p->rng.inc, *magic = p->magic;
    const uint32_t n_magic = p->n_magic;
    unsigned char *a = (unsigned char *)samp;
    uint64_t s = *state;
    if (bytes == 8)
        ZT_BLOCK_SHUFFLE(swap8);
    else if (bytes == 16)
        ZT_BLOCK_SHUFFLE(swap16);
    else
        ZT_BLOCK_SHUFFLE(ZT_SWAP_WORDS16);
    *state = s;
}

/* ----------------------------------------------------- VanDerCorput/Sobol2D */

static void van_der_corput(const pbrt3_data *p, uint64_t *s, uint32_t n,
                           float *out, int swap)
{
    uint32_t scramble = zt_draw(s, p->rng.inc);
    zt_gray_vdc_float(n * p->spp, scramble, out);
    if (n == 1) {
        /* Shuffle(out + i, 1, 1) is one draw of bound 1 (never rejected,
         * result 0): spp draws to jump over, nothing to move. */
        *s = zt_jump_apply(p->skip, *s);
        if (swap)
            shuffle_1d(p, s, out, p->spp);
        else
            draws_only(p, s, p->spp);
    } else if (n == 0) {
        draws_only(p, s, p->spp);
    } else if (swap) {
        shuffle_1d_each(p, s, out, n);
        shuffle_blocks(p, s, out, (size_t)n * sizeof *out);
    } else {
        uint32_t i;
        for (i = 0; i < p->spp; ++i)
            draws_only(p, s, n);
        draws_only(p, s, p->spp);
    }
}

static void sobol_2d(const pbrt3_data *p, uint64_t *s, uint32_t n,
                     zt_float2 *out, int swap)
{
    uint32_t sx = zt_draw(s, p->rng.inc);
    uint32_t sy = zt_draw(s, p->rng.inc);
    zt_gray_sobol_float(n * p->spp, sx, sy, out);
    if (n == 1) {
        *s = zt_jump_apply(p->skip, *s);
        if (swap)
            shuffle_2d(p, s, out, p->spp);
        else
            draws_only(p, s, p->spp);
    } else if (n == 0) {
        draws_only(p, s, p->spp);
    } else if (swap) {
        shuffle_2d_each(p, s, out, n);
        shuffle_blocks(p, s, out, (size_t)n * sizeof *out);
    } else {
        uint32_t i;
        for (i = 0; i < p->spp; ++i)
            draws_only(p, s, n);
        draws_only(p, s, p->spp);
    }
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
    zt_status st;

    p = (pbrt3_data *)calloc(1, sizeof *p);
    if (!p)
        return ZT_ERR_OUT_OF_MEMORY;
    p->dims = s->opt.sampled_dimensions;
    p->spp = (uint32_t)s->opt.samples_per_pixel;
    zt_pcg32_default(&p->rng);
    p->skip = zt_jump_of(p->rng.inc, p->spp);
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
    q->rng = rng;
    q->skip = zt_jump_of(rng.inc, q->spp);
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
        int32_t cap = p->cap[kind - 1];
        void **list = kind == 1 ? (void **)p->a1d : (void **)p->a2d;
        cap = cap < INT32_MAX / 2 ? (cap ? cap * 2 : 4) : INT32_MAX;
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
    uint64_t st = p->rng.state;
    int32_t i;
    for (i = 0; i < p->dims; ++i)
        van_der_corput(p, &st, 1, p->s1d + (size_t)i * p->spp, swap);
    for (i = 0; i < p->dims; ++i)
        sobol_2d(p, &st, 1, p->s2d + (size_t)i * p->spp, swap);
    for (i = 0; i < s->n_arrays[0]; ++i)
        van_der_corput(p, &st, (uint32_t)s->array_size[0][i], p->a1d[i], swap);
    for (i = 0; i < s->n_arrays[1]; ++i)
        sobol_2d(p, &st, (uint32_t)s->array_size[1][i], p->a2d[i], swap);
    p->rng.state = st;
}

static float pbrt3_get_1d(zt_sampler *s, int32_t dim)
{
    pbrt3_data *p = (pbrt3_data *)s->data;
    if (dim < p->dims)
        return p->s1d[(size_t)dim * p->spp + (size_t)s->index];
    return zt_pcg32_float(&p->rng);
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
        v.x = zt_pcg32_float(&p->rng);
        v.y = zt_pcg32_float(&p->rng);
    } else {
        v.y = zt_pcg32_float(&p->rng);
        v.x = zt_pcg32_float(&p->rng);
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
