#!/usr/bin/env python3
"""A 2D elastic-plastic Taylor bar in PySPH (its own example, scripts/peers/pysph_taylor.py) and in
grit, side by side: the same bar (7.6 x 25.4 mm), spacing, material (PySPH's: rho 7850 kg/m^3,
G 80 GPa, Mie-Grueneisen c0 3630 m/s, S 1.8, Gamma 1.81, von Mises flow stress 600 MPa), viscosity
(alpha = beta = 0.5) and XSPH (eps 0.5), the same kernel support (4 dx: PySPH's Wendland quintic
at h = 2 dx, grit's cubic spline at h/dx = 2), on the same cores. Prints each code's particles,
steps, wall time and particle-steps per second, and their ratio. PySPH integrates with a
predictor-corrector (two force evaluations per step) at its fixed dt of 1 ns; grit with leap-frog
(one) at its CFL step: the rates are per step as each code takes it. Not part of CI.

    apt-get install python3-pysph                 # once (Debian 12)
    scripts/peers/compare_pysph.py --grit build/cli/grit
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

# PySPH's bar, in grit's scene keys: K = rho c0^2 = 103.4 GPa and G = 80 GPa give E and nu.
RHO, C0, G = 7850.0, 3630.0, 80e9
K = RHO * C0 ** 2
E, NU = 9 * K * G / (3 * K + G), (3 * K - 2 * G) / (2 * (3 * K + G))


def run_pysph(cores, dx, steps):
    env = dict(os.environ, OMP_NUM_THREADS=str(cores))
    with tempfile.TemporaryDirectory() as work:
        cmd = ["/usr/bin/python3", os.path.join(HERE, "pysph_taylor.py"), "--spacing", repr(dx), "--openmp",
               "--max-steps", str(steps), "--disable-output", "-d", os.path.join(work, "out")]
        done = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("PySPH failed:\n" + done.stdout[-3000:] + done.stderr[-3000:])
    total = re.search(r"Total: (\d+)", done.stdout)
    took = re.search(r"Run took: ([0-9.eE+-]+) secs", done.stdout)
    if not total or not took:
        sys.exit("PySPH's output lacks 'Total' or 'Run took':\n" + done.stdout[-3000:])
    return {"particles": int(total.group(1)), "steps": steps, "wall_s": float(took.group(1))}


def run_grit(grit, cores, dx, end_time):
    scene = os.path.join(ROOT, "cases", "taylor_bar_copper_2d.toml")
    sets = {
        "target.resolution": repr(dx), "numerics.smoothing_ratio": "2.0", "end.time": repr(end_time),
        "output.interval": repr(end_time), "output.fields": '["position", "velocity"]',
        "effects": '["elasticity", "plasticity", "artificial_viscosity", "xsph"]',
        "numerics.viscosity_alpha": "0.5", "numerics.viscosity_beta": "0.5", "numerics.xsph_epsilon": "0.5",
        "target.material.density": repr(RHO), "target.material.youngs_modulus": repr(E),
        "target.material.poisson_ratio": repr(NU), "target.material.mie_grueneisen.bulk_sound_speed": repr(C0),
        "target.material.mie_grueneisen.hugoniot_slope": "1.8", "target.material.mie_grueneisen.gruneisen_gamma": "1.81",
        "target.material.flow.A": "600e6", "target.material.flow.B": "0.0", "target.material.flow.C": "0.0",
    }
    with tempfile.TemporaryDirectory() as out:
        cmd = [grit, "run", scene, "--out", out, "--threads", str(cores)]
        for key, value in sets.items():
            cmd += ["--set", f"{key}={value}"]
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit("grit failed:\n" + done.stdout[-3000:] + done.stderr[-3000:])
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
    return {"particles": s["particles"], "steps": s["steps"], "wall_s": s["wall_time_s"]}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--grit", default=os.path.join(ROOT, "build", "cli", "grit"))
    p.add_argument("--cores", type=int, default=2, help="OpenMP threads of both codes")
    p.add_argument("--dx", type=float, default=0.000384848 / 2, help="spacing, m (default half the example's)")
    p.add_argument("--steps", type=int, default=400, help="PySPH's steps")
    p.add_argument("--time", type=float, default=4e-6, help="grit's simulated time, s")
    a = p.parse_args()
    pysph = run_pysph(a.cores, a.dx, a.steps)
    grit = run_grit(a.grit, a.cores, a.dx, a.time)
    print(f"2D elastic-plastic Taylor bar, dx = {a.dx * 1e3:.4f} mm, support 4 dx, {a.cores} threads "
          f"({time.strftime('%Y-%m-%d')})")
    print(f"{'':8} {'particles':>9} {'steps':>6} {'wall s':>8} {'M p-steps/s':>11}")
    rates = {}
    for name, r in (("PySPH", pysph), ("grit", grit)):
        rates[name] = r["particles"] * r["steps"] / r["wall_s"]
        print(f"{name:8} {r['particles']:9d} {r['steps']:6d} {r['wall_s']:8.2f} {rates[name] / 1e6:11.3f}")
    print(f"grit / PySPH: {rates['grit'] / rates['PySPH']:.2f}x per particle-step (PySPH's step is two evaluations)")


if __name__ == "__main__":
    main()
