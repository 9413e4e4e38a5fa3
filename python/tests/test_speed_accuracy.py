# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Tests of exadem.speed_accuracy: the --quick sweep runs LAMMPS with PKG-EXADEM and the
physics of the trade holds (about 40 s on one core).

    cd python && /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/test_speed_accuracy.py

LAMMPS: $EXADEM_BUILD/lmp, default <repo>/build/lmp (the tests fail without it).
"""
import csv
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from exadem import speed_accuracy as SA  # noqa: E402

REPO = HERE.parents[1]
LMP = pathlib.Path(os.environ.get("EXADEM_BUILD", REPO / "build")) / "lmp"


# ------------------------------------------------------------------------------------------
# no LAMMPS needed
# ------------------------------------------------------------------------------------------

def test_impact_theory():
    m, kn = 2.0, 50.0
    th = SA.impact_theory(kn, m, 0.0)                    # undamped: half a period, e = 1
    assert th["e"] == 1.0
    assert math.isclose(th["tc"], math.pi * math.sqrt(m / kn), rel_tol=1e-14)
    zeta = 0.3
    G = 2 * zeta * math.sqrt(kn / m)
    th = SA.impact_theory(kn, m, G)
    assert math.isclose(th["e"], math.exp(-math.pi * zeta / math.sqrt(1 - zeta ** 2)),
                        rel_tol=1e-13)


def test_front():
    pts = [(1.0, 5.0), (2.0, 3.0), (3.0, 4.0), (4.0, 1.0), (0.5, 9.0)]
    assert SA.front(pts) == [4, 0, 1, 3]                 # (3, 4) is beaten by (2, 3)


def test_parse_log():
    log = ("pair exadem/sphere: shortest collision time t_c = 0.0161219 (types 1 1), "
           "timestep = t_c/20: restitution ...\n"
           "Loop time of 1.5 on 1 procs for 100 steps with 10 atoms\n"
           "Neighbor list builds = 7\nDangerous builds = 0\n"
           "Loop time of 0.5 on 1 procs for 50 steps with 10 atoms\n")
    p = SA.parse_log(log)
    assert (p["loop"], p["steps"], p["particle_steps"]) == (2.0, 150, 1500)
    assert (p["builds"], p["dangerous"], p["printed_tc_over_dt"]) == (7, 0, 20.0)


# ------------------------------------------------------------------------------------------
# the quick sweep
# ------------------------------------------------------------------------------------------

def _num(v):
    try:
        return float(v)
    except ValueError:
        return v


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    if not LMP.is_file():
        pytest.fail(f"LAMMPS with PKG-EXADEM not found at {LMP} (set EXADEM_BUILD, or run scripts/setup.sh)")
    out = tmp_path_factory.mktemp("speed_accuracy")
    env = dict(os.environ, EXADEM_BUILD=str(LMP.parent))
    res = subprocess.run([sys.executable, "-m", "exadem.speed_accuracy", "--quick", "--out", str(out)],
                         cwd=HERE.parent, capture_output=True, text=True, timeout=600, env=env)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    with open(out / "speed_accuracy.csv") as fh:
        rows = [{k: _num(v) for k, v in r.items()} for r in csv.DictReader(fh)]
    return out, rows


def _sel(rows, scene, **kw):
    out = [r for r in rows if r["scene"] == scene and all(r[k] == v for k, v in kw.items())]
    return sorted(out, key=lambda r: r["n"])


def test_outputs(quick):
    out, rows = quick
    for name in ("speed_accuracy.png", "speed_accuracy.csv", "speed_accuracy.md"):
        assert (out / name).stat().st_size > 0
    landings = {f"polyhedra/{shape} {landing}" for shape in ("cube", "octahedron")
                for landing in ("face", "edge", "corner")}
    assert {r["scene"] for r in rows} == {"impact/wall", "impact/pair", "hertz/wall", "hertz/pair",
                                          "packet", "drum"} | landings
    assert (out / "polyhedra.png").stat().st_size > 0
    assert "Speed and accuracy" in (out / "speed_accuracy.md").read_text()


@pytest.mark.parametrize("kind", ["wall", "pair"])
def test_restitution_second_order(quick, kind):
    rows = _sel(quick[1], f"impact/{kind}", kn_factor=1.0)
    n = np.array([r["n"] for r in rows])
    err = np.array([abs(r["e_err"]) for r in rows])
    assert list(n) == [5, 10, 20, 50, 100]
    assert np.all(np.diff(err) < 0), err                 # falls as dt shrinks
    # second order: slope of log|err| against log dt over t_c/10 .. t_c/100
    k = n >= 10
    slope = -np.polyfit(np.log(n[k]), np.log(err[k]), 1)[0]
    assert 1.6 < slope < 2.4, slope
    # within the package's stated bound (pi dt/t_c)^2 / 2 at t_c/20 and finer
    for r in rows:
        if r["n"] >= 20:
            assert abs(r["e_err"]) < 0.5 * (math.pi / r["n"]) ** 2


def test_polyhedron_theory():
    """n balls in parallel: the single oscillator of n kn and n G."""
    from exadem import polyhedron_impacts as PI
    for n in (1, 2, 3, 4):
        th, ref = PI.theory(1e4, 30.0, n, 1.3), SA.impact_theory(n * 1e4, 1.3, n * 30.0)
        assert math.isclose(th["tc"], ref["tc"], rel_tol=1e-14)
        assert math.isclose(th["e"], ref["e"], rel_tol=1e-14)


def test_polyhedron_landings(quick):
    """A cube and an octahedron landing face, edge and corner first: the errors fall with dt
    and are within 1% (restitution) and 0.2% (contact time) at t_c/50; no spin (the balls'
    forces pass through the mass center); one ball and two balls give the same impact
    whatever the shape (both have mass 1); more balls at once, a shorter and more damped
    contact, err more at one N."""
    rows = quick[1]
    for shape in ("cube", "octahedron"):
        for landing in ("face", "edge", "corner"):
            rs = _sel(rows, f"polyhedra/{shape} {landing}", kn_factor=1.0)
            assert [r["n"] for r in rs] == [5, 10, 20, 50]
            err = [abs(r["e_err"]) for r in rs]
            assert all(a > b for a, b in zip(err, err[1:])), (shape, landing, err)
            assert err[-1] < 0.01 and abs(rs[-1]["tc_err"]) < 0.002, (shape, landing)
            assert max(r["spin"] for r in rs) < 1e-10
    for landing in ("corner", "edge"):
        for a, b in zip(_sel(rows, f"polyhedra/cube {landing}"), _sel(rows, f"polyhedra/octahedron {landing}")):
            assert math.isclose(a["e_mean"], b["e_mean"], rel_tol=1e-6)
    for n in (10.0, 20.0, 50.0):
        face, edge, corner = (abs(_sel(rows, f"polyhedra/cube {k}", n=n, kn_factor=1.0)[0]["e_err"])
                              for k in ("face", "edge", "corner"))
        assert face > edge > corner
    # a softer law at the same N: the same errors, a contact sqrt(f) times longer
    ref = _sel(rows, "polyhedra/cube face", n=20.0, kn_factor=1.0)[0]
    soft = _sel(rows, "polyhedra/cube face", n=20.0, kn_factor=10.0)[0]
    assert math.isclose(soft["e_err"], ref["e_err"], rel_tol=1e-6)
    assert math.isclose(1 + soft["tc_err_vs_full"], math.sqrt(10.0) * (1 + ref["tc_err"]), rel_tol=1e-6)


@pytest.mark.parametrize("kind", ["wall", "pair"])
def test_contact_time(quick, kind):
    rows = quick[1]
    full = _sel(rows, f"impact/{kind}", kn_factor=1.0)
    err = [abs(r["tc_err"]) for r in full]
    assert all(a > b for a, b in zip(err, err[1:])), err
    # a softer law at the same dt/t_c: the same relative errors (the law has no other
    # time scale), and a contact sqrt(f) times longer than the stiff material's
    ref = next(r for r in full if r["n"] == 20)
    for r in _sel(rows, f"impact/{kind}", n=20.0):
        if r["kn_factor"] == 1:
            continue
        assert math.isclose(r["e_err"], ref["e_err"], rel_tol=0.05)
        assert math.isclose(1 + r["tc_err_vs_full"], math.sqrt(r["kn_factor"]), rel_tol=0.01)
        assert r["steps_per_tc_full"] == pytest.approx(20 / math.sqrt(r["kn_factor"]))


@pytest.mark.parametrize("kind", ["wall", "pair"])
def test_hertz_impacts_converge(quick, kind):
    """Hertz-Mindlin: the errors against Hertz's impact with the Tsuji dashpot fall with dt,
    to within 1% at t_c/100 (the issue's target at a fine timestep); a softer E at the
    same dt/t_c has the same relative errors and a contact f^(2/5) times longer."""
    rows = quick[1]
    full = _sel(rows, f"hertz/{kind}", kn_factor=1.0)
    assert [r["n"] for r in full] == [5, 10, 20, 50, 100]
    for key in ("e_err", "tc_err"):
        err = [abs(r[key]) for r in full]
        assert err[-1] < 0.01 and err[-1] < err[0] / 10, (key, err)
        assert all(b < a for a, b in zip(err[1:], err[2:])), (key, err)   # t_c/10 on
    assert full[0]["e_theory"] == pytest.approx(0.7, abs=1e-6)
    ref = next(r for r in full if r["n"] == 20)
    for r in _sel(rows, f"hertz/{kind}", n=20.0):
        if r["kn_factor"] == 1:
            continue
        assert r["e_err"] == pytest.approx(ref["e_err"], rel=0.05, abs=1e-5)
        assert 1 + r["tc_err_vs_full"] == pytest.approx(r["kn_factor"] ** 0.4, rel=0.01)
        assert r["steps_per_tc_full"] == pytest.approx(20 / r["kn_factor"] ** 0.4)


def test_energy_drift_falls_with_dt(quick):
    rows = _sel(quick[1], "packet", kn_factor=1.0)
    drift = [r["drift_rms"] for r in rows]
    assert len(rows) >= 4
    assert all(a > b for a, b in zip(drift, drift[1:])), drift
    assert next(r for r in rows if r["n"] == 50)["drift_rms"] < 1e-3


def test_drum(quick):
    rows = _sel(quick[1], "drum")
    ref = next(r for r in rows if r["n"] == 100 and r["kn_factor"] == 1)
    fine = next(r for r in rows if r["n"] == 50 and r["kn_factor"] == 1)
    assert 15 < ref["angle"] < 45                       # a measured, plausible angle
    assert abs(fine["angle"] - ref["angle"]) < 3.0, (fine["angle"], ref["angle"])
    for r in rows:
        assert r["dangerous"] == 0
        # dt = t_c / N with the pair style's own t_c (that of the lightest pair present,
        # at most a few percent longer than the nominal 1.8 mm pair's)
        assert 1.0 <= r["printed_tc_over_dt"] / r["n"] < 1.05
        # fewer steps per simulated second: a larger dt or a softer kn runs faster
        if r is not ref:
            assert r["phys_per_wall"] > ref["phys_per_wall"]


# ------------------------------------------------------------------------------------------
# the bulk scenes of polyhedra (exadem.polyhedron_bulk), in the same quick sweep
# ------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def bulk(quick):
    out = quick[0]
    with open(out / "polyhedron_bulk.csv") as fh:
        return [{k: _num(v) for k, v in r.items()} for r in csv.DictReader(fh)]


def _bulk(rows, scene, setting):
    return next(r for r in rows if r["scene"] == scene and r["setting"] == setting)


def test_bulk_outputs(quick, bulk):
    out = quick[0]
    for name in ("polyhedron_bulk.png", "polyhedron_bulk.csv", "polyhedron_bulk.md"):
        assert (out / name).stat().st_size > 0
    assert {(r["scene"], r["setting"]) for r in bulk} == {
        (scene, s) for scene in ("polydrum", "polybed")
        for s in ("oct r5 t_c/50", "oct r5 t_c/5", "sphere mu_r 0 t_c/20")}


def test_bulk_cost_falls_with_dt(bulk):
    """t_c/5 takes a tenth of the steps of t_c/50; it runs at least 1.5 times as much
    simulated time per wall second (measured 3 to 4 times: the contacts of the unsettled
    grains and the pouring cost the same per simulated second), and spheres run at least
    three times as many particle-steps per second as octahedra (measured 6 to 7 times)."""
    for scene in ("polydrum", "polybed"):
        fine, coarse = _bulk(bulk, scene, "oct r5 t_c/50"), _bulk(bulk, scene, "oct r5 t_c/5")
        spheres = _bulk(bulk, scene, "sphere mu_r 0 t_c/20")
        assert coarse["phys_per_wall"] > 1.5 * fine["phys_per_wall"]
        assert spheres["particle_steps_per_s"] > 3 * fine["particle_steps_per_s"]


def test_bed_of_octahedra_settles_at_fine_timesteps_only(bulk):
    """At t_c/5 the faces lying on faces (6 contacts at once: t_c,face/dt = 2.1) are
    beyond their stability: the bed does not come to rest (measured kinetic energy
    3e-2 N m g D against 1e-5 at t_c/50)."""
    fine, coarse = _bulk(bulk, "polybed", "oct r5 t_c/50"), _bulk(bulk, "polybed", "oct r5 t_c/5")
    assert fine["ke_end"] < 1e-3
    assert coarse["ke_end"] > 30 * fine["ke_end"]
    assert 0.5 < fine["phi"] < 0.75 and 4 < fine["coordination"] < 8


def test_drum_of_octahedra_stands_steeper_than_spheres(bulk):
    """Octahedra stand about 45 degrees in the quick drum, frictional spheres without
    rolling resistance about 22 (standard errors 2 to 3 degrees each)."""
    octa, spheres = _bulk(bulk, "polydrum", "oct r5 t_c/50"), _bulk(bulk, "polydrum", "sphere mu_r 0 t_c/20")
    assert 30 < octa["angle"] < 65
    assert spheres["angle"] < octa["angle"] - 8
    assert octa["depth"] > 0 and octa["torque"] > 0
