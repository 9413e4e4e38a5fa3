# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Chung & Ooi (2011) tests 1-5 with Hertz-Mindlin, in PKG-EXADEM and LIGGGHTS 3.8.

Both codes run Hertz-Mindlin from the same material (E, nu of alumina), restitution and
friction: PKG-EXADEM `pair_coeff ... hertz E .. nu .. restitution ..` and its wall,
LIGGGHTS `pair_style gran model hertz tangential history tangential_damping off` and its
`fix wall/gran`. The batches of impacts, their placement and the measurements are those
of impacts.py (the linear law's case). The references: Hertz's solution of the normal
impact (with the Tsuji dashpot, the dimensionless impact integrated here: the
restitution, the contact time and the largest overlap), the values Chung & Ooi's tests
take from it, and for the oblique impacts in gross sliding rigid-body impact theory, which
depends on the law through the restitution only.
"""
import dataclasses
import math
import pathlib
import string
import sys
import tempfile
import time

import numpy as np

import common
import impacts

sys.path.insert(0, str(common.REPO / "python"))
from exadem import hertz  # noqa: E402

TEMPLATES = common.HERE / "impacts"
CODES = ("exadem", "liggghts")
LABEL = {"exadem": "PKG-EXADEM", "liggghts": "LIGGGHTS", "analytic": "analytic"}


@dataclasses.dataclass(frozen=True)
class Params:
    R: float = 5.0e-3          # sphere radius (m)
    rho: float = 4000.0        # density (kg/m^3), alumina
    young: float = 3.8e11      # Young's modulus (Pa), alumina
    poisson: float = 0.23
    mu: float = 0.2
    e: float = 0.7             # restitution (1: tests 1 and 2 as Chung & Ooi run them)

    @property
    def m(self):
        return self.rho * 4.0 / 3.0 * math.pi * self.R ** 3

    @property
    def estar(self):
        return self.young / (2.0 * (1.0 - self.poisson ** 2))

    def meff(self, kind):
        return self.m if kind == "wall" else self.m / 2.0

    def reff(self, kind):
        return self.R if kind == "wall" else self.R / 2.0

    @property
    def z(self):
        """The dashpot's damping ratio relative to the secant stiffness (both codes)."""
        return hertz.damping_ratio(self.e)


def normal_theory(p, kind, vn):
    """Hertz's normal impact with the Tsuji dashpot (exadem.hertz)."""
    return hertz.normal_impact(p.estar, p.reff(kind), p.meff(kind), vn, p.e)


def oblique_theory(p, kind, vn, vt):
    """Rigid-body impact theory (impacts.oblique_theory), with this law's restitution."""
    return impacts.rigid_impact(p, kind, vn, vt, normal_theory(p, kind, vn)["e"])


class Scene(impacts.Scene):
    def tc(self, p):
        """The shortest contact time of the scene's impacts (the fastest normal speed): the
        timesteps are t_c/N of it."""
        return normal_theory(p, self.kind, max(i.vn for i in self.impacts))["tc"]


def input_script(code, p, scene, dt):
    text = (TEMPLATES / f"in.{code}_hertz").read_text()
    vmax = max(math.hypot(i.vn, i.vt) for i in scene.impacts)
    # (Hertz's contact lasts longer at lower speed: room for the slowest impact's)
    longest = normal_theory(p, scene.kind, min(i.vn for i in scene.impacts))["tc"]
    steps = impacts.PRE_STEPS + 1 + int(math.ceil(1.4 * longest / dt)) + 5
    return string.Template(text).substitute(
        skin=repr(p.R / 5), young=repr(p.young), poisson=repr(p.poisson), mu=repr(p.mu),
        e=repr(p.e), dt=repr(dt), steps=steps, vmax=repr(vmax),
        wall="" if scene.kind == "wall" else "# no wall: ")


def run_scene(p, scene, divs, workdir):
    jobs, keys = [], []
    for n in divs:
        dt = scene.tc(p) / n
        for code in CODES:
            wd = pathlib.Path(workdir) / f"hertz_e{p.e}_test{scene.test}_{code}_dt{n}"
            wd.mkdir(parents=True, exist_ok=True)
            (wd / "impacts.data").write_text(impacts.data_file(p, scene, dt))
            jobs.append((code, input_script(code, p, scene, dt), wd))
            keys.append((code, n, dt, wd))
    common.run_many(jobs)
    return {(code, n): impacts.measure(p, scene, dt, wd / "impacts.dump") for code, n, dt, wd in keys}


def scenes(quick=False):
    phases = [0.05, 0.5, 0.95] if quick else [0.05, 0.25, 0.5, 0.75, 0.95]
    angles = [10, 30, 60, 80] if quick else [1, 5, 10, 20, 30, 40, 50, 60, 70, 80, 85]
    v4 = [1.0, 4.0, 10.0, 25.0] if quick else [0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 12.5, 20.0, 30.0]
    speed, vn4 = 3.9, 5.0
    normal_divs = [20, 100] if quick else [20, 50, 100, 200]
    oblique_divs = [50, 200] if quick else [50, 200]

    def at_angles(vmag):
        return [impacts.Impact(f"{a} deg", vmag * math.cos(math.radians(a)),
                               vmag * math.sin(math.radians(a))) for a in angles]

    normal = [impacts.Impact(f"onset phase {f}", 0.2, 0.0, f) for f in phases]
    return [
        ("normal", Scene("1", "Normal impact of a sphere on a flat wall (0.2 m/s)", "wall", normal), normal_divs),
        ("normal", Scene("2", "Normal impact of two identical spheres (relative speed 0.2 m/s)", "pair",
                         normal), normal_divs),
        ("oblique", Scene("3", f"Oblique impact on a wall at constant speed {speed} m/s", "wall",
                          at_angles(speed)), oblique_divs),
        ("oblique", Scene("4", f"Oblique impact on a wall at constant normal velocity {vn4} m/s", "wall",
                          [impacts.Impact(f"vt {v} m/s", vn4, v) for v in v4]), oblique_divs),
        ("oblique", Scene("5", f"Oblique impact of two identical spheres (relative speed {speed} m/s)",
                          "pair", at_angles(speed)), oblique_divs),
    ]


# ---------------------------------------------------------------- tolerances

def normal_tolerances(p, dt, tc):
    """Relative tolerances against the analytic impact, h = pi dt / t_c (the contact's
    phase per step). Velocity Verlet errs on an oscillator by O(h^2); PKG-EXADEM's dashpot
    sees the velocity at the step (extrapolated), so its error stays O(h^2): h^2 for e,
    t_c and the largest overlap. LIGGGHTS's dashpot sees the velocity half a step late,
    an error of the dashpot's impulse of about z h (its share of the force times the lag
    in phase): z h + h^2. (The Tsuji dashpot vanishes at zero overlap: no step-function
    onset.) Code against code: the sum of both."""
    h = math.pi * dt / tc
    return {"exadem": h * h + 1e-5, "liggghts": p.z * h + h * h + 1e-5}


def oblique_tolerance(p, kind, imp, dt, tc, tension):
    """Absolute tolerances (rebound angle deg, spin rad/s) of one oblique impact, from the
    tangential impulse J_t: spin = R J_t / I, vt' = vt - J_t/m (twice, relative, for two
    spheres), h = pi dt / t_c.
      discretization, per code: mu m* vn (1 + e) times its normal tolerance (the normal
        impulse), plus the tangential spring's, of mass 2/7 m* and period about t_c, h^2 of
        its impulse bounded by (2/7) m* vt;
      model, code against code: LIGGGHTS's friction acts on |F_n| while the dashpot pulls at
        the end of a contact, PKG-EXADEM's on nothing then: mu J_tension;
      against rigid-body theory (sliding): the pulling part, mu J_tension (twice for
        LIGGGHTS), the lever arm (R - overlap/2), up to dmax/(2R) of the spin, and for two
        spheres the line of centres, which turns by alpha = vt_mean t_c / (2R) during the
        contact: J_t by mu m* (1 + e) vt alpha / 2, the rebound by up to alpha.
    The model terms count impacts.MODEL_SAFETY times, as in the linear law's case."""
    meff, safety = p.meff(kind), impacts.MODEL_SAFETY
    th = normal_theory(p, kind, imp.vn)
    tho = oblique_theory(p, kind, imp.vn, imp.vt)
    tol = normal_tolerances(p, dt, tc)
    e, vn, vt = th["e"], imp.vn, imp.vt
    to_spin = p.R / (0.4 * p.m * p.R ** 2)    # (each sphere of a pair takes J_t)
    to_vt = (2.0 if kind == "pair" else 1.0) / p.m
    h = math.pi * dt / tc

    def disc(code):
        return p.mu * meff * vn * (1 + e) * tol[code] + 2.0 / 7.0 * meff * vt * h * h

    pull = p.mu * tension
    alpha = 0.0 if kind == "wall" else 0.5 * (vt + tho["vt_out"]) * tc / (2 * p.R)
    geo = p.mu * meff * (1 + e) * vt * alpha / 2

    def convert(jt, de, extra_angle=0.0, extra_spin=0.0):
        vn_ref, vt_ref = e * vn, tho["vt_out"]
        dth = (abs(vn_ref) * to_vt * jt + abs(vt_ref) * vn * de) / (vn_ref ** 2 + vt_ref ** 2)
        return dict(theta=math.degrees(dth + extra_angle),
                    spin=to_spin * jt + extra_spin * abs(tho["spin"]))

    out = {("exadem", "liggghts"): convert(disc("exadem") + disc("liggghts") + safety * pull,
                                           tol["exadem"] + tol["liggghts"])}
    lever = th["dmax"] / (2 * p.R)
    if tho["sliding"]:    # (rigid-body theory without tangential compliance: sliding only)
        for code, pulls in (("exadem", 1), ("liggghts", 2)):
            out[(code, "analytic")] = convert(disc(code) + safety * (pulls * pull + geo), tol[code],
                                              extra_angle=safety * alpha, extra_spin=safety * lever)
    return out


# ---------------------------------------------------------------- checks

def normal_checks(p, scene, divs, res):
    tc = normal_theory(p, scene.kind, scene.impacts[0].vn)["tc"]

    def tolerances(n):
        return {code: {key: rel for key in ("e", "tc", "dmax")}
                for code, rel in normal_tolerances(p, scene.tc(p) / n, tc).items()}

    return impacts.compare_normal(scene, divs, res, lambda imp: normal_theory(p, scene.kind, imp.vn),
                                  tolerances, suffix=f", e = {p.e:g}")


def oblique_checks(p, scene, divs, res):
    def tolerances(n, i, imp):
        th = normal_theory(p, scene.kind, imp.vn)
        return oblique_tolerance(p, scene.kind, imp, scene.tc(p) / n, th["tc"], th["jtension"])

    return impacts.compare_oblique(scene, divs, res,
                                   lambda imp: oblique_theory(p, scene.kind, imp.vn, imp.vt),
                                   tolerances)


# ---------------------------------------------------------------- report

def _normal_table(p, scene, n, res):
    rows = []
    for i, imp in enumerate(scene.impacts):
        for code in CODES:
            r = res[(code, n)][i]
            rows.append((imp.label, LABEL[code], r["e"], r["tc"] * 1e6, r["dmax"] * 1e6))
    th = normal_theory(p, scene.kind, scene.impacts[0].vn)
    rows.append(("all", "analytic (Hertz)", th["e"], th["tc"] * 1e6, th["dmax"] * 1e6))
    return common.md_table(["impact", "code", "e", "t_c (us)", "max overlap (um)"], rows)


def _oblique_table(p, scene, n, res):
    rows = []
    for i, imp in enumerate(scene.impacts):
        tho = oblique_theory(p, scene.kind, imp.vn, imp.vt)
        ex, lg = res[("exadem", n)][i], res[("liggghts", n)][i]
        rows.append((f"{imp.theta_in:.2f}", "sliding" if tho["sliding"] else "sticking",
                     ex["theta_out"], lg["theta_out"], tho["theta_out"], ex["spin"], lg["spin"],
                     tho["spin"]))
    return common.md_table(["incident angle (deg)", "rigid theory", "rebound angle PKG-EXADEM",
                            "LIGGGHTS", "rigid", "spin PKG-EXADEM (rad/s)", "LIGGGHTS", "rigid"], rows)


def markdown(done, elapsed):
    p = done[0][0]
    out = ["## Case `hertz_impacts`: Chung & Ooi (2011) tests 1-5 with Hertz-Mindlin", "",
           "Hertz-Mindlin in both codes from the same material, restitution and friction: "
           "PKG-EXADEM `pair_coeff * * hertz E .. nu .. mu .. restitution ..` and `fix "
           "exadem/wall/plane ... hertz ...`, LIGGGHTS 3.8 `pair_style gran model hertz tangential "
           "history tangential_damping off` and `fix wall/gran model hertz ...` (the wall of the "
           "spheres' material). The impacts, their placement and the measurements are those of "
           "the case `impacts`. References: Hertz's normal impact with the Tsuji dashpot (the "
           "dimensionless impact integrated by Runge-Kutta), which gives the restitution asked, "
           "and for the oblique impacts in gross sliding rigid-body impact theory (which takes "
           "the law's restitution only); the sticking impacts are compared code against code.",
           "", f"Run time {elapsed:.1f} s.", "", "### Parameters", "",
           common.md_table(["parameter", "value"], [
               ("spheres", f"radius {p.R:g} m, density {p.rho:g} kg/m^3 (alumina)"),
               ("material", f"E = {p.young:g} Pa, nu = {p.poisson:g} (E* = {p.estar:.4g} Pa), the wall's too"),
               ("friction", f"mu = {p.mu:g}"),
               ("restitution", "1 (tests 1 and 2, elastic as Chung & Ooi) and 0.7 (tests 1-5)"),
               ("tangential", "Mindlin, k_t = 8 G* a, the displacement kept (both codes), no tangential dashpot")]),
           "", "### Tolerances", "", normal_tolerances.__doc__.strip().replace("\n    ", " "), "",
           oblique_tolerance.__doc__.strip().replace("\n    ", " "), ""]
    for p, kind, scene, divs, res, checks in done:
        out += [f"### Test {scene.test}, e = {p.e:g}: {scene.title}", ""]
        for n in divs:
            out += [f"dt = t_c/{n} = {scene.tc(p) / n:.4g} s:", ""]
            out += [_normal_table(p, scene, n, res) if kind == "normal" else _oblique_table(p, scene, n, res), ""]
        npass = sum(c.passed for c in checks)
        out += [f"Comparisons: {npass} of {len(checks)} within tolerance.", "", common.checks_table(checks), ""]
    return "\n".join(out)


def run(quick=False, workdir=None, figures=None):
    t0 = time.time()
    tmp = None
    if workdir is None:
        tmp = tempfile.TemporaryDirectory(prefix="validation-hertz-")
        workdir = tmp.name
    try:
        done = []
        for e in (1.0, 0.7):
            p = Params(e=e)
            for kind, scene, divs in scenes(quick):
                if kind == "oblique" and e == 1.0:
                    continue
                res = run_scene(p, scene, divs, workdir)
                checks = (normal_checks if kind == "normal" else oblique_checks)(p, scene, divs, res)
                done.append((p, kind, scene, divs, res, checks))
    finally:
        if tmp is not None:
            tmp.cleanup()
    checks = [c for item in done for c in item[5]]
    return common.CaseResult("hertz_impacts", markdown(done, time.time() - t0), checks, [])
