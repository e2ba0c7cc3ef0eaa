/* pcg32.c - PCG32 sequence selection. */
#include "pcg32.h"

void zt_pcg32_set_sequence(zt_pcg32 *r, uint64_t seq)
{
    r->state = 0u;
    r->inc = (seq << 1u) | 1u;
    (void)zt_pcg32_next(r);
    r->state += ZT_PCG32_DEFAULT_STATE;
    (void)zt_pcg32_next(r);
}
