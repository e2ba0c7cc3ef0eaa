/* bits.h - count trailing zeros and bit reversal, with portable fallbacks. */
#ifndef ZT_BITS_H
#define ZT_BITS_H

#include <stdint.h>

/* ctz of a nonzero word.  The Gray-code loops call it once per point. */
static inline unsigned zt_ctz32(uint32_t v)
{
#if defined(__GNUC__) || defined(__clang__)
    return (unsigned)__builtin_ctz(v);
#else
    unsigned n = 0;
    while (!(v & 1u)) { /* v != 0 is the caller's promise */
        v >>= 1;
        ++n;
    }
    return n;
#endif
}

/* Reverse the 32 bits of v: bit k goes to bit 31 - k. */
static inline uint32_t zt_reverse32(uint32_t v)
{
#if defined(__clang__) && defined(__has_builtin)
#if __has_builtin(__builtin_bitreverse32)
    return __builtin_bitreverse32(v);
#endif
#endif
    v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
    v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
    v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
#if defined(__GNUC__) || defined(__clang__)
    return __builtin_bswap32(v);
#else
    v = ((v >> 8) & 0x00ff00ffu) | ((v & 0x00ff00ffu) << 8);
    return (v >> 16) | (v << 16);
#endif
}

#endif
