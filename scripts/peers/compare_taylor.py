#!/usr/bin/env python3
"""The copper Taylor bar in LAMMPS MACHDYN (TLSPH) and in grit, side by side: the same bar and
material on the same lattice spacing, at equal neighbour counts, on the same cores. Prints each
code's particles, neighbours per particle, steps, wall time, particle-steps per second and
simulated microseconds per wall second, and their ratios. Not part of CI (docs/performance.md).

    scripts/peers/build_lammps.sh                 # once: LAMMPS with MACHDYN under build/peers
    scripts/peers/compare_taylor.py --lmp build/peers/lammps-build/lmp --grit build/cli/grit
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def run_lammps(lmp, ranks, dx, support, end_time):
    deck = os.path.join(HERE, "taylor_copper_tlsph.lmp")
    cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), lmp, "-in", deck, "-log", "none",
           "-var", "dx", repr(dx), "-var", "support", repr(support), "-var", "end_time", repr(end_time)]
    with tempfile.TemporaryDirectory() as work:
        out = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit("LAMMPS failed:\n" + out.stdout[-3000:] + out.stderr[-3000:])
    loop = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", out.stdout)
    if not loop:
        sys.exit("no 'Loop time' line in LAMMPS's output:\n" + out.stdout[-3000:])
    wall, _, nsteps, atoms = float(loop.group(1)), int(loop.group(2)), int(loop.group(3)), int(loop.group(4))
    # The simulated time where fix halt stopped it, and MACHDYN's own neighbour count.
    halt = re.search(r"Fix halt condition .* met on step \d+ with value ([0-9.eE+-]+)", out.stdout)
    neighbours = re.search(r"average # of neighbors/particle in group tlsph = ([0-9.eE+-]+)", out.stdout)
    if not halt or not neighbours:
        sys.exit("LAMMPS's output lacks the halt or the neighbour line:\n" + out.stdout[-3000:])
    simulated, neighbours = float(halt.group(1)), float(neighbours.group(1))
    return {"particles": atoms, "neighbours": neighbours, "steps": nsteps, "wall_s": wall,
            "simulated_s": simulated}


def run_grit(grit, threads, dx, smoothing_ratio, end_time):
    scene = os.path.join(ROOT, "cases", "taylor_bar_copper_3d.toml")
    with tempfile.TemporaryDirectory() as out:
        cmd = [grit, "run", scene, "--out", out, "--threads", str(threads),
               "--set", f"target.resolution={dx!r}", "--set", f"numerics.smoothing_ratio={smoothing_ratio!r}",
               "--set", f"end.time={end_time!r}", "--set", f"output.interval={end_time!r}"]
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit("grit failed:\n" + done.stdout[-3000:] + done.stderr[-3000:])
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
    return {"particles": s["particles"], "steps": s["steps"], "wall_s": s["wall_time_s"],
            "simulated_s": s["simulated_time_s"]}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "peers", "lammps-build", "lmp"))
    p.add_argument("--grit", default=os.path.join(ROOT, "build", "cli", "grit"))
    p.add_argument("--cores", type=int, default=2, help="MPI ranks for LAMMPS, OpenMP threads for grit")
    p.add_argument("--dx", type=float, default=7.62e-3 / 18, help="lattice spacing, m (default D0/18)")
    p.add_argument("--smoothing-ratio", type=float, default=1.3, help="grit's h/dx; LAMMPS's support is 2 h/dx dx")
    p.add_argument("--time", type=float, default=10e-6, help="simulated time of both runs, s")
    a = p.parse_args()

    lmp = run_lammps(a.lmp, a.cores, a.dx, 2.0 * a.smoothing_ratio, a.time)
    grit = run_grit(a.grit, a.cores, a.dx, a.smoothing_ratio, a.time)
    print(f"copper Taylor bar, dx = {a.dx * 1e3:.4f} mm, {a.cores} cores ({time.strftime('%Y-%m-%d')})")
    print(f"{'':8} {'particles':>9} {'neighbours':>10} {'steps':>6} {'wall s':>8} {'M p-steps/s':>11} "
          f"{'dt ns':>7} {'us / wall s':>11}")
    rates = {}
    for name, r in (("LAMMPS", lmp), ("grit", grit)):
        rate = r["particles"] * r["steps"] / r["wall_s"]
        per_wall = r["simulated_s"] * 1e6 / r["wall_s"]
        rates[name] = (rate, per_wall)
        neighbours = f"{r['neighbours']:10.1f}" if "neighbours" in r else f"{'the same':>10}"
        print(f"{name:8} {r['particles']:9d} {neighbours} {r['steps']:6d} {r['wall_s']:8.2f} {rate / 1e6:11.3f} "
              f"{r['simulated_s'] / r['steps'] * 1e9:7.2f} {per_wall:11.3f}")
    print("(the same lattice and kernel support radius, 2 h; grit's neighbours are LAMMPS's set)")
    print(f"grit / LAMMPS: {rates['grit'][0] / rates['LAMMPS'][0]:.2f}x per particle-step, "
          f"{rates['grit'][1] / rates['LAMMPS'][1]:.2f}x per simulated microsecond")


if __name__ == "__main__":
    main()
