/* common.c - clock, sink, statistics and the integrands. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"

volatile double bench_sink;

/* The thread's CPU time: the time other processes take on a busy
 * machine (the benchmark shares its cores) does not count, while every
 * cycle this thread spends does.  On an idle machine it equals the wall
 * clock for this single-threaded work.  The monotonic clock where the
 * system has no thread CPU clock. */
double bench_now(void)
{
    struct timespec t;
#if defined(_POSIX_THREAD_CPUTIME) && _POSIX_THREAD_CPUTIME >= 0
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) == 0)
        return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
#endif
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

const char *bench_clock_name(void)
{
#if defined(_POSIX_THREAD_CPUTIME) && _POSIX_THREAD_CPUTIME >= 0
    struct timespec t;
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) == 0)
        return "thread CPU time (CLOCK_THREAD_CPUTIME_ID)";
#endif
    return "wall clock (CLOCK_MONOTONIC)";
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

bench_stats bench_stats_of(double *v, int n)
{
    bench_stats s;
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    s.min = v[0];
    s.max = v[n - 1];
    s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    return s;
}

#define GAUSS_CX 0.37
#define GAUSS_CY 0.61
#define GAUSS_S 0.1
#define DISK_R 0.4
#define BENCH_PI 3.14159265358979323846

double integrand_gauss(double x, double y)
{
    double dx = x - GAUSS_CX, dy = y - GAUSS_CY;
    return exp(-(dx * dx + dy * dy) / GAUSS_S);
}

/* int_0^1 exp(-(t-c)^2/s) dt = sqrt(pi s)/2 (erf((1-c)/sqrt s) + erf(c/sqrt s)) */
static double gauss_1d(double c)
{
    double r = sqrt(GAUSS_S);
    return 0.5 * sqrt(BENCH_PI * GAUSS_S) * (erf((1.0 - c) / r) + erf(c / r));
}

double integrand_gauss_exact(void)
{
    return gauss_1d(GAUSS_CX) * gauss_1d(GAUSS_CY);
}

double integrand_disk(double x, double y)
{
    double dx = x - 0.5, dy = y - 0.5;
    return dx * dx + dy * dy < DISK_R * DISK_R ? 1.0 : 0.0;
}

double integrand_disk_exact(void)
{
    return BENCH_PI * DISK_R * DISK_R;
}
