/* test_kernel.c - the AVX2 fills give exactly the scalar definition's bits,
 * for every scramble, shuffle, range width and alignment; and the bulk
 * sampler calls equal the per-call ones. */
#include <stdlib.h>

#include "check.h"
#include "kernel.h"
#include "owen.h"
#include "low3.h"

static uint64_t rng_state = 0x243f6a8885a308d3ULL;
static uint32_t next32(void)
{
    rng_state += 0x9e3779b97f4a7c15ULL;
    return (uint32_t)zt_mix64(rng_state);
}

static void test_simd_equals_scalar(void)
{
    enum { N = 300 };
    static zt_float2 a[N], b[N];
    static float c[N], d[N];
    int trial, have = 0, bad2 = 0, bad1 = 0;
    for (trial = 0; trial < 3000; ++trial) {
        zt_pattern p;
        uint32_t n = 8 + next32() % (N - 8), base, range_bits;
        p.k.perm = next32();
        p.k.x = trial % 7 == 0 ? 0xffffffffu : next32();
        p.k.y = trial % 11 == 0 ? 0u : next32();
        p.shuffle = (int)(next32() & 1u);
        p.scramble = (int)(next32() % 3u);
        /* widths from 9 bits (n <= 300 fits) to 32; bases anywhere the
         * range allows, aligned or not */
        range_bits = 9 + next32() % 24;
        p.bits = range_bits;
        base = range_bits == 32 ? next32() % (0xffffffffu - n) : next32() % ((1u << range_bits) - n);
        if (trial % 3 == 0)
            base &= ~7u;
        if (trial % 5 == 0)
            base = range_bits == 32 ? 0xffffffffu - n + 1u : (1u << range_bits) - n; /* the last points */
        zt_fill_2d_scalar(&p, base, n, a);
        if (zt_fill_2d_simd(&p, base, n, b)) {
            have = 1;
            bad2 |= memcmp(a, b, n * sizeof a[0]) != 0;
        }
        zt_fill_1d_scalar(&p, base, n, c);
        if (zt_fill_1d_simd(&p, base, n, d))
            bad1 |= memcmp(c, d, n * sizeof c[0]) != 0;
        /* the dispatching fill agrees too */
        zt_fill_2d(&p, base, n, b);
        bad2 |= memcmp(a, b, n * sizeof a[0]) != 0;
    }
    CHECK(!bad2, "2D SIMD fill equals the scalar definition");
    CHECK(!bad1, "1D SIMD fill equals the scalar definition");
    if (!have)
        fprintf(stderr, "note: no AVX2 here; only the scalar path was run\n");
}

static void test_index_perm_is_blockwise(void)
{
    /* every aligned block of 2^m indices maps onto an aligned block */
    unsigned bits[] = {4, 10, 16};
    size_t t;
    for (t = 0; t < 3; ++t) {
        uint32_t size = 1u << bits[t], m, q;
        uint32_t key = next32();
        unsigned char *seen = (unsigned char *)calloc(size, 1);
        int perm = 1, blocks = 1;
        for (q = 0; q < size; ++q) {
            uint32_t j = zt_index_perm(q, key, bits[t]);
            perm &= j < size && !seen[j];
            if (j < size)
                seen[j] = 1;
        }
        for (m = 0; m <= bits[t]; ++m)
            for (q = 0; q < size; ++q)
                blocks &= (zt_index_perm(q, key, bits[t]) >> m) ==
                          (zt_index_perm(q & ~((1u << m) - 1u), key, bits[t]) >> m);
        CHECK(perm, "index permutation of 2^%u is a bijection", bits[t]);
        CHECK(blocks, "2^%u: aligned blocks map to aligned blocks", bits[t]);
        free(seen);
    }
}

/* The AVX2 batches read the 3-bit permutations from tables: every entry
 * must be the definition's. */
static void test_low3_tables(void)
{
    uint32_t f, l;
    int bad = 0, perm = 1;
    for (f = 0; f < 128; ++f) {
        unsigned seen = 0;
        for (l = 0; l < 8; ++l) {
            uint32_t v = zt_low3_perm(l, f, 3);
            bad |= zt_low3_table[f][l] != v;
            bad |= zt_low3_sobol1[f][l] != zt_sobol1_rev(v);
            seen |= 1u << v;
        }
        perm &= seen == 0xffu;
    }
    CHECK(!bad, "the 3-bit tables equal zt_low3_perm and zt_sobol1_rev");
    CHECK(perm, "each row is a permutation of 0..7");
    /* flips decided only by the bits above: bit 2 flipped by f & 1 alone */
    CHECK(zt_low3_perm(0, 1, 3) == 4 && zt_low3_perm(3, 1, 3) == 7, "root flip");
    CHECK(zt_low3_perm(1, 0, 1) == 1 && zt_low3_perm(1, 1, 1) == 0, "one level");
}

int main(void)
{
    test_low3_tables();
    test_simd_equals_scalar();
    test_index_perm_is_blockwise();
    return check_report("test_kernel");
}
