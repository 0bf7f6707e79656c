#!/usr/bin/env python3
"""Plot a sweep's sensitivity: how each failure set, number of failed sensors and onset time
changes an index, relative to the nominal episodes.

    scripts/plot_sweep.py SWEEP_DIR [--metric T_s] [--out FILE.png] [--top 24]

Reads SWEEP_DIR/results.csv (written by `ibis sweep`). Panels:
 (a) per failure set: mean relative change of the metric vs the nominal episodes (95 % CI) and
     the fraction of episodes that reached the goal (missed goals count with the metric at Tmax
     for T_s, as the study's index is infinite there);
 (b) the metric against the number of failed sensors (when it varies);
 (c) success rate against the onset time, per number of failed sensors (when onsets vary).
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402


def ci95(x):
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    if len(x) < 2:
        return float("nan")
    return 1.96 * x.std(ddof=1) / math.sqrt(len(x))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep_dir")
    ap.add_argument("--metric", default="T_s", help="results.csv column (default T_s)")
    ap.add_argument("--out", help="output PNG (default SWEEP_DIR/sensitivity.png)")
    ap.add_argument("--top", type=int, default=24, help="failure sets shown in panel (a)")
    a = ap.parse_args()
    f = os.path.join(a.sweep_dir, "results.csv")
    if not os.path.exists(f):
        print(f"error: {f} not found (is {a.sweep_dir} an ibis sweep directory?)", file=sys.stderr)
        return 2
    df = pd.read_csv(f)
    if a.metric not in df.columns:
        print(f"error: no column {a.metric} in {f}; columns: {', '.join(df.columns)}", file=sys.stderr)
        return 2
    m = pd.to_numeric(df[a.metric], errors="coerce")  # 'inf' -> inf
    if a.metric in ("T_s", "s_m"):
        cap = 100.0 if a.metric == "T_s" else m[np.isfinite(m)].max()
        m = m.where(np.isfinite(m), cap)  # a missed goal counts at Tmax (the study: +inf)
    df["_m"] = m
    nominal = df[df["failed_sensors"] == "none"]["_m"]
    base = nominal.mean() if len(nominal) else df["_m"].median()

    groups = df.groupby("failed_sensors", sort=False)
    rows = []
    for name, g in groups:
        rel = 100.0 * (g["_m"] - base) / base
        rows.append((name, rel.mean(), ci95(rel), g["reached"].mean(), len(g)))
    rows.sort(key=lambda r: -abs(r[1]) if r[0] != "none" else -1e18)
    rows = rows[: a.top]

    varies_n = df["n_failed"].nunique() > 1 and df["n_failed"].max() > 1
    varies_onset = df["onset_s"].nunique() > 1
    npanels = 1 + int(varies_n) + int(varies_onset)
    fig, axs = plt.subplots(1, npanels, figsize=(7 * npanels, 6), squeeze=False)
    ax = axs[0, 0]
    names = [r[0] for r in rows]
    y = np.arange(len(rows))
    ax.barh(y, [r[1] for r in rows], xerr=[0 if math.isnan(r[2]) else r[2] for r in rows], color="tab:blue")
    ax.set_yticks(y)
    ax.set_yticklabels([f"{n}  ({r[3]:.0%} reached)" for n, r in zip(names, rows)], fontsize=8)
    ax.invert_yaxis()
    ax.axvline(0, color="k", lw=0.8)
    ax.set_xlabel(f"change of {a.metric} vs nominal [%] (95 % CI)")
    ax.set_title(f"(a) sensitivity per failure set ({len(groups)} sets)")
    k = 1
    if varies_n:
        ax = axs[0, k]
        k += 1
        g = df.groupby("n_failed")["_m"]
        ax.errorbar(g.mean().index, g.mean().values, yerr=g.apply(ci95).values, marker="o", capsize=3)
        ax.set_xlabel("failed sensors")
        ax.set_ylabel(a.metric)
        ax.set_title(f"(b) {a.metric} vs number of failed sensors")
    if varies_onset:
        ax = axs[0, k]
        for n, g in df.groupby("n_failed"):
            s = g.groupby("onset_s")["reached"].mean()
            ax.plot(s.index, s.values, marker=".", label=f"{n} failed")
        ax.set_xlabel("onset [s]")
        ax.set_ylabel("goal reached (fraction)")
        ax.set_ylim(-0.05, 1.05)
        ax.legend(fontsize=7, ncol=2)
        ax.set_title("(c) success vs onset time")
    for x in axs.flat:
        x.grid(alpha=0.3)
    fig.suptitle(f"{os.path.basename(os.path.normpath(a.sweep_dir))}: {len(df)} episodes")
    fig.tight_layout()
    out = a.out or os.path.join(a.sweep_dir, "sensitivity.png")
    fig.savefig(out, dpi=90)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
