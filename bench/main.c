/* main.c - zt-bench: the speed section and the error study.
 *
 *   zt-bench [--quick] [--only speed|error|workload] OUTDIR
 *
 * writes OUTDIR/speed.csv, OUTDIR/error.csv, OUTDIR/slopes.csv,
 * OUTDIR/equal_time.csv and OUTDIR/blue_noise.csv (equal_time.c); the
 * report (bench/report.py) turns them into report.md and the plot. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "bench.h"

/* A progress line on stderr with the wall time since the start: the
 * whole run takes minutes. */
static double wall0;

static double wall(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void progress(const char *what)
{
    fprintf(stderr, "zt-bench [%4.0fs] %s\n", wall() - wall0, what);
    fflush(stderr);
}
#include "equal_time.h"

static FILE *open_in(const char *dir, const char *name)
{
    char path[4096];
    FILE *f;
    if ((size_t)snprintf(path, sizeof path, "%s/%s", dir, name) >= sizeof path)
        return NULL;
    f = fopen(path, "w");
    if (!f)
        fprintf(stderr, "zt-bench: cannot write %s\n", path);
    return f;
}

int main(int argc, char **argv)
{
    bench_config cfg;
    const char *dir = NULL, *only = NULL;
    FILE *speed, *error, *slopes;
    int i, fail = 0;

    memset(&cfg, 0, sizeof cfg);
    for (i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--quick"))
            cfg.quick = 1;
        else if (!strcmp(argv[i], "--only") && i + 1 < argc)
            only = argv[++i];
        else if (argv[i][0] != '-' && !dir)
            dir = argv[i];
        else {
            fprintf(stderr, "usage: zt-bench [--quick] [--only speed|error|workload] OUTDIR\n");
            return 2;
        }
    }
    if (!dir) {
        fprintf(stderr, "usage: zt-bench [--quick] [--only speed|error|workload] OUTDIR\n");
        return 2;
    }
    cfg.speed_reps = cfg.quick ? 5 : 101;
    cfg.reps = cfg.quick ? 16 : 256;
    cfg.max_log2 = cfg.quick ? 10 : 14;
    cfg.scene_reps = cfg.quick ? 2 : 16;
    cfg.scene_max_log2 = cfg.quick ? 4 : 12;
    cfg.scene_w = cfg.quick ? 16 : 32;
    cfg.scene_h = cfg.quick ? 12 : 24;

    {
        FILE *meta = open_in(dir, "meta.txt");
        if (!meta)
            return 1;
        fprintf(meta, "clock=%s\nspeed_reps=%d\nreps=%d\nmax_n=%d\n"
                      "scene=%dx%d pixels, %d randomisations, spp up to %d, 1 light sample\n",
                bench_clock_name(), cfg.speed_reps, cfg.reps, 1 << cfg.max_log2,
                cfg.scene_w, cfg.scene_h, cfg.scene_reps, 1 << cfg.scene_max_log2);
        fclose(meta);
    }
    wall0 = wall();
    if (!only || !strcmp(only, "speed")) {
        if (!(speed = open_in(dir, "speed.csv")))
            return 1;
        progress("speed rows (every call against its baseline, interleaved)");
        fail |= bench_speed(&cfg, speed);
        fclose(speed);
    }
    if (!only || !strcmp(only, "error")) {
        if (!(error = open_in(dir, "error.csv")) || !(slopes = open_in(dir, "slopes.csv")))
            return 1;
        progress("error against N: (a) Gaussian, (b) disk, (c) the demo scene");
        fail |= bench_error(&cfg, error, slopes);
        fclose(error);
        fclose(slopes);
    }
    if (!only || !strcmp(only, "workload")) {
        progress("the demo scene: equal time (interleaved rounds), blue noise (seeds)");
        fail |= bench_workload(&cfg, dir);
    }
    progress("done");
    /* The sink keeps every timed result alive; print it so it is used. */
    fprintf(stderr, "zt-bench: checksum %.6g; clock: %s\n", (double)bench_sink,
            bench_clock_name());
    return fail;
}
