/* test_pcg32.c - the draws, jump-ahead, and the division-free bounded draw
 * give exactly pbrt-v3's stream. */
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

/* zt_jump_of(inc, k) is k steps: against serial steps up to 10^5, and a
 * far jump against a chain of shorter ones. */
static void test_jump(void)
{
    uint64_t ks[] = {0, 1, 5, 16, 511, 512, 513, 100000, 1u << 31, 0xfffffffffULL};
    size_t s;
    for (s = 0; s < sizeof ks / sizeof ks[0]; ++s) {
        zt_pcg32 r;
        uint64_t k, want, got;
        zt_pcg32_set_sequence(&r, 977u + s);
        got = zt_jump_apply(zt_jump_of(r.inc, ks[s]), r.state);
        if (ks[s] <= 100000) {
            for (k = 0; k < ks[s]; ++k)
                zt_pcg32_next(&r);
            want = r.state;
        } else {
            uint64_t left = ks[s];
            zt_jump j = zt_jump_of(r.inc, 99991u);
            want = r.state;
            for (; left >= 99991u; left -= 99991u)
                want = zt_jump_apply(j, want);
            want = zt_jump_apply(zt_jump_of(r.inc, left), want);
        }
        CHECK(got == want, "jump of %llu steps", (unsigned long long)ks[s]);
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
 * the same results and consume the same draws as pbrt-v3's loop, with the
 * precomputed magic and with the division. */
static void test_bounded_with_rejections(void)
{
    uint32_t bounds[] = {1u, 3u, 0x80000001u, 0xc0000000u, 0xffffffffu, 5u, 2u, 16u};
    int way;
    for (way = 0; way < 2; ++way) {
        zt_pcg32 r;
        plain_rng p;
        uint64_t s;
        int i, bad = 0;
        zt_pcg32_default(&r);
        s = r.state;
        plain_rng_init(&p);
        for (i = 0; i < 80000; ++i) {
            uint32_t b = bounds[i % 8];
            uint32_t v = way ? zt_draw_bounded_div(&s, r.inc, b)
                             : zt_draw_bounded(&s, r.inc, b, zt_fastmod_magic(b));
            bad |= v != plain_bounded(&p, b);
        }
        CHECK(!bad, "bounded draws (%s) equal pbrt's", way ? "division" : "magic");
        CHECK(zt_draw(&s, r.inc) == plain_next(&p), "and consumed the same draws");
    }
}

int main(void)
{
    test_default_stream();
    test_jump();
    test_fastmod();
    test_bounded_with_rejections();
    return check_report("test_pcg32");
}
