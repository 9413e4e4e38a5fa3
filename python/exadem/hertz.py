# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Hertz's normal impact with the Tsuji dashpot, the law of `pair_coeff ... hertz`.

The normal force of an overlap dn closing at speed s' is -k dn^(3/2) - 2 Z sqrt(kn m*) s'
with k = 4/3 E* sqrt(R*) and kn = k sqrt(dn), Z = sqrt(5/4) zeta(e), zeta(e) the linear
law's damping ratio of restitution e. In the units X = (v sqrt(m*/k))^(4/5) and T = X / v
the impact at speed v is s'' = -s^(3/2) - 2 Z s^(1/4) s', s(0) = 0, s'(0) = 1, the same for
every material and speed: its restitution is e at every speed, its duration and largest
overlap scale as v^(-1/5) and v^(4/5).

    >>> from exadem import hertz
    >>> imp = hertz.normal_impact(estar=1e7, reff=1e-3, meff=1e-5, v=1.0, e=0.5)
"""
import functools
import math

__all__ = ["damping_ratio", "dimensionless_impact", "normal_impact", "effective_modulus"]


def damping_ratio(e):
    """Z of restitution e (0 < e <= 1): sqrt(5/4) times the linear law's damping ratio."""
    if not 0.0 < e <= 1.0:
        raise ValueError(f"restitution {e} is not in (0, 1]")
    if e == 1.0:
        return 0.0
    l = math.log(e)
    return math.sqrt(1.25) * (-l / math.sqrt(l * l + math.pi ** 2))


def effective_modulus(young_i, poisson_i, young_j=None, poisson_j=None):
    """E* of two materials (one: both alike), 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j;
    a wall: young_j=math.inf for a rigid one."""
    young_j = young_i if young_j is None else young_j
    poisson_j = poisson_i if poisson_j is None else poisson_j
    return 1.0 / ((1.0 - poisson_i ** 2) / young_i + (1.0 - poisson_j ** 2) / young_j)


@functools.lru_cache(maxsize=None)
def dimensionless_impact(z):
    """The dimensionless impact (classical Runge-Kutta, h = 2e-5): restitution e, duration
    tau, largest s smax, and the impulse pull of the part where the force pulls (the
    dashpot at the end: -s^(3/2) - 2 z s^(1/4) s' > 0)."""
    def acc(s, v):
        return -s * math.sqrt(s) - 2.0 * z * math.sqrt(math.sqrt(s)) * v if s > 0.0 else 0.0
    h, s, v, t, smax, pull = 2e-5, 0.0, 1.0, 0.0, 0.0, 0.0
    while t < 100.0:
        k1s, k1v = v, acc(s, v)
        k2s, k2v = v + 0.5 * h * k1v, acc(s + 0.5 * h * k1s, v + 0.5 * h * k1v)
        k3s, k3v = v + 0.5 * h * k2v, acc(s + 0.5 * h * k2s, v + 0.5 * h * k2v)
        k4s, k4v = v + h * k3v, acc(s + h * k3s, v + h * k3v)
        s2 = s + h / 6.0 * (k1s + 2 * k2s + 2 * k3s + k4s)
        v2 = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v)
        if s2 <= 0.0 and t > 0.0:
            f = s / (s - s2)
            return dict(e=-(v + f * (v2 - v)), tau=t + f * h, smax=smax, pull=pull)
        a = acc(s2, v2)
        if a > 0.0:
            pull += a * h
        s, v, t = s2, v2, t + h
        smax = max(smax, s)
    raise RuntimeError(f"the dimensionless Hertz impact with z = {z} does not end")


def normal_impact(estar, reff, meff, v, e):
    """A normal impact at speed v: restitution e, contact time tc, largest overlap dmax
    and the impulse jtension of the dashpot's pull at the end."""
    k = 4.0 / 3.0 * estar * math.sqrt(reff)
    x_unit = (v * math.sqrt(meff / k)) ** 0.8
    d = dimensionless_impact(damping_ratio(e))
    return dict(e=d["e"], tc=d["tau"] * x_unit / v, dmax=d["smax"] * x_unit,
                jtension=d["pull"] * meff * v)
