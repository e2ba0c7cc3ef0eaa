/* speed.h - what the speed rows share: a measurement, its CSV row, and
 * the baselines' set-up. */
#ifndef ZT_BENCH_SPEED_H
#define ZT_BENCH_SPEED_H

#include <stdint.h>
#include <stdio.h>

#include "bench.h"
#include "pbrt3_peer.h"
#include "pbrt3_plain.h"
#include "zerotwo.h"

typedef struct measure {
    const char *name;
    const char *unit;   /* what one unit of work is */
    double units;       /* units per timed repetition */
    double target;      /* ratio target, 0: none */
    double *zt, *base;  /* per repetition, seconds */
} measure;

/* One CSV row: medians, min, max of both sides, and min, max and
 * quartiles of the per-repetition ratios (bench/report.py takes its
 * verdict on the upper quartile). */
void write_row(FILE *csv, measure *m, int reps);

/* n PCG32 floats (pbrt-v3's UniformFloat) into out. */
void pcg32_fill_floats(plain_rng *r, float *out, size_t n);

/* A plain pbrt-v3 sampler with its storage. */
typedef struct plain_owned {
    plain_sampler p;
    uint32_t size2[2];
} plain_owned;
int plain_make(plain_owned *o, uint32_t spp, uint32_t dims, uint32_t n2,
               uint32_t size2);
void plain_free(plain_owned *o);

/* pbrt-v3's StartPixel at pbrt-v3's speed (pbrt3_peer.h) with its
 * storage: dims sampled dimensions, n1 1D arrays of size1, n2 2D arrays of
 * size2 (n1, n2 <= 2). */
typedef struct peer_owned {
    peer_sampler p;
    int size1[2], size2[2];
} peer_owned;
int peer_make(peer_owned *o, int spp, int dims, int n1, int size1, int n2, int size2);
void peer_free(peer_owned *o);

/* A sampler of mode with spp, PBRT3's sampled dimensions, and n2 2D
 * arrays of size2; NULL on failure. */
zt_sampler *make_sampler(int mode, int64_t spp, int dims, int n2, int32_t size2);

/* The rows of each part. */
int speed_pbrt3(const bench_config *cfg, FILE *csv);
int speed_pixel(const bench_config *cfg, FILE *csv);

#endif
