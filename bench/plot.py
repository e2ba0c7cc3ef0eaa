#!/usr/bin/env python3
"""bench/plot.py - error against time: RMSE against time per estimate
(log-log), one line per sampler, one panel per integrand, from the error
CSV that zt-bench writes.

    python3 bench/plot.py bench/out/error.csv bench/out/error-vs-time.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SAMPLERS = ["pixel-owen", "pixel-xor", "pbrt3", "random", "stratified"]
TITLES = {
    "gauss": "(a) off-centre Gaussian",
    "disk": "(b) disk indicator",
    "scene": "(c) demo scene (mean over pixels)",
}
STYLE = {
    "pixel-owen": dict(color="#d62728", marker="o"),
    "pixel-xor": dict(color="#ff7f0e", marker="s"),
    "pbrt3": dict(color="#1f77b4", marker="^"),
    "random": dict(color="#7f7f7f", marker="x"),
    "stratified": dict(color="#2ca02c", marker="d"),
}


def read(path):
    rows = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            key = (r["integrand"], r["sampler"])
            rows.setdefault(key, []).append(
                (float(r["ns_per_estimate"]), float(r["rmse"]), int(r["n"])))
    return rows


def plot(rows, out, title=None):
    integrands = [i for i in TITLES if any(k[0] == i for k in rows)]
    fig, axes = plt.subplots(1, len(integrands), figsize=(5.2 * len(integrands), 4.6),
                             squeeze=False)
    for ax, integrand in zip(axes[0], integrands):
        for s in SAMPLERS:
            pts = sorted(rows.get((integrand, s), []), key=lambda p: p[2])
            if not pts:
                continue
            ax.loglog([p[0] / 1e3 for p in pts], [p[1] for p in pts],
                      label=s, linewidth=1.4, markersize=4, **STYLE[s])
        ax.set_title(TITLES[integrand])
        ax.set_xlabel("time per estimate (µs)")
        ax.set_ylabel("RMSE")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    if title:
        fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main(argv):
    if len(argv) not in (3, 4):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    plot(read(argv[1]), argv[2], argv[3] if len(argv) == 4 else None)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
