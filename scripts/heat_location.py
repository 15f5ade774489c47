#!/usr/bin/env python3
"""Where a run's dissipation sits: each energy-ledger field of one frame, summed over bands of
plastic strain (docs/energy.md 2b and 3).

    grit run cases/square_al6061_2d.toml --out out/a1 \
        --set 'output.fields=["position","mass","plastic_strain","plastic_work","viscous_heat","density_reset_heat"]'
    scripts/heat_location.py out/a1/result.h5 [--frame -1] [--bands 0.01 0.05 1]
    scripts/heat_location.py --self-test

The ledger's fields are per unit mass (J/kg); times the particle masses (the `mass` field, which the
run must write) they are the energy each band holds, J (J/m in 2D). A numerical line (viscosity,
density resets, artificial stress) that sits where the plastic work sits is dissipation in the shear
bands, where h is the bands' width; one spread through the bulk would be a lattice mode.
"""
import argparse
import os
import sys
import tempfile

import numpy as np

# Ledger fields (sph/particles.hpp), in the order printed, with a short name.
FIELDS = [("plastic_work", "plastic"), ("fracture_energy", "fracture"), ("viscous_heat", "viscosity"),
          ("density_reset_heat", "resets"), ("artificial_stress_work", "art. stress"), ("xsph_work", "xsph")]


def read_frame(path, frame):
    import h5py

    with h5py.File(path, "r") as f:
        names = sorted(f["frames"].keys())
        if not names:
            sys.exit(f"heat_location: {path} has no frame")
        try:
            g = f["frames"][names[frame]]
        except IndexError:
            sys.exit(f"heat_location: {path} has {len(names)} frames; --frame {frame} is none of them")
        for need in ("mass", "plastic_strain"):
            if need not in g:
                sys.exit(f"heat_location: {path} frame {names[frame]} lacks the field '{need}': add it to the scene's "
                         "output.fields (e.g. --set 'output.fields=[\"position\",\"mass\",\"plastic_strain\",...]')")
        data = {k: g[k][:] for k in ["mass", "plastic_strain"] + [name for name, _ in FIELDS] if k in g}
        data["time"] = float(g.attrs["time"])
        data["dimension"] = int(f.attrs["dimension"])
    return data


def bands(data, edges):
    """Rows (label, particles, {field: energy}) per plastic-strain band, then the total."""
    eps, m = data["plastic_strain"], data["mass"]
    present = [(name, short) for name, short in FIELDS if name in data]
    limits = [0.0] + list(edges) + [np.inf]
    rows = []
    for lo, hi in zip(limits[:-1], limits[1:]):
        inside = (eps >= lo) & (eps < hi)
        label = f"{lo:g} <= eps_p < {hi:g}" if np.isfinite(hi) else f"eps_p >= {lo:g}"
        rows.append((label, int(inside.sum()), {name: float((data[name][inside] * m[inside]).sum()) for name, _ in present}))
    rows.append(("all", len(eps), {name: float((data[name] * m).sum()) for name, _ in present}))
    return present, rows


def report(data, edges):
    unit = "J/m" if data["dimension"] == 2 else "J"
    present, rows = bands(data, edges)
    total = rows[-1]
    print(f"t = {data['time'] * 1e6:.2f} us, {total[1]} particles; energy per band in {unit} (share of the line's total)")
    print(f"{'band':>22} {'particles':>14}" + "".join(f" {short:>17}" for _, short in present))
    for label, count, energy in rows:
        cells = ""
        for name, _ in present:
            whole = total[2][name]
            share = f"({100.0 * energy[name] / whole:3.0f}%)" if whole != 0.0 else "      "
            cells += f" {energy[name]:10.4g} {share}"
        print(f"{label:>22} {count:7d} ({100.0 * count / total[1]:4.1f}%)" + cells)


def self_test():
    import h5py

    # Four particles of 2 kg: two in a band (eps_p 0.2), two in the bulk; viscous heat 3 J/kg in the
    # band, 1 J/kg outside; no fracture field: its column is absent.
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "result.h5")
        with h5py.File(path, "w") as f:
            f.attrs["dimension"] = 2
            g = f.create_group("frames/000000")
            g.attrs["time"] = 1e-5
            g["mass"] = np.full(4, 2.0)
            g["plastic_strain"] = np.array([0.2, 0.2, 0.0, 0.001])
            g["plastic_work"] = np.array([10.0, 10.0, 0.0, 0.0])
            g["viscous_heat"] = np.array([3.0, 3.0, 1.0, 1.0])
        data = read_frame(path, -1)
        present, rows = bands(data, [0.01, 0.05])
        assert [name for name, _ in present] == ["plastic_work", "viscous_heat"], present
        assert [r[1] for r in rows] == [2, 0, 2, 4], rows
        assert rows[2][2]["viscous_heat"] == 12.0 and rows[0][2]["viscous_heat"] == 4.0, rows
        assert rows[-1][2]["plastic_work"] == 40.0, rows
        report(data, [0.01, 0.05])
    print("heat_location: self-test passed")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("result", nargs="?", help="result.h5")
    parser.add_argument("--frame", type=int, default=-1, help="frame index (default: the last)")
    parser.add_argument("--bands", type=float, nargs="+", default=[0.01, 0.05, 1.0],
                        help="plastic-strain band edges, ascending")
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    if not args.result:
        parser.error("give a result.h5 (or --self-test)")
    if any(b <= a for a, b in zip(args.bands, args.bands[1:])) or args.bands[0] <= 0.0:
        parser.error(f"--bands must be positive and ascending, got {args.bands}")
    report(read_frame(args.result, args.frame), args.bands)


if __name__ == "__main__":
    main()
