#!/usr/bin/env python3
"""Particle-scale pressure noise of a run, frame by frame, from its result.h5 (docs/energy.md 2b).

    scripts/pressure_noise.py out/a1/result.h5 [--every 10] [--smoothing-ratio 1.3] [--plastic 0.05]
    scripts/pressure_noise.py --self-test

The noise of particle i is its pressure less the kernel-weighted mean of its neighbours' (cubic-spline
weights within 2h, h = smoothing ratio x the file's particle_spacing, the particle itself left out):
a field that varies linearly over the kernel has none in a symmetric neighbourhood, an odd-even
pattern has almost all of its amplitude. Printed per frame for two sets of intact particles (damage
below 1): the loaded region (|p| above --loaded, default 20 MPa) and, where the frames hold the
plastic strain, the plastic zone (above --plastic): the noise's rms, the mean pressure and the share
of particles in tension, which the Johnson-Cook criterion reads through the stress triaxiality.
"""
import argparse
import math
import sys

import numpy as np


def kernel_shape(r, h):
    """The cubic spline's shape (unnormalised: only ratios of weights are used)."""
    q = r / h
    return np.where(q < 1.0, 1.0 - 1.5 * q**2 + 0.75 * q**3, np.where(q < 2.0, 0.25 * (2.0 - q) ** 3, 0.0))


def pairs_within(position, radius):
    """Every pair (i, j), i < j, closer than radius: a cell list of cells `radius` wide, vectorised."""
    cell = np.floor((position - position.min(axis=0)) / radius).astype(np.int64)
    dim = position.shape[1]
    span = cell.max(axis=0) + 3
    key = sum(cell[:, d] * int(np.prod(span[:d])) for d in range(dim))
    order = np.argsort(key, kind="stable")
    sorted_key = key[order]
    found = []
    for offset in np.ndindex(*(3,) * dim):
        shift = sum((offset[d] - 1) * int(np.prod(span[:d])) for d in range(dim))
        lo = np.searchsorted(sorted_key, key + shift, "left")
        hi = np.searchsorted(sorted_key, key + shift, "right")
        count = hi - lo
        i = np.repeat(np.arange(len(key)), count)
        j = order[np.repeat(lo, count) + (np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count))]
        keep = (i < j) & (np.linalg.norm(position[i] - position[j], axis=1) < radius)
        found.append(np.stack([i[keep], j[keep]], axis=1))
    return np.concatenate(found)


def noise(position, pressure, h):
    """p_i minus the kernel-weighted mean of its neighbours' pressures (0 for a particle with none)."""
    pairs = pairs_within(position, 2.0 * h)
    n = len(pressure)
    if len(pairs) == 0:
        return np.zeros(n)
    w = kernel_shape(np.linalg.norm(position[pairs[:, 0]] - position[pairs[:, 1]], axis=1), h)
    weighted, weight = np.zeros(n), np.zeros(n)
    for a, b in ((0, 1), (1, 0)):
        np.add.at(weighted, pairs[:, a], w * pressure[pairs[:, b]])
        np.add.at(weight, pairs[:, a], w)
    mean = np.where(weight > 0.0, weighted / np.maximum(weight, 1e-300), pressure)
    return pressure - mean


def statistics(dev, pressure, selected):
    """rms of the noise, mean pressure, share in tension and count over the selected particles."""
    k = int(selected.sum())
    if k == 0:
        return None
    return (math.sqrt(float((dev[selected] ** 2).mean())), float(pressure[selected].mean()),
            float((pressure[selected] < 0.0).mean()), k)


def frames(path, every, smoothing_ratio, loaded, plastic):
    import h5py
    with h5py.File(path, "r") as f:
        dim = int(f.attrs["dimension"])
        h = smoothing_ratio * float(f.attrs["particle_spacing"])
        names = sorted(f["frames"])
        for name in names[::every]:
            g = f["frames"][name]
            x = g["position"][:, :dim]
            p = g["pressure"][:]
            intact = g["damage"][:] < 1.0 if "damage" in g else np.ones(len(p), bool)
            dev = noise(x, p, h)
            row = {"frame": name, "time": float(g.attrs["time"]),
                   "loaded": statistics(dev, p, intact & (np.abs(p) > loaded))}
            if "plastic_strain" in g:
                row["plastic"] = statistics(dev, p, intact & (g["plastic_strain"][:] > plastic))
            yield row


def self_test():
    """A square lattice: a linear pressure has no noise inside (symmetric neighbourhoods), an added
    odd-even pattern of amplitude A gives the same noise as the pattern alone (the measure is
    linear), between 0.5 A and 2 A inside; the cell list finds exactly the pairs a brute-force search
    finds in a random cloud."""
    dx, h = 1.0, 1.3
    ij = np.array([(i, j) for i in range(20) for j in range(20)], float)
    x = ij * dx
    inside = np.all((ij >= 3) & (ij <= 16), axis=1)
    linear = 1e8 + 3e7 * x[:, 0] - 2e7 * x[:, 1]
    pattern = 5e6 * (-1.0) ** (ij[:, 0] + ij[:, 1])
    d_linear = noise(x, linear, h)
    d_both = noise(x, linear + pattern, h)
    d_pattern = noise(x, pattern, h)
    rng = np.random.default_rng(1)
    cloud = rng.random((300, 2))
    found = {tuple(q) for q in pairs_within(cloud, 0.1)}
    brute = {(a, b) for a in range(300) for b in range(a + 1, 300) if np.linalg.norm(cloud[a] - cloud[b]) < 0.1}
    ok = (found == brute and np.abs(d_linear[inside]).max() < 1e-6 * 1e8 and np.abs(d_both - d_pattern - d_linear).max() < 1e-6
          and 0.5 * 5e6 < np.abs(d_pattern[inside]).min() and np.abs(d_pattern[inside]).max() < 2.0 * 5e6)
    if not ok:
        sys.exit("pressure_noise self-test failed")
    print("pressure_noise self-test: passed")


def main():
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        return
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("result", help="result.h5")
    parser.add_argument("--every", type=int, default=10, help="every n-th frame")
    parser.add_argument("--smoothing-ratio", type=float, default=1.3, help="h / dx of the run (the default numerics')")
    parser.add_argument("--loaded", type=float, default=20e6, help="Pa: |p| above this is the loaded region")
    parser.add_argument("--plastic", type=float, default=0.05, help="plastic strain above this is the plastic zone")
    args = parser.parse_args()
    print("| t (us) | loaded: noise rms (MPa) | mean p (MPa) | in tension | n | plastic zone: noise rms (MPa) | mean p (MPa) | in tension | n |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for row in frames(args.result, args.every, args.smoothing_ratio, args.loaded, args.plastic):
        cells = []
        for key in ("loaded", "plastic"):
            s = row.get(key)
            cells += ([f"{s[0] / 1e6:.0f}", f"{s[1] / 1e6:.0f}", f"{100 * s[2]:.0f} %", str(s[3])] if s else ["", "", "", "0"])
        print(f"| {row['time'] * 1e6:.1f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
