#!/usr/bin/env python3
"""Plots of a grit sweep from DIR/sweep.h5 (see docs/campaigns.md for the table).

    /usr/bin/python3 scripts/plot_sweep.py SWEEP_DIR [--out PLOT_DIR]

Writes into PLOT_DIR (default SWEEP_DIR/plots), for every numeric varied key K (dots in K
become underscores in the file name):
  rebound_K.png   rebound speed, rebound angle, omega_z and restitution against K
  erosion_K.png   eroded mass and crater depth against K
and, when a key ending in impact_angle_deg is varied:
  erosion_per_mass_vs_impact_angle.png   eroded mass / impactor mass against the impact angle,
                                         every run and the mean (with its standard deviation)
                                         over the runs at each angle
Only runs that ended normally are plotted (end_reason error is left out, with a message). With
several grid keys, one line per combination of the other grid keys' values; a random key (drawn
with uniform(...)) is plotted as points.
"""
import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")  # headless
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from grit_table import read_columns, text  # noqa: E402,F401


def say(message):
    print(f"plot_sweep: {message}")


def read_table(path):
    """{column: numpy array}, {column: unit}, root attributes."""
    with h5py.File(path, "r") as f:
        return read_columns(f)


def label(name, units):
    u = units.get(name, "")
    return f"{name} [{u}]" if u and u != "1" else name


def groups(columns, keys, x):
    """Row indices per combination of the other keys' values (one line each)."""
    others = [k for k in keys if k != x]
    n = len(columns[x])
    out = {}
    for i in range(n):
        tag = ", ".join(f"{k.split('.')[-1]} = {columns[k][i]}" for k in others)
        out.setdefault(tag, []).append(i)
    return out


def plot_against(ax, columns, keys, random_keys, x, y, units):
    for tag, rows in groups(columns, [k for k in keys if k not in random_keys], x).items():
        rows = sorted(rows, key=lambda i: columns[x][i])
        xs = np.asarray([columns[x][i] for i in rows], dtype=float)
        ys = np.asarray([columns[y][i] for i in rows], dtype=float)
        style = "o" if random_keys else "o-"  # random samples: points, not a line through them
        ax.plot(xs, ys, style, ms=4, label=tag or None)
    ax.set_xlabel(label(x, units))
    ax.set_ylabel(label(y, units))
    ax.grid(True, alpha=0.3)
    if ax.get_legend_handles_labels()[1]:
        ax.legend(fontsize=7)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweep", help="the sweep folder (holds sweep.h5)")
    parser.add_argument("--out", help="folder for the PNG files (default SWEEP/plots)")
    args = parser.parse_args()
    path = os.path.join(args.sweep, "sweep.h5")
    try:
        columns, units, attrs = read_table(path)
    except (OSError, KeyError) as error:
        print(f"plot_sweep: cannot read {path}: {error}", file=sys.stderr)
        return 1
    out = args.out or os.path.join(args.sweep, "plots")
    os.makedirs(out, exist_ok=True)

    keys = [text(k) for k in attrs.get("keys", [])]
    vary = [text(v) for v in attrs.get("vary", [])]
    random_keys = {v.split("=", 1)[0].strip() for v in vary if "=uniform(" in v.replace(" ", "")}
    ok = np.asarray([r != "error" for r in columns["end_reason"]], dtype=bool)
    if (~ok).any():
        say(f"{int((~ok).sum())} failed runs (end_reason error) left out: runs {list(columns['run'][~ok])}")
    columns = {k: v[ok] for k, v in columns.items()}
    if len(columns["run"]) == 0:
        say("no finished runs to plot")
        return 0
    numeric = [k for k in keys if columns[k].dtype.kind in "fi"]
    for k in keys:
        if k not in numeric:
            say(f"key {k} is not numeric: no plots against it")

    written = []
    for x in numeric:
        stem = x.replace(".", "_")
        fig, axes = plt.subplots(2, 2, figsize=(10, 7), constrained_layout=True)
        for ax, y in zip(axes.flat, ["rebound_speed", "rebound_angle_deg", "omega_z", "restitution"]):
            plot_against(ax, columns, keys, random_keys, x, y, units)
        fig.suptitle(f"rebound against {x}")
        name = os.path.join(out, f"rebound_{stem}.png")
        fig.savefig(name, dpi=110)
        plt.close(fig)
        written.append(name)

        fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), constrained_layout=True)
        for ax, y in zip(axes.flat, ["eroded_mass", "crater_depth"]):
            plot_against(ax, columns, keys, random_keys, x, y, units)
        fig.suptitle(f"erosion against {x}")
        name = os.path.join(out, f"erosion_{stem}.png")
        fig.savefig(name, dpi=110)
        plt.close(fig)
        written.append(name)

    angle = next((k for k in numeric if k.endswith("impact_angle_deg")), None)
    if angle is not None:
        a = np.asarray(columns[angle], dtype=float)
        e = np.asarray(columns["erosion_per_impactor_mass"], dtype=float)
        fig, ax = plt.subplots(figsize=(6, 4), constrained_layout=True)
        ax.plot(a, e, "o", ms=3, alpha=0.5, label="runs")
        angles = np.unique(a)
        means = np.asarray([e[a == v].mean() for v in angles])
        spread = np.asarray([e[a == v].std() for v in angles])
        ax.errorbar(angles, means, yerr=spread, fmt="s-", capsize=3, label="mean and standard deviation")
        ax.set_xlabel(label(angle, units))
        ax.set_ylabel("eroded mass / impactor mass [kg/kg]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        name = os.path.join(out, "erosion_per_mass_vs_impact_angle.png")
        fig.savefig(name, dpi=110)
        plt.close(fig)
        written.append(name)

    for name in written:
        say(f"wrote {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
