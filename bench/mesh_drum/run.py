#!/usr/bin/env python3
# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""bench/mesh_drum: bench/drum's rotating drum of 10,368 glass beads with the drum an STL
mesh (360 facets, 720 triangles): fix exadem/wall/mesh against LIGGGHTS 3.8 (fix
mesh/surface + wall/gran mesh + move/mesh rotate, the same STL file and law), against
the package's own analytic drum (fix exadem/wall/cylinder), and under -sf kk
(exadem/wall/mesh/kk with the other /kk styles, OpenMP, 1 thread); then the cost of 200,000
triangles against 2,000 (1000 facets): the same drum 100 times longer (the same triangles
near the beads), and the drum with each facet cut into 100 along the axis (triangles
smaller than the beads). Alternating runs, 1 core.

Usage: bench/mesh_drum/run.py [--steps N] [--rounds R] [--check-steps N (0: no check)]
                              [--keep DIR [--reuse-bed]] [--no-liggghts]

First builds the bed once (in.mesh_drum -var mode prep: settled, turned 1.19 s into the
rolling regime on the analytic drum; write_data, replicated twice along the axis), then
  1. checks the scenes: one run of each of the three drums (default 20,000 steps, 0.34 s)
     with thermo every 100 steps; prints the means and standard deviations of the kinetic
     and rotational energy, and their differences;
  2. times them: R alternating rounds of N steps of each, median timesteps/s, the ratios
     and the max RSS of one run of each;
  3. times the 2,000- and the two 200,000-triangle drums the same way (and their loading
     time).
LIGGGHTS: `liggghts` on the PATH (Debian package liggghts) or $LIGGGHTS.
"""
import argparse
import os
import pathlib
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import benchlib  # noqa: E402

here = pathlib.Path(__file__).resolve().parent

ap = argparse.ArgumentParser()
ap.add_argument("--steps", type=int, default=3000)
ap.add_argument("--rounds", type=int, default=5)
ap.add_argument("--check-steps", type=int, default=20000)
ap.add_argument("--keep", help="run directory to use and keep (default: a temporary one)")
ap.add_argument("--reuse-bed", action="store_true",
                help="with --keep: use the bed (drum2.data) an earlier run left there")
ap.add_argument("--no-liggghts", action="store_true", help="leave LIGGGHTS out")
opt = ap.parse_args()

liggghts = None
if not opt.no_liggghts:
    liggghts = os.environ.get("LIGGGHTS") or shutil.which("liggghts")
    if not liggghts:
        sys.exit("LIGGGHTS not found: install the Debian package liggghts, set $LIGGGHTS, "
                 "or give --no-liggghts")

tmp = None
if opt.keep:
    work = pathlib.Path(opt.keep).resolve()
    work.mkdir(parents=True, exist_ok=True)
else:
    tmp = tempfile.TemporaryDirectory(prefix="bench-mesh-drum-")
    work = pathlib.Path(tmp.name)

inp = str(here / "in.mesh_drum")
print(f"bench/mesh_drum: {opt.steps} steps, {opt.rounds} alternating rounds, 1 core, "
      f"{time.strftime('%Y-%m-%d')} on {platform.node()} ({platform.processor() or platform.machine()})")
t0 = time.time()
if not (opt.reuse_bed and (work / "drum2.data").exists()):
    benchlib.run_once(["-in", inp, "-var", "mode", "prep", "-var", "data", "drum.data"], work)
    (work / "double.in").write_text("units si\natom_style sphere\natom_modify map array\n"
                                    "boundary f p f\nread_data drum.data\nreplicate 1 2 1\n"
                                    "write_data drum2.data nocoeff\nrun 0\n")
    benchlib.run_once(["-in", "double.in"], work)
natoms = re.search(r"^\s*(\d+) atoms", (work / "drum2.data").read_text(), re.M).group(1)
print(f"bed: {natoms} spheres, settled and turned 1.19 s into the rolling regime "
      f"({time.time() - t0:.0f} s, {work / 'drum2.data'})")

# the drums: radius 40 mm about y, over the periodic length (0 to 40 mm) and beyond it;
# written by another process (a child of this one would count its memory in its max RSS)
def drum_file(name, facets, length, segments=1, binary=True):
    subprocess.run([sys.executable, "-m", "exadem.stl", "drum", name, "--radius", "0.04",
                    "--length", str(length), "--facets", str(facets), "--axis", "y", "--center",
                    "0", "0.02", "0", "--segments", str(segments), "--no-caps"]
                   + (["--binary"] if binary else []),
                   cwd=work, check=True, stdout=subprocess.DEVNULL,
                   env={**os.environ, "PYTHONPATH": str(here.parents[1] / "python")})


drum_file("drum360.stl", 360, 0.05, binary=False)    # (ASCII: LIGGGHTS 3.8 reads no binary STL)
drum_file("drum2k.stl", 1000, 0.05)
drum_file("drum200k_long.stl", 1000, 5.0, segments=100)    # the same triangles near the beads
drum_file("drum200k_fine.stl", 1000, 0.05, segments=100)   # each facet cut into 100 along y

common = ["-in", inp, "-var", "mode", "run", "-var", "data", "drum2.data"]
KK1 = ["-k", "on", "t", "1", "-sf", "kk", "-pk", "kokkos", "neigh", "half", "newton", "off"]
ours = {"exadem/wall/mesh 720": common + ["-var", "wall", "mesh", "-var", "stl", "drum360.stl"],
        "exadem/wall/cylinder": common + ["-var", "wall", "cylinder"],
        "mesh 720 -sf kk, 1 thread": common + ["-var", "wall", "mesh", "-var", "stl", "drum360.stl"] + KK1}
cases = {name: (args, None) for name, args in ours.items()}
if liggghts:
    cases["LIGGGHTS mesh 720"] = (["-in", str(here / "in.liggghts"), "-var", "data", "drum2.data",
                                   "-var", "stl", "drum360.stl"], None, liggghts)


def thermo_rows(text):
    lines = text.splitlines()
    start = next(i for i, l in enumerate(lines) if l.split()[:1] == ["Step"])
    rows = []
    for l in lines[start + 1:]:
        if l.startswith("Loop time"):
            break
        rows.append([float(v) for v in l.split()])
    return rows


# 1. the same scenes? (a flowing bed is chaotic: means over the run against the
# fluctuations)
stats = {}
if opt.check_steps:
    print(f"\nscene check: {opt.check_steps} steps of each, thermo every 100 steps (step 0 left out)")
    for name, (args, env, *binary) in cases.items():
        _, out = benchlib.run_once(args + ["-var", "steps", str(opt.check_steps), "-var", "check", "1"],
                                   work, lmp=binary[0] if binary else None)
        rows = thermo_rows(out)[1:]
        stats[name] = [(statistics.fmean(r[k] for r in rows), statistics.stdev(r[k] for r in rows))
                       for k in (1, 2)]
        (ke, ske), (rot, srot) = stats[name]
        print(f"  {name:24s} KE {ke:.4e} +- {ske:.1e} J, rotational KE {rot:.4e} +- {srot:.1e} J")
    ref = stats["exadem/wall/cylinder"]
    for name in stats:
        if name != "exadem/wall/cylinder":
            print(f"  {name} against exadem/wall/cylinder: " + ", ".join(
                f"{what} {(x[0] - y[0]) / y[0]:+.1%} ({abs(x[0] - y[0]) / y[1]:.2f} std)"
                for what, x, y in zip(("KE", "rotational KE"), stats[name], ref)))

# 2. timing of the three drums
print(f"\ntiming: {opt.rounds} rounds of {opt.steps} steps, {natoms} spheres")
timed = {name: (args + ["-var", "steps", str(opt.steps)], env, *binary)
         for name, (args, env, *binary) in cases.items()}
res = benchlib.compare(timed, work, opt.rounds)
for name, (med, rates, rss) in res.items():
    print(f"{name:24s} median {med:8.2f} timesteps/s  (min {min(rates):.2f}, max {max(rates):.2f})"
          f"  max RSS {rss:6.1f} MB")
mesh, cyl = res["exadem/wall/mesh 720"], res["exadem/wall/cylinder"]
print(f"cost of the mesh drum against the analytic one: {cyl[0] / mesh[0]:.3f}x "
      f"(RSS {mesh[2] / cyl[2]:.3f})")
kk = res["mesh 720 -sf kk, 1 thread"]
print(f"the mesh drum under -sf kk (all /kk styles, OpenMP, 1 thread) against the plain styles: "
      f"speed {kk[0] / mesh[0]:.3f}x")
if liggghts:
    lig = res["LIGGGHTS mesh 720"]
    print(f"ratio exadem/wall/mesh / LIGGGHTS mesh: speed {mesh[0] / lig[0]:.3f}x, "
          f"max RSS {mesh[2] / lig[2]:.3f}")

# 3. 2,000 against 200,000 triangles: the same drum 100 times longer (the same triangles
# near the beads), and the drum with each facet cut into 100 along the axis (triangles of
# 0.5 mm by 0.25 mm, smaller than the beads: many more within a bead's reach)
print(f"\ntriangles: {opt.rounds} rounds of {opt.steps} steps")
meshes = {"mesh 2,000": "drum2k.stl", "mesh 200,000, 100x longer": "drum200k_long.stl",
          "mesh 200,000, 100x finer": "drum200k_fine.stl"}
sizes = {name: (common + ["-var", "wall", "mesh", "-var", "stl", path, "-var", "steps", str(opt.steps)], None)
         for name, path in meshes.items()}
res = benchlib.compare(sizes, work, opt.rounds)
for name, (med, rates, rss) in res.items():
    _, out = benchlib.run_once(sizes[name][0][:-3] + ["-var", "steps", "0"], work)
    load = re.search(r"triangles .* in ([0-9.e+-]+) s", out).group(1)
    print(f"{name:28s} median {med:8.2f} timesteps/s  (min {min(rates):.2f}, max {max(rates):.2f})"
          f"  max RSS {rss:6.1f} MB, mesh read and built in {load} s")
base = res["mesh 2,000"][0]
for name in list(meshes)[1:]:
    print(f"cost of the {name[5:]} against 2,000 triangles: {base / res[name][0]:.3f}x")
