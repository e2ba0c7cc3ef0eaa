/* test_owen.c - the hash-based Owen scramble: nested (prefix-preserving),
 * a bijection, uniform per bit and per low-8-bit bucket across keys, and
 * free of the bias of the original Laine-Karras hash: there, flipping one
 * digit flips some finer digit far from half the time (0.25 off), so some
 * flip decisions of the nested scramble are not independent coins; that
 * is the negative control of the avalanche test. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "owen.h"

enum { KEYS = 1 << 16 };

/* Keys as PIXEL mode makes them: the 32-bit halves of splitmix64 outputs. */
static uint32_t key_of(uint32_t k)
{
    return (uint32_t)zt_mix64(0x1234567ULL + k);
}

/* Burley 2020's Laine-Karras constants, in the same reversed domain. */
static uint32_t lk_rev(uint32_t x, uint32_t seed)
{
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

static void test_nested_and_bijective(void)
{
    uint32_t key, v, w;
    int nested = 1, bij = 1, t;
    for (t = 0; t < 2000; ++t) {
        key = key_of((uint32_t)t);
        v = (uint32_t)zt_mix64((uint64_t)t * 77u);
        for (w = 1; w < 32; ++w) {
            /* two values that share their top w bits are mapped to two
             * values that share their top w bits: the nested property */
            uint32_t u = v ^ (1u << (31 - w)) ^ ((uint32_t)zt_mix64((uint64_t)t + w) & ((1u << (31 - w)) - 1u));
            nested &= (zt_owen32(v, key) >> (32 - w)) == (zt_owen32(u, key) >> (32 - w));
        }
    }
    /* a bijection on 16-bit prefixes: all 2^16 top halves are reached */
    {
        unsigned char *seen = (unsigned char *)calloc(1u << 16, 1);
        key = key_of(99);
        for (v = 0; v < (1u << 16); ++v) {
            uint32_t o = zt_owen32(v << 16, key) >> 16;
            bij &= !seen[o];
            seen[o] = 1;
        }
        free(seen);
    }
    CHECK(nested, "values sharing a prefix keep a shared prefix");
    CHECK(bij, "the scramble is a bijection on 16-bit prefixes");
}

/* Over 2^16 keys, every output bit is 1 half the time: |freq - 1/2| below
 * 6 standard deviations of a fair coin, 6 * 0.5 / sqrt(2^16) = 0.0117. */
static void test_per_bit_uniform(void)
{
    uint32_t inputs[] = {0u, 0xffffffffu, 0x80000000u, 0x7fffffffu, 0x12345678u};
    size_t t;
    for (t = 0; t < 5; ++t) {
        unsigned count[32] = {0};
        uint32_t k;
        int b, ok = 1;
        double worst = 0;
        for (k = 0; k < KEYS; ++k) {
            uint32_t o = zt_owen32(inputs[t], key_of(k));
            for (b = 0; b < 32; ++b)
                count[b] += (o >> b) & 1u;
        }
        for (b = 0; b < 32; ++b) {
            double dev = fabs((double)count[b] / KEYS - 0.5);
            if (dev > worst)
                worst = dev;
            ok &= dev < 6 * 0.5 / sqrt((double)KEYS);
        }
        CHECK(ok, "input %08x: every bit fair across keys (worst deviation %.4f)", inputs[t], worst);
    }
}

/* Over 2^16 keys, the top 8 output digits of a fixed point (the hash's
 * low 8 bits) fall in all 256 buckets with a chi-square (255 degrees of
 * freedom: mean 255, sd 22.6) below 255 + 6 * 22.6 = 391. */
static double chi2_low8(uint32_t (*h)(uint32_t, uint32_t), uint32_t x, int *empty)
{
    unsigned count[256] = {0};
    uint32_t k;
    double chi2 = 0, expect = KEYS / 256.0;
    int i;
    for (k = 0; k < KEYS; ++k)
        ++count[h(x, key_of(k)) & 0xffu];
    *empty = 0;
    for (i = 0; i < 256; ++i) {
        chi2 += (count[i] - expect) * (count[i] - expect) / expect;
        *empty += count[i] == 0;
    }
    return chi2;
}

static void test_low8_buckets(void)
{
    uint32_t xs[] = {0u, 1u, 0x55555555u, 0xffffffffu};
    size_t t;
    for (t = 0; t < 4; ++t) {
        int empty;
        double c = chi2_low8(zt_owen_rev, xs[t], &empty);
        CHECK(empty == 0 && c < 391.0, "input %08x: all 256 buckets, chi2 %.1f < 391", xs[t], c);
    }
}

/* Avalanche: over 2^16 (value, key) pairs, flipping hash-input bit i must
 * flip each output bit j > i half of the time.  One estimate's sd is
 * 0.5 / 256 = 0.002; the largest of 496 is about 3.5 sd = 0.007, so a
 * bound of 0.02 fails only on real bias.  Bits j < i never flip (nested). */
static double worst_avalanche(uint32_t (*h)(uint32_t, uint32_t), int *lower_flips)
{
    static unsigned cnt[32][32];
    double worst = 0;
    int i, j, t;
    memset(cnt, 0, sizeof cnt);
    *lower_flips = 0;
    for (t = 0; t < KEYS; ++t) {
        uint32_t x = (uint32_t)zt_mix64((uint64_t)t * 3u + 1u);
        uint32_t k = (uint32_t)zt_mix64((uint64_t)t * 3u + 2u);
        uint32_t a = h(x, k);
        for (i = 0; i < 32; ++i) {
            uint32_t d = a ^ h(x ^ (1u << i), k);
            *lower_flips |= (d & ((1u << i) - 1u)) != 0;
            for (j = i + 1; j < 32; ++j)
                cnt[i][j] += (d >> j) & 1u;
        }
    }
    for (i = 0; i < 32; ++i)
        for (j = i + 1; j < 32; ++j) {
            double b = fabs(cnt[i][j] / (double)KEYS - 0.5);
            if (b > worst)
                worst = b;
        }
    return worst;
}

static void test_avalanche(void)
{
    int lower, lk_lower;
    double ours = worst_avalanche(zt_owen_rev, &lower);
    double lk = worst_avalanche(lk_rev, &lk_lower);
    CHECK(ours < 0.02, "every flip decision is a fair coin: worst bias %.4f < 0.02", ours);
    CHECK(!lower && !lk_lower, "no coarser digit ever depends on a finer one");
    CHECK(lk > 0.2, "control: Laine-Karras is biased (%.3f)", lk);
}

int main(void)
{
    test_nested_and_bijective();
    test_per_bit_uniform();
    test_low8_buckets();
    test_avalanche();
    return check_report("test_owen");
}
