/* graycode.c - the Gray-code loop with count-trailing-zeros, and the
 * stateless sequences built on it. */
#include "graycode.h"

#include <stddef.h>

#include "bits.h"
#include "convert.h"

const uint32_t zt_sobol_matrix1[32] = {
    0x80000000u, 0xc0000000u, 0xa0000000u, 0xf0000000u, 0x88000000u,
    0xcc000000u, 0xaa000000u, 0xff000000u, 0x80800000u, 0xc0c00000u,
    0xa0a00000u, 0xf0f00000u, 0x88880000u, 0xcccc0000u, 0xaaaa0000u,
    0xffff0000u, 0x80008000u, 0xc000c000u, 0xa000a000u, 0xf000f000u,
    0x88008800u, 0xcc00cc00u, 0xaa00aa00u, 0xff00ff00u, 0x80808080u,
    0xc0c0c0c0u, 0xa0a0a0a0u, 0xf0f0f0f0u, 0x88888888u, 0xccccccccu,
    0xaaaaaaaau, 0xffffffffu};

/* Van der Corput's column ctz(i+1) is 0x80000000 >> ctz(i+1). */
#define ZT_VDC_COLUMN(i) (0x80000000u >> zt_ctz32((i) + 1u))

void zt_gray_vdc_u32(uint32_t n, uint32_t scramble, uint32_t *out)
{
    uint32_t v = scramble, i;
    for (i = 0; i < n; ++i) {
        out[i] = v;
        v ^= ZT_VDC_COLUMN(i);
    }
}

void zt_gray_sobol_u32(uint32_t n, uint32_t sx, uint32_t sy, uint32_t *out)
{
    uint32_t x = sx, y = sy, i;
    for (i = 0; i < n; ++i) {
        unsigned c = zt_ctz32(i + 1u);
        out[2 * (size_t)i] = x;
        out[2 * (size_t)i + 1] = y;
        x ^= 0x80000000u >> c;
        y ^= zt_sobol_matrix1[c];
    }
}

#if defined(__SSE2__)
#include <emmintrin.h>

/* Blocks.  An aligned block of 2^k Gray-code points (k = 2 or 4) starting
 * at index i is P ^ off[t], t < 2^k, where off[t] is the XOR of the
 * columns 0..k-1 that the Gray code of t selects: the same for every
 * block (and nonzero only in the top k bits, for both matrices).  The
 * next block starts at P ^ off[2^k - 1] ^ C[ctz(i + 2^k)].
 *
 * The conversion.  pbrt's float of v is RNE(v) * 2^-32, RNE rounding to
 * 24 bits.  Split v = hi * 2^16 + lo: hi * 2^-16 and lo * 2^-32 are exact
 * floats and their float sum is the one rounding of v * 2^-32, which is
 * RNE(v) * 2^-32 (scaling by 2^-32 commutes with rounding: no subnormals
 * here).  In a block only the top bits of v change, so lo is the block's:
 * lo * 2^-32 is computed once.  And hi * 2^-16 comes without a convert:
 * the float with bits 0x3f800000 | hi << 7 is exactly 1 + hi * 2^-16, and
 * hi << 7 of P ^ off[t] is (hi << 7 of P) ^ (off[t] >> 9).  So four
 * values cost an XOR, a subtraction of 1, the addition of lo * 2^-32
 * (the rounding) and pbrt's clamp. */
#define ZT_GRAY_BLOCKS 1

/* The block's common part of the conversion of P. */
typedef struct block_base {
    __m128i one_hi; /* 0x3f800000 | hi << 7, in every lane */
    __m128 lo;      /* lo * 2^-32, in every lane */
} block_base;

static inline block_base block_base_of(uint32_t p)
{
    block_base b;
    b.one_hi = _mm_set1_epi32((int)(0x3f800000u | ((p >> 9) & 0x007fff80u)));
    b.lo = _mm_set1_ps((float)(int32_t)(p & 0xffffu) * 0x1p-32f);
    return b;
}

/* pbrt's floats of P ^ off for four offsets; off9 holds off >> 9. */
static inline __m128 block_float_x4(block_base b, __m128i off9)
{
    __m128 h = _mm_sub_ps(_mm_castsi128_ps(_mm_xor_si128(b.one_hi, off9)), _mm_set1_ps(1.0f));
    return _mm_min_ps(_mm_add_ps(h, b.lo), _mm_set1_ps(0x1.fffffep-1f));
}

/* off[t] >> 9 for blocks of 16 (the first four: blocks of 4). */
static const int32_t zt_off9_x[16] = {
    0x000000, 0x400000, 0x600000, 0x200000, 0x300000, 0x700000, 0x500000, 0x100000,
    0x180000, 0x580000, 0x780000, 0x380000, 0x280000, 0x680000, 0x480000, 0x080000};
static const int32_t zt_off9_y[16] = {
    0x000000, 0x400000, 0x200000, 0x600000, 0x300000, 0x700000, 0x100000, 0x500000,
    0x280000, 0x680000, 0x080000, 0x480000, 0x180000, 0x580000, 0x380000, 0x780000};
/* off[15] and off[3]: the last point of a block. */
#define ZT_LAST16_X 0x10000000u
#define ZT_LAST16_Y 0xf0000000u
#define ZT_LAST4_X 0x40000000u
#define ZT_LAST4_Y 0xc0000000u

static inline __m128i off9(const int32_t *t)
{
    return _mm_loadu_si128((const __m128i *)(const void *)t);
}

/* From index i (a multiple of 16) while 16 points remain; returns the
 * next index.  n - i >= 16, not i + 16 <= n: that wraps near 2^32. */
static uint32_t gray_vdc_x16(uint32_t i, uint32_t n, uint32_t *v, float *out)
{
    const __m128i o0 = off9(zt_off9_x), o1 = off9(zt_off9_x + 4);
    const __m128i o2 = off9(zt_off9_x + 8), o3 = off9(zt_off9_x + 12);
    for (; n - i >= 16; i += 16) {
        block_base b = block_base_of(*v);
        _mm_storeu_ps(out + i, block_float_x4(b, o0));
        _mm_storeu_ps(out + i + 4, block_float_x4(b, o1));
        _mm_storeu_ps(out + i + 8, block_float_x4(b, o2));
        _mm_storeu_ps(out + i + 12, block_float_x4(b, o3));
        *v ^= ZT_LAST16_X ^ (0x80000000u >> zt_ctz32(i + 16u));
    }
    return i;
}

/* The same with blocks of 4, from index i (a multiple of 4). */
static uint32_t gray_vdc_x4(uint32_t i, uint32_t n, uint32_t *v, float *out)
{
    const __m128i o0 = off9(zt_off9_x);
    for (; n - i >= 4; i += 4) {
        _mm_storeu_ps(out + i, block_float_x4(block_base_of(*v), o0));
        *v ^= ZT_LAST4_X ^ (0x80000000u >> zt_ctz32(i + 4u));
    }
    return i;
}

/* Four 2D points from the x and y floats: x0 y0 x1 y1, x2 y2 x3 y3. */
static inline void store_points_x4(zt_float2 *out, __m128 fx, __m128 fy)
{
    _mm_storeu_ps(&out[0].x, _mm_unpacklo_ps(fx, fy));
    _mm_storeu_ps(&out[2].x, _mm_unpackhi_ps(fx, fy));
}

static uint32_t gray_sobol_x16(uint32_t i, uint32_t n, uint32_t *x, uint32_t *y,
                               zt_float2 *out)
{
    const __m128i x0 = off9(zt_off9_x), x1 = off9(zt_off9_x + 4);
    const __m128i x2 = off9(zt_off9_x + 8), x3 = off9(zt_off9_x + 12);
    const __m128i y0 = off9(zt_off9_y), y1 = off9(zt_off9_y + 4);
    const __m128i y2 = off9(zt_off9_y + 8), y3 = off9(zt_off9_y + 12);
    for (; n - i >= 16; i += 16) {
        unsigned c = zt_ctz32(i + 16u);
        block_base bx = block_base_of(*x), by = block_base_of(*y);
        store_points_x4(out + i, block_float_x4(bx, x0), block_float_x4(by, y0));
        store_points_x4(out + i + 4, block_float_x4(bx, x1), block_float_x4(by, y1));
        store_points_x4(out + i + 8, block_float_x4(bx, x2), block_float_x4(by, y2));
        store_points_x4(out + i + 12, block_float_x4(bx, x3), block_float_x4(by, y3));
        *x ^= ZT_LAST16_X ^ (0x80000000u >> c);
        *y ^= ZT_LAST16_Y ^ zt_sobol_matrix1[c];
    }
    return i;
}

static uint32_t gray_sobol_x4(uint32_t i, uint32_t n, uint32_t *x, uint32_t *y,
                              zt_float2 *out)
{
    const __m128i x0 = off9(zt_off9_x), y0 = off9(zt_off9_y);
    for (; n - i >= 4; i += 4) {
        unsigned c = zt_ctz32(i + 4u);
        store_points_x4(out + i, block_float_x4(block_base_of(*x), x0),
                        block_float_x4(block_base_of(*y), y0));
        *x ^= ZT_LAST4_X ^ (0x80000000u >> c);
        *y ^= ZT_LAST4_Y ^ zt_sobol_matrix1[c];
    }
    return i;
}
#endif

void zt_gray_vdc_float(uint32_t n, uint32_t scramble, float *out)
{
    uint32_t v = scramble, i = 0;
#ifdef ZT_GRAY_BLOCKS
    i = gray_vdc_x16(0, n, &v, out);
    i = gray_vdc_x4(i, n, &v, out);
#endif
    for (; i < n; ++i) {
        out[i] = zt_float_pbrt(v);
        v ^= ZT_VDC_COLUMN(i);
    }
}

void zt_gray_sobol_float(uint32_t n, uint32_t sx, uint32_t sy, zt_float2 *out)
{
    uint32_t x = sx, y = sy, i = 0;
#ifdef ZT_GRAY_BLOCKS
    i = gray_sobol_x16(0, n, &x, &y, out);
    i = gray_sobol_x4(i, n, &x, &y, out);
#endif
    for (; i < n; ++i) {
        unsigned c = zt_ctz32(i + 1u);
        out[i].x = zt_float_pbrt(x);
        out[i].y = zt_float_pbrt(y);
        x ^= 0x80000000u >> c;
        y ^= zt_sobol_matrix1[c];
    }
}

/* ------------------------------------------------------------ public API */

zt_status zt_van_der_corput(uint32_t n, uint32_t scramble, float *out)
{
    if (n == 0)
        return ZT_OK;
    if (!out)
        return ZT_ERR_INVALID_ARGUMENT;
    zt_gray_vdc_float(n, scramble, out);
    return ZT_OK;
}

zt_status zt_sobol02(uint32_t n, uint32_t scramble_x, uint32_t scramble_y,
                     zt_float2 *out)
{
    if (n == 0)
        return ZT_OK;
    if (!out)
        return ZT_ERR_INVALID_ARGUMENT;
    zt_gray_sobol_float(n, scramble_x, scramble_y, out);
    return ZT_OK;
}

zt_status zt_van_der_corput_u32(uint32_t n, uint32_t scramble, uint32_t *out)
{
    if (n == 0)
        return ZT_OK;
    if (!out)
        return ZT_ERR_INVALID_ARGUMENT;
    zt_gray_vdc_u32(n, scramble, out);
    return ZT_OK;
}

zt_status zt_sobol02_u32(uint32_t n, uint32_t scramble_x, uint32_t scramble_y,
                         uint32_t *out)
{
    if (n == 0)
        return ZT_OK;
    if (!out)
        return ZT_ERR_INVALID_ARGUMENT;
    zt_gray_sobol_u32(n, scramble_x, scramble_y, out);
    return ZT_OK;
}
