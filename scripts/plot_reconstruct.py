#!/usr/bin/env python3
"""Predicted vs published indices of `ibis reconstruct` (DIR/predictions.csv, DIR/reconstruct.csv).

One panel per index: the study's value on x, the seed mean (± sample standard deviation over the
seeds) of each reading on y, one marker per simulation; the diagonal is perfect agreement. The
top readings of the sorted table are drawn (--top N, default 4), the table's first in black.

    scripts/plot_reconstruct.py results/reconstruct [--top 4] [--out FILE] [--format png|svg|pdf]
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_common as pc  # noqa: E402

INDICES = [("E_m2s", "E [m²s]"), ("S_mps", "S [m/s]"), ("s_m", "s [m]"), ("T_s", "T [s]"),
           ("vmax_mps", "vmax [m/s]"), ("vmean_mps", "v̄ [m/s]")]
MARKERS = ["o", "s", "^", "D", "v", "P"]
COLOURS = ["black", "tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:olive"]


def read_csv(path):
    try:
        with open(path, newline="", encoding="utf-8") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        pc.fail(f"cannot read {path}: {e.strerror}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", help="output folder of ibis reconstruct")
    ap.add_argument("--top", type=int, default=4, help="how many readings of the sorted table (default 4)")
    pc.add_output_options(ap, "DIR/reconstruct.png")
    a = ap.parse_args()
    if a.top < 1:
        pc.fail("--top must be >= 1")
    table = read_csv(os.path.join(a.dir, "reconstruct.csv"))
    preds = read_csv(os.path.join(a.dir, "predictions.csv"))
    if not table or not preds:
        pc.fail(f"{a.dir}: empty reconstruct.csv or predictions.csv")
    for col in ("reading", "run", "calibrated", "index", "published", "mean", "sd"):
        if col not in preds[0]:
            pc.fail(f"{a.dir}/predictions.csv lacks the column {col}")
    names = [r["reading"] for r in table][: a.top]
    score = {r["reading"]: f'{r["orderings"]}/{r["pairs"]}' for r in table}
    runs = list(dict.fromkeys(p["run"] for p in preds))
    pc.resolve_output(a, a.dir, "reconstruct")

    def draw():
        fig, axes = pc.plt.subplots(2, 3, figsize=(7.5, 5.2), layout="constrained")
        for ax, (key, label) in zip(axes.flat, INDICES):
            rows = [p for p in preds if p["index"] == key]
            pub = [float(p["published"]) for p in rows]
            lo, hi = min(pub), max(pub)
            for i, name in enumerate(names):
                for j, run in enumerate(runs):
                    for p in rows:
                        if p["reading"] == name and p["run"] == run:
                            x, y, e = float(p["published"]), float(p["mean"]), float(p["sd"])
                            lo, hi = min(lo, y - e), max(hi, y + e)
                            ax.errorbar(x, y, yerr=e, marker=MARKERS[j % len(MARKERS)], color=COLOURS[i % len(COLOURS)],
                                        ms=4, capsize=2, lw=0.8, mfc="none" if p["calibrated"] == "1" else None,
                                        zorder=10 + len(names) - i)  # the table's first on top
            pad = 0.08 * (hi - lo if hi > lo else 1.0)
            ax.plot([lo - pad, hi + pad], [lo - pad, hi + pad], color="grey", lw=0.7, ls="--")
            ax.set_xlabel(f"published {label}")
            ax.set_ylabel(f"predicted {label}")
        handles = [pc.plt.Line2D([], [], color=COLOURS[i % len(COLOURS)], lw=2, label=f"{n} ({score[n]})")
                   for i, n in enumerate(names)]
        handles += [pc.plt.Line2D([], [], color="grey", marker=MARKERS[j % len(MARKERS)], ls="none",
                                  label=run + (" (fitted, open)" if any(p["run"] == run and p["calibrated"] == "1" for p in preds) else ""))
                    for j, run in enumerate(runs)]
        fig.legend(handles=handles, loc="outside lower center", ncol=4)
        fig.suptitle("ibis reconstruct: seed means ± sd of each reading against the study's tables (orderings matched)")
        return fig

    return pc.render(a, draw)


if __name__ == "__main__":
    sys.exit(main())
