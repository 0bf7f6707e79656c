#!/usr/bin/env python3
"""Draw the study's Fig. 4 panels for one ibis run directory as a single PNG.

    scripts/plot_run.py RUN_DIR [--out FILE.png]

Panels: (a) trajectory with obstacles and goal, (b) wheel speeds, (c) speed and WaterTank,
(d) distance and heading error to the goal, (e) rangefinders, (f) the 11 scanner beams L-50..L+50,
(g) left controls per sub-behaviour and total, (h) right controls, (i) weights c1..c4.
Reads RUN_DIR/timeseries.csv, RUN_DIR/summary.json and the world named in RUN_DIR/provenance.json.
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as mpatches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402


def draw_world(ax, world_file):
    with open(world_file) as f:
        w = yaml.safe_load(f)
    for o in w.get("obstacles", []):
        t = o.get("type")
        x, y = o["x_m"], o["y_m"]
        if t == "cylinder":
            ax.add_patch(mpatches.Circle((x, y), o["radius_m"], color="0.45"))
            continue
        L, W = o["length_m"], o["width_m"]
        yaw = math.radians(o.get("yaw_deg", 0.0))
        c, s = math.cos(yaw), math.sin(yaw)
        corner = (x - c * L / 2 + s * W / 2, y - s * L / 2 - c * W / 2)
        style = {"box": dict(color="0.45"), "hole": dict(color="saddlebrown", alpha=0.5),
                 "overhang": dict(facecolor="none", edgecolor="tab:purple", hatch="//")}[t]
        ax.add_patch(mpatches.Rectangle(corner, L, W, angle=math.degrees(yaw), **style))
    g = w.get("goal", {})
    return g.get("x_m"), g.get("y_m")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--out", help="output PNG (default RUN_DIR/fig4.png)")
    args = ap.parse_args()
    ts_file = os.path.join(args.run_dir, "timeseries.csv")
    if not os.path.exists(ts_file):
        print(f"error: {ts_file} not found (is {args.run_dir} an ibis run directory?)", file=sys.stderr)
        return 2
    df = pd.read_csv(ts_file)
    prov = json.load(open(os.path.join(args.run_dir, "provenance.json")))
    summary = json.load(open(os.path.join(args.run_dir, "summary.json")))
    t = df["t_s"]

    fig, axs = plt.subplots(3, 3, figsize=(17, 13))
    ax = axs[0, 0]
    draw_world(ax, prov["world_file"])
    ax.plot(df["x_m"], df["y_m"], "b-", lw=1.5, label="robot")
    gx, gy = prov["goal"]["x_m"], prov["goal"]["y_m"]
    ax.plot([gx], [gy], "r*", ms=14, label="goal")
    ax.add_patch(mpatches.Circle((gx, gy), 0.5, fill=False, color="r", ls="--"))
    ax.set_aspect("equal")
    ax.set_title("(a) trajectory")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(loc="best", fontsize=8)

    ax = axs[0, 1]
    ax.plot(t, df["u_L_mps"], label="u_L")
    ax.plot(t, df["u_R_mps"], label="u_R")
    ax.set_title("(b) commanded wheel speeds [m/s]")
    ax.legend(fontsize=8)

    ax = axs[0, 2]
    ax.plot(t, df["speed_mps"], "k", label="speed [m/s]")
    ax.set_ylabel("speed [m/s]")
    ax2 = ax.twinx()
    ax2.plot(t, df["water_tank"], "tab:cyan", label="WaterTank")
    ax2.set_ylabel("WaterTank level")
    ax.set_title("(c) speed and WaterTank")

    ax = axs[1, 0]
    ax.plot(t, df["goal_distance_m"], "k", label="distance [m]")
    ax.set_ylabel("distance to goal [m]")
    ax2 = ax.twinx()
    ax2.plot(t, [math.degrees(v) for v in df["goal_heading_error_rad"]], "tab:red", label="heading error [deg]")
    ax2.set_ylabel("heading error [deg]")
    ax.set_title("(d) distance and heading error to the goal")

    ax = axs[1, 1]
    for c in [c for c in df.columns if c.startswith("rf_")]:
        ax.plot(t, df[c], label=c[3:-2], lw=1)
    ax.set_title("(e) rangefinders [m] (gaps: no echo)")
    ax.legend(fontsize=7, ncol=2)

    ax = axs[1, 2]
    for c in [c for c in df.columns if c.startswith("scan_L")]:
        ax.plot(t, df[c].clip(upper=30), label=c[5:-2], lw=0.8)
    ax.set_title("(f) scanner beams L-50..L+50 [m] (clipped at 30)")
    ax.legend(fontsize=6, ncol=3)

    for side, ax, tag in (("L", axs[2, 0], "(g)"), ("R", axs[2, 1], "(h)")):
        for j in range(1, 5):
            ax.plot(t, df[f"u_{side}{j}_mps"], lw=1, label=f"u_{side}{j}")
        ax.plot(t, df[f"u_{side}_mps"], "k", lw=1.5, label=f"u_{side}")
        ax.set_title(f"{tag} {'left' if side == 'L' else 'right'} controls per sub-behaviour [m/s]")
        ax.legend(fontsize=7, ncol=3)

    ax = axs[2, 2]
    for j in range(1, 5):
        ax.plot(t, df[f"c{j}"], label=f"c{j}")
    ax.set_ylim(-0.05, 1.1)
    ax.set_title("(i) weights")
    ax.legend(fontsize=8)
    for a in axs.flat:
        a.grid(alpha=0.3)
    for a in axs[1:, :].flat:
        a.set_xlabel("t [s]")
    fmt = lambda v: "inf" if v is None else f"{v:.3g}"  # noqa: E731
    fig.suptitle(f"{prov['experiment']} / {summary['name']} (seed {summary['seed']}): "
                 f"E={fmt(summary['E_m2s'])} m²s, S={fmt(summary['S_mps'])} m/s, s={fmt(summary['s_m'])} m, "
                 f"T={fmt(summary['T_s'])} s, vmax={fmt(summary['vmax_mps'])} m/s, "
                 f"v̄={fmt(summary['vmean_mps'])} m/s, reached={summary['reached']}")
    fig.tight_layout()
    out = args.out or os.path.join(args.run_dir, "fig4.png")
    fig.savefig(out, dpi=90)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
