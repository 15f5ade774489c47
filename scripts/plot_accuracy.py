#!/usr/bin/env python3
"""Accuracy against cost from `grit bench accuracy`: a Pareto plot and a markdown table.

    /usr/bin/python3 scripts/plot_accuracy.py BENCH_DIR/accuracy.csv [--out DIR] [--reference-uncertainty PCT]

Writes DIR/STEM.png (mean relative error against wall time, log-log, the Pareto front
drawn through the runs no other run beats on both) and DIR/STEM-table.md (one row per run,
sorted by group). DIR defaults to the CSV's folder. With --reference-uncertainty, a band below
that mean error marks where differences from the reference are within its own uncertainty.
"""
import argparse
import csv
import math
import os
import sys


def read_rows(path):
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(lines))


def pareto(rows):
    """Runs not beaten on both error and time by another run, ordered by time."""
    front = []
    for r in sorted(rows, key=lambda r: (r["wall"], r["error"])):
        if not front or r["error"] < front[-1]["error"]:
            front.append(r)
    return front


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("--out", default=None)
    ap.add_argument("--stem", default="accuracy-cost", help="file name stem of the plot and the table")
    ap.add_argument("--title", default="grit bench accuracy: error against time")
    ap.add_argument("--reference-uncertainty", type=float, default=None,
                    help="the reference's own uncertainty as a mean relative error, in per cent")
    args = ap.parse_args()
    out = args.out or os.path.dirname(os.path.abspath(args.csv))
    os.makedirs(out, exist_ok=True)
    rows = read_rows(args.csv)
    if not rows:
        sys.exit(f"{args.csv}: no runs")
    for r in rows:
        r["wall"] = float(r["wall_s"])
        r["error"] = float(r["error_mean"])
    runs = [r for r in rows if r["group"] != "reference"]

    # An impact ladder has velocity, omega and depth errors; a bar ladder (Taylor) length and width.
    def number(r, k):
        try:
            return float(r.get(k) or "nan")
        except ValueError:
            return float("nan")
    bar = not math.isnan(number(rows[0], "error_length"))
    errs = ([("error_length", "error length"), ("error_width", "error width")] if bar else
            [("error_velocity", "error v"), ("error_omega", "error omega"), ("error_depth", "error depth")])
    table = ["| variant | group | particles | steps | wall (s) | M particle-steps/s | peak MiB | " +
             " | ".join(label for _, label in errs) + " | mean error |",
             "|---|---|---:|---:|---:|---:|---:|" + "---:|" * len(errs) + "---:|"]
    for r in rows:
        pct = lambda k: f"{100 * number(r, k):.1f}%"
        table.append(f"| {r['variant']} | {r['group']} | {r['particles']} | {r['steps']} | {r['wall']:.1f} | "
                     f"{float(r['particle_steps_per_s']) / 1e6:.2f} | {float(r['peak_mib']):.0f} | " +
                     " | ".join(pct(k) for k, _ in errs) + f" | {pct('error_mean')} |")
    with open(os.path.join(out, args.stem + "-table.md"), "w") as f:
        f.write("\n".join(table) + "\n")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not available: wrote the table only", file=sys.stderr)
        return
    fig, ax = plt.subplots(figsize=(8, 5.5))
    groups = sorted({r["group"] for r in runs})
    for g in groups:
        pts = [r for r in runs if r["group"] == g]
        ax.scatter([r["wall"] for r in pts], [100 * max(r["error"], 1e-4) for r in pts], label=g, s=30)
        for r in pts:
            ax.annotate(r["variant"], (r["wall"], 100 * max(r["error"], 1e-4)), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
    front = pareto(runs)
    ax.plot([r["wall"] for r in front], [100 * max(r["error"], 1e-4) for r in front], "k--", lw=0.8,
            label="Pareto front")
    ax.set_xscale("log")
    ax.set_yscale("log")
    if args.reference_uncertainty:
        bottom = min(ax.get_ylim()[0], 0.5 * args.reference_uncertainty)
        ax.axhspan(bottom, args.reference_uncertainty, color="grey", alpha=0.15,
                   label=f"within the reference's uncertainty ({args.reference_uncertainty:g}%)")
        ax.set_ylim(bottom=bottom)
    ax.set_xlabel("wall time per run (s)")
    ax.set_ylabel("mean relative error against the reference (%)")
    ax.set_title(args.title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(os.path.join(out, args.stem + ".png"), dpi=120)
    print(f"wrote {os.path.join(out, args.stem + '.png')} and {args.stem}-table.md")


if __name__ == "__main__":
    main()
