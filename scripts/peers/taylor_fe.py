#!/usr/bin/env python3
"""An independent reference for the Taylor bars: axisymmetric explicit Lagrangian finite elements.

grit's Taylor bars disagree with the measurements by a few per cent, and the question each time is
how much of that is the method and how much the material data. This solves the same bar with the
same data by another method, the one the field validates against: four-node axisymmetric quads with
one-point quadrature, Flanagan-Belytschko viscous hourglass control and a von Neumann-Richtmyer
bulk viscosity (DYNA2D's scheme), a rigid wall as a kinematic constraint (frictionless, or Coulomb
friction in impulse form when the scene has the effect `friction`, or with --friction). The
constitutive update is grit's: hypoelastic Jaumann rate, radial return onto the Johnson-Cook flow
stress read at the total equivalent strain rate, adiabatic heating chi sigma_y depsp / (rho cp),
Mie-Grueneisen or linear pressure with the energy equation solved implicitly for e.

It reads the bar, the speed, the end time, the material and whether heat softens from the grit
scene and cases/materials.toml, so the two codes solve the same problem. Check it first on the
Kamoulakos benchmark, whose converged finite-element answer is published (docs/energy.md 4b).

    scripts/peers/taylor_fe.py cases/taylor_bar_kamoulakos_3d.toml --radial 8 16 32
    scripts/peers/taylor_fe.py cases/taylor_bar_copper_3d.toml --radial 8 16 32 --csv out.csv
    scripts/peers/taylor_fe.py cases/taylor_bar_copper_3d.toml --radial 16 24 --friction 0.1
"""
import argparse
import math
import os
import sys
import time
import tomllib

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

HOURGLASS = 0.1        # Flanagan-Belytschko viscous coefficient (DYNA's default)
Q_QUADRATIC = 1.5      # bulk viscosity coefficients (DYNA's defaults)
Q_LINEAR = 0.06
CFL = 0.5


def scene_and_material(scene_path):
    """A grit scene and its target's material table: a name in cases/materials.toml, or an inline
    table, on its own or over a `base` from there (the loader's rules, docs/scenes.md)."""
    with open(scene_path, "rb") as f:
        scene = tomllib.load(f)
    with open(os.path.join(ROOT, "cases", "materials.toml"), "rb") as f:
        materials = tomllib.load(f)
    material = scene["target"]["material"]
    if isinstance(material, str):
        return scene, dict(materials[material])
    inline = dict(material)
    mat = dict(materials[inline.pop("base")]) if "base" in inline else {}
    for key, value in inline.items():
        mat[key] = {**mat[key], **value} if isinstance(value, dict) and isinstance(mat.get(key), dict) else value
    return scene, mat


def material_of(scene_path):
    """The scene's bar and material as plain numbers (SI)."""
    scene, mat = scene_and_material(scene_path)
    body = scene["target"]["body"][0]
    flow = mat.get("flow", {})
    E, nu = mat["youngs_modulus"], mat["poisson_ratio"]
    m = {
        "name": mat.get("name", "?"), "rho0": mat["density"],
        "G": E / (2 * (1 + nu)), "K": E / (3 * (1 - 2 * nu)),
        "A": flow["A"], "B": flow.get("B", 0.0), "n": flow.get("n", 1.0),
        "C": flow.get("C", 0.0) if flow.get("rate_law", "johnson_cook") == "johnson_cook" else 0.0,
        "rate0": flow.get("reference_strain_rate", 1.0), "mexp": flow.get("m", 1.0),
        "Tr": mat.get("room_temperature", 293.0), "Tm": mat.get("melt_temperature", 0.0),
        "cp": mat.get("specific_heat", 0.0), "chi": mat.get("taylor_quinney", 0.9),
        "thermal": "thermal_softening" in scene["effects"], "eos": mat.get("eos", "linear"),
        "radius": body["radius"], "length": body["length"],
        "speed": abs(body["velocity"][1]), "end": scene["end"]["time"],
        "friction": scene.get("contact", {}).get("friction_coefficient", 0.0) if "friction" in scene["effects"] else 0.0,
    }
    if not flow.get("strain_hardening", True):
        m["B"] = 0.0
    if m["eos"] == "mie_grueneisen":
        g = mat["mie_grueneisen"]
        m.update(C0=g["bulk_sound_speed"], S=g["hugoniot_slope"], Gamma=g["gruneisen_gamma"])
    return m


def cold_pressure(m, rho):
    """p(rho, e) = cold(rho) + slope(rho) e: grit's linear and Mie-Grueneisen (Liu & Liu) forms."""
    eta = rho / m["rho0"] - 1.0
    if m["eos"] == "linear":
        return m["K"] * eta, np.zeros_like(rho)
    a0 = m["rho0"] * m["C0"] ** 2
    s1 = m["S"] - 1.0
    b0, c0 = a0 * (1 + 2 * s1), a0 * (2 * s1 + 3 * s1 * s1)
    ph = np.where(eta > 0, eta * (a0 + eta * (b0 + eta * c0)), a0 * eta)
    return (1 - 0.5 * m["Gamma"] * eta) * ph, m["Gamma"] * rho


def flow_stress(m, epsp, rate, T):
    y = m["A"] + m["B"] * np.power(np.maximum(epsp, 0.0), m["n"])
    y = y * (1 + m["C"] * np.log(np.maximum(rate / m["rate0"], 1.0)))
    if m["thermal"]:
        ts = np.clip((T - m["Tr"]) / (m["Tm"] - m["Tr"]), 0.0, 1.0)
        y = y * (1 - ts ** m["mexp"])
    return y


def return_increment(m, q, epsp, factor, G):
    """The root d of q - 3G d - (A + B (epsp + d)^n) factor = 0 in (0, (q - sigma_y0)/3G]."""
    hi = (q - (m["A"] + m["B"] * np.power(epsp, m["n"])) * factor) / (3 * G)
    lo = np.zeros_like(q)
    d = hi.copy()
    for _ in range(40):
        x = epsp + d
        pw = m["B"] * np.power(np.maximum(x, 1e-300), m["n"])
        f = q - 3 * G * d - (m["A"] + pw) * factor
        lo = np.where(f > 0, d, lo)
        hi = np.where(f < 0, d, hi)
        slope = 3 * G + factor * m["n"] * pw / np.maximum(x, 1e-300)
        nxt = d + f / slope
        nxt = np.where((nxt > lo) & (nxt < hi), nxt, 0.5 * (lo + hi))
        if np.all(np.abs(nxt - d) <= 1e-12 * np.maximum(nxt, 1e-30)):
            return nxt
        d = nxt
    return d


HG = np.array([1.0, -1.0, 1.0, -1.0])                   # the quad's hourglass pattern


def wall_contact(X, V, dt, mu):
    """The rigid wall z = 0 as a kinematic constraint on the velocities V after the step's forces: a
    node that would cross it lands on it, and the normal velocity it gives up, dv_n, bounds the radial
    velocity the wall can take from it by Coulomb's law in impulse form, |dv_r| <= mu dv_n (stick
    when the bound exceeds v_r). Returns the friction's work per unit mass and radian, node by node."""
    below = X[:, 1] + dt * V[:, 1] < 0.0
    landing = -X[below, 1] / dt
    dv_n = landing - V[below, 1]
    V[below, 1] = landing
    if mu <= 0.0:
        return np.zeros(len(X))
    vr = V[below, 0]
    vr_new = np.sign(vr) * np.maximum(np.abs(vr) - mu * dv_n, 0.0)
    work = np.zeros(len(X))
    work[below] = 0.5 * (vr * vr - vr_new * vr_new)
    V[below, 0] = vr_new
    return work


def element_geometry(x, conn):
    """Each quad's area, its shape functions' gradients at the centroid (d/dr, d/dz), its centroid radius."""
    xr, xz = x[conn, 0], x[conn, 1]
    area = 0.5 * ((xr[:, 2] - xr[:, 0]) * (xz[:, 3] - xz[:, 1]) - (xr[:, 3] - xr[:, 1]) * (xz[:, 2] - xz[:, 0]))
    br = np.stack([xz[:, 1] - xz[:, 3], xz[:, 2] - xz[:, 0], xz[:, 3] - xz[:, 1], xz[:, 0] - xz[:, 2]], 1) / (2 * area[:, None])
    bz = np.stack([xr[:, 3] - xr[:, 1], xr[:, 0] - xr[:, 2], xr[:, 1] - xr[:, 3], xr[:, 2] - xr[:, 0]], 1) / (2 * area[:, None])
    return area, br, bz, xr.mean(1), xr, xz


def hourglass_vectors(xr, xz, br, bz):
    """Flanagan-Belytschko gamma_a = h_a - (h . x) b_a: orthogonal to every linear field."""
    return HG[None, :] - (HG[None, :] * xr).sum(1)[:, None] * br - (HG[None, :] * xz).sum(1)[:, None] * bz


def solve(m, nr, record=None, snapshot_at=None):
    R, L = m["radius"], m["length"]
    nz = max(1, round(L / R * nr))
    r = np.linspace(0.0, R, nr + 1)
    z = np.linspace(0.0, L, nz + 1)
    X = np.array([[ri, zj] for zj in z for ri in r])           # node (i, j) at j (nr + 1) + i
    nn = len(X)
    conn = np.array([[j * (nr + 1) + i, j * (nr + 1) + i + 1, (j + 1) * (nr + 1) + i + 1, (j + 1) * (nr + 1) + i]
                     for j in range(nz) for i in range(nr)])
    ne = len(conn)
    V = np.zeros((nn, 2))
    V[:, 1] = -m["speed"]
    axis = X[:, 0] == 0.0
    geometry = lambda x: element_geometry(x, conn)

    area, br, bz, rc, xr, xz = geometry(X)
    if np.any(area <= 0):
        raise RuntimeError("inverted initial mesh")
    rho0 = m["rho0"]
    me = rho0 * rc * area                                     # element mass per radian
    mass = np.bincount(conn.ravel(), np.repeat(me / 4, 4), nn)
    G = m["G"]
    s = np.zeros((ne, 4))                                     # s_rr, s_zz, s_tt, s_rz
    p = np.zeros(ne)
    e = np.zeros(ne)                                          # specific internal energy
    epsp = np.zeros(ne)
    T = np.full(ne, m["Tr"])
    rho = np.full(ne, rho0)
    vol = rc * area
    ke0 = 0.5 * (mass * (V ** 2).sum(1)).sum()
    hg_work = 0.0
    bulk_viscous_work = 0.0   # the bulk viscosity's heat, booked inside e: its share of the impact energy
    friction_work = 0.0
    force = np.zeros((nn, 2))
    t, steps = 0.0, 0

    def element_forces(area, br, bz, rc, sig_rr, sig_zz, sig_tt, sig_rz, hgf_r, hgf_z):
        w = (rc * area)[:, None]
        fr = -((sig_rr[:, None] * br + sig_rz[:, None] * bz) * w + (sig_tt * area / 4)[:, None]) + hgf_r
        fz = -((sig_rz[:, None] * br + sig_zz[:, None] * bz) * w) + hgf_z
        return np.stack([np.bincount(conn.ravel(), fr.ravel(), nn), np.bincount(conn.ravel(), fz.ravel(), nn)], 1)

    length_scale = lambda xr, xz, area: area / np.maximum(np.hypot(xr[:, 2] - xr[:, 0], xz[:, 2] - xz[:, 0]),
                                                          np.hypot(xr[:, 3] - xr[:, 1], xz[:, 3] - xz[:, 1]))
    c_el = math.sqrt((m["K"] + 4 / 3 * G) / rho0)
    c_bulk = math.sqrt(m["K"] / rho0)                        # the bulk viscosity's linear term
    dt = CFL * length_scale(xr, xz, area).min() / c_el
    while t < m["end"] - 1e-15:
        dt = min(dt, m["end"] - t)
        V += dt * force / mass[:, None]
        V[axis, 0] = 0.0
        friction_work += (mass * wall_contact(X, V, dt, m["friction"])).sum()
        Xm = X + 0.5 * dt * V
        X = X + dt * V
        _, br, bz, rc_m, _, _ = geometry(Xm)
        vr, vz = V[conn, 0], V[conn, 1]
        Lrr, Lrz = (vr * br).sum(1), (vr * bz).sum(1)
        Lzr, Lzz = (vz * br).sum(1), (vz * bz).sum(1)
        dtt = vr.mean(1) / rc_m
        drz = 0.5 * (Lrz + Lzr)
        w = 0.5 * (Lrz - Lzr)
        tr = Lrr + Lzz + dtt
        dev = np.stack([Lrr - tr / 3, Lzz - tr / 3, dtt - tr / 3, drz], 1)
        rate = np.sqrt(2 / 3 * (dev[:, 0] ** 2 + dev[:, 1] ** 2 + dev[:, 2] ** 2 + 2 * dev[:, 3] ** 2))
        s_old = s.copy()
        rot = np.stack([2 * w * s[:, 3], -2 * w * s[:, 3], np.zeros(ne), w * (s[:, 1] - s[:, 0])], 1)
        s = s + dt * (2 * G * dev + rot)
        q = np.sqrt(1.5 * (s[:, 0] ** 2 + s[:, 1] ** 2 + s[:, 2] ** 2 + 2 * s[:, 3] ** 2))
        y0 = flow_stress(m, epsp, rate, T)
        yielding = q > y0
        if yielding.any():
            k = np.nonzero(yielding)[0]
            factor = y0[k] / (m["A"] + m["B"] * np.power(epsp[k], m["n"]))
            d = return_increment(m, q[k], epsp[k], factor, G)
            y = (m["A"] + m["B"] * np.power(epsp[k] + d, m["n"])) * factor
            s[k] *= (y / q[k])[:, None]
            epsp[k] += d
            if m["thermal"]:
                T[k] += m["chi"] * y * d / (rho[k] * m["cp"])
        # Geometry, density and the bulk viscosity at the end of the step.
        area, br_n, bz_n, rc, xr, xz = geometry(X)
        if np.any(area <= 0):
            raise RuntimeError(f"element inverted at t = {t * 1e6:.2f} us (nr = {nr})")
        vol_new = rc * area
        rho_new = me / vol_new
        ls = np.sqrt(area)
        qv = np.where(tr < 0, rho_new * ls * (Q_QUADRATIC ** 2 * ls * tr * tr - Q_LINEAR * c_bulk * tr), 0.0)
        # Energy: deviatoric work with the step's mean stress, then pressure work solved for e_new.
        dev_power = ((s_old + s) * dev * np.array([1, 1, 1, 2])).sum(1) * 0.5
        dv = (vol_new - vol) / me                             # specific volume change
        e_star = e + dt * dev_power / (0.5 * (rho + rho_new)) - 0.5 * (p + 2 * qv) * dv
        bulk_viscous_work -= (me * qv * dv).sum()
        cold, slope = cold_pressure(m, rho_new)
        e = (e_star - 0.5 * cold * dv) / (1 + 0.5 * slope * dv)
        p = cold + slope * e
        rho, vol = rho_new, vol_new
        # Hourglass: gamma_a = h_a - (h . x) b_a, its viscous force per radian.
        gam = hourglass_vectors(xr, xz, br_n, bz_n)
        c_now = np.sqrt((m["K"] + 4 / 3 * G) / rho)
        coef = HOURGLASS * rho * c_now * ls * rc / 4
        vr, vz = V[conn, 0], V[conn, 1]
        qr, qz = (gam * vr).sum(1), (gam * vz).sum(1)
        hgf_r, hgf_z = -(coef * qr)[:, None] * gam, -(coef * qz)[:, None] * gam
        hg_work += dt * (coef * (qr * qr + qz * qz)).sum()
        sig_p = p + qv
        force = element_forces(area, br_n, bz_n, rc, s[:, 0] - sig_p, s[:, 1] - sig_p, s[:, 2] - sig_p, s[:, 3],
                               hgf_r, hgf_z)
        t += dt
        steps += 1
        if snapshot_at is not None and t >= snapshot_at and "snapshot" not in locals():
            snapshot = {"r": rc.copy(), "z": xz.mean(1), "p": p.copy(), "s_zz": s[:, 1].copy()}
        dt = CFL * (length_scale(xr, xz, area) / c_now).min()
        if record is not None:
            record.append((t, X[:, 1].min(), (mass * V[:, 1]).sum() / mass.sum()))
    ke = 0.5 * (mass * (V ** 2).sum(1)).sum()
    ie = (me * e).sum()
    bottom = X[:, 1].min()                                   # the bar may have left the wall
    on_wall = X[:, 1] < bottom + 1.5 * L / nz               # as grit's target_extent: within 1.5 spacings
    row = {
        "radial": nr, "axial": nz, "elements": ne, "steps": steps,
        "final_length_mm": (X[:, 1].max() - bottom) * 1e3,
        "foot_diameter_mm": 2 * X[on_wall, 0].max() * 1e3,
        "max_diameter_mm": 2 * X[:, 0].max() * 1e3,
        "max_diameter_height_mm": (X[np.argmax(X[:, 0]), 1] - bottom) * 1e3,
        "max_plastic_strain": epsp.max(),
        "energy_error": (ke + ie + hg_work + friction_work - ke0) / ke0,
        "hourglass_fraction": hg_work / ke0,
        "bulk_viscosity_fraction": bulk_viscous_work / ke0,
        "friction_fraction": friction_work / ke0,
        "kinetic_fraction": ke / ke0,
    }
    if snapshot_at is not None:
        row["snapshot"] = snapshot
    return row


def self_test():
    """Known answers: linear fields' strain rates, the return, the Hugoniot, an elastic rebound."""
    rng = np.random.default_rng(1)
    # A distorted quad off the axis: a linear field v_r = a r + c z, v_z = d r + b z is read exactly,
    # hoop rate v_r / r at the centroid included (v_r of the centroid is the nodes' mean), and the
    # hourglass vectors see none of it.
    x = np.array([[1.0, 0.0], [2.1, 0.2], [2.3, 1.4], [0.9, 1.1]]) * 1e-3
    conn = np.array([[0, 1, 2, 3]])
    area, br, bz, rc, xr, xz = element_geometry(x, conn)
    a_, b_, c_, d_ = rng.normal(size=4) * 1e4
    vr, vz = a_ * x[:, 0] + c_ * x[:, 1], d_ * x[:, 0] + b_ * x[:, 1]
    assert np.allclose([(vr * br).sum(), (vr * bz).sum(), (vz * br).sum(), (vz * bz).sum()], [a_, c_, d_, b_], rtol=1e-12)
    assert abs(vr.mean() / rc[0] - (a_ * rc[0] + c_ * x[:, 1].mean()) / rc[0]) < 1e-9 * abs(a_)
    gam = hourglass_vectors(xr, xz, br, bz)
    assert abs((gam * vr).sum()) < 1e-9 * np.abs(vr).max() and abs((gam * vz).sum()) < 1e-9 * np.abs(vz).max()
    assert abs(area[0] - 0.5 * abs(np.cross(x[2] - x[0], x[3] - x[1]))) < 1e-18
    # The return lands on the yield surface of the hardened flow stress.
    m = {"A": 90e6, "B": 292e6, "n": 0.31}
    q, epsp, factor, G = np.array([5e8, 4e8]), np.array([0.0, 0.3]), np.array([1.1, 0.9]), 45e9
    d = return_increment(m, q, epsp, factor, G)
    assert np.all(d > 0) and np.allclose(q - 3 * G * d, (m["A"] + m["B"] * (epsp + d) ** m["n"]) * factor, rtol=1e-12)
    # On the Hugoniot (e = e_H = p_H (1/rho0 - 1/rho) / 2) the Mie-Grueneisen pressure is the
    # Rankine-Hugoniot one of the linear Us-up shock, rho0 C0^2 chi / (1 - S chi)^2, chi = 1 - rho0/rho,
    # to the cubic's truncation, O(eta^3) relative; the linear EOS is K eta.
    cu = {"eos": "mie_grueneisen", "rho0": 8960.0, "C0": 3940.0, "S": 1.49, "Gamma": 1.96}
    for eta in (0.02, 0.05):
        rho = np.array([cu["rho0"] * (1 + eta)])
        chi = 1 - 1 / (1 + eta)
        p_rh = cu["rho0"] * cu["C0"] ** 2 * chi / (1 - cu["S"] * chi) ** 2
        cold, slope = cold_pressure(cu, rho)
        p = cold + slope * 0.5 * p_rh * chi / cu["rho0"]
        assert abs(p[0] / p_rh - 1) < 10 * eta ** 3, (eta, p[0], p_rh)
    cold, slope = cold_pressure({"eos": "linear", "rho0": 2700.0, "K": 7e10}, np.array([2754.0]))
    assert abs(cold[0] - 7e10 * 0.02) < 1e-3 and slope[0] == 0.0
    # Uniaxial strain behind the first elastic wave: in a disc wide enough that the lateral release
    # has not reached the axis, the elements there carry eps_zz = -V / c_L, c_L^2 = (K + 4G/3) / rho,
    # so p = K V / c_L and s_zz = -(4G/3) V / c_L (the integrator's pressure and deviatoric updates;
    # the mean over the elements between the wall's layer and the front, which ring by 2 %).
    disc = material_of(os.path.join(ROOT, "cases", "taylor_bar_kamoulakos_3d.toml"))
    disc.update(speed=5.0, radius=16e-3, length=8e-3, end=1.5e-6)
    snap = solve(disc, 32, snapshot_at=1.5e-6)["snapshot"]
    c_l = math.sqrt((disc["K"] + 4 / 3 * disc["G"]) / disc["rho0"])
    behind = (snap["r"] < 2e-3) & (snap["z"] > 1e-3) & (snap["z"] < 0.5 * c_l * 1.5e-6)
    assert behind.sum() >= 8, behind.sum()
    p_mean, s_mean = snap["p"][behind].mean(), snap["s_zz"][behind].mean()
    assert abs(p_mean / (disc["K"] * disc["speed"] / c_l) - 1) < 0.03, p_mean
    assert abs(s_mean / (-4 / 3 * disc["G"] * disc["speed"] / c_l) - 1) < 0.03, s_mean
    # An elastic bar (the Kamoulakos material at 5 m/s: rho c0 V = 160 MPa < 400 MPa) leaves the wall
    # after the bar wave's round trip 2 L / c0, c0 = sqrt(E / rho), with its speed reversed and no
    # plastic strain; energy is kept but for what the wall takes from the nodes it stops.
    scene = material_of(os.path.join(ROOT, "cases", "taylor_bar_kamoulakos_3d.toml"))
    scene.update(speed=5.0, length=16.2e-3, end=14e-6)
    history = []
    row = solve(scene, 4, history)
    c0 = math.sqrt(117e9 / 8930.0)
    lift = next(t for t, zmin, vz in history if zmin > 1e-9)
    assert abs(lift - 2 * scene["length"] / c0) < 0.1 * 2 * scene["length"] / c0, (lift, 2 * scene["length"] / c0)
    assert history[-1][2] > 0.8 * scene["speed"], history[-1]
    assert row["max_plastic_strain"] == 0.0 and abs(row["energy_error"]) < 0.05, row
    # The bulk viscosity's heat is a share of what the bar did not get back as motion.
    assert 0.0 < row["bulk_viscosity_fraction"] < 1.0 - row["kinetic_fraction"], row
    # The wall: a node landing on it keeps no normal velocity; Coulomb takes mu dv_n of its radial
    # velocity while it slides, all of it when that is less (stick), none without friction.
    X = np.array([[1e-3, 0.0], [2e-3, 0.0], [3e-3, 2e-3]])   # two on the wall, one above
    for mu, expect in ((0.0, [4.0, -0.5]), (0.1, [3.0, 0.0]), (0.5, [0.0, 0.0])):
        V = np.array([[4.0, -10.0], [-0.5, -10.0], [1.0, -10.0]])
        work = wall_contact(X, V, 1e-7, mu)
        assert np.all(V[:2, 1] == 0.0) and np.all(V[2] == [1.0, -10.0]), V
        assert np.allclose(V[:2, 0], expect), (mu, V)
        assert np.allclose(work, 0.5 * (np.array([4.0, -0.5, 1.0]) ** 2 - V[:, 0] ** 2)), work
    print("taylor_fe: self-test passed")
    return 0


def validate():
    """Kamoulakos's benchmark at 16 elements across the radius against its published answers."""
    row = solve(material_of(os.path.join(ROOT, "cases", "taylor_bar_kamoulakos_3d.toml")), 16)
    length, radius = row["final_length_mm"], row["max_diameter_mm"] / 2
    print(f"Kamoulakos, 16 elements across R0: L_f {length:.3f} mm, radius {radius:.3f} mm")
    # DYNA3D 21.66 / 7.02 mm, CalculiX extrapolated 21.58 / 7.27 mm (docs/energy.md 4b): the length
    # within 1.5 % of both, the radius within their interval widened by their own spread (3.6 %).
    assert all(abs(length / ref - 1) < 0.015 for ref in (21.66, 21.58)), length
    assert 7.02 * (1 - 0.036) < radius < 7.27 * (1 + 0.036), radius
    print("taylor_fe: validation passed")
    return 0


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    a.add_argument("scene", nargs="?", help="a grit Taylor-bar scene (cases/taylor_bar_*_3d.toml)")
    a.add_argument("--self-test", action="store_true")
    a.add_argument("--validate", action="store_true", help="Kamoulakos's benchmark against its published answer")
    a.add_argument("--radial", nargs="+", type=int, default=[8, 16, 32], help="elements across the radius")
    a.add_argument("--csv", help="append the rows to this CSV")
    a.add_argument("--friction", type=float, help="the wall's Coulomb coefficient (default: the scene's)")
    args = a.parse_args()
    if args.self_test:
        return self_test()
    if args.validate:
        return validate()
    if not args.scene:
        a.error("give a scene (or --self-test)")
    m = material_of(args.scene)
    if args.friction is not None:
        m["friction"] = args.friction
    print(f"{m['name']}: R {m['radius'] * 1e3:.3f} mm, L {m['length'] * 1e3:.2f} mm, {m['speed']:.0f} m/s, "
          f"to {m['end'] * 1e6:.0f} us, EOS {m['eos']}, thermal softening {'on' if m['thermal'] else 'off'}, "
          f"wall friction {m['friction']:g}")
    rows = []
    for nr in args.radial:
        t0 = time.time()
        row = solve(m, nr)
        row["wall_s"] = time.time() - t0
        rows.append(row)
        print(f"  nr {nr:3d} ({row['elements']:6d} elements, {row['steps']:6d} steps, {row['wall_s']:7.1f} s): "
              f"L_f {row['final_length_mm']:.3f} mm, foot {row['foot_diameter_mm']:.3f} mm "
              f"(widest {row['max_diameter_mm']:.3f} at {row['max_diameter_height_mm']:.2f} mm), epsp max {row['max_plastic_strain']:.2f}, "
              f"hourglass {100 * row['hourglass_fraction']:.2f}%, bulk viscosity {100 * row['bulk_viscosity_fraction']:.2f}%, friction {100 * row['friction_fraction']:.2f}%, energy error {100 * row['energy_error']:.3f}%, "
              f"kinetic left {100 * row['kinetic_fraction']:.2f}%", flush=True)
    if args.csv:
        keys = list(rows[0])
        header = "scene," + ",".join(keys)
        new = not os.path.exists(args.csv)
        if not new:  # appending rows under another version's columns would shift them silently
            with open(args.csv) as f:
                if f.readline().rstrip("\n") != header:
                    sys.exit(f"{args.csv}: its header is not this version's columns ({header}): not appended "
                             "(the rows are printed above); give a new file")
        with open(args.csv, "a") as f:
            if new:
                f.write(header + "\n")
            for row in rows:
                f.write(os.path.basename(args.scene) + "," + ",".join(f"{row[k]:.6g}" for k in keys) + "\n")


if __name__ == "__main__":
    sys.exit(main())
