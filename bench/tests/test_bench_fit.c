/* test_bench_fit.c - the slope fit of the error study on synthetic data
 * whose slope is known. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench.h"

static int failures;

#define CHECK(cond, ...)                                                      \
    do {                                                                      \
        if (!(cond)) {                                                        \
            printf("FAIL: ");                                                 \
            printf(__VA_ARGS__);                                              \
            printf("\n");                                                     \
            ++failures;                                                       \
        }                                                                     \
    } while (0)

/* A fixed generator for the synthetic noise (splitmix64, fixed seed). */
static uint64_t state = 12345u;
static double uniform(void)
{
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return ((double)(z >> 11) + 0.5) * 0x1p-53;
}
static double normal(void)
{
    return sqrt(-2.0 * log(uniform())) * cos(6.283185307179586 * uniform());
}

static void test_line(void)
{
    double x[5] = {1, 2, 3, 4, 5}, y[5];
    fit_line f;
    int i;
    for (i = 0; i < 5; ++i)
        y[i] = 3.0 - 0.75 * x[i];
    f = fit_least_squares(x, y, 5);
    CHECK(fabs(f.slope + 0.75) < 1e-14, "exact line: slope %.17g, expected -0.75", f.slope);
    CHECK(fabs(f.intercept - 3.0) < 1e-13, "exact line: intercept %.17g, expected 3", f.intercept);
    CHECK(f.se < 1e-13, "exact line: standard error %.3g, expected 0", f.se);
    /* A case worked by hand: mean x 1.5, mean y 1.5, sxx 5, sxy 3, so
     * slope 0.6 and intercept 0.6; residuals 0.4, -1.2, 1.2, -0.4 give
     * ssr 3.2 and se = sqrt(ssr / (n - 2) / sxx) = sqrt(0.32). */
    {
        double xs[4] = {0, 1, 2, 3}, ys[4] = {1, 0, 3, 2};
        fit_line g = fit_least_squares(xs, ys, 4);
        CHECK(fabs(g.slope - 0.6) < 1e-14, "hand case: slope %.17g, expected 0.6", g.slope);
        CHECK(fabs(g.se - sqrt(0.32)) < 1e-14, "hand case: se %.17g, expected %.17g",
              g.se, sqrt(0.32));
    }
}

/* Squared errors of an unbiased estimator with RMSE c * N^slope: each
 * randomisation's error is normal with that standard deviation. */
static void synth(double *nv, double *sq, int count, int reps, double c, double slope)
{
    int k, r;
    for (k = 0; k < count; ++k) {
        double sd;
        nv[k] = (double)(4u << k);
        sd = c * pow(nv[k], slope);
        for (r = 0; r < reps; ++r) {
            double e = sd * normal();
            sq[(size_t)k * reps + r] = e * e;
        }
    }
}

static void test_rmse_slope(void)
{
    enum { COUNT = 13, REPS = 256 };
    static double sq[COUNT * REPS];
    double nv[COUNT], boot;
    static const double slopes[3] = {-0.5, -0.75, -1.5};
    int i, k, r;
    fit_line f;

    /* Noise-free: every randomisation's squared error is exactly the MSE. */
    for (k = 0; k < COUNT; ++k) {
        nv[k] = (double)(4u << k);
        for (r = 0; r < REPS; ++r)
            sq[(size_t)k * REPS + r] = 0.04 * pow(nv[k], -2.6);
    }
    f = fit_rmse_slope(nv, sq, COUNT, REPS, 100, 1u, &boot);
    CHECK(fabs(f.slope + 1.3) < 1e-12, "noise-free slope %.15g, expected -1.3", f.slope);
    CHECK(f.se < 1e-12 && boot < 1e-12, "noise-free spread: se %.3g, boot %.3g", f.se, boot);

    /* Gaussian errors, 256 randomisations: the RMSE estimate at each N has
     * a relative sd of about 1/sqrt(2*256) = 4.4%, so the slope over N =
     * 2^2..2^14 (log range 8.3) has an sd of about 0.005; the tolerance
     * 0.03 is six of those; the bootstrap sd must be of that size too. */
    for (i = 0; i < 3; ++i) {
        synth(nv, sq, COUNT, REPS, 0.3, slopes[i]);
        f = fit_rmse_slope(nv, sq, COUNT, REPS, 400, 7u, &boot);
        CHECK(fabs(f.slope - slopes[i]) < 0.03, "noisy slope %.4f, expected %.2f +- 0.03",
              f.slope, slopes[i]);
        CHECK(boot > 0.001 && boot < 0.02, "bootstrap sd %.4f, expected 0.001 .. 0.02", boot);
        CHECK(f.se > 0.0 && f.se < 0.02, "se %.4f, expected (0, 0.02)", f.se);
    }

    /* Another slope and scale, and no bootstrap asked for: boot sd 0. */
    synth(nv, sq, COUNT, REPS, 1.0, -1.0);
    f = fit_rmse_slope(nv, sq, COUNT, REPS, 0, 1u, &boot);
    CHECK(fabs(f.slope + 1.0) < 0.03 && boot == 0.0,
          "slope -1 data: %.4f (boot %.3g with 0 resamplings)", f.slope, boot);
}

static void test_stats(void)
{
    double v[5] = {5, 1, 4, 2, 3}, w[4] = {4, 1, 3, 2};
    bench_stats s = bench_stats_of(v, 5), t = bench_stats_of(w, 4);
    CHECK(s.median == 3 && s.min == 1 && s.max == 5, "odd median %g min %g max %g",
          s.median, s.min, s.max);
    CHECK(t.median == 2.5 && t.min == 1 && t.max == 4, "even median %g min %g max %g",
          t.median, t.min, t.max);
}

int main(void)
{
    test_line();
    test_rmse_slope();
    test_stats();
    if (failures)
        printf("%d check(s) failed\n", failures);
    else
        printf("bench fit: all checks passed\n");
    return failures != 0;
}
