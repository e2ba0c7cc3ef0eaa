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

void zt_gray_vdc_float(uint32_t n, uint32_t scramble, float *out)
{
    uint32_t v = scramble, i;
    for (i = 0; i < n; ++i) {
        out[i] = zt_float_pbrt(v);
        v ^= ZT_VDC_COLUMN(i);
    }
}

void zt_gray_sobol_float(uint32_t n, uint32_t sx, uint32_t sy, zt_float2 *out)
{
    uint32_t x = sx, y = sy, i;
    for (i = 0; i < n; ++i) {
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
