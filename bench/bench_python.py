#!/usr/bin/env python3
"""bench/bench_python.py - the Python package against numpy and
scipy.stats.qmc, in one process, with numpy present (both sides return
numpy arrays).

  python3 bench/bench_python.py [--quick] [--csv FILE] [--reps N] [--lib PATH]

One CSV row per comparison; times in seconds, medians over the
repetitions; ratio = zerotwo median / baseline median (below 1: zerotwo
is faster); ratio_min / ratio_max: the range of the per-repetition
ratios, ratio_q1 / ratio_q2 / ratio_q3 their quartiles (bench/report.py
checks the target against the upper one); target: the ratio to stay under, empty for rows shown
for information.  Each row name says what is compared and the dtypes of the
two outputs (zerotwo's float32 against scipy's float64 is part of what is
timed: scipy has no float32 output).

  sobol02_owen_2^m_f32_vs_sobol_scrambled_f64              target 0.5
      zerotwo.sobol02_owen(2^m, seed): Owen-scrambled (0,2)-sequence
      vs qmc.Sobol(d=2, scramble=True, seed).random_base2(m)
  sobol02_xor_2^m_f32_vs_sobol_unscrambled_f64             target 0.5
      zerotwo.sobol02(2^m, sx, sy): XOR-shifted (random digit shift, no
      Owen scrambling) vs qmc.Sobol(d=2, scramble=False).random_base2(m)
  pixel_64spp_4d_f32_vs_engine_per_pixel_f64               target 0.5
      per pixel: one Sampler(spp=64) reused, start_pixel + pixel_2d(0) +
      pixel_2d(1) vs a new qmc.Sobol(d=4, scramble=True) per pixel,
      .random_base2(6) (a renderer's "one sampler per pixel"); per pixel
  pixel_64spp_4d_f32_vs_one_engine_split_f64               (info)
      the same zerotwo pixels vs the natural scipy code: ONE
      qmc.Sobol(d=4, scramble=True).random_base2(log2(64 * pixels)), split
      into pixels of 64 consecutive points (reshape); per pixel
  pixel_64spp_4d_python_loop_per_call                      (info)
      the zerotwo pixels through per-sample calls (get_2d twice per
      sample, a Python loop) vs the engine per pixel; per pixel
  image_256x256_16spp_4d_f32_vs_pcg64_f64                  target 3.0
      a whole image in ONE call: zerotwo.sample_2d(x, y, i, d) over
      256 x 256 pixels x 16 samples x 2D dimensions 0 and 1 (4 float
      dimensions) vs numpy.random.default_rng().random(the same number
      of floats) (PCG64, float64)
  image_256x256_16spp_4d_f32_vs_pcg64_f32                  (info)
      the same vs default_rng().random(n, dtype=numpy.float32)
  image_256x256_16spp_4d_f32_vs_one_engine_split_f64       (info)
      the same vs ONE qmc.Sobol(d=4, scramble=True).random_base2(20)
      (65536 pixels x 16 samples), split into pixels

The two sides of a comparison are timed alternately, one repetition each
in turn, so that a change in the machine's load hits both alike.  No BLAS
on either side.  --quick: 3 repetitions, small sizes (for CI: no timing
is asserted).  Not a test: nothing here fails on speed.  The header also
prints qmc.discrepancy of zerotwo.qmc.ZeroTwo beside scipy's Sobol.
"""
import argparse
import csv
import gc
import os
import platform
import statistics
import sys
import time
import warnings

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
COLUMNS = ["benchmark", "zerotwo_median_s", "zerotwo_min_s", "zerotwo_max_s",
           "baseline_median_s", "baseline_min_s", "baseline_max_s", "ratio",
           "ratio_min", "ratio_q1", "ratio_q2", "ratio_q3", "ratio_max", "target", "zerotwo_dtype", "baseline_dtype",
           "per", "baseline"]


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


def row(name, times, target, zt_dtype, base_dtype, per, baseline):
    zt, base = times
    zm, bm = statistics.median(zt), statistics.median(base)
    ratios = [a / b for a, b in zip(zt, base)]
    q = statistics.quantiles(ratios, n=4) if len(ratios) > 1 else ratios * 3
    return {"benchmark": name,
            "zerotwo_median_s": zm, "zerotwo_min_s": min(zt), "zerotwo_max_s": max(zt),
            "baseline_median_s": bm, "baseline_min_s": min(base), "baseline_max_s": max(base),
            "ratio": zm / bm, "ratio_min": min(ratios), "ratio_max": max(ratios),
            "ratio_q1": q[0], "ratio_q2": q[1], "ratio_q3": q[2],
            "target": target, "zerotwo_dtype": zt_dtype, "baseline_dtype": base_dtype,
            "per": per, "baseline": baseline}


def discrepancies(np, qmc, ZeroTwo, quick):
    """Mean qmc.discrepancy over seeds: zerotwo, scipy's scrambled Sobol,
    independent uniform points."""
    seeds = range(4 if quick else 16)
    n = 256 if quick else 1024
    lines = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for d in (2, 4, 8):
            zt = np.mean([qmc.discrepancy(ZeroTwo(d, seed=s).random(n)) for s in seeds])
            sb = np.mean([qmc.discrepancy(qmc.Sobol(d, scramble=True, seed=s).random(n))
                          for s in seeds])
            un = np.mean([qmc.discrepancy(np.random.default_rng(s).random((n, d)))
                          for s in seeds])
            lines.append("  d=%d n=%d: zerotwo %.3e, scipy Sobol %.3e, uniform %.3e"
                         % (d, n, zt, sb, un))
    return lines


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
    from zerotwo.qmc import ZeroTwo

    reps = args.reps or (3 if args.quick else 11)
    if not args.quick and reps < 7:
        ap.error("--reps: at least 7 outside --quick (medians over >= 7 runs)")
    m = 16 if args.quick else 20
    n = 1 << m
    pixels = 32 if args.quick else 256
    spp = 64
    side = 64 if args.quick else 256  # the image: side x side pixels, 16 spp
    img_spp = 16

    print("zerotwo %s (%s), numpy %s, scipy %s, Python %s, %s"
          % (zerotwo.version(), zerotwo.library_path, np.__version__, scipy.__version__,
             platform.python_version(), platform.machine()))
    print("OPENBLAS_NUM_THREADS=%s OMP_NUM_THREADS=%s (no BLAS on either side)"
          % (os.environ.get("OPENBLAS_NUM_THREADS", "unset"),
             os.environ.get("OMP_NUM_THREADS", "unset")))
    print("%d repetitions; n = 2^%d; %d pixels of %d samples; image %dx%d x %d spp"
          % (reps, m, pixels, spp, side, side, img_spp))
    print("qmc.discrepancy, means over seeds (lower is better):")
    for line in discrepancies(np, qmc, ZeroTwo, args.quick):
        print(line)

    # The calls are checked once, so that nothing below times an error.
    a = zerotwo.sobol02_owen(n, 7)
    b = qmc.Sobol(d=2, scramble=True, seed=7).random_base2(m)
    assert a.shape == b.shape == (n, 2) and a.dtype == np.float32 and b.dtype == np.float64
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

    rows.append(row("sobol02_owen_2^%d_f32_vs_sobol_scrambled_f64" % m,
                    measure(zt_owen, scipy_2d, reps), "0.5", "float32", "float64", "call",
                    "qmc.Sobol(d=2, scramble=True).random_base2(%d)" % m))
    rows.append(row("sobol02_xor_2^%d_f32_vs_sobol_unscrambled_f64" % m, measure(
        lambda: zerotwo.sobol02(n, 0x9E3779B9, 0x7F4A7C15),
        lambda: qmc.Sobol(d=2, scramble=False).random_base2(m), reps),
        "0.5", "float32", "float64", "call", "qmc.Sobol(d=2, scramble=False).random_base2(%d)" % m))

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
            while True:
                s.get_2d()
                s.get_2d()
                if not s.start_next_sample():
                    break

    def scipy_engine_per_pixel():
        for k in range(pixels):
            qmc.Sobol(d=4, scramble=True, seed=k).random_base2(6)

    log_total = (pixels * spp).bit_length() - 1
    split_seed = [0]

    def scipy_one_engine_split():
        split_seed[0] += 1
        pts = qmc.Sobol(d=4, scramble=True, seed=split_seed[0]).random_base2(log_total)
        return pts.reshape(pixels, spp, 4)

    rows.append(row("pixel_%dspp_4d_f32_vs_engine_per_pixel_f64" % spp,
                    measure(zt_pixels, scipy_engine_per_pixel, reps, pixels), "0.5",
                    "float32", "float64", "pixel",
                    "a new qmc.Sobol(d=4, scramble=True) per pixel, random_base2(6)"))
    rows.append(row("pixel_%dspp_4d_f32_vs_one_engine_split_f64" % spp,
                    measure(zt_pixels, scipy_one_engine_split, reps, pixels), "",
                    "float32", "float64", "pixel",
                    "one qmc.Sobol(d=4, scramble=True).random_base2(%d) split into pixels"
                    % log_total))
    rows.append(row("pixel_%dspp_4d_python_loop_per_call" % spp,
                    measure(zt_pixels_per_call, scipy_engine_per_pixel, reps, pixels), "",
                    "float (Python)", "float64", "pixel",
                    "a new qmc.Sobol(d=4, scramble=True) per pixel, random_base2(6)"))
    sampler.close()

    y, x, i = np.ogrid[0:side, 0:side, 0:img_spp]
    d = np.arange(2, dtype=np.int32)[:, None, None, None]  # 2D dimensions 0, 1
    floats = side * side * img_spp * 4
    img = zerotwo.sample_2d(x, y, i, d, seed=1)
    assert img.shape == (2, side, side, img_spp, 2) and img.dtype == np.float32
    assert img.size == floats
    rng = np.random.default_rng(1)
    img_seed = [0]

    def zt_image():
        img_seed[0] += 1
        return zerotwo.sample_2d(x, y, i, d, seed=img_seed[0])

    log_img = (side * side * img_spp).bit_length() - 1
    name = "image_%dx%d_%dspp_4d" % (side, side, img_spp)
    rows.append(row(name + "_f32_vs_pcg64_f64", measure(zt_image, lambda: rng.random(floats),
                                                        reps), "3.0", "float32", "float64",
                    "image", "numpy.random.default_rng().random(%d)" % floats))
    rows.append(row(name + "_f32_vs_pcg64_f32",
                    measure(zt_image, lambda: rng.random(floats, dtype=np.float32), reps),
                    "", "float32", "float32", "image",
                    "numpy.random.default_rng().random(%d, dtype=float32)" % floats))
    rows.append(row(name + "_f32_vs_one_engine_split_f64", measure(
        zt_image, lambda: qmc.Sobol(d=4, scramble=True, seed=img_seed[0]).random_base2(log_img)
        .reshape(side, side, img_spp, 4), reps), "", "float32", "float64", "image",
        "one qmc.Sobol(d=4, scramble=True).random_base2(%d) split into pixels" % log_img))

    print()
    print("%-52s %12s %12s %7s %7s" % ("benchmark (median; pixel rows: per pixel)", "zerotwo",
                                        "baseline", "ratio", "target"))
    for r in rows:
        print("%-52s %9.3f ms %9.3f ms %7.3f %7s" % (
            r["benchmark"], r["zerotwo_median_s"] * 1e3, r["baseline_median_s"] * 1e3,
            r["ratio"], r["target"] or "info"))
    print("(ratio = zerotwo / baseline; the row names give both dtypes)")

    if args.csv:
        dname = os.path.dirname(os.path.abspath(args.csv))
        os.makedirs(dname, exist_ok=True)
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=COLUMNS)
            w.writeheader()
            for r in rows:
                w.writerow({k: (("%.4g" if k.startswith("ratio") else "%.9g") % v
                                if isinstance(v, float) else v) for k, v in r.items()})
        print("wrote %s" % args.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
