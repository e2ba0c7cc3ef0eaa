#!/usr/bin/env python3
"""bench/report.py - run every benchmark and write the speed-against-error
report: OUT/report.md, OUT/*.csv and OUT/error-vs-time.png; print the
report's tables.

    python3 bench/report.py --bin B/bench/zt-bench --out bench/out
        [--quick] [--lib B/libzerotwo.so] [--cc CC] [--cflags FLAGS]
        [--build make|meson] [--publish]

--quick runs small sizes (CI: it keeps the benchmark from rotting; no
timing is asserted).  --publish copies the report and the plot to
bench/report.md and bench/error-vs-time.png (the committed copies).
The exit status is 0 when every part ran (a missed target is reported,
not an error), 1 when a part failed.
"""
import argparse
import csv
import datetime
import os
import platform
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SAMPLERS = ["pixel-owen", "pixel-xor", "pbrt3", "random", "stratified"]
INTEGRANDS = [("gauss", "(a) Gaussian exp(-((x-0.37)^2+(y-0.61)^2)/0.1)"),
              ("disk", "(b) disk indicator, radius 0.4 at (0.5, 0.5)"),
              ("scene", "(c) demo scene of zt-render")]
PYTHON_TARGET = 0.5


def ensure_packages():
    """The report's own setup: matplotlib (and numpy, scipy for the Python
    benchmark) with pip when they are missing."""
    missing = []
    for mod in ("matplotlib", "numpy", "scipy"):
        try:
            __import__(mod)
        except ImportError:
            missing.append(mod)
    if missing:
        print("report: installing with pip: " + " ".join(missing), flush=True)
        subprocess.run([sys.executable, "-m", "pip", "install", "-q", "-r",
                        os.path.join(HERE, "requirements.txt")], check=True)
        print("report: installed: " + " ".join(missing), flush=True)
    else:
        print("report: Python packages present: matplotlib numpy scipy", flush=True)


def first_line(cmd):
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, check=False)
        return (out.stdout or out.stderr).strip().splitlines()[0]
    except (OSError, IndexError):
        return "unknown"


def machine():
    model = platform.processor() or "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return model, os.cpu_count() or 0


COMMIT = ""


def git_commit():
    if COMMIT:
        return COMMIT
    out = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short=12", "HEAD"],
                         capture_output=True, text=True)
    if out.returncode != 0:
        return "unknown (not a git tree; pass --commit)"
    rev = out.stdout.strip()
    dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--",
                            "lib", "include", "bench", "tools"],
                           capture_output=True, text=True).stdout.strip()
    return rev + (" (with uncommitted changes in lib/include/bench/tools)" if dirty else "")


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def fmt_s(v):
    v = float(v)
    if v >= 1.0:
        return "%.3f s" % v
    if v >= 1e-3:
        return "%.3f ms" % (v * 1e3)
    return "%.2f µs" % (v * 1e6)


def fmt_ns(v):
    v = float(v)
    if v < 1e3:
        return "%.2f ns" % v
    if v < 1e6:
        return "%.2f µs" % (v / 1e3)
    return "%.2f ms" % (v / 1e6)


def table(header, rows):
    out = ["| " + " | ".join(header) + " |",
           "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def speed_table(rows, quick):
    body = []
    for r in rows:
        target = r.get("target") or ""
        ratio = float(r["ratio"])
        met = ""
        if target:
            met = ("yes" if ratio <= float(target) else
                   "**no** (%.2fx the target)" % (ratio / float(target)))
            if quick:
                met += " (quick: not asserted)"
        spread = ("%s–%s" % (r["ratio_min"], r["ratio_max"])
                  if r.get("ratio_min") else "")
        per = ""
        if r.get("zerotwo_ns_per_unit"):
            per = "%s / %s per %s" % (fmt_ns(r["zerotwo_ns_per_unit"]),
                                      fmt_ns(r["baseline_ns_per_unit"]),
                                      r["unit"].replace("_", " "))
        body.append([r["benchmark"],
                     "%s [%s, %s]" % (fmt_s(r["zerotwo_median_s"]),
                                      fmt_s(r["zerotwo_min_s"]), fmt_s(r["zerotwo_max_s"])),
                     "%s [%s, %s]" % (fmt_s(r["baseline_median_s"]),
                                      fmt_s(r["baseline_min_s"]), fmt_s(r["baseline_max_s"])),
                     "%.3f" % ratio, spread, per,
                     ("<= " + target) if target else "(info)", met])
    return table(["benchmark", "zerotwo median [min, max]",
                  "baseline median [min, max]", "ratio", "per-run ratio min–max",
                  "zerotwo / baseline", "target", "met"], body)


def error_tables(err, slopes):
    by = {}
    for r in err:
        by.setdefault((r["integrand"], r["sampler"]), {})[int(r["n"])] = r
    sl = {(r["integrand"], r["sampler"]): r for r in slopes}
    out = []
    for key, title in INTEGRANDS:
        ns = sorted({n for (i, _), d in by.items() if i == key for n in d})
        if not ns:
            continue
        shown = [n for n in ns if n in (16, 256, 4096, 16384)] or ns[-1:]
        if ns[-1] not in shown:
            shown.append(ns[-1])
        reps = sl.get((key, "random"), {}).get("reps", "?")
        rows = []
        for s in SAMPLERS:
            d = by.get((key, s))
            if not d:
                continue
            f = sl[(key, s)]
            rows.append([s] + ["%.3e" % float(d[n]["rmse"]) if n in d else "" for n in shown]
                        + ["%.3f ± %.3f (boot %.3f)" % (float(f["slope"]), float(f["se"]),
                                                        float(f["boot_sd"])),
                           "%.1f" % float(d[ns[-1]]["ns_per_sample"]),
                           "%.1f" % float(d[ns[0]]["ns_per_sample"])])
        out.append("### %s\n\nRMSE over %s randomisations; slope of log RMSE on "
                   "log N over N = %d .. %d (least squares ± its standard error; "
                   "boot: standard deviation over 400 bootstrap resamplings of the "
                   "randomisations).\n\n" % (title, reps, ns[0], ns[-1])
                   + table(["sampler"] + ["RMSE N=%d" % n for n in shown]
                           + ["slope", "ns/sample N=%d" % ns[-1], "ns/sample N=%d" % ns[0]],
                           rows))
    return "\n\n".join(out)


def key_table(err, slopes, speed, py_rows, stamp, model, cores, commit):
    """The compact table the top README shows."""
    sl = {(r["integrand"], r["sampler"]): float(r["slope"]) for r in slopes}
    rm = {(r["integrand"], r["sampler"], int(r["n"])): r for r in err}
    ns = sorted({int(r["n"]) for r in err if r["integrand"] == "gauss"})
    n = 4096 if 4096 in ns else ns[-1]
    rows = []
    for s in SAMPLERS:
        def sv(i):
            return "%.2f" % sl[(i, s)] if (i, s) in sl else ""
        r = rm.get(("gauss", s, n))
        rows.append([s, sv("gauss"), sv("disk"), sv("scene"),
                     "%.2e" % float(r["rmse"]) if r else "",
                     "%.1f" % float(r["ns_per_sample"]) if r else ""])
    t1 = table(["sampler", "slope (a) Gaussian", "slope (b) disk", "slope (c) scene",
                "RMSE (a) N=%d" % n, "ns/sample (a) N=%d" % n], rows)
    srows = []
    for r in list(speed) + list(py_rows):
        if not r.get("target"):
            continue
        per = ("%s / %s per %s" % (fmt_ns(r["zerotwo_ns_per_unit"]),
                                   fmt_ns(r["baseline_ns_per_unit"]),
                                   r["unit"].replace("_", " "))
               if r.get("zerotwo_ns_per_unit") else "")
        srows.append([r["benchmark"], "%.2f" % float(r["ratio"]), "<= " + r["target"],
                      "yes" if float(r["ratio"]) <= float(r["target"]) else "no", per])
    t2 = table(["speed (zerotwo / baseline, medians)", "ratio", "target", "met",
                "zerotwo / baseline"], srows)
    return ("Measured %s on %s (%d cores), commit %s.\n\n%s\n\n%s\n"
            % (stamp, model, cores, commit, t1, t2))


def accuracy_targets(err, slopes):
    sl = {(r["integrand"], r["sampler"]): float(r["slope"]) for r in slopes}
    rm = {(r["integrand"], r["sampler"], int(r["n"])): float(r["rmse"]) for r in err}
    rows = []

    def slope_row(integrand, sampler, limit):
        v = sl.get((integrand, sampler))
        if v is not None:
            rows.append(["%s slope on %s" % (sampler, integrand), "<= %.2f" % limit,
                         "%.3f" % v, "yes" if v <= limit else "**no**"])

    slope_row("gauss", "pixel-owen", -1.3)
    slope_row("disk", "pixel-owen", -0.68)
    slope_row("gauss", "pixel-xor", -1.1)
    slope_row("gauss", "pbrt3", -1.1)
    ns = sorted(n for (i, s, n) in rm if i == "gauss" and s == "pixel-owen")
    if ns:
        n = 4096 if 4096 in ns else ns[-1]
        f = rm[("gauss", "random", n)] / rm[("gauss", "pixel-owen", n)]
        rows.append(["random / pixel-owen RMSE on gauss at N=%d%s" %
                     (n, "" if n == 4096 else " (quick run: largest N)"),
                     ">= 30", "%.1f" % f, "yes" if f >= 30 else "**no**"])
    return table(["target", "required", "measured", "met"], rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--out", default=os.path.join(HERE, "out"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--lib", default="")
    ap.add_argument("--cc", default="cc")
    ap.add_argument("--cflags", default="")
    ap.add_argument("--build", default="make")
    ap.add_argument("--libflags", default="")
    ap.add_argument("--commit", default="",
                    help="the commit to record when OUT is not built from a git tree")
    ap.add_argument("--publish", action="store_true")
    a = ap.parse_args()
    global COMMIT
    COMMIT = a.commit

    ensure_packages()
    os.makedirs(a.out, exist_ok=True)
    failed = []
    started = datetime.datetime.now(datetime.timezone.utc)
    t0 = time.time()
    cmd = [a.bin] + (["--quick"] if a.quick else []) + [a.out]
    print("report: " + " ".join(cmd), flush=True)
    if subprocess.run(cmd).returncode != 0:
        failed.append("zt-bench")
    t_c = time.time() - t0

    py_rows, py_note = [], ""
    py_script = os.path.join(HERE, "bench_python.py")
    py_csv = os.path.join(a.out, "python.csv")
    if os.path.exists(py_script):
        env = dict(os.environ)
        if a.lib:
            env["ZEROTWO_LIBRARY"] = os.path.abspath(a.lib)
        pcmd = [sys.executable, py_script, "--csv", py_csv] + (["--quick"] if a.quick else [])
        print("report: " + " ".join(pcmd), flush=True)
        if subprocess.run(pcmd, env=env).returncode == 0 and os.path.exists(py_csv):
            py_rows = read_csv(py_csv)
            for r in py_rows:
                # The binding's calls against scipy carry the target; the
                # per-sample Python loop is shown for information (its cost
                # is the interpreter's, not the binding's bulk path).
                r["target"] = ("" if r["benchmark"].endswith("_per_call")
                               else "%.1f" % PYTHON_TARGET)
        else:
            failed.append("bench_python.py")
            py_note = "bench/bench_python.py failed: no Python rows."
    else:
        py_note = "bench/bench_python.py is not there: no Python rows."
    t_all = time.time() - t0

    meta = {}
    with open(os.path.join(a.out, "meta.txt")) as f:
        for line in f:
            k, _, v = line.strip().partition("=")
            meta[k] = v
    err = read_csv(os.path.join(a.out, "error.csv"))
    slopes = read_csv(os.path.join(a.out, "slopes.csv"))
    speed = read_csv(os.path.join(a.out, "speed.csv"))
    png = os.path.join(a.out, "error-vs-time.png")
    model, cores = machine()
    compiler = first_line(a.cc.split() + ["--version"])
    stamp = started.strftime("%Y-%m-%d %H:%M UTC")
    title = "zerotwo %s, %s, %s (%d cores), %s" % (git_commit().split()[0], stamp,
                                                   model, cores, compiler)
    if subprocess.run([sys.executable, os.path.join(HERE, "plot.py"),
                       os.path.join(a.out, "error.csv"), png, title]).returncode != 0:
        failed.append("plot.py")

    head = "\n".join([
        "# zerotwo: speed against error%s" % (" (quick run: small sizes, "
                                               "timings not meaningful)" if a.quick else ""),
        "",
        "- date: %s" % stamp,
        "- machine: %s, %d cores (%s)" % (model, cores, platform.platform()),
        "- compiler: %s (`%s`)" % (compiler, a.cc),
        "- flags: benchmark and its plain baselines `%s`; libzerotwo as %s builds it, "
        "linked statically: `%s`" % (a.cflags, a.build, a.libflags or "?"),
        "- git commit: %s" % git_commit(),
        "- command: `%s`; run time %.0f s (C benchmarks %.0f s)"
        % (" ".join(cmd), t_all, t_c),
        "- clock: %s; speed: %s repetitions per measurement; (a), (b): %s "
        "randomisations, N up to %s; (c): %s"
        % (meta.get("clock"), meta.get("speed_reps"), meta.get("reps"),
           meta.get("max_n"), meta.get("scene")),
    ])
    speed_text = "\n\n".join(filter(None, [
        "## Speed (medians over repeated runs, each ratio measured in the same run)",
        "Every repetition times the zerotwo call and its baseline back to back; "
        "the ratio is median(zerotwo) / median(baseline), with the range of the "
        "per-repetition ratios beside it.",
        speed_table(speed, a.quick),
        "Python binding against `scipy.stats.qmc.Sobol` (bench/bench_python.py; "
        "wall clock, `time.perf_counter`; the `_per_call` row, a Python loop of "
        "per-sample calls, is shown for information):" if py_rows or py_note else "",
        speed_table(py_rows, a.quick) if py_rows else py_note,
    ]))
    acc_text = "## Accuracy targets\n\n" + accuracy_targets(err, slopes)
    err_text = ("## Error against N\n\nns/sample is the time to generate a sample's "
                "points and evaluate the integrand (for (c): render), divided by N, "
                "from the same run.  (c) is the mean over pixels of the squared "
                "error against the exact reference, one light sample per camera "
                "sample, N = spp.  The zerotwo samplers are used as a renderer uses "
                "them: one pixel with spp = N, the first 2D dimension of each sample; "
                "randomisation r is pixel (r, 0) in PIXEL mode and "
                "`zt_sampler_clone(proto, r)` in PBRT3 mode, whose `zt_start_pixel` "
                "fills all 4 sampled dimensions (12 values per sample) although one "
                "2D dimension is used: that is in its ns/sample.\n\n" + error_tables(err, slopes))
    report = "\n\n".join([head, "![RMSE against time per estimate](error-vs-time.png)",
                          acc_text, speed_text, err_text]) + "\n"
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write(report)
    key = key_table(err, slopes, speed, py_rows, stamp, model, cores, git_commit())
    with open(os.path.join(a.out, "key-table.md"), "w") as f:
        f.write(key)
    print("\n" + "\n\n".join([head, acc_text, speed_text, err_text]) + "\n")
    print("report: wrote %s, %s and the CSV files in %s" %
          (os.path.join(a.out, "report.md"), png, a.out))
    if a.publish:
        shutil.copyfile(os.path.join(a.out, "report.md"), os.path.join(HERE, "report.md"))
        shutil.copyfile(png, os.path.join(HERE, "error-vs-time.png"))
        readme = os.path.join(HERE, "README.md")
        with open(readme) as f:
            text = f.read()
        begin, end = "<!-- key-table -->\n", "<!-- /key-table -->"
        if begin in text and end in text:
            text = (text[:text.index(begin) + len(begin)] + key
                    + text[text.index(end):])
            with open(readme, "w") as f:
                f.write(text)
        print("report: copied to bench/report.md and bench/error-vs-time.png; "
              "key table into bench/README.md")
    if failed:
        print("report: FAILED: " + ", ".join(failed), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
