/* stream.c - jump-ahead of pbrt-v3's RNG. */
#include "stream.h"

/* Compose the affine map s -> m s + c with itself by repeated squaring. */
zt_jump zt_jump_of(uint64_t inc, uint64_t k)
{
    uint64_t cur_mult = ZT_PCG32_MULT, cur_plus = inc;
    zt_jump acc;
    acc.mult = 1u;
    acc.plus = 0u;
    while (k > 0) {
        if (k & 1u) {
            acc.mult *= cur_mult;
            acc.plus = acc.plus * cur_mult + cur_plus;
        }
        cur_plus = (cur_mult + 1u) * cur_plus;
        cur_mult *= cur_mult;
        k >>= 1;
    }
    return acc;
}
