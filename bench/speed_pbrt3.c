/* speed_pbrt3.c - the speed rows of PBRT3 mode and of the stateless
 * Gray-code fill, against pbrt-v3's code written plainly (pbrt3_plain.h)
 * and PCG32. */
#include <stdlib.h>
#include <string.h>

#include "speed.h"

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

int speed_pbrt3(const bench_config *cfg, FILE *csv)
{
    int fail = 0;
    fail |= fill_case(cfg, csv);
    fail |= start_pixel_case(cfg, csv, "start_pixel_spp16_5dims", 16, 5, 0, 0,
                             cfg->quick ? 256 : 1024);
    fail |= start_pixel_case(cfg, csv, "start_pixel_spp1024_2x64", 1024, 4, 2, 64,
                             1);
    return fail;
}
