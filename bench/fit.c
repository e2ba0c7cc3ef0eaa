/* fit.c - the log-log slope of RMSE against N, with its spread. */
#include <math.h>
#include <stdlib.h>

#include "bench.h"

fit_line fit_least_squares(const double *x, const double *y, int n)
{
    fit_line f = {0.0, 0.0, 0.0};
    double mx = 0.0, my = 0.0, sxx = 0.0, sxy = 0.0, ssr = 0.0;
    int i;
    if (n < 2)
        return f;
    for (i = 0; i < n; ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= n;
    my /= n;
    for (i = 0; i < n; ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
    }
    if (sxx <= 0.0)
        return f;
    f.slope = sxy / sxx;
    f.intercept = my - f.slope * mx;
    for (i = 0; i < n; ++i) {
        double r = y[i] - (f.intercept + f.slope * x[i]);
        ssr += r * r;
    }
    f.se = n > 2 ? sqrt(ssr / (n - 2) / sxx) : 0.0;
    return f;
}

/* splitmix64: the bootstrap's own generator (independent of the samplers). */
static uint64_t boot_next(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static fit_line slope_of(const double *n, const double *sq, int count,
                         int reps, const int *pick, double *lx, double *ly)
{
    int k, r;
    for (k = 0; k < count; ++k) {
        double m = 0.0;
        for (r = 0; r < reps; ++r)
            m += sq[(size_t)k * reps + (pick ? pick[r] : r)];
        m /= reps;
        lx[k] = log(n[k]);
        /* An exact zero (possible at tiny N for an indicator) would give
         * -inf; a floor far below any real error keeps the fit finite. */
        ly[k] = 0.5 * log(m > 1e-300 ? m : 1e-300);
    }
    return fit_least_squares(lx, ly, count);
}

fit_line fit_rmse_slope(const double *n, const double *sq, int count,
                        int reps, int boot, uint64_t seed, double *boot_sd)
{
    double *lx = (double *)malloc((size_t)count * sizeof *lx);
    double *ly = (double *)malloc((size_t)count * sizeof *ly);
    int *pick = (int *)malloc((size_t)reps * sizeof *pick);
    fit_line f = {0.0, 0.0, 0.0};
    double *bs = (double *)malloc((size_t)(boot > 0 ? boot : 1) * sizeof *bs);
    double mean = 0.0, var = 0.0;
    int b, i;
    *boot_sd = 0.0;
    if (!lx || !ly || !pick || !bs || count < 2 || reps < 1)
        goto out;
    f = slope_of(n, sq, count, reps, NULL, lx, ly);
    for (b = 0; b < boot; ++b) {
        fit_line g;
        /* Resample the randomisations, the same ones for every N: the
         * estimates of one randomisation at different N may be correlated
         * (PIXEL mode's N points are a prefix of its 2N points). */
        for (i = 0; i < reps; ++i)
            pick[i] = (int)(boot_next(&seed) % (uint64_t)reps);
        g = slope_of(n, sq, count, reps, pick, lx, ly);
        bs[b] = g.slope;
        mean += g.slope;
    }
    if (boot > 1) {
        /* two passes: no cancellation when the spread is tiny */
        mean /= boot;
        for (b = 0; b < boot; ++b)
            var += (bs[b] - mean) * (bs[b] - mean);
        *boot_sd = sqrt(var / (boot - 1));
    }
out:
    free(lx);
    free(ly);
    free(pick);
    free(bs);
    return f;
}
