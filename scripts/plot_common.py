"""What scripts/plot_run.py and scripts/plot_sweep.py share: the output options (--out, --format,
--dpi), the page-sized style, reproducible saving, and error exits (2: bad input, 1: the file
could not be written)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FORMATS = ("png", "svg", "pdf")
# Reproducible vector files: no creation date, fixed SVG ids, text kept as text (editable).
SAVE_METADATA = {"png": {}, "svg": {"Date": None}, "pdf": {"CreationDate": None}}
STYLE = {
    "font.size": 8, "axes.titlesize": 8.5, "axes.labelsize": 8, "legend.fontsize": 6.5,
    "xtick.labelsize": 7.5, "ytick.labelsize": 7.5, "lines.linewidth": 1.0, "axes.grid": True,
    "grid.alpha": 0.3, "legend.framealpha": 0.85, "legend.handlelength": 1.8,
    "svg.fonttype": "none", "svg.hashsalt": "ibis", "pdf.fonttype": 42,
}


def fail(msg):
    print(f"error: {msg}", file=sys.stderr)
    sys.exit(2)


def add_output_options(ap, default_out):
    ap.add_argument("--out", help=f"output file (default {default_out})")
    ap.add_argument("--format", choices=FORMATS, help="png (default), svg or pdf")
    ap.add_argument("--dpi", type=int, default=200, help="PNG resolution (default 200)")


def resolve_output(a, default_dir, stem):
    """Sets a.format (from --format, else --out's extension, else png) and a.out (default
    default_dir/stem.<format>); exits 2 when --out's extension contradicts --format."""
    ext = os.path.splitext(a.out)[1].lower().lstrip(".") if a.out else ""
    if a.format is None:
        a.format = ext if ext in FORMATS else "png"
    elif a.out and ext in FORMATS and ext != a.format:
        fail(f"--out {a.out} has the extension .{ext} but --format is {a.format}")
    if a.dpi < 10 or a.dpi > 2000:
        fail(f"--dpi {a.dpi}: must be in [10, 2000]")
    a.out = a.out or os.path.join(default_dir, f"{stem}.{a.format}")


def freeze_layout(fig):
    """Runs the constrained layout once and fixes its result, rounded: the layout solver's last
    bits vary from process to process, and with them the ids of a vector file."""
    fig.draw_without_rendering()
    for ax in fig.axes:
        ax.set_position([round(v, 9) for v in ax.get_position(original=True).bounds], which="both")
    fig.set_layout_engine("none")


def render(a, draw, style=None):
    """Draws the figure under the shared style and saves it; returns the exit code."""
    with plt.rc_context({**STYLE, **(style or {})}):
        fig = draw()
        freeze_layout(fig)
        try:
            fig.savefig(a.out, format=a.format, dpi=a.dpi, metadata=SAVE_METADATA[a.format])
        except OSError as e:
            print(f"error: cannot write {a.out}: {e.strerror}", file=sys.stderr)
            return 1
    print(f"wrote {a.out}")
    return 0
