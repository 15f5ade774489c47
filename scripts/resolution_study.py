#!/usr/bin/env python3
"""Resolution study of one scene: run it at several particle spacings, read every run at one instant,
tabulate what erosion studies report, and say how the two finest spacings agree.

    scripts/resolution_study.py cases/square_al6061_2d.toml --out conv/a1 \
        --spacings 125e-6 100e-6 62.5e-6 50e-6 --time 100e-6 [--set KEY=VALUE ...] [--plot conv/a1.png]

Writes OUT/resolution.csv (one row per spacing) and prints it with the change between neighbouring
spacings. A run whose summary.json exists is read, not rerun (delete its folder to rerun it).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

COLUMNS = ["dx_m", "particles", "steps", "wall_s", "vx", "vy", "omega_z", "rebound_speed", "crater_depth_m",
           "crater_area_m2", "eroded_mass", "eroded_particles", "plastic_work", "fracture_energy",
           "numerical_dissipation_fraction"]
# What the convergence criterion compares between the two finest spacings, with its tolerance.
CRITERIA = [("crater_depth_m", 0.10), ("eroded_mass", 0.20), ("omega_z", 0.03), ("rebound_speed", 0.03)]


def grit_binary():
    here = os.path.dirname(os.path.abspath(__file__))
    for candidate in (os.environ.get("GRIT", ""), os.path.join(here, "..", "build", "cli", "grit")):
        if candidate and os.path.isfile(candidate):
            return candidate
    sys.exit("resolution_study: grit not found: build it (cmake --build build) or set GRIT")


def run(scene, dx, end_time, out, sets, threads):
    summary = os.path.join(out, "summary.json")
    if not os.path.isfile(summary):
        command = [grit_binary(), "run", scene, "--out", out, "--set", f"target.resolution={dx}",
                   "--set", f"end={{time={end_time}}}"]
        for s in sets:
            command += ["--set", s]
        if threads:
            command += ["--threads", str(threads)]
        start = time.monotonic()
        result = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if result.returncode != 0:
            sys.exit(f"resolution_study: grit failed at dx = {dx} (exit {result.returncode}):\n{result.stderr[-2000:]}")
        print(f"  dx = {dx}: {time.monotonic() - start:.1f} s", file=sys.stderr)
    with open(summary) as f:
        return json.load(f)


def row_of(dx, s):
    impactor = s["impactors"][0]
    energy = s["energy"]
    return {
        "dx_m": float(dx), "particles": s["particles"], "steps": s["steps"], "wall_s": s["wall_time_s"],
        "vx": impactor["rebound_velocity"][0], "vy": impactor["rebound_velocity"][1],
        "omega_z": impactor["angular_velocity"][2], "rebound_speed": impactor["rebound_speed"],
        "crater_depth_m": s["crater"]["depth_m"], "crater_area_m2": s["crater"]["area_m2"],
        "eroded_mass": s["eroded_mass"], "eroded_particles": s["eroded_particles"],
        "plastic_work": energy["plastic_work"], "fracture_energy": energy["target"].get("fracture_energy", 0.0),
        "numerical_dissipation_fraction": energy["numerical_dissipation_fraction"],
    }


def relative_difference(a, b):
    scale = max(abs(a), abs(b))
    return 0.0 if scale == 0.0 else abs(a - b) / scale


def report(rows):
    lines = ["| dx (um) | particles | wall (s) | rebound (vx, vy) m/s | omega_z (rad/s) | depth (um) | eroded (g/m) "
             "| eroded particles | fracture work | num. dissipation |", "|" + "---|" * 10]
    for r in rows:
        lines.append(f"| {r['dx_m'] * 1e6:g} | {r['particles']} | {r['wall_s']:.0f} | ({r['vx']:.2f}, {r['vy']:.2f}) "
                     f"| {r['omega_z']:.0f} | {r['crater_depth_m'] * 1e6:.0f} | {r['eroded_mass'] * 1e3:.3g} "
                     f"| {r['eroded_particles']} | {r['fracture_energy']:.2f} | {100 * r['numerical_dissipation_fraction']:.1f} % |")
    if len(rows) >= 2:
        a, b = rows[-2], rows[-1]
        lines.append("")
        lines.append("two finest spacings: " + ", ".join(
            f"{k} {100 * relative_difference(a[k], b[k]):.1f} % (goal {100 * tol:.0f} %)" for k, tol in CRITERIA))
    return "\n".join(lines)


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    dx = [r["dx_m"] * 1e6 for r in rows]
    panels = [("omega_z", "omega_z (rad/s)", 1.0), ("rebound_speed", "rebound speed (m/s)", 1.0),
              ("crater_depth_m", "crater depth (um)", 1e6), ("eroded_mass", "eroded mass (g/m or g)", 1e3)]
    fig, axes = plt.subplots(1, 4, figsize=(14, 3.4))
    for ax, (key, label, scale) in zip(axes, panels):
        ax.plot(dx, [r[key] * scale for r in rows], "o-")
        ax.set_xlabel("particle spacing dx (um)")
        ax.set_ylabel(label)
        ax.invert_xaxis()
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scene")
    parser.add_argument("--out", required=True)
    parser.add_argument("--spacings", nargs="+", required=True, help="particle spacings in m, coarse to fine")
    parser.add_argument("--time", required=True, help="the instant every run is read at, s")
    parser.add_argument("--set", action="append", default=[], help="an override passed to every run")
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--plot")
    args = parser.parse_args()
    spacings = sorted(args.spacings, key=float, reverse=True)
    rows = []
    for dx in spacings:
        rows.append(row_of(dx, run(args.scene, dx, args.time, os.path.join(args.out, dx), args.set, args.threads)))
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "resolution.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()})
    print(report(rows))
    if args.plot:
        plot(rows, args.plot)


if __name__ == "__main__":
    main()
