/* pixel.h - PIXEL mode's data, shared with sampler.c only for the inline
 * cache that zt_get_1d / zt_get_2d read inline (a hit then costs no call
 * into the mode: in a perf profile of the pixel loop the indirect call and
 * its prologue were a large share of a get, and the instruction count of
 * a hit is what bounds a pixel loop), and with sample.c for the stateless
 * calls. */
#ifndef ZT_PIXEL_H
#define ZT_PIXEL_H

#include "internal.h"
#include "kernel.h"
#include "keys.h"

/* The dimensions below ZT_CACHE_DIMS are served from the cache:
 *  - in a pixel loop (samples reached by zt_start_pixel and
 *    zt_start_next_sample) a get that misses computes its dimension for
 *    the aligned block of ZT_BLOCK samples that holds the sample (AVX2
 *    batches over samples), and the block's other samples hit;
 *  - after zt_set_sample_number (random access, a progressive renderer's
 *    pass) a get that misses computes the eight dimensions of its group
 *    for this one sample (AVX2 lanes over dimensions), and the group's
 *    other dimensions hit.
 * Both land in the same arrays, told apart by the tag (the handle's tag1,
 * tag2, beside the counters the get reads anyway): a block tag is the
 * block index + 1 (<= 2^25), a sample's tag ZT_SAMPLE_TAG | index (and its
 * values sit in slot 0).  The cache never changes a value: it only holds
 * what the kernel gave.  Dimensions from ZT_CACHE_DIMS on are computed
 * one value per get.  Blocks of 64 samples: against 32, the fills' fixed
 * costs are spread over twice the values (bench/ speed rows: the get_2d
 * loop went from 1.91x to 1.61x PCG32, the get_1d loop from 3.1x to
 * 2.75x); the cache is then 24 KiB. */
enum { ZT_BLOCK = 64, ZT_GROUP = 8 };
#define ZT_SAMPLE_TAG 0x80000000u

/* Flat arrays, so that a hit is a few loads off the handle's cache
 * pointer. */
typedef struct zt_cache {
    /* value of dimension d, slot k at [d * ZT_BLOCK + k]: flat, so that
     * eight dimensions' values are written with a stride inside one
     * array */
    float v1[ZT_CACHE_DIMS * ZT_BLOCK];
    float x2[ZT_CACHE_DIMS * ZT_BLOCK], y2[ZT_CACHE_DIMS * ZT_BLOCK];
    /* the current pixel's keys, by groups of eight dimensions */
    zt_dims keys1[ZT_CACHE_DIMS / ZT_GROUP], keys2[ZT_CACHE_DIMS / ZT_GROUP];
    unsigned char keyed1[ZT_CACHE_DIMS / ZT_GROUP], keyed2[ZT_CACHE_DIMS / ZT_GROUP];
} zt_cache;

/* The cache tag of sample index (0 <= index < 2^31) and its place in
 * the cache: sampler.c keeps both in the handle (tag, slot). */
static inline uint32_t zt_pixel_tag(int64_t index, int sequential)
{
    if (!sequential)
        return ZT_SAMPLE_TAG | (uint32_t)index;
    return (uint32_t)((uint64_t)index / ZT_BLOCK) + 1u;
}

static inline uint32_t zt_pixel_slot(int64_t index, int sequential)
{
    return sequential ? (uint32_t)index % ZT_BLOCK : 0u;
}

/* The stateless calls (sample.c): the value of sample index (< spp) in
 * 1D / 2D dimension dim (>= 0) of pixel (x, y) of PIXEL-mode sampler s,
 * equal bit for bit to what the sequential calls give, one query or n.
 * s is only read; the arguments are checked. */
float zt_pixel_value_1d(const zt_sampler *s, int32_t x, int32_t y, uint32_t index,
                        int32_t dim);
zt_float2 zt_pixel_value_2d(const zt_sampler *s, int32_t x, int32_t y, uint32_t index,
                            int32_t dim);
void zt_pixel_values_1d(const zt_sampler *s, size_t n, const int32_t *x, const int32_t *y,
                        const int64_t *index, const int32_t *dim, float *out);
void zt_pixel_values_2d(const zt_sampler *s, size_t n, const int32_t *x, const int32_t *y,
                        const int64_t *index, const int32_t *dim, zt_float2 *out);

#endif
