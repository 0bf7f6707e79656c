#!/usr/bin/env python3
"""Draw the study's Fig. 4 panels (a)-(i) for one ibis run directory, sized for a printed page.

    scripts/plot_run.py RUN_DIR [--out FILE] [--format png|svg|pdf] [--dpi N] [--world WORLD.yaml]

Panels: (a) trajectory (true and estimated) with the obstacles, start, goal and where faults
began and were detected; (b) actual and commanded wheel speeds; (c) speed and WaterTank level
with the tank's capacity; (d) distance and heading error to the goal; (e) the rangefinders;
(f) the 11 scanner beams L-50..L+50; (g), (h) the left and right sub-behaviour outputs and their
weighted total; (i) the weights c1..c4. Every time panel marks fault onsets and detections as
vertical lines; stretches spent following an obstacle are shaded in (c) and (i).

Reads RUN_DIR/timeseries.csv, RUN_DIR/summary.json and RUN_DIR/provenance.json (the fault
schedule, the controller parameters and the world file). Writes RUN_DIR/fig4.<format> unless
--out is given; with --out the format follows the file's extension unless --format says otherwise.
Exit codes: 0 written, 1 the file could not be written, 2 bad input (missing files, bad options).
"""
import argparse
import json
import math
import os
import sys

from plot_common import add_output_options, fail, render, resolve_output  # first: selects the Agg backend
import matplotlib.lines as mlines  # noqa: E402
import matplotlib.patches as mpatches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402


ONSET = dict(color="tab:red", ls="--", lw=0.9)
END = dict(color="tab:red", ls="-.", lw=0.9)
DETECTED = dict(color="k", ls=":", lw=1.1)
HANDOVER = dict(color="tab:purple", ls="--", lw=0.9)
ESTOP = dict(color="tab:brown", ls="-", lw=0.9)
FOLLOW_SHADE = dict(color="0.5", alpha=0.15, lw=0)
SUB_NAMES = {1: "1 heading", 2: "2 speed", 3: "3 VFH", 4: "4 Braitenberg"}
SUB_COLOURS = {1: "tab:blue", 2: "tab:orange", 3: "tab:green", 4: "tab:red"}


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir", help="a run directory written by `ibis run --out DIR` (DIR/<run name>)")
    add_output_options(ap, "RUN_DIR/fig4.<format>")
    ap.add_argument("--world", help="world file to draw (default: the one named in provenance.json)")
    a = ap.parse_args(argv)
    resolve_output(a, a.run_dir, "fig4")
    return a


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        fail(f"{path} not found (is {os.path.dirname(path) or '.'} an ibis run directory?)")
    except json.JSONDecodeError as e:
        fail(f"{path}:{e.lineno}: not valid JSON: {e.msg}")


def load_run(run_dir):
    ts_file = os.path.join(run_dir, "timeseries.csv")
    if not os.path.exists(ts_file):
        fail(f"{ts_file} not found (is {run_dir} an ibis run directory?)")
    df = pd.read_csv(ts_file)
    if df.empty:
        fail(f"{ts_file} has no rows")
    prov = load_json(os.path.join(run_dir, "provenance.json"))
    summary = load_json(os.path.join(run_dir, "summary.json"))
    faults = yaml.safe_load(prov.get("faults") or "[]") or []
    controller = yaml.safe_load(prov.get("controller") or "{}") or {}
    return df, prov, summary, faults, controller


def find_file(path, run_dir):
    """A path as provenance.json records it (relative to where ibis ran), tried from here, from
    the repository root and from the run directory's parents; None when not found."""
    if not path:
        return None
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    bases = [os.getcwd(), repo] + [os.path.abspath(os.path.join(run_dir, *[".."] * k)) for k in range(1, 4)]
    for b in bases:
        p = os.path.join(b, path)
        if os.path.exists(p):
            return p
    return None


def load_world(prov, run_dir, override):
    if override:
        if not os.path.exists(override):
            fail(f"--world {override}: file not found")
        path = override
    else:
        path = find_file(prov.get("world_file"), run_dir)
        if path is None:
            print(f"warning: world file {prov.get('world_file')} not found; drawing without obstacles (use --world)",
                  file=sys.stderr)
            return None
    with open(path) as f:
        return yaml.safe_load(f)


def robot_body(prov, run_dir):
    """Length and width of the body from the robot file named in provenance.json (IBIS's otherwise)."""
    path = find_file(prov.get("robot_file"), run_dir)
    try:
        with open(path) as f:
            p = yaml.safe_load(f).get("platform", {})
        return float(p.get("length_m", 1.3)), float(p.get("width_m", 0.85))
    except (OSError, TypeError, AttributeError):
        return 1.3, 0.85


# ------------------------------------------------------------------------------------ events


def rising_edges(t, flag):
    """Times at which an integer flag or count increases (a new detection)."""
    v = np.asarray(flag, dtype=float)
    prev = np.concatenate([[0.0], v[:-1]])
    return [float(x) for x in np.asarray(t)[v > prev]]


def mode_starts(t, mode, name):
    m = np.asarray(mode) == name
    prev = np.concatenate([[False], m[:-1]])
    return [float(x) for x in np.asarray(t)[m & ~prev]]


def intervals(t, mask):
    """[start, end) stretches where mask holds (end: the next sample, or the last time)."""
    t = np.asarray(t, dtype=float)
    out, start = [], None
    for i, m in enumerate(mask):
        if m and start is None:
            start = t[i]
        if not m and start is not None:
            out.append((start, t[i]))
            start = None
    if start is not None:
        out.append((start, t[-1]))
    return out


def collect_events(df, faults):
    """(time, style, legend label, description) of every vertical line of the time panels."""
    t = df["t_s"]
    ev = []
    for f in faults:
        what = f"{f['sensor']} {f['type']}"
        ev.append((float(f["onset_s"]), ONSET, "fault onset", f"{what} from {f['onset_s']:g} s"))
        if f.get("end_s") is not None:
            ev.append((float(f["end_s"]), END, "fault end", f"{what} ends {f['end_s']:g} s"))
    for x in rising_edges(t, df["scanner_failed"]):
        ev.append((x, DETECTED, "failure detected", f"scanner flagged at {x:g} s"))
    counts = dict(zip(df["t_s"], df["rangefinders_failed"]))
    for x in rising_edges(t, df["rangefinders_failed"]):
        ev.append((x, DETECTED, "failure detected", f"rangefinder flagged at {x:g} s (n = {int(counts[x])})"))
    for x in mode_starts(t, df["mode"], "teleoperation"):
        ev.append((x, HANDOVER, "handover to teleoperation", f"teleoperation from {x:g} s"))
    for x in mode_starts(t, df["mode"], "emergency_stop"):
        ev.append((x, ESTOP, "emergency stop", f"emergency stop at {x:g} s"))
    return sorted(ev, key=lambda e: e[0])


def mark_events(ax, events, follow):
    for a, b in follow:
        ax.axvspan(a, b, **FOLLOW_SHADE)
    for x, style, _, _ in events:
        ax.axvline(x, **style)


def event_handles(events, follow):
    handles, seen = [], set()
    for _, style, label, _ in events:
        if label not in seen:
            seen.add(label)
            handles.append(mlines.Line2D([], [], label=label, **style))
    if follow:
        handles.append(mpatches.Patch(label="following an obstacle (c, i)", **FOLLOW_SHADE))
    return handles


# ------------------------------------------------------------------------------------ panel (a)


def obstacle_patches(world):
    """(patch, centre, name) of each obstacle of a world file."""
    out = []
    styles = {"box": dict(facecolor="0.55", edgecolor="0.3"),
              "hole": dict(facecolor="saddlebrown", alpha=0.45, edgecolor="saddlebrown"),
              "overhang": dict(facecolor="none", edgecolor="tab:purple", hatch="///")}
    for i, o in enumerate(world.get("obstacles") or []):
        t = o.get("type")
        x, y = o["x_m"], o["y_m"]
        name = o.get("name", f"{t}{i}")
        if t == "cylinder":
            out.append((mpatches.Circle((x, y), o["radius_m"], facecolor="0.55", edgecolor="0.3"), (x, y), name))
            continue
        L, W = o["length_m"], o["width_m"]
        yaw = math.radians(o.get("yaw_deg", 0.0))
        c, s = math.cos(yaw), math.sin(yaw)
        corner = (x - c * L / 2 + s * W / 2, y - s * L / 2 - c * W / 2)
        out.append((mpatches.Rectangle(corner, L, W, angle=math.degrees(yaw), **styles.get(t, styles["box"])),
                    (x, y), name))
    return out


def robot_outline(x, y, yaw, length, width, **style):
    c, s = math.cos(yaw), math.sin(yaw)
    corner = (x - c * length / 2 + s * width / 2, y - s * length / 2 - c * width / 2)
    return mpatches.Rectangle(corner, length, width, angle=math.degrees(yaw), fill=False, **style)


def view_limits(df, prov, tol):
    """The region the robot used (both trajectories, start, goal) with a margin."""
    xs = np.concatenate([df["x_m"].dropna(), df["est_x_m"].dropna(), [prov["start"]["x_m"], prov["goal"]["x_m"]]])
    ys = np.concatenate([df["y_m"].dropna(), df["est_y_m"].dropna(), [prov["start"]["y_m"], prov["goal"]["y_m"]]])
    pad = 1.5 + tol
    return (xs.min() - pad, xs.max() + pad), (ys.min() - pad, ys.max() + pad)


def at_time(df, x):
    i = int(np.searchsorted(df["t_s"].to_numpy(), x))
    return df.iloc[min(i, len(df) - 1)]


def draw_world(ax, world, xlim, ylim):
    for patch, (x, y), name in obstacle_patches(world):
        ax.add_patch(patch)
        if xlim[0] <= x <= xlim[1] and ylim[0] <= y <= ylim[1]:
            ax.annotate(name, (x, y), ha="center", va="center", fontsize=6.5, color="w", weight="bold")


def draw_event_positions(ax, df, events):
    shown = set()
    for x, style, label, _ in events:
        if style is not ONSET and style is not DETECTED:
            continue
        r = at_time(df, x)
        kw = dict(marker="X", color=style["color"]) if style is ONSET else dict(marker="D", color="k", mfc="none")
        ax.plot([r["x_m"]], [r["y_m"]], ls="none", ms=6, label=None if label in shown else f"{label} (position)", **kw)
        shown.add(label)


def panel_trajectory(ax, df, prov, world, events, tol, body):
    xlim, ylim = view_limits(df, prov, tol)
    if world:
        draw_world(ax, world, xlim, ylim)
    ax.plot(df["x_m"], df["y_m"], color="tab:blue", lw=1.6, label="robot (ground truth)")
    ax.plot(df["est_x_m"], df["est_y_m"], color="tab:cyan", lw=0.9, ls="--", label="robot (estimate)")
    sx, sy = prov["start"]["x_m"], prov["start"]["y_m"]
    syaw = math.radians(prov["start"].get("yaw_deg", 0.0))
    ax.add_patch(robot_outline(sx, sy, syaw, body[0], body[1], edgecolor="tab:green", lw=1.0))
    ax.plot([sx], [sy], "o", color="tab:green", ms=5, label="start (with the robot's outline)")
    gx, gy = prov["goal"]["x_m"], prov["goal"]["y_m"]
    ax.add_patch(mpatches.Circle((gx, gy), tol, fill=False, color="tab:red", ls="--", lw=0.9))
    ax.plot([gx], [gy], "*", color="tab:red", ms=10, label=f"goal ({tol:g} m circle)")
    ax.plot([df["x_m"].iloc[-1]], [df["y_m"].iloc[-1]], "s", color="tab:blue", ms=4, label="end of the run")
    draw_event_positions(ax, df, events)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_xlabel("x [m] (east)")
    ax.set_ylabel("y [m] (north)")
    ax.set_title("(a) trajectory, obstacles, start and goal")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)


# ------------------------------------------------------------------------------------ time panels


def headroom(ax, frac=0.35):
    """Room above the data for a legend inside the axes."""
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi + frac * (hi - lo))


def twin(ax, colour, label):
    ax2 = ax.twinx()
    ax2.grid(False)
    ax2.set_ylabel(label, color=colour)
    ax2.tick_params(axis="y", colors=colour)
    return ax2


def inner_legend(ax, lines=None, **kw):
    """A legend inside the axes, kept out of the constrained layout (which would otherwise
    shrink the panel to make room for it)."""
    leg = ax.legend(lines, [x.get_label() for x in lines], **kw) if lines is not None else ax.legend(**kw)
    leg.set_in_layout(False)
    return leg


def note_sentinel(ax, values, sentinel_m=0.01):
    """Says what the readings stuck at 0.01 m are (the study's type-1 failure flag)."""
    if ((values - sentinel_m).abs() < 1e-4).any(axis=None):
        ax.text(0.99, 0.03, "0.01 m: the interface's failure flag", transform=ax.transAxes, ha="right", va="bottom",
                fontsize=6.5, bbox=dict(boxstyle="round,pad=0.2", fc="w", ec="0.7", alpha=0.9))


def panel_wheels(ax, df):
    t = df["t_s"]
    ax.plot(t, df["wheel_L_mps"], color="tab:blue", label="left, actual")
    ax.plot(t, df["wheel_R_mps"], color="tab:orange", label="right, actual")
    ax.plot(t, df["u_L_mps"], color="tab:blue", ls="--", lw=0.8, alpha=0.8, label="left, cmd u_L")
    ax.plot(t, df["u_R_mps"], color="tab:orange", ls="--", lw=0.8, alpha=0.8, label="right, cmd u_R")
    ax.set_ylabel("wheel speed [m/s]")
    ax.set_title("(b) wheel speeds: actual and commanded")
    headroom(ax)
    inner_legend(ax, loc="upper left", ncol=2)


def tank_capacity(df, controller):
    """Overflow level at each step: capacity_m, times follow_capacity_factor while following."""
    wt = controller.get("water_tank") or {}
    cap = float(wt.get("capacity_m", float("nan")))
    factor = float(wt.get("follow_capacity_factor", 1.0))
    following = df["behaviour"].astype(str).str.startswith("follow").to_numpy()
    return np.where(following, cap * factor, cap)


def panel_speed_tank(ax, df, controller):
    t = df["t_s"]
    lines = ax.plot(t, df["speed_mps"], color="k", label="speed [m/s]")
    ax.set_ylabel("speed [m/s]")
    ax2 = twin(ax, "tab:blue", "WaterTank level [m]")
    lines += ax2.plot(t, df["water_tank"], color="tab:blue", label="tank level [m]")
    cap = tank_capacity(df, controller)
    top = max(float(np.nanmax(df["water_tank"])), 1e-3)
    if np.isfinite(cap).any():
        lines += ax2.plot(t, cap, color="tab:blue", ls=":", lw=1.0, label="capacity [m]")
        top = max(top, float(np.nanmax(cap)))
    ax2.set_ylim(0, 1.6 * top)
    headroom(ax, 0.6)
    ax.set_title("(c) speed (ground truth), WaterTank")
    inner_legend(ax2, lines, loc="upper left", ncol=2, columnspacing=0.8)


def panel_goal(ax, df, tol):
    t = df["t_s"]
    lines = ax.plot(t, df["goal_distance_m"], color="k", label="e [m]")
    ax.axhline(tol, color="k", ls=":", lw=0.8)
    ax.set_ylabel("distance to goal [m]")
    ax2 = twin(ax, "tab:red", "heading error [deg]")
    lines += ax2.plot(t, np.degrees(df["goal_heading_error_rad"]), color="tab:red", lw=0.9, label="heading error [deg]")
    headroom(ax2)
    headroom(ax)
    ax.set_title("(d) goal distance e, heading error")
    inner_legend(ax2, lines, loc="upper right", ncol=2)


def not_recorded(ax, title):
    """A panel whose columns the run did not record (ibis run --timeseries control)."""
    ax.set_title(title)
    ax.text(0.5, 0.5, "not recorded\n(ibis run --timeseries control)", transform=ax.transAxes,
            ha="center", va="center", fontsize=8, color="0.4")
    ax.set_yticks([])


def panel_rangefinders(ax, df):
    if not any(c.startswith("rf_") for c in df.columns):
        return not_recorded(ax, "(e) rangefinders")
    t = df["t_s"]
    cols = [c for c in df.columns if c.startswith("rf_")]
    colours = plt.get_cmap("tab10").colors
    for k, c in enumerate(cols):
        ax.plot(t, df[c], color=colours[k % 10], ls=("-", "--")[k // 10 % 2], lw=0.9, label=c[3:-2])
    ax.set_ylabel("range [m]")
    ax.set_ylim(bottom=0)
    headroom(ax, 0.3)
    ax.set_title("(e) rangefinders (gap: no echo)")
    inner_legend(ax, loc="upper left", ncol=max(1, min(len(cols), 7)), columnspacing=0.8, handlelength=1.4)
    note_sentinel(ax, df[cols])


def panel_beams(ax, df):
    if not any(c.startswith("scan_L") for c in df.columns):
        return not_recorded(ax, "(f) scanner beams")
    t = df["t_s"]
    cols = [c for c in df.columns if c.startswith("scan_L")]
    # a sequential colour per angle (right to left) and a repeating dash pattern, so that
    # neighbouring beams differ in style as well as colour
    colours = plt.get_cmap("viridis")(np.linspace(0.0, 0.9, max(len(cols), 2)))
    styles = ["-", (0, (4, 1.5)), (0, (1, 1.2))]
    clip = 30.0
    for k, c in enumerate(cols):
        ax.plot(t, df[c].clip(upper=clip), color=colours[k], ls=styles[k % 3], lw=0.9, label=c[5:-2])
    ax.set_ylabel(f"range [m] (≤ {clip:g})")
    ax.set_ylim(bottom=0)
    headroom(ax, 0.7)
    ax.set_title("(f) scanner beams, right (−) to left (+)")
    inner_legend(ax, loc="upper left", ncol=4, columnspacing=0.6, handlelength=2.0, handletextpad=0.4)
    note_sentinel(ax, df[cols])


def panel_controls(ax, df, side, tag):
    if f"u_{side}1_mps" not in df.columns:
        return not_recorded(ax, f"{tag} {'left' if side == 'L' else 'right'}: sub-behaviours")
    t = df["t_s"]
    for j in range(1, 5):
        ax.plot(t, df[f"u_{side}{j}_mps"], color=SUB_COLOURS[j], lw=0.9, label=SUB_NAMES[j])
    ax.plot(t, df[f"u_{side}_mps"], color="k", lw=1.5, label="total")
    ax.set_ylabel(f"u_{side}j [m/s]")
    headroom(ax, 0.4)
    word = "left" if side == "L" else "right"
    ax.set_title(f"{tag} {word}: sub-behaviours u_{side}j, total u_{side}")
    inner_legend(ax, loc="upper left", ncol=3, columnspacing=0.6, handlelength=1.5)


def panel_weights(ax, df, controller):
    t = df["t_s"].to_numpy()
    every = max(len(t) // 10, 1)
    styles = {1: dict(color="tab:blue", lw=3.0, alpha=0.45, marker="o"),
              2: dict(color="tab:orange", lw=1.2, ls="--", marker="s"),
              3: dict(color="tab:green", lw=1.2, marker="^"),
              4: dict(color="tab:red", lw=1.2, marker="v")}
    for j in range(1, 5):
        # a wide and a dashed line, markers at staggered samples: coinciding weights (c1 = c2 = 1)
        # stay visible
        ax.plot(t, df[f"c{j}"], ms=4, markevery=(j * every // 4, every), label=f"c{j}", **styles[j])
    ax.set_ylim(-0.05, 1.75)
    ax.set_yticks([0, 0.2, 0.4, 0.6, 0.8, 1.0])
    ax.set_ylabel("weight")
    ax.set_title("(i) weights c1..c4 of u = Σ c_j u_j")
    inner_legend(ax, loc="upper left", ncol=4, columnspacing=0.8)
    fw = (controller.get("follow") or {}).get("weights") or {}
    if fw:
        ws = ", ".join(f"{float(fw.get(k, float('nan'))):.2g}" for k in ("c1", "c2", "c3", "c4"))
        ax.text(0.015, 0.80, f"following an obstacle: own set ({ws})\nscanner failed: c3 = 0;  c4 = 0.4·α(n), n failed rangefinders",
                transform=ax.transAxes, ha="left", va="top", fontsize=6.5)


# ------------------------------------------------------------------------------------ figure


def fmt(v, digits=3):
    if v is None:
        return "∞"
    return f"{v:.0f}" if abs(v) >= 10 ** digits else f"{v:.{digits}g}"


def title_lines(prov, summary, events):
    head = f"{prov.get('experiment', '?')} / {summary.get('name', '?')} (seed {summary.get('seed', '?')}): "
    faults = [e[3] for e in events if e[1] is ONSET]
    head += "; ".join(faults) if faults else "no faults"
    idx = (f"E = {fmt(summary.get('E_m2s'))} m²s, S = {fmt(summary.get('S_mps'))} m/s, "
           f"s = {fmt(summary.get('s_m'))} m, T = {fmt(summary.get('T_s'))} s, "
           f"vmax = {fmt(summary.get('vmax_mps'))} m/s, v̄ = {fmt(summary.get('vmean_mps'))} m/s; "
           f"goal {'reached' if summary.get('reached') else 'not reached'}, {summary.get('collisions', '?')} collisions")
    return head + "\n" + idx


def fill_equal_aspect(fig, ax):
    """Equal scales on x and y, the limits widened so that the map fills its panel."""
    fig.draw_without_rendering()  # the constrained layout sizes the panel
    bb = ax.get_window_extent()
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    ratio = bb.height / bb.width
    if (y1 - y0) < ratio * (x1 - x0):
        c, h = 0.5 * (y0 + y1), 0.5 * ratio * (x1 - x0)
        ax.set_ylim(c - h, c + h)
    else:
        c, h = 0.5 * (x0 + x1), 0.5 * (y1 - y0) / ratio
        ax.set_xlim(c - h, c + h)
    ax.set_aspect("equal", adjustable="box")


def time_axes(fig, gs):
    axes, first = {}, None
    for key, pos in (("b", (1, 0)), ("c", (1, 1)), ("d", (2, 0)), ("e", (2, 1)),
                     ("f", (3, 0)), ("g", (3, 1)), ("h", (4, 0)), ("i", (4, 1))):
        axes[key] = fig.add_subplot(gs[pos], sharex=first)
        first = first or axes[key]
    return axes


def draw(run, world, body):
    df, prov, summary, faults, controller = run
    tol = float(controller.get("goal_reach_tolerance_m", 0.5))
    events = collect_events(df, faults)
    follow = intervals(df["t_s"], df["behaviour"].astype(str).str.startswith("follow").to_numpy())
    fig = plt.figure(figsize=(7.5, 10.8), layout="constrained")
    gs = fig.add_gridspec(5, 2, height_ratios=[1.15, 1, 1, 1, 1])
    ax_a = fig.add_subplot(gs[0, :])
    panel_trajectory(ax_a, df, prov, world, events, tol, body)
    ax = time_axes(fig, gs)
    panel_wheels(ax["b"], df)
    panel_speed_tank(ax["c"], df, controller)
    panel_goal(ax["d"], df, tol)
    panel_rangefinders(ax["e"], df)
    panel_beams(ax["f"], df)
    panel_controls(ax["g"], df, "L", "(g)")
    panel_controls(ax["h"], df, "R", "(h)")
    panel_weights(ax["i"], df, controller)
    for key, a in ax.items():
        mark_events(a, events, follow if key in ("c", "i") else [])
    for key in ("h", "i"):
        ax[key].set_xlabel("t [s]")
    ax["b"].set_xlim(0, float(df["t_s"].iloc[-1]))
    handles = event_handles(events, follow)
    if handles:
        fig.legend(handles=handles, loc="outside lower center", ncol=min(len(handles), 4), fontsize=7)
    fig.suptitle(title_lines(prov, summary, events), fontsize=8.5)
    fill_equal_aspect(fig, ax_a)
    return fig


def main(argv=None):
    a = parse_args(argv)
    run = load_run(a.run_dir)
    prov = run[1]
    world = load_world(prov, a.run_dir, a.world)
    body = robot_body(prov, a.run_dir)
    return render(a, lambda: draw(run, world, body))


if __name__ == "__main__":
    sys.exit(main())
