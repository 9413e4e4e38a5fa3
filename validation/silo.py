"""Discharge of a flat-bottomed silo through a slot: mass flow rate, PKG-EXADEM and LIGGGHTS,
and both against Beverloo's law.

The silo is periodic across its width (x, 24 d: one slot every 24 d) and along the slot
(y, 5 d: a slot of infinite length); its floor is a layer of fixed spheres with a gap of
width D (between the spheres' surfaces) along y. About 4000 slightly polydisperse
spheres settle on the closed floor, the floor spheres of the slot are deleted, and the
mass left in the silo is followed in time; the grains that fall out leave through the
box's floor. Both codes run the linear spring-dashpot law with the same kn, kt, mu and
normal damping -m_eff G v_n, for the grains and for the floor spheres. The flow rate is
the slope of the mass against time while 15 % to 50 % of the bed has left (the flow is
steady once it started and while the bed is several D high); its standard error is
that of the slopes of the window's four quarters.

Beverloo's law for a long slot of width D and length L (Beverloo et al. 1961; Nedderman
1992, for slots): W = C rho_b sqrt(g) L (D - k d)^(3/2), rho_b the bulk density, C and k
constants (k between about 1 and 3). W^(2/3) is linear in D: the fit through the three
orifices gives k and C for each code.
"""
import dataclasses
import math
import pathlib
import string
import tempfile
import time

import numpy as np

import common

TEMPLATES = common.HERE / "silo"
CODES = ("exadem", "liggghts")
LABEL = {"exadem": "PKG-EXADEM", "liggghts": "LIGGGHTS"}


@dataclasses.dataclass(frozen=True)
class Params:
    d: float = 4.0e-3          # mean diameter of the grains (m); the floor spheres have d
    spread: float = 0.10       # grain diameters uniform in d (1 - spread, 1 + spread)
    rho: float = 2500.0        # density (kg/m^3), glass
    kn: float = 2000.0         # normal stiffness (N/m)
    kt_over_kn: float = 2.0 / 7.0
    e: float = 0.5             # sets G: the restitution of two spheres of diameter d
    mu: float = 0.5
    g: float = 9.81
    tc_div: int = 30           # dt = t_c / tc_div, t_c of the two lightest spheres
    width: float = 24.0        # silo width (periodic), units of d
    length: float = 5.0        # slot length (periodic), units of d
    height: float = 30.0       # height of the settled bed (packing fraction 0.6), units of d

    @property
    def kt(self):
        return self.kn * self.kt_over_kn

    def mass(self, diam):
        return self.rho * math.pi / 6.0 * diam ** 3

    @property
    def m(self):
        return self.mass(self.d)

    def gamman_for(self, e):
        l = math.log(e)
        zeta = -l / math.sqrt(math.pi ** 2 + l * l)
        return 2.0 * zeta * math.sqrt(self.kn / (self.m / 2.0))

    @property
    def gamman(self):
        """G (1/s) of the dashpot -m_eff G v_n that gives e for two spheres of diameter d."""
        return self.gamman_for(self.e)

    @property
    def e_shift(self):
        """The largest change of a collision's restitution between the two codes' dashpots."""
        return (1.0 + self.e) * self.gamman * self.dt

    def tc(self, meff):
        w0 = math.sqrt(self.kn / meff)
        return math.pi / (w0 * math.sqrt(1.0 - (self.gamman / (2.0 * w0)) ** 2))

    @property
    def dt(self):
        return self.tc(self.mass(self.d * (1 - self.spread)) / 2.0) / self.tc_div

    @property
    def mean_volume(self):
        a, b = 1 - self.spread, 1 + self.spread
        return math.pi / 6.0 * self.d ** 3 * (b ** 4 - a ** 4) / (4 * (b - a))


P = Params()


@dataclasses.dataclass(frozen=True)
class Scene:
    slots: tuple = (5.0, 6.5, 8.0)    # slot widths D, units of d
    settle: float = 0.5               # the bed settles on the closed floor (s)
    discharge: float = 1.6            # at most (s); the rate is measured while 15-50 % left
    seed: int = 1


def scene(quick=False):
    return Scene(slots=(8.0,), discharge=0.5) if quick else Scene()


# ---------------------------------------------------------------- inputs

def floor_x(p, slot):
    """x of the floor spheres' centres in [-W/2, W/2): the solid part of the floor, from
    the slot's edge at D/2 (a sphere surface) around the period to -D/2, spaced evenly
    by at least d (at most 1.05 d: the holes between four of them pass no grain)."""
    d, w = p.d, p.width * p.d
    first, last = 0.5 * (slot * d + d), w - 0.5 * (slot * d + d)
    n = int(math.floor((last - first) / d)) + 1
    x = first + np.arange(n) * (last - first) / (n - 1)
    return np.where(x >= 0.5 * w, x - w, x)


def data_file(p, sc, slot):
    """The floor (type 2, diameter d, centres at z = 0, 5 rows along y; the slot shut by
    more of them, which input_script's slot region deletes) and the grains
    (type 1) on a loose lattice above it (spacing 1.2 d across, 1.25 d along y, 1.15 d
    up); small random velocities."""
    rng = np.random.default_rng(sc.seed)
    d, w, ly = p.d, p.width * p.d, p.length * p.d
    # the slot is shut while the bed settles: spheres spaced evenly across it
    m = int(math.floor(slot))
    shut = -0.5 * (slot + 1) * d + (np.arange(m) + 1) * (slot + 1) * d / (m + 1)
    fx = np.concatenate([floor_x(p, slot), shut])
    fy = (np.arange(int(p.length)) + 0.5) * ly / int(p.length)
    floor = np.array([(x, y, 0.0) for x in fx for y in fy])
    n = int(round(p.height * d * w * ly * 0.6 / p.mean_volume))
    nx, ny = int(round(p.width / 1.2)), int(round(p.length / 1.25))
    layers = -(-n // (nx * ny))
    gx = -0.5 * w + (np.arange(nx) + 0.5) * w / nx
    gy = (np.arange(ny) + 0.5) * ly / ny
    gz = 1.1 * d + np.arange(layers) * 1.15 * d
    grid = np.array(np.meshgrid(gx, gy, gz, indexing="ij")).reshape(3, -1).T
    grains = grid[np.argsort(grid[:, 2], kind="stable")][:n]
    diam = d * rng.uniform(1 - p.spread, 1 + p.spread, n)
    vel = rng.normal(0.0, 0.05 * math.sqrt(p.g * d), (n, 3))
    zhi = grains[:, 2].max() + 2 * d
    atoms = [(1, diam[i], *grains[i]) for i in range(n)] + [(2, d, *f) for f in floor]
    lines = [f"Silo with a slot of {slot:g} d: {n} grains, {len(floor)} floor spheres, seed "
             f"{sc.seed} (generated by validation/silo.py)", "",
             f"{len(atoms)} atoms", "2 atom types", "",
             f"{-0.5 * w!r} {0.5 * w!r} xlo xhi", f"0 {ly!r} ylo yhi", f"{-4 * d!r} {zhi!r} zlo zhi",
             "", "Atoms", ""]
    lines += [f"{i + 1} {t} {di!r} {p.rho!r} {x!r} {y!r} {z!r}"
              for i, (t, di, x, y, z) in enumerate(atoms)]
    lines += ["", "Velocities", ""]
    lines += [f"{i + 1} {vel[i][0]!r} {vel[i][1]!r} {vel[i][2]!r} 0 0 0" if i < n else
              f"{i + 1} 0 0 0 0 0 0" for i in range(len(atoms))]
    return "\n".join(lines) + "\n", n


def input_script(code, p, sc, slot, gamman=None):
    text = (TEMPLATES / f"in.{code}").read_text()
    # the slot's floor spheres: those between the slot's edges (the gap and a radius)
    half = 0.5 * (slot * p.d + p.d) - 0.25 * p.d
    return string.Template(text).substitute(
        skin=repr(0.2 * p.d), kn=repr(p.kn), kt=repr(p.kt), mu=repr(p.mu),
        gamman=repr(p.gamman if gamman is None else gamman), g=repr(p.g), dt=repr(p.dt),
        settle=int(round(sc.settle / p.dt)), discharge=int(round(sc.discharge / p.dt)),
        every=int(round(0.005 / p.dt)), slot_lo=repr(-half), slot_hi=repr(half))


# ---------------------------------------------------------------- measurement

WINDOW = (0.15, 0.50)     # the flow rate while this fraction of the bed has left


def read_mass(log, dt):
    """(time since the slot opened, mass in the silo) of the discharge run's thermo rows."""
    runs, rows, on = [], [], False
    for line in log.splitlines():
        f = line.split()
        if f[:1] == ["Step"]:
            on, rows = True, []
        elif line.startswith("Loop time"):
            on = False
            runs.append(rows)
        elif on:
            try:
                rows.append((int(f[0]) * dt, float(f[3])))
            except (ValueError, IndexError):
                continue
    t, m = np.array(runs[-1]).T
    return t - t[0], m


def flow_rate(t, m):
    """Slope (kg/s) of the mass that left over the window, its standard error from the
    window's four quarters, the window's times."""
    left = (m[0] - m) / m[0]
    sel = (left >= WINDOW[0]) & (left <= WINDOW[1])
    if sel.sum() < 8:
        return math.nan, math.nan, (math.nan, math.nan)
    ts, ms = t[sel], m[sel]
    rate = -np.polyfit(ts, ms, 1)[0]
    parts = [-np.polyfit(ts[q], ms[q], 1)[0] for q in np.array_split(np.arange(len(ts)), 4)]
    return float(rate), float(np.std(parts, ddof=1) / 2.0), (float(ts[0]), float(ts[-1]))


def bulk_density(p, wd):
    """Mass of the grains with centres 5 d to (bed top - 5 d) above the floor over that
    slab's volume, from the settled state."""
    _, col = common.read_dump_frames(wd / "settled.dump")
    z, r = col["z"][0], col["radius"][0]
    top = np.sort(z)[-int(0.02 * len(z))]            # the bed's top (2 % saltating spared)
    z1, z2 = 5 * p.d, top - 5 * p.d
    sel = (z >= z1) & (z < z2)
    vol = p.width * p.length * p.d ** 2 * (z2 - z1)
    return float(p.rho * 4.0 / 3.0 * math.pi * np.sum(r[sel] ** 3) / vol), float(top / p.d)


def beverloo_fit(p, slots, rates, rho_b):
    """k and C of W = C rho_b sqrt(g) L (D - k d)^(3/2) through the rates (least squares on
    W^(2/3) against D)."""
    y = np.asarray(rates) ** (2.0 / 3.0)
    s, c = np.polyfit(np.asarray(slots) * p.d, y, 1)
    k = -c / (s * p.d)
    cb = s ** 1.5 / (rho_b * math.sqrt(p.g) * p.length * p.d)
    return float(k), float(cb)


# ---------------------------------------------------------------- the case

K_SIGMA = 3.0
RATE_ALLOWANCE = 0.03     # relative: the laws' differences (checked by the shifted run)
K_RANGE = (1.0, 3.0)      # Beverloo's k for the correlation's published fits


def run(quick=False, workdir=None, figures=None):
    """Both codes at each slot width, and PKG-EXADEM at the middle one with the
    restitution shifted by the codes' largest difference; a CaseResult."""
    p, sc = P, scene(quick)
    t0 = time.time()
    tmp = None
    if workdir is None:
        tmp = tempfile.TemporaryDirectory(prefix="validation-silo-")
        workdir = tmp.name
    workdir = pathlib.Path(workdir)
    mid = sc.slots[len(sc.slots) // 2]
    runs = [(slot, code, None) for slot in sc.slots for code in CODES]
    runs.append((mid, "exadem", p.gamman_for(p.e + p.e_shift)))
    try:
        jobs, n = [], 0
        for slot, code, gamman in runs:
            wd = workdir / f"slot-{slot:g}d" / (code if gamman is None else code + "-e-shifted")
            wd.mkdir(parents=True, exist_ok=True)
            data, n = data_file(p, sc, slot)
            (wd / "silo.data").write_text(data)
            jobs.append((code, input_script(code, p, sc, slot, gamman), wd, 7200))
        logs = common.run_many(jobs)
        results = {}
        for (slot, code, g), job, log in zip(runs, jobs, logs):
            t, m = read_mass(log, p.dt)
            rate, se, window = flow_rate(t, m)
            rho_b, top = bulk_density(p, job[2])
            results[slot, code if g is None else "shifted"] = dict(
                t=t, m=m, rate=rate, se=se, window=window, rho_b=rho_b, top=top)
    finally:
        if tmp:
            tmp.cleanup()
    checks, rows = [], []
    for (slot, code), r in results.items():
        rows.append((f"{slot:g}", LABEL.get(code, f"PKG-EXADEM, e + {p.e_shift:.3f}"), r["rate"],
                     r["se"], f"{r['window'][0]:.3f}-{r['window'][1]:.3f}", r["rho_b"], r["top"]))

    def compare(test, label, a, b, where):
        ra, rb = results[a], results[b]
        checks.append(common.Check(test, "mass flow rate (kg/s)", ra["rate"], rb["rate"],
                                   K_SIGMA * math.hypot(ra["se"], rb["se"]) + RATE_ALLOWANCE * rb["rate"],
                                   label, where))

    for slot in sc.slots:
        compare("codes", "PKG-EXADEM vs LIGGGHTS", (slot, "exadem"), (slot, "liggghts"), f"D = {slot:g} d")
    compare("allowance", f"PKG-EXADEM e + {p.e_shift:.3f} vs e", (mid, "shifted"), (mid, "exadem"),
            f"D = {mid:g} d")
    fits = {}
    if len(sc.slots) >= 3:
        for code in CODES:
            rates = [results[s, code]["rate"] for s in sc.slots]
            rho_b = float(np.mean([results[s, code]["rho_b"] for s in sc.slots]))
            k, cb = beverloo_fit(p, sc.slots, rates, rho_b)
            fits[code] = (k, cb, rho_b)
            checks.append(common.Check("beverloo", "Beverloo k", k, 0.5 * sum(K_RANGE),
                                       0.5 * (K_RANGE[1] - K_RANGE[0]), LABEL[code], "3 slots"))
            # the 3/2 power: the middle slot's rate on the law through the outer two
            lo, hi = sc.slots[0], sc.slots[-1]
            y = [results[s, code]["rate"] ** (2 / 3) for s in (lo, hi)]
            kk = (lo * y[1] - hi * y[0]) / (y[1] - y[0])       # D - k d through both, in d
            pred = results[lo, code]["rate"] * ((mid - kk) / (lo - kk)) ** 1.5
            r = results[mid, code]
            checks.append(common.Check("beverloo", "rate on Beverloo's law (kg/s)", r["rate"], pred,
                                       K_SIGMA * r["se"] * 2.0 + RATE_ALLOWANCE * pred, LABEL[code],
                                       f"D = {mid:g} d, law through {lo:g} and {hi:g} d"))
        if figures:
            figures.mkdir(parents=True, exist_ok=True)
    figs = _figures(p, sc, results, fits, figures) if figures else []
    md = _markdown(p, sc, n, rows, fits, checks, time.time() - t0)
    return common.CaseResult("silo", md, checks, figs)


def _figures(p, sc, results, fits, figures):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figures.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for k, slot in enumerate(sc.slots):
        for j, code in enumerate(CODES):
            r = results[slot, code]
            axes[0].plot(r["t"], r["m"], "-" if j == 0 else "--", color=f"C{k}",
                         label=f"{LABEL[code]}, D = {slot:g} d")
    axes[0].set_xlabel("time since the slot opened (s)")
    axes[0].set_ylabel("mass in the silo (kg)")
    axes[0].legend(fontsize=8)
    axes[0].grid(alpha=0.3)
    for j, code in enumerate(CODES):
        w = [results[s, code]["rate"] for s in sc.slots]
        e = np.nan_to_num([results[s, code]["se"] for s in sc.slots])
        axes[1].errorbar(sc.slots, w, yerr=e, fmt="o" if j == 0 else "s", mfc="none" if j else None,
                         capsize=3, color=f"C{j}", label=LABEL[code])
        if code in fits:
            k, cb, rho_b = fits[code]
            dd = np.linspace(max(k, 0) + 0.2, sc.slots[-1] + 1, 100)
            axes[1].plot(dd, cb * rho_b * math.sqrt(p.g) * p.length * p.d * ((dd - k) * p.d) ** 1.5,
                         "-" if j == 0 else "--", color=f"C{j}", lw=0.8,
                         label=f"Beverloo fit, {LABEL[code]}: k = {k:.2f}, C = {cb:.2f}")
    axes[1].set_xlabel("slot width D / d")
    axes[1].set_ylabel("mass flow rate (kg/s)")
    axes[1].legend(fontsize=8)
    axes[1].grid(alpha=0.3)
    fig.tight_layout()
    path = figures / "silo_discharge.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


def _markdown(p, sc, n, rows, fits, checks, elapsed):
    par = [("grains", f"{n}, diameter {p.d:g} m (uniform +-{p.spread:.0%}), density {p.rho:g} kg/m^3"),
           ("silo", f"width {p.width:g} d and slot length {p.length:g} d (both periodic), bed "
                    f"about {p.height:g} d high, floor of fixed spheres of diameter d"),
           ("slot widths D", ", ".join(f"{s:g} d" for s in sc.slots)),
           ("kn, kt", f"{p.kn:g}, {p.kt:g} N/m (2/7 kn)"),
           ("mu", f"{p.mu:g} (grains and floor)"),
           ("normal damping G", f"{p.gamman:.6g} 1/s (e = {p.e:g} for two spheres of diameter d)"),
           ("tangential damping", "none"),
           ("timestep", f"{p.dt:.4g} s = t_c/{p.tc_div} of the two lightest spheres"),
           ("run", f"settle {sc.settle:g} s on the closed floor, then at most {sc.discharge:g} s "
                   "of discharge; the mass in the silo every 5 ms")]
    fit_rows = [(LABEL[c], k, cb, rho_b) for c, (k, cb, rho_b) in fits.items()]
    lines = [
        "## Case `silo`: discharge through a slot against Beverloo's law",
        "",
        "A flat-bottomed silo in PKG-EXADEM (`pair_style exadem/sphere`) and LIGGGHTS "
        "(`pair_style gran model hooke/stiffness tangential history`) from the same data file: "
        "the floor is a layer of spheres that are not integrated (no `fix freeze` in either code, "
        "so both use the floor spheres' masses in m_eff alike), the slot is opened by deleting "
        "its floor spheres once the bed has settled, and the grains that fall out are dropped at "
        "the box's floor (`thermo_modify lost ignore`). The mass in the silo, `mass(grains,silo)` "
        "with the region above the floor, is followed in both codes' thermo output. The flow "
        f"rate is the slope of that mass while {WINDOW[0]:.0%} to {WINDOW[1]:.0%} of the bed has "
        "left; its standard error is that of the slopes of the window's four quarters.",
        "",
        f"Run time {elapsed:.0f} s.",
        "",
        "### Parameters",
        "",
        common.md_table(["parameter", "value"], par),
        "",
        "### Tolerances",
        "",
        f"* Flow rate, PKG-EXADEM against LIGGGHTS: {K_SIGMA:g} times the standard error of the "
        f"difference plus {RATE_ALLOWANCE:.0%} for the laws' differences (the dashpots differ "
        f"in a collision's restitution by up to (1+e) G dt = {p.e_shift:.3f}; a discharge rate is "
        "set by the arch above the slot and the free fall through it, and depends on restitution "
        "weakly). The allowance is checked: PKG-EXADEM with e raised by that largest difference "
        "stays within it of its run at e.",
        f"* Beverloo's law: k within {K_RANGE[0]:g} to {K_RANGE[1]:g} (the range of the "
        "correlation's published fits) for each code; the 3/2 power: the middle slot's rate "
        "within the statistical term (its standard error, doubled for the law's two end points, "
        f"times {K_SIGMA:g}) plus {RATE_ALLOWANCE:.0%} of the law through the two outer slots.",
        "",
        "### Results",
        "",
        common.md_table(["D (d)", "code", "flow rate (kg/s)", "std. error", "window (s)",
                         "bulk density (kg/m^3)", "bed top (d)"], rows),
        "",
    ]
    if fit_rows:
        lines += ["Beverloo fits (W^(2/3) linear in D through the three slots):", "",
                  common.md_table(["code", "k", "C", "bulk density (kg/m^3)"], fit_rows), ""]
    lines += [common.checks_table(checks), "", "![silo](figures/silo_discharge.png)", ""]
    return "\n".join(lines)
