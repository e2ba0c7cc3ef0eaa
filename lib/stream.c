/* stream.c - refill and jump-ahead of the buffered PCG32 stream. */
#include "stream.h"

void zt_stream_refill(zt_stream *s)
{
    zt_pcg32_fill(&s->rng, s->buf, ZT_STREAM_BUF);
    s->pos = 0;
    s->len = ZT_STREAM_BUF;
}

/* Advance an LCG by delta steps in O(log delta) (Brown, "Random number
 * generation with arbitrary strides", 1994): compose the affine map
 * s -> m s + c with itself by repeated squaring. */
static void zt_pcg32_advance(zt_pcg32 *r, uint64_t delta)
{
    uint64_t cur_mult = ZT_PCG32_MULT, cur_plus = r->inc;
    uint64_t acc_mult = 1u, acc_plus = 0u;
    while (delta > 0) {
        if (delta & 1u) {
            acc_mult *= cur_mult;
            acc_plus = acc_plus * cur_mult + cur_plus;
        }
        cur_plus = (cur_mult + 1u) * cur_plus;
        cur_mult *= cur_mult;
        delta >>= 1;
    }
    r->state = acc_mult * r->state + acc_plus;
}

void zt_stream_skip(zt_stream *s, uint64_t k)
{
    uint32_t left = s->len - s->pos;
    if (k <= left) {
        s->pos += (uint32_t)k;
        return;
    }
    zt_pcg32_advance(&s->rng, k - left);
    s->pos = s->len = 0;
}

zt_pcg32 zt_stream_position(const zt_stream *s)
{
    zt_pcg32 r = s->rng;
    /* rng sits after the buffer: step back over the unread draws. */
    zt_pcg32_advance(&r, (uint64_t)0 - (s->len - s->pos));
    return r;
}
