/* pixel.h - PIXEL mode's data, shared with sampler.c only for the inline
 * cache that zt_get_1d / zt_get_2d read inline (a hit then costs no call
 * into the mode: in a perf profile of the pixel loop the indirect call and
 * its prologue were a large share of a get, and the instruction count of
 * a hit is what bounds a pixel loop). */
#ifndef ZT_PIXEL_H
#define ZT_PIXEL_H

#include "internal.h"
#include "kernel.h"

/* In a pixel loop (samples reached by zt_start_pixel and
 * zt_start_next_sample), zt_get_1d / zt_get_2d compute the dimensions
 * below ZT_CACHE_DIMS in aligned blocks of ZT_BLOCK samples (AVX2
 * batches whose latency overlaps), and serve the block's other samples
 * from here: in a pixel-loop probe with an earlier kernel, blocks of 8,
 * 16, 32 cost 10.1, 8.8, 8.5 ns per get (bench/ get_2d_pixel_loop gives
 * the current figure).  A sample
 * reached by zt_set_sample_number (random access, a progressive
 * renderer's pass) computes only the values asked for.  The cache never
 * changes a value: it only holds what the kernel gave. */
enum { ZT_CACHE_DIMS = 32, ZT_BLOCK = 32 };

/* Flat arrays, so that a hit is a few loads off the handle's cache
 * pointer.  tag[d] is the block index + 1 held for dimension d (0: none);
 * keyed[d] says pat[d] is the current pixel's. */
typedef struct zt_cache {
    uint32_t tag1[ZT_CACHE_DIMS], tag2[ZT_CACHE_DIMS];
    float v1[ZT_CACHE_DIMS][ZT_BLOCK];
    float x2[ZT_CACHE_DIMS][ZT_BLOCK], y2[ZT_CACHE_DIMS][ZT_BLOCK];
    zt_pattern pat1[ZT_CACHE_DIMS], pat2[ZT_CACHE_DIMS];
    unsigned char keyed1[ZT_CACHE_DIMS], keyed2[ZT_CACHE_DIMS];
} zt_cache;

typedef struct pixel_data {
    uint64_t seed_key;  /* from the seed, once */
    uint64_t pixel_key; /* from seed_key and the current pixel */
    unsigned spp_bits;  /* log2(spp) */
    int32_t cap[2];
    float **b1d;        /* per 1D array: one sample's n values */
    zt_float2 **b2d;
    zt_cache cache;     /* s->cache points here */
} pixel_data;

/* The cache tag of sample index (0 <= index < 2^31), and its place in
 * the block; sampler.c keeps both in the handle (tag, slot). */
static inline uint32_t zt_pixel_tag(int64_t index)
{
    return (uint32_t)((uint64_t)index / ZT_BLOCK) + 1u;
}

static inline uint32_t zt_pixel_slot(int64_t index)
{
    return (uint32_t)index % ZT_BLOCK;
}

/* The stateless calls (sample.c): the value of sample index (< spp) in
 * 1D / 2D dimension dim (>= 0) of pixel (x, y) of PIXEL-mode sampler s,
 * equal bit for bit to what the sequential calls give.  s is only read. */
float zt_pixel_value_1d(const zt_sampler *s, int32_t x, int32_t y,
                        uint32_t index, int32_t dim);
zt_float2 zt_pixel_value_2d(const zt_sampler *s, int32_t x, int32_t y,
                            uint32_t index, int32_t dim);

#endif
