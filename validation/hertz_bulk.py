# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Poured packings and the rotating drum with Hertz-Mindlin, PKG-EXADEM and LIGGGHTS 3.8.

The scenes, initial data and measurements of the cases pouring and drum, with the law
Hertz-Mindlin from a material (E, nu), the restitution and the friction in both codes:
PKG-EXADEM `pair_coeff * * hertz E .. nu .. mu .. restitution ..` and its walls,
LIGGGHTS `model hertz tangential history tangential_damping off` on its pair style and
walls. The material is soft (E = 10 MPa) so that the collision times at the scenes'
impact speeds are those of the linear cases' kn and the timesteps stay alike. The codes
are compared through ensemble means (pouring: over seeds and slab columns) and time means
(drum: over blocks of snapshots), as in the linear cases.
"""
import dataclasses
import math
import pathlib
import sys
import tempfile
import time

import numpy as np

import common
import drum
import pouring

sys.path.insert(0, str(common.REPO / "python"))
from exadem import hertz  # noqa: E402

CODES = ("exadem", "liggghts")
LABEL = {"exadem": "PKG-EXADEM", "liggghts": "LIGGGHTS"}


class HertzMaterial:
    """Hertz-Mindlin for the spheres of a common.SphereLaw scene, mixed into its Params:
    the templates in.<code>_hertz and the timestep from Hertz's collision time of the two
    lightest spheres at the impact speed v_max (elastic: the damped contact lasts longer)."""
    template_suffix = "_hertz"

    def law_values(self):
        return dict(young=repr(self.young), poisson=repr(self.poisson), e=repr(self.e),
                    vmax=repr(self.v_max))

    @property
    def estar(self):
        return hertz.effective_modulus(self.young, self.poisson)

    def elastic_impact(self, reff, meff, v):
        return hertz.normal_impact(self.estar, reff, meff, v, 1.0)

    @property
    def lightest(self):
        dmin = self.d * (1 - self.spread)
        return dmin / 4.0, self.mass(dmin) / 2.0

    @property
    def dt(self):
        return self.elastic_impact(*self.lightest, self.v_max)["tc"] / self.tc_div

    def hertz_rows(self):
        imp = self.elastic_impact(*self.lightest, self.v_max)
        return [("material", f"E = {self.young:g} Pa, nu = {self.poisson:g} (spheres and walls); "
                             f"E* = {self.estar:.4g} Pa for two spheres"),
                ("restitution", f"{self.e:g} (both codes' Tsuji dashpot, exact for Hertz)"),
                ("tangential", "Mindlin kt = 8 G* sqrt(R* dn), history as the displacement "
                               "(both codes' default), no tangential damping"),
                ("timestep", f"dt = {self.dt:.4g} s = t_c/{self.tc_div}, t_c = "
                             f"{imp['tc'] * 1e6:.4g} us the elastic collision "
                             f"time of the two lightest spheres at {self.v_max:g} m/s "
                             f"(largest overlap {imp['dmax'] / self.d:.3g} d)")]


@dataclasses.dataclass(frozen=True)
class PourParams(HertzMaterial, pouring.Params):
    young: float = 1.0e7
    poisson: float = 0.3
    v_max: float = 1.0         # the top of the column falls about 18 d onto the bed: 0.84 m/s


@dataclasses.dataclass(frozen=True)
class DrumParams(HertzMaterial, drum.Params):
    young: float = 1.0e7
    poisson: float = 0.3
    v_max: float = 1.0         # the lattice's fall in the drum at rest (the bed flows slower)


# ---------------------------------------------------------------- pouring

def run_pouring(p, sc, workdir):
    res = pouring.run_all(p, sc, workdir)
    ens = {(code, mu): pouring.ensemble(res, code, mu, sc.seeds) for code in CODES for mu in sc.mus}
    checks = pouring.checks(p, sc, res, ens)
    for c in checks:
        c.test = f"pouring {c.test}"
    return res, ens, checks


# ---------------------------------------------------------------- drum

DRUM_OMEGAS = (1.2, 3.0)


def run_drum(p, sc, workdir):
    """Both codes at each speed; the measured means and the comparisons of case drum."""
    data, n = drum.data_file(p, sc)
    jobs, keys = [], []
    for omega in sc.omegas:
        for code in CODES:
            wd = pathlib.Path(workdir) / f"drum-w{omega:g}" / code
            wd.mkdir(parents=True, exist_ok=True)
            (wd / "drum.data").write_text(data)
            jobs.append((code, drum.input_script(code, p, sc, omega), wd, 7200))
            keys.append((omega, code, wd))
    common.run_many(jobs)
    stats, checks = {}, []
    for omega, code, wd in keys:
        res = drum.measure_run(p, omega, wd)
        stats[omega, code] = (*drum.block_stats(res["angle"], sc.blocks),
                              *drum.layer_depth_stats(p, res["profiles"], sc.blocks),
                              *drum.block_stats(res["corot"], sc.blocks))
        checks.append(common.Check("drum co-rotation", "wall-layer co-rotation", stats[omega, code][4],
                                   drum.COROTATION_MIN, 0.0, LABEL[code], f"omega {omega:g}",
                                   at_least=True))
    for omega in sc.omegas:
        a, b = stats[omega, "exadem"], stats[omega, "liggghts"]
        for what, k, allowance in (("angle of repose (deg)", 0, drum.ANGLE_ALLOWANCE),
                                   ("flowing-layer depth (d)", 2, drum.DEPTH_ALLOWANCE),
                                   ("wall-layer co-rotation", 4, drum.COROTATION_ALLOWANCE)):
            checks.append(common.Check("drum codes", what, a[k], b[k],
                                       drum.K_SIGMA * math.hypot(a[k + 1], b[k + 1]) + allowance,
                                       "PKG-EXADEM vs LIGGGHTS", f"omega {omega:g}"))
    lo, hi = sc.omegas[0], sc.omegas[-1]
    for code in CODES:
        checks.append(common.Check("drum rise", "angle rise with speed (deg)",
                                   stats[hi, code][0] - stats[lo, code][0], 0.0, 0.0, LABEL[code],
                                   f"omega {lo:g} to {hi:g}", at_least=True))
    return n, stats, checks


# ---------------------------------------------------------------- report

def _drum_table(p, sc, stats):
    rows = []
    for omega in sc.omegas:
        for code in CODES:
            s = stats[omega, code]
            rows.append((f"{omega:g} ({p.froude(omega):.3f})", LABEL[code], *s))
    return common.md_table(["omega rad/s (Froude)", "code", "angle (deg)", "std. error",
                            "layer depth (d)", "std. error", "wall co-rotation", "std. error"], rows)


def _figure(pp, psc, ens, dp, dsc, stats, path):
    plt = drum.drumlib._pyplot()
    panels = 3 if stats else 2
    fig, axes = plt.subplots(1, panels, figsize=(4.2 * panels, 3.8), constrained_layout=True)
    for ax, (key, what) in zip(axes, pouring.QUANTITIES[:2]):
        for k, code in enumerate(CODES):
            for j, mu in enumerate(psc.mus):
                e = ens[(code, mu)][key]
                ax.errorbar(j + (k - 0.5) * 0.2, e["mean"], yerr=pouring.K_SE * e["se"], fmt="o",
                            color=f"C{k}", capsize=3, label=LABEL[code] if j == 0 else None)
        ax.set_xticks(range(len(psc.mus)))
        ax.set_xticklabels([f"mu = {mu:g}" for mu in psc.mus])
        ax.set_xlim(-0.6, len(psc.mus) - 0.4)
        ax.set_title(f"poured bed: {what}", fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    if stats:
        ax = axes[2]
        for k, code in enumerate(CODES):
            w = np.array(dsc.omegas)
            ax.errorbar(w + (k - 0.5) * 0.05, [stats[o, code][0] for o in dsc.omegas],
                        yerr=[drum.K_SIGMA * stats[o, code][1] for o in dsc.omegas], fmt="o-",
                        color=f"C{k}", capsize=3, label=LABEL[code])
        ax.set_xlabel("drum speed (rad/s)")
        ax.set_title("drum: angle of repose (deg)", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Hertz-Mindlin, E = 10 MPa (error bars: 3 standard errors)", fontsize=10)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def markdown(pp, psc, pres, ens, dp, dsc, dn, stats, checks, figs, elapsed):
    npass = sum(c.passed for c in checks)
    out = ["## Case `hertz_bulk`: poured packings and the rotating drum with Hertz-Mindlin", "",
           "The scenes of the cases `pouring` and `drum` (same data files, same measurements) with "
           "Hertz-Mindlin from a material in both codes: PKG-EXADEM `pair_coeff * * hertz E .. nu .. "
           "mu .. restitution ..` and the same keywords on `fix exadem/wall/plane` and "
           "`fix exadem/wall/cylinder`, LIGGGHTS 3.8 `pair_style gran model hertz tangential history "
           "tangential_damping off` with youngsModulus, poissonsRatio, coefficientRestitution and "
           "coefficientFriction, its `fix wall/gran` of the same model. The walls are of the "
           "spheres' material (the drum's wall has its own friction).", "",
           f"Run time {elapsed:.0f} s.", "",
           "### Parameters", "",
           common.md_table(["parameter", "value"], [
               ("poured bed", f"{psc.n()} spheres of d = {pp.d * 1e3:g} mm +-{pp.spread:.0%}, "
                              f"density {pp.rho:g}, mu {', '.join(f'{m:g}' for m in psc.mus)}, "
                              f"seeds {', '.join(str(s) for s in psc.seeds)}, settling {psc.settle:g} s "
                              f"+ quench {psc.quench:g} s (case pouring's scene)"),
               *[("poured bed: " + k, v) for k, v in pp.hertz_rows()],
               *([("drum", f"{dn} spheres of d = {dp.d * 1e3:g} mm, radius {dp.radius:g} m, mu {dp.mu:g} "
                           f"between spheres, {dp.mu_wall:g} on the wall, speeds "
                           f"{', '.join(f'{w:g}' for w in dsc.omegas)} rad/s; settle {dsc.settle:g} s, "
                           f"start-up {dsc.spinup:g} s, measured {dsc.measure:g} s (case drum's scene)")]
                 + [("drum: " + k, v) for k, v in dp.hertz_rows()] if stats else
                 [("drum", "not run in the quick set")])]), "",
           "### Tolerances", "",
           "Those of the linear cases, with their reasons: the poured bed's means within "
           f"{pouring.K_SE:g} standard errors of the difference plus the allowance (phi "
           f"{pouring.SYS['phi']:g}, Z {pouring.SYS['z']:g}); the physics checks (friction loosens the "
           "packing, phi and Z in the ranges of poured packings, settled, each code's own contact "
           f"list the geometry's); the drum's angle within {drum.K_SIGMA:g} standard errors plus "
           f"{drum.ANGLE_ALLOWANCE:g} deg, the layer depth plus {drum.DEPTH_ALLOWANCE:g} d, the "
           f"co-rotation at least {drum.COROTATION_MIN:g} and within {drum.COROTATION_ALLOWANCE:g}, "
           "the angle rising with the speed. The allowances were set for the linear law, where the "
           "codes differ in the dashpot at a contact's first and last step and in the friction "
           "during the dashpot's pull (the case pouring measures their effect). With Hertz both "
           "are smaller: the dashpot 2 Z sqrt(kn m*) grows from zero with the overlap, so the "
           "whole steps LIGGGHTS's dashpot acts at the ends of a contact carry little force.", ""]
    out += [f"![{f.stem}](figures/{f.name})" for f in figs] + [""]
    out += ["### Poured bed: results per run", "", pouring._runs_table(pp, psc, pres), "",
            "### Poured bed: ensemble means", "", pouring._ensemble_table(psc, ens), ""]
    if stats:
        out += ["### Drum: time means", "", _drum_table(dp, dsc, stats), ""]
    out += ["### Comparisons", "", f"Comparisons: {npass} of {len(checks)} within tolerance.", "",
            common.checks_table(checks), ""]
    return "\n".join(out)


# ---------------------------------------------------------------- entry point

def run(quick=False, workdir=None, figures=None):
    """The poured beds (quick: one seed) and, in the full set, the drum at two speeds; a
    common.CaseResult."""
    t0 = time.time()
    pp, psc = PourParams(), pouring.scene(quick)
    dp, dsc = DrumParams(), dataclasses.replace(drum.scene(False), omegas=DRUM_OMEGAS)
    tmp = None
    if workdir is None:
        tmp = tempfile.TemporaryDirectory(prefix="validation-hertz-bulk-")
        workdir = tmp.name
    try:
        pres, ens, checks = run_pouring(pp, psc, pathlib.Path(workdir) / "pouring")
        dn, stats = 0, {}
        if not quick:
            dn, stats, dchecks = run_drum(dp, dsc, pathlib.Path(workdir) / "drum")
            checks += dchecks
    finally:
        if tmp is not None:
            tmp.cleanup()
    figs = []
    if figures:
        figures = pathlib.Path(figures)
        figures.mkdir(parents=True, exist_ok=True)
        figs = [figures / "hertz_bulk.png"]
        _figure(pp, psc, ens, dp, dsc, stats, figs[0])
    md = markdown(pp, psc, pres, ens, dp, dsc, dn, stats, checks, figs, time.time() - t0)
    return common.CaseResult("hertz_bulk", md, checks, figs)
