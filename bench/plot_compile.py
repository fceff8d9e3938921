#!/usr/bin/env python3
"""Draws bench_compile's CSV: the driver's compile against the light count, per tier x power form.

    python3 bench/plot_compile.py COMPILE.csv PLOT.png

Two panels, both axes logarithmic, x the lights of each kind (N directional
+ N point): left the driver's cold compile of the compute probe (creation +
first use), right phongc's build of it. One line per tier x power form:
colour tells the tier (bench/plot_accuracy.py's), the line and marker the
form; where the CSV has more than one layout of the lights' code
(bench_compile --layouts), the loop's lines are dash-dotted with hollow
markers. Rows of one kind of light alone, and rows that failed, are left out.
It also prints each line's log-log slope between its last two points, where
the fixed costs of a small shader no longer hide the growth (1 is linear in
the lights).

The PNG is 1100 x 700 pixels at a fixed DPI and carries no text chunks (no
matplotlib version, no date), as plot_accuracy.py's.
"""
import argparse
import csv
import math
import sys

TIERS = ["fp16", "fp32", "fp64"]
FORMS = ["pow", "chain", "stable"]
# Okabe & Ito's colour-blind-safe palette, as plot_accuracy.py's tiers.
TIER_COLOURS = {"fp16": "#0072B2", "fp32": "#D55E00", "fp64": "#009E73"}
FORM_STYLES = {"pow": ("-", "s"), "chain": ("--", "o"), "stable": (":", "^")}
LAYOUTS = ["automatic", "unrolled", "loop"]
WIDTH_IN, HEIGHT_IN, DPI = 11, 7, 100
PANELS = [("compile_ms", "driver compile, cold (ms): create + first use"), ("build_ms", "phongc build (ms)")]


def read_rows(path):
    """The measured rows of N directional + N point lights."""
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "ok" and r["directional"] == r["point"]]
    for r in rows:
        r["lights"] = int(r["directional"])
        r["layout"] = r.get("layout") or "automatic"  # CSVs from before --layouts.
        for key, _ in PANELS:
            r[key] = float(r[key])
    return rows


def lines(rows):
    """{(tier, form, layout): [(lights, row), ...] in light order}, for those present."""
    out = {}
    for tier in TIERS:
        for form in FORMS:
            for layout in LAYOUTS:
                of = sorted(((r["lights"], r) for r in rows
                             if r["tier"] == tier and r["form"] == form and r["layout"] == layout),
                            key=lambda point: point[0])
                if of:
                    out[(tier, form, layout)] = of
    return out


def style(form, layout):
    """The line style, marker and marker face of a form's line in a layout."""
    linestyle, marker = FORM_STYLES[form]
    return ("-.", marker, "none") if layout == "loop" else (linestyle, marker, None)


def slope(points, key):
    """The log-log slope between the last two points; None for one point."""
    if len(points) < 2:
        return None
    (n0, r0), (n1, r1) = points[-2], points[-1]
    if n1 == n0 or r0[key] <= 0 or r1[key] <= 0:
        return None
    return math.log(r1[key] / r0[key]) / math.log(n1 / n0)


def draw(by_line, path):
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt
    from matplotlib import ticker
    from matplotlib.lines import Line2D

    fig, axes = plt.subplots(1, 2, figsize=(WIDTH_IN, HEIGHT_IN), dpi=DPI)
    counts = sorted({n for points in by_line.values() for n, _ in points})
    for ax, (key, label) in zip(axes, PANELS):
        for (tier, form, layout), points in by_line.items():
            linestyle, marker, face = style(form, layout)
            ax.plot([n for n, _ in points], [r[key] for _, r in points], color=TIER_COLOURS[tier],
                    linestyle=linestyle, marker=marker, markerfacecolor=face, markersize=5, linewidth=1.4)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.xaxis.set_major_locator(ticker.FixedLocator(counts))
        ax.xaxis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        ax.xaxis.set_minor_locator(ticker.NullLocator())
        ax.yaxis.set_major_locator(ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        ax.yaxis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        ax.yaxis.set_minor_formatter(ticker.NullFormatter())
        ax.grid(True, which="major", color="#dddddd", linewidth=0.8)
        ax.grid(True, which="minor", axis="y", color="#f0f0f0", linewidth=0.5)
        ax.set_axisbelow(True)
        ax.set_xlabel("lights of each kind (N directional + N point)")
        ax.set_title(label, fontsize=11)
    tier_handles = [Line2D([], [], color=TIER_COLOURS[t], linewidth=3, label=t)
                    for t in TIERS if any(k[0] == t for k in by_line)]
    form_handles = [Line2D([], [], color="#606060", linestyle=FORM_STYLES[f][0], marker=FORM_STYLES[f][1],
                           label=f) for f in FORMS if any(k[1] == f for k in by_line)]
    layouts = [l for l in LAYOUTS if any(k[2] == l for k in by_line)]
    layout_handles = []
    if len(layouts) > 1:
        layout_handles = [Line2D([], [], color="#606060", linestyle=style("pow", l)[0], marker="o",
                                 markerfacecolor=style("pow", l)[2], label=f"lights {l}") for l in layouts]
    handles = tier_handles + form_handles + layout_handles
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False)
    fig.suptitle("Pipeline creation against the light count (bench_compile)")
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    # No text chunks: the bytes depend on the CSV (and matplotlib's version), not on when or where.
    fig.savefig(path, dpi=DPI, metadata={"Software": None})
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", help="bench_compile --csv output")
    parser.add_argument("png", help="the plot to write")
    args = parser.parse_args(argv)
    by_line = lines(read_rows(args.csv))
    if not by_line:
        print(f"plot_compile: {args.csv}: no measured rows of N + N lights", file=sys.stderr)
        return 1
    draw(by_line, args.png)
    for (tier, form, layout), points in by_line.items():
        slopes = []
        for key, _ in PANELS:
            s = slope(points, key)
            slopes.append("n/a" if s is None else f"{s:.2f}")
        span = f"{points[-2][0]} to {points[-1][0]}" if len(points) > 1 else f"{points[0][0]}"
        print(f"{tier} {form} {layout}: slope from {span} lights: compile {slopes[0]}, build {slopes[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
