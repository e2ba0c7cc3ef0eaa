#!/usr/bin/env python3
"""bench/bench_python.py - the Python bindings against scipy.stats.qmc, in
one process, with numpy present (the fair case: both sides return numpy
arrays).

  python3 bench/bench_python.py [--quick] [--csv FILE] [--reps N] [--lib PATH]

Comparisons (one CSV row each; times in seconds, medians over the
repetitions, ratio = zerotwo median / baseline median; target <= 0.5):

  sobol02_owen_2^m   zerotwo.sobol02_owen(2^m, seed)
                     vs scipy.stats.qmc.Sobol(d=2, scramble=True).random_base2(m)
  sobol02_2^m        zerotwo.sobol02(2^m, sx, sy) vs the same scipy call
  pixel_64spp_4d     per pixel: one Sampler(spp=64) reused, start_pixel +
                     pixel_2d(0) + pixel_2d(1) (64 samples x 4 dimensions)
                     vs a new Sobol(d=4, scramble=True) engine per pixel,
                     .random_base2(6); time per pixel
  pixel_64spp_4d_per_call  the same pixels through per-sample calls
                     (get_2d twice per sample, a Python loop): what a
                     renderer written in Python pays; time per pixel

The two sides of a comparison are timed alternately, one repetition each
in turn, so that a change in the machine's load hits both alike.

Neither side uses BLAS (scipy's Sobol is Cython, single-threaded), so
OPENBLAS_NUM_THREADS / OMP_NUM_THREADS do not matter; the header prints
them.  --quick: 3 repetitions, 2^16 points, 32 pixels (for CI: no timing
is asserted).  Not a test: nothing here fails on speed.
"""
import argparse
import csv
import gc
import os
import platform
import statistics
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
COLUMNS = ["benchmark", "zerotwo_median_s", "zerotwo_min_s", "zerotwo_max_s",
           "baseline_median_s", "baseline_min_s", "baseline_max_s", "ratio"]


def measure(zt_fn, base_fn, reps, per=1):
    """`reps` timings each of zt_fn() and base_fn(), interleaved (so that
    a change in the machine's load hits both sides alike), after one
    warm-up call of each, each divided by `per`; the garbage collector is
    off while timing, as in timeit."""
    zt_fn()
    base_fn()
    zt, base = [], []
    was = gc.isenabled()
    gc.disable()
    try:
        for _ in range(reps):
            for fn, out in ((zt_fn, zt), (base_fn, base)):
                t0 = time.perf_counter()
                fn()
                out.append((time.perf_counter() - t0) / per)
    finally:
        if was:
            gc.enable()
    return zt, base


def row(name, times):
    zt, base = times
    zm, bm = statistics.median(zt), statistics.median(base)
    return {"benchmark": name,
            "zerotwo_median_s": zm, "zerotwo_min_s": min(zt), "zerotwo_max_s": max(zt),
            "baseline_median_s": bm, "baseline_min_s": min(base), "baseline_max_s": max(base),
            "ratio": zm / bm}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--csv", metavar="FILE", help="write one row per comparison")
    ap.add_argument("--quick", action="store_true", help="3 repetitions, small sizes (CI)")
    ap.add_argument("--reps", type=int, help="repetitions (default 11, quick 3)")
    ap.add_argument("--lib", metavar="PATH", help="libzerotwo to load (sets ZEROTWO_LIBRARY)")
    args = ap.parse_args()
    if args.lib:
        os.environ["ZEROTWO_LIBRARY"] = args.lib
    if os.environ.get("ZEROTWO_TEST_INSTALLED") != "1":
        sys.path.insert(0, os.path.join(ROOT, "bindings", "python"))

    import numpy as np
    import scipy
    from scipy.stats import qmc
    import zerotwo

    reps = args.reps or (3 if args.quick else 11)
    if not args.quick and reps < 7:
        ap.error("--reps: at least 7 outside --quick (medians over >= 7 runs)")
    m = 16 if args.quick else 20
    n = 1 << m
    pixels = 32 if args.quick else 256
    spp = 64

    print("zerotwo %s (%s), numpy %s, scipy %s, Python %s, %s"
          % (zerotwo.version(), zerotwo.library_path, np.__version__, scipy.__version__,
             platform.python_version(), platform.machine()))
    print("OPENBLAS_NUM_THREADS=%s OMP_NUM_THREADS=%s (no BLAS on either side)"
          % (os.environ.get("OPENBLAS_NUM_THREADS", "unset"),
             os.environ.get("OMP_NUM_THREADS", "unset")))
    print("%d repetitions; n = 2^%d; %d pixels of %d samples" % (reps, m, pixels, spp))

    # The calls are checked once, so that nothing below times an error.
    a = zerotwo.sobol02_owen(n, 7)
    b = qmc.Sobol(d=2, scramble=True, seed=7).random_base2(m)
    assert a.shape == b.shape == (n, 2) and a.dtype == np.float32
    assert ((a >= 0) & (a < 1)).all()

    rows = []
    base_seed = [0]

    def scipy_2d():
        base_seed[0] += 1
        return qmc.Sobol(d=2, scramble=True, seed=base_seed[0]).random_base2(m)

    owen_seed = [0]

    def zt_owen():
        owen_seed[0] += 1
        return zerotwo.sobol02_owen(n, owen_seed[0])

    rows.append(row("sobol02_owen_2^%d" % m, measure(zt_owen, scipy_2d, reps)))
    rows.append(row("sobol02_2^%d" % m, measure(
        lambda: zerotwo.sobol02(n, 0x9E3779B9, 0x7F4A7C15), scipy_2d, reps)))

    sampler = zerotwo.Sampler(spp=spp, seed=1)

    def zt_pixels():
        for k in range(pixels):
            sampler.start_pixel(k % 16, k // 16)
            sampler.pixel_2d(0)
            sampler.pixel_2d(1)

    def zt_pixels_per_call():
        s = sampler
        for k in range(pixels):
            s.start_pixel(k % 16, k // 16)
            s.set_sample_number(0)
            while True:
                s.get_2d()
                s.get_2d()
                if not s.start_next_sample():
                    break

    def scipy_pixels():
        for k in range(pixels):
            qmc.Sobol(d=4, scramble=True, seed=k).random_base2(6)

    rows.append(row("pixel_%dspp_4d" % spp, measure(zt_pixels, scipy_pixels, reps, pixels)))
    rows.append(row("pixel_%dspp_4d_per_call" % spp,
                    measure(zt_pixels_per_call, scipy_pixels, reps, pixels)))
    sampler.close()

    print()
    print("%-26s %14s %14s %8s" % ("benchmark (median)", "zerotwo", "scipy", "ratio"))
    for r in rows:
        print("%-26s %12.3f ms %12.3f ms %8.3f" % (r["benchmark"], r["zerotwo_median_s"] * 1e3,
                                                 r["baseline_median_s"] * 1e3, r["ratio"]))
    print("(pixel rows: time per pixel; target ratio <= 0.5)")

    if args.csv:
        d = os.path.dirname(os.path.abspath(args.csv))
        os.makedirs(d, exist_ok=True)
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=COLUMNS)
            w.writeheader()
            for r in rows:
                w.writerow({k: ("%.9g" % v if isinstance(v, float) else v) for k, v in r.items()})
        print("wrote %s" % args.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
