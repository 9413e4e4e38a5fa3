"""Poured packings: spheres settled under gravity on a flat floor, PKG-EXADEM and LIGGGHTS.

Both codes run the linear spring-dashpot (Hooke) law with the same kn, kt, mu and normal
damping -m_eff G v_n, no tangential damping, on the same initial data (a loose lattice of
slightly polydisperse spheres with small random velocities, one file per seed) in a box
periodic in x and y with a floor wall. At the end the packing fraction and the mean
coordination number in a central slab are measured from the positions, the same way
for both codes, at two friction coefficients. Packings are chaotic: the codes are
compared through ensemble means over seeds, the tolerance being the standard error of
the difference times a factor plus a systematic allowance.
"""
import dataclasses
import math
import pathlib
import string
import tempfile
import time

import numpy as np

import common

TEMPLATES = common.HERE / "pouring"
CODES = ("exadem", "liggghts")
LABEL = {"exadem": "PKG-EXADEM", "liggghts": "LIGGGHTS"}


# ---------------------------------------------------------------- parameters

@dataclasses.dataclass(frozen=True)
class Params:
    d: float = 2.0e-3          # mean diameter (m)
    spread: float = 0.10       # diameters uniform in d (1 - spread, 1 + spread)
    rho: float = 2500.0        # density (kg/m^3), glass
    kn: float = 1000.0         # normal stiffness (N/m)
    kt_over_kn: float = 2.0 / 7.0
    e: float = 0.5             # sets G: the restitution of two spheres of diameter d
    g: float = 9.81
    tc_div: int = 50           # dt = t_c / tc_div, t_c of the two lightest spheres
    spacing: float = 1.25      # lattice spacing of the initial state (units of d)
    v_rand: float = 0.05       # std of each initial velocity component (units of sqrt(g d))
    quench_tau: float = 2e-3   # m / gamma of the final viscous quench (s), sphere of diameter d

    @property
    def kt(self):
        return self.kn * self.kt_over_kn

    @property
    def gamma_quench(self):
        return self.m / self.quench_tau

    def mass(self, diam):
        return self.rho * math.pi / 6.0 * diam ** 3

    @property
    def m(self):
        return self.mass(self.d)

    @property
    def gamman(self):
        """G (1/s) of the dashpot -m_eff G v_n that gives e for two spheres of diameter d."""
        l = math.log(self.e)
        zeta = -l / math.sqrt(math.pi ** 2 + l * l)
        return 2.0 * zeta * math.sqrt(self.kn / (self.m / 2.0))

    def tc(self, meff):
        w0 = math.sqrt(self.kn / meff)
        return math.pi / (w0 * math.sqrt(1.0 - (self.gamman / (2.0 * w0)) ** 2))

    @property
    def dt(self):
        return self.tc(self.mass(self.d * (1 - self.spread)) / 2.0) / self.tc_div

    @property
    def mean_volume(self):
        """Mean sphere volume of the diameter distribution (uniform in diameter)."""
        a, b = 1 - self.spread, 1 + self.spread
        return math.pi / 6.0 * self.d ** 3 * (b ** 4 - a ** 4) / (4 * (b - a))

    def restitution(self, meff):
        w0 = math.sqrt(self.kn / meff)
        zeta = self.gamman / (2.0 * w0)
        return math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta ** 2))


P = Params()


@dataclasses.dataclass(frozen=True)
class Scene:
    nx: int             # lattice sites along x and y (the periodic box is nx * spacing wide)
    nz: int             # lattice layers
    seeds: tuple
    mus: tuple = (0.1, 0.5)
    settle: float = 0.16    # settling time (s)
    quench: float = 0.04    # then the viscous quench (s)
    frame: float = 0.02     # interval of the dumped states (s)

    def n(self):
        return self.nx * self.nx * self.nz

    def width(self, p):
        return self.nx * p.spacing * p.d

    def slab(self, p):
        """Central slab (z1, z2): 4 d above the floor to 4 d below the lowest free surface
        a packing of these spheres can have (packing fraction 0.66)."""
        height = self.n() * p.mean_volume / (self.width(p) ** 2 * 0.66)
        if height < 10.0 * p.d:
            raise ValueError(f"a packing {height / p.d:.3g} d high has no slab 4 d from both ends")
        return 4.0 * p.d, height - 4.0 * p.d


def scene(quick=False):
    if quick:
        return Scene(nx=8, nz=32, seeds=(1,))
    return Scene(nx=8, nz=32, seeds=(1, 2, 3, 4))


# ---------------------------------------------------------------- inputs

def data_file(p, sc, seed):
    """LAMMPS data file (atom_style sphere = LIGGGHTS granular): the loose lattice.

    The lowest layer's centres 0.6 d above the floor, each site moved laterally by up to
    +-0.05 d; diameters uniform in d (1 +- spread); velocities Gaussian, std v_rand sqrt(g d).
    """
    rng = np.random.default_rng(seed)
    n, a, width = sc.n(), p.spacing * p.d, sc.width(p)
    diam = p.d * rng.uniform(1 - p.spread, 1 + p.spread, n)
    ix, iy, iz = np.meshgrid(np.arange(sc.nx), np.arange(sc.nx), np.arange(sc.nz), indexing="ij")
    pos = np.stack([(ix.ravel() + 0.5) * a, (iy.ravel() + 0.5) * a,
                    0.6 * p.d + iz.ravel() * a], axis=1)
    pos[:, :2] += rng.uniform(-0.05, 0.05, (n, 2)) * p.d
    vel = rng.normal(0.0, p.v_rand * math.sqrt(p.g * p.d), (n, 3))
    zhi = pos[:, 2].max() + 3 * p.d
    lines = [f"Loose lattice of {n} spheres, seed {seed} (generated by validation/pouring.py)", "",
             f"{n} atoms", "1 atom types", "",
             f"0 {width!r} xlo xhi", f"0 {width!r} ylo yhi", f"{-p.d / 2!r} {zhi!r} zlo zhi", "",
             "Atoms", ""]
    lines += [f"{i + 1} 1 {diam[i]!r} {p.rho!r} {x!r} {y!r} {z!r}" for i, (x, y, z) in enumerate(pos)]
    lines += ["", "Velocities", ""]
    lines += [f"{i + 1} {vx!r} {vy!r} {vz!r} 0 0 0" for i, (vx, vy, vz) in enumerate(vel)]
    return "\n".join(lines) + "\n"


THERMO_POINTS = 200


def steps_for(p, sc):
    """(steps between dumps, settling steps, quench steps): whole numbers of dumps."""
    k = int(round(sc.frame / p.dt))
    return k, k * int(round(sc.settle / sc.frame)), k * int(round(sc.quench / sc.frame))


def input_script(code, p, sc, mu):
    text = (TEMPLATES / f"in.{code}").read_text()
    frames, steps, quench = steps_for(p, sc)
    return string.Template(text).substitute(
        skin=repr(0.2 * p.d), kn=repr(p.kn), kt=repr(p.kt), mu=repr(mu), gamman=repr(p.gamman),
        g=repr(p.g), dt=repr(p.dt), steps=steps, quench=quench, gammav=repr(p.gamma_quench),
        every=max(1, (steps + quench) // THERMO_POINTS), frames=frames)


# ---------------------------------------------------------------- measurement

def read_thermo(log):
    """(step, translational, rotational kinetic energy) rows of the runs' thermo output."""
    rows, on = {}, False
    for line in log.splitlines():
        if line.split()[:1] == ["Step"]:      # LIGGGHTS right-aligns the header
            on = True
        elif line.startswith("Loop time"):
            on = False
        elif on:
            try:
                vals = [float(v) for v in line.split()[:3]]
            except ValueError:
                continue
            rows[int(vals[0])] = vals
    return np.array([rows[k] for k in sorted(rows)])


def contact_pairs(x, r, width):
    """(i, j, overlap), i < j, of the sphere pairs with positive overlap; x, y periodic."""
    order = np.argsort(x[:, 2])
    xs, rs = x[order], r[order]
    reach = 2.0 * r.max()
    out = [[], [], []]
    for lo in range(0, len(r), 256):
        hi = min(len(r), lo + 256)
        # candidates: the spheres after lo in height order within reach of the chunk
        top = np.searchsorted(xs[:, 2], xs[hi - 1, 2] + reach, side="right")
        dx = xs[None, lo:top, :] - xs[lo:hi, None, :]
        dx[:, :, :2] -= width * np.round(dx[:, :, :2] / width)
        ov = rs[lo:hi, None] + rs[None, lo:top] - np.sqrt(np.einsum("ijk,ijk->ij", dx, dx))
        a, b = np.nonzero(ov > 0)
        keep = b > a                       # b indexes from lo, as a does
        out[0].append(order[lo + a[keep]])
        out[1].append(order[lo + b[keep]])
        out[2].append(ov[a[keep], b[keep]])
    i, j, ov = (np.concatenate(c) for c in out)
    return np.minimum(i, j), np.maximum(i, j), ov


def volume_below(z, zc, r):
    """Volume of each sphere (centre height zc, radius r) below the height z (exact)."""
    h = np.clip(z - (zc - r), 0.0, 2.0 * r)
    return math.pi * h * h * (3.0 * r - h) / 3.0


def _disc_quadrant(a, b, rho):
    """Area of the disc of radius rho about the origin with x < a and y < b (exact)."""
    rho = np.maximum(rho, 1e-300)
    prim = lambda u: 0.5 * (u * np.sqrt(np.maximum(rho * rho - u * u, 0.0))
                            + rho * rho * np.arcsin(np.clip(u / rho, -1.0, 1.0))) + 0.25 * math.pi * rho * rho
    ac = np.clip(a, -rho, rho)
    bc = np.clip(b, -rho, rho)
    c = np.sqrt(np.maximum(rho * rho - bc * bc, 0.0))     # half-chord at y = b
    u = np.clip(ac, -c, c)
    part = prim(u) - prim(-c) + bc * (u + c)     # the strip |x| < c, up to y = b
    above = 2.0 * prim(ac) - prim(u) + prim(-c) + bc * (u + c)
    return np.where(bc >= 0.0, above, part)


GAUSS = np.polynomial.legendre.leggauss(32)


def column_volumes(x, r, width, z1, z2, nb):
    """Volume of each sphere inside each of the nb x nb columns of the slab z1 <= z < z2
    (periodic in x, y), shape (spheres, nb * nb): exact slices in the plane (disc times
    rectangle), Gauss-Legendre over the height."""
    lo = np.maximum(z1, x[:, 2] - r)
    hi = np.minimum(z2, x[:, 2] + r)
    keep = hi > lo
    out = np.zeros((len(r), nb * nb))
    if not keep.any():
        return out
    xk, rk, lo, hi = x[keep], r[keep], lo[keep], hi[keep]
    nodes, weights = GAUSS
    zq = 0.5 * (hi + lo)[:, None] + 0.5 * (hi - lo)[:, None] * nodes[None, :]
    wq = 0.5 * (hi - lo)[:, None] * weights[None, :]
    rho = np.sqrt(np.maximum(rk[:, None] ** 2 - (zq - xk[:, 2:3]) ** 2, 0.0))
    edges = np.linspace(0.0, width, nb + 1)
    res = np.zeros((len(rk), nb * nb))
    for shx in (-width, 0.0, width):
        for shy in (-width, 0.0, width):
            cx, cy = xk[:, 0] + shx, xk[:, 1] + shy
            for bx in range(nb):
                for by in range(nb):
                    ax = [(edges[bx + k] - cx)[:, None] for k in (0, 1)]
                    ay = [(edges[by + k] - cy)[:, None] for k in (0, 1)]
                    area = (_disc_quadrant(ax[1], ay[1], rho) - _disc_quadrant(ax[0], ay[1], rho)
                            - _disc_quadrant(ax[1], ay[0], rho) + _disc_quadrant(ax[0], ay[0], rho))
                    res[:, bx * nb + by] += (area * wq).sum(axis=1)
    out[keep] = res
    return out


BLOCKS = 3          # the slab is cut into BLOCKS x BLOCKS columns: the spread within a run
RATTLER = 2         # a sphere with fewer contacts is a rattler
PROFILE_BIN = 0.1   # of the packing-fraction profile, units of d


def measure_frame(p, sc, x, r, full=True):
    """Packing fraction and coordination of one state; with full, the per-column values,
    the contact histogram and the profile too."""
    width = sc.width(p)
    z1, z2 = sc.slab(p)
    i, j, ov = contact_pairs(x, r, width)
    nsph = np.bincount(i, minlength=len(r)) + np.bincount(j, minlength=len(r))
    ncont = nsph + (x[:, 2] < r)           # the floor counts as a contact
    vol = volume_below(z2, x[:, 2], r) - volume_below(z1, x[:, 2], r)
    inslab = (x[:, 2] >= z1) & (x[:, 2] < z2)
    zs = ncont[inslab]
    held = zs >= RATTLER
    out = dict(phi=vol.sum() / (width ** 2 * (z2 - z1)), z=zs.mean(), z_nr=zs[held].mean(),
               rattlers=1.0 - held.mean(), n_slab=int(inslab.sum()), pairs=(i, j, ov), nsph=nsph)
    if not full:
        return out
    cv = column_volumes(x, r, width, z1, z2, BLOCKS)
    if abs(cv.sum() - vol.sum()) > 1e-6 * vol.sum():
        raise RuntimeError(f"column volumes {cv.sum()} do not add up to the slab's {vol.sum()}")
    cell = np.minimum((x[:, :2] % width / width * BLOCKS).astype(int), BLOCKS - 1)
    block = cell[:, 0] * BLOCKS + cell[:, 1]
    cols = []
    for b in range(BLOCKS * BLOCKS):
        s = inslab & (block == b)
        cols.append((cv[:, b].sum() * BLOCKS ** 2 / (width ** 2 * (z2 - z1)),
                     ncont[s].sum(), s.sum(), ncont[s & (ncont >= RATTLER)].sum(),
                     (s & (ncont >= RATTLER)).sum()))
    edges = np.arange(0.0, x[:, 2].max() + 1.5 * p.d, PROFILE_BIN * p.d)
    cum = np.array([volume_below(z, x[:, 2], r).sum() for z in edges])
    out.update(columns=np.array(cols), hist=np.bincount(zs, minlength=13)[:13],
               profile=(0.5 * (edges[1:] + edges[:-1]), np.diff(cum) / (width ** 2 * np.diff(edges))),
               ov_max=ov.max() / p.d, ov_slab=ov[inslab[i] | inslab[j]].mean() / p.d)
    return out


def column_se(cols):
    """Standard errors of a run's phi, Z and Z without rattlers from the spread over its
    columns (the columns as clusters: ratio estimates for Z)."""
    nb = len(cols)
    phi = cols[:, 0]
    out = {"phi": phi.std(ddof=1) / math.sqrt(nb)}
    for key, s, n in (("z", 1, 2), ("z_nr", 3, 4)):
        mean = cols[:, s].sum() / cols[:, n].sum()
        w = cols[:, n] / cols[:, n].mean()
        zb = cols[:, s] / cols[:, n]
        out[key] = math.sqrt(np.sum((w * (zb - mean)) ** 2) / (nb * (nb - 1)))
    return out


def _read_local(path):
    lines = pathlib.Path(path).read_text().splitlines()
    start = max(k for k, l in enumerate(lines) if l.startswith("ITEM: ENTRIES"))
    return [tuple(float(v) for v in l.split()) for l in lines[start + 1:] if l.strip()]


SERIES_FROM = 0.06     # phi and Z of the dumped states from this time on (s)


def measure(p, sc, code, wd):
    """The final state in full; phi and Z of the earlier dumps; energies."""
    steps, col = common.read_dump_frames(wd / "pouring.dump")
    r = col["radius"][-1]
    ids = col["id"][-1].astype(int)
    m = p.rho * 4.0 / 3.0 * math.pi * r ** 3
    settled = steps_for(p, sc)[1]
    series, before = [], None
    for k in range(len(steps)):
        x = np.stack([col["x"][k], col["y"][k], col["z"][k]], axis=1)
        if k == len(steps) - 1:
            f = out = measure_frame(p, sc, x, r)
        elif steps[k] * p.dt >= SERIES_FROM - 1e-12:
            f = measure_frame(p, sc, x, r, full=False)
        else:
            continue
        series.append((steps[k] * p.dt, f["phi"], f["z"], f["z_nr"]))
        if steps[k] == settled:
            before = f
    if before is None:
        raise RuntimeError(f"{wd}: no dump at the end of the settling (step {settled})")
    v2 = col["vx"][-1] ** 2 + col["vy"][-1] ** 2 + col["vz"][-1] ** 2
    w2 = col["omegax"][-1] ** 2 + col["omegay"][-1] ** 2 + col["omegaz"][-1] ** 2
    ke = 0.5 * m * v2 + 0.2 * m * r * r * w2
    out.update(series=np.array(series), thermo=read_thermo((wd / "log.run").read_text()),
               before={k: before[k] for k in ("phi", "z", "z_nr")},
               ke=ke.sum(), mgd=(m * p.g * p.d).mean(), se=column_se(out["columns"]),
               top=float(np.percentile(col["z"][-1] + r, 99)))
    # the code's own contacts must be the geometry's
    i, j, _ = out.pop("pairs")
    nsph = out.pop("nsph")
    if code == "exadem":
        own = {(int(min(a, b)), int(max(a, b))) for a, b, dn in _read_local(wd / "contacts.dump") if dn > 0}
        out["own_mismatch"] = len(own ^ {(a, b) if a < b else (b, a) for a, b in zip(ids[i], ids[j])})
    else:
        out["own_mismatch"] = int(np.count_nonzero(col["c_cont"][-1].astype(int) != nsph))
    out["n_contacts"] = len(i)
    return out


def run_all(p, sc, workdir, codes=CODES, tag=""):
    """Every (mu, seed) in the given codes; returns {(code, mu, seed): measure()}."""
    jobs, keys = [], []
    for mu in sc.mus:
        for seed in sc.seeds:
            data = data_file(p, sc, seed)
            for code in codes:
                wd = pathlib.Path(workdir) / f"{code}{tag}_mu{mu}_seed{seed}"
                wd.mkdir(parents=True, exist_ok=True)
                (wd / "pouring.data").write_text(data)
                jobs.append((code, input_script(code, p, sc, mu), wd))
                keys.append((code, mu, seed, wd))
    common.run_many(jobs)
    return {(code, mu, seed): measure(p, sc, code, wd) for code, mu, seed, wd in keys}


# ---------------------------------------------------------------- ensembles and tolerances

QUANTITIES = (("phi", "packing fraction"), ("z", "coordination number Z"),
              ("z_nr", "Z without rattlers"))
K_SE = 3.0                                    # times the standard error of the difference
SYS = {"phi": 0.004, "z": 0.10, "z_nr": 0.10}  # systematic allowance (model differences)
MODEL_SAFETY = 1.5      # the estimates behind SYS are first-order, as in case impacts
SENS_DE = 0.1           # restitution step of the sensitivity runs (full run)
SENS_SEEDS = 3          # seeds of the sensitivity runs


def ensemble(res, code, mu, seeds):
    """Per quantity: the mean over seeds and its standard error, the larger of the one
    from the columns of each run and the one from the spread over seeds (2 or more)."""
    out = {}
    for key, _ in QUANTITIES:
        runs = [res[(code, mu, s)] for s in seeds]
        v = np.array([r[key] for r in runs])
        se_col = math.sqrt(sum(r["se"][key] ** 2 for r in runs)) / len(runs)
        se_seed = v.std(ddof=1) / math.sqrt(len(v)) if len(v) > 1 else math.nan
        out[key] = dict(mean=float(v.mean()), values=v, se_col=se_col, se_seed=se_seed,
                        se=se_col if len(v) < 2 else max(se_col, se_seed))
    return out


def tension_fraction(p):
    """J_tension / J_n of a head-on impact of two spheres of diameter d: the impulse of the
    dashpot's pull at the end of the contact, during which LIGGGHTS keeps friction
    mu |F_n| and PKG-EXADEM has none (impacts.normal_theory)."""
    import types
    import impacts
    q = types.SimpleNamespace(kn=p.kn, gamman=p.gamman, meff=lambda kind: p.m / 2.0)
    th = impacts.normal_theory(q, "pair", 1.0)
    return th["jtension"] / (p.m / 2.0 * (1.0 + th["e"]))


def model_estimate(p, mu, slope_e, slope_mu):
    """What the two laws' differences can do to a quantity at friction mu (first order).

    slope_e, slope_mu: (sensitivity, its standard error) to the restitution and to mu.
      - LIGGGHTS's restitution per impact is off by up to (1 + e) G dt (its dashpot acts
        for whole steps at the onset and end of a contact; case impacts);
      - LIGGGHTS's friction during the dashpot's pull raises the tangential impulse of an
        impact by up to J_tension / J_n, an effective mu larger by that fraction.
    Both act during the collapse only (a static contact is the same in both laws); each
    sensitivity counts with one standard error added, the sum MODEL_SAFETY times.
    """
    de = (1.0 + p.e) * p.gamman * p.dt
    dmu = mu * tension_fraction(p)
    return MODEL_SAFETY * ((abs(slope_e[0]) + slope_e[1]) * de + (abs(slope_mu[0]) + slope_mu[1]) * dmu)


# ---------------------------------------------------------------- checks

def _range_check(test, what, value, lo, hi, label, where):
    """lo <= value <= hi as a Check (reference the middle, tolerance the half-width)."""
    return common.Check(test, what, value, 0.5 * (lo + hi), 0.5 * (hi - lo), label,
                        f"{where}; range [{lo:.4g}, {hi:.4g}]")


PHI_RANGE = (0.55, 0.65)    # random loose packing .. random close packing (+ overlaps)
Z_RANGE = (4.0, 6.5)        # isostatic frictional (d + 1) .. frictionless (2 d) + overlaps
KE_MAX = 1e-3               # final kinetic energy per sphere, units of m g d
DRIFT = 0.25                # the last dump interval may change phi and Z by DRIFT * SYS


def checks(p, sc, res, ens, sens=None):
    out = []
    n = len(sc.seeds)
    for mu in sc.mus:
        for key, what in QUANTITIES:
            a, b = ens[("exadem", mu)][key], ens[("liggghts", mu)][key]
            se = math.hypot(a["se"], b["se"])
            out.append(common.Check(
                f"mu={mu}", what, a["mean"], b["mean"], K_SE * se + SYS[key], "PKG-EXADEM vs LIGGGHTS",
                f"mean of {n} seed{'s' if n > 1 else ''}, {K_SE:g} x {se:.2g} + {SYS[key]:g}"))
    lo, hi = sc.mus[0], sc.mus[-1]
    for code in CODES:
        for key, what in QUANTITIES[:2]:
            a, b = ens[(code, lo)][key], ens[(code, hi)][key]
            se = math.hypot(a["se"], b["se"])
            top = 0.1 if key == "phi" else 3.0
            out.append(_range_check(
                "friction", f"{what}: mu={lo} minus mu={hi}", a["mean"] - b["mean"], K_SE * se, top,
                LABEL[code], f"above {K_SE:g} standard errors ({se:.2g})"))
        for mu in sc.mus:
            out.append(_range_check("plausible", f"packing fraction, mu={mu}", ens[(code, mu)]["phi"]["mean"],
                                    *PHI_RANGE, LABEL[code], "RLP 0.55 .. RCP 0.64 + 0.01"))
            out.append(_range_check("plausible", f"Z without rattlers, mu={mu}",
                                    ens[(code, mu)]["z_nr"]["mean"], *Z_RANGE, LABEL[code],
                                    "isostatic 4 .. 6 + 0.5"))
    runs = list(res.items())
    for code in CODES:
        mine = [(k, r) for k, r in runs if k[0] == code]
        ke = max(mine, key=lambda kr: kr[1]["ke"] / (kr[1]["mgd"] * sc.n()))
        out.append(common.Check("settled", "final kinetic energy per sphere / (m g d)",
                                ke[1]["ke"] / (ke[1]["mgd"] * sc.n()), 0.0, KE_MAX, LABEL[code],
                                f"worst of {len(mine)} runs: mu={ke[0][1]}, seed {ke[0][2]}"))
        for key, what in (("phi", "packing fraction"), ("z", "Z")):
            col = 1 if key == "phi" else 2
            worst = max(mine, key=lambda kr: abs(kr[1]["series"][-1, col] - kr[1]["series"][-2, col]))
            s = worst[1]["series"]
            out.append(common.Check("settled", f"{what}: change over the last {sc.frame:g} s",
                                    s[-1, col], s[-2, col], DRIFT * SYS[key], LABEL[code],
                                    f"worst of {len(mine)} runs: mu={worst[0][1]}, seed {worst[0][2]}"))
        bad = max(r["own_mismatch"] for _, r in mine)
        out.append(common.Check("contacts", "contacts differing from the geometry's", bad, 0, 0.5,
                                LABEL[code], f"worst of {len(mine)} runs ("
                                + ("compute exadem/contacts" if code == "exadem" else "compute contact/atom")
                                + ")"))
    if sens is not None:
        for mu in sc.mus:
            for key, what in QUANTITIES:
                est = sens["estimate"][(mu, key)]
                out.append(common.Check("allowance", f"{what}: model-difference estimate", est, 0.0,
                                        SYS[key], "sensitivity runs",
                                        f"mu={mu}, {MODEL_SAFETY:g} x first-order estimate"))
    return out


def sensitivities(p, sc, ens, sres):
    """Slopes of each quantity in the restitution (PKG-EXADEM runs at e -+ SENS_DE) and in
    mu (the main runs, both codes), and the model-difference estimates they give."""
    seeds = sorted({k[2] for k in sres["-"]})
    out = {"slope_e": {}, "slope_mu": {}, "estimate": {}, "seeds": seeds, "means": {}}
    lo, hi = sc.mus[0], sc.mus[-1]
    for key, _ in QUANTITIES:
        d = [ens[(c, lo)][key]["mean"] - ens[(c, hi)][key]["mean"] for c in CODES]
        se = math.sqrt(sum(ens[(c, m)][key]["se"] ** 2 for c in CODES for m in (lo, hi))) / 2
        out["slope_mu"][key] = (-np.mean(d) / (hi - lo), se / (hi - lo))
    for mu in sc.mus:
        for key, _ in QUANTITIES:
            e = {tag: ensemble(sres[tag], "exadem", mu, seeds)[key] for tag in ("-", "+")}
            out["means"][(mu, key)] = e
            slope = (e["+"]["mean"] - e["-"]["mean"]) / (2 * SENS_DE)
            se = math.hypot(e["+"]["se"], e["-"]["se"]) / (2 * SENS_DE)
            out["slope_e"][(mu, key)] = (slope, se)
            out["estimate"][(mu, key)] = model_estimate(p, mu, (slope, se), out["slope_mu"][key])
    return out


# ---------------------------------------------------------------- report

def _params_markdown(p, sc):
    z1, z2 = sc.slab(p)
    lightest = p.mass(p.d * (1 - p.spread)) / 2.0
    rows = [("spheres", f"{sc.n()}, diameters uniform in {p.d * (1 - p.spread) * 1e3:.4g}.."
                        f"{p.d * (1 + p.spread) * 1e3:.4g} mm (d = {p.d * 1e3:g} mm +-{p.spread:.0%})"),
            ("density", f"{p.rho:g} kg/m^3 (glass); m = {p.m:.4g} kg for diameter d"),
            ("box", f"{sc.width(p) * 1e3:.4g} mm x {sc.width(p) * 1e3:.4g} mm ({sc.width(p) / p.d:.3g} d), "
                    "periodic in x and y; floor z = 0 (wall in both codes, the same law)"),
            ("initial state", f"simple cubic lattice {sc.nx} x {sc.nx} x {sc.nz}, spacing {p.spacing:g} d, "
                              f"lowest layer's centres 0.6 d above the floor, sites moved laterally by up to +-0.05 d, "
                              f"Gaussian velocities of std {p.v_rand:g} sqrt(g d) per component"),
            ("kn", f"{p.kn:g} N/m"), ("kt", f"{p.kt:.6g} N/m (2/7 kn)"),
            ("mu (spheres and floor)", ", ".join(f"{m:g}" for m in sc.mus)),
            ("normal damping G", f"{p.gamman:.6g} 1/s (force -m_eff G v_n): restitution {p.e:g} for two "
                                 f"spheres of diameter d, {p.restitution(lightest):.3f} for the lightest "
                                 f"pair, {p.restitution(p.mass(p.d * (1 + p.spread))):.3f} for the "
                                 "heaviest sphere on the floor"),
            ("tangential damping", "none (LIGGGHTS gammat 0, tangential_damping off)"),
            ("gravity", f"{p.g:g} m/s^2"),
            ("timestep", f"dt = {p.dt:.5g} s = t_c/{p.tc_div} of the lightest pair "
                         f"(t_c = {p.tc(lightest) * 1e6:.4g} us); {p.tc(p.m / 2) * 1e6:.4g} us for "
                         "two spheres of diameter d"),
            ("run", f"{sc.settle:g} s settling ({steps_for(p, sc)[1]} steps), then {sc.quench:g} s with a viscous "
                    f"quench gamma = {p.gamma_quench:.4g} kg/s (m/gamma = {p.quench_tau * 1e3:g} ms); "
                    f"states dumped every {sc.frame:g} s"),
            ("slab", f"{z1 * 1e3:.4g} mm <= z < {z2 * 1e3:.4g} mm ({z1 / p.d:.3g} d to {z2 / p.d:.3g} d; "
                     "4 d above the floor, 4 d below the lowest surface a packing fraction of 0.66 "
                     "would give)"),
            ("seeds", ", ".join(str(s) for s in sc.seeds))]
    return common.md_table(["parameter", "value"], rows)


def _runs_table(p, sc, res):
    rows = []
    for mu in sc.mus:
        for seed in sc.seeds:
            for code in CODES:
                r = res[(code, mu, seed)]
                rows.append((f"{mu:g}", seed, LABEL[code], f"{r['phi']:.4f}", f"{r['se']['phi']:.4f}",
                             f"{r['z']:.3f}", f"{r['se']['z']:.3f}", f"{r['z_nr']:.3f}",
                             f"{100 * r['rattlers']:.2f}", r["n_slab"], r["n_contacts"],
                             f"{r['top'] / p.d:.2f}", f"{r['ov_slab'] * 1e4:.2f}", f"{r['ov_max'] * 1e3:.2f}",
                             f"{r['ke'] / (r['mgd'] * sc.n()):.2g}"))
    return common.md_table(["mu", "seed", "code", "phi", "+- (columns)", "Z", "+- (columns)",
                            "Z w/o rattlers", "rattlers (%)", "spheres in slab", "contacts (all)",
                            "surface (d)", "mean overlap in slab (1e-4 d)", "max overlap (1e-3 d)",
                            "KE / (N m g d)"], rows)


def _ensemble_table(sc, ens):
    rows = []
    for mu in sc.mus:
        for code in CODES:
            row = [f"{mu:g}", LABEL[code]]
            for key, _ in QUANTITIES:
                e = ens[(code, mu)][key]
                nd = 4 if key == "phi" else 3
                row += [f"{e['mean']:.{nd}f}", f"{e['se']:.{nd}f}", f"{e['se_col']:.{nd}f}",
                        "-" if not np.isfinite(e["se_seed"]) else f"{e['se_seed']:.{nd}f}"]
            rows.append(tuple(row))
    head = ["mu", "code"]
    for _, what in QUANTITIES:
        head += [what, "SE", "SE columns", "SE seeds"]
    return common.md_table(head, rows)


def _sens_markdown(p, sc, sens):
    rows = []
    for mu in sc.mus:
        for key, what in QUANTITIES:
            m = sens["means"][(mu, key)]
            s_e, s_mu = sens["slope_e"][(mu, key)], sens["slope_mu"][key]
            rows.append((f"{mu:g}", what, f"{m['-']['mean']:.4f} +- {m['-']['se']:.4f}",
                         f"{m['+']['mean']:.4f} +- {m['+']['se']:.4f}", f"{s_e[0]:+.3g} +- {s_e[1]:.2g}",
                         f"{s_mu[0]:+.3g} +- {s_mu[1]:.2g}", f"{sens['estimate'][(mu, key)]:.3g}",
                         f"{SYS[key]:g}"))
    de = (1.0 + p.e) * p.gamman * p.dt
    return "\n".join([
        f"PKG-EXADEM runs at restitution {p.e - SENS_DE:g} and {p.e + SENS_DE:g} (G and dt set for "
        f"them), seeds {', '.join(str(s) for s in sens['seeds'])}: the slope in e; the slope in mu "
        f"from the main runs (both codes). LIGGGHTS's restitution per impact is off by up to "
        f"(1+e) G dt = {de:.4f} at this dt, and its friction during the dashpot's pull adds up "
        f"to J_tension/J_n = {100 * tension_fraction(p):.2f} % to the tangential impulse of an "
        f"impact (an effective mu larger by that fraction); the estimate is {MODEL_SAFETY:g} x "
        "((|slope_e| + SE) (1+e) G dt + (|slope_mu| + SE) mu J_tension/J_n).", "",
        common.md_table(["mu", "quantity", f"e = {p.e - SENS_DE:g}", f"e = {p.e + SENS_DE:g}",
                         "d/de", "d/dmu", "estimate", "allowance"], rows)])


TOLERANCE_TEXT = """\
A poured packing is chaotic: the two codes give different particle positions from the
same initial data, so they are compared through ensemble means over seeds (each seed is
one initial data file both codes read). For each friction coefficient and quantity:

    |mean_PKG-EXADEM - mean_LIGGGHTS| <= {k:g} sqrt(SE_A^2 + SE_B^2) + allowance

* **Standard error SE of a code's mean**, the larger of two estimates: the spread over
  columns (the slab is cut into {nb} x {nb} columns of {col:.2g} d side, each run's SE is the
  standard deviation of its column values over sqrt({nb2}); phi of a column with the spheres
  cut exactly by its sides, Z as a ratio over the spheres whose centres it holds), combined
  over the seeds; and, with two or more seeds, the standard deviation over seeds over
  sqrt(n). The factor {k:g} keeps a false alarm below about 1 % per comparison (normal
  errors; the column estimate has {nb2m1} degrees of freedom per run, so the reduced run
  with one seed has a usable SE too).
* **Allowance** for the differences of the two contact laws, which are not noise:
  phi {sphi:g}, Z {sz:g} (about 0.7 % and 2 %). A static contact is the same in both (spring kn
  overlap, tangential spring kt, Coulomb cap mu F_n; PKG-EXADEM's dashpot is exact at rest);
  they differ during the collapse only: LIGGGHTS's dashpot acts for whole steps at the
  onset and end of an impact (its restitution is off by up to (1+e) G dt = {de:.3f}, case
  impacts) and it keeps friction mu |F_n| while the dashpot pulls at the end of an impact
  (up to J_tension/J_n = {ft:.2f} % more tangential impulse). Their effect is bounded with
  measured sensitivities: dphi/de and dZ/de from PKG-EXADEM runs at e -+ {sde:g}, d/dmu from the
  two friction coefficients, each with one standard error added, the sum counted {ms:g}
  times; the full run checks that this estimate stays within the allowance (section
  "Allowance" below).
* **Physics**: the packing fraction and Z must fall from mu = {mu0:g} to {mu1:g} by more than
  {k:g} standard errors of the drop (and by less than 0.1 and 3), in each code; phi must
  lie between random loose packing (0.55, Onoda & Liniger 1990) and random close packing
  (0.64, Scott & Kilgour 1969) + 0.01 for the overlaps and the size spread; Z without
  rattlers between the isostatic limits, 4 (frictional, d + 1) and 6 (frictionless, 2 d),
  + 0.5 for the contacts the overlaps add.
* **Settled**: the final kinetic energy per sphere below {kemax:g} m g d; over the last dump
  interval ({frame:g} s) phi and Z change by less than {drift:g} of the allowance.
* **Contacts**: the geometry's contact list (pairs with positive overlap, from the dumped
  positions) is the code's own: PKG-EXADEM's `compute exadem/contacts` rows with positive
  overlap, LIGGGHTS's `compute contact/atom` per sphere; no difference is allowed.
"""


def _tolerance_text(p, sc):
    return TOLERANCE_TEXT.format(
        k=K_SE, nb=BLOCKS, nb2=BLOCKS * BLOCKS, nb2m1=BLOCKS * BLOCKS - 1,
        col=sc.width(p) / BLOCKS / p.d, sphi=SYS["phi"], sz=SYS["z"],
        de=(1.0 + p.e) * p.gamman * p.dt, ft=100 * tension_fraction(p), sde=SENS_DE,
        ms=MODEL_SAFETY, mu0=sc.mus[0], mu1=sc.mus[-1], kemax=KE_MAX, frame=sc.frame, drift=DRIFT)


MEASURE_TEXT = """\
Measured from the dumped positions and radii, the same Python code for both codes
(validation/pouring.py), in the slab away from the floor (its layering) and the free
surface:

* **packing fraction phi**: the volume of the spheres inside the slab over its volume, the
  spheres cut by the slab's planes counted exactly (spherical caps); the lenses of the
  overlaps (mean 5e-4 d) count twice, about 1e-6 of phi;
* **coordination number Z**: the mean number of contacts (sphere pairs with positive
  overlap, x and y periodic) of the spheres whose centres lie in the slab;
* **Z without rattlers**: the same mean over the spheres with at least {rat} contacts; a
  rattler has {rat1} (with a single contact a sphere is not in equilibrium under gravity
  unless it rests straight on top of it). Under gravity almost every sphere is
  loaded: {ratt} in these runs.

The settling takes {settle:g} s: the lattice collapses onto the floor in about 0.1 s, the
kinetic energy per sphere peaks at {kepeak:.2g} m g d and is down to {kesettle:.2g} m g d
(the largest of the runs) at {settle:g} s. It does not fall to zero: without a tangential
dashpot the sticking contacts' springs vibrate undamped, with amplitudes close to the
overlaps, so contacts keep opening and closing and Z fluctuates by about 0.1. A viscous
quench (`fix viscous`, the same in both codes) of {quench:g} s stops these vibrations;
it changes phi by at most {dphi:.2g} and Z by at most {dz:.2g} (over all runs).
"""


def _measure_text(p, sc, res):
    runs = list(res.values())
    settle_step = steps_for(p, sc)[1]

    def ke_at(r, step=None):
        t = r["thermo"]
        row = t[-1] if step is None else t[np.argmin(abs(t[:, 0] - step))]
        return (row[1] + row[2]) / (r["mgd"] * sc.n())

    peak = max(float(np.max((r["thermo"][:, 1] + r["thermo"][:, 2]) / (r["mgd"] * sc.n()))) for r in runs)
    rmax = max(r["rattlers"] for r in runs)
    return MEASURE_TEXT.format(
        rat=RATTLER, rat1=" or ".join(str(k) for k in range(RATTLER)),
        ratt=(f"at most {100 * rmax:.2f} % of the slab's spheres are rattlers, so Z without "
              "rattlers is close to Z," if rmax > 0
              else "none of the slab's spheres is a rattler, so Z without rattlers equals Z,"),
        settle=sc.settle, quench=sc.quench,
        kepeak=peak, kesettle=max(ke_at(r, settle_step) for r in runs),
        dphi=max(abs(r["phi"] - r["before"]["phi"]) for r in runs),
        dz=max(abs(r["z"] - r["before"]["z"]) for r in runs))


def _se_ratio_text(sc, ens):
    if len(sc.seeds) < 2:
        return ("One seed: the standard errors are the columns' (the full run has several seeds and "
                "compares the two estimates).")
    ratios = {key: [ens[k][key]["se_col"] / ens[k][key]["se_seed"] for k in ens] for key, _ in QUANTITIES}
    parts = [f"{what} {min(v):.2f} to {max(v):.2f}" for (key, what), v in
             zip(QUANTITIES, ratios.values())]
    return ("The column estimate of the standard error over the one from the seeds' spread (per code and "
            f"mu): {'; '.join(parts)}. The larger of the two is used.")


def markdown(p, sc, res, ens, checks_, sens, figs, elapsed):
    out = ["## Case `pouring`: poured packings, packing fraction and coordination number", "",
           "Spheres settled under gravity onto a flat floor in a box periodic in x and y, in both codes "
           "with the linear spring-dashpot (Hooke) law: PKG-EXADEM `pair_style exadem/sphere` + "
           "`fix exadem/wall/plane`, LIGGGHTS 3.8 `pair_style gran model hooke/stiffness tangential "
           "history` + `fix wall/gran ... primitive type 1 zplane 0.0` (damping -gamman m_eff v_n, "
           "no tangential damping), the same kn, kt, mu, G and timestep, the same initial data file "
           "for each seed. Measured at the end in a central slab: the packing fraction and the mean "
           "coordination number, at two friction coefficients.", "",
           f"Run time {elapsed:.1f} s ({len(res)} runs"
           + (f" + {sum(len(v) for v in sens['runs'].values())} sensitivity runs" if sens else "") + ", "
           "two at a time, one process each).", "",
           "### Parameters", "", _params_markdown(p, sc), "",
           "### Measurement", "", _measure_text(p, sc, res), "",
           "### Tolerances", "", _tolerance_text(p, sc), ""]
    out += [f"![{f.stem}](figures/{f.name})" for f in figs] + [""]
    out += ["### Results per run", "",
            "+- (columns): the standard error of the run's value from its columns. Surface: the 99th "
            "percentile of the spheres' tops. KE: translational and rotational, at the end.", "",
            _runs_table(p, sc, res), "",
            "### Ensemble means", "", _ensemble_table(sc, ens), "", _se_ratio_text(sc, ens), ""]
    if sens:
        out += ["### Allowance: sensitivities", "", _sens_markdown(p, sc, sens), ""]
    npass = sum(c.passed for c in checks_)
    out += ["### Comparisons", "", f"Comparisons: {npass} of {len(checks_)} within tolerance.", "",
            common.checks_table(checks_), ""]
    return "\n".join(out)


# ---------------------------------------------------------------- figures

COLOR = {"exadem": "C0", "liggghts": "C1"}


def _figure_packing(p, sc, res, ens, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 4, figsize=(16, 4.6), constrained_layout=True,
                             gridspec_kw=dict(width_ratios=[1.6, 1, 1, 1.3]))
    z1, z2 = sc.slab(p)
    ax = axes[0]
    for mu, ls in zip(sc.mus, ("-", "--")):
        for code in CODES:
            prof = [res[(code, mu, s)]["profile"] for s in sc.seeds]
            n = min(len(pr[0]) for pr in prof)
            zc = prof[0][0][:n] / p.d
            phi = np.mean([pr[1][:n] for pr in prof], axis=0)
            ax.plot(zc, phi, ls, color=COLOR[code], lw=1, label=f"{LABEL[code]}, mu = {mu:g}")
    ax.axvspan(z1 / p.d, z2 / p.d, color="0.9", zorder=0, label="slab")
    ax.set_xlabel("height z / d")
    ax.set_ylabel(f"packing fraction (slices of {PROFILE_BIN:g} d, mean over seeds)")
    ax.set_ylim(0, 0.9)
    ax.legend(fontsize=7, loc="upper right")
    ax.grid(alpha=0.3)
    for ax, (key, what) in zip(axes[1:3], QUANTITIES[:2]):
        for k, code in enumerate(CODES):
            for j, mu in enumerate(sc.mus):
                e = ens[(code, mu)][key]
                xpos = j + (k - 0.5) * 0.25
                ax.plot(np.full(len(e["values"]), xpos) + np.linspace(-0.04, 0.04, len(e["values"])),
                        e["values"], ".", color=COLOR[code], alpha=0.6)
                ax.errorbar(xpos + 0.08, e["mean"], yerr=K_SE * e["se"], fmt="o", color=COLOR[code],
                            capsize=3, label=f"{LABEL[code]} (mean, +-{K_SE:g} SE)" if j == 0 else None)
        ax.set_xticks(range(len(sc.mus)))
        ax.set_xticklabels([f"mu = {mu:g}" for mu in sc.mus])
        ax.set_xlim(-0.6, len(sc.mus) - 0.4)
        ax.set_ylabel(what + " in the slab")
        ax.grid(alpha=0.3)
    axes[1].axhline(0.64, color="0.5", lw=0.8, ls=":")
    axes[1].text(-0.5, 0.6405, "RCP 0.64", fontsize=7, color="0.4", va="bottom")
    axes[1].legend(fontsize=7, loc="lower left")
    ax = axes[3]
    kk = np.arange(13)
    for mu, ls in zip(sc.mus, ("-", "--")):
        for code in CODES:
            h = np.sum([res[(code, mu, s)]["hist"] for s in sc.seeds], axis=0)
            ax.plot(kk, h / h.sum(), ls, marker="o", ms=3, color=COLOR[code], lw=1,
                    label=f"{LABEL[code]}, mu = {mu:g}")
    ax.set_xlabel("contacts of a sphere")
    ax.set_ylabel("fraction of the slab's spheres")
    ax.set_xlim(0, 11)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.suptitle(f"Poured packings, {sc.n()} spheres, {len(sc.seeds)} seed(s) per code and mu", fontsize=10)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _figure_settling(p, sc, res, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2), constrained_layout=True)
    seed = sc.seeds[0]
    for mu, ls in zip(sc.mus, ("-", "--")):
        for code in CODES:
            r = res[(code, mu, seed)]
            t = r["thermo"]
            lab = f"{LABEL[code]}, mu = {mu:g}"
            axes[0].semilogy(t[:, 0] * p.dt, (t[:, 1] + t[:, 2]) / (r["mgd"] * sc.n()), ls,
                             color=COLOR[code], lw=1, label=lab)
            s = r["series"]
            axes[1].plot(s[:, 0], s[:, 1], ls, marker="o", ms=3, color=COLOR[code], lw=1, label=lab)
            axes[2].plot(s[:, 0], s[:, 2], ls, marker="o", ms=3, color=COLOR[code], lw=1, label=lab)
    for ax in axes:
        ax.axvspan(sc.settle, sc.settle + sc.quench, color="0.9", zorder=0)
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("kinetic energy per sphere / (m g d)")
    axes[1].set_ylabel("packing fraction in the slab")
    axes[2].set_ylabel("coordination number Z in the slab")
    axes[0].legend(fontsize=7)
    axes[0].set_title(f"seed {seed}; shaded: viscous quench", fontsize=9)
    fig.savefig(path, dpi=100)
    plt.close(fig)


# ---------------------------------------------------------------- entry point

def run(quick=False, workdir=None, figures=None, p=P):
    """Run the poured packings in both codes (and, full, the sensitivity runs); returns a
    common.CaseResult. figures: the folder for the PNG figures (None: no figures)."""
    t0 = time.time()
    sc = scene(quick)
    tmp = None
    if workdir is None:
        tmp = tempfile.TemporaryDirectory(prefix="validation-pouring-")
        workdir = tmp.name
    try:
        res = run_all(p, sc, workdir)
        ens = {(code, mu): ensemble(res, code, mu, sc.seeds) for code in CODES for mu in sc.mus}
        sens = None
        if not quick:
            sc_s = dataclasses.replace(sc, seeds=sc.seeds[:SENS_SEEDS])
            sres = {tag: run_all(dataclasses.replace(p, e=p.e + sign * SENS_DE), sc_s, workdir,
                                 codes=("exadem",), tag=f"_e{p.e + sign * SENS_DE:g}")
                    for tag, sign in (("-", -1), ("+", 1))}
            sens = sensitivities(p, sc, ens, sres)
            sens["runs"] = sres
    finally:
        if tmp is not None:
            tmp.cleanup()
    checks_ = checks(p, sc, res, ens, sens)
    figs = []
    if figures:
        figures = pathlib.Path(figures)
        figures.mkdir(parents=True, exist_ok=True)
        figs = [figures / "pouring_packing.png", figures / "pouring_settling.png"]
        _figure_packing(p, sc, res, ens, figs[0])
        _figure_settling(p, sc, res, figs[1])
    elapsed = time.time() - t0
    return common.CaseResult("pouring", markdown(p, sc, res, ens, checks_, sens, figs, elapsed),
                             checks_, figs)
