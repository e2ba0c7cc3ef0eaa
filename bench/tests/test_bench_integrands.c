/* test_bench_integrands.c - the closed-form integrals of the error study
 * against fine quadrature of the integrand functions themselves. */
#include <math.h>
#include <stdio.h>

#include "bench.h"

static int failures;

#define CHECK_NEAR(got, want, tol, what)                                      \
    do {                                                                      \
        double g_ = (got), w_ = (want);                                       \
        if (!(fabs(g_ - w_) <= (tol))) {                                      \
            printf("FAIL %s: got %.15g, expected %.15g (tolerance %g)\n",     \
                   what, g_, w_, (double)(tol));                             \
            ++failures;                                                       \
        }                                                                     \
    } while (0)

/* 8-point Gauss-Legendre nodes and weights on [-1, 1]. */
static const double gl_x[8] = {-0.9602898564975363, -0.7966664774136267,
                               -0.5255324099163290, -0.1834346424956498,
                               0.1834346424956498,  0.5255324099163290,
                               0.7966664774136267,  0.9602898564975363};
static const double gl_w[8] = {0.1012285362903763, 0.2223810344533745,
                               0.3137066458778873, 0.3626837833783620,
                               0.3626837833783620, 0.3137066458778873,
                               0.2223810344533745, 0.1012285362903763};

/* Composite tensor Gauss-Legendre over [0,1]^2 with p panels per axis. */
static double gauss_legendre_2d(double (*f)(double, double), int p)
{
    double h = 1.0 / p, sum = 0.0;
    int i, j, a, b;
    for (i = 0; i < p; ++i)
        for (j = 0; j < p; ++j)
            for (a = 0; a < 8; ++a)
                for (b = 0; b < 8; ++b) {
                    double x = h * (i + 0.5 * (gl_x[a] + 1.0));
                    double y = h * (j + 0.5 * (gl_x[b] + 1.0));
                    sum += gl_w[a] * gl_w[b] * f(x, y);
                }
    return sum * 0.25 * h * h;
}

/* Midpoint rule on an m x m grid: the indicator's only error is in the
 * cells the circle crosses. */
static double midpoint_2d(double (*f)(double, double), int m)
{
    double h = 1.0 / m, sum = 0.0;
    int i, j;
    for (i = 0; i < m; ++i)
        for (j = 0; j < m; ++j)
            sum += f((i + 0.5) * h, (j + 0.5) * h);
    return sum * h * h;
}

static void test_gauss(void)
{
    /* 32 x 32 panels of 8-point rules: the quadrature error of this
     * analytic integrand is far below 1e-12. */
    double q = gauss_legendre_2d(integrand_gauss, 32);
    CHECK_NEAR(integrand_gauss_exact(), q, 1e-12, "Gaussian closed form vs quadrature");
    /* and the value itself is in the right place (a sanity bound: the
     * integral over the plane is pi * 0.1, a little of it is outside) */
    if (!(q > 0.25 && q < 3.14159265358979 * 0.1)) {
        printf("FAIL Gaussian integral %.6f outside (0.25, pi/10)\n", q);
        ++failures;
    }
    /* off-centre on purpose: not the value of a bump centred at 0.5 */
    CHECK_NEAR(integrand_gauss(0.37, 0.61), 1.0, 0.0, "Gaussian peak at (0.37, 0.61)");
}

static void test_disk(void)
{
    /* 4096^2 midpoints: about 2*pi*0.4*4096 ~ 10^4 boundary cells of
     * area 2^-24 each, whose errors (each below 1 cell) mostly cancel; even
     * without cancellation the total stays below 6.2e-4.  Observed error
     * is ~1e-7, so the tolerance 1e-5 still fails any wrong radius or
     * centre (r = 0.4001 changes the area by 2.5e-4). */
    double q = midpoint_2d(integrand_disk, 4096);
    CHECK_NEAR(integrand_disk_exact(), q, 1e-5, "disk area vs midpoint rule");
    CHECK_NEAR(integrand_disk_exact(), 3.14159265358979323846 * 0.16, 1e-15,
               "disk area is pi * 0.16");
    CHECK_NEAR(integrand_disk(0.5, 0.5), 1.0, 0.0, "disk centre inside");
    CHECK_NEAR(integrand_disk(0.5, 0.9), 0.0, 0.0, "disk edge (r = 0.4) outside");
    CHECK_NEAR(integrand_disk(0.5, 0.8999), 1.0, 0.0, "just inside the edge");
}

int main(void)
{
    test_gauss();
    test_disk();
    if (failures)
        printf("%d check(s) failed\n", failures);
    else
        printf("bench integrands: all checks passed\n");
    return failures != 0;
}
