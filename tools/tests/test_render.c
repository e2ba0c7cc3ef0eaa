/*
 * test_render.c - the five samplers: names, argument checks, determinism,
 * and the error ordering the demo shows, on a small image with fixed
 * seeds (so every number here is determined; the margins are what keeps
 * the checks meaningful if the library's scrambles change).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../tests/check.h"
#include "../render.h"

#define W 64
#define H 48

static double ref[W * H];

static double rmse(const float *e)
{
    double s = 0.0;
    int i;
    for (i = 0; i < W * H; i++)
        s += ((double)e[i] - ref[i]) * ((double)e[i] - ref[i]);
    return sqrt(s / (W * H));
}

/* RMSE averaged (in the square) over seeds 1..4 */
static double rmse4(const zt_scene *sc, int kind, int spp, int n, int no_shuffle, float *e)
{
    double s = 0.0;
    uint64_t seed;
    for (seed = 1; seed <= 4; seed++) {
        double r;
        CHECK(render_image(sc, kind, spp, n, seed, no_shuffle, e) == 0, "%s renders",
              sampler_kind_name(kind));
        r = rmse(e);
        s += r * r;
    }
    return sqrt(s / 4);
}

static void test_names(void)
{
    int k;
    for (k = 0; k < SAMPLER_COUNT; k++)
        CHECK(sampler_kind_parse(sampler_kind_name(k)) == k, "name of %d round-trips", k);
    CHECK(sampler_kind_parse("pixel") == -1, "unknown name: -1");
    CHECK(sampler_kind_parse(NULL) == -1, "NULL name: -1");
    CHECK(strcmp(sampler_kind_name(SAMPLER_COUNT), "unknown") == 0, "out of range: unknown");
    CHECK(render_effective_spp(SAMPLER_PIXEL_OWEN, 48) == 64, "zt samplers round 48 to 64");
    CHECK(render_effective_spp(SAMPLER_PBRT3, 64) == 64, "64 stays 64");
    CHECK(render_effective_spp(SAMPLER_STRATIFIED, 48) == 48, "baselines take 48 as is");
    CHECK(render_effective_spp(SAMPLER_RANDOM, 0) == -1, "spp 0: -1");
    CHECK(render_supports_no_shuffle(SAMPLER_PBRT3) && render_supports_no_shuffle(SAMPLER_PIXEL_XOR) &&
              !render_supports_no_shuffle(SAMPLER_RANDOM) && !render_supports_no_shuffle(SAMPLER_STRATIFIED),
          "no-shuffle: zt samplers only");
}

static void test_arguments(const zt_scene *sc, float *e)
{
    CHECK(render_image(sc, SAMPLER_RANDOM, 4, 1, 1, 1, e) != 0, "random refuses no_shuffle");
    CHECK(render_image(sc, SAMPLER_STRATIFIED, 4, 1, 1, 1, e) != 0, "stratified refuses no_shuffle");
    CHECK(render_image(sc, SAMPLER_PIXEL_OWEN, 0, 1, 1, 0, e) != 0, "spp 0 refused");
    CHECK(render_image(sc, SAMPLER_PIXEL_OWEN, 4, 0, 1, 0, e) != 0, "0 light samples refused");
    CHECK(render_image(sc, SAMPLER_COUNT, 4, 1, 1, 0, e) != 0, "unknown kind refused");
    CHECK(render_image(NULL, SAMPLER_RANDOM, 4, 1, 1, 0, e) != 0, "NULL scene refused");
    CHECK(render_image(sc, SAMPLER_RANDOM, 4, 1, 1, 0, NULL) != 0, "NULL image refused");
}

static void test_determinism(const zt_scene *sc)
{
    float *a = malloc(sizeof(float) * W * H), *b = malloc(sizeof(float) * W * H);
    int k;
    for (k = 0; k < SAMPLER_COUNT; k++) {
        CHECK(render_image(sc, k, 8, 3, 7, 0, a) == 0 && render_image(sc, k, 8, 3, 7, 0, b) == 0,
              "%s renders", sampler_kind_name(k));
        CHECK(memcmp(a, b, sizeof(float) * W * H) == 0, "%s: same seed, same bits",
              sampler_kind_name(k));
        CHECK(render_image(sc, k, 8, 3, 8, 0, b) == 0 && memcmp(a, b, sizeof(float) * W * H) != 0,
              "%s: another seed, another image", sampler_kind_name(k));
    }
    free(a);
    free(b);
}

static void test_errors(const zt_scene *sc, float *e)
{
    double r[SAMPLER_COUNT], ns_owen, ns_pbrt3, mean_e = 0.0, mean_r = 0.0;
    int k, i;
    for (k = 0; k < SAMPLER_COUNT; k++)
        r[k] = rmse4(sc, k, 64, 4, 0, e);
    ns_owen = rmse4(sc, SAMPLER_PIXEL_OWEN, 64, 4, 1, e);
    ns_pbrt3 = rmse4(sc, SAMPLER_PBRT3, 64, 4, 1, e);
    fprintf(stderr, "64 spp, 4 light samples, %dx%d, seeds 1-4: owen %.5g xor %.5g pbrt3 %.5g "
            "random %.5g stratified %.5g; no-shuffle owen %.5g pbrt3 %.5g\n", W, H,
            r[0], r[1], r[2], r[3], r[4], ns_owen, ns_pbrt3);
    /* At this small size a pixel's footprint is 4x the demo's, so the
       film/light interaction weighs more than in the demo: measured
       owen 0.41, xor 0.40, pbrt3 0.36, stratified 0.43 of random;
       checked: below 0.5 */
    CHECK(r[SAMPLER_PIXEL_OWEN] < 0.5 * r[SAMPLER_RANDOM], "owen well below random");
    CHECK(r[SAMPLER_PIXEL_XOR] < 0.5 * r[SAMPLER_RANDOM], "xor well below random");
    CHECK(r[SAMPLER_PBRT3] < 0.5 * r[SAMPLER_RANDOM], "pbrt3 well below random");
    CHECK(r[SAMPLER_STRATIFIED] < 0.5 * r[SAMPLER_RANDOM], "stratified below random");
    /* the artifact: measured x2.0 (owen) and x2.3 (pbrt3); checked: x1.3 */
    CHECK(ns_owen > 1.3 * r[SAMPLER_PIXEL_OWEN], "no-shuffle raises owen's error");
    CHECK(ns_pbrt3 > 1.3 * r[SAMPLER_PBRT3], "no-shuffle raises pbrt3's error");
    /* unbiased: the image means agree within 4 standard errors of the
       random image's mean (rmse / sqrt(pixels)) */
    CHECK(render_image(sc, SAMPLER_RANDOM, 64, 4, 11, 0, e) == 0, "random renders");
    for (i = 0; i < W * H; i++) {
        mean_e += e[i];
        mean_r += ref[i];
    }
    CHECK(fabs(mean_e - mean_r) / (W * H) < 4.0 * r[SAMPLER_RANDOM] / sqrt((double)W * H),
          "random's image mean %.8g, reference %.8g", mean_e / (W * H), mean_r / (W * H));
}

int main(void)
{
    zt_scene sc;
    float *e = malloc(sizeof(float) * W * H);
    int i;
    scene_default(&sc, W, H);
    for (i = 0; i < W * H; i++)
        ref[i] = scene_pixel_reference(&sc, i % W, i / W);
    test_names();
    test_arguments(&sc, e);
    test_determinism(&sc);
    test_errors(&sc, e);
    free(e);
    return check_report("test_render");
}
