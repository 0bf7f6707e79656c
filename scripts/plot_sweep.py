#!/usr/bin/env python3
"""Plot a sweep's sensitivity: how each failure set, number of failed sensors and onset time
changes an index, relative to the nominal episodes.

    scripts/plot_sweep.py SWEEP_DIR [--sweep SWEEP.yaml] [--metric T_s] [--out FILE]
                          [--format png|svg|pdf] [--top 24] [--title TEXT] [--tmax S]

Reads SWEEP_DIR/results.csv (written by `ibis sweep`). Panels, lettered in the order drawn:
  per failure set: mean relative change of the metric against the nominal episodes (95 % CI)
      and the share of episodes that reached the goal;
  the metric against the number of failed sensors (when that number varies);
  the metric against the onset time (when onsets vary), one curve per failure set (up to 8
      sets) or per number of failed sensors;
  the share of episodes reaching the goal against the onset time (when onsets vary and some
      episode missed the goal).
For T_s and s_m a missed goal counts at Tmax (T_s) or at the longest finite value (s_m), since
the study's index is infinite there; the figure says so.

The title is the sweep's name: from --title, else from the sweep file given with --sweep (its
`name:` and `description:`; its base experiment also gives Tmax), else from the directory name
(`ibis sweep` writes to results/<sweep name> by default; results.csv does not record the name).
Writes SWEEP_DIR/sensitivity_<metric>.<format> unless --out is given; with --out the format
follows the file's extension unless --format says otherwise.
Exit codes: 0 written, 1 the file could not be written, 2 bad input.
"""
import argparse
import math
import os
import sys

from plot_common import add_output_options, fail, render, resolve_output  # first: selects the Agg backend
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402


UNITS = {"E_m2s": "m²s", "S_mps": "m/s", "s_m": "m", "T_s": "s", "vmax_mps": "m/s", "vmean_mps": "m/s",
         "min_clearance_m": "m", "duration_s": "s", "final_goal_distance_m": "m", "detection_latency_mean_s": "s"}


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep_dir", help="a sweep directory written by `ibis sweep` (holds results.csv)")
    ap.add_argument("--sweep", help="the sweep file that was run: its name titles the figure")
    ap.add_argument("--metric", default="T_s", help="results.csv column (default T_s)")
    add_output_options(ap, "SWEEP_DIR/sensitivity_<metric>.<format>")
    ap.add_argument("--top", type=int, default=24, help="failure sets shown in the first panel (default 24)")
    ap.add_argument("--title", help="figure title (default: the sweep's name)")
    ap.add_argument("--tmax", type=float, help="Tmax [s] for missed goals (default: the sweep's base experiment, else 100)")
    a = ap.parse_args(argv)
    if a.top < 1:
        fail(f"--top {a.top}: must be >= 1")
    resolve_output(a, a.sweep_dir, f"sensitivity_{a.metric}")
    return a


def load_yaml(path):
    try:
        with open(path) as f:
            return yaml.safe_load(f) or {}
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        fail(f"{path}:{mark.line + 1 if mark else 0}: not valid YAML")


def sweep_identity(a):
    """(name, description, Tmax) of the sweep: --sweep's file, else the directory name."""
    name = os.path.basename(os.path.normpath(a.sweep_dir))
    description, tmax = "", 100.0
    if a.sweep:
        s = load_yaml(a.sweep)
        name = s.get("name") or os.path.splitext(os.path.basename(a.sweep))[0]
        description = s.get("description", "")
        base = s.get("experiment")
        if base:
            exp = os.path.join(os.path.dirname(a.sweep), base)
            if os.path.exists(exp):
                tmax = float(load_yaml(exp).get("t_max_s", 100.0))
    if a.tmax is not None:
        tmax = a.tmax
    return (a.title or name), description, tmax


def ci95(x):
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    if len(x) < 2:
        return float("nan")
    return 1.96 * x.std(ddof=1) / math.sqrt(len(x))


def load_results(a, tmax):
    f = os.path.join(a.sweep_dir, "results.csv")
    if not os.path.exists(f):
        fail(f"{f} not found (is {a.sweep_dir} an ibis sweep directory?)")
    df = pd.read_csv(f, keep_default_na=False, na_values=[""])
    if df.empty:
        fail(f"{f} has no episodes")
    for col in ("failed_sensors", "n_failed", "onset_s", "reached"):
        if col not in df.columns:
            fail(f"{f}: no column {col} (not a results.csv of `ibis sweep`)")
    if a.metric not in df.columns:
        fail(f"no column {a.metric} in {f}; columns: {', '.join(df.columns)}")
    m = pd.to_numeric(df[a.metric], errors="coerce")  # 'inf' -> inf
    note = ""
    if a.metric in ("T_s", "s_m") and (~np.isfinite(m)).any():
        finite = m[np.isfinite(m)]
        cap = tmax if a.metric == "T_s" else (finite.max() if len(finite) else 0.0)
        m = m.where(np.isfinite(m), cap)  # a missed goal counts at Tmax (the study: +inf)
        note = f"missed goals count as {a.metric} = {cap:g}"
    df["_m"] = m
    return df, note


def per_set(df, top):
    nominal = df[df["failed_sensors"] == "none"]["_m"]
    base = nominal.mean() if len(nominal) else df["_m"].median()
    rows = []
    for name, g in df.groupby("failed_sensors", sort=False):
        rel = 100.0 * (g["_m"] - base) / base
        rows.append((name, rel.mean(), ci95(rel), g["reached"].mean(), len(g)))
    rows.sort(key=lambda r: -abs(r[1]) if r[0] != "none" else -1e18)
    return rows[:top], len(rows), len(nominal) > 0


def panel_sets(ax, tag, df, a, note):
    rows, nsets, has_nominal = per_set(df, a.top)
    y = np.arange(len(rows))
    err = [0 if math.isnan(r[2]) else r[2] for r in rows]
    ax.barh(y, [r[1] for r in rows], xerr=err, color="tab:blue", ecolor="k", capsize=2, error_kw=dict(lw=0.8))
    ax.set_yticks(y)
    ax.set_yticklabels([f"{r[0]}  ({r[3]:.0%} reached, n={r[4]})" for r in rows], fontsize=6.5 if len(rows) > 12 else 7.5)
    ax.invert_yaxis()
    ax.axvline(0, color="k", lw=0.8)
    ref = "nominal" if has_nominal else "the median episode"
    ax.set_xlabel(f"{a.metric}: change vs {ref} [%], 95 % CI" + (f"\n{note}" if note else ""))
    shown = f"{len(rows)} of {nsets}" if len(rows) < nsets else f"{nsets}"
    ax.set_title(f"{tag} change per failure set ({shown} sets)")


def panel_count(ax, tag, df, a):
    g = df.groupby("n_failed")["_m"]
    mean = g.mean()
    ax.errorbar(mean.index, mean.values, yerr=g.apply(ci95).values, marker="o", ms=4, capsize=3, color="tab:blue")
    ax.set_xlabel("failed sensors")
    unit = UNITS.get(a.metric)
    ax.set_ylabel(f"{a.metric} [{unit}] (mean, 95 % CI)" if unit else f"{a.metric} (mean, 95 % CI)")
    ax.set_xticks(mean.index)
    ax.set_title(f"{tag} {a.metric} vs number of failed sensors")


def onset_groups(df):
    """Curves of the onset panels: one per failure set when there are few, else per number of
    failed sensors."""
    if df["failed_sensors"].nunique() <= 8:
        return [(name, g) for name, g in df.groupby("failed_sensors", sort=False)], "failure set"
    return [(f"{n} failed", g) for n, g in df.groupby("n_failed")], "sensors"


def onset_curves(ax, df, value, legend):
    """One curve per group against the onset; legend: "inside", "outside" (right of the panel,
    shared by the panels above it) or None."""
    groups, what = onset_groups(df)
    colours = plt.get_cmap("viridis")(np.linspace(0.0, 0.9, max(len(groups), 2)))
    markers = ["o", "s", "^", "v", "D", "P", "X", "<", ">"]
    for k, (label, g) in enumerate(groups):
        s = value(g.groupby("onset_s"))
        ax.plot(s.index, s.values, color=colours[k], marker=markers[k % len(markers)], ms=3.5, lw=1.0, label=label)
    ax.set_xlabel("fault onset [s]")
    if legend == "inside":
        ax.legend(ncol=2 if len(groups) > 4 else 1, title=what, fontsize=6.5, loc="best")
    elif legend == "outside":
        ax.legend(title=what, fontsize=6.5, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)


def panel_onset_metric(ax, tag, df, a, legend="inside"):
    onset_curves(ax, df, lambda g: g["_m"].mean(), legend)
    unit = UNITS.get(a.metric)
    ax.set_ylabel(f"{a.metric} [{unit}] (mean)" if unit else f"{a.metric} (mean)")
    ax.set_title(f"{tag} {a.metric} vs onset time")


def panel_onset_success(ax, tag, df, legend="outside"):
    onset_curves(ax, df, lambda g: g["reached"].mean(), legend)
    ax.set_ylabel("goal reached (share of episodes)")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title(f"{tag} success vs onset time")


def two_factor_rows(df):
    """Rows of the failure set x onset table: the failure sets when there are few, else the
    number of failed sensors (256 sets would not be readable)."""
    if df["failed_sensors"].nunique() <= 16:
        return "failed_sensors", list(dict.fromkeys(df["failed_sensors"]))
    return "n_failed", sorted(df["n_failed"].unique())


def panel_two_factor(ax, tag, df, a, note):
    """The interaction table: median of the metric per (failure set, onset), coloured, each cell
    annotated with its median and the share of episodes that reached the goal (summary.md's
    failed_sensors x onset_s table)."""
    key, rows = two_factor_rows(df)
    onsets = sorted(df["onset_s"].unique())
    med = np.full((len(rows), len(onsets)), np.nan)
    share = np.full_like(med, np.nan)
    for i, r in enumerate(rows):
        for j, o in enumerate(onsets):
            g = df[(df[key] == r) & (df["onset_s"] == o)]
            if len(g):
                med[i, j] = g["_m"].median()
                share[i, j] = g["reached"].mean()
    im = ax.imshow(med, aspect="auto", cmap="viridis", interpolation="nearest")
    for i in range(len(rows)):
        for j in range(len(onsets)):
            if not np.isnan(med[i, j]):
                light = im.norm(med[i, j]) < 0.5
                ax.text(j, i, f"{med[i, j]:.3g}\n{share[i, j]:.0%}", ha="center", va="center", fontsize=5.5,
                        color="w" if light else "k")
    ax.set_xticks(range(len(onsets)))
    ax.set_xticklabels([f"{o:g}" for o in onsets], fontsize=7)
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels([str(r) if key == "failed_sensors" else f"{r} failed" for r in rows], fontsize=7)
    ax.set_xlabel("fault onset [s]")
    unit = UNITS.get(a.metric)
    label = f"median {a.metric}" + (f" [{unit}]" if unit else "")
    ax.figure.colorbar(im, ax=ax, label=label + (f"\n{note}" if note else ""), shrink=0.9)
    ax.set_title(f"{tag} {'failure set' if key == 'failed_sensors' else 'failed sensors'} × onset: median, reached")


def panel_list(df, a, note):
    panels = [lambda ax, tag: panel_sets(ax, tag, df, a, note)]
    if df["n_failed"].nunique() > 1 and df["n_failed"].max() > 1:
        panels.append(lambda ax, tag: panel_count(ax, tag, df, a))
    if df["onset_s"].nunique() > 1:
        success = (df["reached"] == 0).any()
        panels.append(lambda ax, tag: panel_onset_metric(ax, tag, df, a, "outside" if success else "inside"))
        if success:
            panels.append(lambda ax, tag: panel_onset_success(ax, tag, df, "outside"))
        if df["failed_sensors"].nunique() > 1:
            panels.append(lambda ax, tag: panel_two_factor(ax, tag, df, a, note))
    return panels


def layout(n):
    """The figure and its axes: one row for up to three panels; beyond, the failure-set panel
    (tall: one label per set) on the left and the others stacked on the right."""
    if n <= 3:
        fig, axs = plt.subplots(1, n, figsize=(3.9 * n + 0.6 if n > 1 else 5.5, 4.5), squeeze=False,
                                layout="constrained")
        return fig, list(axs.flat)
    fig = plt.figure(figsize=(9.0, 2.9 * (n - 1) + 0.5), layout="constrained")
    gs = fig.add_gridspec(n - 1, 2, width_ratios=[1.15, 1])
    return fig, [fig.add_subplot(gs[:, 0])] + [fig.add_subplot(gs[k, 1]) for k in range(n - 1)]


def draw(df, a, title, description, note):
    panels = panel_list(df, a, note)
    fig, axes = layout(len(panels))
    for k, (panel, ax) in enumerate(zip(panels, axes)):
        panel(ax, f"({'abcdefgh'[k]})")
    head = f"{title}: {len(df)} episodes"
    if description:
        head += f"\n{description}"
    fig.suptitle(head, fontsize=9)
    return fig


def main(argv=None):
    a = parse_args(argv)
    title, description, tmax = sweep_identity(a)
    df, note = load_results(a, tmax)
    return render(a, lambda: draw(df, a, title, description, note), {"legend.fontsize": 7})


if __name__ == "__main__":
    sys.exit(main())
