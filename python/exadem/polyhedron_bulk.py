# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Bulk scenes of sphero-polyhedra for exadem.speed_accuracy: a rotating drum (scene
"polydrum": dynamic angle of repose, flowing-layer depth, drum torque) and a poured bed
(scene "polybed": packing fraction, coordination number), each swept over the timestep,
the Minkowski radius, feature_margin and the shape resolution, and the same scenes with
spheres of the same volume, with and without rolling resistance.

Grains (SI units): every grain has the volume of a sphere of diameter D = 2 mm (the
rounded body's volume, exadem.shapes's exact one), density 2500 kg/m^3, so every grain has
the same mass m. The contact law is one for all: kn 100 N/m, kt 2/7 kn, restitution 0.7,
mu 0.5 between grains, mu 0.8 on the walls; its collision time t_c is that of one feature
contact between two grains (m_eff = m / 2), and dt = t_c / N.
  oct r2 .. oct r20  regular octahedra of Minkowski radius 2 .. 20% of D
  sph12 .. sph50     hulls of 12, 20, 50 points on a sphere (icosahedron, dodecahedron,
                     50 Fibonacci points), rounded by 5% of D, and oct r5 (6 points): a
                     sphere-like grain at growing resolution
  elo6 .. elo50      the same hulls stretched to aspect 2: an elongated grain
  sphere mu_r X      spheres of diameter D, rolling resistance (pair_coeff rolling KR MUR,
                     KR = kt (D/4)^2, also on the walls) MUR = X; "tuned": the MUR whose
                     drum angle is that of oct r5, interpolated from the others
The knobs, one at a time from the default (oct r5, N 20, feature_margin a tenth of the
skin 0.2 D): N from 5 to 100; the Minkowski radius; feature_margin 0, 1 and 2 skins; the
resolution. Each knob's error is against its finest setting (N 100; r 2%; margin 2
skins; 50 vertices), the spheres' against oct r5 at N 20. Standard errors: the drum's from
5 block means of the window's snapshots; the bed's from its 3 seeds.

The drum: radius 25 mm, a periodic slice of 5 D, 800 grains poured in at rest, turned at
Froude 0.15 (omega^2 R / g) into the steady regime at N 10 (one preparation per grain),
then each setting continues for an adaptation and a measured window. The bed: 400 grains
rained from a layer 10-15 D above a plane in a periodic 7 D x 7 D box, held by a drag at
0.1 m/s as they fall (so that no impact overlaps deeper than about 1% of D), then settled
without it; packing fraction of the grains' volume between 2 D above the floor and 1.5 D
below the surface (all but the top monolayer), coordination Z = 2 (pairs in contact) /
grains (compute exadem/feature/counts; for spheres the overlapping pairs of compute
exadem/contacts), the walls' contacts not counted. Both scenes report the deepest
overlap of a feature contact against the two grains' roundings (compute
exadem/feature/counts, every step): at 1 the cores touch.
"""
import csv
import math
import pathlib
import re
import time
from dataclasses import dataclass

import numpy as np

from . import drum as drumlib
from . import shapes

__all__ = ["D", "Grain", "BulkSetting", "grain", "drum_settings", "bed_settings", "run_drum_scene",
           "run_bed_scene", "write", "plot"]

D, RHO, KN, E, MU, MU_WALL, SKIN = 0.002, 2500.0, 100.0, 0.7, 0.5, 0.8, 0.2
VOLUME = math.pi / 6.0 * D ** 3
MASS = RHO * VOLUME


def tc():
    """One feature contact between two grains (m_eff = m / 2), restitution E."""
    zeta = -math.log(E) / math.sqrt(math.pi ** 2 + math.log(E) ** 2)
    return math.pi / (math.sqrt(2.0 * KN / MASS) * math.sqrt(1.0 - zeta * zeta))


def law(mu=MU, mur=None):
    s = f"kn {KN!r} kt {2.0 / 7.0 * KN!r} mu {mu} restitution {E}"
    if mur:
        s += f" rolling {2.0 / 7.0 * KN * (D / 4.0) ** 2!r} {mur!r}"
    return s


# ---------------------------------------------------------------------------------------
# grains

PHI = (1.0 + math.sqrt(5.0)) / 2.0


def sphere_points(nv):
    """nv points on the unit sphere: octahedron (6), icosahedron (12), dodecahedron (20)
    vertices, else a Fibonacci lattice."""
    if nv == 6:
        return np.vstack([np.eye(3), -np.eye(3)])
    if nv == 12:
        p = [(0, s1, s2 * PHI) for s1 in (-1, 1) for s2 in (-1, 1)]
        p = [c[k:] + c[:k] for c in p for k in range(3)]
        return np.array(p, float)
    if nv == 20:
        p = [(a, b, c) for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)]
        q = [(0, s1 / PHI, s2 * PHI) for s1 in (-1, 1) for s2 in (-1, 1)]
        p += [c[k:] + c[:k] for c in q for k in range(3)]
        return np.array(p, float)
    k = np.arange(nv) + 0.5                      # Fibonacci lattice on the sphere
    z = 1.0 - 2.0 * k / nv
    a = math.pi * (3.0 - math.sqrt(5.0)) * k
    s = np.sqrt(1.0 - z * z)
    return np.column_stack([s * np.cos(a), s * np.sin(a), z])


@dataclass(frozen=True)
class Grain:
    name: str
    family: str        # "oct" (Minkowski sweep), "sph", "elo" (resolution), "sphere"
    vertices: int
    rfrac: float       # Minkowski radius / D (spheres: 0.5)
    mur: float = 0.0   # spheres: rolling friction coefficient

    @property
    def is_sphere(self):
        return self.family == "sphere"


def grain(name):
    """A Grain by name: oct rX (X: the Minkowski radius in % of D), sphN, eloN (N: 6,
    12, 20, 50 vertices),
    sphere mu_r X (X a number)."""
    if name.startswith("oct r"):
        return Grain(name, "oct", 6, float(name[5:]) / 100.0)
    if name.startswith(("sph", "elo")) and name[3:].isdigit():
        return Grain(name, name[:3], int(name[3:]), 0.05)
    if name.startswith("sphere mu_r "):
        return Grain(name, "sphere", 1, 0.5, float(name.split()[-1]))
    raise ValueError(f"unknown grain {name!r}")


def grain_shape(g):
    """The rounded hull of the grain scaled to the volume VOLUME (centered, body frame)."""
    p = sphere_points(g.vertices)
    p = p / np.linalg.norm(p, axis=1).max()
    if g.family == "elo":
        p = p * np.array([1.0, 1.0, 2.0])
    r = g.rfrac * D
    vol = lambda s: shapes.mass_properties(shapes.hull_shape(s * p, r)).volume
    lo, hi = 0.0, D
    while vol(hi) < VOLUME:
        hi *= 2.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if vol(mid) < VOLUME else (lo, mid)
    s = shapes.hull_shape(0.5 * (lo + hi) * p, r, name=g.name.replace(" ", "_"))
    return s


def _bounding_radius(g):
    if g.is_sphere:
        return 0.5 * D
    s = grain_shape(g)
    return float(np.linalg.norm(s.vertices, axis=1).max()) + s.radius


def _shape_line(g, workdir):
    """The command that gives type 1 the grain's shape (none for spheres), its .shp file
    written in workdir."""
    if g.is_sphere:
        return ""
    path = pathlib.Path(workdir) / "grain.shp"
    shapes.write_shp([grain_shape(g)], path)
    return f"exadem/shape    1 file {path.resolve()} density {RHO!r}\n"


@dataclass(frozen=True)
class BulkSetting:
    grain: str = "oct r5"
    n: float = 20                 # dt = t_c / n
    margin: float = None          # feature_margin in skins (None: the default, a tenth)
    replica: int = 0              # > 0: from another pour (seeds offset)

    @property
    def label(self):
        s = f"{self.grain} t_c/{self.n:g}"
        if self.margin is not None:
            s += f" margin {self.margin:g} skin"
        if self.replica:
            s += f" replica {self.replica}"
        return s


def _pair_style(g, s):
    if g.is_sphere:
        return "pair_style      exadem/sphere\n"
    m = "" if s.margin is None else f" feature_margin {s.margin * SKIN * D!r}"
    return f"pair_style      exadem/polyhedron{m}\n"


SCENES = ("polydrum", "polybed")
KNOBS = ["timestep", "repeat", "feature_margin", "Minkowski radius", "resolution (sphere-like)",
         "resolution (elongated)", "spheres"]
# vertices of the hulls, the finest first
RESOLUTIONS = (50, 20, 12, 6)
RESOLUTIONS_ELONGATED = {"polydrum": (50, 20, 12, 6), "polybed": (50, 20, 12, 6)}
SPHERE_MURS = (0, 0.1, 0.2, 0.4)


def _knobs(quick, scene):
    """(knob, setting) pairs of a scene, each knob's reference first."""
    if quick:
        return [("timestep", BulkSetting(n=50)), ("timestep", BulkSetting(n=5)),
                ("spheres", BulkSetting(grain="sphere mu_r 0"))]
    out = [("timestep", BulkSetting(n=n)) for n in (100, 50, 20, 10, 5)]
    # the default from another pour: the spread that statistics alone make
    out += [("repeat", BulkSetting()), ("repeat", BulkSetting(replica=1))]
    out += [("feature_margin", BulkSetting(margin=m)) for m in (2, 1, 0)] + \
        [("feature_margin", BulkSetting())]
    out += [("Minkowski radius", BulkSetting(grain=f"oct r{r}")) for r in (2, 5, 10, 20)]
    # (6 points on a sphere: the octahedron oct r5)
    out += [("resolution (sphere-like)", BulkSetting(grain=f"sph{n}" if n != 6 else "oct r5"))
            for n in RESOLUTIONS]
    out += [("resolution (elongated)", BulkSetting(grain=f"elo{n}")) for n in RESOLUTIONS_ELONGATED[scene]]
    out += [("spheres", BulkSetting(grain="oct r5"))] + \
        [("spheres", BulkSetting(grain=f"sphere mu_r {m:g}")) for m in SPHERE_MURS]
    return out


# ---------------------------------------------------------------------------------------
# running: exadem.speed_accuracy's helpers

def _sa():
    from . import speed_accuracy
    return speed_accuracy


def _block_stats(values, blocks=5):
    """Mean of the values and the standard error of the mean from block means (the values
    are a correlated series)."""
    v = np.asarray([x for x in values if np.isfinite(x)], float)
    if v.size == 0:
        return float("nan"), float("nan")
    means = [b.mean() for b in np.array_split(v, min(blocks, v.size)) if b.size]
    sem = float(np.std(means, ddof=1) / math.sqrt(len(means))) if len(means) > 1 else float("nan")
    return float(v.mean()), sem


def _wall_rolling(g, reff):
    return f" rolling {2.0 / 7.0 * KN * reff ** 2!r} {g.mur!r}" if g.mur else ""


def _integrator(g):
    return f"fix             move all {'nve/sphere' if g.is_sphere else 'nve/polyhedron'}\n"


def _insert_options(g, seed):
    return f" diameter {D!r} density {RHO!r}" if g.is_sphere else f" orient random {seed}"


def _common(g, s):
    """Pair style, law, neighbor list, integrator, gravity."""
    return f"""{_pair_style(g, s)}pair_coeff      * * {law(mur=g.mur)}
neighbor        {SKIN * D!r} bin
neigh_modify    every 1 delay 0 check yes
{_integrator(g)}fix             gravity all gravity 9.81 vector 0 0 -1
"""


# ---------------------------------------------------------------------------------------
# the drum

@dataclass
class DrumBulk:
    R: float = 0.025
    slice: float = 5 * D
    grains: int = 800
    froude: float = 0.15
    pour: float = 0.35            # s, drum at rest: poured and settled
    spinup: float = 0.6           # s, turning, into the steady regime
    prep_n: float = 10
    adapt: float = 0.1            # s, each setting, before its window
    window: float = 0.8           # s, measured (about one turn)
    snapshots: int = 40
    seed: int = 2027

    @property
    def omega(self):
        return math.sqrt(self.froude * 9.81 / self.R)


QUICK_DRUM = dict(grains=250, R=0.015, pour=0.25, spinup=0.3, adapt=0.05, window=0.3, snapshots=15)


def _drum_head(sc, g):
    h = 1.04 * sc.R
    return f"""units           si
atom_style      {'sphere' if g.is_sphere else 'polyhedron'}
atom_modify     map array
boundary        f p f
newton          off
comm_modify     vel yes
region          box block {-h!r} {h!r} 0 {sc.slice!r} {-h!r} {h!r} units box
"""


def _drum_wall(sc, g, spin):
    om = f" omega {sc.omega!r}" if spin else ""
    return (f"fix             drum all exadem/wall/cylinder axis y center 0 0 0 radius {sc.R!r}{om} "
            f"{law(MU_WALL)}{_wall_rolling(g, 0.5 * D)}\n")


def prepare_drum(lmp, sc, g, workdir, replica=0):
    """Pour the grains into the drum at rest, turn it into the steady regime; returns the
    restart file and the wall time."""
    seed = sc.seed + 10 * replica
    workdir = pathlib.Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    shape_line = _shape_line(g, workdir)
    dt = tc() / sc.prep_n
    ux, zlo, zhi = 0.55 * sc.R, -0.2 * sc.R, 0.75 * sc.R
    every = max(1, int(round(0.04 / dt)))
    script = f"""# polyhedron drum preparation: {g.name}, poured and settled {sc.pour} s, turned {sc.spinup} s
{_drum_head(sc, g)}create_box      1 box
{shape_line}region          pour block {-ux!r} {ux!r} 0 {sc.slice!r} {zlo!r} {zhi!r} units box
{_common(g, BulkSetting(grain=g.name))}{_drum_wall(sc, g, False)}fix             pour all exadem/insert {every} {sc.grains} region pour seed {seed} total {sc.grains} &
                velocity 0 0 -0.2{_insert_options(g, seed + 1)}
{_deepest(g)}timestep        {dt!r}
thermo          {every}
run             {int(round(sc.pour / dt))}
unfix           pour
unfix           drum
{_drum_wall(sc, g, True)}run             {int(round(sc.spinup / dt))}
{_PRINT_DEEPEST if not g.is_sphere else ""}write_restart   bed.restart
"""
    log, wall = _sa().run_lmp(lmp, script, workdir, timeout=3600)
    (workdir / "deepest.txt").write_text("%r %r\n" % _deepest_of(g, log))
    n = re.findall(r"with (\d+) atoms", log)
    if not n or int(n[-1]) != sc.grains:
        raise RuntimeError(f"{workdir}: {n[-1] if n else 0} grains poured into the drum, {sc.grains} asked")
    return workdir / "bed.restart", wall


def _start(s, workdir):
    """A run of setting s in workdir: its grain, the shape command, the timestep."""
    g = grain(s.grain)
    workdir = pathlib.Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    return g, workdir, _shape_line(g, workdir), tc() / s.n


def run_drum(lmp, sc, s, bed, workdir):
    """Continue a prepared drum at setting s: the angle of repose, the flowing-layer depth
    and the drum torque over the window."""
    sa = _sa()
    g, workdir, shape_line, dt = _start(s, workdir)
    n_adapt = int(round(sc.adapt / dt))
    every = max(1, int(round(sc.window / sc.snapshots / dt)))
    n_win = every * sc.snapshots
    script = f"""# polyhedron drum: {s.label}, {sc.adapt} s adaptation, {sc.window} s window
read_restart    {pathlib.Path(bed).resolve()}
{shape_line}comm_modify     vel yes
{_common(g, s)}{_drum_wall(sc, g, True)}timestep        {dt!r}
thermo_style    custom step time ke f_drum[5]
thermo_modify   norm no
thermo          {max(1, every // 4)}
run             {n_adapt}
reset_timestep  0
dump            snap all custom {every} drum.dump id x y z vx vy vz
{_deepest(g)}run             {n_win}
{_PRINT_DEEPEST if not g.is_sphere else ""}"""
    log, wall = sa.run_lmp(lmp, script, workdir, timeout=3600)
    info = sa.parse_log(log)
    snaps = drumlib.read_dump(workdir / "drum.dump")
    (workdir / "drum.dump").unlink()
    for sn in snaps:     # (the grains' volume: that of a sphere of diameter D)
        sn.columns["radius"] = np.full(sn.natoms, 0.5 * D)
    frame = drumlib.DrumFrame(axis="y", gravity="-z")
    table = drumlib.measure_run(snaps, frame, dt=dt, radius=sc.R)
    angle, angle_sem = _block_stats([r["angle"] for r in table])
    # the flowing layer of each block of snapshots (a profile needs many snapshots)
    depths = []
    for part in np.array_split(np.arange(len(snaps)), 5):
        prof = None
        for k in part:
            if np.isfinite(table[k]["angle"]):
                p = drumlib.layer_profile(snaps[k], table[k]["fit"], frame)
                prof = p if prof is None else prof + p
        depths.append(prof.depth() / D if prof is not None else float("nan"))
    depth = float(np.nanmean(depths))
    depth_sem = float(np.nanstd(depths, ddof=1) / math.sqrt(np.isfinite(depths).sum()))
    window = sa._thermo_blocks(log)[-1]
    # f_drum[5]: the torque of the grains on the drum about its axis; the motor's is opposite
    torque, torque_sem = _block_stats(-window[:, 3] / sc.slice)
    return dict(scene="polydrum", grain=s.grain, setting=s.label, n=s.n, margin=s.margin, dt=dt,
                angle=angle, angle_sem=angle_sem, depth=depth, depth_sem=depth_sem,
                torque=torque, torque_sem=torque_sem, atoms=snaps[0].natoms,
                steps=info["steps"], loop_s=info["loop"], wall_s=wall,
                particle_steps_per_s=info["particle_steps"] / info["loop"],
                phys_per_wall=(n_adapt + n_win) * dt / info["loop"],
                **dict(zip(("deepest", "deepest_mean"), _deepest_of(g, log))))


# ---------------------------------------------------------------------------------------
# the poured bed

@dataclass
class BedBulk:
    side: float = 7 * D            # periodic in x and y
    grains: int = 400
    fall: float = 0.1              # m/s, the grains' terminal speed in the pour (a drag)
    pour: float = 0.8              # s, poured under the drag
    settle: float = 0.3            # s, then settled without it
    seeds: tuple = (31, 32, 33)

    @property
    def time(self):
        return self.pour + self.settle


QUICK_BED = dict(side=5 * D, grains=200, pour=0.6, settle=0.15, seeds=(31, 32))


def impact_overlap(speed):
    """The overlap of a feature contact of two grains meeting at speed (linear law)."""
    return speed * math.sqrt(0.5 * MASS / KN)


def _drag(fall):
    """A drag that holds the falling grains at the speed fall: gamma = m g / fall. Soft
    grains poured from a height meet at speeds whose overlaps, v (m_eff/kn)^(1/2), would
    cross the cores of the sharper grains (1.2 m/s: 13% of D); fall 0.1 m/s: 1.1% of D,
    under the 4% of two 2% roundings. (A real pour's stiffness is far higher.)"""
    return f"fix             drag all viscous {MASS * 9.81 / fall!r}\n"


def _deepest(g):
    """The deepest overlap of a feature contact, as a fraction of the two roundings, at
    every step (polyhedra; nothing for spheres)."""
    return "" if g.is_sphere else ("compute         fc all exadem/feature/counts\n"
                                   "fix             deepest all vector 1 c_fc[6]\n")


def _deepest_of(g, log):
    """The deepest overlap of the run, and the mean over its steps of each step's deepest."""
    m = re.findall(r"^deepest overlap (\S+) mean (\S+)", log, re.M)
    return tuple(map(float, m[-1])) if m and not g.is_sphere else (float("nan"), float("nan"))


_PRINT_DEEPEST = 'print           "deepest overlap $(max(f_deepest)) mean $(ave(f_deepest))"\n'


def run_bed(lmp, sc, s, seed, workdir):
    """Pour the grains onto a plane at setting s; packing fraction and coordination."""
    sa = _sa()
    g, workdir, shape_line, dt = _start(s, workdir)
    L, H = sc.side, 40 * D
    every = max(1, int(round(0.04 / dt)))
    n_pour, n_settle = int(round(sc.pour / dt)), int(round(sc.settle / dt))
    steps = n_pour + n_settle
    if g.is_sphere:
        count = ("compute         net all exadem/contacts\n"
                 "dump            net all local 1 contacts.txt c_net[3]\n"
                 "thermo_style    custom step ke\n"
                 "run             0 post no\n")
    else:
        count = ("thermo_style    custom step ke c_fc[5]\n"
                 "run             0 post no\n" + _PRINT_DEEPEST)
    script = f"""# poured bed: {s.label}, seed {seed}
units           si
atom_style      {'sphere' if g.is_sphere else 'polyhedron'}
atom_modify     map array
boundary        p p f
newton          off
comm_modify     vel yes
region          box block 0 {L!r} 0 {L!r} 0 {H!r} units box
create_box      1 box
{shape_line}region          pour block 0 {L!r} 0 {L!r} {10 * D!r} {15 * D!r} units box
{_common(g, s)}fix             floor all exadem/wall/plane point 0 0 0 normal 0 0 1 {law(MU_WALL)}{_wall_rolling(g, 0.5 * D)}
{_drag(sc.fall)}fix             pour all exadem/insert {every} {sc.grains} region pour seed {seed} total {sc.grains} &
                volume_fraction 0.2 velocity 0 0 {-sc.fall!r}{_insert_options(g, seed + 100)}
{_deepest(g)}timestep        {dt!r}
thermo_style    custom step time ke
thermo_modify   norm no
thermo          {every}
run             {n_pour}
unfix           pour
unfix           drag
run             {n_settle}
write_dump      all custom final.txt id x y z modify sort id format float %.10g
{count}"""
    log, wall = sa.run_lmp(lmp, script, workdir, timeout=3600)
    info = sa.parse_log(log)
    z = np.loadtxt(workdir / "final.txt", skiprows=9, ndmin=2)
    if len(z) != sc.grains:
        raise RuntimeError(f"{workdir}: {len(z)} grains poured onto the bed, {sc.grains} asked")
    z = z[:, 3]
    top = np.sort(z)[-int(round(0.8 * (L / D) ** 2))]    # all but the top monolayer
    lo, hi = 2.0 * D, top - 1.5 * D
    # each grain's volume in the slab, the grain taken as its sphere of volume (the
    # centers alone would count a slab of 160 grains to +-8%)
    a = 0.5 * D
    below = lambda t: math.pi * np.clip(a + t, 0.0, 2 * a) ** 2 * (3 * a - np.clip(a + t, 0.0, 2 * a)) / 3.0
    phi = float(np.sum(below(hi - z) - below(lo - z))) / (L * L * (hi - lo))
    last = sa._thermo_blocks(log)[-1][-1]
    if g.is_sphere:
        rows = np.loadtxt(workdir / "contacts.txt", skiprows=9, ndmin=1)
        pairs = float(np.sum(np.atleast_1d(rows) > 0.0))
    else:
        pairs = last[2]
    return dict(phi=phi, z=2.0 * pairs / sc.grains, ke=last[1] / (sc.grains * MASS * 9.81 * D),
                deepest=_deepest_of(g, log), height=hi, info=info, wall=wall, steps=steps, dt=dt)


def bed_row(sc, s, runs):
    phis = [r["phi"] for r in runs]
    zs = [r["z"] for r in runs]
    sem = lambda v: float(np.std(v, ddof=1) / math.sqrt(len(v))) if len(v) > 1 else float("nan")
    loop = sum(r["info"]["loop"] for r in runs)
    return dict(scene="polybed", grain=s.grain, setting=s.label, n=s.n, margin=s.margin,
                dt=runs[0]["dt"], phi=float(np.mean(phis)), phi_sem=sem(phis),
                coordination=float(np.mean(zs)), coordination_sem=sem(zs),
                ke_end=max(r["ke"] for r in runs), deepest=max(r["deepest"][0] for r in runs),
                deepest_mean=float(np.mean([r["deepest"][1] for r in runs])), atoms=sc.grains,
                steps=sum(r["info"]["steps"] for r in runs), loop_s=loop,
                wall_s=sum(r["wall"] for r in runs),
                particle_steps_per_s=sum(r["info"]["particle_steps"] for r in runs) / loop,
                phys_per_wall=sum(r["steps"] * r["dt"] for r in runs) / loop)


# ---------------------------------------------------------------------------------------
# the sweep

def _tuned_mur(results, target):
    """The rolling friction whose drum angle is target, interpolated linearly between the
    spheres' runs (clipped to their range)."""
    pts = sorted((grain(s.grain).mur, r["angle"]) for s, r in results.items()
                 if grain(s.grain).is_sphere and np.isfinite(r["angle"]))
    if len(pts) < 2:
        return None
    mur, ang = np.array(pts).T
    order = np.argsort(ang)
    return float(np.interp(target, ang[order], mur[order]))


def _finish(knob_rows, keys):
    """Each knob's rows against its first (its finest setting): |value - reference| and
    the standard error of that difference."""
    out = []
    for knob, rows in knob_rows.items():
        ref = rows[0]
        for r in rows:
            r = dict(r, knob=knob, reference=ref["setting"])
            for k in keys:
                r[f"{k}_ref"] = ref[k]
                r[f"{k}_err"] = abs(r[k] - ref[k])
                r[f"{k}_err_sem"] = 0.0 if r["setting"] == ref["setting"] else \
                    math.hypot(r[f"{k}_sem"], ref[f"{k}_sem"])
            out.append(r)
    return out


def tuned_of(rows):
    """The tuned spheres of an earlier drum sweep's rows (the last tuning step), or None."""
    mur = [grain(r["grain"]).mur for r in rows if r["scene"] == "polydrum" and r["knob"] == "spheres"
           and r["grain"].startswith("sphere")]
    mur = [m for m in mur if m not in SPHERE_MURS]
    return BulkSetting(grain=f"sphere mu_r {mur[-1]:.3f}") if mur else None


def sweep(lmp, scenes, quick, workroot, log=print, knobs=None, earlier=()):
    """Run the bulk scenes (all knobs, or those named); returns (rows, info). Without
    the drum, the bed takes its tuned spheres from the earlier rows of a drum sweep."""
    workroot = pathlib.Path(workroot)
    named = knobs
    knobs_of = lambda scene: [(k, s) for k, s in _knobs(quick, scene) if not named or k in named]
    rows, info = [], dict(times={})
    tuned = None if "polydrum" in scenes or quick else tuned_of(earlier)
    if "polydrum" in scenes:
        t0 = time.perf_counter()
        sc = DrumBulk(**QUICK_DRUM) if quick else DrumBulk()
        info["polydrum"] = sc
        beds, results, knob_rows = {}, {}, {}

        def one(knob, s):
            key = (s.grain, s.replica)
            if key not in beds:
                beds[key], wall = prepare_drum(lmp, sc, grain(s.grain), workroot / "polydrum" / "prep" /
                                               f"{s.grain.replace(' ', '_')}_{s.replica}", s.replica)
                log(f"polydrum bed of {s.grain} (replica {s.replica}) prepared ({wall:.1f} s)")
            if s not in results:
                results[s] = run_drum(lmp, sc, s, beds[key],
                                      workroot / "polydrum" / s.label.replace(" ", "_").replace("/", "_"))
                r = results[s]
                log(f"polydrum {s.label:32s} angle {r['angle']:.2f} +- {r['angle_sem']:.2f} deg, "
                    f"layer {r['depth']:.2f} +- {r['depth_sem']:.2f} D, torque {r['torque'] * 1e3:.3f} "
                    f"+- {r['torque_sem'] * 1e3:.3f} mN m/m, deepest {r['deepest']:.2f} (mean "
                    f"{r['deepest_mean']:.2f}), {r['particle_steps_per_s']:.3g} p-steps/s, {r['wall_s']:.0f} s")
            knob_rows.setdefault(knob, []).append(results[s])

        for knob, s in knobs_of("polydrum"):
            one(knob, s)
        target = results.get(BulkSetting())
        # the tuning: interpolated between the spheres' angles, then once more between
        # the nearest two, the first guess among them, if it missed by more than the
        # drum resolves (the angle is not linear in MUR)
        for _ in range(2 if target and not quick else 0):
            mur = _tuned_mur(results, target["angle"])
            if mur is None or (tuned and abs(results[tuned]["angle"] - target["angle"]) <=
                               max(1.0, 2.0 * results[tuned]["angle_sem"])):
                break
            tuned = BulkSetting(grain=f"sphere mu_r {mur:.3f}")
            one("spheres", tuned)
        rows += _finish(knob_rows, ("angle", "depth", "torque"))
        info["times"]["polydrum"] = time.perf_counter() - t0
    if "polybed" in scenes:
        t0 = time.perf_counter()
        sc = BedBulk(**QUICK_BED) if quick else BedBulk()
        info["polybed"] = sc
        results, knob_rows = {}, {}
        with_tuned = tuned and (not named or "spheres" in named)
        for knob, s in knobs_of("polybed") + ([("spheres", tuned)] if with_tuned else []):
            if s not in results:
                runs = [run_bed(lmp, sc, s, seed + 100 * s.replica, workroot / "polybed" /
                                f"{s.label.replace(' ', '_').replace('/', '_')}_{seed}") for seed in sc.seeds]
                results[s] = r = bed_row(sc, s, runs)
                log(f"polybed  {s.label:32s} phi {r['phi']:.4f} +- {r['phi_sem']:.4f}, Z "
                    f"{r['coordination']:.3f} +- {r['coordination_sem']:.3f}, ke/(N m g D) "
                    f"{r['ke_end']:.1e}, deepest {r['deepest']:.2f} (mean {r['deepest_mean']:.2f}), "
                    f"{r['particle_steps_per_s']:.3g} p-steps/s, {r['wall_s']:.0f} s")
            knob_rows.setdefault(knob, []).append(results[s])
        rows += _finish(knob_rows, ("phi", "coordination"))
        info["times"]["polybed"] = time.perf_counter() - t0
    return rows, info


# ---------------------------------------------------------------------------------------
# the tables and the plot

COLUMNS = ["scene", "knob", "setting", "reference", "grain", "n", "margin", "dt", "angle", "angle_sem",
           "angle_err", "angle_err_sem", "depth", "depth_sem", "depth_err", "depth_err_sem", "torque",
           "torque_sem", "torque_err", "torque_err_sem", "phi", "phi_sem", "phi_err", "phi_err_sem",
           "coordination", "coordination_sem", "coordination_err", "coordination_err_sem", "ke_end",
           "deepest", "deepest_mean",
           "atoms", "steps", "loop_s", "wall_s", "particle_steps_per_s", "phys_per_wall"]


def _pm(r, k, spec):
    return f"{r[k]:{spec}} +- {r[k + '_sem']:{spec}}"


def _deep(r):
    """The deepest overlap of the run and its steps' mean, of the roundings; - for spheres
    and for rows measured before they were."""
    d, m = r.get("deepest"), r.get("deepest_mean")
    return f"{d:.2f} ({m:.2f})" if isinstance(d, float) and math.isfinite(d) else "-"


def write(rows, info, out, quick, machine):
    out = pathlib.Path(out)
    _sa().write_csv(out / "polyhedron_bulk.csv", rows, COLUMNS)
    md = [f"# Bulk scenes of polyhedra and their sphere substitutes ({'quick' if quick else 'full'} sweep)",
          "", f"Machine: {machine}. Timings from this machine only (LAMMPS's `Loop time`, "
          "1 rank, 1 thread). Grains of the volume of a 2 mm sphere, kn 100 N/m, "
          f"t_c = {tc():.3e} s (one feature contact of two grains). Each knob against its "
          "first row (its finest setting); +- standard errors.", ""]
    dr = [r for r in rows if r["scene"] == "polydrum"]
    if dr:    # (rows kept from an earlier CSV: the scene as the sweep defines it)
        sc = info.get("polydrum") or (DrumBulk(**QUICK_DRUM) if quick else DrumBulk())
        md += [f"## Drum ({sc.grains} grains, R = {sc.R * 1e3:g} mm, slice {sc.slice * 1e3:g} mm, "
               f"Froude {sc.froude:g}; window {sc.window:g} s after {sc.adapt:g} s)", "",
               "angle: dynamic angle of repose (exadem.drum); layer: flowing-layer depth in D; "
               "torque: on the drum per unit length of slice (mN m / m); deepest: the deepest "
               "overlap of a feature contact in the window, and the mean of each step's deepest, "
               "as a fraction of the two grains' roundings (1: the cores touch).", "",
               "| knob | setting | angle (deg) | abs dev | layer (D) | abs dev | torque | abs dev | "
               "deepest | particle-steps/s | sim s per wall s |", "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in dr:
            t = {k: r[k] * 1e3 for k in ("torque", "torque_sem", "torque_err", "torque_err_sem")}
            md.append(f"| {r['knob']} | {r['setting']} | {_pm(r, 'angle', '.2f')} | "
                      f"{_pm(r, 'angle_err', '.2f')} | {_pm(r, 'depth', '.2f')} | "
                      f"{_pm(r, 'depth_err', '.2f')} | {_pm(t, 'torque', '.3f')} | "
                      f"{_pm(t, 'torque_err', '.3f')} | {_deep(r)} | {r['particle_steps_per_s']:.3g} | "
                      f"{r['phys_per_wall']:.4f} |")
        md.append("")
    bd = [r for r in rows if r["scene"] == "polybed"]
    if bd:
        sc = info.get("polybed") or (BedBulk(**QUICK_BED) if quick else BedBulk())
        md += [f"## Poured bed ({sc.grains} grains, periodic {sc.side / D:g} D x {sc.side / D:g} D, "
               f"falling at {sc.fall:g} m/s for {sc.pour:g} s, then settled {sc.settle:g} s; seeds "
               f"{', '.join(map(str, sc.seeds))})", "",
               "phi: packing fraction between 2 D above the floor and 1.5 D below the surface; "
               "Z: coordination number (pairs in contact x 2 / grains, walls not counted); "
               "ke: kinetic energy at the end / (N m g D); deepest: as for the drum, over the "
               "pour and the settling.", "",
               "| knob | setting | phi | abs dev | Z | abs dev | ke | deepest | particle-steps/s | "
               "sim s per wall s |", "|---|---|---|---|---|---|---|---|---|---|"]
        for r in bd:
            md.append(f"| {r['knob']} | {r['setting']} | {_pm(r, 'phi', '.4f')} | "
                      f"{_pm(r, 'phi_err', '.4f')} | {_pm(r, 'coordination', '.3f')} | "
                      f"{_pm(r, 'coordination_err', '.3f')} | {r['ke_end']:.1e} | {_deep(r)} | "
                      f"{r['particle_steps_per_s']:.3g} | {r['phys_per_wall']:.4f} |")
        md.append("")
    t = info.get("times", {})
    if t:
        md.append("Run times: " + ", ".join(f"{k} {v:.0f} s" for k, v in t.items()) + ".")
    (out / "polyhedron_bulk.md").write_text("\n".join(md) + "\n")


def plot(rows, path, machine):
    """Each measured quantity against the cost (simulated seconds per wall second), a
    colour per knob, error bars the standard errors."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = [("polydrum", "angle", "drum: angle of repose (deg)", 1.0),
              ("polydrum", "depth", "drum: flowing layer (D)", 1.0),
              ("polydrum", "torque", "drum: torque (mN m / m)", 1e3),
              ("polybed", "phi", "bed: packing fraction", 1.0),
              ("polybed", "coordination", "bed: coordination number", 1.0)]
    panels = [p for p in panels if any(r["scene"] == p[0] for r in rows)]
    fig, axs = plt.subplots(1, len(panels), figsize=(4.6 * len(panels), 4.6), squeeze=False)
    colors = {}
    for ax, (scene, key, title, f) in zip(axs[0], panels):
        pts = [r for r in rows if r["scene"] == scene]
        for r in pts:
            c = colors.setdefault(r["knob"], f"C{len(colors)}")
            ax.errorbar(r["phys_per_wall"], r[key] * f, yerr=r[key + "_sem"] * f, fmt="o", ms=4,
                        color=c, capsize=2, label=r["knob"])
            ax.annotate(r["setting"].replace(" t_c/20", ""), (r["phys_per_wall"], r[key] * f),
                        fontsize=5, xytext=(3, 2), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_xlabel("simulated s per wall s (cost: lower is dearer)")
        ax.set_title(title, fontsize=9)
        h, l = ax.get_legend_handles_labels()
        keep = dict(zip(l, h))
        ax.legend(keep.values(), keep.keys(), fontsize=6)
    fig.suptitle(f"exadem.speed_accuracy scenes polydrum and polybed (timings: {machine})", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def read_rows(path):
    """The rows of an earlier CSV (none if there is none)."""
    if not pathlib.Path(path).is_file():
        return []
    with open(path, newline="") as fh:
        return [{k: _value(v) for k, v in r.items()} for r in csv.DictReader(fh)]


def merge(path, rows, scenes, knobs):
    """rows, and from an earlier CSV (path) the rows of the other knobs and of the other
    scenes, in the order of SCENES and KNOBS."""
    kept = [r for r in read_rows(path) if r["scene"] not in scenes or r["knob"] not in knobs]
    both = kept + rows
    return sorted(both, key=lambda r: (SCENES.index(r["scene"]), KNOBS.index(r["knob"])))


def _value(text):
    try:
        return float(text)
    except ValueError:
        return None if text == "" else text
