#!/usr/bin/env python3
"""Draws bench_accuracy's CSV: max relative error against time, per tier x variant.

    python3 bench/plot_accuracy.py ACCURACY.csv PLOT.png

With several scenes in the CSV a point is one tier x variant: x the median
over the scenes of its ms per 1M samples, y the worst max relative error
over them (a tier x variant measured on fewer scenes says so in its label).
Both axes are logarithmic; colour tells the tier, the marker the variant.
The Pareto front (lower time and lower error both better) is drawn as a
step line with its points ringed and named, and printed, with the front of
each scene, as the lines bench_accuracy's report once ended with.

With --summary FILE it also writes the table docs/accuracy.md's report shows: per
tier x variant the medians over the scenes of phongc's build, the driver's
cold compile and the run, beside the worst errors and the front.

The PNG is 1100 x 700 pixels at a fixed DPI and carries no text chunks (no
matplotlib version, no date), so the same CSV gives the same bytes with the
same matplotlib and FreeType; another version of either may move a pixel.
"""
import argparse
import csv
import math
import statistics
import sys

TIERS = ["fp16", "fp32", "fp64"]
VARIANTS = ["auto", "pow", "stable", "plain-normalize", "compensated", "all-half"]
# Okabe & Ito's colour-blind-safe palette, one colour a tier.
TIER_COLOURS = {"fp16": "#0072B2", "fp32": "#D55E00", "fp64": "#009E73"}
VARIANT_MARKERS = {"auto": "o", "pow": "s", "stable": "^", "plain-normalize": "D", "compensated": "v", "all-half": "P"}
WIDTH_IN, HEIGHT_IN, DPI = 11, 7, 100


class Point:
    def __init__(self, tier, variant, x, y, label):
        self.tier, self.variant, self.x, self.y, self.label = tier, variant, x, y, label


def read_rows(path):
    """The measured rows: those bench_accuracy could not measure are left out."""
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if not r["status"].startswith("failed")]
    for r in rows:
        for key in ("max_rel", "ms_per_1M", "best_pass_median_ms", "max_lsb8", "build_ms", "compile_ms",
                    "repeat_compile_ms"):
            r[key] = float(r[key]) if r.get(key) not in (None, "") else math.nan
    return rows


def scenes_of(rows):
    return list(dict.fromkeys(r["scene"] for r in rows))


def rows_of(rows, tier, variant, scenes):
    """The rows of one tier x variant among `scenes`."""
    return [r for r in rows if r["tier"] == tier and r["variant"] == variant and r["scene"] in scenes]


def points(rows, scenes):
    """One point per tier x variant: the median time and the worst error over `scenes`."""
    out = []
    for tier in TIERS:
        for variant in VARIANTS:
            of = rows_of(rows, tier, variant, scenes)
            if not of:
                continue
            label = f"{tier} {variant}"
            if len(of) < len(scenes):
                label += f" ({len(of)}/{len(scenes)} scenes)"
            out.append(Point(tier, variant, statistics.median(r["ms_per_1M"] for r in of),
                             max(r["max_rel"] for r in of), label))
    return out


def pareto_front(pts):
    """The points no other point dominates (x <= and y <=, one strictly less),
    by increasing x. Equal points do not dominate each other, so every copy of
    an optimal point is on the front; points with a non-finite coordinate take
    no part."""
    finite = sorted((p for p in pts if math.isfinite(p.x) and math.isfinite(p.y)), key=lambda p: (p.x, p.y))
    front, best_y, i = [], math.inf, 0
    while i < len(finite):
        # Within one x only the lowest y can be optimal, and it is unless a
        # point of smaller x has a y as low or lower.
        end = i
        while end < len(finite) and finite[end].x == finite[i].x:
            end += 1
        lowest = finite[i].y
        if lowest < best_y:
            front += [p for p in finite[i:end] if p.y == lowest]
        best_y = min(best_y, lowest)
        i = end
    return front


def front_text(front):
    return "; ".join(f"{p.label} ({p.x:.1f} ms, {p.y:.2e})" for p in front) or "(none)"


def title_of(scenes):
    if len(scenes) > 1:
        return f"Cost vs accuracy per tier x variant, {len(scenes)} scenes: x median, y max over scenes"
    return f"Cost vs accuracy per tier x variant: {scenes[0]}"


def timed_samples(rows):
    """N, the samples of a timed dispatch: the CSV gives it only as the ratio
    of a dispatch's milliseconds to its milliseconds per 1M samples. None when
    the rows disagree."""
    counts = {round(r["best_pass_median_ms"] / r["ms_per_1M"] * 1e6) for r in rows if r["ms_per_1M"] > 0}
    return counts.pop() if len(counts) == 1 else None


def summary_table(rows, scenes, pts, front):
    """docs/accuracy.md's table: a line per tier x variant, by tier and then run time.
    Times are medians over the scenes; a driver compile counts only where it
    was cold (the first creation of its module in the process: of two
    variants that emit the same module only the first is), saying over how
    many scenes where not all; warm is the same creation again with the
    driver's caches filled."""
    on_front = {(p.tier, p.variant) for p in front}
    lines = ["| tier | variant | build ms | driver compile ms, cold | warm | ms per 1M samples | max relative error "
             "| max 8-bit error (codes) | Pareto |",
             "| --- | --- | --: | --: | --: | --: | --: | --: | :-: |"]
    for p in sorted(pts, key=lambda p: (TIERS.index(p.tier), p.x)):
        of = rows_of(rows, p.tier, p.variant, scenes)
        cold = [r["compile_ms"] for r in of if r.get("compile_cold") == "true" and math.isfinite(r["compile_ms"])]
        compile_text = f"{statistics.median(cold):.1f}" if cold else "not cold"
        if cold and len(cold) < len(of):
            compile_text += f" ({len(cold)} of {len(of)})"
        build = statistics.median(r["build_ms"] for r in of)
        warm = statistics.median(r["repeat_compile_ms"] for r in of)
        lsb8 = max(r["max_lsb8"] for r in of)
        mark = "✓" if (p.tier, p.variant) in on_front else ""
        lines.append(f"| {p.tier} | {p.label[len(p.tier) + 1:]} | {build:.1f} | {compile_text} | {warm:.1f} | {p.x:.1f} "
                     f"| {p.y:.3g} | {lsb8:.3g} | {mark} |")
    return "\n".join(lines) + "\n"


def draw(rows, scenes, pts, front, path):
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt
    from matplotlib import ticker
    from matplotlib.lines import Line2D

    fig, ax = plt.subplots(figsize=(WIDTH_IN, HEIGHT_IN), dpi=DPI)
    # A log axis has no place for an error of 0 (an exact tier on every
    # sample): such a point is drawn hollow a decade under the lowest error.
    positive = [p.y for p in pts if p.y > 0]
    floor = min(positive) / 10 if positive else 1e-16
    for p in pts:
        exact = p.y <= 0
        ax.scatter(p.x, floor if exact else p.y, s=55, marker=VARIANT_MARKERS[p.variant],
                   color="none" if exact else TIER_COLOURS[p.tier],
                   edgecolors=TIER_COLOURS[p.tier] if exact else "#202020", linewidths=1.2 if exact else 0.6, zorder=3)
    if front:
        xs, ys = [p.x for p in front], [max(p.y, floor) for p in front]
        ax.step(xs, ys, where="post", color="#232323", linewidth=1.3, zorder=2)
        ax.scatter(xs, ys, s=260, facecolors="none", edgecolors="#232323", linewidths=1.3, zorder=4)
        # Each ring numbered to its lower left, where the front leaves room
        # (a point there would dominate it), the names listed beside the plot.
        for i, y in enumerate(ys):
            ax.annotate(str(i + 1), (xs[i], y), xytext=(-7, -7), textcoords="offset points", fontsize=9,
                        fontweight="bold", ha="right", va="top")
        names = "\n".join(f"{i + 1}  {p.label}" + (" (error 0)" if p.y <= 0 else "") for i, p in enumerate(front))
        ax.text(1.02, 0.36, "Pareto front\n" + names, transform=ax.transAxes, va="top", ha="left", fontsize=9,
                linespacing=1.5, bbox={"boxstyle": "round", "facecolor": "white", "edgecolor": "#cccccc"})
    ax.set_xscale("log")
    ax.set_yscale("log")
    if front:
        # What the front leaves open, to the axes' ends (kept where the points
        # put them): no point is faster than its first, none more accurate
        # than its last.
        x_limits, y_limits = ax.get_xlim(), ax.get_ylim()
        ax.plot([xs[0], xs[0]], [ys[0], y_limits[1]], color="#232323", linestyle="--", linewidth=0.8)
        ax.plot([xs[-1], x_limits[1]], [ys[-1], ys[-1]], color="#232323", linestyle="--", linewidth=0.8)
        ax.set_xlim(x_limits)
        ax.set_ylim(y_limits)
    # Times labelled 1, 2, 3, 5, 10, ... (a decade is all the axis may span);
    # errors at every power of ten.
    ax.xaxis.set_major_locator(ticker.LogLocator(base=10, subs=(1.0, 2.0, 3.0, 5.0)))
    ax.xaxis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
    ax.xaxis.set_minor_formatter(ticker.NullFormatter())
    ax.yaxis.set_major_locator(ticker.LogLocator(base=10, numticks=40))
    ax.yaxis.set_minor_locator(ticker.NullLocator())
    ax.grid(True, which="major", color="#dddddd", linewidth=0.8)
    ax.grid(True, which="minor", axis="x", color="#f0f0f0", linewidth=0.5)
    ax.set_axisbelow(True)
    aggregate = len(scenes) > 1
    n = timed_samples(rows)
    ax.set_xlabel("ms per 1M samples" + (", median over scenes" if aggregate else "")
                  + (f" (N = {n} samples a dispatch)" if n else ""))
    ax.set_ylabel("max relative error" + (", worst scene" if aggregate else ""))
    ax.set_title(title_of(scenes))

    present_tiers = [t for t in TIERS if any(p.tier == t for p in pts)]
    present_variants = [v for v in VARIANTS if any(p.variant == v for p in pts)]
    tier_handles = [Line2D([], [], linestyle="", marker="s", markersize=9, color=TIER_COLOURS[t], label=t)
                    for t in present_tiers]
    variant_handles = [Line2D([], [], linestyle="", marker=VARIANT_MARKERS[v], markersize=8, color="#909090",
                              markeredgecolor="#202020", label=v) for v in present_variants]
    front_handle = [Line2D([], [], color="#232323", marker="o", markersize=14, markerfacecolor="none",
                           label="Pareto front")] if front else []
    tiers_legend = ax.legend(handles=tier_handles, title="tier", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.add_artist(tiers_legend)
    ax.legend(handles=variant_handles + front_handle, title="variant", loc="upper left", bbox_to_anchor=(1.01, 0.72))
    fig.tight_layout()
    # No text chunks: the bytes depend on the CSV (and matplotlib's version), not on when or where.
    fig.savefig(path, dpi=DPI, metadata={"Software": None})
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", help="bench_accuracy --csv output")
    parser.add_argument("png", help="the plot to write")
    parser.add_argument("--summary", metavar="FILE", help="also write docs/accuracy.md's summary table (markdown) to FILE")
    args = parser.parse_args(argv)
    rows = read_rows(args.csv)
    scenes = scenes_of(rows)
    if not scenes:
        print(f"plot_accuracy: {args.csv}: no measured rows", file=sys.stderr)
        return 1
    pts = points(rows, scenes)
    front = pareto_front(pts)
    draw(rows, scenes, pts, front, args.png)
    if args.summary:
        with open(args.summary, "w", encoding="utf-8") as f:
            f.write(summary_table(rows, scenes, pts, front))
    print(f"Pareto front ({title_of(scenes)}; lower time and lower max rel error are better): {front_text(front)}")
    if len(scenes) > 1:
        for s in scenes:
            print(f"Pareto front of {s}: {front_text(pareto_front(points(rows, [s])))}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
