/* speed_pbrt3.c - the speed rows of PBRT3 mode and of the stateless
 * Gray-code fill, against pbrt-v3's StartPixel at pbrt-v3's speed
 * (pbrt3_peer.h) and PCG32. */
#include <stdlib.h>
#include <string.h>

#include "speed.h"

/* A PBRT3 sampler: spp, dims sampled dimensions, n1 1D arrays of size1,
 * n2 2D arrays of size2; NULL on failure. */
static zt_sampler *make_pbrt3(int spp, int dims, int n1, int size1, int n2, int size2)
{
    zt_sampler *s = make_sampler(ZT_MODE_PBRT3, spp, dims, n2, size2);
    int i;
    for (i = 0; s && i < n1; ++i)
        if (zt_request_1d_array(s, size1) != ZT_OK) {
            zt_sampler_destroy(s);
            s = NULL;
        }
    return s;
}

static int same_bits(float a, float b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* The first pixel of a fresh PBRT3 sampler must equal the peer's, every
 * value of every table: the two sides do the same work.  Returns 0 when
 * they agree. */
static int same_first_pixel(zt_sampler *s, peer_owned *o)
{
    const peer_sampler *p = &o->p;
    int k, d, i, e, bad = 0;
    if (zt_start_pixel(s, 0, 0) != ZT_OK)
        return 1;
    peer_start_pixel(&o->p);
    for (k = 0; k < p->spp; ++k) {
        for (d = 0; d < p->dims; ++d) {
            zt_float2 v;
            bad |= !same_bits(zt_get_1d(s), p->s1d[d][k]);
            v = zt_get_2d(s);
            bad |= !same_bits(v.x, p->s2d[d][k].x) || !same_bits(v.y, p->s2d[d][k].y);
        }
        for (i = 0; i < p->n1; ++i) {
            const float *a = zt_get_1d_array(s, p->size1[i]);
            for (e = 0; a && e < p->size1[i]; ++e)
                bad |= !same_bits(a[e], p->a1d[i][k * p->size1[i] + e]);
            bad |= !a;
        }
        for (i = 0; i < p->n2; ++i) {
            const zt_float2 *a = zt_get_2d_array(s, p->size2[i]);
            for (e = 0; a && e < p->size2[i]; ++e) {
                const peer_point2f *w = &p->a2d[i][k * p->size2[i] + e];
                bad |= !same_bits(a[e].x, w->x) || !same_bits(a[e].y, w->y);
            }
            bad |= !a;
        }
        zt_start_next_sample(s);
    }
    return bad;
}

/* One row: zt_start_pixel against the peer's StartPixel, `pixels` pixels
 * per repetition, target 0.8. */
static int start_pixel_case(const bench_config *cfg, FILE *csv, const char *name,
                            int spp, int dims, int n1, int size1, int n2,
                            int size2, int pixels)
{
    peer_owned o;
    zt_sampler *s = make_pbrt3(spp, dims, n1, size1, n2, size2);
    measure m;
    int r, i, fail = 0;
    m.zt = (double *)malloc((size_t)cfg->speed_reps * sizeof(double));
    m.base = (double *)malloc((size_t)cfg->speed_reps * sizeof(double));
    if (!s || peer_make(&o, spp, dims, n1, size1, n2, size2) || !m.zt || !m.base) {
        fprintf(stderr, "bench: %s: setup failed\n", name);
        return 1;
    }
    if (same_first_pixel(s, &o)) {
        fprintf(stderr, "bench: %s: zt_start_pixel and the peer's StartPixel differ\n", name);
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
                    peer_start_pixel(&o.p);
                m.base[r] = bench_now() - t0;
            }
        }
        bench_sink += o.p.s2d[r % dims][r % spp].x + o.p.s1d[r % dims][r % spp];
        if (n1)
            bench_sink += o.p.a1d[n1 - 1][r % (spp * size1)];
        if (n2)
            bench_sink += o.p.a2d[n2 - 1][r % (spp * size2)].y;
    }
    write_row(csv, &m, cfg->speed_reps);
    free(m.zt);
    free(m.base);
    peer_free(&o);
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
    int fail = 0, q = cfg->quick;
    fail |= fill_case(cfg, csv);
    fail |= start_pixel_case(cfg, csv, "start_pixel_spp16_5dims", 16, 5, 0, 0, 0, 0,
                             q ? 256 : 1024);
    fail |= start_pixel_case(cfg, csv, "start_pixel_spp64_4dims", 64, 4, 0, 0, 0, 0,
                             q ? 64 : 256);
    fail |= start_pixel_case(cfg, csv, "start_pixel_spp16_arrays_1d2_2d2", 16, 4, 1, 2,
                             1, 2, q ? 128 : 512);
    fail |= start_pixel_case(cfg, csv, "start_pixel_spp1024_2x64", 1024, 4, 0, 0, 2, 64,
                             1);
    return fail;
}
