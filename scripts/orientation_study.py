#!/usr/bin/env python3
"""Resolution study of orientation means: the same random orientations at each spacing
(docs/validation.md section 5). One sweep per spacing, all with the same seed, so that sample k has
the same orientation in every folder:

    for dx in 100e-6 62.5e-6 50e-6; do
      grit sweep cases/square_al6061_2d.toml --out study/dx$dx --set target.resolution=$dx \
          --set 'end={time=100e-6}' --vary 'impactor.0.theta_deg=uniform(-45,45)' --samples 8 --seed 2026
    done
    scripts/orientation_study.py study/dx100e-6 study/dx62.5e-6 study/dx50e-6 [--out study/orientation.csv]
    scripts/orientation_study.py --self-test

A single orientation's eroded mass is a threshold event (a chip tears off by the reading time or does
not), which no spacing converges; erosion studies report the mean over many particles. Per folder:
the mean over the orientations of each quantity, with its 95 % confidence interval (Student t). Between
neighbouring folders: the change of the mean relative to the finer one, and the paired difference
(sample k against sample k) with its 95 % interval, which says whether the change is more than the
orientations' scatter. Where the sweep kept each run's result.h5, also the omega_z after the
first contact and the number of contact episodes (scripts/contact_episodes.py): an angular particle
that leaves its first contact still moving down strikes again with its next corner.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from erosion_angle import mean_ci  # noqa: E402  (one implementation of the Student-t interval)
import contact_episodes  # noqa: E402

QUANTITIES = [  # column of sweep.csv, printed name, factor to the printed unit
    ("eroded_mass", "eroded (g/m)", 1e3),
    ("crater_depth", "depth (um)", 1e6),
    ("rebound_speed", "rebound (m/s)", 1.0),
    ("omega_z", "omega_z (rad/s)", 1.0),
    # from each run's result.h5 series (scripts/contact_episodes.py), where the sweep kept them:
    ("first_omega_z", "omega_z after the first contact (rad/s)", 1.0),
    ("contacts", "contact episodes", 1.0),
]


def read_runs(folder):
    """sample index -> row, for the runs that ended normally (an errored run is left out, with a word)."""
    rows = {}
    with open(os.path.join(folder, "sweep.csv")) as f:
        for r in csv.DictReader(f):
            if r["end_reason"] == "error":
                print(f"orientation_study: {folder} run {r['run']} ended in error: left out", file=sys.stderr)
                continue
            result = os.path.join(folder, "runs", f"{int(r['run']):04d}", "result.h5")
            if os.path.exists(result):
                found = contact_episodes.describe(result)
                r["contacts"] = len(found)
                r["first_omega_z"] = found[0]["impactors"][0]["angular_velocity"][2] if found else float("nan")
            rows[int(r["sample"])] = r
    if not rows:
        sys.exit(f"orientation_study: no run in {folder}/sweep.csv ended normally")
    return rows


def summarise(folders):
    levels = [read_runs(f) for f in folders]
    quantities = [q for q in QUANTITIES if all(q[0] in r for runs in levels for r in runs.values())]
    table = []
    for folder, runs in zip(folders, levels):
        row = {"folder": folder, "runs": len(runs),
               "eroding_runs": sum(1 for r in runs.values() if float(r["eroded_mass"]) > 0.0)}
        for key, _, _ in quantities:
            m, sd, ci = mean_ci([float(r[key]) for r in runs.values()])
            row[key + "_mean"], row[key + "_ci95"] = m, ci
        table.append(row)
    pairs = []
    for (coarse, fine), (a, b) in zip(zip(levels, levels[1:]), zip(folders, folders[1:])):
        common = sorted(set(coarse) & set(fine))
        pair = {"coarse": a, "fine": b, "paired_runs": len(common)}
        for key, _, _ in quantities:
            d = [float(fine[k][key]) - float(coarse[k][key]) for k in common]
            m, sd, ci = mean_ci(d) if d else (float("nan"),) * 3
            fine_mean = sum(float(fine[k][key]) for k in common) / len(common) if common else float("nan")
            pair[key + "_change"] = m / abs(fine_mean) if fine_mean else float("nan")
            pair[key + "_diff_mean"], pair[key + "_diff_ci95"] = m, ci
        pairs.append(pair)
    return table, pairs, quantities


def self_test():
    """Two constructed levels of three samples: known means, intervals and paired differences, and
    each run's first contact read from a constructed series."""
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        folders = []
        for name, masses in (("coarse", [1e-3, 2e-3, 3e-3]), ("fine", [2e-3, 3e-3, 4e-3])):
            os.makedirs(os.path.join(tmp, name))
            with open(os.path.join(tmp, name, "sweep.csv"), "w") as f:
                f.write("run,sample,eroded_mass,crater_depth,rebound_speed,omega_z,end_reason\n")
                for k, m in enumerate(masses):
                    f.write(f"{k},{k},{m},1e-4,10,-3000,end.time\n")
                    # one contact, then a second: the first leaves omega_z = -1000 (k + 1) in the coarse,
                    # -1000 (k + 2) in the fine folder
                    run = os.path.join(tmp, name, "runs", f"{k:04d}")
                    os.makedirs(run)
                    first = -1000.0 * (k + 1 + (name == "fine"))
                    contact_episodes.write_series(os.path.join(run, "result.h5"), [0.0, 1e-6, 5e-6, 6e-6, 9e-6],
                                                  [1, 0, 0, 1, 0], [[0.0] * 3] * 5,
                                                  [[0, 0, 0], [0, 0, first], [0, 0, first], [0, 0, 0], [0, 0, -3000]])
                f.write("3,3,9,9,9,9,error\n")
            folders.append(os.path.join(tmp, name))
        table, pairs, quantities = summarise(folders)
    ok = (table[0]["runs"] == 3 and abs(table[0]["eroded_mass_mean"] - 2e-3) < 1e-15
          and abs(table[0]["eroded_mass_ci95"] - 4.303e-3 / math.sqrt(3.0)) < 1e-15
          and abs(pairs[0]["eroded_mass_diff_mean"] - 1e-3) < 1e-15 and pairs[0]["eroded_mass_diff_ci95"] < 1e-15
          and abs(pairs[0]["eroded_mass_change"] - 1.0 / 3.0) < 1e-12 and pairs[0]["omega_z_change"] == 0.0
          and len(quantities) == len(QUANTITIES) and table[0]["contacts_mean"] == 2.0
          and table[0]["first_omega_z_mean"] == -2000.0 and pairs[0]["first_omega_z_diff_mean"] == -1000.0
          and pairs[0]["first_omega_z_diff_ci95"] == 0.0)
    if not ok:
        sys.exit(f"orientation_study self-test failed: {table} {pairs}")
    print("orientation_study self-test: passed")


def main():
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        return
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folders", nargs="+", help="sweep folders, coarse to fine, same seed and samples")
    parser.add_argument("--out", help="write the per-folder table as CSV")
    args = parser.parse_args()
    table, pairs, quantities = summarise(args.folders)
    print("| folder | runs | eroding | " + " | ".join(f"{name} mean +- 95 % CI" for _, name, _ in quantities) + " |")
    print("|---" * (3 + len(quantities)) + "|")
    for row in table:
        cells = [f"{row[k + '_mean'] * u:.4g} +- {row[k + '_ci95'] * u:.2g}" for k, _, u in quantities]
        print(f"| {row['folder']} | {row['runs']} | {row['eroding_runs']} | " + " | ".join(cells) + " |")
    for p in pairs:
        cells = [f"{name} {p[k + '_change'] * 100:+.1f} % (paired {p[k + '_diff_mean'] * u:+.3g} +- "
                 f"{p[k + '_diff_ci95'] * u:.2g})" for k, name, u in quantities]
        print(f"{p['coarse']} -> {p['fine']} ({p['paired_runs']} pairs): " + "; ".join(cells))
    if args.out:
        with open(args.out, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(table[0]))
            w.writeheader()
            for row in table:
                w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in row.items()})


if __name__ == "__main__":
    main()
