/* pixel.h - PIXEL mode's data, shared with sampler.c only for the inline
 * cache lookup of zt_get_1d / zt_get_2d (a hit then costs no call into the
 * mode; measured in bench/, the indirect call and its prologue were a
 * third of a get). */
#ifndef ZT_PIXEL_H
#define ZT_PIXEL_H

#include "internal.h"
#include "kernel.h"

/* In a pixel loop (samples reached by zt_start_pixel and
 * zt_start_next_sample), zt_get_1d / zt_get_2d compute the dimensions
 * below ZT_CACHE_DIMS in aligned blocks of ZT_BLOCK samples (AVX2
 * batches whose latency overlaps), and serve the block's other samples
 * from here: measured in bench/ (get_2d_pixel_loop), blocks of 8, 16, 32
 * cost 10.1, 8.8, 8.5 ns per get on the benchmark machine.  A sample
 * reached by zt_set_sample_number (random access, a progressive
 * renderer's pass) computes only the values asked for.  The cache never
 * changes a value: it only holds what the kernel gave. */
enum { ZT_CACHE_DIMS = 32, ZT_BLOCK = 32 };

typedef struct slot1 {
    uint32_t tag;    /* block index + 1 held in v; 0: none */
    int keyed;       /* pat is this pixel's */
    zt_pattern pat;
    float v[ZT_BLOCK];
} slot1;

typedef struct slot2 {
    uint32_t tag;
    int keyed;
    zt_pattern pat;
    float x[ZT_BLOCK], y[ZT_BLOCK]; /* apart: the fill stores them as computed */
} slot2;

typedef struct pixel_data {
    uint64_t seed_key;  /* from the seed, once */
    uint64_t pixel_key; /* from seed_key and the current pixel */
    unsigned spp_bits;  /* log2(spp) */
    int32_t cap[2];
    float **b1d;        /* per 1D array: one sample's n values */
    zt_float2 **b2d;
    slot1 c1[ZT_CACHE_DIMS];
    slot2 c2[ZT_CACHE_DIMS];
} pixel_data;

/* The cache tag of sample index (index < 2^31). */
static inline uint32_t zt_pixel_tag(int64_t index)
{
    return (uint32_t)(index / ZT_BLOCK) + 1u;
}

/* s->tag is zt_pixel_tag(s->index), kept by sampler.c. */
static inline int zt_pixel_cached_1d(const zt_sampler *s, int32_t dim, float *v)
{
    const pixel_data *p = (const pixel_data *)s->data;
    if (dim < ZT_CACHE_DIMS && p->c1[dim].tag == s->tag) {
        *v = p->c1[dim].v[(uint32_t)s->index % ZT_BLOCK];
        return 1;
    }
    return 0;
}

static inline int zt_pixel_cached_2d(const zt_sampler *s, int32_t dim, zt_float2 *v)
{
    const pixel_data *p = (const pixel_data *)s->data;
    if (dim < ZT_CACHE_DIMS && p->c2[dim].tag == s->tag) {
        uint32_t e = (uint32_t)s->index % ZT_BLOCK;
        v->x = p->c2[dim].x[e];
        v->y = p->c2[dim].y[e];
        return 1;
    }
    return 0;
}

#endif
