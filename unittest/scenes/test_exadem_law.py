# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""ExaDEM's own linear law (pair_coeff ... exadem_law) against the analytic impact of a
spring-dashpot that never pulls: m x'' = -max(kn x + c x', 0), x the overlap (the
restitution of Schwager & Poeschel 2007), integrated here independently of the code; its
friction capped at mu kn x, so that a sliding impact's tangential impulse is mu kn times
the time integral of the overlap; the law's first-order convergence in dt (ExaDEM's
dashpot sees the half-step velocity); and the keyword's errors."""
import math

import pytest

from conftest import commands, error_of, new_lammps, report

M = math.pi / 6.0          # lj units: a sphere of diameter 1, density 1
KN, KT, ZETA, MU = 1.0e4, 3.0e3, 0.3, 0.2


def clamped_impact(meff, v, zeta=ZETA, kn=KN):
    """The impact at speed v (RK4, 1e5 steps per contact time): restitution, contact time
    (while overlapping) and the time integral of the overlap."""
    c = 2.0 * zeta * math.sqrt(kn * meff)
    tc_guess = math.pi / math.sqrt(kn / meff)
    h = tc_guess / 1e5

    def acc(x, u):
        return -max(kn * x + c * u, 0.0) / meff

    x, u, t, area = 0.0, v, 0.0, 0.0
    while True:
        k1x, k1u = u, acc(x, u)
        k2x, k2u = u + 0.5 * h * k1u, acc(x + 0.5 * h * k1x, u + 0.5 * h * k1u)
        k3x, k3u = u + 0.5 * h * k2u, acc(x + 0.5 * h * k2x, u + 0.5 * h * k2u)
        k4x, k4u = u + h * k3u, acc(x + h * k3x, u + h * k3u)
        x2 = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x)
        u2 = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u)
        if x2 <= 0.0 and t > 0.0:
            f = x / (x - x2)
            return dict(e=-(u + f * (u2 - u)) / v, tc=t + f * h, area=area + 0.5 * x * f * h)
        area += 0.5 * (x + x2) * h
        x, u, t = x2, u2, t + h


def run_spheres(setup, dt, steps):
    """Spheres of diameter 1 and density 1 in lj units (setup: their create_atoms, set and
    velocity commands and the styles), run for steps of dt: their velocities and spins."""
    lmp = new_lammps()
    try:
        commands(lmp, f"""units lj
        atom_style sphere
        atom_modify map array
        boundary f f f
        comm_modify vel yes
        region box block -5 5 -5 5 -5 5
        create_box 1 box
        {setup}
        fix 1 all nve/sphere
        timestep {dt!r}
        run {steps}""")
        return lmp.numpy.extract_atom("v").copy(), lmp.numpy.extract_atom("omega").copy()
    finally:
        lmp.close()


def wall_impact(law, vn, vt, steps_per_tc):
    """A sphere of diameter 1 onto a plane wall at normal speed vn and tangential speed vt
    (no spin): its velocity and spin after the impact, and dt."""
    tc = math.pi / math.sqrt(KN / M)
    dt = tc / steps_per_tc
    gap = 20.37 * vn * dt
    v, w = run_spheres(f"""create_atoms 1 single 0 0 {0.5 + gap!r}
        set atom 1 diameter 1.0 density 1.0
        velocity all set {vt!r} 0 {-vn!r}
        pair_style exadem/sphere
        pair_coeff 1 1 kn {KN} kt {KT} mu {MU} damp {ZETA} {law}
        fix wall all exadem/wall/plane point 0 0 0 normal 0 0 1 kn {KN} kt {KT} mu {MU} damp {ZETA} {law}""",
                       dt, int(round((gap / vn + 1.5 * tc) / dt)))
    return v[0], w[0], dt


def test_sliding_wall_impact_matches_the_clamped_dashpot_and_the_spring_cap():
    """Restitution and tangential impulse against the analytic clamped impact, within
    first-order errors at t_c/400, and the first order itself (halving dt halves the
    restitution's error). The package's own law gives the restitution asked instead."""
    vn, vt = 1.0, 5.0
    ref = clamped_impact(M, vn)
    # friction mu kn x all along the overlap, the normal force's clamped phase included
    dvx_ref = -MU * KN * ref["area"] / M
    errors = []
    for n in (200, 400):
        v, w, _ = wall_impact("exadem_law", vn, vt, n)
        e = v[2] / vn
        errors.append(e / ref["e"] - 1)
        report(f"exadem_law wall impact t_c/{n}: e {e:.6f} (analytic {ref['e']:.6f}), "
               f"dvx {v[0] - vt:.6f} (analytic {dvx_ref:.6f})")
        assert abs(e / ref["e"] - 1) < 4.0 / n
        assert v[0] - vt == pytest.approx(dvx_ref, rel=4.0 / n)
        # I w = a J with I = m/10 and the arm a = 0.5 less half the overlap
        assert w[1] == pytest.approx(-5.0 * (v[0] - vt), rel=2e-2)
    assert 1.5 < errors[0] / errors[1] < 2.5, errors
    # the package's law: the restitution of damp 0.3, a pulling dashpot's
    v, _, _ = wall_impact("", vn, vt, 400)
    asked = math.exp(-math.pi * ZETA / math.sqrt(1 - ZETA ** 2))
    assert v[2] / vn == pytest.approx(asked, rel=2e-3)
    assert ref["e"] > asked + 0.05      # (the clamp returns more energy: the laws differ)


def test_two_sphere_impact_matches_the_clamped_dashpot():
    tc = math.pi / math.sqrt(KN / (M / 2))
    dt = tc / 400
    gap = 20.37 * dt
    v, _ = run_spheres(f"""create_atoms 1 single {-0.5 - gap / 2!r} 0 0
        create_atoms 1 single {0.5 + gap / 2!r} 0 0
        set atom * diameter 1.0 density 1.0
        set atom 1 vx 0.5
        set atom 2 vx -0.5
        pair_style exadem/sphere
        pair_coeff 1 1 kn {KN} kt {KT} mu {MU} damp {ZETA} exadem_law""",
                       dt, int(round((gap + 1.5 * tc) / dt)))
    assert v[1][0] - v[0][0] == pytest.approx(clamped_impact(M / 2, 1.0)["e"], rel=1e-2)


@pytest.mark.parametrize("coeff, expected", [
    ("hertz E 1e6 nu 0.3 mu 0.5 restitution 0.5 exadem_law", "keywords 'hertz' and 'exadem_law' "
     "exclude each other"),
    ("kn 1e4 kt 1e3 mu 0.5 damp 0.2 exadem_law exadem_law", "keyword 'exadem_law' given twice"),
])
def test_bad_exadem_law_sets_are_named(coeff, expected):
    err = error_of(f"""units lj
    atom_style sphere
    region box block -1 1 -1 1 -1 1
    create_box 1 box
    pair_style exadem/sphere
    pair_coeff 1 1 {coeff}""")
    assert err is not None and expected in err, err
