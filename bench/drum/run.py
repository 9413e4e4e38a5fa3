#!/usr/bin/env python3
# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""bench/drum: a rotating drum of 5184 spheres in the rolling regime with
exadem/sphere + exadem/wall/cylinder and with gran/hooke/history + wall/gran/region on a
rotating cylinder region: same kn, kt, gamman, friction, timestep, steps; same binary;
alternating runs, 1 core.

Usage: bench/drum/run.py [--steps N] [--rounds R] [--ny K] [--check-steps N (0: no check)]
                        [--keep DIR [--reuse-bed]] [--kokkos]

First builds the bed once (in.drum -var mode prep: settled, then turned for 1.19 s into
the steady rolling regime; write_data into the run directory), then
  1. checks that both codes run the same scene: one run of each (default 30,000 steps,
     0.51 s) with the torque of the beads on the drum about its axis every 100 steps;
     prints the mean and standard deviation over the run of the kinetic energy, the
     rotational energy and the torque, and the differences of the means;
  2. times the rotating drum: R alternating rounds of N steps of each (thermo only at
     the end), median timesteps/s, their ratio and the max RSS of one run of each.
     With --kokkos, also under -sf kk on 1 and 2 OpenMP threads: exadem/sphere/kk +
     exadem/wall/cylinder/kk, and gran/hooke/history/kk + wall/gran/region (which has no
     Kokkos variant: it runs on the host copy of the atoms).
"""
import argparse
import pathlib
import platform
import re
import statistics
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import benchlib  # noqa: E402

here = pathlib.Path(__file__).resolve().parent
ap = argparse.ArgumentParser()
ap.add_argument("--steps", type=int, default=5000)
ap.add_argument("--ny", type=int, default=2, help="copies of the 5184-bead slice along the axis "
                "for the timed runs (default 2: 10,368 beads)")
ap.add_argument("--rounds", type=int, default=5)
ap.add_argument("--check-steps", type=int, default=30000)
ap.add_argument("--keep", help="run directory to use and keep (default: a temporary one)")
ap.add_argument("--reuse-bed", action="store_true",
                help="with --keep: use the bed (drum.data) an earlier run left there")
ap.add_argument("--kokkos", action="store_true", help="also time the /kk styles on 1 and 2 threads")
opt = ap.parse_args()

tmp = None
if opt.keep:
    work = pathlib.Path(opt.keep).resolve()
    work.mkdir(parents=True, exist_ok=True)
else:
    tmp = tempfile.TemporaryDirectory(prefix="bench-drum-")
    work = pathlib.Path(tmp.name)

inp = str(here / "in.drum")
print(f"bench/drum: {opt.steps} steps, {opt.rounds} alternating rounds, 1 core, "
      f"{time.strftime('%Y-%m-%d')} on {platform.node()} ({platform.processor() or platform.machine()})")
t0 = time.time()
if opt.reuse_bed and opt.keep and (work / "drum.data").exists():
    natoms = re.search(r"^\s*(\d+) atoms", (work / "drum.data").read_text(), re.M).group(1)
    print(f"bed: {natoms} spheres, from {work / 'drum.data'}")
else:
    rate, out = benchlib.run_once(["-in", inp, "-var", "mode", "prep", "-var", "data", "drum.data"],
                                  work)
    natoms = re.search(r"with (\d+) atoms", out).group(1)
    print(f"bed: {natoms} spheres, settled and turned 1.19 s into the rolling regime "
          f"({time.time() - t0:.0f} s, {work / 'drum.data'})")

common = ["-in", inp, "-var", "mode", "run", "-var", "data", "drum.data"]
names = {"exadem/sphere+wall/cylinder": "exadem", "gran/hooke/history+wall/gran/region": "gran"}


def thermo_rows(text):
    """Rows of the (single) thermo table: lists of floats."""
    lines = text.splitlines()
    start = next(i for i, l in enumerate(lines) if l.split()[:1] == ["Step"])
    rows = []
    for l in lines[start + 1:]:
        if l.startswith("Loop time"):
            break
        rows.append([float(v) for v in l.split()])
    return rows


# 1. the same scene? (a granular flow is chaotic: compare means over the run, against the
# fluctuations of each)
print(f"\nscene check: {opt.check_steps} steps of each, thermo every 100 steps "
      f"(step 0 left out)" if opt.check_steps else "\nscene check skipped (--check-steps 0)")
KOKKOS_ENV = {"OMP_PROC_BIND": "spread", "OMP_PLACES": "threads"}


def kokkos_args(threads):
    return ["-k", "on", "t", str(threads), "-sf", "kk", "-pk", "kokkos", "neigh", "half", "newton", "off"]


checks = [(name, key, []) for name, key in names.items()]
if opt.kokkos:    # the same statistics from the /kk styles (2 threads)
    checks.append(("exadem/sphere+wall/cylinder kk t2", "exadem", kokkos_args(2)))
stats = {}
for name, key, kk in (checks if opt.check_steps else ()):
    _, out = benchlib.run_once(kk + common + ["-var", "pair", key, "-var", "steps", str(opt.check_steps),
                                              "-var", "check", "1"], work, KOKKOS_ENV if kk else None)
    rows = thermo_rows(out)[1:]
    stats[name] = [(statistics.fmean(r[k] for r in rows), statistics.stdev(r[k] for r in rows))
                   for k in (1, 2, 3)]
    (ke, ske), (rot, srot), (tq, stq) = stats[name]
    print(f"  {name:36s} KE {ke:.4e} +- {ske:.1e} J, rot. KE {rot:.4e} +- {srot:.1e} J, "
          f"torque on the drum {tq:.4e} +- {stq:.1e} N m (mean +- std)")


def mean_differences(x_name, y_name):
    return ", ".join(
        f"{what} {abs(x[0] - y[0]) / abs(y[0]):.1%} ({abs(x[0] - y[0]) / y[1]:.2f} std)"
        for what, x, y in zip(("KE", "rotational KE", "torque"), stats[x_name], stats[y_name]))


if stats:
    a, b = names
    print("  difference of the means, relative to the reference's mean (and to its std): "
          + mean_differences(a, b))
    if opt.kokkos:
        print("  /kk against plain exadem: " + mean_differences(checks[-1][0], a))

# 2. timing
print(f"\ntiming: {opt.rounds} rounds of {opt.steps} steps")
cases = {name: (common + ["-var", "pair", key, "-var", "steps", str(opt.steps), "-var", "ny",
                          str(opt.ny)], None)
         for name, key in names.items()}
if opt.kokkos:
    for threads in (1, 2):
        for name, key in names.items():
            cases[f"{name} kk t{threads}"] = (kokkos_args(threads) + cases[name][0], KOKKOS_ENV)
print(f"  ({opt.ny} x {natoms} = {opt.ny * int(natoms)} spheres)")
res = benchlib.compare(cases, work, opt.rounds)
ours, ref = res["exadem/sphere+wall/cylinder"], res["gran/hooke/history+wall/gran/region"]
for name, (med, all_rates, rss) in res.items():
    print(f"{name:36s} median {med:8.2f} timesteps/s  (min {min(all_rates):.2f}, "
          f"max {max(all_rates):.2f})  max RSS {rss:6.1f} MB")
print(f"ratio exadem / gran (reference): speed {ours[0] / ref[0]:.3f}x, "
      f"max RSS {ours[2] / ref[2]:.3f}")
if opt.kokkos:
    kk = {name: res[name][0] for name in res}
    a, b = names
    print(f"ratio exadem kk / gran kk, 2 threads: {kk[a + ' kk t2'] / kk[b + ' kk t2']:.3f}x "
          f"(1 thread: {kk[a + ' kk t1'] / kk[b + ' kk t1']:.3f}x)")
    print(f"exadem kk 2 threads / 1 thread: {kk[a + ' kk t2'] / kk[a + ' kk t1']:.3f}x; "
          f"2 threads / plain exadem on 1 core: {kk[a + ' kk t2'] / ours[0]:.3f}x")
if tmp:
    tmp.cleanup()
