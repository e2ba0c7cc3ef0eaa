/*
 * test_imageio.c - the EXR written with OpenEXR's C core API and read
 * back with it, bit for bit; the PNG written and read back with libpng;
 * OpenEXR's own messages kept out of stderr (one line from the tool).  Files go to the directory given as
 * argv[1] (default: the current one).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../tests/check.h"
#include "../imageio.h"

static char dir[2048] = ".";

static void path_of(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", dir, name);
}

static void test_exr(void)
{
    /* 37 x 23: not a multiple of ZIP's 16-line chunks */
    enum { w = 37, h = 23 };
    static float a[w * h], b[w * h], c[w * h];
    const char *names[3] = {"estimate", "reference", "error"};
    const float *data[3];
    float *got = NULL;
    char err[512], path[4096];
    int i, k, gw = 0, gh = 0;

    for (i = 0; i < w * h; i++) {
        a[i] = (float)(i % w) / w + 1e-3f * (float)(i / w);
        b[i] = (float)sin(0.1 * i) * 1e5f;
        c[i] = (i % 7 == 0) ? -0.0f : (float)(i - 400) * 1e-30f;
    }
    data[0] = a;
    data[1] = b;
    data[2] = c;
    path_of(path, sizeof path, "test_imageio.exr");
    CHECK(exr_write_float(path, w, h, 3, names, data, err, sizeof err) == 0, "EXR written: %s", err);
    for (k = 0; k < 3; k++) {
        CHECK(exr_read_float(path, names[k], &got, &gw, &gh, err, sizeof err) == 0,
              "channel %s read back: %s", names[k], err);
        if (got == NULL)
            continue;
        CHECK(gw == w && gh == h, "size %dx%d, wanted %dx%d", gw, gh, w, h);
        CHECK(memcmp(got, data[k], sizeof(float) * w * h) == 0, "channel %s: same bits", names[k]);
        free(got);
        got = NULL;
    }
    CHECK(exr_read_float(path, "nope", &got, &gw, &gh, err, sizeof err) != 0 &&
              strstr(err, "no channel named nope") != NULL,
          "a missing channel is an error naming it (%s)", err);
    path_of(path, sizeof path, "no-such-dir/x.exr");
    CHECK(exr_write_float(path, w, h, 3, names, data, err, sizeof err) != 0,
          "writing into a missing directory fails");
    CHECK(exr_read_float(path, "estimate", &got, &gw, &gh, err, sizeof err) != 0,
          "reading a missing file fails");
    CHECK(exr_write_float(path, 0, h, 3, names, data, err, sizeof err) != 0, "empty image refused");
}

static void test_png(void)
{
    enum { w = 5, h = 3 };
    unsigned char rgb[w * h * 3], *got = NULL;
    char err[512], path[4096];
    int i, gw = 0, gh = 0;
    for (i = 0; i < w * h * 3; i++)
        rgb[i] = (unsigned char)(i * 17 + 3);
    path_of(path, sizeof path, "test_imageio.png");
    CHECK(png_write_rgb(path, w, h, rgb, err, sizeof err) == 0, "PNG written: %s", err);
    CHECK(png_read_rgb(path, &got, &gw, &gh, err, sizeof err) == 0, "PNG read back: %s", err);
    if (got != NULL) {
        CHECK(gw == w && gh == h, "size %dx%d", gw, gh);
        CHECK(memcmp(got, rgb, sizeof rgb) == 0, "same bytes");
        free(got);
    }
    path_of(path, sizeof path, "no-such-dir/x.png");
    CHECK(png_write_rgb(path, w, h, rgb, err, sizeof err) != 0, "writing into a missing directory fails");
    CHECK(png_read_rgb(path, &got, &gw, &gh, err, sizeof err) != 0, "reading a missing file fails");
}

int main(int argc, char **argv)
{
    if (argc > 1)
        snprintf(dir, sizeof dir, "%s", argv[1]);
    test_exr();
    test_png();
    return check_report("test_imageio");
}
