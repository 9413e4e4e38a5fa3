# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Single-impact benchmarks after Chung & Ooi (2011), tests 1-5, in PKG-EXADEM and LIGGGHTS.

Both codes run the linear spring-dashpot (Hooke) law with the same kn, kt, mu and normal
damping -m_eff G v_n, no tangential damping, gravity off. Each test is one batch of
independent impacts (spheres far apart, read from one data file both codes share), run
once per code and timestep. The measured quantities are compared with each other and with
the analytic solutions: the damped linear oscillator for the normal impact (tests 1, 2)
and rigid-body impact theory with Coulomb friction for the oblique impacts in gross
sliding (tests 3-5).
"""
import dataclasses
import math
import pathlib
import string
import tempfile
import time

import numpy as np

import common

TEMPLATES = common.HERE / "impacts"
CODES = ("exadem", "liggghts")


# ---------------------------------------------------------------- parameters

@dataclasses.dataclass(frozen=True)
class Params:
    R: float = 5.0e-3          # sphere radius (m)
    rho: float = 4000.0        # density (kg/m^3), alumina-like
    kn: float = 1.0e7          # normal stiffness (N/m)
    kt_over_kn: float = 2.0 / 7.0
    mu: float = 0.2            # Coulomb friction
    e_wall: float = 0.7        # sets G: the restitution of a sphere on the wall (m_eff = m)

    @property
    def m(self):
        return self.rho * 4.0 / 3.0 * math.pi * self.R ** 3

    @property
    def kt(self):
        return self.kn * self.kt_over_kn

    @property
    def gamman(self):
        """G (1/s) of the dashpot -m_eff G v_n that gives e_wall on the wall."""
        l = math.log(self.e_wall)
        zeta = -l / math.sqrt(math.pi ** 2 + l * l)
        return 2.0 * zeta * math.sqrt(self.kn / self.m)

    def meff(self, kind):
        return self.m if kind == "wall" else self.m / 2.0


P = Params()


# ---------------------------------------------------------------- analytic solutions

def normal_theory(p, kind, vn):
    """Linear spring-dashpot m_eff x'' = -kn x - m_eff G x', x(0) = 0, x'(0) = vn.

    The contact ends when x returns to 0 (the dashpot may pull at the end: neither code
    limits the normal force to repulsion). jtension: the impulse of that pull, the part of
    the contact where kn x + m_eff G x' < 0.
    """
    meff = p.meff(kind)
    w0 = math.sqrt(p.kn / meff)
    zeta = p.gamman / (2.0 * w0)
    a, wd = zeta * w0, w0 * math.sqrt(1.0 - zeta ** 2)
    tc = math.pi / wd
    tm = math.atan2(math.sqrt(1.0 - zeta ** 2), zeta) / wd     # x'(tm) = 0
    x = lambda t: vn / wd * math.exp(-a * t) * math.sin(wd * t)
    # force zero: tan(wd t) = -2 zeta sqrt(1 - zeta^2) / (1 - 2 zeta^2), wd t in (pi/2, pi)
    ts = (math.pi - math.atan2(2 * zeta * math.sqrt(1 - zeta ** 2), 1 - 2 * zeta ** 2)) / wd
    prim = lambda t: math.exp(-a * t) * (-a * math.sin(wd * t) - wd * math.cos(wd * t)) / (a * a + wd * wd)
    pull = meff * (w0 ** 2 * vn / wd * (prim(tc) - prim(ts)) - p.gamman * x(ts))
    return dict(w0=w0, zeta=zeta, tc=tc, e=math.exp(-a * tc), dmax=x(tm), jtension=-pull)


def oblique_theory(p, kind, vn, vt):
    """Rigid-body impact with Coulomb friction, no initial spin, I = 2/5 m R^2.

    vn, vt: normal and tangential incident velocity (relative velocity for two spheres).
    The normal impulse is J_n = m_eff (1 + e) vn. The slip of the contact point changes by
    (7/2) J_t / m on a wall and by 7 J_t / m between two equal spheres, so friction mu J_n
    cannot stop it when vt > (7/2) mu (1 + e) vn: gross sliding the whole impact, then
        tangential velocity out  vt' = vt - mu (1 + e) vn     (relative, for two spheres)
        spin (rolling sense)      w' = (5/2) mu (1 + e) vn / R  on a wall,
                                       (5/4) mu (1 + e) vn / R  each of two spheres.
    Otherwise the contact point stops and the sphere leaves rolling (no tangential
    compliance): vt' = 5/7 vt, w' = 5/7 vt / R (wall) or 5/14 vt / R (two spheres).
    """
    return rigid_impact(p, kind, vn, vt, normal_theory(p, kind, vn)["e"])


def rigid_impact(p, kind, vn, vt, e):
    """oblique_theory() for the restitution e (any law's; shared with hertz_impacts.py)."""
    sliding = vt > 3.5 * p.mu * (1.0 + e) * vn
    if sliding:
        vt_out = vt - p.mu * (1.0 + e) * vn
        spin = (2.5 if kind == "wall" else 1.25) * p.mu * (1.0 + e) * vn / p.R
    else:
        vt_out = 5.0 / 7.0 * vt
        spin = (5.0 / 7.0 if kind == "wall" else 5.0 / 14.0) * vt / p.R
    return dict(sliding=sliding, vt_out=vt_out, spin=spin, e=e,
                theta_out=math.degrees(math.atan2(vt_out, e * vn)))


# ---------------------------------------------------------------- scenes

@dataclasses.dataclass
class Impact:
    label: str
    vn: float          # normal approach speed (relative, for two spheres)
    vt: float          # tangential incident speed (relative, for two spheres)
    phase: float = 0.37   # fraction of a step at which the contact begins

    @property
    def theta_in(self):
        return math.degrees(math.atan2(self.vt, self.vn))


@dataclasses.dataclass
class Scene:
    test: str          # "1" .. "5"
    title: str
    kind: str          # "wall": sphere on the plane z = 0; "pair": two equal spheres
    impacts: list

    def tc(self, p):
        return normal_theory(p, self.kind, 1.0)["tc"]


PRE_STEPS = 3          # free flight before the first contact
SPACING = 0.03         # between neighbouring impacts (no contact across them)


def data_file(p, scene, dt):
    """LAMMPS data file (atom_style sphere = LIGGGHTS granular) of the scene's spheres.

    Each impact is placed so that its contact begins (PRE_STEPS + phase) steps into the
    run, with the line of centres along the normal at that instant.
    """
    d = 2 * p.R
    atoms, vels = [], []
    for k, imp in enumerate(scene.impacts):
        t0 = (PRE_STEPS + imp.phase) * dt
        y = k * SPACING
        if scene.kind == "wall":     # normal +z (the plane z = 0), tangential +x
            atoms.append((k + 1, 0.0, y, p.R + imp.vn * t0))
            vels.append((k + 1, imp.vt, 0.0, -imp.vn))
        else:                        # A at -x, B at +x; normal x, tangential y
            a = (-(p.R + imp.vn * t0 / 2), y - imp.vt * t0 / 2, 0.0)
            atoms.append((2 * k + 1, *a))
            atoms.append((2 * k + 2, -a[0], 2 * y - a[1], 0.0))
            vels.append((2 * k + 1, imp.vn / 2, imp.vt / 2, 0.0))
            vels.append((2 * k + 2, -imp.vn / 2, -imp.vt / 2, 0.0))
    ylo, yhi = -SPACING, len(scene.impacts) * SPACING
    lines = [f"{scene.title} (generated by validation/impacts.py)", "",
             f"{len(atoms)} atoms", "1 atom types", "",
             "-0.05 0.05 xlo xhi", f"{ylo} {yhi} ylo yhi", "-0.02 0.05 zlo zhi", "",
             "Atoms", ""]
    lines += [f"{i} 1 {d!r} {p.rho!r} {x!r} {y!r} {z!r}" for i, x, y, z in atoms]
    lines += ["", "Velocities", ""]
    lines += [f"{i} {vx!r} {vy!r} {vz!r} 0 0 0" for i, vx, vy, vz in vels]
    return "\n".join(lines) + "\n"


def steps_for(p, scene, dt):
    # room for a contact up to 40% longer than the analytic one, then a few free steps
    return PRE_STEPS + 1 + int(math.ceil(1.4 * scene.tc(p) / dt)) + 5


def input_script(code, p, scene, dt):
    text = (TEMPLATES / f"in.{code}").read_text()
    return string.Template(text).substitute(
        skin=repr(p.R / 5), kn=repr(p.kn), kt=repr(p.kt), mu=repr(p.mu),
        gamman=repr(p.gamman), dt=repr(dt), steps=steps_for(p, scene, dt),
        wall="" if scene.kind == "wall" else "# no wall: ")


# ---------------------------------------------------------------- measurement

def _crossing(t, g, k):
    """Time between frames k-1 and k where the gap g changes sign (linear)."""
    return t[k - 1] + (t[k] - t[k - 1]) * g[k - 1] / (g[k - 1] - g[k])


def measure(p, scene, dt, dump):
    """Per impact: restitution, contact time, steps with force, max overlap, rebound."""
    steps, col = common.read_dump_frames(dump)
    t = steps * dt
    out = []
    for k, imp in enumerate(scene.impacts):
        if scene.kind == "wall":
            a = k
            gap = col["z"][:, a] - p.R
            fmag = np.sqrt(col["fx"][:, a] ** 2 + col["fy"][:, a] ** 2 + col["fz"][:, a] ** 2)
            vn_out, vt_out = col["vz"][-1, a], col["vx"][-1, a]
            spin, spin_b = col["omegay"][-1, a], math.nan
        else:
            a, b = 2 * k, 2 * k + 1
            dx = np.stack([col[c][:, b] - col[c][:, a] for c in ("x", "y", "z")])
            gap = np.linalg.norm(dx, axis=0) - 2 * p.R
            fmag = np.sqrt(col["fx"][:, a] ** 2 + col["fy"][:, a] ** 2 + col["fz"][:, a] ** 2)
            vn_out = -(col["vx"][-1, a] - col["vx"][-1, b])
            vt_out = col["vy"][-1, a] - col["vy"][-1, b]
            # rolling sense: both spheres turn the same way, -z for A moving +y
            spin, spin_b = -col["omegaz"][-1, a], -col["omegaz"][-1, b]
        inside = np.nonzero(gap < 0)[0]
        if len(inside) == 0:
            raise RuntimeError(f"test {scene.test}, {imp.label}: no contact")
        k_in = inside[0]
        after = np.nonzero((gap >= 0) & (np.arange(len(gap)) > k_in))[0]
        if len(after) == 0 or after[0] > len(gap) - 3:
            raise RuntimeError(f"test {scene.test}, {imp.label}: contact not over at the end")
        k_out = after[0]
        t_in, t_out = _crossing(t, gap, k_in), _crossing(t, gap, k_out)
        ov = -gap
        j = int(np.argmax(ov))
        denom = 2 * ov[j] - ov[j - 1] - ov[j + 1]
        dmax = ov[j] + (ov[j + 1] - ov[j - 1]) ** 2 / (8 * denom) if denom > 0 else ov[j]
        out.append(dict(label=imp.label, theta_in=imp.theta_in, vn=imp.vn, vt=imp.vt,
                        e=vn_out / imp.vn, tc=t_out - t_in, nforce=int(np.count_nonzero(fmag)),
                        dmax=dmax, vt_out=vt_out, spin=spin, spin_b=spin_b,
                        theta_out=math.degrees(math.atan2(vt_out, vn_out))))
    return out


def run_scene(p, scene, divs, workdir):
    """Run a scene in both codes at dt = t_c / N for each N in divs.

    Returns {(code, N): [per-impact dict]}.
    """
    jobs, keys = [], []
    for n in divs:
        dt = scene.tc(p) / n
        for code in CODES:
            wd = pathlib.Path(workdir) / f"test{scene.test}_{code}_dt{n}"
            wd.mkdir(parents=True, exist_ok=True)
            (wd / "impacts.data").write_text(data_file(p, scene, dt))
            jobs.append((code, input_script(code, p, scene, dt), wd))
            keys.append((code, n, dt, wd))
    common.run_many(jobs)
    return {(code, n): measure(p, scene, dt, wd / "impacts.dump") for code, n, dt, wd in keys}


# ---------------------------------------------------------------- the five tests

def scenes(quick=False):
    """Tests 1-5 with the timesteps t_c/N they are run at (t_c of the test's contact)."""
    phases = [0.05, 0.5, 0.95] if quick else [0.05, 0.25, 0.5, 0.75, 0.95]
    angles = [10, 30, 60, 80] if quick else [1, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50, 55,
                                             60, 65, 70, 75, 80, 85]
    v4 = [1.0, 4.0, 10.0, 25.0] if quick else [0.25, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0,
                                               6.0, 7.0, 8.0, 10.0, 12.5, 15.0, 20.0, 30.0]
    speed, vn4 = 3.9, 5.0
    normal_divs = [20, 100] if quick else [10, 20, 50, 100, 200]
    oblique_divs = [20, 100] if quick else [20, 100, 400]

    def at_angles(vmag):
        return [Impact(f"{a} deg", vmag * math.cos(math.radians(a)), vmag * math.sin(math.radians(a)))
                for a in angles]

    return [
        (Scene("1", "Normal impact of a sphere on a flat wall (1 m/s)", "wall",
               [Impact(f"onset phase {f}", 1.0, 0.0, f) for f in phases]), normal_divs),
        (Scene("2", "Normal impact of two identical spheres (relative speed 2 m/s)", "pair",
               [Impact(f"onset phase {f}", 2.0, 0.0, f) for f in phases]), normal_divs),
        (Scene("3", f"Oblique impact on a wall at constant speed {speed} m/s", "wall",
               at_angles(speed)), oblique_divs),
        (Scene("4", f"Oblique impact on a wall at constant normal velocity {vn4} m/s", "wall",
               [Impact(f"vt {v} m/s", vn4, v) for v in v4]), oblique_divs),
        (Scene("5", f"Oblique impact of two identical spheres (relative speed {speed} m/s)", "pair",
               at_angles(speed)), oblique_divs),
    ]


# ---------------------------------------------------------------- tolerances

def normal_tolerances(p, kind, dt):
    """Relative tolerances of each code against the analytic normal impact.

    eps = G dt, eta = w0 dt.
    PKG-EXADEM: second order (its dashpot is corrected at the onset and end of a contact);
      velocity Verlet's own error on an oscillator is O(eta^2) (phase eta^2/24 per rad):
      eta^2 / 2 for e, t_c and the max overlap.
    LIGGGHTS (plain Hooke law in velocity Verlet, first order):
      e: the dashpot of the first and the last step of a contact acts for a whole step on
         v_in and v_out while the contact filled only part of them: |dJ| <= m_eff G dt
         (v_in + v_out), so |de| <= (1 + e) eps;
      t_c: the dashpot sees the velocity half a step late, v(t - dt/2) = v - a dt/2,
         which adds kn eps/2 to the stiffness: t_c shorter by eps/4; allowed eps/2;
      max overlap: the first step's dashpot can take up to G dt v_in from the approach
         speed, and the peak overlap scales with it: eps.
    Each gets + eta^2/2 for the integrator; code against code: the sum of both.
    """
    th = normal_theory(p, kind, 1.0)
    eps, eta2 = p.gamman * dt, (th["w0"] * dt) ** 2 / 2
    e = th["e"]
    return {"exadem": dict(e=eta2, tc=eta2, dmax=eta2),
            "liggghts": dict(e=(1 + e) / e * eps + eta2, tc=eps / 2 + eta2, dmax=eps + eta2)}


MODEL_SAFETY = 1.5     # the model terms of the oblique tolerances are first-order estimates


def oblique_tolerances(p, kind, imp, dt, vt_ref=None):
    """Absolute tolerances of the rebound angle (deg) and spin (rad/s) of one oblique impact.

    Both outputs follow from the tangential impulse J_t on a sphere (no initial spin):
    spin = R J_t / I, tangential rebound velocity = vt - J_t / m (twice that, relative, for
    two spheres), so the terms are impulses, then converted.
      discretization, per code: mu m_eff vn de (the normal impulse's error, de the code's
        restitution tolerance above), plus, sliding, mu m_eff G vn dt (the onset, when the
        dashpot force is there before the tangential spring, resolved to a step), or,
        sticking, (2/7) m_eff vt w_t dt (the tangential spring, an oscillator of mass
        (2/7) m_eff and frequency w_t = sqrt(kt / ((2/7) m_eff)), started up to a step of
        slip off);
      LIGGGHTS vs PKG-EXADEM (model): LIGGGHTS keeps friction mu |F_n| while the dashpot
        pulls at the end of the contact, PKG-EXADEM none: up to mu J_tension.
      against rigid-body theory (sliding only; model): friction acts on the normal force
        while it pushes, mu (J_n + J_tension) in PKG-EXADEM, mu (J_n + 2 J_tension) in
        LIGGGHTS, instead of mu J_n; the onset, where the dashpot force is there before the
        tangential spring can carry mu F_n (kt vt t < mu (m_eff G vn + kn vn t) for
        t < t* = mu m_eff G vn / (kt vt - mu kn vn)), costs mu m_eff G vn t* / 2; the lever
        arm (R - overlap/2) lowers the spin by up to dmax / (2R); for two spheres the line
        of centres turns by alpha = vt_mean t_c / (2 R) during the contact, which lowers the
        approach speed by vt alpha / 2 on average (J_t by mu m_eff (1+e) vt alpha / 2) and
        turns the rebound by up to alpha.
    The model terms count MODEL_SAFETY times. vt_ref: the measured tangential rebound
    velocity the angle tolerance of code against code is scaled with (default: theory's).
    """
    m, R = p.m, p.R
    inertia = 0.4 * m * R * R
    meff = p.meff(kind)
    thn = normal_theory(p, kind, imp.vn)
    tho = oblique_theory(p, kind, imp.vn, imp.vt)
    e, vn, vt, mu, G = thn["e"], imp.vn, imp.vt, p.mu, p.gamman
    de = {c: t["e"] * e for c, t in normal_tolerances(p, kind, dt).items()}
    wt = math.sqrt(p.kt / (2.0 / 7.0 * meff))

    def disc(code):
        j = mu * meff * vn * de[code]
        if tho["sliding"]:
            return j + mu * meff * G * vn * dt
        return j + 2.0 / 7.0 * meff * vt * wt * dt

    jt_pull = mu * thn["jtension"]
    ts = mu * meff * G * vn / (p.kt * vt - mu * p.kn * vn) if tho["sliding"] else 0.0
    onset = 0.5 * mu * meff * G * vn * ts
    alpha = 0.0 if kind == "wall" else 0.5 * (vt + tho["vt_out"]) * thn["tc"] / (2 * R)
    geo = mu * meff * (1 + e) * vt * alpha / 2
    k = 1.0 if kind == "wall" else 2.0

    def convert(jtol, detol, vt_ref, spin_ref, extra_spin=0.0, extra_angle=0.0):
        vn_ref = e * vn
        dvt, dvn = k * jtol / m, vn * detol
        dth = (abs(vn_ref) * dvt + abs(vt_ref) * dvn) / (vn_ref ** 2 + vt_ref ** 2)
        return dict(theta=math.degrees(dth + extra_angle),
                    spin=R * jtol / inertia + extra_spin * abs(spin_ref))

    out = {}
    out[("exadem", "liggghts")] = convert(
        disc("exadem") + disc("liggghts") + MODEL_SAFETY * jt_pull,
        de["exadem"] + de["liggghts"], tho["vt_out"] if vt_ref is None else vt_ref, tho["spin"])
    if tho["sliding"]:
        lever = normal_theory(p, kind, vn)["dmax"] / (2 * R)
        for code, pulls in (("exadem", 1), ("liggghts", 2)):
            out[(code, "analytic")] = convert(
                disc(code) + MODEL_SAFETY * (pulls * jt_pull + onset + geo), de[code],
                tho["vt_out"], tho["spin"], extra_spin=MODEL_SAFETY * lever,
                extra_angle=MODEL_SAFETY * alpha)
    return out


# ---------------------------------------------------------------- comparisons

LABEL = {"exadem": "PKG-EXADEM", "liggghts": "LIGGGHTS", "analytic": "analytic"}
NORMAL_Q = (("e", "restitution e", 1.0), ("tc", "contact time t_c (us)", 1e6),
            ("dmax", "max overlap (um)", 1e6))


def _worst(test, what, label, where, items):
    """One Check for the worst of (impact label, value, reference, tol) items."""
    lab, v, r, t = max(items, key=lambda it: abs(it[1] - it[2]) / it[3])
    return common.Check(test, what, v, r, t, label, f"{where}, worst of {len(items)}: {lab}")


def compare_normal(scene, divs, res, theory, tolerances, suffix=""):
    """The checks of a normal-impact scene: each code against theory(impact) (a dict of e,
    tc, dmax) and the codes against each other, at each dt = t_c/N; tolerances(N):
    {code: {quantity: relative tolerance}} (code against code: the sum). Shared with
    hertz_impacts.py."""
    checks = []
    for n in divs:
        tol = tolerances(n)
        for key, what, unit in NORMAL_Q:
            for a, b in (("exadem", "analytic"), ("liggghts", "analytic"), ("exadem", "liggghts")):
                items = []
                for i, imp in enumerate(scene.impacts):
                    ref = theory(imp)[key] if b == "analytic" else res[(b, n)][i][key]
                    rel = tol[a][key] + (tol[b][key] if b != "analytic" else 0.0)
                    items.append((imp.label, res[(a, n)][i][key] * unit, ref * unit,
                                  rel * abs(ref) * unit))
                checks.append(_worst(scene.test, what + suffix, f"{LABEL[a]} vs {LABEL[b]}",
                                     f"dt = t_c/{n}", items))
    return checks


def compare_oblique(scene, divs, res, theory, tolerances):
    """The checks of an oblique-impact scene: rebound angle and spin of each code against
    theory(impact) (rigid-body impact theory) and of the codes against each other;
    tolerances(N, i, impact): {(code, code or "analytic"): {"theta": deg, "spin": rad/s}},
    with "analytic" entries where the theory applies (gross sliding). For two spheres,
    both turn alike. Shared with hertz_impacts.py."""
    checks = []
    for n in divs:
        groups = {}
        for i, imp in enumerate(scene.impacts):
            tho = theory(imp)
            for (a, b), tol in tolerances(n, i, imp).items():
                for key, what in (("theta_out", "rebound angle (deg)"), ("spin", "spin (rad/s)")):
                    ref = tho[key] if b == "analytic" else res[(b, n)][i][key]
                    tkey = "theta" if key == "theta_out" else "spin"
                    groups.setdefault((a, b, key, what), []).append(
                        (imp.label, res[(a, n)][i][key], ref, tol[tkey]))
        for (a, b, key, what), items in groups.items():
            where = f"dt = t_c/{n}" + (", sliding" if b == "analytic" else "")
            checks.append(_worst(scene.test, what, f"{LABEL[a]} vs {LABEL[b]}", where, items))
        if scene.kind == "pair":     # both spheres turn alike (to round-off)
            for code in CODES:
                items = [(imp.label, r["spin_b"], r["spin"], 1e-9 * max(abs(r["spin"]), 1.0))
                         for imp, r in zip(scene.impacts, res[(code, n)])]
                checks.append(_worst(scene.test, "spin of sphere B (rad/s)",
                                     f"{LABEL[code]}: B vs A", f"dt = t_c/{n}", items))
    return checks


def normal_checks(p, scene, divs, res):
    return compare_normal(scene, divs, res, lambda imp: normal_theory(p, scene.kind, imp.vn),
                          lambda n: normal_tolerances(p, scene.kind, scene.tc(p) / n))


def oblique_checks(p, scene, divs, res):
    return compare_oblique(
        scene, divs, res, lambda imp: oblique_theory(p, scene.kind, imp.vn, imp.vt),
        lambda n, i, imp: oblique_tolerances(p, scene.kind, imp, scene.tc(p) / n,
                                             vt_ref=res[("liggghts", n)][i]["vt_out"]))


# ---------------------------------------------------------------- report

def _normal_table(p, scene, n, res):
    rows = []
    for i, imp in enumerate(scene.impacts):
        for code in CODES:
            r = res[(code, n)][i]
            rows.append((imp.label, LABEL[code], r["e"], r["tc"] * 1e6, r["nforce"],
                         r["dmax"] * 1e6, r["e"] * imp.vn))
    th = normal_theory(p, scene.kind, scene.impacts[0].vn)
    rows.append(("all", "analytic", th["e"], th["tc"] * 1e6, f"{th['tc'] / (scene.tc(p) / n):.2f}",
                 th["dmax"] * 1e6, th["e"] * scene.impacts[0].vn))
    return common.md_table(["impact", "code", "e", "t_c (us)", "steps with force",
                            "max overlap (um)", "rebound speed (m/s)"], rows)


def _oblique_table(p, scene, n, res):
    rows = []
    for i, imp in enumerate(scene.impacts):
        tho = oblique_theory(p, scene.kind, imp.vn, imp.vt)
        ex, lg = res[("exadem", n)][i], res[("liggghts", n)][i]
        rows.append((f"{imp.theta_in:.2f}", f"{imp.vn:.4g}", f"{imp.vt:.4g}",
                     "sliding" if tho["sliding"] else "sticking",
                     ex["vt_out"], lg["vt_out"], ex["e"] * imp.vn, lg["e"] * imp.vn,
                     ex["theta_out"], lg["theta_out"], tho["theta_out"],
                     ex["spin"], lg["spin"], tho["spin"], ex["tc"] * 1e6, lg["tc"] * 1e6))
    return common.md_table(
        ["incident angle (deg)", "vn (m/s)", "vt (m/s)", "rigid theory",
         "vt' PKG-EXADEM", "vt' LIGGGHTS", "vn' PKG-EXADEM", "vn' LIGGGHTS",
         "rebound angle PKG-EXADEM", "LIGGGHTS", "rigid", "spin PKG-EXADEM (rad/s)", "LIGGGHTS", "rigid",
         "t_c PKG-EXADEM (us)", "t_c LIGGGHTS (us)"], rows)


def _params_markdown(p):
    thw, thp = normal_theory(p, "wall", 1.0), normal_theory(p, "pair", 1.0)
    rows = [("radius R", f"{p.R} m"), ("density", f"{p.rho} kg/m^3"), ("mass m", f"{p.m:.6g} kg"),
            ("kn", f"{p.kn:.6g} N/m"), ("kt", f"{p.kt:.6g} N/m (2/7 kn)"), ("mu", f"{p.mu}"),
            ("normal damping G", f"{p.gamman:.6g} 1/s (force -m_eff G v_n; LIGGGHTS gamman, "
                                 "PKG-EXADEM gamman)"),
            ("tangential damping", "none (LIGGGHTS gammat 0, tangential_damping off)"),
            ("gravity", "off"),
            ("sphere-wall (m_eff = m)", f"zeta {thw['zeta']:.5f}, e {thw['e']:.5f}, "
                                        f"t_c {thw['tc'] * 1e6:.5f} us"),
            ("sphere-sphere (m_eff = m/2)", f"zeta {thp['zeta']:.5f}, e {thp['e']:.5f}, "
                                            f"t_c {thp['tc'] * 1e6:.5f} us"),
            ("timesteps", "dt = t_c/N of the test's contact (t_c/100 the main one, t_c/20 coarse)")]
    return common.md_table(["parameter", "value"], rows)


TOLERANCE_TEXT = """\
Tolerances are absolute in the units of each quantity and computed per impact from the
analytic linear spring-dashpot solution, with eps = G dt and eta = w0 dt (w0 = sqrt(kn/m_eff)):

* **Normal impact (tests 1, 2)**, relative:
  * PKG-EXADEM against analytic: eta^2/2 for e, t_c and the max overlap. Its dashpot is
    corrected at the first and last step of a contact, which leaves the second-order error
    of velocity Verlet on an oscillator (frequency error eta^2/24); eta^2/2 is 0.05 % at
    t_c/100 and 1.2 % at t_c/20.
  * LIGGGHTS against analytic (plain Hooke law, first order): the dashpot of the first and
    last step acts for a whole step on v_in and v_out while the contact filled only part
    of it, |dJ| <= m_eff G dt (v_in + v_out), so |de| <= (1+e) eps, i.e. (1+e)/e eps
    relative; it sees the velocity half a step late, v(t - dt/2) = v - a dt/2, which
    stiffens the spring by kn eps/2: t_c is short by eps/4, allowed eps/2; the first
    step's dashpot takes up to G dt v_in off the approach speed, which the peak overlap
    scales with: eps. Each + eta^2/2.
  * PKG-EXADEM against LIGGGHTS: the sum of both.
* **Oblique impact (tests 3-5)**: both the spin (R J_t / I) and the tangential rebound
  velocity follow from the tangential impulse J_t, so the terms are impulses:
  * discretization, per code: mu m_eff vn de (the normal impulse's error), plus, in gross
    sliding, mu m_eff G vn dt (the onset, when the dashpot force is there before the
    tangential spring, resolved to a step), or, sticking, (2/7) m_eff vt w_t dt (the
    tangential spring is an oscillator of mass (2/7) m_eff and frequency
    w_t = sqrt(kt/((2/7) m_eff)), started up to one step of slip off);
  * PKG-EXADEM against LIGGGHTS (model difference): LIGGGHTS keeps friction mu |F_n| while the
    dashpot pulls at the end of the contact, PKG-EXADEM transmits none: up to
    mu J_tension, J_tension the analytic impulse of that pull ({pull_wall:.2f} % of J_n on
    the wall, {pull_pair:.2f} % between two spheres);
  * against rigid-body theory (gross sliding only, where it holds): friction acts on the
    pushing normal force, mu (J_n + J_tension) in PKG-EXADEM, mu (J_n + 2 J_tension) in
    LIGGGHTS, not mu J_n; the onset, before the spring can carry mu F_n
    (t* = mu m_eff G vn / (kt vt - mu kn vn)), costs mu m_eff G vn t*/2; the lever arm
    R - overlap/2 lowers the spin by up to dmax/(2R); for two spheres the line of centres
    turns by alpha = vt_mean t_c/(2R) during the contact, which lowers the approach speed
    by vt alpha/2 on average and turns the rebound by up to alpha ({alpha:.2f} deg at grazing
    incidence in test 5);
  * the model terms are first-order estimates and count 1.5 times; the impulse tolerance
    gives the spin's as R dJ_t / I and the rebound angle's through
    d(theta') = (|vn'| dvt' + |vt'| dvn') / |v'|^2.
* In the sticking regime rigid-body theory (the sphere leaves rolling) is not a reference:
  the tangential spring stores energy and gives it back (the spin is up to 1.8 times the
  rolling value and the contact point's slip reverses), so there the codes are compared
  with each other only.
"""


def _tolerance_text(p):
    pull = {k: 100 * normal_theory(p, k, 1.0)["jtension"] / (p.meff(k) * (1 + normal_theory(p, k, 1.0)["e"]))
            for k in ("wall", "pair")}
    th = normal_theory(p, "pair", 1.0)
    vt = 3.9 * math.sin(math.radians(85))
    return TOLERANCE_TEXT.format(pull_wall=pull["wall"], pull_pair=pull["pair"],
                                 alpha=math.degrees(vt * th["tc"] / (2 * p.R)))


def _model_difference(p, scene, divs, res):
    """At the finest dt: the spin difference against LIGGGHTS's friction while pulled."""
    n = max(divs)
    ratios = []
    for imp, a, b in zip(scene.impacts, res[("exadem", n)], res[("liggghts", n)]):
        est = p.mu * normal_theory(p, scene.kind, imp.vn)["jtension"] * p.R / (0.4 * p.m * p.R ** 2)
        ratios.append((a["spin"] - b["spin"]) / est)
    return (f"At dt = t_c/{n} the spin difference PKG-EXADEM - LIGGGHTS is {min(ratios):+.2f} to "
            f"{max(ratios):+.2f} times mu J_tension R / I (the friction LIGGGHTS keeps while the "
            "dashpot pulls at the end of the contact, PKG-EXADEM none): what remains of the "
            "difference as dt goes to 0 is that model difference.")


def markdown(p, done, elapsed):
    out = ["## Case `impacts`: single impacts after Chung & Ooi (2011), tests 1-5", "",
           "Linear spring-dashpot (Hooke) contact in both codes: PKG-EXADEM `pair_style "
           "exadem/sphere` + `fix exadem/wall/plane` with `gamman`, LIGGGHTS 3.8 `pair_style gran "
           "model hooke/stiffness tangential history` + `fix wall/gran ... primitive type 1 zplane "
           "0.0` (damping -gamman m_eff v_n: `absolute_damping off`, the default). Each test is "
           "one batch of independent impacts read from one data file both codes share; each "
           "contact begins a chosen fraction of a step into the run (its onset phase). Measured "
           "from a dump of every step: rebound velocities and spin after the contact, contact "
           "time (overlap sign changes interpolated linearly), steps with a nonzero force, max "
           "overlap (parabola through the three largest samples).", "",
           f"Run time {elapsed:.1f} s.", "", "### Parameters", "", _params_markdown(p), "",
           "### Tolerances", "", _tolerance_text(p)]
    for scene, divs, res, checks, figs in done:
        out += [f"### Test {scene.test}: {scene.title}", ""]
        out += [f"![test {scene.test}](figures/{f.name})" for f in figs] + [""]
        if scene.test == "2" and done[0][4]:
            out += ["(Its convergence plot is the lower row of the figure of test 1.)", ""]
        for n in divs:
            dt = scene.tc(p) / n
            out += [f"dt = t_c/{n} = {dt:.4g} s:", ""]
            out += [_normal_table(p, scene, n, res) if scene.test in ("1", "2")
                    else _oblique_table(p, scene, n, res), ""]
        if scene.test not in ("1", "2"):
            out += [_model_difference(p, scene, divs, res), ""]
        npass = sum(c.passed for c in checks)
        out += [f"Comparisons: {npass} of {len(checks)} within tolerance.", "",
                common.checks_table(checks), ""]
    return "\n".join(out)


# ---------------------------------------------------------------- figures

def _figure_normal(p, done, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5), constrained_layout=True)
    for row, (scene, divs, res, _, _) in zip(axes, done):
        th = normal_theory(p, scene.kind, scene.impacts[0].vn)
        ns = np.array(divs, dtype=float)
        for ax, (key, what, _) in zip(row, NORMAL_Q):
            for code, mk in (("exadem", "o"), ("liggghts", "s")):
                errs = [[abs(r[key] / th[key] - 1) for r in res[(code, n)]] for n in divs]
                for n, ev in zip(divs, errs):
                    ax.plot([n] * len(ev), np.maximum(ev, 1e-9), mk, ms=4, alpha=0.4,
                            color="C0" if code == "exadem" else "C1")
                ax.plot(ns, np.maximum([max(ev) for ev in errs], 1e-9), mk + "-",
                        color="C0" if code == "exadem" else "C1", label=f"{LABEL[code]} (worst phase)")
                tol = [normal_tolerances(p, scene.kind, scene.tc(p) / n)[code][key] for n in divs]
                ax.plot(ns, tol, "--", color="C0" if code == "exadem" else "C1",
                        label=f"{LABEL[code]} tolerance")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("t_c / dt")
            ax.set_ylabel(f"|relative error| of {what.split(' (')[0]}")
            ax.set_title(f"test {scene.test} ({'sphere-wall' if scene.kind == 'wall' else 'sphere-sphere'})")
            ax.grid(True, which="both", alpha=0.3)
        row[0].legend(fontsize=7)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _figure_oblique(p, scene, divs, res, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(12, 8.5), constrained_layout=True,
                             gridspec_kw=dict(height_ratios=[3, 2]))
    th_in = np.array([imp.theta_in for imp in scene.impacts])
    # rigid-body theory on a fine grid of the same family of impacts
    first, last = scene.impacts[0], scene.impacts[-1]
    if scene.test == "4":
        fine = [(first.vn, v) for v in np.linspace(0.0, last.vt, 400)]
    else:
        vmag = math.hypot(first.vn, first.vt)
        fine = [(vmag * math.cos(a), vmag * math.sin(a)) for a in np.radians(np.linspace(0.1, 89, 400))]
    ang = np.array([math.degrees(math.atan2(vt, vn)) for vn, vt in fine])
    theo = [oblique_theory(p, scene.kind, vn, vt) for vn, vt in fine]
    slide = np.array([t["sliding"] for t in theo])
    for col, (key, tkey, ylab) in enumerate((("theta_out", "theta", "rebound angle (deg)"),
                                             ("spin", "spin", "post-impact spin, rolling sense (rad/s)"))):
        ax, dax = axes[0, col], axes[1, col]
        y = np.array([t[key] for t in theo])
        ax.plot(ang[slide], y[slide], "k-", lw=1.2, label="rigid-body theory, gross sliding")
        ax.plot(ang[~slide], y[~slide], "k:", lw=1.0, label="rigid-body theory, rolling (not compared)")
        for n in divs:
            big = n == 100
            for code, mk, c in (("exadem", "o", "C0"), ("liggghts", "x", "C1")):
                ax.plot(th_in, [r[key] for r in res[(code, n)]], mk, color=c,
                        ms=6 if big else 3.5, alpha=1.0 if big else 0.55,
                        mfc="none" if code == "exadem" else None,
                        label=f"{LABEL[code]} dt = t_c/{n}")
            diff = [a[key] - b[key] for a, b in zip(res[("exadem", n)], res[("liggghts", n)])]
            dmax = max([dmax] + [abs(d) for d in diff]) if n != divs[0] else max(abs(d) for d in diff)
            dax.plot(th_in, diff, "o-", ms=4, lw=1, label=f"PKG-EXADEM - LIGGGHTS, dt = t_c/{n}")
        n = 100 if 100 in divs else divs[-1]
        tol = [oblique_tolerances(p, scene.kind, imp, scene.tc(p) / n, r["vt_out"])[("exadem", "liggghts")][tkey]
               for imp, r in zip(scene.impacts, res[("liggghts", n)])]
        dax.fill_between(th_in, -np.array(tol), tol, color="0.85", label=f"tolerance, dt = t_c/{n}")
        dax.axhline(0, color="k", lw=0.6)
        dax.set_ylim(-1.5 * max(dmax, 1e-9), 1.5 * max(dmax, 1e-9))
        ax.set_xlabel("incident angle (deg from the normal)")
        dax.set_xlabel("incident angle (deg from the normal)")
        ax.set_ylabel(ylab)
        dax.set_ylabel("difference " + ylab.split(",")[0].split(" (")[0] + (" (deg)" if col == 0 else " (rad/s)"))
        ax.grid(True, alpha=0.3)
        dax.grid(True, alpha=0.3)
    axes[0, 0].plot([0, 90], [0, 90], color="0.7", lw=0.8, zorder=0)
    axes[0, 1].legend(fontsize=7)
    axes[1, 1].legend(fontsize=7)
    fig.suptitle(f"Test {scene.test}: {scene.title}", fontsize=10)
    fig.savefig(path, dpi=100)
    plt.close(fig)


# ---------------------------------------------------------------- entry point

def run(quick=False, workdir=None, figures=None, p=P):
    """Run the five tests in both codes; returns a common.CaseResult.

    figures: the folder to write the PNG figures to (None: no figures).
    """
    t0 = time.time()
    tmp = None
    if workdir is None:
        tmp = tempfile.TemporaryDirectory(prefix="validation-impacts-")
        workdir = tmp.name
    try:
        done = []
        for scene, divs in scenes(quick):
            res = run_scene(p, scene, divs, workdir)
            checks = (normal_checks if scene.test in ("1", "2") else oblique_checks)(p, scene, divs, res)
            done.append([scene, divs, res, checks, []])
    finally:
        if tmp is not None:
            tmp.cleanup()
    fig_paths = []
    if figures:
        figures = pathlib.Path(figures)
        figures.mkdir(parents=True, exist_ok=True)
        path = figures / "impacts_normal.png"     # tests 1 and 2, shown under test 1
        _figure_normal(p, done[:2], path)
        done[0][4].append(path)
        fig_paths.append(path)
        for item in done[2:]:
            scene, divs, res = item[:3]
            path = figures / f"impacts_test{scene.test}.png"
            _figure_oblique(p, scene, divs, res, path)
            item[4].append(path)
            fig_paths.append(path)
    elapsed = time.time() - t0
    checks = [c for item in done for c in item[3]]
    return common.CaseResult("impacts", markdown(p, done, elapsed), checks, fig_paths)
