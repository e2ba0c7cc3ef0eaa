/* convert.h - 32-bit fixed point to float, the two ways zerotwo needs. */
#ifndef ZT_CONVERT_H
#define ZT_CONVERT_H

#include <stdint.h>

/* pbrt-v3's conversion, kept bit for bit for PBRT3 mode and the stateless
 * Gray-code sequences: (float)v rounds to nearest-even into 24 bits, then
 * the scale by 2^-32 is exact.  Every v >= 0xffffff80 rounds to 2^32 and so
 * to 1.0f before the clamp; v = 0x7fffffff rounds onto 0.5, the next
 * stratum's boundary.  The clamp value is 1 - 2^-24 (0x1.fffffep-1). */
static inline float zt_float_pbrt(uint32_t v)
{
    float f = (float)v * 0x1p-32f;
    return f < 0x1.fffffep-1f ? f : 0x1.fffffep-1f;
}

/* PIXEL mode's conversion: keep the top 24 bits (truncate) and scale.
 * Exact, monotone, < 1, and floor-like, so a point never leaves its
 * dyadic interval [k/2^m, (k+1)/2^m) for any m <= 24. */
static inline float zt_float_exact(uint32_t v)
{
    return (float)(v >> 8) * 0x1p-24f;
}

#endif
