#!/usr/bin/python3
"""Oblique impact of a rigid sphere (3D) or disc (2D) on an elastic target, against theory.

    scripts/oblique_study.py SCENE --out DIR [--angles 86 82 ...] [--set KEY=VALUE ...] [--grit PATH]
    scripts/oblique_study.py SCENE --out DIR --plot-only        # the sweep in DIR has already run
    scripts/oblique_study.py SCENE --out DIR --angles 82 66 --vary 'contact.damping_ratio=[0,0.3]'

Runs `grit sweep SCENE --vary impactor.0.impact_angle_deg=[...]` into DIR (a stopped sweep resumes),
(with --vary, a grid of those keys and the angles), then reads DIR/sweep.csv and writes DIR/oblique.csv and DIR/oblique.png: for each incidence the
normal coefficient of restitution e, the tangential one e_t, the rebound angle, the spin, the
normalised angles Psi1 and Psi2 and the impulse ratio J_t / (mu J_n), next to the theory of
scripts/oblique_theory.py (Maw, Barber & Fawcett 1976 for a rigid body on an elastic half-space,
docs/oblique-impact.md). The scene's impactor must be a round body with no initial spin moving in
+x and down; its radius is taken from its mass and density. Debian's python3 with numpy and
matplotlib.
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tomllib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oblique_theory as theory  # noqa: E402

DEFAULT_ANGLES = [86, 82, 78, 74, 70, 66, 62, 58, 50, 40, 25, 15]  # deg from the surface


def scene_parameters(scene, overrides):
    """Poisson ratio, friction coefficient, speed, impactor density and dimension of the scene."""
    with open(scene, "rb") as f:
        s = tomllib.load(f)
    values = {}
    for item in overrides:
        key, _, value = item.partition("=")
        values[key] = tomllib.loads(f"v = {value}")["v"]
    target = s["target"]
    material = target.get("material")
    if isinstance(material, str):
        with open(os.path.join(os.path.dirname(scene), target.get("materials", "materials.toml")), "rb") as f:
            table = tomllib.load(f)[material]
    else:
        table = dict(material)
    impactor = s["impactor"][0]
    contact = s.get("contact", {})
    return {
        "nu": values.get("target.material.poisson_ratio", table["poisson_ratio"]),
        "mu": values.get("contact.friction_coefficient", contact.get("friction_coefficient", 0.0)),
        "speed": values.get("impactor.0.speed", impactor["speed"]),
        "density": values.get("impactor.0.density", impactor["density"]),
        "dimension": values.get("target.dimension", target["dimension"]),
    }


def varied_keys(header):
    """The sweep's varied keys other than the impact angle: the columns between run and rebound_vx."""
    keys = header[1:header.index("rebound_vx")]
    return [k for k in keys if k not in ("sample", "impactor.0.impact_angle_deg")]


def measure(row, p, keys=()):
    """One run's rebound in the theory's variables."""
    d = p["dimension"]
    angle = math.radians(float(row["impactor.0.impact_angle_deg"]))
    mass = float(row["impactor_mass"])
    radius = math.sqrt(mass / (math.pi * p["density"])) if d == 2 else (3 * mass / (4 * math.pi * p["density"])) ** (1 / 3)
    vn1, vt1 = p["speed"] * math.sin(angle), p["speed"] * math.cos(angle)
    vx2, vy2, omega = float(row["rebound_vx"]), float(row["rebound_vy"]), float(row["omega_z"])
    e = vy2 / vn1
    vc2 = vx2 + omega * radius  # the contact point, at (0, -R): v + omega x r
    k, mu = theory.kappa(p["nu"]), p["mu"]
    spin = theory.sliding_spin(mu, e, vn1, radius, d)
    return {
        **{k: row[k] for k in keys},
        "impact_angle_deg": math.degrees(angle), "incidence_from_normal_deg": 90 - math.degrees(angle),
        "e_normal": e, "e_tangential": -vc2 / vt1, "rebound_angle_from_normal_deg": math.degrees(math.atan2(vx2, vy2)),
        "omega_z": omega, "sliding_omega": -spin, "omega_over_sliding": -omega / spin,
        "psi1": k * vt1 / (mu * vn1), "psi2": k * vc2 / (mu * vn1),
        "impulse_ratio": (vt1 - vx2) / (mu * (vn1 + vy2)),
        "psi1_sliding_threshold": theory.sliding_threshold(p["nu"], d, e),
        "wall_time_s": float(row["wall_time"]), "radius_m": radius,
    }


def transition(psi1, psi2, e):
    """Psi1 at which the rebound Psi2 rises through -e: the theory's edge of gross sliding (sliding
    lasts to separation iff Psi2 >= -e), found on measured points by linear interpolation."""
    for a, b, pa, pb in zip(psi1, psi1[1:], psi2, psi2[1:]):
        if pa < -e <= pb:
            return a + (b - a) * (-e - pa) / (pb - pa)
    return float("nan")


def plot(rows, p, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    d, nu = p["dimension"], p["nu"]
    psi1 = np.array([r["psi1"] for r in rows])
    e = float(np.mean([r["e_normal"] for r in rows]))
    threshold = theory.sliding_threshold(nu, d, e)
    top = 3.0 * threshold
    t_psi1, t_psi2, t_ratio = theory.curves(nu, d, top)
    line = np.linspace(0.0, top, 50)
    fig, axes = plt.subplots(2, 2, figsize=(12, 9))
    ax = axes.ravel()
    ax[0].plot(t_psi1, t_psi2, "k-", label="theory, e = 1 (Maw et al. 1976, by MDR)")
    ax[0].plot(line, theory.sliding_psi2(line, nu, d, e), "k:", label=f"gross sliding with grit's e = {e:.4f}")
    ax[0].plot(psi1, [r["psi2"] for r in rows], "o", color="C3", label="grit")
    ax[0].axvline(threshold, color="0.6", lw=0.8)
    ax[0].set_xlim(0, top)
    ax[0].set_ylim(-2.5, theory.sliding_psi2(top, nu, d, e) + 0.5)
    ax[0].set_xlabel("normalised incidence  Psi1 = kappa V_t1 / (mu V_n1)")
    ax[0].set_ylabel("normalised rebound  Psi2 = kappa V_c2 / (mu V_n1)")
    ax[0].legend(fontsize=8, loc="upper left")
    ax[1].plot(t_psi1, t_ratio, "k-", label="theory, e = 1")
    ax[1].plot(psi1, [r["impulse_ratio"] for r in rows], "o", color="C3", label="grit: J_t / (mu J_n)")
    ax[1].plot(psi1, [r["omega_over_sliding"] for r in rows], "x", color="C0", label="grit: omega / omega_sliding")
    ax[1].axvline(threshold, color="0.6", lw=0.8)
    ax[1].set_xlim(0, top)
    ax[1].set_ylim(0, 1.1)
    ax[1].set_xlabel("Psi1")
    ax[1].set_ylabel("J_t / (mu J_n);  omega / (mu (1 + e) V_n1 / (K R))")
    ax[1].legend(fontsize=8, loc="lower right")
    with np.errstate(divide="ignore", invalid="ignore"):
        ax[2].plot(t_psi1[1:], -t_psi2[1:] / t_psi1[1:], "k-", label="theory, e = 1")
    ax[2].plot(psi1, [r["e_tangential"] for r in rows], "o", color="C3", label="grit")
    ax[2].set_xscale("log")
    ax[2].set_xlabel("Psi1")
    ax[2].set_ylabel("tangential restitution  e_t = -V_c2 / V_c1")
    ax[2].set_ylim(-1.0, 1.0)
    ax[2].legend(fontsize=8)
    # Rebound angle of the centre from the normal: tan(theta2) = (tan(theta1) - r mu (1 + e)) / e,
    # r = J_t / (mu J_n) (1 in gross sliding; the theory's curve for r below).
    mu = p["mu"]
    incidence = np.array([r["incidence_from_normal_deg"] for r in rows])
    t_incidence = np.degrees(np.arctan(t_psi1 * mu / theory.kappa(nu)))
    tan1 = np.tan(np.radians(t_incidence))
    ax[3].plot(t_incidence, np.degrees(np.arctan((tan1 - t_ratio * mu * 2.0) / 1.0)), "k-", label="theory, e = 1")
    grid = np.linspace(0.0, 89.0, 90)
    ax[3].plot(grid, np.degrees(np.arctan((np.tan(np.radians(grid)) - mu * (1 + e)) / e)), "k:",
               label="gross sliding, grit's e")
    ax[3].plot(incidence, [r["rebound_angle_from_normal_deg"] for r in rows], "o", color="C3", label="grit: rebound angle")
    ax[3].set_xlabel("incidence from the normal (deg)")
    ax[3].set_ylabel("rebound angle of the centre from the normal (deg)")
    ax[3].set_xlim(0, 90)
    ax[3].set_ylim(-10, 90)
    twin = ax[3].twinx()
    twin.plot(incidence, [r["e_normal"] for r in rows], "s", color="C0", ms=4, label="grit: e (normal restitution)")
    twin.set_ylabel("normal restitution e", color="C0")
    twin.set_ylim(0.95, 1.01)
    lines = ax[3].get_legend_handles_labels(), twin.get_legend_handles_labels()
    ax[3].legend(lines[0][0] + lines[1][0], lines[0][1] + lines[1][1], fontsize=8, loc="center right")
    body = "sphere (3D)" if d == 3 else "disc (2D)"
    fig.suptitle(f"Rigid {body} on an elastic target: mu = {p['mu']}, nu = {nu}, V = {p['speed']} m/s "
                 f"(grazing points beyond Psi1 = {top:.0f} in the CSV)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scene")
    parser.add_argument("--out", required=True)
    parser.add_argument("--angles", type=float, nargs="+", default=DEFAULT_ANGLES, help="impact_angle_deg (from the surface)")
    parser.add_argument("--set", action="append", default=[], help="KEY=VALUE, passed to grit sweep")
    parser.add_argument("--vary", action="append", default=[], help="KEY=VALUES, more keys to vary (grit sweep's form)")
    parser.add_argument("--grit", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "cli", "grit"))
    parser.add_argument("--plot-only", action="store_true")
    args = parser.parse_args()

    if not args.plot_only:
        angles = ",".join(f"{a:g}" for a in args.angles)
        command = [args.grit, "sweep", args.scene, "--out", args.out, "--vary", f"impactor.0.impact_angle_deg=[{angles}]"]
        for s in args.set:
            command += ["--set", s]
        for v in args.vary:
            command += ["--vary", v]
        subprocess.run(command, check=True)
    p = scene_parameters(args.scene, args.set)
    with open(os.path.join(args.out, "sweep.csv")) as f:
        reader = csv.DictReader(f)
        keys = varied_keys(reader.fieldnames)
        rows = sorted((measure(r, p, keys) for r in reader if r["end_reason"] == "end.after_contact"),
                      key=lambda r: ([r[k] for k in keys], r["psi1"]))
    if not rows:
        sys.exit(f"oblique_study: no run in {args.out}/sweep.csv ended after contact")
    with open(os.path.join(args.out, "oblique.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"nu {p['nu']}, mu {p['mu']}, chi {theory.chi(p['nu'], p['dimension']):.4f}")
    print(" angle  Psi1    e_n     e_t   Psi2  J_t/muJ_n  omega  omega/sliding  theory(e=1) Psi2, ratio  wall s  " +
          " ".join(keys))
    for r in rows:
        t2, tr = theory.curve(r["psi1"], p["nu"], p["dimension"])
        print(f"{r['impact_angle_deg']:5.1f} {r['psi1']:6.2f} {r['e_normal']:.4f} {r['e_tangential']:+.3f} {r['psi2']:+6.2f} "
              f"{r['impulse_ratio']:8.4f} {r['omega_z']:8.1f} {r['omega_over_sliding']:10.4f}     {t2:+6.2f} {tr:6.3f}"
              f"  {r['wall_time_s']:6.1f}", " ".join(r[k] for k in keys))
    if keys:  # a study of other keys: no single curve to plot
        print(f"wrote {args.out}/oblique.csv")
        return
    e = float(np.mean([r["e_normal"] for r in rows]))
    measured = transition([r["psi1"] for r in rows], [r["psi2"] for r in rows], e)
    predicted = theory.sliding_threshold(p["nu"], p["dimension"], e)
    print(f"gross sliding from Psi1 = {measured:.3f} in grit (Psi2 rising through -e), {predicted:.3f} in theory "
          f"with grit's e: {100 * (measured / predicted - 1):+.1f}%")
    plot(rows, p, os.path.join(args.out, "oblique.png"))
    print(f"wrote {args.out}/oblique.csv and oblique.png")


if __name__ == "__main__":
    main()
