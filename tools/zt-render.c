/*
 * zt-render - render the demo scene with one sampler and measure its
 * error against the exact reference.  See zt-render(1).
 */
#define _POSIX_C_SOURCE 200112L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <zerotwo.h>

#include "cli.h"
#include "imageio.h"
#include "render.h"
#include "scene.h"

static const char *prog = "zt-render";

static void usage(FILE *f)
{
    fprintf(f,
"usage: zt-render [options]\n"
"Render the demo scene (a diffuse plane, one square area light, a square\n"
"occluder: soft shadows) and compare it with the exact reference.\n"
"\n"
"  --sampler NAME        pixel-owen (default), pixel-xor, pbrt3, random,\n"
"                        stratified\n"
"  --spp N               camera samples per pixel, 1..1048576 (default 64;\n"
"                        the zt samplers round up to a power of two)\n"
"  --light-samples N     light samples per camera sample, 1..1024\n"
"                        (default 4; the zt samplers round up to a power\n"
"                        of two)\n"
"  --size WxH            image size in pixels (default 256x192)\n"
"  --seed N              randomisation, 0..2^64-1 (default 1)\n"
"  --no-shuffle          zt samplers only: ZT_FLAG_NO_SHUFFLE (pixel and\n"
"                        light samples correlated: the artifact)\n"
"  --output PREFIX       write PREFIX.exr, PREFIX.png, PREFIX-error.png\n"
"                        (default zt-render)\n"
"  --error-range R       error preview: -R blue .. 0 white .. +R red\n"
"                        (default 0.02)\n"
"  --reference FILE      take the reference from the 'reference' channel\n"
"                        of an EXR this tool wrote at the same size\n"
"                        (skips the quadrature)\n"
"  --quiet               no progress messages on stderr\n"
"  --help                this text\n"
"\n"
"Prints one line: sampler, spp, light samples, RMSE, relative RMSE\n"
"(RMSE / mean reference), wall time of the render, ns per camera sample.\n");
}

static int bad(const char *fmt, const char *a, const char *b)
{
    fprintf(stderr, "%s: ", prog);
    fprintf(stderr, fmt, a, b);
    fprintf(stderr, "\n%s: try '%s --help'\n", prog, prog);
    return 2;
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    const char *sampler = "pixel-owen", *prefix = "zt-render", *ref_path = NULL;
    long spp = 64, light = 4, width = 256, height = 192;
    uint64_t seed = 1;
    int no_shuffle = 0, quiet = 0, kind, i, espp;
    double error_range = 0.02;
    zt_scene sc;
    float *est = NULL, *ref = NULL, *errimg = NULL;
    unsigned char *rgb = NULL;
    char msg[512], path[4096];
    double t0, wall, se = 0.0, sum_ref = 0.0, rmse, rel, refmax = 0.0;
    size_t np, k;
    int rc = 1;

    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *val = NULL;
        char name[64];
        const char *eq = strchr(a, '=');
        size_t len = eq ? (size_t)(eq - a) : strlen(a);
        if (strncmp(a, "--", 2) != 0 || len >= sizeof name)
            return bad("unknown argument '%s'%s", a, "");
        memcpy(name, a, len);
        name[len] = '\0';
        if (strcmp(name, "--help") == 0 || strcmp(name, "--no-shuffle") == 0 ||
            strcmp(name, "--quiet") == 0) {
            if (eq)
                return bad("option %s takes no value%s", name, "");
            if (name[2] == 'h') {
                usage(stdout);
                return 0;
            }
            if (name[2] == 'n')
                no_shuffle = 1;
            else
                quiet = 1;
            continue;
        }
        if (strcmp(name, "--sampler") != 0 && strcmp(name, "--spp") != 0 &&
            strcmp(name, "--light-samples") != 0 && strcmp(name, "--size") != 0 &&
            strcmp(name, "--seed") != 0 && strcmp(name, "--output") != 0 &&
            strcmp(name, "--error-range") != 0 && strcmp(name, "--reference") != 0)
            return bad("unknown option '%s'%s", name, "");
        if (eq)
            val = eq + 1;
        else if (i + 1 < argc)
            val = argv[++i];
        else
            return bad("option %s needs a value%s", name, "");
        if (strcmp(name, "--sampler") == 0) {
            sampler = val;
        } else if (strcmp(name, "--spp") == 0) {
            if (!parse_long(val, 1, 1L << 20, &spp))
                return bad("--spp wants an integer in 1..1048576, not '%s'%s", val, "");
        } else if (strcmp(name, "--light-samples") == 0) {
            if (!parse_long(val, 1, 1024, &light))
                return bad("--light-samples wants an integer in 1..1024, not '%s'%s", val, "");
        } else if (strcmp(name, "--size") == 0) {
            char *x, *end;
            width = strtol(val, &x, 10);
            if (x == val || (*x != 'x' && *x != 'X'))
                return bad("--size wants WxH (e.g. 256x192), not '%s'%s", val, "");
            height = strtol(x + 1, &end, 10);
            if (end == x + 1 || *end != '\0' || width < 1 || height < 1 ||
                width > 16384 || height > 16384)
                return bad("--size wants WxH with 1 <= W, H <= 16384, not '%s'%s", val, "");
        } else if (strcmp(name, "--seed") == 0) {
            if (!parse_u64(val, &seed))
                return bad("--seed wants an integer in 0..2^64-1, not '%s'%s", val, "");
        } else if (strcmp(name, "--output") == 0) {
            if (*val == '\0')
                return bad("--output wants a non-empty prefix%s%s", "", "");
            prefix = val;
        } else if (strcmp(name, "--error-range") == 0) {
            char *end;
            error_range = strtod(val, &end);
            if (end == val || *end != '\0' || !(error_range > 0.0) ||
                !(error_range < 1e30))
                return bad("--error-range wants a positive number, not '%s'%s", val, "");
        } else if (strcmp(name, "--reference") == 0) {
            ref_path = val;
        } else {
            return bad("unknown option '%s'%s", name, "");
        }
    }
    kind = sampler_kind_parse(sampler);
    if (kind < 0)
        return bad("unknown sampler '%s' (pixel-owen, pixel-xor, pbrt3, "
                   "random, stratified)%s", sampler, "");
    if (no_shuffle && !render_supports_no_shuffle(kind))
        return bad("--no-shuffle is meaningless for the '%s' sampler: it "
                   "turns off the zt samplers' decorrelation (pixel-owen, "
                   "pixel-xor, pbrt3)%s", sampler, "");
    if (strlen(prefix) > sizeof path - 16)
        return bad("--output prefix too long%s%s", "", "");

    espp = render_effective_spp(kind, (int)spp);
    if (espp != spp && !quiet)
        fprintf(stderr, "%s: %s: spp %ld rounded up to %d\n", prog, sampler, spp, espp);
    if (kind <= SAMPLER_PBRT3 && !quiet &&
        zt_round_count(NULL, (int32_t)light) != light)
        fprintf(stderr, "%s: %s: light samples %ld rounded up to %d\n", prog,
                sampler, light, (int)zt_round_count(NULL, (int32_t)light));

    scene_default(&sc, (int)width, (int)height);
    np = (size_t)width * (size_t)height;
    est = malloc(np * sizeof(float));
    errimg = malloc(np * sizeof(float));
    rgb = malloc(np * 3u);
    if (est == NULL || errimg == NULL || rgb == NULL) {
        fprintf(stderr, "%s: out of memory\n", prog);
        goto done;
    }
    if (ref_path != NULL) {
        int rw, rh;
        if (exr_read_float(ref_path, "reference", &ref, &rw, &rh, msg, sizeof msg)) {
            fprintf(stderr, "%s: %s\n", prog, msg);
            goto done;
        }
        if (rw != width || rh != height) {
            fprintf(stderr, "%s: %s is %dx%d, not %ldx%ld\n", prog, ref_path,
                    rw, rh, width, height);
            goto done;
        }
    } else {
        ref = malloc(np * sizeof(float));
        if (ref == NULL) {
            fprintf(stderr, "%s: out of memory\n", prog);
            goto done;
        }
        if (!quiet)
            fprintf(stderr, "%s: computing the exact reference (%ldx%ld)\n",
                    prog, width, height);
        for (k = 0; k < np; k++)
            ref[k] = (float)scene_pixel_reference(&sc, (int)(k % (size_t)width),
                                                  (int)(k / (size_t)width));
    }

    t0 = now_seconds();
    if (render_image(&sc, kind, (int)spp, (int)light, seed, no_shuffle, est)) {
        fprintf(stderr, "%s: rendering with %s failed\n", prog, sampler);
        goto done;
    }
    wall = now_seconds() - t0;

    for (k = 0; k < np; k++) {
        double d = (double)est[k] - (double)ref[k];
        errimg[k] = (float)d;
        se += d * d;
        sum_ref += ref[k];
        if (ref[k] > refmax)
            refmax = ref[k];
    }
    rmse = sqrt(se / (double)np);
    rel = sum_ref > 0.0 ? rmse / (sum_ref / (double)np) : 0.0;

    {
        const char *names[3] = {"estimate", "reference", "error"};
        const float *data[3];
        data[0] = est;
        data[1] = ref;
        data[2] = errimg;
        snprintf(path, sizeof path, "%s.exr", prefix);
        if (exr_write_float(path, (int)width, (int)height, 3, names, data, msg, sizeof msg)) {
            fprintf(stderr, "%s: %s\n", prog, msg);
            goto done;
        }
    }
    /* preview: the reference's maximum maps to white, then sRGB */
    for (k = 0; k < np; k++) {
        unsigned char c = srgb_encode(refmax > 0.0 ? est[k] / refmax : 0.0);
        rgb[3 * k] = rgb[3 * k + 1] = rgb[3 * k + 2] = c;
    }
    snprintf(path, sizeof path, "%s.png", prefix);
    if (png_write_rgb(path, (int)width, (int)height, rgb, msg, sizeof msg)) {
        fprintf(stderr, "%s: %s\n", prog, msg);
        goto done;
    }
    for (k = 0; k < np; k++)
        diverging_rgb(errimg[k] / error_range, rgb + 3 * k);
    snprintf(path, sizeof path, "%s-error.png", prefix);
    if (png_write_rgb(path, (int)width, (int)height, rgb, msg, sizeof msg)) {
        fprintf(stderr, "%s: %s\n", prog, msg);
        goto done;
    }

    printf("sampler=%s%s spp=%d light_samples=%d size=%ldx%ld seed=%llu "
           "rmse=%.6g rel_rmse=%.6g time=%.3fs ns_per_sample=%.1f\n",
           sampler, no_shuffle ? "+no-shuffle" : "", espp,
           kind <= SAMPLER_PBRT3 ? (int)zt_round_count(NULL, (int32_t)light) : (int)light,
           width, height, (unsigned long long)seed, rmse, rel, wall,
           1e9 * wall / ((double)np * (double)espp));
    rc = 0;
done:
    free(est);
    free(ref);
    free(errimg);
    free(rgb);
    return rc;
}
