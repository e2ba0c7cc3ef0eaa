/* graycode.h - generator matrices and the Gray-code loop. */
#ifndef ZT_GRAYCODE_H
#define ZT_GRAYCODE_H

#include <stdint.h>

#include "zerotwo.h"

/* Column k of the second Sobol' matrix (Pascal's triangle mod 2): bit
 * (31 - j) is set exactly when (j & ~k) == 0.  The first matrix is Van der
 * Corput's: column k is 0x80000000 >> k. */
extern const uint32_t zt_sobol_matrix1[32];

/* The Gray-code loop: out[i] = scramble ^ (XOR of the columns selected by
 * the Gray code of i).  Point i+1 is point i XOR column ctz(i+1). */
void zt_gray_vdc_u32(uint32_t n, uint32_t scramble, uint32_t *out);
void zt_gray_sobol_u32(uint32_t n, uint32_t sx, uint32_t sy, uint32_t *out);
/* The same loops with pbrt-v3's float conversion applied per point. */
void zt_gray_vdc_float(uint32_t n, uint32_t scramble, float *out);
void zt_gray_sobol_float(uint32_t n, uint32_t sx, uint32_t sy, zt_float2 *out);

#endif
