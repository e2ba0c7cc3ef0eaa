/* speed.c - the speed section: every zerotwo call against its baseline,
 * interleaved in the same run, repeated; medians with min, max and the
 * quartiles of the per-repetition ratios.
 *
 *   sobol02_fill      zt_sobol02 of 2^20 points  vs a PCG32 fill of 2*2^20 floats
 *   start_pixel_*     PBRT3 zt_start_pixel  vs pbrt-v3's StartPixel at
 *                     pbrt-v3's own speed (pbrt3_peer.h), four shapes:
 *                     spp 16 x 5 dimensions; spp 64 x 4; spp 16 x 4 with a
 *                     1D and a 2D array of 2; spp 1024 x 4 with two 2D
 *                     arrays of 64
 *   get_2d_pixel_loop PIXEL/Owen, spp 64: start_pixel, then per sample
 *                     4 zt_get_2d and zt_start_next_sample  vs 2 PCG32 floats per point
 *   pixel_2d          PIXEL/Owen, spp 64: start_pixel, zt_pixel_2d of 4 dimensions
 *                     vs a PCG32 fill of the same points
 *   get_2d_vs_pbrt3_plain  the get_2d loop against what pbrt-v3 spends per
 *                     consumed point (StartPixel spp 64, 4 dims, + Get2D;
 *                     the plain rendition, pbrt3_plain.h: information only)
 *
 * The baselines are compiled into this program (at the benchmark's -O3).
 * The rows live beside what they time: speed_pbrt3.c (PBRT3 mode and the
 * stateless Gray-code fill), speed_pixel.c (PIXEL mode); this file holds
 * what they share (speed.h).
 */
#include <stdlib.h>
#include <string.h>

#include "speed.h"

/* The quantile f of n sorted values, interpolated between neighbours. */
static double quantile(const double *v, int n, double f)
{
    double x = f * (n - 1);
    int i = (int)x;
    return i + 1 < n ? v[i] + (x - i) * (v[i + 1] - v[i]) : v[i];
}

void write_row(FILE *csv, measure *m, int reps)
{
    bench_stats z, b, q;
    double *ratio = (double *)malloc((size_t)reps * sizeof *ratio);
    int i;
    if (!ratio)
        return;
    /* Repetitions interleave the two sides: the spread of the ratio is
     * that of the per-repetition ratios. */
    for (i = 0; i < reps; ++i)
        ratio[i] = m->zt[i] / m->base[i];
    q = bench_stats_of(ratio, reps); /* sorts ratio */
    z = bench_stats_of(m->zt, reps);
    b = bench_stats_of(m->base, reps);
    fprintf(csv, "%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.4f,%.4f,%.4f,%s,%.6g,%.6g,",
            m->name, z.median, z.min, z.max, b.median, b.min, b.max,
            z.median / b.median, q.min, q.max, m->unit,
            1e9 * z.median / m->units, 1e9 * b.median / m->units);
    if (m->target > 0.0)
        fprintf(csv, "%.2f", m->target);
    fprintf(csv, ",%.4f,%.4f,%.4f\n", quantile(ratio, reps, 0.25), q.median,
            quantile(ratio, reps, 0.75));
    fflush(csv);
    free(ratio);
}

/* --------------------------------------------------------- the baselines */

void pcg32_fill_floats(plain_rng *r, float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        out[i] = plain_uniform_float(r);
}

int plain_make(plain_owned *o, uint32_t spp, uint32_t dims, uint32_t n2,
                      uint32_t size2)
{
    uint32_t i;
    memset(o, 0, sizeof *o);
    plain_rng_init(&o->p.rng);
    o->p.spp = spp;
    o->p.dims = dims;
    o->p.n2 = n2;
    o->size2[0] = o->size2[1] = size2;
    o->p.size2 = o->size2;
    o->p.s1d = (float *)malloc((size_t)dims * spp * sizeof(float));
    o->p.s2d = (float *)malloc((size_t)2 * dims * spp * sizeof(float));
    o->p.a2d = (float **)calloc(2, sizeof(float *));
    if (!o->p.s1d || !o->p.s2d || !o->p.a2d)
        return 1;
    for (i = 0; i < n2; ++i) {
        o->p.a2d[i] = (float *)malloc((size_t)2 * size2 * spp * sizeof(float));
        if (!o->p.a2d[i])
            return 1;
    }
    return 0;
}

int peer_make(peer_owned *o, int spp, int dims, int n1, int size1, int n2, int size2)
{
    int i;
    memset(o, 0, sizeof *o);
    peer_rng_init(&o->p.rng);
    o->p.spp = spp;
    o->p.dims = dims;
    o->p.n1 = n1;
    o->p.n2 = n2;
    o->size1[0] = o->size1[1] = size1;
    o->size2[0] = o->size2[1] = size2;
    o->p.size1 = o->size1;
    o->p.size2 = o->size2;
    o->p.s1d = (float **)calloc((size_t)dims + 1, sizeof(float *));
    o->p.s2d = (peer_point2f **)calloc((size_t)dims + 1, sizeof(peer_point2f *));
    o->p.a1d = (float **)calloc(2, sizeof(float *));
    o->p.a2d = (peer_point2f **)calloc(2, sizeof(peer_point2f *));
    if (!o->p.s1d || !o->p.s2d || !o->p.a1d || !o->p.a2d)
        return 1;
    for (i = 0; i < dims; ++i) {
        o->p.s1d[i] = (float *)malloc((size_t)spp * sizeof(float));
        o->p.s2d[i] = (peer_point2f *)malloc((size_t)spp * sizeof(peer_point2f));
        if (!o->p.s1d[i] || !o->p.s2d[i])
            return 1;
    }
    for (i = 0; i < n1; ++i)
        if (!(o->p.a1d[i] = (float *)malloc((size_t)size1 * spp * sizeof(float))))
            return 1;
    for (i = 0; i < n2; ++i)
        if (!(o->p.a2d[i] = (peer_point2f *)malloc((size_t)size2 * spp * sizeof(peer_point2f))))
            return 1;
    return 0;
}

void peer_free(peer_owned *o)
{
    int i;
    for (i = 0; o->p.s1d && i < o->p.dims; ++i)
        free(o->p.s1d[i]);
    for (i = 0; o->p.s2d && i < o->p.dims; ++i)
        free(o->p.s2d[i]);
    for (i = 0; o->p.a1d && i < o->p.n1; ++i)
        free(o->p.a1d[i]);
    for (i = 0; o->p.a2d && i < o->p.n2; ++i)
        free(o->p.a2d[i]);
    free(o->p.s1d);
    free(o->p.s2d);
    free(o->p.a1d);
    free(o->p.a2d);
}

void plain_free(plain_owned *o)
{
    uint32_t i;
    for (i = 0; i < o->p.n2; ++i)
        free(o->p.a2d[i]);
    free(o->p.a2d);
    free(o->p.s1d);
    free(o->p.s2d);
}

zt_sampler *make_sampler(int mode, int64_t spp, int dims, int n2,
                                int32_t size2)
{
    zt_options o;
    zt_sampler *s = NULL;
    int i;
    zt_options_init(&o);
    o.mode = mode;
    o.samples_per_pixel = spp;
    if (mode == ZT_MODE_PBRT3)
        o.sampled_dimensions = dims;
    if (zt_sampler_create(&o, &s) != ZT_OK)
        return NULL;
    for (i = 0; i < n2; ++i)
        if (zt_request_2d_array(s, size2) != ZT_OK) {
            zt_sampler_destroy(s);
            return NULL;
        }
    return s;
}

int bench_speed(const bench_config *cfg, FILE *csv)
{
    int fail = 0;
    fprintf(csv, "benchmark,zerotwo_median_s,zerotwo_min_s,zerotwo_max_s,"
                 "baseline_median_s,baseline_min_s,baseline_max_s,ratio,"
                 "ratio_min,ratio_max,unit,zerotwo_ns_per_unit,baseline_ns_per_unit,target,"
                 "ratio_q1,ratio_q2,ratio_q3\n");
    fail |= speed_pbrt3(cfg, csv);
    fail |= speed_pixel(cfg, csv);
    return fail;
}
