/* error.c - the error study: RMSE over independent randomisations against
 * N for every sampler and integrand, the log-log slope with its spread,
 * and the time per sample, all from the same run.
 *
 * The zerotwo samplers are used as a renderer uses them: one pixel with
 * spp = N, the first 2D dimension of every sample.  Randomisation r is
 * pixel (r, 0) of one PIXEL sampler (every pixel is independently
 * scrambled), or zt_sampler_clone(proto, r) in PBRT3 mode (pbrt-v3's
 * per-tile streams).  The baselines: `random` is 2 PCG32 floats per point
 * (stream r), `stratified` one jittered point per cell of a 2^a x 2^b grid
 * (a = floor(k/2), b = k - a for N = 2^k).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "pbrt3_plain.h"
#include "zerotwo.h"

#include "render.h"
#include "scene.h"

enum { S_PIXEL_OWEN, S_PIXEL_XOR, S_PBRT3, S_RANDOM, S_STRATIFIED, S_COUNT };
static const char *const sampler_name[S_COUNT] = {
    "pixel-owen", "pixel-xor", "pbrt3", "random", "stratified"};
static const char *const integrand_name[3] = {"gauss", "disk", "scene"};

typedef double (*integrand_fn)(double, double);

/* PBRT3 clones are made in chunks outside the timed region (each holds
 * spp * 12 floats): large chunks at small N keep the clock reads few. */
#define CHUNK 256
static int chunk_of(uint32_t n)
{
    return n <= 1024 ? CHUNK : 16;
}

/* Estimates of randomisations r0 .. r0+count-1 into est; returns the time
 * spent generating points and evaluating f (setup excluded). */
static double run_block(int kind, integrand_fn f, uint32_t n, int r0, int count,
                        zt_sampler *proto, double *est)
{
    double t = 0.0;
    int r;
    uint32_t i;
    if (kind == S_PIXEL_OWEN || kind == S_PIXEL_XOR) {
        double t0 = bench_now();
        for (r = 0; r < count; ++r) {
            double sum = 0.0;
            zt_start_pixel(proto, r0 + r, 0);
            for (i = 0; i < n; ++i) {
                zt_float2 p = zt_get_2d(proto);
                sum += f(p.x, p.y);
                zt_start_next_sample(proto);
            }
            est[r] = sum / n;
        }
        t = bench_now() - t0;
    } else if (kind == S_PBRT3) {
        zt_sampler *c[CHUNK];
        int base;
        int chunk = chunk_of(n);
        for (base = 0; base < count; base += chunk) {
            int m = count - base < chunk ? count - base : chunk, j;
            double t0;
            for (j = 0; j < m; ++j)
                if (zt_sampler_clone(proto, (uint64_t)(r0 + base + j), &c[j]) != ZT_OK)
                    c[j] = NULL;
            t0 = bench_now();
            for (j = 0; j < m; ++j) {
                double sum = 0.0;
                zt_start_pixel(c[j], 0, 0);
                for (i = 0; i < n; ++i) {
                    zt_float2 p = zt_get_2d(c[j]);
                    sum += f(p.x, p.y);
                    zt_start_next_sample(c[j]);
                }
                est[base + j] = sum / n;
            }
            t += bench_now() - t0;
            for (j = 0; j < m; ++j)
                zt_sampler_destroy(c[j]);
        }
    } else if (kind == S_RANDOM) {
        double t0 = bench_now();
        for (r = 0; r < count; ++r) {
            plain_rng rng;
            double sum = 0.0;
            plain_set_sequence(&rng, (uint64_t)(r0 + r));
            for (i = 0; i < n; ++i) {
                float x = plain_uniform_float(&rng);
                float y = plain_uniform_float(&rng);
                sum += f(x, y);
            }
            est[r] = sum / n;
        }
        t = bench_now() - t0;
    } else {
        unsigned k = 0, a, b;
        uint32_t nx, ny, ix, iy;
        double t0;
        while ((1u << k) < n)
            ++k;
        a = k / 2;
        b = k - a;
        nx = 1u << a;
        ny = 1u << b;
        t0 = bench_now();
        for (r = 0; r < count; ++r) {
            plain_rng rng;
            double sum = 0.0;
            plain_set_sequence(&rng, (uint64_t)(r0 + r) + 0x100000000ULL);
            for (iy = 0; iy < ny; ++iy)
                for (ix = 0; ix < nx; ++ix) {
                    double x = (ix + plain_uniform_float(&rng)) / nx;
                    double y = (iy + plain_uniform_float(&rng)) / ny;
                    sum += f(x, y);
                }
            est[r] = sum / n;
        }
        t = bench_now() - t0;
    }
    return t;
}

static zt_sampler *make_proto(int kind, uint32_t n)
{
    zt_options o;
    zt_sampler *s = NULL;
    if (kind >= S_RANDOM)
        return NULL;
    zt_options_init(&o);
    o.samples_per_pixel = n;
    o.mode = kind == S_PBRT3 ? ZT_MODE_PBRT3 : ZT_MODE_PIXEL;
    o.scramble = kind == S_PIXEL_OWEN ? ZT_SCRAMBLE_OWEN : ZT_SCRAMBLE_XOR;
    if (zt_sampler_create(&o, &s) != ZT_OK)
        return NULL;
    return s;
}

static void write_slope(FILE *slopes, const char *integrand, const char *sampler,
                        const double *nv, const double *sq, int count, int reps,
                        uint64_t seed)
{
    double boot_sd;
    fit_line fl = fit_rmse_slope(nv, sq, count, reps, 400, seed, &boot_sd);
    fprintf(slopes, "%s,%s,%.4f,%.4f,%.4f,%.0f,%.0f,%d\n", integrand, sampler,
            fl.slope, fl.se, boot_sd, nv[0], nv[count - 1], reps);
    fflush(slopes);
}

/* Minimum time per N to measure ns per sample over (extra passes). */
#define MIN_TIMED 0.004
#define MAX_PASSES 64

static int study_2d(const bench_config *cfg, int integrand, FILE *csv, FILE *slopes)
{
    integrand_fn f = integrand == INTEGRAND_GAUSS ? integrand_gauss : integrand_disk;
    double exact = integrand == INTEGRAND_GAUSS ? integrand_gauss_exact()
                                                : integrand_disk_exact();
    int count = cfg->max_log2 - 1, reps = cfg->reps, kind, k, r;
    double *sq = (double *)malloc((size_t)count * reps * sizeof *sq);
    double *est = (double *)malloc((size_t)reps * sizeof *est);
    double nv[32], times[MAX_PASSES];
    if (!sq || !est)
        return 1;
    for (kind = 0; kind < S_COUNT; ++kind) {
        for (k = 0; k < count; ++k) {
            uint32_t n = 1u << (k + 2);
            zt_sampler *proto = make_proto(kind, n);
            double mse = 0.0, ns;
            int passes = 1, p;
            if (kind < S_RANDOM && !proto) {
                fprintf(stderr, "bench: cannot create sampler %s, spp %u\n",
                        sampler_name[kind], n);
                return 1;
            }
            nv[k] = n;
            times[0] = run_block(kind, f, n, 0, reps, proto, est);
            for (r = 0; r < reps; ++r) {
                double e = est[r] - exact;
                sq[(size_t)k * reps + r] = e * e;
                mse += e * e;
            }
            mse /= reps;
            /* Short blocks are timed again (same points, same work) so
             * that ns per sample is a median, not one clock reading. */
            if (times[0] < MIN_TIMED) {
                passes = (int)(MIN_TIMED / (times[0] > 1e-7 ? times[0] : 1e-7)) + 1;
                if (passes < 5)
                    passes = 5;
                if (passes > MAX_PASSES)
                    passes = MAX_PASSES;
                for (p = 1; p < passes; ++p)
                    times[p] = run_block(kind, f, n, 0, reps, proto, est);
            }
            ns = 1e9 * bench_stats_of(times, passes).median / ((double)reps * n);
            fprintf(csv, "%s,%s,%u,%d,%.6e,%.6e,%.3f,%.1f\n",
                    integrand_name[integrand], sampler_name[kind], n, reps,
                    sqrt(mse), sqrt(mse) / exact, ns, ns * n);
            fflush(csv);
            zt_sampler_destroy(proto);
        }
        write_slope(slopes, integrand_name[integrand], sampler_name[kind], nv, sq,
                    count, reps, 0x5eedu + (uint64_t)kind);
    }
    free(sq);
    free(est);
    return 0;
}

/* (c) the demo scene of zt-render: per randomisation (render_image's
 * seed r), the mean over pixels of the squared error against the exact
 * per-pixel reference; RMSE is the root of its mean over the
 * randomisations.  N = spp with one light sample per camera sample;
 * time per estimate = render time per pixel. */
static int study_scene(const bench_config *cfg, FILE *csv, FILE *slopes)
{
    static const int kind_of[S_COUNT] = {SAMPLER_PIXEL_OWEN, SAMPLER_PIXEL_XOR,
                                         SAMPLER_PBRT3, SAMPLER_RANDOM,
                                         SAMPLER_STRATIFIED};
    int w = cfg->scene_w, h = cfg->scene_h, np = w * h;
    int count = cfg->scene_max_log2 - 1, reps = cfg->scene_reps, kind, k, r, i;
    double *ref = (double *)malloc((size_t)np * sizeof *ref);
    float *img = (float *)malloc((size_t)np * sizeof *img);
    double *sq = (double *)malloc((size_t)count * reps * sizeof *sq);
    double *times = (double *)malloc((size_t)reps * sizeof *times);
    double nv[32], mean_ref = 0.0;
    zt_scene sc;
    if (!ref || !img || !sq || !times)
        return 1;
    scene_default(&sc, w, h);
    for (i = 0; i < np; ++i) {
        ref[i] = scene_pixel_reference(&sc, i % w, i / w);
        mean_ref += ref[i];
    }
    mean_ref /= np;
    for (kind = 0; kind < S_COUNT; ++kind) {
        for (k = 0; k < count; ++k) {
            int n = 1 << (k + 2);
            double mse = 0.0, ns;
            nv[k] = n;
            for (r = 0; r < reps; ++r) {
                double t0 = bench_now(), e2 = 0.0;
                if (render_image(&sc, kind_of[kind], n, 1, (uint64_t)r, 0, img)) {
                    fprintf(stderr, "bench: render_image failed (%s, spp %d)\n",
                            sampler_name[kind], n);
                    return 1;
                }
                times[r] = bench_now() - t0;
                for (i = 0; i < np; ++i) {
                    double e = img[i] - ref[i];
                    e2 += e * e;
                }
                sq[(size_t)k * reps + r] = e2 / np;
                mse += e2 / np;
            }
            mse /= reps;
            ns = 1e9 * bench_stats_of(times, reps).median / ((double)np * n);
            fprintf(csv, "%s,%s,%d,%d,%.6e,%.6e,%.3f,%.1f\n", integrand_name[2],
                    sampler_name[kind], n, reps, sqrt(mse), sqrt(mse) / mean_ref,
                    ns, ns * n);
            fflush(csv);
        }
        write_slope(slopes, integrand_name[2], sampler_name[kind], nv, sq, count,
                    reps, 0x5ce7eu + (uint64_t)kind);
    }
    free(ref);
    free(img);
    free(sq);
    free(times);
    return 0;
}

int bench_error(const bench_config *cfg, FILE *csv, FILE *slopes)
{
    int fail = 0;
    fprintf(csv, "integrand,sampler,n,reps,rmse,rmse_rel,ns_per_sample,ns_per_estimate\n");
    fprintf(slopes, "integrand,sampler,slope,se,boot_sd,n_min,n_max,reps\n");
    fail |= study_2d(cfg, INTEGRAND_GAUSS, csv, slopes);
    fail |= study_2d(cfg, INTEGRAND_DISK, csv, slopes);
    fail |= study_scene(cfg, csv, slopes);
    return fail;
}
