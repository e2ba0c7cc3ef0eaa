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

/* zt_float_pbrt on four words.  SSE2 converts only signed words, so v is
 * split as hi * 2^16 + lo: both halves convert exactly, hi * 2^16 is
 * exact, and the one rounding of the sum is that of (float)v, to nearest
 * even.  Then the exact scale and pbrt's clamp. */
static inline __m128 pbrt_float_x4(__m128i v)
{
    __m128 hi = _mm_cvtepi32_ps(_mm_srli_epi32(v, 16));
    __m128 lo = _mm_cvtepi32_ps(_mm_and_si128(v, _mm_set1_epi32(0xffff)));
    __m128 f = _mm_add_ps(_mm_mul_ps(hi, _mm_set1_ps(65536.0f)), lo);
    return _mm_min_ps(_mm_mul_ps(f, _mm_set1_ps(0x1p-32f)), _mm_set1_ps(0x1.fffffep-1f));
}

/* An aligned block of four Gray-code points is P, P^C0, P^C0^C1, P^C1
 * (the steps inside it are columns ctz(4b+1), ctz(4b+2), ctz(4b+3) =
 * 0, 1, 0 for every b), and the next block starts at P^C1^C[ctz(4b+4)].
 * So four points cost two XORs of constant vectors and one ctz. */
#define ZT_GRAY_BLOCKS 1
static uint32_t gray_vdc_x4(uint32_t i, uint32_t n, uint32_t *v, float *out)
{
    const __m128i off = _mm_setr_epi32(0, (int)0x80000000u, (int)0xc0000000u, 0x40000000);
    for (; n - i >= 4; i += 4) { /* not i + 4 <= n: it wraps at n >= 2^32 - 4 */
        __m128i p = _mm_xor_si128(_mm_set1_epi32((int)*v), off);
        _mm_storeu_ps(out + i, pbrt_float_x4(p));
        *v ^= 0x40000000u ^ (0x80000000u >> zt_ctz32(i + 4u));
    }
    return i;
}

static uint32_t gray_sobol_x4(uint32_t i, uint32_t n, uint32_t *x, uint32_t *y,
                              zt_float2 *out)
{
    /* y columns 0 and 1 are 0x80000000 and 0xc0000000 */
    const __m128i ox = _mm_setr_epi32(0, (int)0x80000000u, (int)0xc0000000u, 0x40000000);
    const __m128i oy = _mm_setr_epi32(0, (int)0x80000000u, 0x40000000, (int)0xc0000000u);
    for (; n - i >= 4; i += 4) { /* not i + 4 <= n: it wraps at n >= 2^32 - 4 */
        unsigned c = zt_ctz32(i + 4u);
        __m128 fx = pbrt_float_x4(_mm_xor_si128(_mm_set1_epi32((int)*x), ox));
        __m128 fy = pbrt_float_x4(_mm_xor_si128(_mm_set1_epi32((int)*y), oy));
        _mm_storeu_ps(&out[i].x, _mm_unpacklo_ps(fx, fy));     /* x0 y0 x1 y1 */
        _mm_storeu_ps(&out[i + 2].x, _mm_unpackhi_ps(fx, fy)); /* x2 y2 x3 y3 */
        *x ^= 0x40000000u ^ (0x80000000u >> c);
        *y ^= 0xc0000000u ^ zt_sobol_matrix1[c];
    }
    return i;
}

/* The same on aligned blocks of sixteen: the points of the block at 16b
 * are P ^ off[t], t < 16, where off[t] is the XOR of the columns 0..3
 * that the Gray code of t selects (so the same for every block), and the
 * next block starts at P ^ off[15] ^ C[ctz(16b + 16)].  Sixteen points
 * cost one broadcast, four XORs of constant vectors and one ctz per
 * coordinate; the conversions are all that is left. */
#define ZT_OFF16_X 0, (int)0x80000000u, (int)0xc0000000u, 0x40000000, \
                   0x60000000, (int)0xe0000000u, (int)0xa0000000u, 0x20000000, \
                   0x30000000, (int)0xb0000000u, (int)0xf0000000u, 0x70000000, \
                   0x50000000, (int)0xd0000000u, (int)0x90000000u, 0x10000000
#define ZT_OFF16_Y 0, (int)0x80000000u, 0x40000000, (int)0xc0000000u, \
                   0x60000000, (int)0xe0000000u, 0x20000000, (int)0xa0000000u, \
                   0x50000000, (int)0xd0000000u, 0x10000000, (int)0x90000000u, \
                   0x30000000, (int)0xb0000000u, 0x70000000, (int)0xf0000000u
static const int32_t zt_off16_x[16] = {ZT_OFF16_X};
static const int32_t zt_off16_y[16] = {ZT_OFF16_Y};

static uint32_t gray_vdc_x16(uint32_t n, uint32_t *v, float *out)
{
    const __m128i o0 = _mm_loadu_si128((const __m128i *)(const void *)(zt_off16_x + 0));
    const __m128i o1 = _mm_loadu_si128((const __m128i *)(const void *)(zt_off16_x + 4));
    const __m128i o2 = _mm_loadu_si128((const __m128i *)(const void *)(zt_off16_x + 8));
    const __m128i o3 = _mm_loadu_si128((const __m128i *)(const void *)(zt_off16_x + 12));
    uint32_t i;
    for (i = 0; n - i >= 16; i += 16) { /* not i + 16 <= n: it wraps near 2^32 */
        __m128i p = _mm_set1_epi32((int)*v);
        _mm_storeu_ps(out + i, pbrt_float_x4(_mm_xor_si128(p, o0)));
        _mm_storeu_ps(out + i + 4, pbrt_float_x4(_mm_xor_si128(p, o1)));
        _mm_storeu_ps(out + i + 8, pbrt_float_x4(_mm_xor_si128(p, o2)));
        _mm_storeu_ps(out + i + 12, pbrt_float_x4(_mm_xor_si128(p, o3)));
        *v ^= 0x10000000u ^ (0x80000000u >> zt_ctz32(i + 16u));
    }
    return i;
}

static uint32_t gray_sobol_x16(uint32_t n, uint32_t *x, uint32_t *y, zt_float2 *out)
{
    uint32_t i, k;
    for (i = 0; n - i >= 16; i += 16) { /* not i + 16 <= n: it wraps near 2^32 */
        unsigned c = zt_ctz32(i + 16u);
        __m128i px = _mm_set1_epi32((int)*x), py = _mm_set1_epi32((int)*y);
        for (k = 0; k < 16; k += 4) {
            __m128 fx = pbrt_float_x4(_mm_xor_si128(
                px, _mm_loadu_si128((const __m128i *)(const void *)(zt_off16_x + k))));
            __m128 fy = pbrt_float_x4(_mm_xor_si128(
                py, _mm_loadu_si128((const __m128i *)(const void *)(zt_off16_y + k))));
            _mm_storeu_ps(&out[i + k].x, _mm_unpacklo_ps(fx, fy));     /* x0 y0 x1 y1 */
            _mm_storeu_ps(&out[i + k + 2].x, _mm_unpackhi_ps(fx, fy)); /* x2 y2 x3 y3 */
        }
        *x ^= 0x10000000u ^ (0x80000000u >> c);
        *y ^= 0xf0000000u ^ zt_sobol_matrix1[c];
    }
    return i;
}
#endif

void zt_gray_vdc_float(uint32_t n, uint32_t scramble, float *out)
{
    uint32_t v = scramble, i = 0;
#ifdef ZT_GRAY_BLOCKS
    i = gray_vdc_x16(n, &v, out);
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
    i = gray_sobol_x16(n, &x, &y, out);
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
