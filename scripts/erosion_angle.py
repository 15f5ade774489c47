#!/usr/bin/env python3
"""Erosion against impact angle, the curve erosion studies plot, from a grit sweep over the impact
angle with random orientations (docs/erosion-angle.md):

    grit sweep cases/square_al6061_2d.toml --out sweeps/angle \
        --vary 'impactor.0.impact_angle_deg=[15,20,30,40,50,60,75,90]' \
        --vary 'impactor.0.theta_deg=uniform(-45,45)' --samples 8 --seed 2026
    scripts/erosion_angle.py sweeps/angle --hardness-gpa 1.05 [--plot docs/erosion-angle.png]
    scripts/erosion_angle.py --self-test

Per angle: the mean erosion ratio (eroded mass / impactor mass) over the orientations, its 95 %
confidence interval (Student t, n - 1 degrees of freedom), and the same for the crater area. Printed
as a table, written to DIR/erosion_angle.csv, plotted against two references normalised to their
own peak: Finnie (1960), micro-cutting by a rigid angular particle, and the correlation of Oka et al.
(2005) for angular particles on a target of Vickers hardness Hv.
"""
import argparse
import csv
import math
import os
import sys

# Two-sided 95 % Student t quantiles, by degrees of freedom (n - 1).
T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228,
       11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131, 19: 2.093, 24: 2.064, 29: 2.045, 39: 2.023}


def t95(dof):
    if dof <= 0:
        return float("nan")
    known = [k for k in T95 if k <= dof]
    return T95[max(known)] if dof < 40 else 1.96 + 2.4 / dof  # conservative between tabulated values


def finnie(alpha_deg):
    """Finnie (1960): Q ~ sin 2a - 3 sin^2 a for tan a <= 1/3, cos^2 a / 3 above (p = 2, psi/l = 1)."""
    a = math.radians(alpha_deg)
    if math.tan(a) <= 1.0 / 3.0:
        return math.sin(2 * a) - 3 * math.sin(a) ** 2
    return math.cos(a) ** 2 / 3.0


def oka(alpha_deg, hardness_gpa):
    """Oka et al. (2005), Wear 259: g(a) = sin^n1 a (1 + Hv (1 - sin a))^n2, Hv in GPa; for angular
    particles n1 = 0.71 Hv^0.14, n2 = 2.4 Hv^-0.94. g(90 deg) = 1."""
    s = math.sin(math.radians(alpha_deg))
    n1 = 0.71 * hardness_gpa ** 0.14
    n2 = 2.4 * hardness_gpa ** -0.94
    return s ** n1 * (1.0 + hardness_gpa * (1.0 - s)) ** n2


def reference_peaks(hardness_gpa):
    """(Finnie's peak, Oka's peak) over 0.1-90 deg in 0.1 deg steps: each curve is shown over its own peak."""
    return (max(finnie(a / 10.0) for a in range(1, 901)), max(oka(a / 10.0, hardness_gpa) for a in range(1, 901)))


def read_sweep(folder):
    rows = []
    with open(os.path.join(folder, "sweep.csv")) as f:
        for r in csv.DictReader(f):
            if r["end_reason"] == "error":
                print(f"erosion_angle: run {r['run']} ended in error: left out", file=sys.stderr)
                continue
            rows.append(r)
    if not rows:
        sys.exit(f"erosion_angle: no run in {folder}/sweep.csv ended normally")
    if "impactor.0.impact_angle_deg" not in rows[0]:
        sys.exit("erosion_angle: the sweep does not vary impactor.0.impact_angle_deg")
    return rows


def mean_ci(values):
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, float("nan"), float("nan")
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    return mean, sd, t95(n - 1) * sd / math.sqrt(n)


def curve(rows):
    by_angle = {}
    for r in rows:
        by_angle.setdefault(float(r["impactor.0.impact_angle_deg"]), []).append(r)
    out = []
    for angle in sorted(by_angle):
        runs = by_angle[angle]
        ratio = [float(r["erosion_per_impactor_mass"]) for r in runs]
        # Crater area per impactor mass is not a sweep column; the crater depth is, and eroded particles.
        depth = [float(r["crater_depth"]) for r in runs]
        m, sd, ci = mean_ci(ratio)
        dm, dsd, dci = mean_ci(depth)
        out.append({"impact_angle_deg": angle, "runs": len(runs), "erosion_ratio_mean": m, "erosion_ratio_sd": sd,
                    "erosion_ratio_ci95": ci, "eroding_runs": sum(1 for v in ratio if v > 0.0),
                    "crater_depth_mean_m": dm, "crater_depth_ci95_m": dci})
    return out


def self_test():
    """The reference curves' defining properties; exits non-zero on the first that fails."""
    def check(ok, what):
        if not ok:
            sys.exit(f"erosion_angle self-test: {what}")
    a = math.degrees(math.atan(1.0 / 3.0))
    check(abs(finnie(a - 1e-9) - finnie(a + 1e-9)) < 1e-8, "Finnie's two branches meet at tan a = 1/3")
    check(abs(finnie(a) - 0.3) < 1e-12, "Finnie at tan a = 1/3 is 0.3")
    peak = max(range(1, 9000), key=lambda k: finnie(k / 100.0)) / 100.0
    check(abs(peak - math.degrees(0.5 * math.atan(2.0 / 3.0))) < 0.011, "Finnie peaks where tan 2a = 2/3 (16.85 deg)")
    check(finnie(90.0) < 1e-30, "Finnie removes nothing at normal incidence")
    check(abs(oka(90.0, 1.05) - 1.0) < 1e-15, "Oka's g(90 deg) = 1")
    check(abs(oka(30.0, 1.0) - 0.5 ** 0.71 * 1.5 ** 2.4) < 1e-12, "Oka at Hv 1 GPa: n1 = 0.71, n2 = 2.4")
    m, sd, ci = mean_ci([1.0, 2.0, 3.0])
    check(m == 2.0 and abs(sd - 1.0) < 1e-15 and abs(ci - 4.303 / math.sqrt(3.0)) < 1e-12,
          "mean, sample deviation and the Student-t interval of 1, 2, 3")
    print("erosion_angle self-test: passed")


def main():
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        return
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweep")
    parser.add_argument("--hardness-gpa", type=float, default=1.05,
                        help="target Vickers hardness for Oka's curve, GPa (Al6061-T6: 107 HV = 1.05 GPa)")
    parser.add_argument("--plot")
    args = parser.parse_args()
    points = curve(read_sweep(args.sweep))
    peak = max(p["erosion_ratio_mean"] for p in points)
    finnie_peak, oka_peak = reference_peaks(args.hardness_gpa)
    for p in points:
        p["normalised"] = p["erosion_ratio_mean"] / peak if peak > 0 else float("nan")
        p["finnie_normalised"] = finnie(p["impact_angle_deg"]) / finnie_peak
        p["oka_normalised"] = oka(p["impact_angle_deg"], args.hardness_gpa) / oka_peak
    with open(os.path.join(args.sweep, "erosion_angle.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(points[0]))
        w.writeheader()
        for p in points:
            w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in p.items()})
    print("| angle (deg) | runs | eroding runs | erosion ratio (mean +- 95 % CI) | normalised | Finnie | Oka | crater depth (um) |")
    print("|---|---|---|---|---|---|---|---|")
    for p in points:
        print(f"| {p['impact_angle_deg']:g} | {p['runs']} | {p['eroding_runs']} | {p['erosion_ratio_mean']:.3g} +- "
              f"{p['erosion_ratio_ci95']:.2g} | {p['normalised']:.2f} | {p['finnie_normalised']:.2f} | "
              f"{p['oka_normalised']:.2f} | {p['crater_depth_mean_m'] * 1e6:.0f} +- {p['crater_depth_ci95_m'] * 1e6:.0f} |")
    best = max(points, key=lambda p: p["erosion_ratio_mean"])
    normal = [p for p in points if p["impact_angle_deg"] == 90.0]
    print(f"peak at {best['impact_angle_deg']:g} deg" +
          (f"; normal incidence {normal[0]['normalised']:.2f} of the peak (Oka: "
           f"{oka(90.0, args.hardness_gpa) / oka_peak:.2f}, Finnie: 0)" if normal else ""))
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        a = [p["impact_angle_deg"] for p in points]
        ax.errorbar(a, [p["normalised"] for p in points],
                    yerr=[p["erosion_ratio_ci95"] / peak for p in points], fmt="o-", capsize=3,
                    label=f"grit, mean of {points[0]['runs']} orientations, 95 % CI")
        fine = [x / 2.0 for x in range(2, 181)]
        ax.plot(fine, [finnie(x) / finnie_peak for x in fine], "--", label="Finnie 1960 (micro-cutting)")
        ax.plot(fine, [oka(x, args.hardness_gpa) / oka_peak for x in fine], ":",
                label=f"Oka et al. 2005, angular, Hv {args.hardness_gpa:g} GPa")
        ax.set_xlabel("impact angle from the surface (deg)")
        ax.set_ylabel("erosion / its peak")
        ax.set_xlim(0, 92)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title(f"erosion ratio at the peak: {peak:.3g} kg/kg")
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)


if __name__ == "__main__":
    main()
