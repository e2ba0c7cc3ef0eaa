/* test_shuffle.c - the per-dimension sample shuffle behaves like a nested
 * uniform random permutation.
 *
 * The statistic (issue 11): take two coordinate series of one pixel that
 * belong to different 2D dimensions (x or y of dimension a, x or y of
 * dimension b, a != b, dimensions 0..31) as spp points in the unit square
 * and count the cells of a G x G grid they fill (G = sqrt(spp): 16 at spp
 * 256, 32 at spp 1024).  Each series is stratified, so every row and
 * column of the grid holds spp / G points; a shuffle that is "too
 * regular" between two dimensions makes some pairs fill few cells (the
 * extreme is the correlation artifact of ZT_FLAG_NO_SHUFFLE, where every
 * pair fills G cells).  We count the near-degenerate pairs: those below
 * T cells (T = 120 at spp 256, 560 at spp 1024, far in the lower tail of
 * the mean ~165 and ~653).
 *
 * The model is the very same construction (nested permutation of the
 * index, Sobol' point, Owen scramble) in which every flip decision of the
 * permutation is an independent random bit: one bit per node of the
 * binary tree of index digits, drawn from splitmix64 of (pixel, dimension,
 * level, prefix).  (The Owen scramble of the values permutes the grid's
 * rows and columns within themselves and cannot change a count; the model
 * omits it.)  The library's pixels are the same number of pixels at the
 * same seed.
 *
 * Tolerance: the library must have at most 1.5x the model's count (the
 * issue's target) at both spp.  The counts are ~100-130 here, so Poisson
 * noise is about +-10-12%: a shuffle as good as the model passes with a wide
 * margin, and the 1.0 shuffle (Laine-Karras order: 2.6x to 5x the model)
 * fails.  The test also prints the worst pair of each side. */
#include <stdlib.h>

#include "check.h"
#include "zerotwo.h"

enum { DIMS = 32, SERIES = 2 * DIMS };

static uint64_t splitmix(uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static uint32_t reverse32(uint32_t v)
{
    uint32_t r = 0;
    int b;
    for (b = 0; b < 32; ++b)
        r |= ((v >> b) & 1u) << (31 - b);
    return r;
}

/* The second Sobol' coordinate, from its generator matrix (column k has
 * bit (31 - i) set when (i & ~k) == 0), as the XOR of one table entry per
 * byte of the index. */
static uint32_t sobol_table[4][256];

static void sobol_init(void)
{
    int byte, v, k, i;
    for (byte = 0; byte < 4; ++byte)
        for (v = 0; v < 256; ++v) {
            uint32_t y = 0;
            for (k = 0; k < 8; ++k)
                if ((v >> k) & 1)
                    for (i = 0; i < 32; ++i)
                        if ((i & ~(8 * byte + k)) == 0)
                            y ^= 1u << (31 - i);
            sobol_table[byte][v] = y;
        }
}

static uint32_t sobol1(uint32_t j)
{
    return sobol_table[0][j & 255u] ^ sobol_table[1][(j >> 8) & 255u] ^
           sobol_table[2][(j >> 16) & 255u] ^ sobol_table[3][j >> 24];
}

/* The model's permutation tree of 2^k indices for one (pixel, dim): an
 * independent random flip bit for each of its 2^k - 1 nodes; node
 * (level t, prefix) is number 2^t - 1 + prefix, the root level t = 0
 * deciding bit k - 1. */
static void model_tree(unsigned char *flip, unsigned k, uint64_t pd)
{
    uint32_t n;
    for (n = 0; n + 1u < (1u << k); ++n)
        flip[n] = (unsigned char)(splitmix(pd ^ splitmix(n)) >> 63);
}

static uint32_t model_perm(const unsigned char *flip, uint32_t i, unsigned k)
{
    uint32_t out = 0;
    unsigned t;
    for (t = 0; t < k; ++t) {
        unsigned b = k - 1u - t;
        out |= (((i >> b) & 1u) ^ flip[(1u << t) - 1u + (i >> (b + 1u))]) << b;
    }
    return out;
}

/* Pairs of series (different dimensions) of one pixel filling fewer than
 * thr cells of the g-bit grid; cell[s][i] is series s's cell coordinate
 * of sample i. */
static long count_pixel(const unsigned char *cell, uint32_t spp, unsigned g, int thr,
                        int *worst)
{
    uint64_t occ[16]; /* up to 32 x 32 cells */
    uint32_t G = 1u << g, i, w;
    long below = 0;
    int a, b;
    for (a = 0; a < SERIES; ++a)
        for (b = a + 1; b < SERIES; ++b) {
            const unsigned char *A = cell + (size_t)a * spp, *B = cell + (size_t)b * spp;
            int n = 0;
            if (a / 2 == b / 2)
                continue; /* x and y of one dimension: the (0,2) pair itself */
            memset(occ, 0, sizeof occ);
            for (i = 0; i < spp; ++i) {
                uint32_t c = A[i] * G + B[i];
                occ[c >> 6] |= (uint64_t)1 << (c & 63u);
            }
            for (w = 0; w < (G * G + 63u) / 64u; ++w)
                n += __builtin_popcountll(occ[w]);
            below += n < thr;
            if (n < *worst)
                *worst = n;
        }
    return below;
}

static void run(unsigned k, int pixels, int thr, uint32_t flags, double limit)
{
    uint32_t spp = 1u << k, i;
    unsigned g = (k + 1) / 2;
    unsigned char *cell = (unsigned char *)malloc((size_t)SERIES * spp);
    unsigned char *flip = (unsigned char *)malloc(spp);
    zt_float2 *pts = (zt_float2 *)malloc(spp * sizeof *pts);
    zt_options o;
    zt_sampler *s = NULL;
    long lib = 0, model = 0;
    int worst_lib = 1 << 30, worst_model = 1 << 30, p, d;
    zt_options_init(&o);
    o.samples_per_pixel = spp;
    o.seed = 20261216;
    o.flags = flags;
    CHECK(cell && pts && flip && zt_sampler_create(&o, &s) == ZT_OK, "setup");
    if (!cell || !pts || !flip || !s)
        goto out;
    for (p = 0; p < pixels; ++p) {
        zt_start_pixel(s, p % 64, p / 64);
        for (d = 0; d < DIMS; ++d) {
            zt_pixel_2d(s, d, pts);
            for (i = 0; i < spp; ++i) { /* exact: the floats are truncated */
                cell[(size_t)(2 * d) * spp + i] = (unsigned char)(pts[i].x * (float)(1u << g));
                cell[(size_t)(2 * d + 1) * spp + i] = (unsigned char)(pts[i].y * (float)(1u << g));
            }
        }
        lib += count_pixel(cell, spp, g, thr, &worst_lib);
        for (d = 0; d < DIMS; ++d) {
            uint64_t pd = splitmix(((uint64_t)p << 32) ^ (uint64_t)d ^ ((uint64_t)k << 56));
            uint32_t high = (uint32_t)splitmix(pd) << k; /* the constant bits above */
            model_tree(flip, k, pd);
            for (i = 0; i < spp; ++i) {
                uint32_t j = high | model_perm(flip, i, k);
                cell[(size_t)(2 * d) * spp + i] = (unsigned char)(reverse32(j) >> (32 - g));
                cell[(size_t)(2 * d + 1) * spp + i] = (unsigned char)(sobol1(j) >> (32 - g));
            }
        }
        model += count_pixel(cell, spp, g, thr, &worst_model);
    }
    fprintf(stderr, "test_shuffle: spp %u, %dx%d grid, %d pixels, flags %u: pairs below %d "
                    "cells: zerotwo %ld, model %ld (ratio %.2f); worst pair %d vs %d cells\n",
            spp, 1 << g, 1 << g, pixels, flags, thr, lib, model,
            model ? (double)lib / (double)model : 0.0, worst_lib, worst_model);
    if (limit > 0) {
        CHECK(model > 30, "the model has enough near-degenerate pairs to compare (%ld)", model);
        CHECK((double)lib <= limit * (double)model,
              "spp %u: %ld near-degenerate pairs, at most %.1f x the model's %ld", spp, lib,
              limit, model);
    } else { /* the negative control: the artifact fills G cells per pair */
        CHECK(lib > 100 * model, "NO_SHUFFLE: %ld near-degenerate pairs (model %ld)", lib, model);
        CHECK(worst_lib == 1 << g, "NO_SHUFFLE's worst pair fills %d cells", worst_lib);
    }
out:
    zt_sampler_destroy(s);
    free(cell);
    free(flip);
    free(pts);
}

int main(void)
{
    sobol_init();
    run(8, 512, 120, 0, 1.5);
    run(10, 512, 560, 0, 1.5);
    run(8, 32, 120, ZT_FLAG_NO_SHUFFLE, 0.0);
    return check_report("test_shuffle");
}
