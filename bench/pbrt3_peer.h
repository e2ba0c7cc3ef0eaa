/* pbrt3_peer.h - the speed baseline of PBRT3 mode: pbrt-v3's
 * ZeroTwoSequenceSampler::StartPixel (samplers/zerotwosequence.cpp,
 * core/lowdiscrepancy.h, core/sampling.h, core/rng.h at 13d871f) written
 * in C with the same operations, so that it runs at pbrt-v3's own speed:
 *
 *   - PCG32 drawn one value at a time from a state in memory, pbrt-v3's
 *     UniformUInt32(b) with its two divisions per bounded draw
 *     ((~b + 1) % b and r % b);
 *   - the Gray-code loop with __builtin_ctz (pbrt-v3's
 *     CountTrailingZeros) indexing a generator matrix held as a local
 *     const array, as lowdiscrepancy.h holds CVanDerCorput and CSobol;
 *   - Shuffle(samp, count, nDimensions) with int indices and one swap per
 *     element, a Point2f (two floats, moved as one 8-byte value) in 2D;
 *   - the tables as pbrt-v3's vector<vector<...>>: one pointer per
 *     dimension or array;
 *   - everything static inline, compiled with the benchmark (at -O3, as
 *     pbrt-v3's CMake release build compiles its sampler).
 *
 * How it was checked against pbrt-v3 itself (bench/README.md): pbrt-v3's
 * sampler sources, unmodified, built with g++ -O3 into a harness outside
 * this tree that times its StartPixel interleaved with this one and
 * counts instructions with callgrind.
 *
 * bench/pbrt3_plain.h is the other rendition: a bit-exact reference for
 * the tests, written for clarity (a shift-loop ctz, floats swapped one by
 * one), slower than pbrt-v3 and so not a speed baseline. */
#ifndef ZT_PBRT3_PEER_H
#define ZT_PBRT3_PEER_H

#include <stdint.h>

typedef struct peer_point2f {
    float x, y;
} peer_point2f;

typedef struct peer_rng {
    uint64_t state, inc;
} peer_rng;

static inline void peer_rng_init(peer_rng *r)
{
    r->state = 0x853c49e6748fea9bULL;
    r->inc = 0xda3e39cb94b95bdbULL;
}

static inline uint32_t peer_uniform_u32(peer_rng *r)
{
    uint64_t old = r->state;
    uint32_t xorshifted, rot;
    r->state = old * 0x5851f42d4c957f2dULL + r->inc;
    xorshifted = (uint32_t)(((old >> 18u) ^ old) >> 27u);
    rot = (uint32_t)(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31));
}

static inline void peer_set_sequence(peer_rng *r, uint64_t seq)
{
    r->state = 0u;
    r->inc = (seq << 1u) | 1u;
    peer_uniform_u32(r);
    r->state += 0x853c49e6748fea9bULL;
    peer_uniform_u32(r);
}

/* RNG::UniformUInt32(b): both divisions on every call. */
static inline uint32_t peer_uniform_u32_bounded(peer_rng *r, uint32_t b)
{
    uint32_t threshold = (~b + 1u) % b;
    for (;;) {
        uint32_t v = peer_uniform_u32(r);
        if (v >= threshold)
            return v % b;
    }
}

static inline int peer_ctz(uint32_t v)
{
#if defined(__GNUC__)
    return __builtin_ctz(v);
#else
    int n = 0;
    while (!(v & 1u)) {
        v >>= 1;
        ++n;
    }
    return n;
#endif
}

/* std::min(v * Float(0x1p-32), OneMinusEpsilon): std::min(a, b) is
 * (b < a) ? b : a. */
static inline float peer_float(uint32_t v)
{
    float f = (float)v * 0x1p-32f;
    return 0x1.fffffep-1f < f ? 0x1.fffffep-1f : f;
}

static inline void peer_gray_code_sample(const uint32_t *C, uint32_t n,
                                         uint32_t scramble, float *p)
{
    uint32_t v = scramble, i;
    for (i = 0; i < n; ++i) {
        p[i] = peer_float(v);
        v ^= C[peer_ctz(i + 1)];
    }
}

static inline void peer_gray_code_sample_2d(const uint32_t *C0, const uint32_t *C1,
                                            uint32_t n, uint32_t sx, uint32_t sy,
                                            peer_point2f *p)
{
    uint32_t v0 = sx, v1 = sy, i;
    for (i = 0; i < n; ++i) {
        p[i].x = peer_float(v0);
        p[i].y = peer_float(v1);
        v0 ^= C0[peer_ctz(i + 1)];
        v1 ^= C1[peer_ctz(i + 1)];
    }
}

/* template <typename T> Shuffle(T *samp, int count, int nDimensions, RNG &),
 * for T = Float and T = Point2f. */
static inline void peer_shuffle_1d(float *samp, int count, int nd, peer_rng *r)
{
    int i, j;
    for (i = 0; i < count; ++i) {
        int other = i + (int)peer_uniform_u32_bounded(r, (uint32_t)(count - i));
        for (j = 0; j < nd; ++j) {
            float t = samp[nd * i + j];
            samp[nd * i + j] = samp[nd * other + j];
            samp[nd * other + j] = t;
        }
    }
}

static inline void peer_shuffle_2d(peer_point2f *samp, int count, int nd, peer_rng *r)
{
    int i, j;
    for (i = 0; i < count; ++i) {
        int other = i + (int)peer_uniform_u32_bounded(r, (uint32_t)(count - i));
        for (j = 0; j < nd; ++j) {
            peer_point2f t = samp[nd * i + j];
            samp[nd * i + j] = samp[nd * other + j];
            samp[nd * other + j] = t;
        }
    }
}

static inline void peer_van_der_corput(int n, int spp, float *samples, peer_rng *r)
{
    uint32_t scramble = peer_uniform_u32(r);
    const uint32_t C[32] = {
        0x80000000, 0x40000000, 0x20000000, 0x10000000, 0x8000000, 0x4000000,
        0x2000000,  0x1000000,  0x800000,   0x400000,   0x200000,  0x100000,
        0x80000,    0x40000,    0x20000,    0x10000,    0x8000,    0x4000,
        0x2000,     0x1000,     0x800,      0x400,      0x200,     0x100,
        0x80,       0x40,       0x20,       0x10,       0x8,       0x4,
        0x2,        0x1};
    int total = n * spp, i;
    peer_gray_code_sample(C, (uint32_t)total, scramble, samples);
    for (i = 0; i < spp; ++i)
        peer_shuffle_1d(samples + i * n, n, 1, r);
    peer_shuffle_1d(samples, spp, n, r);
}

static inline void peer_sobol_2d(int n, int spp, peer_point2f *samples, peer_rng *r)
{
    uint32_t sx = peer_uniform_u32(r), sy = peer_uniform_u32(r);
    const uint32_t C[2][32] = {
        {0x80000000, 0x40000000, 0x20000000, 0x10000000, 0x8000000, 0x4000000,
         0x2000000, 0x1000000, 0x800000, 0x400000, 0x200000, 0x100000, 0x80000,
         0x40000, 0x20000, 0x10000, 0x8000, 0x4000, 0x2000, 0x1000, 0x800,
         0x400, 0x200, 0x100, 0x80, 0x40, 0x20, 0x10, 0x8, 0x4, 0x2, 0x1},
        {0x80000000, 0xc0000000, 0xa0000000, 0xf0000000, 0x88000000, 0xcc000000,
         0xaa000000, 0xff000000, 0x80800000, 0xc0c00000, 0xa0a00000, 0xf0f00000,
         0x88880000, 0xcccc0000, 0xaaaa0000, 0xffff0000, 0x80008000, 0xc000c000,
         0xa000a000, 0xf000f000, 0x88008800, 0xcc00cc00, 0xaa00aa00, 0xff00ff00,
         0x80808080, 0xc0c0c0c0, 0xa0a0a0a0, 0xf0f0f0f0, 0x88888888, 0xcccccccc,
         0xaaaaaaaa, 0xffffffff}};
    int i;
    peer_gray_code_sample_2d(C[0], C[1], (uint32_t)(n * spp), sx, sy, samples);
    for (i = 0; i < spp; ++i)
        peer_shuffle_2d(samples + i * n, n, 1, r);
    peer_shuffle_2d(samples, spp, n, r);
}

/* The sampler's state: like pbrt-v3's samples1D, samples2D,
 * sampleArray1D, sampleArray2D, one table pointer per dimension/array. */
typedef struct peer_sampler {
    peer_rng rng;
    int spp, dims, n1, n2;
    const int *size1, *size2;
    float **s1d;
    peer_point2f **s2d;
    float **a1d;
    peer_point2f **a2d;
} peer_sampler;

static inline void peer_start_pixel(peer_sampler *p)
{
    int i;
    for (i = 0; i < p->dims; ++i)
        peer_van_der_corput(1, p->spp, p->s1d[i], &p->rng);
    for (i = 0; i < p->dims; ++i)
        peer_sobol_2d(1, p->spp, p->s2d[i], &p->rng);
    for (i = 0; i < p->n1; ++i)
        peer_van_der_corput(p->size1[i], p->spp, p->a1d[i], &p->rng);
    for (i = 0; i < p->n2; ++i)
        peer_sobol_2d(p->size2[i], p->spp, p->a2d[i], &p->rng);
}

#endif
