/* pixel_golden.c - print PIXEL mode's values for a fixed set of
 * configurations, so that tests/vectors/pixel/golden.txt freezes them (as
 * tests/vectors/pbrt3 freezes PBRT3 mode): from 1.1 on a change of any
 * PIXEL value is a decision, made by regenerating that file:
 *
 *   build-make/tests/pixel_golden --all > tests/vectors/pixel/golden.txt.new
 *   (then put the header line back on top; tests/check_vector.sh compares)
 *
 * Covered: every scramble, the flags NO_SHUFFLE and BLUE_NOISE, spp 1, 16
 * and 2^20, pixels near 0 and at the int32 limits, 1D and 2D dimensions
 * inside and beyond the cache, 1D and 2D arrays (in a pixel loop and by
 * random access), random access, the bulk calls and the stateless calls,
 * and zt_sobol02_owen.  Values are printed as the hex of their bits. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "zerotwo.h"

static unsigned bits(float f)
{
    unsigned u;
    memcpy(&u, &f, sizeof u);
    return u;
}

static zt_sampler *make(int64_t spp, int scramble, uint32_t flags, uint64_t seed, int arrays)
{
    zt_options o;
    zt_sampler *s = NULL;
    zt_options_init(&o);
    o.samples_per_pixel = spp;
    o.scramble = scramble;
    o.flags = flags;
    o.seed = seed;
    if (zt_sampler_create(&o, &s) != ZT_OK)
        return NULL;
    if (arrays && (zt_request_1d_array(s, 2) != ZT_OK || zt_request_2d_array(s, 4) != ZT_OK)) {
        zt_sampler_destroy(s);
        return NULL;
    }
    return s;
}

/* One line per sample: 1D dims 0..3 and 40, 2D dims 0..3 and 40, the
 * arrays. */
static void sample_line(zt_sampler *s, const char *tag, int32_t x, int32_t y, int64_t i)
{
    int d, e;
    const float *a1;
    const zt_float2 *a2;
    printf("%s %d %d %lld", tag, (int)x, (int)y, (long long)i);
    for (d = 0; d < 4; ++d)
        printf(" %08x", bits(zt_get_1d(s)));
    for (d = 0; d < 4; ++d) {
        zt_float2 p = zt_get_2d(s);
        printf(" %08x %08x", bits(p.x), bits(p.y));
    }
    for (d = 4; d < 40; ++d) {
        (void)zt_get_1d(s);
        (void)zt_get_2d(s);
    }
    {
        zt_float2 p = zt_get_2d(s);
        printf(" %08x %08x %08x", bits(zt_get_1d(s)), bits(p.x), bits(p.y));
    }
    a1 = zt_get_1d_array(s, 2);
    a2 = zt_get_2d_array(s, 4);
    for (e = 0; a1 && e < 2; ++e)
        printf(" %08x", bits(a1[e]));
    for (e = 0; a2 && e < 4; ++e)
        printf(" %08x %08x", bits(a2[e].x), bits(a2[e].y));
    printf("\n");
}

static int config(int64_t spp, int scramble, uint32_t flags, uint64_t seed)
{
    static const int32_t px[][2] = {{0, 0}, {17, -3}, {INT32_MAX, INT32_MIN}};
    zt_sampler *s = make(spp, scramble, flags, seed, 1);
    int k, n = spp < 2 ? (int)spp : 2;
    if (!s)
        return 1;
    printf("config spp %lld scramble %d flags %u seed %llu\n", (long long)spp, scramble,
           (unsigned)flags, (unsigned long long)seed);
    for (k = 0; k < 3; ++k) {
        int64_t i = 0;
        zt_start_pixel(s, px[k][0], px[k][1]);
        do /* the pixel loop: the first n samples */
            sample_line(s, "loop", px[k][0], px[k][1], i++);
        while (zt_start_next_sample(s) && i < n);
        /* random access: the last sample, and one in the middle */
        zt_set_sample_number(s, spp - 1);
        sample_line(s, "jump", px[k][0], px[k][1], spp - 1);
        zt_set_sample_number(s, spp / 3);
        sample_line(s, "jump", px[k][0], px[k][1], spp / 3);
    }
    /* bulk and stateless */
    if (spp <= 16) {
        zt_float2 b2[16];
        float b1[16];
        int i;
        zt_start_pixel(s, 5, 6);
        zt_pixel_1d(s, 3, b1);
        zt_pixel_2d(s, 2, b2);
        printf("bulk");
        for (i = 0; i < (int)spp; ++i)
            printf(" %08x %08x %08x", bits(b1[i]), bits(b2[i].x), bits(b2[i].y));
        printf("\n");
    }
    {
        int32_t qx[6] = {0, -1, 1000, INT32_MIN, 7, 3}, qy[6] = {0, 2, -1000, INT32_MAX, 7, 9};
        int32_t qd[6] = {0, 1, 31, 32, 1000, 1 << 20};
        int64_t qi[6];
        float o1[6];
        zt_float2 o2[6];
        int i;
        for (i = 0; i < 6; ++i)
            qi[i] = (int64_t)((uint64_t)(i * 7919) % (uint64_t)spp);
        zt_sample_1d_many(s, 6, qx, qy, qi, qd, o1);
        zt_sample_2d_many(s, 6, qx, qy, qi, qd, o2);
        printf("stateless");
        for (i = 0; i < 6; ++i)
            printf(" %08x %08x %08x", bits(o1[i]), bits(o2[i].x), bits(o2[i].y));
        printf("\n");
    }
    zt_sampler_destroy(s);
    return 0;
}

int main(int argc, char **argv)
{
    static const int scr[3] = {ZT_SCRAMBLE_OWEN, ZT_SCRAMBLE_XOR, ZT_SCRAMBLE_NONE};
    static const uint32_t flags[3] = {0, ZT_FLAG_NO_SHUFFLE, ZT_FLAG_BLUE_NOISE};
    static const int64_t spps[3] = {1, 16, (int64_t)1 << 20};
    int a, b, c, fail = 0;
    zt_float2 owen[64];
    if (argc != 2 || strcmp(argv[1], "--all") != 0) {
        fprintf(stderr, "usage: pixel_golden --all\n");
        return 2;
    }
    for (a = 0; a < 3; ++a)
        for (b = 0; b < 3; ++b)
            for (c = 0; c < 3; ++c)
                fail |= config(spps[c], scr[a], flags[b], 0x5eed0000u + (unsigned)(3 * a + b));
    if (zt_sobol02_owen(64, 12345, owen) != ZT_OK)
        return 1;
    printf("sobol02_owen 64 12345");
    for (a = 0; a < 64; ++a)
        printf(" %08x %08x", bits(owen[a].x), bits(owen[a].y));
    printf("\n");
    return fail;
}
