/* speed.c - the speed section: every zerotwo call against its baseline,
 * interleaved in the same run, repeated; medians with min and max.
 *
 *   sobol02_fill      zt_sobol02 of 2^20 points  vs a PCG32 fill of 2*2^20 floats
 *   start_pixel_16x5  PBRT3 zt_start_pixel, spp 16, 5 dimensions, no arrays
 *                     vs pbrt-v3's StartPixel written plainly (pbrt3_plain.h)
 *   start_pixel_1024_2x64  the same, spp 1024, 4 dimensions, two 2D arrays of 64
 *   get_2d_pixel_loop PIXEL/Owen, spp 64: start_pixel, then per sample
 *                     4 zt_get_2d and zt_start_next_sample  vs 2 PCG32 floats per point
 *   pixel_2d          PIXEL/Owen, spp 64: start_pixel, zt_pixel_2d of 4 dimensions
 *                     vs a PCG32 fill of the same points
 *   get_2d_vs_pbrt3_plain  the get_2d loop against what pbrt-v3 spends per
 *                     consumed point (StartPixel spp 64, 4 dims, + Get2D)
 *
 * The baselines are compiled into this program (at the benchmark's -O3).
 */
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "pbrt3_plain.h"
#include "zerotwo.h"

typedef struct measure {
    const char *name;
    const char *unit;   /* what one unit of work is */
    double units;       /* units per timed repetition */
    double target;      /* ratio target, 0: none */
    double *zt, *base;  /* per repetition, seconds */
} measure;

static void write_row(FILE *csv, measure *m, int reps)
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
    q = bench_stats_of(ratio, reps);
    z = bench_stats_of(m->zt, reps);
    b = bench_stats_of(m->base, reps);
    fprintf(csv, "%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.4f,%.4f,%.4f,%s,%.6g,%.6g,",
            m->name, z.median, z.min, z.max, b.median, b.min, b.max,
            z.median / b.median, q.min, q.max, m->unit,
            1e9 * z.median / m->units, 1e9 * b.median / m->units);
    if (m->target > 0.0)
        fprintf(csv, "%.2f\n", m->target);
    else
        fprintf(csv, "\n");
    fflush(csv);
    free(ratio);
}

/* --------------------------------------------------------- the baselines */

static void pcg32_fill_floats(plain_rng *r, float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        out[i] = plain_uniform_float(r);
}

typedef struct plain_owned {
    plain_sampler p;
    uint32_t size2[2];
} plain_owned;

static int plain_make(plain_owned *o, uint32_t spp, uint32_t dims, uint32_t n2,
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

static void plain_free(plain_owned *o)
{
    uint32_t i;
    for (i = 0; i < o->p.n2; ++i)
        free(o->p.a2d[i]);
    free(o->p.a2d);
    free(o->p.s1d);
    free(o->p.s2d);
}

static zt_sampler *make_sampler(int mode, int64_t spp, int dims, int n2,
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

/* The first pixel of a fresh PBRT3 sampler must equal the plain one's:
 * the two sides do the same work.  Returns 0 when they agree. */
static int same_first_pixel(zt_sampler *s, plain_owned *o)
{
    zt_float2 *v = (zt_float2 *)malloc((size_t)o->p.spp * sizeof *v);
    uint32_t i;
    int bad = 0;
    if (!v)
        return 1;
    if (zt_start_pixel(s, 0, 0) != ZT_OK || zt_pixel_2d(s, 0, v) != ZT_OK)
        bad = 1;
    plain_start_pixel(&o->p);
    for (i = 0; !bad && i < o->p.spp; ++i)
        if (memcmp(&v[i].x, &o->p.s2d[2 * i], sizeof(float)) ||
            memcmp(&v[i].y, &o->p.s2d[2 * i + 1], sizeof(float)))
            bad = 1;
    free(v);
    return bad;
}

/* ------------------------------------------------------------- sections */

static int start_pixel_case(const bench_config *cfg, FILE *csv, const char *name,
                            uint32_t spp, uint32_t dims, uint32_t n2,
                            uint32_t size2, int pixels)
{
    plain_owned o;
    zt_sampler *s = make_sampler(ZT_MODE_PBRT3, spp, (int)dims, (int)n2, (int32_t)size2);
    measure m;
    int r, i, fail = 0;
    m.zt = (double *)malloc((size_t)cfg->speed_reps * sizeof(double));
    m.base = (double *)malloc((size_t)cfg->speed_reps * sizeof(double));
    if (!s || plain_make(&o, spp, dims, n2, size2) || !m.zt || !m.base) {
        fprintf(stderr, "bench: %s: setup failed\n", name);
        return 1;
    }
    if (same_first_pixel(s, &o)) {
        fprintf(stderr, "bench: %s: zt_start_pixel and the plain StartPixel differ\n", name);
        fail = 1;
    }
    m.name = name;
    m.unit = "pixel";
    m.units = pixels;
    m.target = 0.8;
    for (r = 0; r < cfg->speed_reps; ++r) {
        int side;
        /* Odd repetitions time the baseline first. */
        for (side = 0; side < 2; ++side) {
            double t0 = bench_now();
            if ((side ^ (r & 1)) == 0) {
                for (i = 0; i < pixels; ++i)
                    zt_start_pixel(s, i, 0);
                m.zt[r] = bench_now() - t0;
            } else {
                for (i = 0; i < pixels; ++i)
                    plain_start_pixel(&o.p);
                m.base[r] = bench_now() - t0;
            }
        }
        bench_sink += o.p.s2d[r % (2 * spp)] + o.p.s1d[r % spp];
        if (n2)
            bench_sink += o.p.a2d[n2 - 1][r % (2 * spp * size2)];
    }
    write_row(csv, &m, cfg->speed_reps);
    free(m.zt);
    free(m.base);
    plain_free(&o);
    zt_sampler_destroy(s);
    return fail;
}

static int fill_case(const bench_config *cfg, FILE *csv)
{
    uint32_t n = cfg->quick ? 1u << 16 : 1u << 20;
    zt_float2 *pts = (zt_float2 *)calloc(n, sizeof *pts);
    float *f = (float *)calloc((size_t)2 * n, sizeof *f);
    measure m;
    plain_rng rng;
    int r;
    m.zt = (double *)malloc((size_t)cfg->speed_reps * sizeof(double));
    m.base = (double *)malloc((size_t)cfg->speed_reps * sizeof(double));
    if (!pts || !f || !m.zt || !m.base)
        return 1;
    plain_rng_init(&rng);
    m.name = cfg->quick ? "sobol02_fill_2^16" : "sobol02_fill_2^20";
    m.unit = "point";
    m.units = n;
    m.target = 0.6;
    for (r = 0; r < cfg->speed_reps; ++r) {
        int side;
        for (side = 0; side < 2; ++side) {
            double t0 = bench_now();
            if ((side ^ (r & 1)) == 0) {
                zt_sobol02(n, (uint32_t)r * 0x9e3779b9u, (uint32_t)r * 0x85ebca6bu, pts);
                m.zt[r] = bench_now() - t0;
            } else {
                pcg32_fill_floats(&rng, f, (size_t)2 * n);
                m.base[r] = bench_now() - t0;
            }
        }
        bench_sink += pts[(uint32_t)r * 7919u % n].x + f[(uint32_t)r * 7919u % n];
    }
    write_row(csv, &m, cfg->speed_reps);
    free(m.zt);
    free(m.base);
    free(pts);
    free(f);
    return 0;
}

#define LOOP_SPP 64
#define LOOP_DIMS 4

/* The loops store each pixel's points into a sample buffer, as a renderer
 * does before it traces them, and keep one value per pixel.  (Summing
 * every point into one accumulator would, in the zerotwo loop only, put
 * a store-forwarding chain through memory into every call: the calling
 * convention clobbers the register an inlined PCG32 loop keeps it in.) */
static zt_float2 loop_buf[LOOP_SPP * LOOP_DIMS];

static double get_2d_loop(zt_sampler *s, int pixels)
{
    double acc = 0.0;
    int i, d, k;
    for (i = 0; i < pixels; ++i) {
        zt_start_pixel(s, i & 255, i >> 8);
        k = 0;
        do {
            for (d = 0; d < LOOP_DIMS; ++d)
                loop_buf[k++] = zt_get_2d(s);
        } while (zt_start_next_sample(s));
        acc += loop_buf[(i * 37) & (LOOP_SPP * LOOP_DIMS - 1)].x;
    }
    return acc;
}

static double pcg32_loop(plain_rng *rng, int pixels)
{
    double acc = 0.0;
    int i, k;
    for (i = 0; i < pixels; ++i) {
        for (k = 0; k < LOOP_SPP * LOOP_DIMS; ++k) {
            zt_float2 p;
            p.x = plain_uniform_float(rng);
            p.y = plain_uniform_float(rng);
            loop_buf[k] = p;
        }
        acc += loop_buf[(i * 37) & (LOOP_SPP * LOOP_DIMS - 1)].x;
    }
    return acc;
}

/* pbrt-v3 in a renderer's pixel loop: StartPixel, then Get2D reads its
 * tables (the per-sample counter bookkeeping is a few adds). */
static double plain_pixel_loop(plain_owned *o, int pixels)
{
    double acc = 0.0;
    int i, k, d, j;
    for (i = 0; i < pixels; ++i) {
        plain_start_pixel(&o->p);
        j = 0;
        for (k = 0; k < LOOP_SPP; ++k)
            for (d = 0; d < LOOP_DIMS; ++d) {
                const float *v = o->p.s2d + (size_t)2 * ((size_t)d * LOOP_SPP + k);
                loop_buf[j].x = v[0];
                loop_buf[j++].y = v[1];
            }
        acc += loop_buf[(i * 37) & (LOOP_SPP * LOOP_DIMS - 1)].x;
    }
    return acc;
}

static int pixel_loop_cases(const bench_config *cfg, FILE *csv)
{
    int pixels = cfg->quick ? 64 : 256, r, i, d;
    zt_sampler *s = make_sampler(ZT_MODE_PIXEL, LOOP_SPP, 0, 0, 0);
    zt_float2 *buf = (zt_float2 *)malloc((size_t)LOOP_SPP * LOOP_DIMS * sizeof *buf);
    float *fb = (float *)malloc((size_t)2 * LOOP_SPP * LOOP_DIMS * sizeof *fb);
    measure g, p, v;
    plain_owned o;
    plain_rng rng;
    int n = cfg->speed_reps;
    g.zt = (double *)malloc((size_t)n * sizeof(double));
    g.base = (double *)malloc((size_t)n * sizeof(double));
    p.zt = (double *)malloc((size_t)n * sizeof(double));
    p.base = (double *)malloc((size_t)n * sizeof(double));
    v.zt = (double *)malloc((size_t)n * sizeof(double));
    v.base = (double *)malloc((size_t)n * sizeof(double));
    if (!s || !buf || !fb || !g.zt || !g.base || !p.zt || !p.base || !v.zt ||
        !v.base || plain_make(&o, LOOP_SPP, LOOP_DIMS, 0, 0))
        return 1;
    plain_rng_init(&rng);
    g.name = "get_2d_pixel_loop";
    p.name = "pixel_2d";
    v.name = "get_2d_vs_pbrt3_plain";
    g.unit = p.unit = v.unit = "2d_point";
    g.units = p.units = v.units = (double)pixels * LOOP_SPP * LOOP_DIMS;
    g.target = 3.0;
    p.target = 2.0;
    v.target = 0.0;
    for (r = 0; r < n; ++r) {
        int side;
        /* Each pair back to back, odd repetitions baseline first. */
        for (side = 0; side < 2; ++side) {
            double t0 = bench_now();
            if ((side ^ (r & 1)) == 0) {
                bench_sink += get_2d_loop(s, pixels);
                g.zt[r] = v.zt[r] = bench_now() - t0;
            } else {
                bench_sink += pcg32_loop(&rng, pixels);
                g.base[r] = bench_now() - t0;
            }
        }
        for (side = 0; side < 2; ++side) {
            double t0 = bench_now();
            if ((side ^ (r & 1)) == 0) {
                for (i = 0; i < pixels; ++i) {
                    zt_start_pixel(s, i & 255, i >> 8);
                    for (d = 0; d < LOOP_DIMS; ++d)
                        zt_pixel_2d(s, d, buf + (size_t)d * LOOP_SPP);
                }
                p.zt[r] = bench_now() - t0;
            } else {
                for (i = 0; i < pixels; ++i)
                    pcg32_fill_floats(&rng, fb, (size_t)2 * LOOP_SPP * LOOP_DIMS);
                p.base[r] = bench_now() - t0;
            }
        }
        {
            double t0 = bench_now();
            bench_sink += plain_pixel_loop(&o, pixels);
            v.base[r] = bench_now() - t0;
        }
        bench_sink += buf[r % (LOOP_SPP * LOOP_DIMS)].y + fb[r % LOOP_SPP];
    }
    write_row(csv, &g, n);
    write_row(csv, &p, n);
    write_row(csv, &v, n);
    free(g.zt); free(g.base); free(p.zt); free(p.base); free(v.zt); free(v.base);
    free(buf);
    free(fb);
    plain_free(&o);
    zt_sampler_destroy(s);
    return 0;
}

int bench_speed(const bench_config *cfg, FILE *csv)
{
    int fail = 0;
    fprintf(csv, "benchmark,zerotwo_median_s,zerotwo_min_s,zerotwo_max_s,"
                 "baseline_median_s,baseline_min_s,baseline_max_s,ratio,"
                 "ratio_min,ratio_max,unit,zerotwo_ns_per_unit,baseline_ns_per_unit,target\n");
    fail |= fill_case(cfg, csv);
    fail |= start_pixel_case(cfg, csv, "start_pixel_spp16_5dims", 16, 5, 0, 0,
                             cfg->quick ? 256 : 1024);
    fail |= start_pixel_case(cfg, csv, "start_pixel_spp1024_2x64", 1024, 4, 2, 64,
                             1);
    fail |= pixel_loop_cases(cfg, csv);
    return fail;
}
