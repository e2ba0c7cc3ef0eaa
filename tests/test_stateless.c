/* test_stateless.c - the Gray-code sequences: exact bits, the (0,2)
 * property of every aligned block, pbrt-v3's float conversion at its
 * hard values, and the Owen-scrambled sequence. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "nets.h"
#include "zerotwo.h"

/* The seed's closed forms: x of Gray index i is bitreverse(g(i)); y is the
 * second Sobol' matrix times g(i), column k with bit 31-j set iff
 * (j & ~k) == 0.  Written from the definition, independently of lib/. */
static uint32_t rev32(uint32_t v)
{
    uint32_t r = 0;
    int k;
    for (k = 0; k < 32; ++k)
        if (v & (1u << k))
            r |= 1u << (31 - k);
    return r;
}

static uint32_t sobol1_column(unsigned k)
{
    uint32_t c = 0;
    unsigned j;
    for (j = 0; j < 32; ++j)
        if ((j & ~k) == 0)
            c |= 1u << (31 - j);
    return c;
}

static uint32_t sobol1_of(uint32_t a)
{
    uint32_t y = 0;
    unsigned k;
    for (k = 0; k < 32; ++k)
        if (a & (1u << k))
            y ^= sobol1_column(k);
    return y;
}

static void test_matrix_columns(void)
{
    CHECK(sobol1_column(0) == 0x80000000u, "column 0");
    CHECK(sobol1_column(1) == 0xc0000000u, "column 1");
    CHECK(sobol1_column(7) == 0xff000000u, "column 7");
    CHECK(sobol1_column(8) == 0x80800000u, "column 8");
    CHECK(sobol1_column(31) == 0xffffffffu, "column 31");
}

static void test_closed_form(void)
{
    enum { N = 4099 }; /* not a power of two on purpose */
    static uint32_t xy[2 * N], v[N];
    uint32_t scrambles[] = {0u, 0xffffffffu, 0x12345678u, 0x80000000u};
    size_t s;
    uint32_t i;
    for (s = 0; s < 4; ++s) {
        uint32_t sx = scrambles[s], sy = ~scrambles[s];
        int bad = 0;
        CHECK_STATUS(zt_sobol02_u32(N, sx, sy, xy), ZT_OK);
        CHECK_STATUS(zt_van_der_corput_u32(N, sx, v), ZT_OK);
        for (i = 0; i < N && !bad; ++i) {
            uint32_t g = i ^ (i >> 1);
            if (xy[2 * i] != (rev32(g) ^ sx) || xy[2 * i + 1] != (sobol1_of(g) ^ sy) ||
                v[i] != (rev32(g) ^ sx)) {
                bad = 1;
                CHECK(0, "point %u of scramble %08x: got (%08x, %08x), vdc %08x", i, sx,
                      xy[2 * i], xy[2 * i + 1], v[i]);
            }
        }
    }
}

static void test_first_points_exact(void)
{
    zt_float2 p[4];
    uint32_t want[8] = {0x00000000u, 0x00000000u, 0x3f000000u, 0x3f000000u,
                        0x3f400000u, 0x3e800000u, 0x3e800000u, 0x3f400000u};
    int i;
    CHECK_STATUS(zt_sobol02(4, 0, 0, p), ZT_OK);
    for (i = 0; i < 4; ++i) {
        CHECK(float_bits(p[i].x) == want[2 * i], "x%d = %08x", i, float_bits(p[i].x));
        CHECK(float_bits(p[i].y) == want[2 * i + 1], "y%d = %08x", i, float_bits(p[i].y));
    }
}

/* Every aligned block of 2^m consecutive points is a net, for every m,
 * every scramble including all-ones. */
static void test_aligned_blocks_are_nets(void)
{
    enum { LOG_N = 14, N = 1 << LOG_N };
    static uint32_t xy[2 * N], xs[N], ys[N], v[N];
    uint32_t scrambles[] = {0u, 0xffffffffu, 0xdeadbeefu};
    size_t s;
    unsigned m;
    for (s = 0; s < 3; ++s) {
        uint32_t i;
        zt_sobol02_u32(N, scrambles[s], scrambles[s] * 7u, xy);
        zt_van_der_corput_u32(N, scrambles[s], v);
        for (i = 0; i < N; ++i) {
            xs[i] = xy[2 * i];
            ys[i] = xy[2 * i + 1];
        }
        for (m = 0; m <= LOG_N; ++m) {
            uint32_t start;
            int ok = 1;
            for (start = 0; start < N && ok; start += 1u << m)
                ok = is_net_u32(xs + start, ys + start, m) &&
                     is_stratified_u32(v + start, m);
            CHECK(ok, "scramble %08x: every block of 2^%u is a net", scrambles[s], m);
        }
    }
}

/* pbrt-v3's conversion is kept bit for bit, hard values included. */
static void test_pbrt_conversion(void)
{
    float f;
    zt_float2 p;
    /* 0x7fffffff rounds onto 0.5: the next stratum's boundary (kept). */
    zt_van_der_corput(1, 0x7fffffffu, &f);
    CHECK(float_bits(f) == 0x3f000000u, "0x7fffffff -> 0.5, got %08x", float_bits(f));
    /* 0xffffff7f is below the rounding edge: 1 - 2^-24 from rounding. */
    zt_van_der_corput(1, 0xffffff7fu, &f);
    CHECK(float_bits(f) == 0x3f7fffffu, "0xffffff7f -> 0x3f7fffff, got %08x", float_bits(f));
    /* 0xffffff80 and up round to 1.0, then the clamp gives 1 - 2^-24. */
    zt_van_der_corput(1, 0xffffff80u, &f);
    CHECK(float_bits(f) == 0x3f7fffffu, "0xffffff80 clamps, got %08x", float_bits(f));
    zt_sobol02(1, 0xffffffffu, 0xffffffffu, &p);
    CHECK(p.x < 1.0f && p.y < 1.0f, "all-ones scramble stays below 1");
    CHECK(float_bits(p.x) == 0x3f7fffffu && float_bits(p.y) == 0x3f7fffffu, "clamped");
    /* 1 is 2^-32: exact, not flushed. */
    zt_van_der_corput(1, 1u, &f);
    CHECK(float_bits(f) == 0x2f800000u, "1 -> 2^-32, got %08x", float_bits(f));
}

static void test_floats_match_u32(void)
{
    enum { N = 1000 };
    static float f[N];
    static zt_float2 p[N];
    static uint32_t u[2 * N];
    uint32_t i;
    int bad = 0;
    zt_van_der_corput(N, 0xffffffffu, f);
    zt_van_der_corput_u32(N, 0xffffffffu, u);
    for (i = 0; i < N; ++i) {
        float want = fminf((float)u[i] * 0x1p-32f, 0x1.fffffep-1f);
        if (float_bits(f[i]) != float_bits(want) || !(f[i] >= 0.0f && f[i] < 1.0f))
            bad = 1;
    }
    CHECK(!bad, "van_der_corput floats are pbrt's conversion of the u32 values");
    zt_sobol02(N, 0xffffffffu, 0x7fffffffu, p);
    zt_sobol02_u32(N, 0xffffffffu, 0x7fffffffu, u);
    bad = 0;
    for (i = 0; i < N; ++i)
        if (float_bits(p[i].x) != float_bits(fminf((float)u[2 * i] * 0x1p-32f, 0x1.fffffep-1f)) ||
            float_bits(p[i].y) != float_bits(fminf((float)u[2 * i + 1] * 0x1p-32f, 0x1.fffffep-1f)))
            bad = 1;
    CHECK(!bad, "sobol02 floats are pbrt's conversion of the u32 values");
}

/* The block fill converts four words at a time (hi * 2^16 + lo, one
 * rounding): compare it with the scalar (float)v on values at rounding
 * ties (v = k * 256 + 128 above 2^31: exactly between two floats, where
 * round-to-nearest-even decides), just below the 1.0 edge, and random. */
static void test_block_conversion_at_ties(void)
{
    static float f[8];
    static zt_float2 p[8];
    static uint32_t u[16];
    uint64_t h = 1;
    int t, bad = 0, k;
    for (t = 0; t < 200000; ++t) {
        uint32_t s;
        h = h * 6364136223846793005ULL + 1442695040888963407ULL;
        s = (uint32_t)(h >> 32);
        if (t % 3 == 0)
            s = (s & ~0xffu) | 0x80u; /* a tie for values >= 2^31 */
        if (t % 3 == 1)
            s = (s & ~0x1ffu) | 0x100u; /* a tie for values in [2^24, 2^25) scaled */
        if (t % 1000 == 0)
            s = 0xffffff7fu + (uint32_t)(t / 1000 % 2); /* the 1.0 edge */
        zt_van_der_corput(8, s, f);
        zt_van_der_corput_u32(8, s, u);
        for (k = 0; k < 8; ++k)
            bad |= float_bits(f[k]) != float_bits(fminf((float)u[k] * 0x1p-32f, 0x1.fffffep-1f));
        zt_sobol02(8, s, ~s, p);
        zt_sobol02_u32(8, s, ~s, u);
        for (k = 0; k < 8; ++k)
            bad |= float_bits(p[k].x) != float_bits(fminf((float)u[2 * k] * 0x1p-32f, 0x1.fffffep-1f)) ||
                   float_bits(p[k].y) != float_bits(fminf((float)u[2 * k + 1] * 0x1p-32f, 0x1.fffffep-1f));
    }
    CHECK(!bad, "block conversion equals (float)v * 2^-32 at ties and edges");
}

static void test_prefix_and_bad_input(void)
{
    static zt_float2 a[100], b[37];
    zt_sobol02(100, 9, 11, a);
    zt_sobol02(37, 9, 11, b);
    CHECK(memcmp(a, b, sizeof b) == 0, "a shorter n is a prefix");
    CHECK_STATUS(zt_sobol02(0, 0, 0, NULL), ZT_OK);
    CHECK_STATUS(zt_van_der_corput(0, 0, NULL), ZT_OK);
    CHECK_STATUS(zt_sobol02_u32(0, 0, 0, NULL), ZT_OK);
    CHECK_STATUS(zt_van_der_corput_u32(0, 0, NULL), ZT_OK);
    CHECK_STATUS(zt_sobol02_owen(0, 0, NULL), ZT_OK);
    CHECK_STATUS(zt_sobol02(1, 0, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_van_der_corput(1, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sobol02_u32(1, 0, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_van_der_corput_u32(1, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(zt_sobol02_owen(1, 0, NULL), ZT_ERR_INVALID_ARGUMENT);
}

/* The Owen sequence: a net in every aligned block, on the floats, and
 * different seeds give different points. */
static void test_owen_sequence(void)
{
    enum { LOG_N = 14, N = 1 << LOG_N };
    static zt_float2 p[N], q[N];
    static uint32_t xs[N], ys[N];
    uint64_t seeds[] = {0u, 1u, UINT64_MAX};
    size_t s;
    for (s = 0; s < 3; ++s) {
        unsigned m;
        uint32_t i;
        int in_range = 1;
        CHECK_STATUS(zt_sobol02_owen(N, seeds[s], p), ZT_OK);
        for (i = 0; i < N; ++i) {
            in_range &= p[i].x >= 0.0f && p[i].x < 1.0f && p[i].y >= 0.0f && p[i].y < 1.0f;
            xs[i] = fixed_of(p[i].x);
            ys[i] = fixed_of(p[i].y);
        }
        CHECK(in_range, "owen floats in [0, 1)");
        for (m = 0; m <= LOG_N; m += 2) {
            uint32_t start;
            int ok = 1;
            for (start = 0; start < N && ok; start += 1u << m)
                ok = is_net_u32(xs + start, ys + start, m);
            CHECK(ok, "owen seed %llu: every block of 2^%u a net", (unsigned long long)seeds[s], m);
        }
    }
    zt_sobol02_owen(N, 1, p);
    zt_sobol02_owen(N, 2, q);
    CHECK(memcmp(p, q, sizeof p) != 0, "seeds 1 and 2 differ");
    zt_sobol02_owen(N, 2, p);
    CHECK(memcmp(p, q, sizeof p) == 0, "the same seed gives the same points");
}

int main(void)
{
    test_matrix_columns();
    test_closed_form();
    test_first_points_exact();
    test_aligned_blocks_are_nets();
    test_pbrt_conversion();
    test_floats_match_u32();
    test_block_conversion_at_ties();
    test_prefix_and_bad_input();
    test_owen_sequence();
    return check_report("test_stateless");
}
