/*
 * test_spectrum.c - tools/spectrum.c: the FFT against a direct DFT at
 * sizes that are and are not powers of two, Parseval, the exact ratio of
 * a single cosine, and the low-frequency ratio of white noise (about 1),
 * of a low-pass and of a high-pass signal (on the expected side of 1).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "../../tests/check.h"
#include "../spectrum.h"

#define PI 3.14159265358979323846

static uint64_t rng_state;

static uint64_t next_u64(void)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

static double uniform(void) /* (0, 1) */
{
    return ((double)(next_u64() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

static double gaussian(void)
{
    return sqrt(-2.0 * log(uniform())) * cos(2.0 * PI * uniform());
}

/* P by the definition, O((w h)^2) */
static void direct_power(const float *img, int w, int h, double *power)
{
    int kx, ky, x, y;
    for (ky = 0; ky < h; ky++)
        for (kx = 0; kx < w; kx++) {
            double re = 0.0, im = 0.0;
            for (y = 0; y < h; y++)
                for (x = 0; x < w; x++) {
                    /* reduce the phase exactly before the sine */
                    long long px = ((long long)kx * x) % w, py = ((long long)ky * y) % h;
                    double a = -2.0 * PI * ((double)px / w + (double)py / h);
                    re += img[y * w + x] * cos(a);
                    im += img[y * w + x] * sin(a);
                }
            power[ky * w + kx] = (re * re + im * im) / ((double)w * h);
        }
}

static void test_against_direct(void)
{
    static const int sizes[][2] = {{1, 1}, {1, 7}, {8, 1}, {8, 8}, {12, 7},
                                   {17, 5}, {30, 22}, {3, 64}, {48, 33}};
    size_t t;
    for (t = 0; t < sizeof sizes / sizeof sizes[0]; t++) {
        int w = sizes[t][0], h = sizes[t][1], i;
        float *img = malloc(sizeof(float) * w * h);
        double *a = malloc(sizeof(double) * w * h), *b = malloc(sizeof(double) * w * h);
        double maxp = 0.0, maxd = 0.0, sum_e2 = 0.0, sum_p = 0.0;
        rng_state = 1000 + t;
        for (i = 0; i < w * h; i++) {
            img[i] = (float)(uniform() - 0.3);
            sum_e2 += (double)img[i] * img[i];
        }
        CHECK(spectrum_power(img, w, h, a) == 0, "%dx%d: spectrum computed", w, h);
        direct_power(img, w, h, b);
        for (i = 0; i < w * h; i++) {
            if (b[i] > maxp)
                maxp = b[i];
            if (fabs(a[i] - b[i]) > maxd)
                maxd = fabs(a[i] - b[i]);
            sum_p += a[i];
        }
        CHECK(maxd <= 1e-10 * maxp, "%dx%d: FFT = direct DFT to 1e-10 of the peak (diff %g, peak %g)",
              w, h, maxd, maxp);
        /* Parseval: sum P = sum |F|^2 / (w h) = sum e^2 */
        CHECK(fabs(sum_p - sum_e2) <= 1e-10 * sum_e2, "%dx%d: Parseval (%.15g vs %.15g)",
              w, h, sum_p, sum_e2);
        free(img);
        free(a);
        free(b);
    }
}

static void test_rho(void)
{
    CHECK(spectrum_rho(0, 0, 128, 96) == 0.0, "DC has rho 0");
    CHECK(spectrum_rho(64, 0, 128, 96) == 1.0, "kx = w/2 is Nyquist");
    CHECK(spectrum_rho(0, 48, 128, 96) == 1.0, "ky = h/2 is Nyquist (another bin spacing, same Nyquist)");
    CHECK(spectrum_rho(127, 0, 128, 96) == spectrum_rho(1, 0, 128, 96), "kx = w-1 is the frequency -1/w");
    CHECK(fabs(spectrum_rho(64, 48, 128, 96) - sqrt(2.0)) < 1e-15, "the corner is sqrt 2");
}

/* one cosine at bin (kx, ky): all its power in (kx, ky) and its mirror, so
   the ratio is exactly (number of bins but DC) / (number of low bins) when
   the bin is low, and 0 when it is not */
static double cosine_ratio(int w, int h, int kx, int ky)
{
    float *img = malloc(sizeof(float) * w * h);
    int x, y;
    double r;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++)
            img[y * w + x] = (float)cos(2.0 * PI * ((double)((long)kx * x % w) / w +
                                                    (double)((long)ky * y % h) / h));
    r = spectrum_image_low_freq_ratio(img, w, h);
    free(img);
    return r;
}

static void test_cosines(void)
{
    int w = 128, h = 96, x, y;
    long nlow = 0, nall = w * h - 1;
    double r;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            double fx = (x <= w / 2 ? x : x - w) / (double)w;
            double fy = (y <= h / 2 ? y : y - h) / (double)h;
            if ((x || y) && fx * fx + fy * fy < 1.0 / 64.0)
                nlow++;
        }
    r = cosine_ratio(w, h, 3, 2);
    CHECK(fabs(r - (double)nall / nlow) < 1e-9 * ((double)nall / nlow),
          "a low cosine: ratio %.12g, wanted %ld / %ld", r, nall, nlow);
    /* the image is float: its rounding (2^-24 of 1) leaks about 1e-16 of
       the power into the other bins */
    r = cosine_ratio(w, h, 40, 30);
    CHECK(r >= 0.0 && r < 1e-12, "a high cosine: ratio %g, wanted 0", r);
    /* rho exactly 1/4 (kx = w/8) is not below a quarter of Nyquist */
    r = cosine_ratio(w, h, 16, 0);
    CHECK(r >= 0.0 && r < 1e-12, "a cosine at rho = 1/4 exactly counts as high: %g", r);
    r = cosine_ratio(w, h, 15, 0);
    CHECK(r > 1.0, "a cosine at rho just below 1/4 counts as low: %g", r);
}

/* white noise: the low-frequency bins' mean power against all bins'.  At
   256x192 about 2400 bins have rho < 1/4, in mirror pairs, so about 1200
   independent exponential powers: the ratio's standard deviation is about
   1/sqrt(1200) = 0.029; the tolerance 0.15 is 5 of them.  Uniform noise
   at 128x96 (about 300 independent low bins, sd 0.058): tolerance 0.25. */
static void test_white(void)
{
    int w = 256, h = 192, i;
    float *img = malloc(sizeof(float) * w * h);
    double r;
    rng_state = 42;
    for (i = 0; i < w * h; i++)
        img[i] = (float)(0.01 * gaussian());
    r = spectrum_image_low_freq_ratio(img, w, h);
    CHECK(fabs(r - 1.0) <= 0.15, "Gaussian white noise 256x192: ratio %g, wanted 1 +- 0.15", r);
    for (i = 0; i < 128 * 96; i++)
        img[i] = (float)(uniform() - 0.5);
    r = spectrum_image_low_freq_ratio(img, 128, 96);
    CHECK(fabs(r - 1.0) <= 0.25, "uniform white noise 128x96: ratio %g, wanted 1 +- 0.25", r);
    free(img);
}

/* Low pass: the 5x5 box mean of white noise (cyclic): its response is
   about 1 below rho = 1/4 and its mean square over all frequencies 1/25,
   so the ratio is large (14 with this seed); wanted > 4.  High pass: the
   cyclic x-difference n(x) - n(x-1), response 4 sin^2(pi fx): mean over
   all frequencies 2, over the disk rho < 1/4 about pi^2 / 64 = 0.15, a
   ratio near 0.077 (0.075 with this seed); wanted < 0.2. */
static void test_low_high(void)
{
    int w = 128, h = 96, x, y, dx, dy;
    float *n = malloc(sizeof(float) * w * h), *e = malloc(sizeof(float) * w * h);
    double r;
    rng_state = 7;
    for (x = 0; x < w * h; x++)
        n[x] = (float)gaussian();
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            double s = 0.0;
            for (dy = -2; dy <= 2; dy++)
                for (dx = -2; dx <= 2; dx++)
                    s += n[((y + dy + h) % h) * w + (x + dx + w) % w];
            e[y * w + x] = (float)(s / 25.0);
        }
    r = spectrum_image_low_freq_ratio(e, w, h);
    CHECK(r > 4.0, "low-pass (5x5 box) noise: ratio %g, wanted > 4", r);
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++)
            e[y * w + x] = n[y * w + x] - n[y * w + (x + w - 1) % w];
    r = spectrum_image_low_freq_ratio(e, w, h);
    CHECK(r < 0.2, "high-pass (x difference) noise: ratio %g, wanted < 0.2", r);
    free(n);
    free(e);
}

static void test_radial_and_edges(void)
{
    int w = 64, h = 48, b, x, y, nb = 16;
    float *img = malloc(sizeof(float) * w * h);
    double *p = malloc(sizeof(double) * w * h), mean[16];
    long count[16], total = 0, inside = 0;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++)
            img[y * w + x] = (float)cos(2.0 * PI * (5.0 * x / w));
    CHECK(spectrum_power(img, w, h, p) == 0, "spectrum computed");
    CHECK(spectrum_radial(p, w, h, nb, mean, count) == 0, "radial average computed");
    for (b = 0; b < nb; b++)
        total += count[b];
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++)
            if ((x || y) && spectrum_rho(x, y, w, h) < 1.0)
                inside++;
    CHECK(total == inside, "the bins hold every non-DC bin with rho < 1 (%ld vs %ld)", total, inside);
    /* the cosine's bins: rho = (5/64) / 0.5 = 0.156, radial bin 2 of 16;
       the float image's rounding leaks about 1e-16 of its power */
    for (b = 0; b < nb; b++)
        CHECK(b == 2 ? mean[b] > 1.0 : mean[b] < 1e-12, "radial bin %d: %g", b, mean[b]);
    CHECK(spectrum_radial(p, w, h, 0, mean, count) != 0, "0 bins refused");
    for (x = 0; x < 64; x++)
        img[x] = 0.5f;
    CHECK(isnan(spectrum_image_low_freq_ratio(img, 8, 8)), "8x8: no bin below a quarter of Nyquist: NaN");
    CHECK(isnan(spectrum_image_low_freq_ratio(img, 16, 4)), "a constant image: NaN");
    CHECK(spectrum_power(img, 0, 4, p) != 0 && spectrum_power(NULL, 4, 4, p) != 0,
          "bad arguments refused");
    free(img);
    free(p);
}

int main(void)
{
    test_against_direct();
    test_rho();
    test_cosines();
    test_white();
    test_low_high();
    test_radial_and_edges();
    return check_report("test_spectrum");
}
