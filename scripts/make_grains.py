#!/usr/bin/python3
"""Write the impactor shapes shipped in cases/shapes/ (coordinates in millimetres).

    scripts/make_grains.py [output_dir]     # default: cases/shapes next to this script (Debian python3 + numpy)

Deterministic: fixed points and a fixed random seed, so rerunning reproduces the
files byte for byte. Only numpy is needed; the convex hull and the ear clipping
are written here. See cases/shapes/README.md for what each shape is.
"""
import math
import os
import struct
import sys

import numpy as np

SQUARE_SIDE_MM = 4.78          # Dong et al. 2016, section 4.1 (case A1)
RHOMBUS_TIP_DEG = 60.0         # our choice for section 4.2 (the paper's geometry is not known)
SEED = 2016                    # the faceted grain's random points
WALL_MM = (30.0, 4.0, 30.0)    # rigid wall of the Taylor bar cases: x, y (thickness), z
ROUND_RADIUS_MM = 2.5          # sphere and disc of the oblique-impact cases (a 5 mm bead)
SPHERE_SUBDIVISIONS = 4        # icosphere: 20 * 4^4 = 5120 facets
DISC_SIDES = 256

# A hand-drawn irregular outline with two re-entrant corners (counter-clockwise, mm).
CONCAVE_MM = [(-2.6, -1.9), (1.4, -2.4), (2.8, -0.6), (1.2, 0.2), (2.3, 2.1),
              (-0.4, 2.6), (-1.1, 0.9), (-2.9, 0.7)]

# A sharp sliver: a tip at +x, a blunt back at -x, a thin cross-section (mm).
SHARD_MM = [(3.2, 0.15, 0.1), (-1.2, -0.6, -0.25), (-1.0, 0.7, -0.2), (-1.3, 0.1, 0.45),
            (-0.9, 0.4, 0.3), (0.6, -0.3, 0.35), (0.9, 0.5, -0.3), (1.5, 0.05, -0.2)]


# ---------------------------------------------------------------- geometry
def convex_hull(points):
    """Incremental 3D hull. Returns (vertices, outward counter-clockwise triangles)."""
    p = np.asarray(points, dtype=float)
    scale = np.ptp(p, axis=0).max()
    eps = 1e-12 * scale ** 3
    i0 = 0
    i1 = int(np.argmax(np.linalg.norm(p - p[i0], axis=1)))
    line = p[i1] - p[i0]
    i2 = int(np.argmax(np.linalg.norm(np.cross(p - p[i0], line), axis=1)))
    normal = np.cross(p[i1] - p[i0], p[i2] - p[i0])
    i3 = int(np.argmax(np.abs((p - p[i0]) @ normal)))
    tet = [i0, i1, i2, i3]
    inside = p[tet].mean(axis=0)

    def oriented(a, b, c):
        n = np.cross(p[b] - p[a], p[c] - p[a])
        return (a, b, c) if n @ (p[a] - inside) > 0 else (a, c, b)

    faces = [oriented(i0, i1, i2), oriented(i0, i1, i3), oriented(i0, i2, i3), oriented(i1, i2, i3)]
    for k in range(len(p)):
        if k in tet:
            continue
        visible = [f for f in faces
                   if np.cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]) @ (p[k] - p[f[0]]) > eps]
        if not visible:
            continue  # inside the current hull
        edges = {(f[i], f[(i + 1) % 3]) for f in visible for i in range(3)}
        horizon = [(a, b) for (a, b) in edges if (b, a) not in edges]
        faces = [f for f in faces if f not in visible] + [(a, b, k) for (a, b) in horizon]
    used = sorted({i for f in faces for i in f})
    index = {old: new for new, old in enumerate(used)}
    return p[used], [tuple(index[i] for i in f) for f in faces]


def ear_clip(polygon):
    """Triangles (counter-clockwise) of a simple counter-clockwise polygon."""
    pts = [np.asarray(v, dtype=float) for v in polygon]
    left = list(range(len(pts)))
    triangles = []

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    while len(left) > 3:
        for n in range(len(left)):
            i, j, k = left[n - 1], left[n], left[(n + 1) % len(left)]
            if cross(pts[i], pts[j], pts[k]) <= 0:
                continue  # reflex corner: not an ear
            if any(cross(pts[i], pts[j], pts[m]) >= 0 and cross(pts[j], pts[k], pts[m]) >= 0
                   and cross(pts[k], pts[i], pts[m]) >= 0 for m in left if m not in (i, j, k)):
                continue  # another corner inside
            triangles.append((i, j, k))
            left.pop(n)
            break
        else:
            raise ValueError("polygon is not simple")
    triangles.append(tuple(left))
    return triangles


def prism(polygon, thickness):
    """Closed, outward-wound prism of a counter-clockwise polygon, z in [-t/2, t/2]."""
    n = len(polygon)
    h = 0.5 * thickness
    vertices = [(x, y, -h) for x, y in polygon] + [(x, y, h) for x, y in polygon]
    caps = ear_clip(polygon)
    triangles = [(a + n, b + n, c + n) for a, b, c in caps] + [(a, c, b) for a, b, c in caps]
    for i in range(n):
        j = (i + 1) % n
        triangles += [(i, j, j + n), (i, j + n, i + n)]
    return np.asarray(vertices), triangles


def signed_area(polygon):
    return 0.5 * sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(polygon, polygon[1:] + polygon[:1]))


# ---------------------------------------------------------------- writers
def write_polygon(path, vertices, comment):
    with open(path, "w") as out:
        for line in comment:
            out.write(f"# {line}\n")
        for x, y in vertices:
            out.write(f"{x!r} {y!r}\n")


def write_obj(path, vertices, triangles, comment):
    with open(path, "w") as out:
        for line in comment:
            out.write(f"# {line}\n")
        for v in vertices:
            out.write("v {:.12g} {:.12g} {:.12g}\n".format(*v))
        for t in triangles:
            out.write("f {} {} {}\n".format(*(i + 1 for i in t)))


def facet_normal(vertices, t):
    n = np.cross(vertices[t[1]] - vertices[t[0]], vertices[t[2]] - vertices[t[0]])
    return n / np.linalg.norm(n)


def write_ascii_stl(path, vertices, triangles, name):
    with open(path, "w") as out:
        out.write(f"solid {name}\n")
        for t in triangles:
            out.write("  facet normal {:.9e} {:.9e} {:.9e}\n    outer loop\n".format(*facet_normal(vertices, t)))
            for i in t:
                out.write("      vertex {:.12g} {:.12g} {:.12g}\n".format(*vertices[i]))
            out.write("    endloop\n  endfacet\n")
        out.write(f"endsolid {name}\n")


def write_binary_stl(path, vertices, triangles, header):
    with open(path, "wb") as out:
        out.write(header.encode("ascii")[:80].ljust(80, b" "))
        out.write(struct.pack("<I", len(triangles)))
        for t in triangles:
            out.write(struct.pack("<3f", *facet_normal(vertices, t)))
            for i in t:
                out.write(struct.pack("<3f", *vertices[i]))
            out.write(struct.pack("<H", 0))


def icosphere(subdivisions):
    """Unit icosahedron with each face split in four `subdivisions` times, vertices on the unit sphere."""
    t = (1.0 + math.sqrt(5.0)) / 2.0
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
         (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    v = [np.array(p, dtype=float) / np.linalg.norm(p) for p in v]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
         (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
         (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        middle = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                m = v[a] + v[b]
                v.append(m / np.linalg.norm(m))
                middle[key] = len(v) - 1
            return middle[key]

        g = []
        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            g += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = g
    return np.array(v), f


def mesh_volume_and_inertia(vertices, triangles):
    """Volume and inertia tensor (unit density, about the origin) of a closed outward-wound mesh,
    summed over the tetrahedra (origin, a, b, c)."""
    volume, second = 0.0, np.zeros((3, 3))
    for t in triangles:
        a, b, c = (vertices[i] for i in t)
        dv = np.dot(a, np.cross(b, c)) / 6.0
        volume += dv
        s = a + b + c
        second += dv / 20.0 * (np.outer(a, a) + np.outer(b, b) + np.outer(c, c) + np.outer(s, s))
    return volume, np.trace(second) * np.eye(3) - second


# ---------------------------------------------------------------- shapes
def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "cases", "shapes")
    os.makedirs(out_dir, exist_ok=True)
    made_by = "made by scripts/make_grains.py; coordinates in mm"

    h = 0.5 * SQUARE_SIDE_MM
    write_polygon(os.path.join(out_dir, "square.xy"), [(-h, -h), (h, -h), (h, h), (-h, h)],
                  [f"square, side {SQUARE_SIDE_MM} mm (Dong et al. 2016, section 4.1)", made_by])

    # Same area as the square (so the same mass per metre for the same steel):
    # side s with s^2 sin(tip) = a^2; long diagonal along x through the tips.
    tip = math.radians(RHOMBUS_TIP_DEG)
    side = SQUARE_SIDE_MM / math.sqrt(math.sin(tip))
    d1, d2 = 2 * side * math.cos(tip / 2), 2 * side * math.sin(tip / 2)
    write_polygon(os.path.join(out_dir, "rhombus.xy"), [(d1 / 2, 0.0), (0.0, d2 / 2), (-d1 / 2, 0.0), (0.0, -d2 / 2)],
                  [f"rhombus, {RHOMBUS_TIP_DEG:g} deg tips on the x axis, area {SQUARE_SIDE_MM}^2 mm^2 "
                   f"(the square's); diagonals {d1:.6f} and {d2:.6f} mm", made_by])

    assert signed_area(CONCAVE_MM) > 0
    write_polygon(os.path.join(out_dir, "concave.xy"), CONCAVE_MM,
                  ["irregular concave outline, two re-entrant corners, hand-drawn", made_by])

    vertices, triangles = convex_hull(SHARD_MM)
    write_ascii_stl(os.path.join(out_dir, "shard.stl"), vertices, triangles, "shard_mm_make_grains_py")

    rng = np.random.default_rng(SEED)
    directions = rng.normal(size=(40, 3))
    directions /= np.linalg.norm(directions, axis=1)[:, None]
    radii = rng.uniform(0.85, 1.0, size=(40, 1))
    points = directions * radii * np.array([1.6, 1.2, 0.9])
    vertices, triangles = convex_hull(points)
    write_obj(os.path.join(out_dir, "faceted_grain.obj"), vertices, triangles,
              [f"faceted irregular grain: convex hull of 40 random points (seed {SEED}) near an ellipsoid "
               "with semi-axes 1.6 x 1.2 x 0.9 mm", f"{len(vertices)} vertices, {len(triangles)} triangles", made_by])

    # The rigid wall (an [[impactor]] with fixed = true): a rectangle in 2D, a box in 3D, centred on
    # the origin, its top face at y = +WALL_MM[1] / 2.
    wx, wy, wz = (0.5 * w for w in WALL_MM)
    rectangle = [(-wx, -wy), (wx, -wy), (wx, wy), (-wx, wy)]
    write_polygon(os.path.join(out_dir, "wall.xy"), rectangle,
                  [f"rigid wall, {WALL_MM[0]:g} x {WALL_MM[1]:g} mm, centred, faces along x and y", made_by])
    vertices, triangles = prism(rectangle, WALL_MM[2])
    write_ascii_stl(os.path.join(out_dir, "wall.stl"), vertices, triangles, "wall_mm_make_grains_py")

    vertices, triangles = prism(CONCAVE_MM, 2.0)
    write_binary_stl(os.path.join(out_dir, "notched_prism.stl"), vertices, triangles,
                     "notched prism: concave.xy extruded 2 mm, z in [-1, 1]; mm; scripts/make_grains.py")

    # The sphere and the disc of the oblique-impact cases, scaled so that the facets enclose exactly
    # the volume (area) of the round body of radius R: the mass is then exact, and the inertia
    # follows to well within 0.5% (printed; tests/rigid/shipped_shapes_test.cpp checks both).
    r = ROUND_RADIUS_MM
    unit, triangles = icosphere(SPHERE_SUBDIVISIONS)
    volume, _ = mesh_volume_and_inertia(unit, triangles)
    vertices = unit * r * (4.0 / 3.0 * math.pi / volume) ** (1.0 / 3.0)
    volume, inertia = mesh_volume_and_inertia(vertices, triangles)
    print(f"sphere.obj: volume {volume / (4 / 3 * math.pi * r**3) - 1:+.2e}, inertia "
          f"{inertia[0, 0] / (0.4 * volume * r * r) - 1:+.2e} against the sphere of radius {r} mm")
    write_obj(os.path.join(out_dir, "sphere.obj"), vertices, triangles,
              [f"sphere of radius {r:g} mm: icosphere of {len(triangles)} facets, scaled to enclose the "
               "sphere's volume", f"{len(vertices)} vertices, {len(triangles)} triangles", made_by])
    n = DISC_SIDES
    scale = r * math.sqrt(math.pi / (0.5 * n * math.sin(2 * math.pi / n)))
    disc = [(scale * math.cos(2 * math.pi * k / n), scale * math.sin(2 * math.pi * k / n)) for k in range(n)]
    write_polygon(os.path.join(out_dir, "disc.xy"), disc,
                  [f"disc of radius {r:g} mm: regular {n}-gon scaled to the disc's area", made_by])


if __name__ == "__main__":
    main()
