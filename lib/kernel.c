/* kernel.c - bulk fills of PIXEL mode's points: the scalar definition and
 * an AVX2 version chosen at run time (same bits: integer arithmetic and
 * an exact conversion).  x86 only for the AVX2 part; elsewhere, and on
 * CPUs without AVX2, the scalar loop runs. */
#include "kernel.h"

void zt_fill_1d_scalar(const zt_pattern *p, uint32_t base, uint32_t n, float *out)
{
    uint32_t e;
    for (e = 0; e < n; ++e)
        out[e] = zt_pattern_1d(p, base + e);
}

void zt_fill_2d_scalar(const zt_pattern *p, uint32_t base, uint32_t n, zt_float2 *out)
{
    uint32_t e;
    for (e = 0; e < n; ++e)
        out[e] = zt_pattern_2d(p, base + e);
}

void zt_fill_2d_split_scalar(const zt_pattern *p, uint32_t base, uint32_t n, float *xs,
                             float *ys)
{
    uint32_t e;
    for (e = 0; e < n; ++e) {
        zt_float2 v = zt_pattern_2d(p, base + e);
        xs[e] = v.x;
        ys[e] = v.y;
    }
}

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define ZT_AVX2 1
#include <immintrin.h>

#include "low3.h"

#define ZT_TARGET_AVX2 __attribute__((target("avx2")))

/* Bit reversal of eight words: each byte is reversed by two nibble table
 * lookups (vpshufb), then the bytes of each word are swapped by a third
 * shuffle.  Six instructions instead of the scalar five mask rounds. */
static inline ZT_TARGET_AVX2 __m256i rev32x8(__m256i v)
{
    const __m256i nib = _mm256_set1_epi8(0x0f);
    /* rev4(n) << 4 for the low nibble, rev4(n) for the high nibble */
    const __m256i lo_tab = _mm256_setr_epi8(
        0x00, (char)0x80, 0x40, (char)0xc0, 0x20, (char)0xa0, 0x60, (char)0xe0,
        0x10, (char)0x90, 0x50, (char)0xd0, 0x30, (char)0xb0, 0x70, (char)0xf0,
        0x00, (char)0x80, 0x40, (char)0xc0, 0x20, (char)0xa0, 0x60, (char)0xe0,
        0x10, (char)0x90, 0x50, (char)0xd0, 0x30, (char)0xb0, 0x70, (char)0xf0);
    const __m256i hi_tab = _mm256_setr_epi8(
        0x0, 0x8, 0x4, 0xc, 0x2, 0xa, 0x6, 0xe, 0x1, 0x9, 0x5, 0xd, 0x3, 0xb, 0x7, 0xf,
        0x0, 0x8, 0x4, 0xc, 0x2, 0xa, 0x6, 0xe, 0x1, 0x9, 0x5, 0xd, 0x3, 0xb, 0x7, 0xf);
    const __m256i bswap = _mm256_setr_epi8(
        3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8, 15, 14, 13, 12,
        3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8, 15, 14, 13, 12);
    __m256i lo = _mm256_and_si256(v, nib);
    __m256i hi = _mm256_and_si256(_mm256_srli_epi16(v, 4), nib);
    __m256i r = _mm256_or_si256(_mm256_shuffle_epi8(lo_tab, lo),
                                _mm256_shuffle_epi8(hi_tab, hi));
    return _mm256_shuffle_epi8(r, bswap);
}

/* zt_owen_rev on eight words with one key. */
static inline ZT_TARGET_AVX2 __m256i owen_rev_x8(__m256i x, uint32_t key)
{
    x = _mm256_xor_si256(x, _mm256_mullo_epi32(x, _mm256_set1_epi32(0x3d20adea)));
    x = _mm256_add_epi32(x, _mm256_set1_epi32((int)key));
    x = _mm256_mullo_epi32(x, _mm256_set1_epi32((int)((key >> 16) | 1u)));
    x = _mm256_xor_si256(x, _mm256_mullo_epi32(x, _mm256_set1_epi32(0x05526c56)));
    x = _mm256_xor_si256(x, _mm256_mullo_epi32(x, _mm256_set1_epi32(0x53a22864)));
    return x;
}

static inline ZT_TARGET_AVX2 __m256i scramble_x8(int scramble, __m256i r, uint32_t key)
{
    if (scramble == ZT_SCRAMBLE_OWEN)
        return rev32x8(owen_rev_x8(r, key));
    if (scramble == ZT_SCRAMBLE_XOR)
        return _mm256_xor_si256(rev32x8(r), _mm256_set1_epi32((int)key));
    return rev32x8(r);
}

/* zt_float_exact: (float)(v >> 8) * 2^-24; v >> 8 < 2^24 converts exactly. */
static inline ZT_TARGET_AVX2 __m256 exact_x8(__m256i v)
{
    return _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_srli_epi32(v, 8)),
                         _mm256_set1_ps(0x1p-24f));
}

/*
 * The sequence indices of the aligned batch first .. first + 7: the
 * permutation maps it onto the aligned block high * 8 (one scalar hash
 * per batch), and within it by one of the 128 nested 3-bit permutations
 * (a table row).  j = (high << 3) | low[l].  The second Sobol' coordinate
 * is linear over GF(2), so sobol1(j) = sobol1(high << 3) ^ sobol1(low[l]),
 * the second part from a table too.  Needs first % 8 == 0, bits >= 3.
 */
typedef struct batch_index {
    __m256i j, y; /* sequence index; its second coordinate, reversed */
} batch_index;

static inline ZT_TARGET_AVX2 batch_index index_x8(const zt_pattern *p, uint32_t first)
{
    uint32_t hi = first >> 3, high = hi, f = 0;
    batch_index r;
    __m256i low, low_y;
    if (p->shuffle) {
        high = zt_owen_index(hi, p->k.perm, p->bits - 3u);
        f = zt_low3_flips(p->k.perm, hi);
    }
    low = _mm256_cvtepu8_epi32(_mm_loadl_epi64((const __m128i *)(const void *)zt_low3_table[f]));
    low_y = _mm256_cvtepu8_epi32(_mm_loadl_epi64((const __m128i *)(const void *)zt_low3_sobol1[f]));
    r.j = _mm256_or_si256(_mm256_set1_epi32((int)(high << 3)), low);
    r.y = _mm256_xor_si256(_mm256_set1_epi32((int)zt_sobol1_rev(high << 3)), low_y);
    return r;
}

static inline ZT_TARGET_AVX2 void batch_1d(const zt_pattern *p, uint32_t first,
                                           float *o)
{
    batch_index b = index_x8(p, first);
    _mm256_storeu_ps(o, exact_x8(scramble_x8(p->scramble, b.j, p->k.x)));
}

static ZT_TARGET_AVX2 uint32_t fill_1d_avx2(const zt_pattern *p, uint32_t base,
                                            uint32_t n, float *out)
{
    uint32_t e = 0;
    if (base % 8 != 0)
        return 0; /* batches are aligned blocks (always so in PIXEL mode) */
    for (; n - e >= 8; e += 8) /* e <= n; e + 8 would wrap */
        batch_1d(p, base + e, out + e);
    return e;
}

static inline ZT_TARGET_AVX2 void batch_2d(const zt_pattern *p, uint32_t first,
                                           float *o)
{
    batch_index b = index_x8(p, first);
    __m256 fx = exact_x8(scramble_x8(p->scramble, b.j, p->k.x));
    __m256 fy = exact_x8(scramble_x8(p->scramble, b.y, p->k.y));
    /* interleave: unpack within 128-bit halves, then regroup halves */
    __m256 lo = _mm256_unpacklo_ps(fx, fy); /* x0 y0 x1 y1 | x4 y4 x5 y5 */
    __m256 hi = _mm256_unpackhi_ps(fx, fy); /* x2 y2 x3 y3 | x6 y6 x7 y7 */
    _mm256_storeu_ps(o, _mm256_permute2f128_ps(lo, hi, 0x20));
    _mm256_storeu_ps(o + 8, _mm256_permute2f128_ps(lo, hi, 0x31));
}

/* The same eight points with x and y to separate arrays (the sampler's
 * block cache): no interleaving shuffles. */
static inline ZT_TARGET_AVX2 void batch_2d_split(const zt_pattern *p, uint32_t first,
                                                 float *xs, float *ys)
{
    batch_index b = index_x8(p, first);
    _mm256_storeu_ps(xs, exact_x8(scramble_x8(p->scramble, b.j, p->k.x)));
    _mm256_storeu_ps(ys, exact_x8(scramble_x8(p->scramble, b.y, p->k.y)));
}

static ZT_TARGET_AVX2 uint32_t fill_2d_split_avx2(const zt_pattern *p, uint32_t base,
                                                  uint32_t n, float *xs, float *ys)
{
    uint32_t e = 0;
    if (base % 8 != 0)
        return 0;
    for (; n - e >= 8; e += 8) /* e <= n; e + 8 would wrap */
        batch_2d_split(p, base + e, xs + e, ys + e);
    return e;
}

static ZT_TARGET_AVX2 uint32_t fill_2d_avx2(const zt_pattern *p, uint32_t base,
                                            uint32_t n, zt_float2 *out)
{
    uint32_t e = 0;
    if (base % 8 != 0)
        return 0; /* batches are aligned blocks (always so in PIXEL mode) */
    for (; n - e >= 8; e += 8) /* e <= n; e + 8 would wrap */
        batch_2d(p, base + e, &out[e].x);
    return e;
}

static int have_avx2(void)
{
    return __builtin_cpu_supports("avx2");
}

int zt_fill_1d_simd(const zt_pattern *p, uint32_t base, uint32_t n, float *out)
{
    uint32_t done;
    if (!have_avx2())
        return 0;
    done = fill_1d_avx2(p, base, n, out);
    zt_fill_1d_scalar(p, base + done, n - done, out + done);
    return 1;
}

int zt_fill_2d_simd(const zt_pattern *p, uint32_t base, uint32_t n, zt_float2 *out)
{
    uint32_t done;
    if (!have_avx2())
        return 0;
    done = fill_2d_avx2(p, base, n, out);
    zt_fill_2d_scalar(p, base + done, n - done, out + done);
    return 1;
}

int zt_fill_2d_split_simd(const zt_pattern *p, uint32_t base, uint32_t n, float *xs,
                          float *ys)
{
    uint32_t done;
    if (!have_avx2())
        return 0;
    done = fill_2d_split_avx2(p, base, n, xs, ys);
    zt_fill_2d_split_scalar(p, base + done, n - done, xs + done, ys + done);
    return 1;
}
#else
int zt_fill_1d_simd(const zt_pattern *p, uint32_t base, uint32_t n, float *out)
{
    (void)p, (void)base, (void)n, (void)out;
    return 0;
}

int zt_fill_2d_simd(const zt_pattern *p, uint32_t base, uint32_t n, zt_float2 *out)
{
    (void)p, (void)base, (void)n, (void)out;
    return 0;
}

int zt_fill_2d_split_simd(const zt_pattern *p, uint32_t base, uint32_t n, float *xs,
                          float *ys)
{
    (void)p, (void)base, (void)n, (void)xs, (void)ys;
    return 0;
}
#endif

void zt_fill_1d(const zt_pattern *p, uint32_t base, uint32_t n, float *out)
{
    if (n < 8 || !zt_fill_1d_simd(p, base, n, out))
        zt_fill_1d_scalar(p, base, n, out);
}

void zt_fill_2d(const zt_pattern *p, uint32_t base, uint32_t n, zt_float2 *out)
{
    if (n < 8 || !zt_fill_2d_simd(p, base, n, out))
        zt_fill_2d_scalar(p, base, n, out);
}

void zt_fill_2d_split(const zt_pattern *p, uint32_t base, uint32_t n, float *xs,
                      float *ys)
{
    if (n < 8 || !zt_fill_2d_split_simd(p, base, n, xs, ys))
        zt_fill_2d_split_scalar(p, base, n, xs, ys);
}
