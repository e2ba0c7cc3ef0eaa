/* test_pcg32.c - the multi-lane fill, jump-ahead, and the division-free
 * bounded draw give exactly pbrt-v3's stream. */
#include "check.h"
#include "pcg32.h"
#include "stream.h"
#include "../bench/pbrt3_plain.h"

static void test_default_stream(void)
{
    /* pbrt-v3's default RNG: the first draws, from its own definition. */
    zt_pcg32 r;
    plain_rng p;
    int i, bad = 0;
    zt_pcg32_default(&r);
    plain_rng_init(&p);
    for (i = 0; i < 1000; ++i)
        bad |= zt_pcg32_next(&r) != plain_next(&p);
    CHECK(!bad, "default stream equals the plain PCG32");
}

static void test_fill_matches_serial(void)
{
    static uint32_t out[4096];
    size_t sizes[] = {0, 1, 7, 8, 15, 16, 17, 31, 64, 1000, 4096};
    size_t s, i;
    for (s = 0; s < sizeof sizes / sizeof sizes[0]; ++s) {
        zt_pcg32 r, q;
        int bad = 0;
        zt_pcg32_set_sequence(&r, 12345u + s);
        q = r;
        zt_pcg32_fill(&r, out, sizes[s]);
        for (i = 0; i < sizes[s]; ++i)
            bad |= out[i] != zt_pcg32_next(&q);
        CHECK(!bad, "fill of %zu equals serial draws", sizes[s]);
        CHECK(r.state == q.state, "fill of %zu leaves the state after its draws", sizes[s]);
    }
}

static void test_stream_skip_and_position(void)
{
    uint64_t skips[] = {0, 1, 5, 511, 512, 513, 100000, 1u << 31};
    size_t s;
    for (s = 0; s < sizeof skips / sizeof skips[0]; ++s) {
        zt_stream st;
        zt_pcg32 r, pos;
        uint64_t k;
        uint32_t got, want;
        zt_pcg32_default(&r);
        zt_stream_reset(&st, &r);
        (void)zt_stream_next(&st); /* start mid-buffer */
        zt_pcg32_next(&r);
        zt_stream_skip(&st, skips[s]);
        if (skips[s] <= 100000) {
            for (k = 0; k < skips[s]; ++k)
                zt_pcg32_next(&r);
        } else {
            /* a far skip equals many short ones (each checked above
             * against serial draws) */
            zt_stream near;
            uint64_t left = skips[s];
            zt_stream_reset(&near, &r);
            while (left > 0) {
                uint64_t step = left < 99991u ? left : 99991u;
                zt_stream_skip(&near, step);
                left -= step;
            }
            r = zt_stream_position(&near);
        }
        pos = zt_stream_position(&st);
        CHECK(pos.state == r.state, "position after skip %llu", (unsigned long long)skips[s]);
        got = zt_stream_next(&st);
        want = zt_pcg32_next(&r);
        CHECK(got == want, "draw after skip %llu: %08x vs %08x", (unsigned long long)skips[s], got, want);
    }
}

static void test_fastmod(void)
{
    uint32_t bounds[] = {1u, 2u, 3u, 7u, 16u, 1000u, 65535u, 65536u, 65537u,
                         0x7fffffffu, 0x80000000u, 0x80000001u, 0xfffffffeu, 0xffffffffu};
    uint32_t as[] = {0u, 1u, 2u, 0x7fffffffu, 0x80000000u, 0xfffffffeu, 0xffffffffu};
    size_t b, a;
    plain_rng p;
    int bad = 0, i;
    plain_rng_init(&p);
    for (b = 0; b < sizeof bounds / sizeof bounds[0]; ++b) {
        uint64_t m = zt_fastmod_magic(bounds[b]);
        for (a = 0; a < sizeof as / sizeof as[0]; ++a)
            bad |= zt_fastmod(as[a], m, bounds[b]) != as[a] % bounds[b];
        for (i = 0; i < 20000; ++i) {
            uint32_t v = plain_next(&p);
            bad |= zt_fastmod(v, m, bounds[b]) != v % bounds[b];
        }
    }
    for (i = 0; i < 200000; ++i) {
        uint32_t v = plain_next(&p), d = plain_next(&p) | 1u;
        d >>= plain_next(&p) & 31u;
        if (!d)
            d = 1;
        bad |= zt_fastmod(v, zt_fastmod_magic(d), d) != v % d;
    }
    CHECK(!bad, "fastmod equals %% for every tested pair");
}

/* Bounds near 2^31 reject about half the draws: the slow path must give
 * the same results and consume the same draws as pbrt-v3's loop. */
static void test_bounded_with_rejections(void)
{
    uint32_t bounds[] = {1u, 3u, 0x80000001u, 0xc0000000u, 0xffffffffu, 5u};
    zt_stream st;
    zt_pcg32 r;
    plain_rng p;
    int i, bad = 0;
    zt_pcg32_default(&r);
    zt_stream_reset(&st, &r);
    plain_rng_init(&p);
    for (i = 0; i < 60000; ++i) {
        uint32_t b = bounds[i % 6];
        bad |= zt_stream_bounded(&st, b, zt_fastmod_magic(b)) != plain_bounded(&p, b);
    }
    CHECK(!bad, "bounded draws equal pbrt's");
    CHECK(zt_stream_next(&st) == plain_next(&p), "and consumed the same draws");
}

int main(void)
{
    test_default_stream();
    test_fill_matches_serial();
    test_stream_skip_and_position();
    test_fastmod();
    test_bounded_with_rejections();
    return check_report("test_pcg32");
}
