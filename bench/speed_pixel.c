/* speed_pixel.c - the speed rows of PIXEL mode, against PCG32 storing the
 * same number of floats (and pbrt-v3's StartPixel + Get2D for
 * information). */
#include <stdlib.h>
#include <string.h>

#include "speed.h"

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

int speed_pixel(const bench_config *cfg, FILE *csv)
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

