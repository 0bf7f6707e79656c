#!/usr/bin/env python3
"""Success rate against difficulty from a world suite (ibis suite ... --out DIR):
one panel per condition (healthy, then each failure), one line per controller; the fall and
collision rates are drawn thin and dashed under the success lines.

    python3 scripts/plot_suite.py DIR/suite.csv [--out FILE] [--format png|svg|pdf] [--dpi N]
"""
import argparse
import csv
import os
import sys
from collections import OrderedDict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_common as pc  # noqa: E402

NEEDED = ("controller", "condition", "difficulty", "reached", "collisions", "fell")


def load(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        pc.fail(f"cannot read {path}: {e.strerror}")
    if not rows:
        pc.fail(f"{path}: no episodes")
    missing = [c for c in NEEDED if c not in rows[0]]
    if missing:
        pc.fail(f"{path}: not a suite.csv (no column {', '.join(missing)})")
    data = OrderedDict()  # condition -> controller -> difficulty -> [n, reached, collided, fell]
    try:
        for r in rows:
            cell = data.setdefault(r["condition"], OrderedDict()).setdefault(r["controller"], {})
            t = cell.setdefault(float(r["difficulty"]), [0, 0, 0, 0])
            t[0] += 1
            t[1] += r["reached"] == "1"
            t[2] += int(r["collisions"]) > 0
            t[3] += r["fell"] == "1"
    except (ValueError, KeyError) as e:
        pc.fail(f"{path}: bad row ({e})")
    return data


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", help="suite.csv of ibis suite")
    pc.add_output_options(ap, "the csv's folder/suite_success.<format>")
    a = ap.parse_args()
    pc.resolve_output(a, os.path.dirname(a.csv) or ".", "suite_success")
    data = load(a.csv)

    def draw():
        n = len(data)
        fig, axes = pc.plt.subplots(1, n, figsize=(3.2 * n, 3.0), sharey=True, layout="constrained", squeeze=False)
        for ax, (cond, ctrls) in zip(axes[0], data.items()):
            for k, (ctrl, cells) in enumerate(ctrls.items()):
                ds = sorted(cells)
                colour = f"C{k}"
                ax.plot(ds, [100.0 * cells[d][1] / cells[d][0] for d in ds], "o-", color=colour, label=f"{ctrl} success")
                ax.plot(ds, [100.0 * cells[d][2] / cells[d][0] for d in ds], "x--", color=colour, lw=0.7,
                        label=f"{ctrl} collision")
                ax.plot(ds, [100.0 * cells[d][3] / cells[d][0] for d in ds], "v:", color=colour, lw=0.7,
                        label=f"{ctrl} fall")
            ax.set_title(f"condition: {cond}")
            ax.set_xlabel("difficulty D")
            ax.set_ylim(-3, 103)
        axes[0][0].set_ylabel("episodes [%]")
        axes[0][-1].legend(loc="center left", bbox_to_anchor=(1.02, 0.5))
        return fig

    return pc.render(a, draw)


if __name__ == "__main__":
    sys.exit(main())
