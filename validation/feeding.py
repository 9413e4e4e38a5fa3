# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Filling scenes: LAMMPS's fix pour with PKG-EXADEM against LAMMPS's own granular style,
and beds of cubes and octahedra fed by fix exadem/insert against published packings.

1. fix pour: the same pour (spheres of diameter 0.9-1.1 rained from z 10-18 onto a floor,
   box periodic in x and y) with pair exadem/sphere + exadem/wall/plane and with LAMMPS's
   gran/hooke/history + wall/gran, the same linear law (kn, kt, normal dashpot per unit
   effective mass, no tangential damping, mu). Compared: the bed's packing fraction in a
   slab (ensemble means over seeds, three standard errors of the difference), and the
   deepest overlap at any dumped step (under 1% of a diameter: no missed neighbor pairs).
2. Poured polyhedra: cubes, and octahedra, inserted by fix exadem/insert into the upper part
   of a box periodic in x and y and rained through a weak viscous drag (terminal velocity 2)
   onto a floor, then left to come to rest without it. The packing fraction of the bed (the
   particles whose centers are in a slab 3 sizes from the floor and 4 from the top) against
   the range published for random packings of these solids, from the loosest poured to the
   densest: Baker & Kudrolli, "Maximum and minimum stable random packings of Platonic
   solids", Phys. Rev. E 82, 061304 (2010), experiments on dice: cubes 0.54 (loosest stable)
   to 0.67 (densest), octahedra 0.52 to 0.64; Xiang, Latham & Farsi, "Algorithms and
   capabilities of Solidity to simulate interactions and packing of complex shapes", 7th
   Int. Conf. on DEM (2016), a simulated low-energy pour at friction 0.6: cubes 0.52,
   octahedra 0.55. Checked range: cubes 0.52-0.67, octahedra 0.52-0.64.
"""
import dataclasses
import math
import pathlib
import tempfile
import time

import numpy as np

import common

# ---------------------------------------------------------------- 1. fix pour

KN, KT, GAMMAN, MU = 3e5, 8.571e4, 200.0, 0.5
DMIN, DMAX = 0.9, 1.1
WIDTH, NPOUR = 6.0, 400
DT, STEPS, EVERY = 1e-4, 120000, 1000

POUR_LAW = {
    "exadem": (f"pair_style exadem/sphere\npair_coeff * * kn {KN} kt {KT} mu {MU} gamman {GAMMAN}\n"
               f"fix floor all exadem/wall/plane point 0 0 0 normal 0 0 1 kn {KN} kt {KT} mu {MU} "
               f"gamman {GAMMAN}\n"),
    "gran": (f"pair_style gran/hooke/history {KN} {KT} {GAMMAN} 0.0 {MU} 0\npair_coeff * *\n"
             f"fix floor all wall/gran hooke/history {KN} {KT} {GAMMAN} 0.0 {MU} 0 zplane 0.0 NULL\n"),
}
LABEL = {"exadem": "PKG-EXADEM exadem/sphere", "gran": "LAMMPS gran/hooke/history"}


def pour_script(code, seed):
    return f"""
units lj
atom_style sphere
boundary p p f
comm_modify vel yes
newton off
region box block 0 {WIDTH} 0 {WIDTH} 0 20
create_box 1 box
create_atoms 1 single 3 3 0.125
set atom 1 diameter 0.25 density 1.0
{POUR_LAW[code]}
neighbor 0.2 bin
neigh_modify every 1 delay 0 check yes
region feed block 0 {WIDTH} 0 {WIDTH} 10 18
fix g all gravity 1.0 vector 0 0 -1
fix p all pour {NPOUR} 1 {seed} region feed diam range {DMIN} {DMAX} dens 1.0 1.0 vol 0.25 200
fix 1 all nve/sphere
timestep {DT}
dump d all custom {EVERY} pour.dump id x y z radius
dump_modify d sort id format float %.10g
thermo 10000
run {STEPS}
"""


def deepest_overlap(x, r, width):
    """Largest overlap, relative to the smaller diameter, of sphere pairs (x, y periodic)
    and of spheres with the floor z = 0."""
    worst = float(np.max((r - x[:, 2]) / (2 * r)))
    for i in range(len(x)):
        d = x[i + 1:] - x[i]
        d[:, :2] -= width * np.round(d[:, :2] / width)
        over = (r[i + 1:] + r[i] - np.linalg.norm(d, axis=1)) / (2 * np.minimum(r[i + 1:], r[i]))
        if len(over):
            worst = max(worst, float(over.max()))
    return worst


def slab_fraction(z, r, z1, z2, width):
    """Solid fraction of spheres in the slab z1..z2 (each sphere's caps within it)."""
    def below(h):
        h = np.clip(h, 0, 2 * r)
        return math.pi * h * h * (3 * r - h) / 3
    return float((below(z2 - (z - r)) - below(z1 - (z - r))).sum()) / (width * width * (z2 - z1))


def dump_frames(path):
    """The frames of a text 'dump custom' whose atom count changes: [{column: array}]."""
    out = []
    for block in pathlib.Path(path).read_text().split("ITEM: TIMESTEP\n")[1:]:
        lines = block.splitlines()
        start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
        cols = lines[start].split()[2:]
        data = np.array([[float(v) for v in l.split()] for l in lines[start + 1:]]).reshape(-1, len(cols))
        out.append({c: data[:, k] for k, c in enumerate(cols)})
    return out


def measure_pour(workdir):
    log = (workdir / "log.run").read_text()
    cutoff = next(l for l in log.splitlines() if "master list distance cutoff" in l)
    frames = dump_frames(workdir / "pour.dump")
    worst = max(deepest_overlap(np.stack([f["x"], f["y"], f["z"]], axis=1), f["radius"], WIDTH)
                for f in frames if len(f["z"]))
    last = frames[-1]
    return {"phi": slab_fraction(last["z"], last["radius"], 2.0, 7.0, WIDTH), "overlap": worst,
            "n": len(last["z"]), "cutoff": float(cutoff.split("=")[1])}


# ---------------------------------------------------------------- 2. polyhedra beds

@dataclasses.dataclass(frozen=True)
class Bed:
    shape: str            # exadem/shape generator
    size: float           # edge length
    loosest: float        # Baker & Kudrolli (2010), loosest stable and densest random
    densest: float
    pour_xiang: float     # Xiang et al. (2016), a simulated pour at friction 0.6

    @property
    def published(self):
        return min(self.loosest, self.pour_xiang), max(self.densest, self.pour_xiang)


BEDS = {"cubes": Bed("cube", 1.0, 0.54, 0.67, 0.52),
        "octahedra": Bed("octahedron", 1.2, 0.52, 0.64, 0.55)}
BED_RADIUS, BED_MU, BED_E = 0.05, 0.5, 0.3
BED_KN, BED_DT = 2e4, 9e-4
BED_WIDTH = 6.0


def bed_script(bed, n, seed):
    height = 60.0    # (300 particles at a volume fraction of about 0.2; they land within the drag phase)
    return f"""
units lj
atom_style polyhedron
atom_modify map array
boundary p p f
comm_modify vel yes
region box block 0 {BED_WIDTH} 0 {BED_WIDTH} 0 {height}
create_box 1 box
exadem/shape 1 {bed.shape} {bed.size} radius {BED_RADIUS} density 1.0
pair_style exadem/polyhedron
pair_coeff 1 1 kn {BED_KN} kt {BED_KN * 2 / 7} mu {BED_MU} restitution {BED_E}
neighbor 0.3 bin
neigh_modify every 1 delay 0
fix floor all exadem/wall/plane point 0 0 0 normal 0 0 1 kn {BED_KN} kt {BED_KN * 2 / 7} mu {BED_MU} restitution {BED_E}
region feed block 0 {BED_WIDTH} 0 {BED_WIDTH} 2 {height - 1}
fix feed all exadem/insert 1000000 {n} region feed total {n} orient random {seed + 1} attempts 1000 seed {seed}
fix g all gravity 1.0 vector 0 0 -1
fix drag all viscous 0.66
fix 1 all nve/polyhedron
compute_modify thermo_temp dynamic/dof yes
thermo_style custom step atoms ke
thermo 5000
timestep {BED_DT}
run 40000
unfix drag
run 10000
write_dump all custom bed.dump id x y z mass modify sort id format float %.10g
"""


def measure_bed(bed, workdir):
    frame = dump_frames(workdir / "bed.dump")[-1]
    z, volume = frame["z"], frame["mass"]    # density 1: mass = rounded volume
    top = float(np.sort(z)[-max(1, len(z) // 50)])   # (a few particles above the bed)
    z1, z2 = 3.0 * bed.size, top - 4.0 * bed.size
    inside = (z >= z1) & (z < z2)
    return {"phi": float(volume[inside].sum()) / (BED_WIDTH**2 * (z2 - z1)), "n": len(z),
            "slab": (z1, z2), "top": top}


# ---------------------------------------------------------------- the case

def run(quick=False, workdir=None, figures=None):
    t0 = time.time()
    seeds = (5017, 7129) if quick else (5017, 7129, 2203, 9311)
    nbed = 300
    tmp = None
    if workdir is None:
        tmp = tempfile.TemporaryDirectory(prefix="validation-feeding-")
        workdir = tmp.name
    workdir = pathlib.Path(workdir)
    try:
        jobs = [("exadem", pour_script(code, seed), workdir / f"pour_{code}_{seed}")
                for code in ("exadem", "gran") for seed in seeds]
        jobs += [("exadem", bed_script(BEDS[name], nbed, 4242), workdir / f"bed_{name}", 1200)
                 for name in BEDS]
        common.run_many(jobs)
        pours = {(code, seed): measure_pour(workdir / f"pour_{code}_{seed}")
                 for code in ("exadem", "gran") for seed in seeds}
        beds = {name: measure_bed(BEDS[name], workdir / f"bed_{name}") for name in BEDS}
    finally:
        if tmp is not None:
            tmp.cleanup()

    checks = []
    phi = {code: np.array([pours[(code, s)]["phi"] for s in seeds]) for code in ("exadem", "gran")}
    se = math.sqrt(sum(max(v.var(ddof=1), 0.005**2) / len(v) for v in phi.values()))
    checks.append(common.Check("pour", "packing fraction, slab z 2-7 (mean of seeds)",
                               float(phi["exadem"].mean()), float(phi["gran"].mean()), 3 * se,
                               "PKG-EXADEM vs gran/hooke/history", f"{len(seeds)} seeds each"))
    for s in seeds:
        checks.append(common.Check("pour-overlap", "deepest overlap / diameter",
                                   pours[("exadem", s)]["overlap"], 0.0, 0.01, "PKG-EXADEM",
                                   f"seed {s}, every {EVERY} steps"))
        # the largest poured pair plus the skin, not the small sphere placed before the pour
        checks.append(common.Check("pour-cutoff", "neighbor cutoff", pours[("exadem", s)]["cutoff"],
                                   DMAX + 0.2, 1e-9, "PKG-EXADEM", f"seed {s}"))
    for name, bed in BEDS.items():
        b = beds[name]
        lo, hi = bed.published
        checks.append(common.Check("bed", f"packing fraction of poured {name}", b["phi"], (lo + hi) / 2,
                                   (hi - lo) / 2, "PKG-EXADEM vs published random packings",
                                   f"{b['n']} particles, slab z {b['slab'][0]:.1f}-{b['slab'][1]:.1f}"))

    rows = [(LABEL[code], *[f"{v:.4f}" for v in phi[code]], f"{phi[code].mean():.4f}") for code in phi]
    bed_rows = [(name, f"{beds[name]['phi']:.4f}", f"{BEDS[name].loosest}-{BEDS[name].densest}",
                 f"{BEDS[name].pour_xiang}", "{:.2f}-{:.2f}".format(*BEDS[name].published)) for name in BEDS]
    elapsed = time.time() - t0
    lines = common.case_head(
        "Case `feeding`: fix pour against gran/hooke/history; poured polyhedra beds",
        __doc__.split("\n\n", 1)[1].strip(), elapsed,
        [("pour: spheres", f"{NPOUR}, diameters {DMIN}-{DMAX}, density 1, box {WIDTH} x {WIDTH} periodic"),
         ("pour: law", f"kn {KN}, kt {KT}, gamman {GAMMAN}, mu {MU}, dt {DT}, {STEPS} steps"),
         ("beds", f"{nbed} particles, edge 1 (cubes) or 1.2 (octahedra), Minkowski radius "
                  f"{BED_RADIUS}, mu {BED_MU}, restitution {BED_E}, kn {BED_KN}, dt {BED_DT}, "
                  f"box {BED_WIDTH} x {BED_WIDTH} periodic, drag 0.66 (terminal velocity 2) "
                  "for 40000 steps, then 10000 without")])
    lines += ["Pour: the difference of the two codes' means within three standard errors (the seeds' "
              "spread, at least 0.005 per seed); the deepest overlap under 1% of a diameter. Beds: "
              "the packing fraction within the published range of random packings, loosest pour "
              "to densest.", "",
              "### Results", "",
              common.md_table(["code", *[f"seed {s}" for s in seeds], "mean"], rows), "",
              common.md_table(["bed", "packing fraction", "Baker & Kudrolli 2010 range",
                               "Xiang et al. 2016 pour", "checked range"], bed_rows), "",
              common.checks_table(checks)]
    return common.CaseResult("feeding", "\n".join(lines), checks, [])
