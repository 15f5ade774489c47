#!/usr/bin/env python3
"""Plots of a grit sequence (sequential impacts on one target) from DIR/sequence.h5.

    /usr/bin/python3 scripts/plot_sequence.py RUN_DIR [--out PLOT_DIR]

Writes into PLOT_DIR (default RUN_DIR/plots):
  sequence_erosion.png    cumulative eroded mass (line) and the mass each impact detached
                          (bars) against the impact number; crater depth after each impact
  sequence_profiles.png   the surface after each impact (and before the first), relative to the
                          original surface, with the impact positions marked
  sequence_rebound.png    rebound speed, restitution and omega_z of each impact
Table and layout: docs/campaigns.md, section Sequential impacts. Impacts that ended in error are
drawn as open markers.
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
    print(f"plot_sequence: {message}")


def read(path):
    """Columns {name: array}, units {name: unit}, root attributes, profiles (x, surface rows)."""
    with h5py.File(path, "r") as f:
        columns, units, attrs = read_columns(f)
        x = f["profiles/x"][...]
        surface = f["profiles/surface"][...]
    return columns, units, attrs, x, surface


def mass_scale(unit):
    """Grams are easier to read: (factor, label)."""
    return (1e3, "g/m") if unit == "kg/m" else (1e3, "g")


def plot_erosion(columns, units, out):
    k = columns["impact"]
    factor, unit = mass_scale(units["eroded_mass"])
    failed = columns["end_reason"] == "error"
    fig, (a, b) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    a.bar(k, columns["eroded_mass"] * factor, color="tab:orange", alpha=0.6, label="this impact")
    a.plot(k, columns["cumulative_eroded_mass"] * factor, "o-", color="tab:red", label="cumulative")
    if failed.any():
        a.plot(k[failed], columns["cumulative_eroded_mass"][failed] * factor, "o", mfc="none", color="k",
               label="ended in error")
    a.set_ylabel(f"eroded mass [{unit}]")
    a.legend()
    a.grid(alpha=0.3)
    b.plot(k, columns["crater_depth"] * 1e6, "s-", color="tab:blue")
    b.set_ylabel("crater depth after the impact [um]")
    b.set_xlabel("impact number")
    b.grid(alpha=0.3)
    b.set_xticks(k)
    fig.suptitle("erosion over the sequence")
    fig.tight_layout()
    path = os.path.join(out, "sequence_erosion.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_profiles(columns, attrs, x, surface, out):
    original = float(attrs["original_surface_m"])
    fig, ax = plt.subplots(figsize=(9, 4.5))
    rows = surface.shape[0]
    colours = plt.cm.viridis(np.linspace(0, 1, max(rows, 2)))
    for r in range(rows):
        name = "before" if r == 0 else f"after {r}"
        ax.plot(x * 1e3, (surface[r] - original) * 1e6, color=colours[r], lw=1.2 if r else 0.8,
                ls="--" if r == 0 else "-", label=name)
    for k, xk in zip(columns["impact"], columns["x"]):
        ax.axvline(xk * 1e3, color="grey", lw=0.5, alpha=0.5)
        ax.annotate(str(k), (xk * 1e3, 0.97), xycoords=("data", "axes fraction"), ha="center", va="top", fontsize=8)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("surface - original [um]")
    ax.set_title("surface after each impact (grey: impact positions, x of the centre of mass at launch)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2 if rows > 6 else 1)
    fig.tight_layout()
    path = os.path.join(out, "sequence_profiles.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_rebound(columns, out):
    k = columns["impact"]
    fig, axes = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    for ax, (name, ylabel) in zip(axes, [("rebound_speed", "rebound speed [m/s]"), ("restitution", "restitution"),
                                         ("omega_z", "omega_z [rad/s]")]):
        ax.plot(k, columns[name], "o-")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("impact number")
    axes[-1].set_xticks(k)
    fig.tight_layout()
    path = os.path.join(out, "sequence_rebound.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", help="the output folder of grit run on a scene with [sequence]")
    parser.add_argument("--out", help="folder for the PNGs (default RUN/plots)")
    args = parser.parse_args()
    table = os.path.join(args.run, "sequence.h5")
    if not os.path.exists(table):
        say(f"{table}: not found (is {args.run} the output of a scene with [sequence]?)")
        return 1
    columns, units, attrs, x, surface = read(table)
    out = args.out or os.path.join(args.run, "plots")
    os.makedirs(out, exist_ok=True)
    if len(columns["impact"]) == 0:
        say(f"{table}: no impact has ended yet; only the surface before the first is plotted")
        say(f"wrote {plot_profiles(columns, attrs, x, surface, out)}")
        return 0
    for path in (plot_erosion(columns, units, out), plot_profiles(columns, attrs, x, surface, out),
                 plot_rebound(columns, out)):
        say(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
