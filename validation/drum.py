"""The rotating drum: dynamic angle of repose and flowing-layer depth, PKG-EXADEM and LIGGGHTS.

A slice of a long drum (periodic along its axis z, gravity -y), about 1000 slightly
polydisperse spheres, linear spring-dashpot law with the same kn, kt, mu and normal
damping -m_eff G v_n in both codes, between spheres and on the wall. The bed settles in
the drum at rest, the drum turns at three speeds in the rolling regime (Froude numbers
0.01 to 0.06), and after a start-up both codes' snapshots are measured the same way
(python/exadem/drum.py): the angle of the free surface, the downslope velocity against
depth on the surface's normal through the middle of its chord (the flowing layer ends
where it turns), and the co-rotation of the layer at the wall far below the surface
(the check that the wall carries the bed in both codes, DESIGN.md's caveat on LIGGGHTS
mesh drums). A flowing bed is chaotic: the codes are compared through time means, the
tolerance being the standard error of the difference times a factor plus a systematic
allowance.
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

sys.path.insert(0, str(common.REPO / "python"))
from exadem import drum as drumlib  # noqa: E402

TEMPLATES = common.HERE / "drum"
CODES = ("exadem", "liggghts")
LABEL = {"exadem": "PKG-EXADEM", "liggghts": "LIGGGHTS"}
FRAME = drumlib.DrumFrame(axis="z", gravity="-y")


@dataclasses.dataclass(frozen=True)
class Params:
    d: float = 4.0e-3          # mean diameter (m)
    spread: float = 0.10       # diameters uniform in d (1 - spread, 1 + spread)
    rho: float = 2500.0        # density (kg/m^3), glass
    kn: float = 2000.0         # normal stiffness (N/m)
    kt_over_kn: float = 2.0 / 7.0
    e: float = 0.5             # sets G: the restitution of two spheres of diameter d
    mu: float = 0.5            # between spheres
    mu_wall: float = 1.0       # on the wall: above tan(angle), or the bed slips as a block
    g: float = 9.81
    tc_div: int = 30           # dt = t_c / tc_div, t_c of the two lightest spheres
    radius: float = 0.07       # drum radius (m): 17.5 d
    slices: int = 4            # lattice layers along the axis; the period is slices * 1.25 d
    fill: float = 0.40         # fraction of the drum's cross-section the bed fills (phi 0.6)

    @property
    def kt(self):
        return self.kn * self.kt_over_kn

    def mass(self, diam):
        return self.rho * math.pi / 6.0 * diam ** 3

    @property
    def m(self):
        return self.mass(self.d)

    @property
    def gamman(self):
        """G (1/s) of the dashpot -m_eff G v_n that gives e for two spheres of diameter d."""
        return self.gamman_for(self.e)

    def tc(self, meff):
        w0 = math.sqrt(self.kn / meff)
        return math.pi / (w0 * math.sqrt(1.0 - (self.gamman / (2.0 * w0)) ** 2))

    @property
    def dt(self):
        return self.tc(self.mass(self.d * (1 - self.spread)) / 2.0) / self.tc_div

    def gamman_for(self, e):
        """G giving the restitution e for two spheres of diameter d."""
        l = math.log(e)
        zeta = -l / math.sqrt(math.pi ** 2 + l * l)
        return 2.0 * zeta * math.sqrt(self.kn / (self.m / 2.0))

    @property
    def e_shift(self):
        """The largest change of a collision's restitution between the two codes' dashpots
        (LIGGGHTS's acts for whole steps at the ends of a contact): (1 + e) G dt."""
        return (1.0 + self.e) * self.gamman * self.dt

    @property
    def length(self):
        return self.slices * 1.25 * self.d

    @property
    def mean_volume(self):
        a, b = 1 - self.spread, 1 + self.spread
        return math.pi / 6.0 * self.d ** 3 * (b ** 4 - a ** 4) / (4 * (b - a))

    def froude(self, omega):
        return omega ** 2 * self.radius / self.g


P = Params()


@dataclasses.dataclass(frozen=True)
class Scene:
    omegas: tuple = (1.2, 2.0, 3.0)    # drum speeds (rad/s): Froude 0.010, 0.029, 0.064
    settle: float = 0.5           # the bed settles in the drum at rest (s)
    spinup: float = 1.0           # start-up at the speed, not measured (s)
    measure: float = 4.0          # measured (s)
    frame: float = 0.04           # interval of the snapshots (s)
    blocks: int = 8               # the measured time is cut into blocks: the standard errors
    seed: int = 1


def scene(quick=False):
    return Scene(omegas=(1.2, 3.0), measure=1.0, blocks=4) if quick else Scene()


# ---------------------------------------------------------------- inputs

def data_file(p, sc):
    """A loose lattice (spacing 1.15 d across the axis, 1.25 d along it) in the drum: the
    sites nearest the bottom, as many as a bed of packing fraction 0.6 filling p.fill of
    the cross-section holds; diameters uniform in d (1 +- spread); small random velocities."""
    rng = np.random.default_rng(sc.seed)
    a, az = 1.15 * p.d, 1.25 * p.d
    n = int(round(p.fill * math.pi * p.radius ** 2 * p.length * 0.6 / p.mean_volume))
    g = np.arange(-p.radius, p.radius, a) + 0.5 * a
    ix, iy, iz = np.meshgrid(g, g, (np.arange(p.slices) + 0.5) * az, indexing="ij")
    pos = np.column_stack([ix.ravel(), iy.ravel(), iz.ravel()])
    pos = pos[np.hypot(pos[:, 0], pos[:, 1]) < p.radius - 0.75 * p.d]
    pos = pos[np.lexsort((pos[:, 0], pos[:, 1]))][:n]
    if len(pos) < n:
        raise ValueError(f"the lattice holds {len(pos)} sites, not {n}")
    n = len(pos)
    diam = p.d * rng.uniform(1 - p.spread, 1 + p.spread, n)
    vel = rng.normal(0.0, 0.05 * math.sqrt(p.g * p.d), (n, 3))
    box = p.radius + 2 * p.d
    # type 2: the wall's material in LIGGGHTS (its own friction); no atom has it
    lines = [f"{n} spheres in a drum, seed {sc.seed} (generated by validation/drum.py)", "",
             f"{n} atoms", "2 atom types", "",
             f"{-box!r} {box!r} xlo xhi", f"{-box!r} {box!r} ylo yhi", f"0 {p.length!r} zlo zhi",
             "", "Atoms", ""]
    lines += [f"{i + 1} 1 {diam[i]!r} {p.rho!r} {x!r} {y!r} {z!r}" for i, (x, y, z) in enumerate(pos)]
    lines += ["", "Velocities", ""]
    lines += [f"{i + 1} {vx!r} {vy!r} {vz!r} 0 0 0" for i, (vx, vy, vz) in enumerate(vel)]
    return "\n".join(lines) + "\n", n


def steps(p, t):
    return int(round(t / p.dt))


def input_script(code, p, sc, omega, gamman=None):
    frames = steps(p, sc.frame)
    measure = frames * int(round(sc.measure / sc.frame))
    text = (TEMPLATES / f"in.{code}").read_text()
    return string.Template(text).substitute(
        skin=repr(0.2 * p.d), kn=repr(p.kn), kt=repr(p.kt), mu=repr(p.mu), mu_wall=repr(p.mu_wall),
        gamman=repr(p.gamman if gamman is None else gamman),
        g=repr(p.g), dt=repr(p.dt), radius=repr(p.radius), omega=repr(omega),
        omega_liggghts=repr(omega * p.radius / (p.radius - 0.5 * p.d)),
        settle=steps(p, sc.settle), spinup=steps(p, sc.spinup), measure=measure, frames=frames,
        every=frames * 10)


# ---------------------------------------------------------------- measurement

WALL_SECTOR = 30.0     # degrees either side of the bed's deepest point: the wall layer


def measure_run(p, omega, wd):
    """Per snapshot: the angle and its fit, the layer profile, the wall layer's
    co-rotation (mean over its spheres of their speed about the axis over omega rho)."""
    steps_, col = common.read_dump_frames(wd / "drum.dump")
    angles, corot, profiles = [], [], []
    for k in range(len(steps_)):
        snap = drumlib.Snapshot(int(steps_[k]), np.zeros((3, 2)),
                                {c: col[c][k] for c in ("x", "y", "z", "vx", "vy", "vz", "radius")})
        fit = drumlib.measure(snap, FRAME, radius=p.radius, thickness=p.length)
        angles.append(fit.angle)
        profiles.append(drumlib.layer_profile(snap, fit, FRAME))
        # the wall layer about the bed's deepest point (on the surface's normal)
        x, v, r = snap.positions(), snap.velocities(), snap.radii()
        u, w, _ = FRAME.project(x)
        rho = np.hypot(u, w)
        deep = np.array([fit.slope, -1.0]) / math.hypot(1.0, fit.slope)
        cosang = (u * deep[0] + w * deep[1]) / rho
        sel = (rho + r > p.radius - 0.25 * p.d) & (cosang > math.cos(math.radians(WALL_SECTOR)))
        vt = (x[sel, 0] * v[sel, 1] - x[sel, 1] * v[sel, 0]) / rho[sel]   # about +z
        corot.append(float(np.mean(vt / (omega * rho[sel]))))
    return dict(time=steps_ * p.dt, angle=np.array(angles), corot=np.array(corot),
                profiles=profiles, last=snap, fit=fit)


def _sum(profiles):
    out = profiles[0]
    for prof in profiles[1:]:
        out = out + prof
    return out


def block_stats(values, nb):
    """Mean and standard error of a time series from nb consecutive block means."""
    v = np.asarray(values, dtype=float)
    blocks = np.array([b.mean() for b in np.array_split(v, nb)])
    return float(v.mean()), float(blocks.std(ddof=1) / math.sqrt(nb))


def layer_depth_stats(p, profiles, nb):
    """Flowing-layer depth (units of d) of the time-averaged profile, and its standard
    error from the depths of nb consecutive blocks of snapshots."""
    depths = [_sum(list(b)).depth() / p.d for b in np.array_split(np.array(profiles, object), nb)]
    if not all(np.isfinite(depths)):
        return _sum(profiles).depth() / p.d, math.nan
    return _sum(profiles).depth() / p.d, float(np.std(depths, ddof=1) / math.sqrt(nb))


# ---------------------------------------------------------------- the case

K_SIGMA = 3.0          # times the standard error of the difference
ANGLE_ALLOWANCE = 1.0  # degrees: the laws' differences (module text and the report)
DEPTH_ALLOWANCE = 0.5  # diameters: one depth bin
COROTATION_MIN = 0.85      # the wall carries the bed (a smooth wall lets its layer slip a little)
COROTATION_ALLOWANCE = 0.05  # between the codes: their walls' rules differ in small things


def run(quick=False, workdir=None, figures=None):
    """Both codes at each speed, and PKG-EXADEM at the middle speed with the restitution
    shifted by the codes' largest difference (the allowance's check); a CaseResult."""
    p, sc = P, scene(quick)
    t0 = time.time()
    tmp = None
    if workdir is None:
        tmp = tempfile.TemporaryDirectory(prefix="validation-drum-")
        workdir = tmp.name
    workdir = pathlib.Path(workdir)
    try:
        data, n = data_file(p, sc)
        mid = sc.omegas[len(sc.omegas) // 2]
        runs = [(omega, code, None) for omega in sc.omegas for code in CODES]
        runs.append((mid, "exadem", p.gamman_for(p.e + p.e_shift)))
        jobs = []
        for omega, code, gamman in runs:
            wd = workdir / f"drum-w{omega:g}" / (code if gamman is None else code + "-e-shifted")
            wd.mkdir(parents=True, exist_ok=True)
            (wd / "drum.data").write_text(data)
            jobs.append((code, input_script(code, p, sc, omega, gamman), wd, 7200))
        common.run_many(jobs)
        results = {(omega, code if g is None else "shifted"): measure_run(p, omega, job[2])
                   for (omega, code, g), job in zip(runs, jobs)}
    finally:
        if tmp:
            tmp.cleanup()
    checks, rows, stats = [], [], {}
    for (omega, code), res in results.items():
        a_mean, a_se = block_stats(res["angle"], sc.blocks)
        dep, dep_se = layer_depth_stats(p, res["profiles"], sc.blocks)
        c_mean, c_se = block_stats(res["corot"], sc.blocks)
        stats[omega, code] = (a_mean, a_se, dep, dep_se, c_mean, c_se)
        rows.append((f"{omega:g} ({p.froude(omega):.3f})", LABEL.get(code, f"PKG-EXADEM, e + {p.e_shift:.3f}"),
                     a_mean, a_se, float(np.std(res["angle"], ddof=1)), dep, dep_se, c_mean, c_se))
        if code in CODES:
            checks.append(common.Check("co-rotation", "wall-layer co-rotation", c_mean, COROTATION_MIN,
                                       0.0, LABEL[code], f"omega {omega:g}", at_least=True))

    def compare(test, what, k, allowance, label, key_a, key_b):
        va, vb = stats[key_a], stats[key_b]
        checks.append(common.Check(test, what, va[k], vb[k],
                                   K_SIGMA * math.hypot(va[k + 1], vb[k + 1]) + allowance,
                                   label, f"omega {key_a[0]:g}"))

    for omega in sc.omegas:
        for what, k, allowance in (("angle of repose (deg)", 0, ANGLE_ALLOWANCE),
                                   ("flowing-layer depth (d)", 2, DEPTH_ALLOWANCE),
                                   ("wall-layer co-rotation", 4, COROTATION_ALLOWANCE)):
            compare("codes", what, k, allowance, "PKG-EXADEM vs LIGGGHTS",
                    (omega, "exadem"), (omega, "liggghts"))
    # the allowances cover the change of restitution the codes' dashpots differ by
    shifted = f"PKG-EXADEM e + {p.e_shift:.3f} vs e"
    compare("allowance", "angle of repose (deg)", 0, ANGLE_ALLOWANCE, shifted, (mid, "shifted"),
            (mid, "exadem"))
    compare("allowance", "flowing-layer depth (d)", 2, DEPTH_ALLOWANCE, shifted, (mid, "shifted"),
            (mid, "exadem"))
    lo, hi = sc.omegas[0], sc.omegas[-1]
    for code in CODES:
        rise = stats[hi, code][0] - stats[lo, code][0]
        checks.append(common.Check("rise", "angle rise with speed (deg)", rise, 0.0, 0.0,
                                   LABEL[code], f"omega {lo:g} to {hi:g}", at_least=True))
    figs = _figures(p, sc, results, figures) if figures else []
    md = _markdown(p, sc, n, rows, checks, time.time() - t0)
    return common.CaseResult("drum", md, checks, figs)


def _figures(p, sc, results, figures):
    figures.mkdir(parents=True, exist_ok=True)
    plt = drumlib._pyplot()
    out = []
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for k, omega in enumerate(sc.omegas):
        for j, code in enumerate(CODES):
            res = results[omega, code]
            axes[0].plot(res["time"] - res["time"][0] + sc.spinup, res["angle"],
                         "o-" if j == 0 else "s--", ms=3, lw=1, color=f"C{k}",
                         label=f"{LABEL[code]}, omega {omega:g}")
            prof = _sum(res["profiles"])
            axes[1].plot(prof.velocity / (omega * p.radius), prof.depths / p.d,
                         "-" if j == 0 else "--", color=f"C{k}",
                         label=f"{LABEL[code]}, omega {omega:g}")
    axes[0].set_xlabel("time since the drum started (s)")
    axes[0].set_ylabel("angle of repose (deg)")
    axes[0].legend(fontsize=8)
    axes[0].grid(alpha=0.3)
    axes[1].axvline(0.0, color="0.5", lw=0.8)
    axes[1].invert_yaxis()
    axes[1].set_xlabel("downslope velocity / (omega R)")
    axes[1].set_ylabel("depth below the surface (d)")
    axes[1].legend(fontsize=8)
    axes[1].grid(alpha=0.3)
    fig.tight_layout()
    path = figures / "drum_angle_and_layer.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    out.append(path)
    fig, axes = plt.subplots(1, 2, figsize=(10, 5))
    omega = sc.omegas[-1]
    for ax, code in zip(axes, CODES):
        res = results[omega, code]
        drumlib.plot_cross_section(res["last"], res["fit"], FRAME, ax=ax,
                                   title=f"{LABEL[code]}, omega {omega:g} rad/s, last snapshot")
    fig.tight_layout()
    path = figures / "drum_cross_sections.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    out.append(path)
    return out


def _markdown(p, sc, n, rows, checks, elapsed):
    par = [("spheres", f"{n}, diameter {p.d:g} m (uniform +-{p.spread:.0%}), density {p.rho:g} kg/m^3"),
           ("drum", f"radius {p.radius:g} m ({p.radius / p.d:.1f} d), periodic along its axis, "
                    f"period {p.length:g} m ({p.length / p.d:g} d), bed {p.fill:.0%} of the cross-section"),
           ("kn, kt", f"{p.kn:g}, {p.kt:g} N/m (2/7 kn)"),
           ("mu", f"{p.mu:g} between spheres, {p.mu_wall:g} on the wall"),
           ("normal damping G", f"{p.gamman:.6g} 1/s (e = {p.e:g} for two spheres of diameter d)"),
           ("tangential damping", "none"),
           ("timestep", f"{p.dt:.4g} s = t_c/{p.tc_div} of the two lightest spheres"),
           ("drum speeds", ", ".join(f"{w:g} rad/s (Froude {p.froude(w):.3f})" for w in sc.omegas)),
           ("run", f"settle {sc.settle:g} s at rest, start-up {sc.spinup:g} s, measured "
                   f"{sc.measure:g} s, a snapshot every {sc.frame:g} s")]
    lines = [
        "## Case `drum`: the rotating drum",
        "",
        "A slice of a long drum, periodic along its axis (no end walls), in PKG-EXADEM "
        "(`pair_style exadem/sphere`, `fix exadem/wall/cylinder ... omega W`) and LIGGGHTS "
        "(`pair_style gran model hooke/stiffness tangential history`, `fix wall/gran ... primitive "
        "type 2 zcylinder ... shear x W'`, type 2 the wall's material) from the same data file. LIGGGHTS takes the wall's "
        "velocity as W' z x r at the sphere's centre, r from the axis, not at the contact point: "
        "W' = omega R/(R - a) with a the mean radius gives both codes the same wall speed omega R "
        "where a sphere touches it (within +-0.4 % over the radii). Measured on every snapshot with "
        "`python/exadem/drum.py`: the free surface's angle (a line through the top particles' "
        "centres in bins along the surface, the middle 60 % of the chord), the downslope velocity "
        "against depth on the surface's normal through the middle of the chord (a strip 4 d wide, "
        "bins of d/2), the flowing-layer depth where that velocity turns (from the time-averaged "
        "profile), and the co-rotation of the spheres at the wall within "
        f"{WALL_SECTOR:g} deg of the bed's deepest point (their speed about the axis over "
        "omega times their distance from it: 1 when the wall carries the bed without slip).",
        "",
        f"Run time {elapsed:.0f} s.",
        "",
        "### Parameters",
        "",
        common.md_table(["parameter", "value"], par),
        "",
        "### Tolerances",
        "",
        f"* Angle and layer depth, PKG-EXADEM against LIGGGHTS: {K_SIGMA:g} times the standard "
        "error of the difference of the two time means (each from the spread of "
        f"{sc.blocks} consecutive blocks of the measured time), plus an allowance for what the two "
        "laws do differently. The codes integrate the same law but not identically: LIGGGHTS's "
        "dashpot acts for whole steps at the start and end of a contact and sees the velocity "
        "half a step late, which changes the restitution of a collision by up to (1+e) G dt "
        f"(here {p.e_shift:.3f}), and the tangential spring's rotation into the contact plane "
        "differs. The dynamic angle of repose of a rolling bed is set mostly by friction, little "
        f"by restitution: allowances of {ANGLE_ALLOWANCE:g} deg for the angle and "
        f"{DEPTH_ALLOWANCE:g} d (one depth bin) for the layer depth, and the allowances are "
        "themselves checked: PKG-EXADEM at the middle speed with e raised by that largest "
        "difference must stay within them (plus the same statistical term) of its run at e.",
        f"* Wall-layer co-rotation, each code: at least {COROTATION_MIN:g} (the reference is only "
        "a reference if its wall carries the bed; the spheres touching a smooth wall roll on it "
        "a little, slower than the wall, the more so the faster it turns); between the codes: "
        f"{K_SIGMA:g} standard errors plus {COROTATION_ALLOWANCE:g}.",
        "* The angle rises with the drum speed in each code (Froude 0.01 to 0.06, the rolling "
        "regime): at least 0.",
        "",
        "### Results",
        "",
        common.md_table(["omega rad/s (Froude)", "code", "angle (deg)", "std. error", "std over snapshots",
                         "layer depth (d)", "std. error", "wall co-rotation", "std. error"], rows),
        "",
        common.checks_table(checks),
        "",
        "![angle and layer](figures/drum_angle_and_layer.png)",
        "",
        "![cross-sections](figures/drum_cross_sections.png)",
        "",
    ]
    return "\n".join(lines)
