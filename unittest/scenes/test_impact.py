# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Two-sphere impacts through LAMMPS against the analytic linear spring-dashpot."""
import math

import numpy as np
import pytest

from conftest import commands, new_lammps, report

R = 0.5          # sphere radius
RHO = 1.0        # density
KN = 1.0e5
MASS = RHO * 4.0 / 3.0 * math.pi * R**3
MEFF = MASS / 2.0


def damping_ratio(e):
    l = math.log(e)
    return -l / math.sqrt(math.pi**2 + l * l)


def analytic_tc(e, kn=KN):
    """Linear spring-dashpot collision time, pi / omega_d (independent of the code)."""
    z = 0.0 if e >= 1.0 else damping_ratio(e)
    return math.pi / (math.sqrt(kn / MEFF) * math.sqrt(1.0 - z * z))


def collide(e, dt, vn=1.0, vt=0.0, kn=KN, kt=None, mu=0.5, damping=None):
    """Head-on (plus optional tangential) impact of two equal spheres.

    Returns a dict with contact time, normal restitution, energies and the final
    velocities and spins of sphere 1.
    """
    lmp = new_lammps()
    damping = damping or f"restitution {e}"
    kt = kn * 2.0 / 7.0 if kt is None else kt
    gap = 20.37 * vn * dt    # onset between two steps, as in any real impact
    commands(lmp, f"""
        units lj
        atom_style sphere
        atom_modify map array
        boundary f f f
        comm_modify vel yes
        region box block -3 3 -3 3 -3 3
        create_box 1 box
        create_atoms 1 single {-R - gap/2} 0 0
        create_atoms 1 single {R + gap/2} 0 0
        set atom * diameter {2*R} density {RHO}
        set atom 1 vx {vn/2} vy {vt/2}
        set atom 2 vx {-vn/2} vy {-vt/2}
        pair_style exadem/sphere
        pair_coeff 1 1 kn {kn} kt {kt} mu {mu} {damping}
        neighbor 0.1 bin
        neigh_modify every 1 delay 0 check no
        fix 1 all nve/sphere
        thermo_style custom step ke pe
        thermo 1
        timestep {dt}
        run 0
    """)
    x = lmp.numpy.extract_atom("x")
    v = lmp.numpy.extract_atom("v")
    gap_prev, t, t_in, t_out = gap, 0.0, None, None
    e0 = lmp.get_thermo("ke")
    emax_dev = 0.0
    for _ in range(100000):
        lmp.command("run 1 pre no post no")
        t += dt
        x = lmp.numpy.extract_atom("x")
        g = float(np.linalg.norm(x[1] - x[0]) - 2 * R)
        if t_in is None and g < 0.0:
            t_in = t - dt * g / (g - gap_prev)
        if t_in is not None and t_out is None:
            emax_dev = max(emax_dev, abs(lmp.get_thermo("ke") + lmp.get_thermo("pe") - e0) / e0)
        if t_in is not None and g >= 0.0:
            t_out = t - dt * g / (g - gap_prev)
            break
        gap_prev = g
    lmp.command("run 1 pre no post no")
    v = lmp.numpy.extract_atom("v").copy()
    w = lmp.numpy.extract_atom("omega").copy()
    ke1 = lmp.get_thermo("ke")
    lmp.close()
    rel = v[0] - v[1]
    return dict(tc=t_out - t_in, e=-rel[0] / vn, v=v[0], omega=w[0],
                energy_ratio=ke1 / e0, energy_dev=emax_dev)


@pytest.mark.parametrize("e", [0.9, 0.5, 0.2])
def test_normal_impact_matches_analytic(e):
    tc = analytic_tc(e)
    res = collide(e, tc / 50)
    err_t = res["tc"] / tc - 1
    err_e = res["e"] / e - 1
    report(f"normal impact e={e} dt=t_c/50: contact time error {err_t:+.3%}, restitution error {err_e:+.3%}")
    assert abs(err_t) < 0.01
    assert abs(err_e) < 0.01
    for div in (10, 20):
        r = collide(e, tc / div)
        report(f"normal impact e={e} dt=t_c/{div}: contact time error {r['tc']/tc - 1:+.3%}, "
               f"restitution error {r['e']/e - 1:+.3%}")


def test_gamman_damping_matches_ratio():
    """gamman G is the same dashpot as damp Z with G = 2 Z sqrt(kn/meff)."""
    e = 0.5
    z = damping_ratio(e)
    g = 2 * z * math.sqrt(KN / MEFF)
    tc = analytic_tc(e)
    res = collide(e, tc / 50, damping=f"gamman {g}")
    assert abs(res["e"] / e - 1) < 0.01
    res = collide(e, tc / 50, damping=f"damp {z}")
    assert abs(res["e"] / e - 1) < 0.01


def test_elastic_impact_conserves_energy():
    tc = analytic_tc(1.0)
    res = collide(1.0, tc / 50, damping="damp 0")
    report(f"elastic impact dt=t_c/50: KE after/before = {res['energy_ratio']:.8f}, "
           f"max |E(t)-E0|/E0 during contact = {res['energy_dev']:.2e}")
    assert abs(res["energy_ratio"] - 1) < 1e-3
    # velocity Verlet on a linear spring: energy error O((omega dt)^2) = (pi/50)^2
    assert res["energy_dev"] < (math.pi / 50) ** 2


def test_oblique_impact_sliding_threshold():
    """Sticking below vt/vn = mu kn/kt, gross sliding above (elastic impact).

    With kt = (2/7) kn the tangential oscillation of the contact point (effective
    mass (2/7) m_eff for solid spheres) has the frequency of the normal one, so the
    ratio of spring forces stays kt vt / (kn vn) during a sticking contact. No slip
    ever happens while vt/vn <= psi* = mu kn/kt: the contact-point slip is reversed
    and J_t/(mu J_n) = (vt/vn)/psi*. Above psi* the contact slides from the first
    instant and J_t = mu J_n. A stiff contact keeps the normal fixed during the
    impact, so the impulses read off the velocities along x (normal) and y.
    """
    mu, kn = 0.3, 1.0e9
    kt = kn * 2.0 / 7.0
    psi_star = mu * kn / kt
    tc = analytic_tc(1.0, kn)
    measured = {}
    for f in (0.2, 0.6, 0.9, 0.98, 1.02, 1.5, 3.0):
        vn = 1.0
        vt = f * psi_star * vn
        res = collide(1.0, tc / 100, vn=vn, vt=vt, kn=kn, kt=kt, mu=mu, damping="damp 0")
        jn = MASS * (res["v"][0] - vn / 2)    # impulse on sphere 1, normal (x)
        jt = MASS * (res["v"][1] - vt / 2)    # tangential (y)
        measured[f] = abs(jt) / (mu * abs(jn))
    report("oblique elastic impact J_t/(mu J_n) against (vt/vn)/psi*: "
           + ", ".join(f"{f}: {r:.4f}" for f, r in measured.items()))
    for f, r in measured.items():
        expected = min(f, 1.0)
        assert abs(r - expected) < 1e-3, (f, r, expected)


def test_sphere_resting_on_a_frozen_sphere():
    """Static equilibrium under gravity: kn dn = m g exactly (the dashpot must not bias
    it), m_eff being m since the lower sphere is frozen."""
    kn, g = 1e4, 1.0
    tc = math.pi / math.sqrt(kn / MASS)
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style sphere
atom_modify map array
boundary f f f
comm_modify vel yes
region box block -3 3 -3 3 -3 3
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single 0 0 {2 * R + 1e-3}
set atom * diameter {2 * R} density {RHO}
group base id 1
group top id 2
pair_style exadem/sphere
pair_coeff 1 1 kn {kn} kt {kn * 2 / 7} mu 0.5 damp 0.5
fix 1 top nve/sphere
fix 2 base freeze
fix 3 top gravity {g} vector 0 0 -1
timestep {tc / 50}
run 6000
""")
    x = lmp.numpy.extract_atom("x")
    ids = list(lmp.numpy.extract_atom("id"))
    dn = 2 * R - (x[ids.index(2)][2] - x[ids.index(1)][2])
    lmp.close()
    assert abs(dn / (MASS * g / kn) - 1) < 1e-6


def test_two_materials_impacting_at_the_same_steps():
    """Two head-on impacts in one run, of spheres of two types whose type pairs have
    different stiffness and restitution, starting at the same step: their contacts
    are evaluated together (in one batch of exadem/sphere's loop), each with its
    own coefficients. Each must match its own analytic contact time and
    restitution, as a lone impact does."""
    materials = {1: (KN, 0.9, -1.5), 2: (3 * KN, 0.3, 1.5)}    # type: kn, e, y
    dt = min(analytic_tc(e, kn) for kn, e, _ in materials.values()) / 50
    vn = 1.0
    gap = 20.37 * vn * dt
    lines = """
        units lj
        atom_style sphere
        atom_modify map array sort 0 0
        boundary f f f
        comm_modify vel yes
        region box block -3 3 -3 3 -3 3
        create_box 2 box
        pair_style exadem/sphere
    """
    for t, (kn, e, y) in materials.items():    # atoms 2t-1 and 2t, approaching along x
        lines += f"""
        create_atoms {t} single {-R - gap/2} {y} 0
        create_atoms {t} single {R + gap/2} {y} 0
        pair_coeff {t} {t} kn {kn} kt {kn * 2 / 7} mu 0.5 restitution {e}
        set atom {2 * t - 1} vx {vn/2}
        set atom {2 * t} vx {-vn/2}
        """
    lmp = new_lammps()
    commands(lmp, lines + f"""
        pair_coeff 1 2 kn {KN} kt {KN * 2 / 7} mu 0.5 restitution 0.5
        set atom * diameter {2*R} density {RHO}
        neighbor 0.1 bin
        neigh_modify every 1 delay 0 check no
        fix 1 all nve/sphere
        timestep {dt}
        run 0
    """)
    prev = {t: gap for t in materials}
    t_in, t_out, e_out = {}, {}, {}
    time = 0.0
    while len(e_out) < len(materials) and time < 100:
        lmp.command("run 1 pre no post no")
        time += dt
        ids = list(lmp.numpy.extract_atom("id")[:4])
        x = lmp.numpy.extract_atom("x")
        v = lmp.numpy.extract_atom("v")
        for t in materials:
            if t in e_out:
                continue
            a, b = ids.index(2 * t - 1), ids.index(2 * t)
            g = float(np.linalg.norm(x[b] - x[a]) - 2 * R)
            if t not in t_in and g < 0.0:
                t_in[t] = time - dt * g / (g - prev[t])
            elif t in t_in and t not in t_out and g >= 0.0:
                t_out[t] = time - dt * g / (g - prev[t])
            elif t in t_out:    # one step after the separation: the settled velocities
                e_out[t] = -(v[a][0] - v[b][0]) / vn
            prev[t] = g
    lmp.close()
    assert t_in[1] == pytest.approx(t_in[2], abs=dt), "the impacts begin at the same step"
    for t, (kn, e, _) in materials.items():
        err_t = (t_out[t] - t_in[t]) / analytic_tc(e, kn) - 1
        err_e = e_out[t] / e - 1
        report(f"type {t} impact (kn {kn:g}, e {e}) beside the other: contact time error "
               f"{err_t:+.3%}, restitution error {err_e:+.3%}")
        assert abs(err_t) < 0.01
        assert abs(err_e) < 0.01
