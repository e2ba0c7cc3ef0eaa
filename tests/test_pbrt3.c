/* test_pbrt3.c - PBRT3 mode against an independent plain rendition of
 * pbrt-v3 (bench/pbrt3_plain.h: written for clarity, not speed) over many
 * configurations, shuffles past the fast-remainder table included; the
 * block fills against the scalar conversion at rounding ties; the whole
 * pixel a net; shuffles are permutations; NO_SHUFFLE spends the same
 * draws; errors where pbrt-v3 aborts; limits.  (The eight streams of the
 * real pbrt-v3 are tests of their own, through tests/pbrt3_stream.c.) */
#include <stdlib.h>

#include "check.h"
#include "nets.h"
#include "zerotwo.h"
#include "../bench/pbrt3_plain.h"

static zt_sampler *make(int64_t spp, int32_t dims, uint32_t flags)
{
    zt_options o;
    zt_sampler *s = NULL;
    zt_options_init(&o);
    o.mode = ZT_MODE_PBRT3;
    o.samples_per_pixel = spp;
    o.sampled_dimensions = dims;
    o.flags = flags;
    CHECK_STATUS(zt_sampler_create(&o, &s), ZT_OK);
    return s;
}

/* Compare every table of pixel after pixel (and across a clone) with the
 * plain implementation, including 1D/2D fallback draws and arrays. */
static void compare_config(uint32_t spp, uint32_t dims, const uint32_t *size1,
                           uint32_t n1, const uint32_t *size2, uint32_t n2,
                           int clone_seed)
{
    plain_sampler p;
    zt_sampler *proto = make(spp, (int32_t)dims, 0), *s = proto;
    uint32_t i, pix;
    int bad = 0;
    float *vals = (float *)malloc(sizeof(float) * 2 * spp);

    p.spp = spp;
    p.dims = dims;
    p.n1 = n1;
    p.n2 = n2;
    p.size1 = size1;
    p.size2 = size2;
    p.s1d = (float *)malloc(sizeof(float) * (dims * spp + 1));
    p.s2d = (float *)malloc(sizeof(float) * (2 * dims * spp + 1));
    p.a1d = (float **)malloc(sizeof(float *) * (n1 + 1));
    p.a2d = (float **)malloc(sizeof(float *) * (n2 + 1));
    for (i = 0; i < n1; ++i) {
        p.a1d[i] = (float *)malloc(sizeof(float) * (size1[i] * spp + 1));
        CHECK_STATUS(zt_request_1d_array(proto, (int32_t)size1[i]), ZT_OK);
    }
    for (i = 0; i < n2; ++i) {
        p.a2d[i] = (float *)malloc(sizeof(float) * (2 * size2[i] * spp + 1));
        CHECK_STATUS(zt_request_2d_array(proto, (int32_t)size2[i]), ZT_OK);
    }
    plain_rng_init(&p.rng);
    if (clone_seed) {
        CHECK_STATUS(zt_sampler_clone(proto, (uint64_t)(int64_t)clone_seed, &s), ZT_OK);
        plain_set_sequence(&p.rng, (uint64_t)(int64_t)clone_seed);
    }
    for (pix = 0; pix < 3 && !bad; ++pix) {
        uint32_t d, k;
        CHECK_STATUS(zt_start_pixel(s, (int32_t)pix, -(int32_t)pix), ZT_OK);
        plain_start_pixel(&p);
        for (d = 0; d < dims; ++d) {
            zt_pixel_1d(s, (int32_t)d, vals);
            for (k = 0; k < spp; ++k)
                bad |= float_bits(vals[k]) != float_bits(p.s1d[d * spp + k]);
            zt_pixel_2d(s, (int32_t)d, (zt_float2 *)(void *)vals);
            for (k = 0; k < 2 * spp; ++k)
                bad |= float_bits(vals[k]) != float_bits(p.s2d[2 * d * spp + k]);
        }
        for (k = 0; k < spp; ++k) {
            zt_float2 q;
            /* all dims, one 1D and one 2D fallback each sample */
            for (d = 0; d < dims; ++d) {
                bad |= float_bits(zt_get_1d(s)) != float_bits(p.s1d[d * spp + k]);
                q = zt_get_2d(s);
                bad |= float_bits(q.x) != float_bits(p.s2d[2 * (d * spp + k)]);
                bad |= float_bits(q.y) != float_bits(p.s2d[2 * (d * spp + k) + 1]);
            }
            bad |= float_bits(zt_get_1d(s)) != float_bits(plain_uniform_float(&p.rng));
            q = zt_get_2d(s);
            bad |= float_bits(q.y) != float_bits(plain_uniform_float(&p.rng)); /* GCC order */
            bad |= float_bits(q.x) != float_bits(plain_uniform_float(&p.rng));
            for (i = 0; i < n1; ++i) {
                const float *a = zt_get_1d_array(s, (int32_t)size1[i]);
                uint32_t e;
                bad |= a == NULL;
                for (e = 0; a && e < size1[i]; ++e)
                    bad |= float_bits(a[e]) != float_bits(p.a1d[i][k * size1[i] + e]);
            }
            for (i = 0; i < n2; ++i) {
                const zt_float2 *a = zt_get_2d_array(s, (int32_t)size2[i]);
                uint32_t e;
                bad |= a == NULL;
                for (e = 0; a && e < size2[i]; ++e) {
                    bad |= float_bits(a[e].x) != float_bits(p.a2d[i][2 * (k * size2[i] + e)]);
                    bad |= float_bits(a[e].y) != float_bits(p.a2d[i][2 * (k * size2[i] + e) + 1]);
                }
            }
            zt_start_next_sample(s);
        }
    }
    CHECK(!bad, "spp %u dims %u arrays %u/%u clone %d: equal to plain pbrt-v3", spp,
          dims, n1, n2, clone_seed);
    for (i = 0; i < n1; ++i)
        free(p.a1d[i]);
    for (i = 0; i < n2; ++i)
        free(p.a2d[i]);
    free(p.a1d);
    free(p.a2d);
    free(p.s1d);
    free(p.s2d);
    free(vals);
    if (s != proto)
        zt_sampler_destroy(s);
    zt_sampler_destroy(proto);
}

static void test_against_plain(void)
{
    uint32_t a1[] = {4, 1, 0, 16}, a2[] = {64, 2, 1, 0};
    compare_config(16, 5, NULL, 0, NULL, 0, 0);
    compare_config(1, 1, NULL, 0, NULL, 0, 3);
    compare_config(2, 0, a1, 2, a2, 2, -1);
    compare_config(64, 4, a1, 4, a2, 4, 77);
    compare_config(1024, 2, NULL, 0, a2, 1, 123456);
    compare_config(8, 3, a1 + 2, 1, a2 + 3, 1, 0x7fffffff);
    compare_config(4096, 1, a1 + 3, 1, NULL, 0, 9);
    /* Bounds past the 2^16 of the fast-remainder table divide: an outer
     * shuffle of 2^17 samples (1D, 2D, blocks of 2), and inner shuffles
     * of 2^17 elements. */
    {
        uint32_t two[] = {2}, big[] = {1u << 17};
        compare_config(1u << 17, 1, two, 1, two, 1, 5);
        compare_config(1, 1, big, 1, big, 1, 0);
    }
}

/* The Gray-code fills work on blocks of 16 and 4 points with the block's
 * shared low bits (lib/graycode.c): every length's floats must equal
 * pbrt's scalar conversion of the 32-bit values, above all where the
 * rounding is a tie (the low bits of the scramble exactly half an ulp at
 * each of the rounding positions 5..8 of values in [2^28, 2^32)), next to
 * the 1.0 edge, and where a rounding carries into the block's top bits. */
static void test_block_fill_at_ties(void)
{
    static float f[1100];
    static zt_float2 p[1100];
    static uint32_t u[2 * 1100];
    const uint32_t lens[] = {1, 3, 4, 5, 15, 16, 17, 19, 20, 31, 32, 36, 48, 63, 64, 65, 1027};
    uint64_t h = 7;
    int t, bad = 0;
    size_t l;
    for (t = 0; t < 4000; ++t) {
        uint32_t s, k;
        h = h * 6364136223846793005ULL + 1442695040888963407ULL;
        s = (uint32_t)(h >> 32);
        switch (t % 8) {
        case 0: case 1: case 2: case 3: { /* a tie at bit 5 + t % 4 */
            uint32_t pos = 5u + (uint32_t)(t % 4);
            s = (s & ~((2u << pos) - 1u)) | (1u << (pos - 1u)) | ((uint32_t)(t & 8) << (pos - 3u));
            break;
        }
        case 4: s |= 0x0fffffffu; break;        /* rounding carries into the top bits */
        case 5: s = 0xffffff7fu + (uint32_t)(t / 8 % 3); break; /* the 1.0 edge */
        default: break;                         /* random */
        }
        l = (size_t)t % (sizeof lens / sizeof lens[0]);
        zt_van_der_corput(lens[l], s, f);
        zt_van_der_corput_u32(lens[l], s, u);
        for (k = 0; k < lens[l]; ++k)
            bad |= float_bits(f[k]) != float_bits(plain_float(u[k]));
        zt_sobol02(lens[l], ~s, s, p);
        zt_sobol02_u32(lens[l], ~s, s, u);
        for (k = 0; k < lens[l]; ++k)
            bad |= float_bits(p[k].x) != float_bits(plain_float(u[2 * k])) ||
                   float_bits(p[k].y) != float_bits(plain_float(u[2 * k + 1]));
    }
    CHECK(!bad, "block fills equal pbrt's conversion at ties, edges and carries");
}

/* The whole pixel of every dimension is a net; the shuffles lose no
 * point (sorted values equal the unshuffled Gray-code fill). */
static int cmp_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? -1 : x > y;
}

static void test_pixel_is_net_and_permutation(void)
{
    enum { SPP = 1024, M = 10 };
    zt_sampler *s = make(SPP, 3, 0);
    static zt_float2 p[SPP];
    static uint32_t xs[SPP], ys[SPP];
    int pix, d, ok = 1, net = 1;
    for (pix = 0; pix < 4; ++pix) {
        zt_start_pixel(s, pix, 0);
        for (d = 0; d < 3; ++d) {
            int i;
            zt_pixel_2d(s, d, p);
            for (i = 0; i < SPP; ++i) {
                ok &= p[i].x >= 0.0f && p[i].x < 1.0f && p[i].y >= 0.0f && p[i].y < 1.0f;
                /* pbrt's rounding can move a point onto the next
                 * boundary; strata of 2^-10 are far coarser than that
                 * except for values within 2^-25 of one: check on the
                 * truncated top bits of the float. */
                xs[i] = fixed_of(p[i].x);
                ys[i] = fixed_of(p[i].y);
            }
            net &= is_net_u32(xs, ys, M);
        }
    }
    CHECK(ok, "floats in [0, 1)");
    CHECK(net, "every pixel's 2D dimension is a (0,10,2)-net");
    zt_sampler_destroy(s);

    /* Permutation: NO_SHUFFLE keeps draws but no swaps; sorting both gives
     * the same multiset. */
    {
        zt_sampler *a = make(SPP, 1, 0), *b = make(SPP, 1, ZT_FLAG_NO_SHUFFLE);
        static float fa[SPP], fb[SPP];
        static uint32_t ua[SPP], ub[SPP];
        int i, same_set = 1, moved = 0;
        zt_start_pixel(a, 0, 0);
        zt_start_pixel(b, 0, 0);
        zt_pixel_1d(a, 0, fa);
        zt_pixel_1d(b, 0, fb);
        for (i = 0; i < SPP; ++i) {
            ua[i] = float_bits(fa[i]);
            ub[i] = float_bits(fb[i]);
            moved |= ua[i] != ub[i];
        }
        qsort(ua, SPP, sizeof ua[0], cmp_u32);
        qsort(ub, SPP, sizeof ub[0], cmp_u32);
        for (i = 0; i < SPP; ++i)
            same_set &= ua[i] == ub[i];
        CHECK(same_set, "the shuffle is a permutation");
        CHECK(moved, "and it moves points");
        /* The RNG draws are the same: the next pixel's scramble agrees. */
        zt_start_pixel(a, 1, 0);
        zt_start_pixel(b, 1, 0);
        zt_pixel_1d(a, 0, fa);
        zt_pixel_1d(b, 0, fb);
        qsort(fa, SPP, sizeof fa[0], cmp_u32); /* bit order = value order here */
        qsort(fb, SPP, sizeof fb[0], cmp_u32);
        CHECK(memcmp(fa, fb, sizeof fa) == 0, "NO_SHUFFLE spends the same draws");
        zt_sampler_destroy(a);
        zt_sampler_destroy(b);
    }
}

/* NO_SHUFFLE keeps every draw: after a pixel with arrays of every shape
 * (zero-length, 2, 4, 64, and an outer shuffle past the fast-remainder
 * table) the fallback draws of both samplers agree. */
static void test_no_shuffle_spends_the_same_draws(void)
{
    const int32_t spps[] = {16, 1 << 17};
    int c, bad = 0;
    for (c = 0; c < 2; ++c) {
        zt_sampler *a = make(spps[c], 2, 0), *b = make(spps[c], 2, ZT_FLAG_NO_SHUFFLE);
        const int32_t sizes[] = {0, 2, 4, 64};
        int k, pix;
        for (k = 0; k < (c ? 2 : 4); ++k) {
            CHECK_STATUS(zt_request_1d_array(a, sizes[k]), ZT_OK);
            CHECK_STATUS(zt_request_1d_array(b, sizes[k]), ZT_OK);
            CHECK_STATUS(zt_request_2d_array(a, sizes[k]), ZT_OK);
            CHECK_STATUS(zt_request_2d_array(b, sizes[k]), ZT_OK);
        }
        for (pix = 0; pix < 2; ++pix) {
            zt_start_pixel(a, pix, 0);
            zt_start_pixel(b, pix, 0);
            (void)zt_get_1d(a); /* the sampled dimensions */
            (void)zt_get_1d(a);
            (void)zt_get_1d(b);
            (void)zt_get_1d(b);
            bad |= float_bits(zt_get_1d(a)) != float_bits(zt_get_1d(b)); /* a fallback */
            zt_start_next_sample(a);
            zt_start_next_sample(b);
        }
        zt_sampler_destroy(a);
        zt_sampler_destroy(b);
    }
    CHECK(!bad, "NO_SHUFFLE with arrays of every shape spends the same draws");
}

static void test_errors_where_pbrt_aborts(void)
{
    zt_sampler *s = make(4, 1, 0);
    const float *a;
    float v, w;
    zt_float2 q;
    CHECK_STATUS(zt_request_1d_array(s, 3), ZT_ERR_INVALID_ARGUMENT); /* unrounded */
    CHECK_STATUS(zt_request_1d_array(s, 4), ZT_OK);
    CHECK_STATUS(zt_request_2d_array(s, 0), ZT_OK);
    CHECK_STATUS(zt_start_pixel(s, 0, 0), ZT_OK);
    CHECK_STATUS(zt_request_1d_array(s, 4), ZT_ERR_BAD_STATE);
    /* wrong size: NULL, and the cursor does not move */
    a = zt_get_1d_array(s, 8);
    CHECK(a == NULL, "wrong size gives NULL");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_ARRAY_MISMATCH);
    a = zt_get_1d_array(s, 4);
    CHECK(a != NULL, "the right size still works after a mismatch");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_OK);
    a = zt_get_1d_array(s, 4);
    CHECK(a == NULL, "no array left: NULL");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_ARRAY_MISMATCH);
    CHECK(zt_get_2d_array(s, 0) != NULL, "zero-length array: non-NULL");
    CHECK(zt_get_2d_array(s, 0) == NULL, "then none left");
    CHECK_STATUS(zt_pixel_1d(s, 1, &v), ZT_ERR_INVALID_ARGUMENT); /* a fallback dim */
    CHECK_STATUS(zt_pixel_1d(s, -1, &v), ZT_ERR_INVALID_ARGUMENT);
    /* past the last sample: 0 and BAD_STATE, no RNG draw */
    while (zt_start_next_sample(s)) {
    }
    v = zt_get_1d(s);
    CHECK(v == 0.0f, "get past the end returns 0");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_BAD_STATE);
    q = zt_get_2d(s);
    CHECK(q.x == 0.0f && q.y == 0.0f, "2D get past the end returns 0");
    CHECK(zt_get_1d_array(s, 4) == NULL, "array past the end: NULL");
    CHECK_STATUS(zt_sampler_last_error(s), ZT_ERR_BAD_STATE);
    /* still usable: the same as a fresh sampler at the same point */
    {
        zt_sampler *t = make(4, 1, 0);
        zt_request_1d_array(t, 4);
        zt_request_2d_array(t, 0);
        zt_start_pixel(t, 0, 0);
        while (zt_start_next_sample(t)) {
        }
        zt_start_pixel(s, 1, 0);
        zt_start_pixel(t, 1, 0);
        v = zt_get_1d(s);
        w = zt_get_1d(t);
        CHECK(float_bits(v) == float_bits(w), "after errors, the same stream as a fresh sampler");
        v = zt_get_1d(s); /* a fallback draw */
        w = zt_get_1d(t);
        CHECK(float_bits(v) == float_bits(w), "fallback draws agree too");
        zt_sampler_destroy(t);
    }
    zt_sampler_destroy(s);
}

static void test_limits(void)
{
    zt_sampler *s = make((int64_t)1 << 31, 0, 0); /* largest spp, nothing stored */
    CHECK(zt_samples_per_pixel(s) == (int64_t)1 << 31, "spp 2^31");
    /* spp * max(n, 1) <= 2^31: n = 0 is exactly at the limit (and stores
     * nothing), n = 2 is one past it */
    CHECK_STATUS(zt_request_2d_array(s, 0), ZT_OK);
    CHECK_STATUS(zt_request_1d_array(s, 2), ZT_ERR_TOO_LARGE);
    CHECK_STATUS(zt_request_2d_array(s, 1 << 30), ZT_ERR_TOO_LARGE);
    CHECK_STATUS(zt_request_2d_array(s, 1 << 30), ZT_ERR_TOO_LARGE);
    zt_sampler_destroy(s);
    s = make(1 << 10, 1, 0);
    /* 2^21 values per sample is exactly 2^31 in all: within the limit but
     * 8 GiB of storage, which no test should touch; one past it is
     * refused before anything is allocated. */
    CHECK_STATUS(zt_request_1d_array(s, 1 << 22), ZT_ERR_TOO_LARGE);
    CHECK_STATUS(zt_request_1d_array(s, 1 << 10), ZT_OK); /* 2^20 values, 4 MiB */
    CHECK_STATUS(zt_request_1d_array(s, INT32_MAX), ZT_ERR_TOO_LARGE);
    CHECK_STATUS(zt_request_1d_array(s, -4), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_request_1d_array(s, (1 << 21) + 1), ZT_ERR_INVALID_ARGUMENT);
    zt_sampler_destroy(s);
}

int main(void)
{
    test_against_plain();
    test_block_fill_at_ties();
    test_pixel_is_net_and_permutation();
    test_no_shuffle_spends_the_same_draws();
    test_errors_where_pbrt_aborts();
    test_limits();
    return check_report("test_pbrt3");
}
