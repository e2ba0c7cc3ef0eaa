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

#include "internal.h"
#include "kernel.h"
#include "pixel.h"

/* Hash domains: what a key is for. */
enum { DOMAIN_1D = 0, DOMAIN_2D = 1, DOMAIN_1D_ARRAY = 2, DOMAIN_2D_ARRAY = 3 };

static uint64_t seed_key_of(uint64_t seed)
{
    return zt_mix64(seed ^ 0x5a7e3d2c1b0a9f8eULL);
}

static uint64_t pixel_key_of(uint64_t seed_key, int32_t x, int32_t y)
{
    uint64_t xy = (uint64_t)(uint32_t)x | ((uint64_t)(uint32_t)y << 32);
    return zt_mix64(seed_key ^ zt_mix64(xy + 0x9e3779b97f4a7c15ULL));
}

/* The pattern of one dimension (or array) of the pixel whose key is
 * pixel_key. */
static zt_pattern pattern_at(const zt_sampler *s, uint64_t pixel_key,
                             unsigned domain, uint32_t dim, unsigned bits)
{
    uint64_t d = ((uint64_t)domain << 32) | dim;
    uint64_t h = zt_mix64(pixel_key + d * 0x9e3779b97f4a7c15ULL);
    uint64_t g = zt_mix64(h ^ 0xd1b54a32d192ed03ULL);
    zt_pattern pat;
    pat.k.perm = (uint32_t)h;
    pat.k.x = (uint32_t)(h >> 32);
    pat.k.y = (uint32_t)g;
    pat.bits = bits;
    pat.shuffle = !(s->opt.flags & ZT_FLAG_NO_SHUFFLE);
    pat.scramble = s->opt.scramble;
    return pat;
}

/* The pattern of one dimension (or array) of the current pixel. */
static zt_pattern pattern_of(const zt_sampler *s, unsigned domain,
                             uint32_t dim, unsigned bits)
{
    return pattern_at(s, ((const pixel_data *)s->data)->pixel_key, domain, dim, bits);
}

/* The samples [8b, 8b + 8) of the pixel that hold sample i. */
static uint32_t block_count(const zt_sampler *s, uint32_t base)
{
    uint64_t left = (uint64_t)s->opt.samples_per_pixel - base;
    return left < ZT_BLOCK ? (uint32_t)left : ZT_BLOCK;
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
    s->cache = &p->cache;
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
    dst->cache = &q->cache;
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
    int d;
    p->pixel_key = pixel_key_of(p->seed_key, s->px, s->py);
    for (d = 0; d < ZT_CACHE_DIMS; ++d) {
        p->cache.tag1[d] = p->cache.tag2[d] = 0;
        p->cache.keyed1[d] = p->cache.keyed2[d] = 0;
    }
}

/* A value outside the cache, or a block to compute: kept out of line so
 * that a hit is a compare and a load. */
#if defined(__GNUC__) || defined(__clang__)
#define ZT_NOINLINE __attribute__((noinline))
#else
#define ZT_NOINLINE
#endif

static ZT_NOINLINE float get_1d_slow(zt_sampler *s, int32_t dim)
{
    zt_cache *c = &((pixel_data *)s->data)->cache;
    uint32_t i = (uint32_t)s->index, base = i & ~(uint32_t)(ZT_BLOCK - 1);
    if (dim >= ZT_CACHE_DIMS) {
        zt_pattern pat = pattern_of(s, DOMAIN_1D, (uint32_t)dim, 32);
        return zt_pattern_1d(&pat, i);
    }
    if (!c->keyed1[dim]) {
        c->pat1[dim] = pattern_of(s, DOMAIN_1D, (uint32_t)dim, 32);
        c->keyed1[dim] = 1;
    }
    if (!s->sequential) /* random access: just this value */
        return zt_pattern_1d(&c->pat1[dim], i);
    zt_fill_1d(&c->pat1[dim], base, block_count(s, base), c->v1[dim]);
    c->tag1[dim] = s->tag;
    return c->v1[dim][s->slot];
}

static ZT_NOINLINE zt_float2 get_2d_slow(zt_sampler *s, int32_t dim)
{
    zt_cache *c = &((pixel_data *)s->data)->cache;
    uint32_t i = (uint32_t)s->index, base = i & ~(uint32_t)(ZT_BLOCK - 1);
    zt_float2 v;
    if (dim >= ZT_CACHE_DIMS) {
        zt_pattern pat = pattern_of(s, DOMAIN_2D, (uint32_t)dim, 32);
        return zt_pattern_2d(&pat, i);
    }
    if (!c->keyed2[dim]) {
        c->pat2[dim] = pattern_of(s, DOMAIN_2D, (uint32_t)dim, 32);
        c->keyed2[dim] = 1;
    }
    if (!s->sequential) /* random access: just this value */
        return zt_pattern_2d(&c->pat2[dim], i);
    zt_fill_2d_split(&c->pat2[dim], base, block_count(s, base), c->x2[dim], c->y2[dim]);
    c->tag2[dim] = s->tag;
    v.x = c->x2[dim][s->slot];
    v.y = c->y2[dim][s->slot];
    return v;
}

/* A hit is served by sampler.c before it calls the mode. */
static float pixel_get_1d(zt_sampler *s, int32_t dim)
{
    return get_1d_slow(s, dim);
}

static zt_float2 pixel_get_2d(zt_sampler *s, int32_t dim)
{
    return get_2d_slow(s, dim);
}

/* Array `index` of size n = 2^log_n: element e of sample i is point
 * q = i * n + e of a 2^(log_spp + log_n)-point range, permuted within it,
 * so each sample's block of n is a net and so is the union. */
static const void *pixel_get_array(zt_sampler *s, int kind, int32_t index)
{
    pixel_data *p = (pixel_data *)s->data;
    int32_t n = s->array_size[kind - 1][index];
    unsigned log_n;
    uint32_t base;
    zt_pattern pat;

    if (n == 0)
        return kind == 1 ? (const void *)p->b1d[index] : (const void *)p->b2d[index];
    log_n = zt_log2_pow2((uint64_t)n);
    base = (uint32_t)((uint64_t)s->index << log_n);
    /* bits <= 32 by the request limit spp * n <= 2^32 */
    pat = pattern_of(s, kind == 1 ? DOMAIN_1D_ARRAY : DOMAIN_2D_ARRAY,
                     (uint32_t)index, p->spp_bits + log_n);
    if (kind == 1) {
        zt_fill_1d(&pat, base, (uint32_t)n, p->b1d[index]);
        return p->b1d[index];
    }
    zt_fill_2d(&pat, base, (uint32_t)n, p->b2d[index]);
    return p->b2d[index];
}

static zt_status pixel_pixel_1d(zt_sampler *s, int32_t dim, float *out)
{
    zt_pattern pat = pattern_of(s, DOMAIN_1D, (uint32_t)dim, 32);
    zt_fill_1d(&pat, 0, (uint32_t)s->opt.samples_per_pixel, out);
    return ZT_OK;
}

static zt_status pixel_pixel_2d(zt_sampler *s, int32_t dim, zt_float2 *out)
{
    zt_pattern pat = pattern_of(s, DOMAIN_2D, (uint32_t)dim, 32);
    zt_fill_2d(&pat, 0, (uint32_t)s->opt.samples_per_pixel, out);
    return ZT_OK;
}

/* ------------------------------------------------------ stateless calls */

/* The value of sample `index` in 1D / 2D dimension `dim` of pixel (x, y):
 * the same pattern and point as the sequential gets (get_1d_slow,
 * get_2d_slow), computed from the handle's options only. */
float zt_pixel_value_1d(const zt_sampler *s, int32_t x, int32_t y,
                        uint32_t index, int32_t dim)
{
    const pixel_data *p = (const pixel_data *)s->data;
    zt_pattern pat = pattern_at(s, pixel_key_of(p->seed_key, x, y), DOMAIN_1D,
                                (uint32_t)dim, 32);
    return zt_pattern_1d(&pat, index);
}

zt_float2 zt_pixel_value_2d(const zt_sampler *s, int32_t x, int32_t y,
                            uint32_t index, int32_t dim)
{
    const pixel_data *p = (const pixel_data *)s->data;
    zt_pattern pat = pattern_at(s, pixel_key_of(p->seed_key, x, y), DOMAIN_2D,
                                (uint32_t)dim, 32);
    return zt_pattern_2d(&pat, index);
}

const zt_mode zt_mode_pixel = {
    pixel_create,   pixel_destroy,  pixel_clone,  pixel_request_array,
    pixel_start_pixel, pixel_get_1d, pixel_get_2d, pixel_get_array,
    pixel_pixel_1d, pixel_pixel_2d,
};

/* ------------------------------------------------------- stateless Owen */

zt_status zt_sobol02_owen(uint32_t n, uint64_t seed, zt_float2 *out)
{
    /* Natural order (no index permutation); Owen keys: x = the low 32
     * bits, y = the high 32 bits of mix64(seed). */
    uint64_t h = zt_mix64(seed);
    zt_pattern pat;
    if (n == 0)
        return ZT_OK;
    if (!out)
        return ZT_ERR_INVALID_ARGUMENT;
    pat.k.perm = 0;
    pat.k.x = (uint32_t)h;
    pat.k.y = (uint32_t)(h >> 32);
    pat.bits = 32;
    pat.shuffle = 0;
    pat.scramble = ZT_SCRAMBLE_OWEN;
    zt_fill_2d(&pat, 0, n, out);
    return ZT_OK;
}
