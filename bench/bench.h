/* bench.h - what the benchmark's parts share: the clock, a sink that the
 * optimiser cannot remove, the integrands, the slope fit, and the two
 * sections (speed, error). */
#ifndef ZT_BENCH_H
#define ZT_BENCH_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* Seconds of this thread's CPU time (a monotonic clock where there is no
 * thread CPU clock); bench_clock_name says which. */
double bench_now(void);
const char *bench_clock_name(void);

/* Values that must be computed are added here; main prints it. */
extern volatile double bench_sink;

/* Median, min and max of n values (v is sorted in place). */
typedef struct bench_stats {
    double median, min, max;
} bench_stats;
bench_stats bench_stats_of(double *v, int n);

/* ------------------------------------------------------------ integrands */

enum { INTEGRAND_GAUSS = 0, INTEGRAND_DISK = 1, INTEGRAND_SCENE = 2 };

/* (a) exp(-((x-0.37)^2 + (y-0.61)^2) / 0.1): off-centre on purpose (a
 * bump centred at (0.5, 0.5) is symmetric and flatters an XOR shift). */
double integrand_gauss(double x, double y);
/* Its integral over [0,1)^2 in closed form (a product of erf). */
double integrand_gauss_exact(void);
/* (b) the indicator of the disk of radius 0.4 at (0.5, 0.5). */
double integrand_disk(double x, double y);
/* pi * 0.16: the disk lies inside the square. */
double integrand_disk_exact(void);

/* -------------------------------------------------------------- the fit */

/* Least squares line y = a + slope * x through n points; se is the
 * slope's standard error from the residuals (0 when n <= 2). */
typedef struct fit_line {
    double slope, intercept, se;
} fit_line;
fit_line fit_least_squares(const double *x, const double *y, int n);

/* The log-log slope of RMSE against N: sq[k * reps + r] is the squared
 * error of randomisation r at N = n[k].  Returns the least squares slope
 * of log RMSE on log N with its standard error, and in *boot_sd the
 * standard deviation of the slope over `boot` bootstrap resamplings of
 * the randomisations (seeded by `seed`; 0 when boot == 0). */
fit_line fit_rmse_slope(const double *n, const double *sq, int count,
                        int reps, int boot, uint64_t seed, double *boot_sd);

/* ------------------------------------------------------------- sections */

typedef struct bench_config {
    int quick;            /* small sizes, few repetitions (CI) */
    int speed_reps;       /* repetitions of every speed measurement */
    int reps;             /* randomisations for (a), (b) */
    int max_log2;         /* N = 2^2 .. 2^max_log2 for (a), (b) */
    int scene_reps;       /* randomisations for (c) */
    int scene_max_log2;   /* spp = 2^2 .. 2^scene_max_log2 for (c) */
    int scene_w, scene_h; /* image size for (c) */
} bench_config;

/* Each writes its CSV and returns 0, or prints why and returns 1. */
int bench_speed(const bench_config *cfg, FILE *csv);
int bench_error(const bench_config *cfg, FILE *csv, FILE *slopes);

#endif
