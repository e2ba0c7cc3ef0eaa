/* test_hard_cases.c - the numerical and size edge cases, each with why it
 * is hard: extreme scrambles, values just below dyadic boundaries, the
 * last sample of a 2^31-sample pixel, arrays at the size limits and one
 * past them, pixel coordinates at INT32_MIN / INT32_MAX, seeds 0 and
 * 2^64 - 1.  Expected values are exact; where a value is not given by a
 * formula it is compared with the same value reached another way. */
#include <stdlib.h>

#include "check.h"
#include "convert.h"
#include "nets.h"
#include "zerotwo.h"

#define SPP_MAX ((int64_t)1 << 31)
#define ONE_MINUS_ULP 0x1.fffffep-1f /* 1 - 2^-24, the largest float < 1 */

static zt_sampler *make(int32_t mode, int32_t scramble, uint32_t flags, int64_t spp,
                        uint64_t seed)
{
    zt_options o;
    zt_sampler *s = NULL;
    zt_options_init(&o);
    o.mode = mode;
    o.scramble = scramble;
    o.flags = flags;
    o.samples_per_pixel = spp;
    o.seed = seed;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_OK);
    return s;
}

/* PBRT3 with no sampled dimensions: nothing stored per sample, so even
 * 2^31 samples cost nothing until a pixel starts. */
static zt_sampler *make_pbrt3_bare(int64_t spp)
{
    zt_options o;
    zt_sampler *s = NULL;
    zt_options_init(&o);
    o.mode = ZT_MODE_PBRT3;
    o.sampled_dimensions = 0;
    o.samples_per_pixel = spp;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_OK);
    return s;
}

static int in_unit(float f)
{
    return f >= 0.0f && f < 1.0f;
}

/* PIXEL mode's floats are k * 2^-24 (the exact conversion). */
static int is_grid24(float f)
{
    double t = (double)f * 16777216.0;
    return in_unit(f) && t == (double)(uint32_t)t;
}

/* pbrt-v3's conversion written from its definition with integers only:
 * round v to 24 significant bits, ties to even, scale by 2^-32, clamp at
 * 1 - 2^-24.  Independent of lib/convert.h. */
static float ref_pbrt(uint32_t v)
{
    uint64_t r = v;
    unsigned bits = 0;
    while (bits < 32 && (v >> bits) != 0)
        ++bits;
    if (bits > 24) {
        unsigned shift = bits - 24;
        uint64_t q = (uint64_t)v >> shift, rem = v & ((1u << shift) - 1u);
        uint64_t half = (uint64_t)1 << (shift - 1);
        if (rem > half || (rem == half && (q & 1u)))
            ++q;
        r = q << shift;
    }
    if (r >= ((uint64_t)1 << 32) - 256u) /* rounds to 1 - 2^-24 or 1: clamp */
        return ONE_MINUS_ULP;
    return (float)r * 0x1p-32f; /* r has <= 24 significant bits: exact */
}

/* Scramble 0 puts the first point exactly at 0; scramble 0xFFFFFFFF puts
 * it at the largest 32-bit value, which pbrt-v3's conversion rounds to
 * 2^32 = 1.0 before the clamp: the clamp is what keeps it below 1.  Every
 * point after flips some top bits, so the whole run stays in range. */
static void test_extreme_scrambles(void)
{
    enum { N = 1 << 12 };
    static float f[2 * N];
    static uint32_t u[2 * N], xs[N], ys[N];
    uint32_t scr[2] = {0u, 0xffffffffu};
    int k, i, bad;
    for (k = 0; k < 2; ++k) {
        CHECK_STATUS(zt_van_der_corput(N, scr[k], f), ZT_OK);
        CHECK_STATUS(zt_van_der_corput_u32(N, scr[k], u), ZT_OK);
        CHECK(u[0] == scr[k], "the loop starts at the scramble: %08x", u[0]);
        CHECK(float_bits(f[0]) == (k ? float_bits(ONE_MINUS_ULP) : 0u),
              "first VdC point of scramble %08x: %a", scr[k], f[0]);
        for (i = 0, bad = 0; i < N && !bad; ++i)
            if (!in_unit(f[i]) || float_bits(f[i]) != float_bits(ref_pbrt(u[i]))) {
                bad = 1;
                CHECK(0, "vdc %08x point %d: %a for %08x", scr[k], i, f[i], u[i]);
            }
        CHECK(is_stratified_u32(u, 12), "VdC with scramble %08x stratified", scr[k]);
        CHECK_STATUS(zt_sobol02(N, scr[k], scr[k], (zt_float2 *)(void *)f), ZT_OK);
        CHECK_STATUS(zt_sobol02_u32(N, scr[k], scr[k], u), ZT_OK);
        for (i = 0, bad = 0; i < 2 * N && !bad; ++i)
            if (!in_unit(f[i]) || float_bits(f[i]) != float_bits(ref_pbrt(u[i]))) {
                bad = 1;
                CHECK(0, "sobol %08x value %d: %a for %08x", scr[k], i, f[i], u[i]);
            }
        for (i = 0; i < N; ++i) {
            xs[i] = u[2 * i];
            ys[i] = u[2 * i + 1];
        }
        CHECK(is_net_u32(xs, ys, 12), "Sobol' with scrambles %08x a (0,12,2)-net", scr[k]);
    }
    /* Scrambles mixed: x at 0, y at all ones. */
    CHECK_STATUS(zt_sobol02(1, 0u, 0xffffffffu, (zt_float2 *)(void *)f), ZT_OK);
    CHECK(f[0] == 0.0f && float_bits(f[1]) == float_bits(ONE_MINUS_ULP), "(0, 1 - 2^-24)");
}

/* Just below a dyadic boundary B = t * 2^(32-m), v = B - 1 lies in the
 * stratum below B.  pbrt-v3's round-to-nearest can carry it onto B (e.g.
 * 0x7FFFFFFF becomes exactly 0.5); it must do so bit for bit (PBRT3 and
 * the stateless calls keep it), while PIXEL's truncating conversion must
 * never do it (its nets are checked on the floats).  0xFFFFFF7F rounds
 * down to 1 - 2^-24, 0xFFFFFF80 is a tie that rounds (to even) up to 1.0
 * and only the clamp brings it back. */
static void test_dyadic_boundaries(void)
{
    struct {
        uint32_t v;
        float pbrt, exact;
    } fixed[] = {
        {0x7fffffffu, 0.5f, 0.5f - 0x1p-24f},
        {0x80000000u, 0.5f, 0.5f},
        {0xffffff7fu, ONE_MINUS_ULP, ONE_MINUS_ULP},
        {0xffffff80u, ONE_MINUS_ULP, ONE_MINUS_ULP},
        {0xffffffffu, ONE_MINUS_ULP, ONE_MINUS_ULP},
        {0x3fffffffu, 0.25f, 0.25f - 0x1p-24f},
        {0x00ffffffu, 0x1.fffffep-9f, 0x1.fffep-9f}, /* 24 bits: pbrt exact; truncation drops 8 */
        {0x000000ffu, 0x1.fep-25f, 0.0f},
        {0x00000001u, 0x1p-32f, 0.0f},
    };
    size_t i;
    unsigned m;
    float f;
    for (i = 0; i < sizeof fixed / sizeof fixed[0]; ++i) {
        CHECK_STATUS(zt_van_der_corput(1, fixed[i].v, &f), ZT_OK);
        CHECK(float_bits(f) == float_bits(fixed[i].pbrt), "pbrt conversion of %08x: %a, want %a",
              fixed[i].v, f, fixed[i].pbrt);
        CHECK(float_bits(zt_float_pbrt(fixed[i].v)) == float_bits(fixed[i].pbrt),
              "zt_float_pbrt(%08x)", fixed[i].v);
        CHECK(float_bits(zt_float_exact(fixed[i].v)) == float_bits(fixed[i].exact),
              "exact conversion of %08x: %a, want %a", fixed[i].v, zt_float_exact(fixed[i].v),
              fixed[i].exact);
    }
    /* Every boundary of every level m = 1 .. 32, at its first, last and
     * a middle position. */
    for (m = 1; m <= 32; ++m) {
        uint64_t ts[3];
        int j;
        ts[0] = 1;
        ts[1] = ((uint64_t)1 << m) - 1u;
        ts[2] = ((uint64_t)1 << (m - 1)) | 1u;
        for (j = 0; j < 3; ++j) {
            uint32_t b = (uint32_t)(ts[j] << (32 - m)), v = b - 1u;
            float e = zt_float_exact(v), eb = zt_float_exact(b);
            CHECK_STATUS(zt_van_der_corput(1, v, &f), ZT_OK);
            CHECK(float_bits(f) == float_bits(ref_pbrt(v)), "pbrt(%08x) = %a, want %a", v, f,
                  ref_pbrt(v));
            CHECK(in_unit(f) && in_unit(e) && in_unit(eb), "in [0,1) at %08x", v);
            if (m <= 24) {
                /* the exact conversion stays below the boundary, and the
                 * boundary itself converts to exactly B * 2^-32 */
                CHECK((fixed_of(e) >> (32 - m)) == (uint32_t)ts[j] - 1u,
                      "exact(%08x) = %a left its stratum", v, e);
                CHECK((double)eb == (double)b * 0x1p-32, "exact(%08x) = %a", b, eb);
            }
        }
    }
}

/* Through PIXEL mode itself: with no scramble and no shuffle a 1D
 * dimension is the plain Van der Corput sequence in natural order (the
 * radical inverse of the sample index), so sample index i gives the value
 * bitreverse(i).  Index 0x7FFFFFFE's radical inverse is 0x7FFFFFFE, just
 * below 0.5, and index 0x7EFFFFFF's is 0xFFFFFF7E, just below 1: both in
 * a 2^31-sample pixel, reached by random access. */
static void test_boundaries_through_pixel_mode(void)
{
    zt_sampler *s = make(ZT_MODE_PIXEL, ZT_SCRAMBLE_NONE, ZT_FLAG_NO_SHUFFLE, SPP_MAX, 0);
    float f;
    if (!s)
        return;
    CHECK_STATUS(zt_start_pixel(s, 0, 0), ZT_OK);
    CHECK(zt_set_sample_number(s, 0x7ffffffe) == 1, "index 2^31 - 2");
    f = zt_get_1d(s);
    CHECK(float_bits(f) == float_bits(0.5f - 0x1p-24f), "just below 0.5 stays below: %a", f);
    CHECK(zt_set_sample_number(s, 0x7effffff) == 1, "index 0x7effffff");
    f = zt_get_1d(s);
    CHECK(float_bits(f) == float_bits(ONE_MINUS_ULP), "just below 1: %a", f);
    CHECK(zt_set_sample_number(s, 1) == 1, "index 1");
    f = zt_get_1d(s);
    CHECK(f == 0.5f, "radical inverse of 1 is 0.5: %a", f);
    zt_sampler_destroy(s);
}

/* A 2^31-sample PIXEL pixel: the sample index needs all 31 bits, the
 * last one by random access; nothing may be stored per sample.  The value
 * must be what a second sampler reached another way gives: stepping with
 * next from 2^31 - 2, a clone, and a fresh sampler. */
static void test_spp_2_31_last_sample(void)
{
    int32_t sc;
    int32_t scrambles[] = {ZT_SCRAMBLE_OWEN, ZT_SCRAMBLE_XOR, ZT_SCRAMBLE_NONE};
    for (sc = 0; sc < 3; ++sc) {
        zt_sampler *s = make(ZT_MODE_PIXEL, scrambles[sc], 0, SPP_MAX, 99);
        zt_sampler *t = make(ZT_MODE_PIXEL, scrambles[sc], 0, SPP_MAX, 99), *c = NULL;
        float a1, b1, c1;
        zt_float2 a2, b2, c2;
        const zt_float2 *arr, *tarr, *carr;
        if (!s || !t)
            return;
        CHECK_STATUS(zt_request_2d_array(s, 2), ZT_OK); /* spp * 2 = 2^32: the limit */
        CHECK_STATUS(zt_request_2d_array(t, 2), ZT_OK);
        CHECK_STATUS(zt_start_pixel(s, 7, -7), ZT_OK);
        CHECK(zt_set_sample_number(s, SPP_MAX - 1) == 1, "last sample is inside");
        a1 = zt_get_1d(s);
        CHECK_STATUS(zt_sampler_last_error(s), ZT_OK);
        a2 = zt_get_2d(s);
        arr = zt_get_2d_array(s, 2);
        CHECK(arr != NULL, "array at the last sample");
        CHECK(is_grid24(a1) && is_grid24(a2.x) && is_grid24(a2.y), "in [0,1), k 2^-24");
        /* the same by stepping */
        CHECK_STATUS(zt_start_pixel(t, 7, -7), ZT_OK);
        CHECK(zt_set_sample_number(t, SPP_MAX - 2) == 1, "2^31 - 2");
        CHECK(zt_start_next_sample(t) == 1, "next reaches the last sample");
        b1 = zt_get_1d(t);
        b2 = zt_get_2d(t);
        tarr = zt_get_2d_array(t, 2);
        CHECK(float_bits(a1) == float_bits(b1) && float_bits(a2.x) == float_bits(b2.x) &&
                  float_bits(a2.y) == float_bits(b2.y),
              "random access = stepping at 2^31 - 1 (scramble %d)", scrambles[sc]);
        CHECK(arr && tarr && memcmp(arr, tarr, 2 * sizeof *arr) == 0, "arrays agree");
        CHECK(arr && in_unit(arr[0].x) && in_unit(arr[1].y), "array values in range");
        /* 2 points of a 2^32-point (0,2)-sequence prefix: one per half in x and in y */
        CHECK(arr && (fixed_of(arr[0].x) >> 31) != (fixed_of(arr[1].x) >> 31) &&
                  (fixed_of(arr[0].y) >> 31) != (fixed_of(arr[1].y) >> 31),
              "the 2-point array is stratified");
        /* a clone with the same seed, moved to the same sample */
        CHECK_STATUS(zt_sampler_clone(t, 99, &c), ZT_OK);
        if (c) {
            CHECK(zt_set_sample_number(c, SPP_MAX - 1) == 1, "clone to the last sample");
            c1 = zt_get_1d(c);
            c2 = zt_get_2d(c);
            carr = zt_get_2d_array(c, 2);
            CHECK(float_bits(a1) == float_bits(c1) && float_bits(a2.y) == float_bits(c2.y),
                  "clone agrees at 2^31 - 1");
            CHECK(carr && arr && memcmp(arr, carr, 2 * sizeof *arr) == 0, "clone's array");
            zt_sampler_destroy(c);
        }
        /* past the end: no sample, gets fail and change nothing */
        CHECK(zt_start_next_sample(t) == 0, "no sample after 2^31 - 1");
        (void)zt_get_1d(t);
        CHECK_STATUS(zt_sampler_last_error(t), ZT_ERR_BAD_STATE);
        CHECK(zt_set_sample_number(t, SPP_MAX) == 0, "index 2^31 is past the end");
        CHECK(zt_get_2d_array(t, 2) == NULL, "array past the end");
        CHECK_STATUS(zt_sampler_last_error(t), ZT_ERR_BAD_STATE);
        CHECK(zt_set_sample_number(t, SPP_MAX - 1) == 1, "back");
        b1 = zt_get_1d(t);
        CHECK(float_bits(a1) == float_bits(b1), "unchanged after the failures");
        zt_sampler_destroy(s);
        zt_sampler_destroy(t);
    }
}

/* The array limits.  PIXEL: spp * n <= 2^32 (the array's points index
 * one 32-bit sequence: one more bit would wrap the index); PBRT3: spp *
 * max(n, 1) <= 2^31 (every value is stored).  One past the limit must be
 * TOO_LARGE and leave nothing half-built: the next request gets the next
 * index, and the arrays come out in order. */
static void test_array_limits(void)
{
    zt_sampler *s;
    const float *a;
    const zt_float2 *p;
    uint32_t xs[1 << 12], ys[1 << 12];
    int i;
    /* PIXEL, spp 2^20, n 2^12: 2^32 exactly; the last sample's array is a net */
    s = make(ZT_MODE_PIXEL, ZT_SCRAMBLE_OWEN, 0, (int64_t)1 << 20, 5);
    if (!s)
        return;
    CHECK_STATUS(zt_request_2d_array(s, 1 << 13), ZT_ERR_TOO_LARGE); /* 2^33 */
    CHECK_STATUS(zt_request_2d_array(s, 1 << 12), ZT_OK);           /* 2^32 */
    CHECK_STATUS(zt_request_1d_array(s, 1 << 13), ZT_ERR_TOO_LARGE);
    CHECK_STATUS(zt_request_1d_array(s, 1 << 12), ZT_OK);
    CHECK_STATUS(zt_request_2d_array(s, 2), ZT_OK);
    CHECK_STATUS(zt_start_pixel(s, -1, -1), ZT_OK);
    CHECK(zt_set_sample_number(s, ((int64_t)1 << 20) - 1) == 1, "last sample");
    p = zt_get_2d_array(s, 1 << 12);
    CHECK(p != NULL, "the 2^12 array at the last sample");
    for (i = 0; p && i < 1 << 12; ++i) {
        xs[i] = fixed_of(p[i].x);
        ys[i] = fixed_of(p[i].y);
    }
    CHECK(p && is_net_u32(xs, ys, 12), "the last sample's array is a (0,12,2)-net");
    a = zt_get_1d_array(s, 1 << 12);
    for (i = 0; a && i < 1 << 12; ++i)
        xs[i] = fixed_of(a[i]);
    CHECK(a && is_stratified_u32(xs, 12), "1D array stratified");
    CHECK(zt_get_2d_array(s, 2) != NULL, "the array after the refused one is next");
    CHECK(zt_get_2d_array(s, 2) == NULL, "and there is none after it");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_ARRAY_MISMATCH);
    zt_sampler_destroy(s);

    /* PIXEL, spp 2^31: n = 2 is the limit, 4 one past (and spp 2^31, n 2
     * runs in test_spp_2_31_last_sample); spp 8: n = 2^30 is past */
    s = make(ZT_MODE_PIXEL, ZT_SCRAMBLE_XOR, 0, SPP_MAX, 0);
    if (s) {
        CHECK_STATUS(zt_request_1d_array(s, 4), ZT_ERR_TOO_LARGE);
        CHECK_STATUS(zt_request_1d_array(s, 1 << 30), ZT_ERR_TOO_LARGE);
        CHECK_STATUS(zt_request_1d_array(s, 2), ZT_OK);
        CHECK_STATUS(zt_request_1d_array(s, 0), ZT_OK);
        zt_sampler_destroy(s);
    }
    s = make(ZT_MODE_PIXEL, ZT_SCRAMBLE_OWEN, 0, 8, 0);
    if (s) {
        CHECK_STATUS(zt_request_1d_array(s, 1 << 30), ZT_ERR_TOO_LARGE); /* 2^33 */
        CHECK_STATUS(zt_request_1d_array(s, INT32_MAX), ZT_ERR_TOO_LARGE);
        zt_sampler_destroy(s);
    }
    /* PBRT3, spp 2^31: n = 0 and 1 count as 1 (2^31, the limit), 2 one
     * past.  n = 0 stores nothing, so it is cheap to accept. */
    s = make_pbrt3_bare(SPP_MAX);
    if (s) {
        CHECK_STATUS(zt_request_2d_array(s, 2), ZT_ERR_TOO_LARGE);
        CHECK_STATUS(zt_request_1d_array(s, 2), ZT_ERR_TOO_LARGE);
        CHECK_STATUS(zt_request_2d_array(s, 0), ZT_OK);
        CHECK_STATUS(zt_request_1d_array(s, 0), ZT_OK);
        zt_sampler_destroy(s);
    }
    /* PBRT3 one past at other shapes.  (An accepted 2^31-value array is
     * 8 GiB or more, and meson's MALLOC_PERTURB_ would touch all of it:
     * the limit itself is taken above with n = 0, which stores nothing.) */
    s = make_pbrt3_bare((int64_t)1 << 16);
    if (s) {
        CHECK_STATUS(zt_request_2d_array(s, 1 << 16), ZT_ERR_TOO_LARGE); /* 2^32 */
        CHECK_STATUS(zt_request_1d_array(s, (1 << 15) + 1), ZT_ERR_INVALID_ARGUMENT);
        CHECK_STATUS(zt_request_1d_array(s, 1 << 4), ZT_OK);
        zt_sampler_destroy(s);
    }
    s = make_pbrt3_bare((int64_t)1 << 30);
    if (s) {
        CHECK_STATUS(zt_request_1d_array(s, 4), ZT_ERR_TOO_LARGE); /* 2^32 */
        CHECK_STATUS(zt_request_2d_array(s, 1 << 30), ZT_ERR_TOO_LARGE);
        CHECK_STATUS(zt_request_2d_array(s, 0), ZT_OK);
        zt_sampler_destroy(s);
    }
}

/* INT32_MIN and INT32_MAX: the pixel hash must take any int32 (no
 * overflow when packing or mixing, which UBSan would catch), the values
 * must be ordinary, and (PIXEL) depend only on the pixel, not on the
 * order pixels were visited.  PBRT3 ignores the coordinates as pbrt-v3
 * does: its values come from the RNG stream only. */
static void test_extreme_pixels(void)
{
    const int32_t px[][2] = {{INT32_MIN, INT32_MIN}, {INT32_MIN, INT32_MAX},
                             {INT32_MAX, INT32_MIN}, {INT32_MAX, INT32_MAX}};
    enum { SPP = 64 };
    float v[4][SPP], w[SPP];
    zt_float2 q[SPP];
    uint32_t xs[SPP], ys[SPP];
    zt_sampler *s = make(ZT_MODE_PIXEL, ZT_SCRAMBLE_DEFAULT, 0, SPP, 1);
    zt_sampler *t = make(ZT_MODE_PIXEL, ZT_SCRAMBLE_DEFAULT, 0, SPP, 1);
    zt_sampler *p = make(ZT_MODE_PBRT3, ZT_SCRAMBLE_DEFAULT, 0, SPP, 0);
    zt_sampler *r = make(ZT_MODE_PBRT3, ZT_SCRAMBLE_DEFAULT, 0, SPP, 0);
    int i, j, m;
    if (!s || !t || !p || !r)
        return;
    for (i = 0; i < 4; ++i) {
        CHECK_STATUS(zt_start_pixel(s, px[i][0], px[i][1]), ZT_OK);
        CHECK_STATUS(zt_pixel_1d(s, 3, v[i]), ZT_OK);
        CHECK_STATUS(zt_pixel_2d(s, 0, q), ZT_OK);
        for (j = 0; j < SPP; ++j) {
            xs[j] = fixed_of(q[j].x);
            ys[j] = fixed_of(q[j].y);
        }
        for (m = 0; m <= 6; ++m)
            for (j = 0; j < SPP; j += 1 << m)
                CHECK(is_net_u32(xs + j, ys + j, (unsigned)m), "pixel %d block %d of 2^%d a net",
                      i, j, m);
        for (j = 0; j < SPP; ++j)
            xs[j] = fixed_of(v[i][j]);
        CHECK(is_stratified_u32(xs, 6), "pixel %d 1D stratified", i);
    }
    /* Reverse order, another sampler: the same values per pixel. */
    for (i = 3; i >= 0; --i) {
        CHECK_STATUS(zt_start_pixel(t, px[i][0], px[i][1]), ZT_OK);
        CHECK_STATUS(zt_pixel_1d(t, 3, w), ZT_OK);
        CHECK(memcmp(w, v[i], sizeof w) == 0, "pixel %d: independent of visiting order", i);
    }
    CHECK(memcmp(v[1], v[2], sizeof v[1]) != 0, "(MIN, MAX) and (MAX, MIN) decorrelated");
    CHECK(memcmp(v[0], v[3], sizeof v[0]) != 0, "(MIN, MIN) and (MAX, MAX) decorrelated");
    /* PBRT3: the extreme pixel gives what pixel (0, 0) gives. */
    CHECK_STATUS(zt_start_pixel(p, INT32_MIN, INT32_MAX), ZT_OK);
    CHECK_STATUS(zt_start_pixel(r, 0, 0), ZT_OK);
    for (j = 0; j < 8; ++j) {
        float a = zt_get_1d(p), b = zt_get_1d(r);
        CHECK(in_unit(a) && float_bits(a) == float_bits(b), "PBRT3 ignores the pixel (%d)", j);
    }
    zt_sampler_destroy(s);
    zt_sampler_destroy(t);
    zt_sampler_destroy(p);
    zt_sampler_destroy(r);
}

/* Seeds 0 and 2^64 - 1: the all-zero and all-one words are where a weak
 * hash shows (fixed points, no avalanche).  PIXEL: both give nets and
 * different values, and a clone given the seed equals a fresh sampler
 * made with it.  PBRT3 clones truncate the seed to int32 and sign-extend:
 * 2^64 - 1, 0xFFFFFFFF and 0x12345678FFFFFFFF are all -1. */
static void test_extreme_seeds(void)
{
    enum { SPP = 256 };
    static float a[SPP], b[SPP], c[SPP];
    uint32_t xs[SPP];
    zt_float2 o0[SPP], o1[SPP];
    uint32_t ox[SPP], oy[SPP];
    zt_sampler *s0 = make(ZT_MODE_PIXEL, ZT_SCRAMBLE_OWEN, 0, SPP, 0);
    zt_sampler *s1 = make(ZT_MODE_PIXEL, ZT_SCRAMBLE_OWEN, 0, SPP, UINT64_MAX);
    zt_sampler *cl = NULL, *p = make(ZT_MODE_PBRT3, ZT_SCRAMBLE_DEFAULT, 0, 16, 0);
    zt_sampler *pc[3] = {NULL, NULL, NULL};
    uint64_t minus_one[3] = {UINT64_MAX, 0xffffffffu, 0x12345678ffffffffULL};
    int i, j;
    if (!s0 || !s1 || !p)
        return;
    CHECK_STATUS(zt_start_pixel(s0, 2, 3), ZT_OK);
    CHECK_STATUS(zt_start_pixel(s1, 2, 3), ZT_OK);
    CHECK_STATUS(zt_pixel_1d(s0, 0, a), ZT_OK);
    CHECK_STATUS(zt_pixel_1d(s1, 0, b), ZT_OK);
    for (i = 0; i < SPP; ++i)
        xs[i] = fixed_of(a[i]);
    CHECK(is_stratified_u32(xs, 8), "seed 0 stratified");
    for (i = 0; i < SPP; ++i)
        xs[i] = fixed_of(b[i]);
    CHECK(is_stratified_u32(xs, 8), "seed 2^64-1 stratified");
    CHECK(memcmp(a, b, sizeof a) != 0, "seeds 0 and 2^64-1 differ");
    CHECK_STATUS(zt_sampler_clone(s0, UINT64_MAX, &cl), ZT_OK);
    if (cl) {
        CHECK_STATUS(zt_pixel_1d(cl, 0, c), ZT_OK);
        CHECK(memcmp(b, c, sizeof b) == 0, "clone(seed 2^64-1) = fresh with 2^64-1");
        zt_sampler_destroy(cl);
    }
    /* stateless Owen with both seeds */
    CHECK_STATUS(zt_sobol02_owen(SPP, 0, o0), ZT_OK);
    CHECK_STATUS(zt_sobol02_owen(SPP, UINT64_MAX, o1), ZT_OK);
    for (i = 0; i < SPP; ++i) {
        ox[i] = fixed_of(o0[i].x);
        oy[i] = fixed_of(o0[i].y);
    }
    CHECK(is_net_u32(ox, oy, 8), "owen seed 0 a net");
    for (i = 0; i < SPP; ++i) {
        ox[i] = fixed_of(o1[i].x);
        oy[i] = fixed_of(o1[i].y);
    }
    CHECK(is_net_u32(ox, oy, 8), "owen seed 2^64-1 a net");
    CHECK(memcmp(o0, o1, sizeof o0) != 0, "owen seeds differ");
    /* PBRT3: three ways to write -1 give one stream */
    for (i = 0; i < 3; ++i) {
        CHECK_STATUS(zt_sampler_clone(p, minus_one[i], &pc[i]), ZT_OK);
        if (pc[i])
            CHECK_STATUS(zt_start_pixel(pc[i], 0, 0), ZT_OK);
    }
    for (j = 0; j < 32 && pc[0] && pc[1] && pc[2]; ++j) {
        float f0 = zt_get_1d(pc[0]), f1 = zt_get_1d(pc[1]), f2 = zt_get_1d(pc[2]);
        CHECK(in_unit(f0) && float_bits(f0) == float_bits(f1) && float_bits(f0) == float_bits(f2),
              "PBRT3 clone seeds truncate to int32 -1 (%d)", j);
        if (j % 4 == 3) {
            zt_start_next_sample(pc[0]);
            zt_start_next_sample(pc[1]);
            zt_start_next_sample(pc[2]);
        }
    }
    for (i = 0; i < 3; ++i)
        zt_sampler_destroy(pc[i]);
    /* PBRT3: clone seed 0 and 2^32 are both SetSequence(0) */
    {
        zt_sampler *z0 = NULL, *z1 = NULL;
        CHECK_STATUS(zt_sampler_clone(p, 0, &z0), ZT_OK);
        CHECK_STATUS(zt_sampler_clone(p, (uint64_t)1 << 32, &z1), ZT_OK);
        if (z0 && z1) {
            zt_start_pixel(z0, 0, 0);
            zt_start_pixel(z1, 0, 0);
            for (j = 0; j < 8; ++j) {
                zt_float2 u = zt_get_2d(z0), v = zt_get_2d(z1);
                CHECK(float_bits(u.x) == float_bits(v.x) && float_bits(u.y) == float_bits(v.y),
                      "seed 2^32 truncates to 0 (%d)", j);
            }
        }
        zt_sampler_destroy(z0);
        zt_sampler_destroy(z1);
    }
    zt_sampler_destroy(s0);
    zt_sampler_destroy(s1);
    zt_sampler_destroy(p);
}

int main(void)
{
    test_extreme_scrambles();
    test_dyadic_boundaries();
    test_boundaries_through_pixel_mode();
    test_spp_2_31_last_sample();
    test_array_limits();
    test_extreme_pixels();
    test_extreme_seeds();
    return check_report("test_hard_cases");
}
