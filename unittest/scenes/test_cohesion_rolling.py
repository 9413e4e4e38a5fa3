# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Cohesion and rolling resistance of pair exadem/sphere against closed forms:
equilibrium overlap and pull-off force of a cohesive pair, energy of an undamped
cohesive collision, the rolling spring's period and its cap."""
import math

import numpy as np
import pytest

from conftest import commands, new_lammps, report

R, RHO = 0.5, 1.0
MASS = RHO * 4.0 / 3.0 * math.pi * R**3
KN, FC, DNCUT = 1e4, 10.0, 0.05


def pair_scene(law, x1, x2, v1=0.0, v2=0.0, frozen_second=False, dt=None):
    """Two spheres on the x axis, no gravity."""
    lmp = new_lammps()
    commands(lmp, f"""
units lj
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
region box block -4 4 -4 4 -4 4
create_box 1 box
create_atoms 1 single {x1} 0 0
create_atoms 1 single {x2} 0 0
set atom * diameter {2 * R} density {RHO}
set atom 1 vx {v1}
set atom 2 vx {v2}
group a id 1
group b id 2
pair_style exadem/sphere
pair_coeff 1 1 {law}
neighbor 0.1 bin
neigh_modify every 1 delay 0
fix 1 all nve/sphere
thermo_modify norm no
timestep {dt}
""")
    if frozen_second:
        lmp.command("fix frz b freeze")
    return lmp


def gap_of(lmp):
    x = lmp.numpy.extract_atom("x")
    return abs(x[1][0] - x[0][0]) - 2 * R


def test_cohesive_pair_rests_at_the_equilibrium_overlap():
    """At rest the spring balances the cohesion: overlap fc / kn, from a start at a
    gap inside the cohesion distance."""
    tc = math.pi / math.sqrt(KN / (MASS / 2))
    lmp = pair_scene(f"kn {KN} kt {KN * 2 / 7} mu 0.5 damp 0.5 cohesion {FC} {DNCUT}",
                     -R - 0.01, R + 0.01, dt=tc / 50)
    lmp.command("run 20000")
    overlap = -gap_of(lmp)
    v = lmp.numpy.extract_atom("v")
    lmp.command("run 0")
    pe = lmp.get_thermo("pe")
    lmp.close()
    assert abs(overlap / (FC / KN) - 1) < 1e-6, overlap
    assert np.abs(v).max() < 1e-9
    # the potential well: -fc dncut / 2 at contact, less fc^2 / (2 kn) at the bottom
    assert abs(pe / (-FC * DNCUT / 2 - FC**2 / (2 * KN)) - 1) < 1e-6, pe


@pytest.mark.parametrize("fraction", [0.97, 1.03])
def test_pulled_apart_by_the_cohesive_force(fraction):
    """Pulled by opposite forces F ramped up quasi-statically: below fc the pair holds
    at overlap (fc - F) / kn; above fc it comes apart."""
    tc = math.pi / math.sqrt(KN / (MASS / 2))
    dt = tc / 50
    lmp = pair_scene(f"kn {KN} kt {KN * 2 / 7} mu 0.5 damp 0.7 cohesion {FC} {DNCUT}",
                     -R + 0.5 * FC / KN, R - 0.5 * FC / KN, dt=dt)
    ramp, hold = 40000, 10000
    force = fraction * FC
    commands(lmp, f"""
variable pull equal {force}*ramp(0,1)
variable push equal -v_pull
fix pa a addforce v_push 0 0
fix pb b addforce v_pull 0 0
run {ramp} start 0 stop {ramp}
unfix pa
unfix pb
fix pa a addforce {-force} 0 0
fix pb b addforce {force} 0 0
run {hold}
""")
    gap = gap_of(lmp)
    lmp.close()
    if fraction < 1:
        assert abs(-gap / ((FC - force) / KN) - 1) < 1e-3, gap
    else:
        assert gap > DNCUT, gap
    report(f"cohesive pull at {fraction} fc: final gap {gap:.4g} "
           f"(held: analytic overlap {(FC - force) / KN:.4g})")


def test_undamped_cohesive_collision_conserves_energy(tmp_path, monkeypatch):
    """No damping: kinetic energy plus the contact's potential (springs and the
    cohesive well) is conserved through the collision; arriving with positive
    energy, the pair is not captured and leaves at its arrival speed."""
    monkeypatch.chdir(tmp_path)
    kn = KN
    tc = math.pi / math.sqrt(kn / (MASS / 2))
    lmp = pair_scene(f"kn {kn} kt {kn * 2 / 7} mu 0.5 damp 0 cohesion {FC} {DNCUT}",
                     -R - 0.2, R + 0.2, v1=0.3, v2=-0.3, dt=tc / 50)
    commands(lmp, """
variable e equal ke+pe
fix e all ave/time 10 1 10 v_e c_thermo_pe file energy.txt
run 20000
""")
    data = np.loadtxt("energy.txt")
    gap_after = gap_of(lmp)
    lmp.close()
    e, pe = data[:, 1], data[:, 2]
    assert pe.min() < -0.5 * FC * DNCUT / 2    # the pair went deep into the well
    assert pe[-1] == 0.0 and gap_after > DNCUT
    ke0 = MASS * 0.3**2
    well = FC * DNCUT / 2 + FC**2 / (2 * KN)
    transient, final = np.abs(e - ke0).max(), abs(e[-1] - ke0)
    report(f"undamped cohesive collision at t_c/50: max |E - E0| = {transient / well:.2e} of the "
           f"well depth during contact, {final / ke0:.2e} of E0 after")
    # velocity Verlet: an O(dt^2) transient (measured 1.0e-3 of the well at t_c/25,
    # 2.7e-4 at t_c/50, 6.3e-5 at t_c/100), nothing left after the contact
    assert transient < 2e-3 * well
    assert final < 1e-3 * ke0


def spin_test(w0, mur, kr=1.0, t_end=1.0):
    """Sphere 1 held by cohesion to a frozen sphere 2, spinning about z (a rolling
    motion for the contact normal along x), no friction: returns times and omega_z."""
    tc = math.pi / math.sqrt(KN / MASS)
    dt = tc / 50
    dn = FC / KN
    lmp = pair_scene(f"kn {KN} kt 0 mu 0 damp 0.5 cohesion {FC} {DNCUT} rolling {kr} {mur}",
                     -R + dn, R, frozen_second=True, dt=dt)
    lmp.command(f"set atom 1 omega 0 0 {w0}")
    lmp.command("run 0")
    t, w = [0.0], [w0]
    nsteps = int(round(t_end / dt))
    block = 10
    for _ in range(nsteps // block):
        lmp.command(f"run {block} pre no post no")
        t.append(t[-1] + block * dt)
        w.append(lmp.numpy.extract_atom("omega")[0][2])
    lmp.close()
    return np.array(t), np.array(w)


def test_rolling_spring_period():
    """Below the cap the rolling spring makes the spin oscillate at sqrt(kr / I)."""
    kr, inertia = 1.0, 0.4 * MASS * R**2
    big_omega = math.sqrt(kr / inertia)
    t, w = spin_test(0.1, mur=1.0, kr=kr, t_end=2.0)
    expected = 0.1 * np.cos(big_omega * t)
    err = np.abs(w - expected).max() / 0.1
    report(f"rolling spring: max |w - w0 cos(t sqrt(kr/I))| = {err:.2e} w0")
    assert err < 1e-2


def test_rolling_moment_capped_at_mur_reff_load():
    """Above the cap the moment is mur R_eff (fn + fc) = mur (R/2) fc at rest, and the
    spin falls at that moment over I."""
    mur, inertia = 1.0, 0.4 * MASS * R**2
    t, w = spin_test(100.0, mur=mur, kr=1.0, t_end=1.0)
    k1, k2 = np.searchsorted(t, 0.5), np.searchsorted(t, 1.0) - 1
    decel = (w[k1] - w[k2]) / (t[k2] - t[k1])
    expected = mur * (R / 2) * FC / inertia
    report(f"rolling cap: spin deceleration {decel:.5g}, analytic {expected:.5g}")
    assert abs(decel / expected - 1) < 2e-3
