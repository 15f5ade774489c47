#!/usr/bin/env python3
"""Erosion against impact angle from repeated impacts: one `[sequence]` run per angle on the same
target strip, compared at the end of the sequence rather than after one impact (docs/erosion-angle.md,
"Repeated impacts").

    for a in 15 30 60 90; do
      grit run cases/sequence_square_al6061_2d.toml --out seq/a$a --set target.resolution=100e-6 \
          --set sequence.impacts=16 --set impactor.0.impact_angle_deg=$a
    done
    scripts/sequence_erosion.py seq/a15 seq/a30 seq/a60 seq/a90 [--plot seq/erosion.png]
    scripts/sequence_erosion.py --self-test

Per folder (its sequence.h5): the impact angle, the impacts, the impacts before the first removal
(the incubation), the cumulative eroded mass, and the erosion ratio (eroded mass / impactor mass)
per impact over the whole sequence and over its second half, the estimate of the steady state
that erosion tests measure (Oka et al. 2005 report steady-state rates). Normalised by the largest
second-half rate, beside Finnie's and Oka's curves normalised to their own peaks.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from erosion_angle import finnie, oka, reference_peaks  # noqa: E402  (the references, one implementation)


def summarise(folder):
    import h5py
    from grit_table import read_columns  # the one reader of grit's column tables
    with h5py.File(os.path.join(folder, "sequence.h5"), "r") as f:
        columns, _, _ = read_columns(f)
    masses = [float(m) for m in columns["eroded_mass"]]
    if not masses:
        sys.exit(f"sequence_erosion: {folder}/sequence.h5 has no impact")
    n = len(masses)
    half = masses[n // 2:]
    first = next((k + 1 for k, m in enumerate(masses) if m > 0.0), None)
    return {"folder": folder, "angle": float(columns["impact_angle_deg"][0]), "impacts": n,
            "incubation": (first - 1) if first else n, "cumulative": sum(masses),
            "per_impact": sum(masses) / n, "second_half": sum(half) / len(half),
            "history": [sum(masses[:k + 1]) for k in range(n)]}


def table(folders, impactor_mass, hardness_gpa):
    runs = sorted((summarise(f) for f in folders), key=lambda s: s["angle"])
    peak = max(s["second_half"] for s in runs) or 1.0
    f_peak, o_peak = reference_peaks(hardness_gpa)
    for s in runs:
        s["ratio"], s["ratio_second_half"] = s["per_impact"] / impactor_mass, s["second_half"] / impactor_mass
        s["relative"] = s["second_half"] / peak
        s["finnie"], s["oka"] = finnie(s["angle"]) / f_peak, oka(s["angle"], hardness_gpa) / o_peak
    return runs


def self_test():
    """Two constructed sequences: 4 impacts at 30 deg removing 0, 0, 1, 3 g/m and 4 at 90 deg removing
    0, 2, 2, 2 g/m: incubation 2 and 1, second-half rates 2 and 2 g/m per impact, cumulative 4 and 6."""
    import tempfile
    import h5py
    with tempfile.TemporaryDirectory() as tmp:
        folders = []
        for angle, masses in ((30, [0.0, 0.0, 1e-3, 3e-3]), (90, [0.0, 2e-3, 2e-3, 2e-3])):
            d = os.path.join(tmp, f"a{angle}")
            os.makedirs(d)
            with h5py.File(os.path.join(d, "sequence.h5"), "w") as f:  # grit's column table, as grit writes it
                f.attrs["columns"] = ["impact", "impact_angle_deg", "eroded_mass"]
                for name, values, unit in (("impact", [1, 2, 3, 4], "1"), ("impact_angle_deg", [float(angle)] * 4, "deg"),
                                           ("eroded_mass", masses, "kg/m")):
                    f[name] = values
                    f[name].attrs["unit"] = unit
            folders.append(d)
        runs = table(folders, 0.2, 1.05)
    a, b = runs
    ok = (a["angle"] == 30 and a["incubation"] == 2 and abs(a["cumulative"] - 4e-3) < 1e-15
          and abs(a["second_half"] - 2e-3) < 1e-15 and b["incubation"] == 1 and abs(b["cumulative"] - 6e-3) < 1e-15
          and abs(b["ratio_second_half"] - 1e-2) < 1e-15 and a["relative"] == 1.0 and b["relative"] == 1.0
          and abs(b["oka"] - 1.0 / max(oka(x / 10.0, 1.05) for x in range(1, 901))) < 1e-12 and b["finnie"] < 1e-12
          and a["history"] == [0.0, 0.0, 1e-3, 4e-3])
    if not ok:
        sys.exit(f"sequence_erosion self-test failed: {runs}")
    print("sequence_erosion self-test: passed")


def main():
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        return
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folders", nargs="+", help="sequence run folders, one impact angle each")
    parser.add_argument("--impactor-mass", type=float, default=0.17935994,
                        help="kg/m (2D) or kg: the erodent's mass (default: the A1 square's)")
    parser.add_argument("--hardness-gpa", type=float, default=1.05, help="the target's Vickers hardness for Oka's curve")
    parser.add_argument("--plot", help="draw the cumulative eroded mass against the impact number")
    args = parser.parse_args()
    runs = table(args.folders, args.impactor_mass, args.hardness_gpa)
    print("| angle (deg) | impacts | before the first removal | cumulative (g/m) | ratio per impact (kg/kg) | "
          "second half | / largest | Finnie / peak | Oka / peak |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for s in runs:
        print(f"| {s['angle']:.0f} | {s['impacts']} | {s['incubation']} | {s['cumulative'] * 1e3:.3f} | "
              f"{s['ratio']:.2e} | {s['ratio_second_half']:.2e} | {s['relative']:.2f} | {s['finnie']:.2f} | {s['oka']:.2f} |")
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        for s in runs:
            ax.plot(range(1, s["impacts"] + 1), [m * 1e3 for m in s["history"]], marker="o", label=f"{s['angle']:.0f} deg")
        ax.set_xlabel("impact")
        ax.set_ylabel("cumulative eroded mass (g/m)")
        ax.set_title("repeated impacts on one target, by impact angle")
        ax.legend()
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
        print(f"wrote {args.plot}")


if __name__ == "__main__":
    main()
