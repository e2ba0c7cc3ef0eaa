/* pixel.c - ZT_MODE_PIXEL: every (pixel, dimension) its own scrambled
 * (0,2)-sequence over the pixel's samples, computed on demand.
 *
 * The value of sample i in dimension d of pixel (x, y) is a pure function
 * of (seed, x, y, kind, d, i) (arrays: also of the array's size and spp):
 *
 *   keys   = hash(seed, x, y, kind, d)          three 32-bit keys
 *   j      = nested uniform permutation of i    (key 0; "shuffle")
 *   v      = Sobol' point j: x = VdC(j), y = second Sobol' coordinate
 *   v'     = Owen (keys 1, 2) / XOR / no scramble of v
 *   float  = top 24 bits of v', truncated       (zt_float_exact)
 *
 * The permutation maps every aligned block of 2^m indices onto an aligned
 * block, and every aligned block of a (0,2)-sequence is a net; scrambling
 * keeps nets; truncation keeps every point in its dyadic interval.  So
 * every aligned power-of-two block of a pixel's samples is a net, on the
 * floats, in every dimension, and no state is needed: random access is
 * O(1) and a dimension nobody asks for costs nothing.
 */
#include <stdlib.h>
#include <string.h>

#include "convert.h"
#include "internal.h"
#include "owen.h"

/* Hash domains: what a key is for. */
enum { DOMAIN_1D = 0, DOMAIN_2D = 1, DOMAIN_1D_ARRAY = 2, DOMAIN_2D_ARRAY = 3 };

typedef struct pixel_data {
    uint64_t seed_key;  /* from the seed, once */
    uint64_t pixel_key; /* from seed_key and the current pixel */
    unsigned spp_bits;  /* log2(spp) */
    int32_t cap[2];
    float **b1d;        /* per 1D array: one sample's n values */
    zt_float2 **b2d;
} pixel_data;

typedef struct dim_keys {
    uint32_t perm, x, y;
} dim_keys;

static uint64_t seed_key_of(uint64_t seed)
{
    return zt_mix64(seed ^ 0x5a7e3d2c1b0a9f8eULL);
}

static uint64_t pixel_key_of(uint64_t seed_key, int32_t x, int32_t y)
{
    uint64_t xy = (uint64_t)(uint32_t)x | ((uint64_t)(uint32_t)y << 32);
    return zt_mix64(seed_key ^ zt_mix64(xy + 0x9e3779b97f4a7c15ULL));
}

static dim_keys keys_of(uint64_t pixel_key, unsigned domain, uint32_t dim)
{
    uint64_t d = ((uint64_t)domain << 32) | dim;
    uint64_t h = zt_mix64(pixel_key + d * 0x9e3779b97f4a7c15ULL);
    uint64_t g = zt_mix64(h ^ 0xd1b54a32d192ed03ULL);
    dim_keys k;
    k.perm = (uint32_t)h;
    k.x = (uint32_t)(h >> 32);
    k.y = (uint32_t)g;
    return k;
}

/* The index into the sequence of element q (of 2^bits), shuffled or not. */
static inline uint32_t sequence_index(uint32_t q, uint32_t perm_key,
                                      unsigned bits, int shuffle)
{
    return shuffle ? zt_index_perm(q, perm_key, bits) : q;
}

/* The scrambled 32-bit value from a bit-reversed Sobol' coordinate r. */
static inline uint32_t scramble_rev(uint32_t r, uint32_t key, int scramble)
{
    switch (scramble) {
    case ZT_SCRAMBLE_OWEN:
        return zt_reverse32(zt_owen_rev(r, key));
    case ZT_SCRAMBLE_XOR:
        return zt_reverse32(r) ^ key;
    default:
        return zt_reverse32(r);
    }
}

static inline float value_1d(uint32_t j, const dim_keys *k, int scramble)
{
    /* Van der Corput of j, bit-reversed, is j itself. */
    return zt_float_exact(scramble_rev(j, k->x, scramble));
}

static inline zt_float2 value_2d(uint32_t j, const dim_keys *k, int scramble)
{
    zt_float2 v;
    v.x = zt_float_exact(scramble_rev(j, k->x, scramble));
    v.y = zt_float_exact(scramble_rev(zt_sobol1_rev(j), k->y, scramble));
    return v;
}

/* ------------------------------------------------------------ the mode */

static void pixel_free(pixel_data *p, int32_t n1, int32_t n2)
{
    int32_t i;
    if (!p)
        return;
    for (i = 0; i < n1; ++i)
        free(p->b1d[i]);
    for (i = 0; i < n2; ++i)
        free(p->b2d[i]);
    free(p->b1d);
    free(p->b2d);
    free(p);
}

static zt_status pixel_create(zt_sampler *s)
{
    pixel_data *p = (pixel_data *)calloc(1, sizeof *p);
    if (!p)
        return ZT_ERR_OUT_OF_MEMORY;
    p->seed_key = seed_key_of(s->opt.seed);
    p->spp_bits = zt_log2_pow2((uint64_t)s->opt.samples_per_pixel);
    s->data = p;
    return ZT_OK;
}

static void pixel_destroy(zt_sampler *s)
{
    pixel_free((pixel_data *)s->data, s->n_arrays[0], s->n_arrays[1]);
    s->data = NULL;
}

static size_t buffer_bytes(int kind, int32_t n)
{
    size_t elem = kind == 1 ? sizeof(float) : sizeof(zt_float2);
    return (n > 0 ? (size_t)n : 1u) * elem;
}

static zt_status pixel_clone(const zt_sampler *src, zt_sampler *dst,
                             uint64_t seed)
{
    const pixel_data *p = (const pixel_data *)src->data;
    pixel_data *q = (pixel_data *)calloc(1, sizeof *q);
    int32_t i, n1 = src->n_arrays[0], n2 = src->n_arrays[1];
    if (!q)
        return ZT_ERR_OUT_OF_MEMORY;
    q->spp_bits = p->spp_bits;
    q->seed_key = seed_key_of(seed);
    q->pixel_key = pixel_key_of(q->seed_key, src->px, src->py);
    q->b1d = (float **)calloc((size_t)(n1 ? n1 : 1), sizeof(float *));
    q->b2d = (zt_float2 **)calloc((size_t)(n2 ? n2 : 1), sizeof(zt_float2 *));
    q->cap[0] = n1;
    q->cap[1] = n2;
    if (!q->b1d || !q->b2d) {
        pixel_free(q, 0, 0);
        return ZT_ERR_OUT_OF_MEMORY;
    }
    /* Buffers hold values of the current sample only: recompute, not copy
     * (the clone's seed differs).  Each is filled again by its get. */
    for (i = 0; i < n1; ++i) {
        q->b1d[i] = (float *)calloc(1, buffer_bytes(1, src->array_size[0][i]));
        if (!q->b1d[i]) {
            pixel_free(q, i, 0);
            return ZT_ERR_OUT_OF_MEMORY;
        }
    }
    for (i = 0; i < n2; ++i) {
        q->b2d[i] = (zt_float2 *)calloc(1, buffer_bytes(2, src->array_size[1][i]));
        if (!q->b2d[i]) {
            pixel_free(q, n1, i);
            return ZT_ERR_OUT_OF_MEMORY;
        }
    }
    dst->opt.seed = seed;
    dst->data = q;
    return ZT_OK;
}

static zt_status pixel_request_array(zt_sampler *s, int kind, int32_t n)
{
    pixel_data *p = (pixel_data *)s->data;
    int32_t idx = s->n_arrays[kind - 1];
    void *mem;

    /* spp * n <= 2^32: the array's points index one 32-bit sequence. */
    if (n > 0 && s->opt.samples_per_pixel * (int64_t)n > ZT_PIXEL_MAX_ARRAY_TOTAL)
        return ZT_ERR_TOO_LARGE;
    if (idx >= p->cap[kind - 1]) {
        int32_t cap = p->cap[kind - 1] ? p->cap[kind - 1] * 2 : 4;
        void **list = kind == 1 ? (void **)p->b1d : (void **)p->b2d;
        list = (void **)realloc(list, (size_t)cap * sizeof(void *));
        if (!list)
            return ZT_ERR_OUT_OF_MEMORY;
        if (kind == 1)
            p->b1d = (float **)list;
        else
            p->b2d = (zt_float2 **)list;
        p->cap[kind - 1] = cap;
    }
    mem = calloc(1, buffer_bytes(kind, n));
    if (!mem)
        return ZT_ERR_OUT_OF_MEMORY;
    if (kind == 1)
        p->b1d[idx] = (float *)mem;
    else
        p->b2d[idx] = (zt_float2 *)mem;
    return ZT_OK;
}

static void pixel_start_pixel(zt_sampler *s)
{
    pixel_data *p = (pixel_data *)s->data;
    p->pixel_key = pixel_key_of(p->seed_key, s->px, s->py);
}

static float pixel_get_1d(zt_sampler *s, int32_t dim)
{
    const pixel_data *p = (const pixel_data *)s->data;
    dim_keys k = keys_of(p->pixel_key, DOMAIN_1D, (uint32_t)dim);
    int shuffle = !(s->opt.flags & ZT_FLAG_NO_SHUFFLE);
    uint32_t j = sequence_index((uint32_t)s->index, k.perm, 32, shuffle);
    return value_1d(j, &k, s->opt.scramble);
}

static zt_float2 pixel_get_2d(zt_sampler *s, int32_t dim)
{
    const pixel_data *p = (const pixel_data *)s->data;
    dim_keys k = keys_of(p->pixel_key, DOMAIN_2D, (uint32_t)dim);
    int shuffle = !(s->opt.flags & ZT_FLAG_NO_SHUFFLE);
    uint32_t j = sequence_index((uint32_t)s->index, k.perm, 32, shuffle);
    return value_2d(j, &k, s->opt.scramble);
}

/* Array `index` of size n = 2^log_n: element e of sample i is point
 * q = i * n + e of a 2^(log_spp + log_n)-point prefix, permuted within it,
 * so each sample's block of n is a net and so is the union. */
static const void *pixel_get_array(zt_sampler *s, int kind, int32_t index)
{
    pixel_data *p = (pixel_data *)s->data;
    int32_t n = s->array_size[kind - 1][index];
    int shuffle = !(s->opt.flags & ZT_FLAG_NO_SHUFFLE);
    int scramble = s->opt.scramble;
    unsigned log_n, bits;
    uint32_t base, e;
    dim_keys k;

    if (n == 0)
        return kind == 1 ? (const void *)p->b1d[index] : (const void *)p->b2d[index];
    log_n = zt_log2_pow2((uint64_t)n);
    bits = p->spp_bits + log_n; /* <= 32 by the request limit */
    base = (uint32_t)((uint64_t)s->index << log_n);
    k = keys_of(p->pixel_key, kind == 1 ? DOMAIN_1D_ARRAY : DOMAIN_2D_ARRAY,
                (uint32_t)index);
    if (kind == 1) {
        float *out = p->b1d[index];
        for (e = 0; e < (uint32_t)n; ++e)
            out[e] = value_1d(sequence_index(base | e, k.perm, bits, shuffle), &k, scramble);
        return out;
    } else {
        zt_float2 *out = p->b2d[index];
        for (e = 0; e < (uint32_t)n; ++e)
            out[e] = value_2d(sequence_index(base | e, k.perm, bits, shuffle), &k, scramble);
        return out;
    }
}

static zt_status pixel_pixel_1d(zt_sampler *s, int32_t dim, float *out)
{
    const pixel_data *p = (const pixel_data *)s->data;
    dim_keys k = keys_of(p->pixel_key, DOMAIN_1D, (uint32_t)dim);
    int shuffle = !(s->opt.flags & ZT_FLAG_NO_SHUFFLE);
    int scramble = s->opt.scramble;
    uint64_t i, spp = (uint64_t)s->opt.samples_per_pixel;
    for (i = 0; i < spp; ++i)
        out[i] = value_1d(sequence_index((uint32_t)i, k.perm, 32, shuffle), &k, scramble);
    return ZT_OK;
}

static zt_status pixel_pixel_2d(zt_sampler *s, int32_t dim, zt_float2 *out)
{
    const pixel_data *p = (const pixel_data *)s->data;
    dim_keys k = keys_of(p->pixel_key, DOMAIN_2D, (uint32_t)dim);
    int shuffle = !(s->opt.flags & ZT_FLAG_NO_SHUFFLE);
    int scramble = s->opt.scramble;
    uint64_t i, spp = (uint64_t)s->opt.samples_per_pixel;
    for (i = 0; i < spp; ++i)
        out[i] = value_2d(sequence_index((uint32_t)i, k.perm, 32, shuffle), &k, scramble);
    return ZT_OK;
}

const zt_mode zt_mode_pixel = {
    pixel_create,   pixel_destroy,  pixel_clone,  pixel_request_array,
    pixel_start_pixel, pixel_get_1d, pixel_get_2d, pixel_get_array,
    pixel_pixel_1d, pixel_pixel_2d,
};

/* ------------------------------------------------------- stateless Owen */

zt_status zt_sobol02_owen(uint32_t n, uint64_t seed, zt_float2 *out)
{
    /* key x = low 32 bits, key y = high 32 bits of mix64(seed). */
    uint64_t h = zt_mix64(seed);
    dim_keys k;
    uint32_t i;
    if (n == 0)
        return ZT_OK;
    if (!out)
        return ZT_ERR_INVALID_ARGUMENT;
    k.perm = 0;
    k.x = (uint32_t)h;
    k.y = (uint32_t)(h >> 32);
    for (i = 0; i < n; ++i)
        out[i] = value_2d(i, &k, ZT_SCRAMBLE_OWEN);
    return ZT_OK;
}
