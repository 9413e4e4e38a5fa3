#!/usr/bin/env python3
# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""bench/spheres_only: is a sphere-only scene as fast with the polyhedron code built in?
bench/drum's rotating drum (exadem/sphere + exadem/wall/cylinder) run alternately with
build/lmp (the default build) and build-spheres/lmp (the same configuration with
-DEXADEM_POLYHEDRA=OFF: no polyhedron atom style, pair style, integrator, shapes or VTK
dump, and the walls' polyhedron branch compiled out); 1 core, 1 thread.

Usage: bench/spheres_only/run.py [--rounds R] [--steps N] [--ny K] [--check-steps N]
                                 [--keep DIR [--reuse-bed]] [--jobs J] [--instructions]

  1. configures build-spheres/ (once: the cache values of build/ that scripts/setup.sh
     sets, with EXADEM_POLYHEDRA=OFF and EXADEM_TESTS=OFF) and builds it with ninja and
     ccache (setup.sh's ccache settings; nothing to do when it is up to date);
  2. checks that build-spheres/lmp -h lists none of the polyhedron styles (and that
     build/lmp lists them all), and that a short run of the drum (--check-steps, thermo
     every 100 steps) prints the same thermo output with both binaries;
  3. builds the drum's bed once (in.drum -var mode prep, 76 s) and times R alternating
     rounds of N steps of each binary: median timesteps/s, their ratio, the max RSS of
     one run of each; with --instructions, also the instructions per step of each
     (valgrind's callgrind).
"""
import argparse
import os
import pathlib
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import benchlib  # noqa: E402

REPO = benchlib.REPO
BUILD = benchlib.BUILD
SPHERES = REPO / "build-spheres"
PKG = REPO / "src" / "PKG-EXADEM"
DRUM = REPO / "bench" / "drum" / "in.drum"
# the cache values scripts/setup.sh passes to cmake, copied from build/
COPIED = ["LAMMPS_ROOT", "EXADEM_KOKKOS", "Kokkos_DIR", "Python_EXECUTABLE", "CMAKE_BUILD_TYPE",
          "CMAKE_CXX_COMPILER_LAUNCHER", "CMAKE_C_COMPILER_LAUNCHER"]
OWN = {"EXADEM_POLYHEDRA": "OFF", "EXADEM_TESTS": "OFF"}
# the files EXADEM_POLYHEDRA=OFF leaves out (cmake/ExaDEMPackage.cmake), for their styles
POLYHEDRON_HEADERS = ["atom_vec_polyhedron", "pair_exadem_polyhedron", "fix_nve_polyhedron",
                      "fix_exadem_shapes", "exadem_shape_command", "exadem_orient_command",
                      "compute_exadem_feature_counts", "dump_exadem_vtk"]

ap = argparse.ArgumentParser()
ap.add_argument("--rounds", type=int, default=9)
ap.add_argument("--steps", type=int, default=2000)
ap.add_argument("--ny", type=int, default=2, help="copies of the 5184-bead slice along the axis "
                "(default 2: 10,368 beads)")
ap.add_argument("--check-steps", type=int, default=1000)
ap.add_argument("--keep", help="run directory to use and keep (default: a temporary one)")
ap.add_argument("--reuse-bed", action="store_true",
                help="with --keep: use the bed (drum.data) an earlier run left there")
ap.add_argument("--jobs", type=int, default=os.cpu_count())
ap.add_argument("--instructions", action="store_true",
                help="also count the instructions per step of each binary (valgrind's callgrind: "
                "runs of 100 and 300 steps, about 2 minutes): a measure the machine's load leaves alone")
opt = ap.parse_args()
if opt.rounds < 1 or opt.steps < 1:
    sys.exit("--rounds and --steps must be positive")


def cache_values(path):
    text = path.read_text()
    return {m.group(1): m.group(2) for m in re.finditer(r"^([A-Za-z_]\w*):\w+=(.*)$", text, re.M)}


# 1. build-spheres/
ccache_env = {**os.environ, "CCACHE_DIR": str(pathlib.Path.home() / ".cache/pkg-exadem/ccache"),
              "CCACHE_BASEDIR": str(REPO), "CCACHE_NOHASHDIR": "1"}
if not (BUILD / "CMakeCache.txt").exists():
    sys.exit(f"no {BUILD}/CMakeCache.txt: run scripts/setup.sh first")
ref = cache_values(BUILD / "CMakeCache.txt")
wanted = {**{k: ref[k] for k in COPIED if k in ref}, **OWN}
have = cache_values(SPHERES / "CMakeCache.txt") if (SPHERES / "CMakeCache.txt").exists() else {}
t0 = time.time()
if not (SPHERES / "build.ninja").exists() or any(have.get(k) != v for k, v in wanted.items()):
    print(f"configuring {SPHERES.relative_to(REPO)}/: "
          + " ".join(f"-D{k}={v}" for k, v in wanted.items()), flush=True)
    SPHERES.mkdir(exist_ok=True)
    proc = subprocess.run(["cmake", "-S", str(REPO), "-B", str(SPHERES), "-G", "Ninja",
                           *(f"-D{k}={v}" for k, v in wanted.items())],
                          env=ccache_env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    (SPHERES / "configure.log").write_text(proc.stdout)
    if proc.returncode:
        sys.exit(f"cmake failed:\n{proc.stdout[-3000:]}")
# (ninja regenerates lmpgitversion.h every time: "up to date" means nothing compiled or linked)
print(f"ninja -C {SPHERES.relative_to(REPO)} -j{opt.jobs} (ccache)", flush=True)
ninja = subprocess.Popen(["ninja", "-C", str(SPHERES), f"-j{opt.jobs}"], env=ccache_env,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
log, built = [], 0
for line in ninja.stdout:
    log.append(line)
    if re.match(r"\[\d+/\d+\] (Building|Linking)", line):
        built += 1
        print("  " + line.rstrip(), flush=True)
if ninja.wait():
    sys.exit("ninja failed:\n" + "".join(log[-50:]))
print(f"  {built} objects compiled or linked in {time.time() - t0:.0f} s" if built else "  up to date")
binaries = {"with polyhedra (build/lmp)": BUILD / "lmp",
            "spheres only (build-spheres/lmp)": SPHERES / "lmp"}
for name, lmp in binaries.items():    # each binary with its own library
    ldd = subprocess.run(["ldd", str(lmp)], stdout=subprocess.PIPE, text=True).stdout
    lib = re.search(r"liblammps\.so\S* => (\S+)", ldd).group(1)
    if pathlib.Path(lib).resolve().parent != lmp.parent.resolve():
        sys.exit(f"{lmp} loads {lib}, not the library of its own build")
    print(f"  {name:34s} liblammps {os.path.getsize(lib) / 2**20:5.1f} MB ({lib})")

# 2. the styles, and the same thermo output
print(f"\nbench/spheres_only: {time.strftime('%Y-%m-%d')} on {platform.node()} "
      f"({platform.processor() or platform.machine()}), 1 core, OMP_NUM_THREADS=1")
styles, classes = [], []
for h in POLYHEDRON_HEADERS:
    for style, cls in re.findall(r"^\w+Style\(([^,]+),\s*(\w+)\)", (PKG / f"{h}.h").read_text(), re.M):
        classes.append(cls)
        if not style[0].isupper():    # lmp -h leaves out the internal ones (EXADEM/SHAPES)
            styles.append(style)
listed = {}
for name, lmp in binaries.items():
    out = subprocess.run([str(lmp), "-h"], stdout=subprocess.PIPE, text=True).stdout
    listed[name] = set(out.split())
    if "EXADEM" not in listed[name] or "exadem/sphere" not in listed[name]:
        sys.exit(f"{lmp} -h does not list EXADEM and exadem/sphere")
with_p, without = (listed[n] for n in binaries)
missing = [s for s in styles if s not in with_p]
leaked = [s for s in styles if s in without]
print(f"styles of the polyhedron code ({', '.join(styles)}): build/lmp -h lists "
      f"{len(styles) - len(missing)} of {len(styles)}, build-spheres/lmp -h lists {len(leaked)}")
if missing or leaked:
    sys.exit(f"unexpected: missing from build/lmp: {missing}; in build-spheres/lmp: {leaked}")
# and no class of the polyhedron code in the library (internal styles included)
pattern = "|".join(classes + [r"ExaDEM::Shape\b"])
counts = []
for lmp in binaries.values():
    nm = subprocess.run(["nm", "-DC", str(lmp.parent / "liblammps.so.0")], stdout=subprocess.PIPE,
                        text=True).stdout
    counts.append(len(re.findall(rf"^.*\b({pattern}).*$", nm, re.M)))
print(f"symbols of their classes ({', '.join(classes)}, ExaDEM::Shape): {counts[0]} in build/liblammps.so.0, "
      f"{counts[1]} in build-spheres/liblammps.so.0")
if counts[1] or not counts[0]:
    sys.exit("unexpected symbol counts")

tmp = None
if opt.keep:
    work = pathlib.Path(opt.keep).resolve()
    work.mkdir(parents=True, exist_ok=True)
else:
    tmp = tempfile.TemporaryDirectory(prefix="bench-spheres-")
    work = pathlib.Path(tmp.name)
env = {"OMP_NUM_THREADS": "1"}
t0 = time.time()
if opt.reuse_bed and opt.keep and (work / "drum.data").exists():
    natoms = re.search(r"^\s*(\d+) atoms", (work / "drum.data").read_text(), re.M).group(1)
    print(f"bed: {natoms} spheres, from {work / 'drum.data'}")
else:
    _, out = benchlib.run_once(["-in", str(DRUM), "-var", "mode", "prep", "-var", "data", "drum.data"],
                               work, env)
    natoms = re.search(r"with (\d+) atoms", out).group(1)
    print(f"bed: {natoms} spheres, settled and turned 1.19 s into the rolling regime "
          f"({time.time() - t0:.0f} s, {work / 'drum.data'})")
common = ["-in", str(DRUM), "-var", "mode", "run", "-var", "data", "drum.data", "-var", "pair", "exadem",
          "-var", "ny", str(opt.ny)]


def thermo_lines(text):
    lines = text.splitlines()
    start = next(i for i, l in enumerate(lines) if l.split()[:1] == ["Step"])
    end = next(i for i in range(start, len(lines)) if lines[i].startswith("Loop time"))
    return lines[start:end]


if opt.check_steps:
    print(f"\nsame thermo output? {opt.check_steps} steps of the drum ({opt.ny} x {natoms} spheres), "
          "thermo every 100 steps (step, kinetic and rotational energy, torque on the drum)")
    tables = [thermo_lines(benchlib.run_once(common + ["-var", "steps", str(opt.check_steps), "-var",
                                                       "check", "1"], work, env, lmp=lmp)[1])
              for lmp in binaries.values()]
    for name, table in zip(binaries, tables):
        print(f"  {name}:")
        print("\n".join("    " + l for l in table))
    if tables[0] == tables[1]:
        print("  identical")
    else:
        print("  DIFFERENT")

# 3. timing
print(f"\ntiming: {opt.rounds} alternating rounds of {opt.steps} steps, {opt.ny} x {natoms} = "
      f"{opt.ny * int(natoms)} spheres")
cases = {name: (common + ["-var", "steps", str(opt.steps)], env, lmp) for name, lmp in binaries.items()}
res = benchlib.compare(cases, work, opt.rounds)
for name, (med, rates, rss) in res.items():
    print(f"{name:34s} median {med:8.2f} timesteps/s  (min {min(rates):.2f}, max {max(rates):.2f})  "
          f"max RSS {rss:6.1f} MB")
(a, ra), (b, rb) = res.items()
paired = sorted(x / y for x, y in zip(ra[1], rb[1]))    # round by round: drifts of the load cancel
print(f"ratio with polyhedra / spheres only: speed {ra[0] / rb[0]:.3f} (of the medians; round by "
      f"round: median {statistics.median(paired):.3f}, {paired[0]:.3f} to {paired[-1]:.3f}), "
      f"max RSS {ra[2] / rb[2]:.3f}")

if opt.instructions:
    print("\ninstructions per step (callgrind, runs of 300 less 100 steps):")
    per_step = []
    for name, lmp in binaries.items():
        counts = []
        for steps in (100, 300):
            proc = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null",
                                   str(lmp), "-nocite", "-log", "none", "-echo", "none", "-screen", "none",
                                   *common, "-var", "steps", str(steps)],
                                  cwd=work, env={**os.environ, **env}, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, text=True)
            m = re.search(r"Collected : (\d+)", proc.stdout)
            if proc.returncode or not m:
                sys.exit(f"callgrind failed:\n{proc.stdout[-3000:]}")
            counts.append(int(m.group(1)))
        per_step.append((counts[1] - counts[0]) / 200)
        print(f"  {name:34s} {per_step[-1]:.6e}")
    print(f"  ratio with polyhedra / spheres only: {per_step[0] / per_step[1]:.6f}")
if tmp:
    tmp.cleanup()
if opt.check_steps and tables[0] != tables[1]:
    sys.exit("the two binaries' thermo output differs")
