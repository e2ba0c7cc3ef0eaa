/*
 * test_blue_noise.c - ZT_FLAG_BLUE_NOISE on a simple integrand: per pixel
 * the indicator of a half-plane over the pixel's square, its edge turning
 * and moving slowly across the image, so that neighbouring pixels
 * integrate nearly the same function.  The exact per-pixel integral is
 * the area of the square on one side of the line (a polygon clip, closed
 * form).  Each pixel's estimate is the mean of the indicator at the spp
 * points of 2D dimension 0 (zt_get_2d, PIXEL mode, Owen scrambling), at
 * 1, 2, 4, 8 and 16 spp, with and without the flag; the error image's
 * low-frequency ratio (tools/spectrum.h) is taken from the power spectra
 * averaged over SEEDS seeds, the RMSE pooled over them.
 *
 * Wanted (issue 17): with the flag the ratio at most 0.5 at every spp;
 * without it about 1: errors independent between pixels have a flat
 * spectrum, and at 128 x 128 with 4 seeds about 1600 independent low
 * bins give the ratio a standard deviation near 0.03, so 1 +- 0.2 (6
 * standard deviations) is wanted; the RMSE with the flag at most 1.05
 * times the RMSE without (the per-pixel point sets are Owen-scrambled
 * nets either way; the pooled RMSE's own noise is below 1%).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <zerotwo.h>

#include "../../tests/check.h"
#include "../spectrum.h"

#define W 128
#define H 128
#define SEEDS 4
#define PI 3.14159265358979323846

/* the edge of pixel (px, py): normal (cos t, sin t), offset d from the
   pixel's centre; |d| <= 0.4 < 0.5, so the line crosses every pixel */
static void edge_of(int px, int py, double *t, double *d)
{
    *t = 0.6 + 1.2 * px / W + 0.8 * py / H;
    *d = 0.4 * sin(2.0 * PI * ((double)px / W + 0.5 * (double)py / H));
}

static int inside(double u, double v, double t, double d)
{
    return (u - 0.5) * cos(t) + (v - 0.5) * sin(t) < d;
}

/* area of {p in [0,1]^2 : (p - c) . n < d}: clip the square's polygon
   against the half-plane (Sutherland-Hodgman), then the shoelace */
static double exact_area(double t, double d)
{
    static const double sq[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    double out[8][2], nx = cos(t), ny = sin(t), a = 0.0;
    int k, n = 0;
    for (k = 0; k < 4; k++) {
        const double *p = sq[k], *q = sq[(k + 1) % 4];
        double fp = (p[0] - 0.5) * nx + (p[1] - 0.5) * ny - d;
        double fq = (q[0] - 0.5) * nx + (q[1] - 0.5) * ny - d;
        if (fp < 0) {
            out[n][0] = p[0];
            out[n++][1] = p[1];
        }
        if ((fp < 0) != (fq < 0)) {
            double s = fp / (fp - fq);
            out[n][0] = p[0] + s * (q[0] - p[0]);
            out[n++][1] = p[1] + s * (q[1] - p[1]);
        }
    }
    for (k = 0; k < n; k++)
        a += out[k][0] * out[(k + 1) % n][1] - out[(k + 1) % n][0] * out[k][1];
    return 0.5 * fabs(a);
}

static double reference[W * H];

/* mean power spectrum over the seeds into power, pooled MSE returned;
   -1 if the sampler cannot be made */
static double measure(int spp, uint32_t flags, double *power)
{
    static float err[W * H];
    static double p1[W * H];
    double se = 0.0;
    int seed, k, px, py;
    memset(power, 0, sizeof(double) * W * H);
    for (seed = 1; seed <= SEEDS; seed++) {
        zt_options o;
        zt_sampler *s = NULL;
        zt_status st;
        zt_options_init(&o);
        o.samples_per_pixel = spp;
        o.seed = (uint64_t)seed;
        o.flags = flags;
        st = zt_sampler_create(&o, &s);
        CHECK(st == ZT_OK, "zt_sampler_create with flags %u: %s%s", flags, zt_status_string(st),
              "");
        if (st != ZT_OK)
            return -1.0;
        for (py = 0; py < H; py++)
            for (px = 0; px < W; px++) {
                double t, d, sum = 0.0;
                int n = 0;
                edge_of(px, py, &t, &d);
                CHECK_STATUS(zt_start_pixel(s, px, py), ZT_OK);
                do {
                    zt_float2 p = zt_get_2d(s);
                    sum += inside(p.x, p.y, t, d);
                    n++;
                } while (zt_start_next_sample(s));
                err[py * W + px] = (float)(sum / n - reference[py * W + px]);
                se += (sum / n - reference[py * W + px]) * (sum / n - reference[py * W + px]);
            }
        zt_sampler_destroy(s);
        CHECK(spectrum_power(err, W, H, p1) == 0, "spectrum computed");
        for (k = 0; k < W * H; k++)
            power[k] += p1[k] / SEEDS;
    }
    return se / ((double)SEEDS * W * H);
}

static void test_exact_area(void)
{
    /* t = 0: the line x = 0.5 + d, area 0.5 + d; t = pi/4, d = 0: half */
    CHECK(fabs(exact_area(0.0, 0.2) - 0.7) < 1e-15, "vertical edge: %.17g", exact_area(0.0, 0.2));
    CHECK(fabs(exact_area(PI / 4, 0.0) - 0.5) < 1e-15, "diagonal through the centre");
    /* t = pi/4, d = -sqrt(2)/4: the corner triangle below x + y = 0.5, area 1/8 */
    CHECK(fabs(exact_area(PI / 4, -sqrt(2.0) / 4) - 0.125) < 1e-15, "corner triangle: %.17g",
          exact_area(PI / 4, -sqrt(2.0) / 4));
    /* against a 2048 x 2048 midpoint rule at one pixel's edge */
    {
        double t, d, n = 0.0;
        int i, j;
        edge_of(37, 91, &t, &d);
        for (j = 0; j < 2048; j++)
            for (i = 0; i < 2048; i++)
                n += inside((i + 0.5) / 2048, (j + 0.5) / 2048, t, d);
        CHECK(fabs(n / (2048.0 * 2048.0) - exact_area(t, d)) < 1e-3,
              "area %.6f against the midpoint rule %.6f", exact_area(t, d), n / (2048.0 * 2048.0));
    }
}

int main(void)
{
    static double pw[W * H], pb[W * H];
    static const int spps[] = {1, 2, 4, 8, 16};
    int k, px, py;
    test_exact_area();
    for (py = 0; py < H; py++)
        for (px = 0; px < W; px++) {
            double t, d;
            edge_of(px, py, &t, &d);
            reference[py * W + px] = exact_area(t, d);
        }
    fprintf(stderr, "%4s %12s %12s %12s %12s\n", "spp", "lf ratio", "lf ratio bn", "RMSE", "RMSE bn");
    for (k = 0; k < 5; k++) {
        double mw = measure(spps[k], 0u, pw), mb = measure(spps[k], ZT_FLAG_BLUE_NOISE, pb);
        double rw = spectrum_low_freq_ratio(pw, W, H), rb;
        CHECK(fabs(rw - 1.0) <= 0.2, "spp %d without the flag: low-frequency ratio %.3f, wanted 1 +- 0.2",
              spps[k], rw);
        if (mb < 0.0) { /* the flag is refused: said above */
            fprintf(stderr, "%4d %12.3f %12s %12.5g %12s\n", spps[k], rw, "-", sqrt(mw), "-");
            continue;
        }
        rb = spectrum_low_freq_ratio(pb, W, H);
        fprintf(stderr, "%4d %12.3f %12.3f %12.5g %12.5g\n", spps[k], rw, rb, sqrt(mw), sqrt(mb));
        CHECK(rb <= 0.5, "spp %d with ZT_FLAG_BLUE_NOISE: low-frequency ratio %.3f, wanted <= 0.5",
              spps[k], rb);
        CHECK(sqrt(mb) <= 1.05 * sqrt(mw),
              "spp %d: RMSE with the flag %.5g, without %.5g: wanted at most 1.05x", spps[k],
              sqrt(mb), sqrt(mw));
    }
    return check_report("test_blue_noise");
}
