/* pcg32.c - PCG32 sequence selection and the multi-lane fill. */
#include "pcg32.h"

void zt_pcg32_set_sequence(zt_pcg32 *r, uint64_t seq)
{
    r->state = 0u;
    r->inc = (seq << 1u) | 1u;
    (void)zt_pcg32_next(r);
    r->state += ZT_PCG32_DEFAULT_STATE;
    (void)zt_pcg32_next(r);
}

enum { LANES = 8 };

void zt_pcg32_fill(zt_pcg32 *r, uint32_t *out, size_t n)
{
    uint64_t lane[LANES];
    uint64_t mult_l, inc_l;
    size_t i = 0;
    unsigned k;

    if (n >= 2 * LANES) {
        /* lane[k] = state after k steps; one step of a lane is L steps of
         * the generator: s -> mult_l * s + inc_l with
         * mult_l = M^L, inc_l = inc * (M^(L-1) + ... + M + 1). */
        uint64_t s = r->state;
        mult_l = 1u;
        inc_l = 0u;
        for (k = 0; k < LANES; ++k) {
            lane[k] = s;
            s = s * ZT_PCG32_MULT + r->inc;
            inc_l = inc_l * ZT_PCG32_MULT + r->inc;
            mult_l *= ZT_PCG32_MULT;
        }
        for (; i + LANES <= n; i += LANES) {
            for (k = 0; k < LANES; ++k) {
                out[i + k] = zt_pcg32_output(lane[k]);
                lane[k] = lane[k] * mult_l + inc_l;
            }
        }
        r->state = lane[0];
    }
    for (; i < n; ++i)
        out[i] = zt_pcg32_next(r);
}
