/* nets.h - exact elementary-interval checks on 32-bit values and floats.
 *
 * A set of 2^m points is a (0,m,2)-net when every elementary interval of
 * area 2^-m, of every shape 2^-a x 2^-(m-a), holds exactly one point.  With
 * 2^m points and 2^m intervals of one shape, "exactly one" is "no two
 * points share an interval": a bitmap of 2^m cells per shape. */
#ifndef ZT_NETS_H
#define ZT_NETS_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* The 32-bit fixed-point position of a float in [0, 1): exact for every
 * float the library returns (their bits end above 2^-32). */
static inline uint32_t fixed_of(float f)
{
    return (uint32_t)((double)f * 4294967296.0);
}

/* 1 if xs/ys (2^m points, 32-bit fixed point) form a (0,m,2)-net. */
static inline int is_net_u32(const uint32_t *xs, const uint32_t *ys, unsigned m)
{
    size_t n = (size_t)1 << m, i;
    unsigned a;
    unsigned char *seen = (unsigned char *)malloc(n);
    int ok = 1;
    if (!seen)
        return 0;
    for (a = 0; a <= m && ok; ++a) {
        unsigned b = m - a;
        memset(seen, 0, n);
        for (i = 0; i < n; ++i) {
            size_t cx = a ? xs[i] >> (32 - a) : 0;
            size_t cy = b ? ys[i] >> (32 - b) : 0;
            size_t cell = (cx << b) | cy;
            if (seen[cell]) {
                ok = 0;
                break;
            }
            seen[cell] = 1;
        }
    }
    free(seen);
    return ok;
}

/* 1 if the 2^m values are stratified: one in each [k/2^m, (k+1)/2^m). */
static inline int is_stratified_u32(const uint32_t *xs, unsigned m)
{
    size_t n = (size_t)1 << m, i;
    unsigned char *seen = (unsigned char *)calloc(n, 1);
    int ok = 1;
    if (!seen)
        return 0;
    for (i = 0; i < n && ok; ++i) {
        size_t c = m ? xs[i] >> (32 - m) : 0;
        if (seen[c])
            ok = 0;
        seen[c] = 1;
    }
    free(seen);
    return ok;
}

#endif
