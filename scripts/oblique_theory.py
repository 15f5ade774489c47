"""Oblique impact of a rigid round body on an elastic half-space with Coulomb friction.

The theory grit's oblique-impact cases are compared with (docs/oblique-impact.md): Maw, Barber &
Fawcett (1976), in the normalised variables of Thornton and co-workers, taken in the limit of a
rigid impactor on an elastic half-space (Poisson ratio nu), with the normal coefficient of
restitution e left free so that grit's own measured e can be used.

    kappa = 2 (1 - nu) / (2 - nu)        tangential / normal contact stiffness (Mindlin)
    K     = I / (m R^2)                  2/5 sphere, 1/2 disc
    chi   = kappa (1 + 1/K) / 2          Maw et al.'s chi = (1 - nu)(1 + R^2/k^2) / (2 - nu)
    Psi1  = kappa V_t1 / (mu V_n1)       normalised incidence (contact-point tangential velocity)
    Psi2  = kappa V_c2 / (mu V_n1)       the same at separation (incident normal speed)

Gross sliding throughout (tangential impulse = mu x normal impulse):
    omega = mu (1 + e) V_n1 / (K R)      sphere 5 mu (1 + e) V_n / (2 R), disc 2 mu (1 + e) V_n / R
    Psi2  = Psi1 - 2 (1 + e) chi
and it holds for Psi1 >= 2 (1 + e) chi - e (Maw et al.'s 4 chi - 1 at e = 1): sliding ends once
the stuck tangential spring would unload faster than mu N does, kappa V_c < mu d(delta_n)/dt, which
happens first at separation, where d(delta_n)/dt = -e V_n1.

Below the threshold the curve needs the contact's history: `curve` integrates the rigid body
with Hertz's normal law (3D; a linear law in 2D, where a line contact's compliance is logarithmic)
and Mindlin's no-slip tangential stiffness k_t = kappa dN/d(delta) capped by Coulomb, the
simplification of Maw et al.'s microslip theory that follows its curves closely (Di Renzo &
Di Maio 2004). Only numpy is needed.
"""
import math

import numpy as np

GYRATION = {2: 0.5, 3: 0.4}  # K = I / (m R^2): disc (2D), solid sphere (3D)


def kappa(nu):
    return 2.0 * (1.0 - nu) / (2.0 - nu)


def chi(nu, dimension):
    return 0.5 * kappa(nu) * (1.0 + 1.0 / GYRATION[dimension])


def sliding_threshold(nu, dimension, e=1.0):
    """Smallest Psi1 with gross sliding throughout the impact."""
    return 2.0 * (1.0 + e) * chi(nu, dimension) - e


def sliding_psi2(psi1, nu, dimension, e=1.0):
    return psi1 - 2.0 * (1.0 + e) * chi(nu, dimension)


def sliding_spin(mu, e, normal_speed, radius, dimension):
    """|omega| in gross sliding, rad/s (the sense is forward: omega_z < 0 for motion in +x)."""
    return mu * (1.0 + e) * normal_speed / (GYRATION[dimension] * radius)


def curve(psi1, nu, dimension, K=None, springs=400, steps=3000):
    """(Psi2, J_t / (mu J_n)) at e = 1 for one normalised incidence Psi1 >= 0.

    Method of dimensionality reduction (Popov; exact for Hertz-Mindlin contact, and shown by Willert
    & Popov to reproduce Maw et al.'s oblique impact): a row of independent springs at x under the
    profile g(x) = x^2 / R, normal stiffness E* dx and tangential kappa E* dx each, every spring
    capped by Coulomb with its own normal force (Mindlin's microslip), released when it leaves the
    contact. In 2D the same row stands for the disc's line contact, whose elastic compliance is
    logarithmic in the body's size and has no closed form of its own. Dimensionless: m = 1, R = 1,
    E* = 1, V_n1 = 1, mu = 1 (Psi1 then fixes the slip speed)."""
    k_ratio = kappa(nu)
    K = GYRATION[dimension] if K is None else K
    a_max = (15.0 / 16.0) ** 0.2  # Hertz: delta_max = (15 m V^2 / (16 E* sqrt(R)))^(2/5), a = sqrt(R delta)
    x = np.linspace(-1.2 * a_max, 1.2 * a_max, springs)
    dx = x[1] - x[0]
    gap = x * x
    duration = 2.0 * 2.94 * (16.0 / 15.0) ** 0.4 * a_max  # twice Hertz's contact time at these units
    dt = duration / steps
    u = np.zeros_like(x)            # tangential displacement of each spring
    delta, vn, vc = 0.0, 1.0, psi1 / k_ratio
    jn = jt = 0.0
    for _ in range(steps):
        press = np.maximum(delta - gap, 0.0)
        touching = press > 0.0
        u = np.where(touching, u + vc * dt, 0.0)
        cap = press / k_ratio      # |kappa u| <= mu p with mu = 1
        u = np.clip(u, -cap, cap)
        n_force = press.sum() * dx
        t_force = k_ratio * u.sum() * dx
        vn -= n_force * dt
        vc -= t_force * (1.0 + 1.0 / K) * dt
        delta += vn * dt
        jn += n_force * dt
        jt += t_force * dt
        if delta <= 0.0 and vn < 0.0:
            break
    return k_ratio * vc, (jt / jn if jn > 0.0 else 0.0)


def curves(nu, dimension, psi1_max, points=200):
    psi1 = np.linspace(0.0, psi1_max, points)
    values = np.array([curve(p, nu, dimension) for p in psi1])
    return psi1, values[:, 0], values[:, 1]
