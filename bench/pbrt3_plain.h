/* pbrt3_plain.h - a straightforward C rendition of pbrt-v3's
 * ZeroTwoSequenceSampler::StartPixel (sampler.cpp, lowdiscrepancy.h):
 * serial PCG32, the divisions of each bounded draw, the Gray-code loop.
 * It is the independent bit-exact reference the tests compare PBRT3 mode
 * with (tests/test_pbrt3.c), and the PCG32 of the tests and of the PIXEL
 * rows' baselines.  Written for clarity, it is not pbrt-v3's speed: its
 * trailing-zero count is a shift loop and a 2D point is swapped as two
 * floats (measured 0-34% slower than pbrt-v3 at -O3, bench/README.md).
 * The PBRT3 speed rows time against pbrt3_peer.h instead. */
#ifndef ZT_PBRT3_PLAIN_H
#define ZT_PBRT3_PLAIN_H

#include <stdint.h>
#include <stdlib.h>

typedef struct plain_rng {
    uint64_t state, inc;
} plain_rng;

static inline void plain_rng_init(plain_rng *r)
{
    r->state = 0x853c49e6748fea9bULL;
    r->inc = 0xda3e39cb94b95bdbULL;
}

static inline uint32_t plain_next(plain_rng *r)
{
    uint64_t old = r->state;
    uint32_t xs, rot;
    r->state = old * 0x5851f42d4c957f2dULL + r->inc;
    xs = (uint32_t)(((old >> 18u) ^ old) >> 27u);
    rot = (uint32_t)(old >> 59u);
    return (xs >> rot) | (xs << ((~rot + 1u) & 31));
}

static inline void plain_set_sequence(plain_rng *r, uint64_t seq)
{
    r->state = 0u;
    r->inc = (seq << 1u) | 1u;
    plain_next(r);
    r->state += 0x853c49e6748fea9bULL;
    plain_next(r);
}

static inline uint32_t plain_bounded(plain_rng *r, uint32_t b)
{
    uint32_t threshold = (~b + 1u) % b;
    for (;;) {
        uint32_t v = plain_next(r);
        if (v >= threshold)
            return v % b;
    }
}

static inline float plain_uniform_float(plain_rng *r)
{
    float f = (float)plain_next(r) * 0x1p-32f;
    return f < 0x1.fffffep-1f ? f : 0x1.fffffep-1f;
}

static inline uint32_t plain_ctz(uint32_t v)
{
    uint32_t n = 0;
    while (!(v & 1u)) {
        v >>= 1;
        ++n;
    }
    return n;
}

static const uint32_t plain_sobol1[32] = {
    0x80000000, 0xc0000000, 0xa0000000, 0xf0000000, 0x88000000, 0xcc000000,
    0xaa000000, 0xff000000, 0x80800000, 0xc0c00000, 0xa0a00000, 0xf0f00000,
    0x88880000, 0xcccc0000, 0xaaaa0000, 0xffff0000, 0x80008000, 0xc000c000,
    0xa000a000, 0xf000f000, 0x88008800, 0xcc00cc00, 0xaa00aa00, 0xff00ff00,
    0x80808080, 0xc0c0c0c0, 0xa0a0a0a0, 0xf0f0f0f0, 0x88888888, 0xcccccccc,
    0xaaaaaaaa, 0xffffffff};

static inline float plain_float(uint32_t v)
{
    float f = (float)v * 2.3283064365386963e-10f;
    return f < 0x1.fffffep-1f ? f : 0x1.fffffep-1f;
}

/* Shuffle(samp, count, nDimensions, rng) for 1 (float) and 2 (pairs). */
static inline void plain_shuffle(float *samp, uint32_t count, uint32_t ndim,
                                 plain_rng *r)
{
    uint32_t i, j;
    for (i = 0; i < count; ++i) {
        uint32_t other = i + plain_bounded(r, count - i);
        for (j = 0; j < ndim; ++j) {
            float t = samp[ndim * i + j];
            samp[ndim * i + j] = samp[ndim * other + j];
            samp[ndim * other + j] = t;
        }
    }
}

static inline void plain_vdc(uint32_t n, uint32_t spp, float *out, plain_rng *r)
{
    uint32_t scramble = plain_next(r), v = scramble, i, total = n * spp;
    for (i = 0; i < total; ++i) {
        out[i] = plain_float(v);
        v ^= 0x80000000u >> plain_ctz(i + 1);
    }
    for (i = 0; i < spp; ++i)
        plain_shuffle(out + i * n, n, 1, r);
    plain_shuffle(out, spp, n, r);
}

/* out holds 2 floats per point (x, y). */
static inline void plain_sobol2d(uint32_t n, uint32_t spp, float *out, plain_rng *r)
{
    uint32_t sx = plain_next(r), sy = plain_next(r), i, total = n * spp;
    uint32_t x = sx, y = sy;
    for (i = 0; i < total; ++i) {
        uint32_t c = plain_ctz(i + 1);
        out[2 * i] = plain_float(x);
        out[2 * i + 1] = plain_float(y);
        x ^= 0x80000000u >> c;
        y ^= plain_sobol1[c];
    }
    for (i = 0; i < spp; ++i)
        plain_shuffle(out + 2 * i * n, n, 2, r);
    plain_shuffle(out, spp, 2 * n, r);
}

/* The whole StartPixel: dims 1D tables, dims 2D tables, then arrays. */
typedef struct plain_sampler {
    plain_rng rng;
    uint32_t spp, dims, n1, n2;
    const uint32_t *size1, *size2;
    float *s1d, *s2d, **a1d, **a2d;
} plain_sampler;

static inline void plain_start_pixel(plain_sampler *p)
{
    uint32_t i;
    for (i = 0; i < p->dims; ++i)
        plain_vdc(1, p->spp, p->s1d + (size_t)i * p->spp, &p->rng);
    for (i = 0; i < p->dims; ++i)
        plain_sobol2d(1, p->spp, p->s2d + (size_t)2 * i * p->spp, &p->rng);
    for (i = 0; i < p->n1; ++i)
        plain_vdc(p->size1[i], p->spp, p->a1d[i], &p->rng);
    for (i = 0; i < p->n2; ++i)
        plain_sobol2d(p->size2[i], p->spp, p->a2d[i], &p->rng);
}

#endif
