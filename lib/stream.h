/* stream.h - pbrt-v3's RNG as a buffered stream, with pbrt's bounded draw
 * made fast by precomputed reciprocals.  The draws are the very same as
 * pbrt-v3's, in the same order; only how they are computed differs. */
#ifndef ZT_STREAM_H
#define ZT_STREAM_H

#include <stdint.h>

#include "pcg32.h"

enum { ZT_STREAM_BUF = 512 };

/* Draws [next .. ) of the generator: buf[pos .. len) are the next draws,
 * then rng continues the stream. */
typedef struct zt_stream {
    zt_pcg32 rng;
    uint32_t pos, len;
    uint32_t buf[ZT_STREAM_BUF];
} zt_stream;

static inline void zt_stream_reset(zt_stream *s, const zt_pcg32 *rng)
{
    s->rng = *rng;
    s->pos = s->len = 0;
}

void zt_stream_refill(zt_stream *s);

static inline uint32_t zt_stream_next(zt_stream *s)
{
    if (s->pos == s->len)
        zt_stream_refill(s);
    return s->buf[s->pos++];
}

/* Skip k draws (jumping the LCG when k passes the buffer). */
void zt_stream_skip(zt_stream *s, uint64_t k);

/* The generator positioned at the stream's next draw (the tests use it
 * to check zt_stream_skip against serial draws). */
zt_pcg32 zt_stream_position(const zt_stream *s);

static inline float zt_stream_float(zt_stream *s)
{
    float f = (float)zt_stream_next(s) * 0x1p-32f;
    return f < 0x1.fffffep-1f ? f : 0x1.fffffep-1f;
}

/* ------------------------------------------------ bounded draws, fast */

/* Lemire, Kaser and Kurz (2019), "Faster remainder by direct computation":
 * with M = floor((2^64 - 1) / b) + 1, a % b == ((M * a mod 2^64) * b) >> 64
 * for every 32-bit a and b >= 1.  M is computed once per bound (the
 * shuffles use the same bounds every pixel), so the draw has no division.
 * b = 1 gives M = 0 and the right answer 0. */
static inline uint64_t zt_fastmod_magic(uint32_t b)
{
    return UINT64_MAX / b + 1u;
}

static inline uint32_t zt_mulhi64_32(uint64_t lo, uint32_t b)
{
    /* (lo * b) >> 64 for a 64-bit lo and a 32-bit b, in two 32x32 halves:
     * portable, and as fast as a 128-bit multiply where that exists. */
    uint64_t p0 = (lo & 0xffffffffu) * b;
    uint64_t p1 = (lo >> 32) * b;
    return (uint32_t)((p1 + (p0 >> 32)) >> 32);
}

static inline uint32_t zt_fastmod(uint32_t a, uint64_t magic, uint32_t b)
{
    return zt_mulhi64_32(magic * a, b);
}

/* pbrt-v3's UniformUInt32(b): threshold = 2^32 mod b; draw r until
 * r >= threshold; return r % b.  threshold < b, so r >= b passes without
 * computing it: the rejection test costs one compare in all but a
 * b / 2^32 fraction of draws. */
static inline uint32_t zt_stream_bounded(zt_stream *s, uint32_t b,
                                         uint64_t magic)
{
    uint32_t r = zt_stream_next(s);
    if (r < b) {
        uint32_t threshold = zt_fastmod(0u - b, magic, b);
        while (r < threshold)
            r = zt_stream_next(s);
    }
    return zt_fastmod(r, magic, b);
}

#endif
