#!/usr/bin/env python3
# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""bench/chute: LAMMPS's 32,000-sphere chute (bench/in.chute) with exadem/sphere and with
gran/hooke/history: same kn, damping, friction, timestep; same binary; alternating runs.

Usage: bench/chute/run.py [--steps N] [--rounds R] [--kokkos] [--features] [--hertz]
Prints timesteps/s of both, their ratio and the max RSS of each run. With --kokkos, the
/kk styles (-k on -sf kk) on 1 and 2 OpenMP threads are timed beside the plain ones:
exadem/sphere/kk against gran/hooke/history/kk, and 2 threads against 1. With --features,
exadem/sphere with cohesion and rolling resistance on at negligible strength is timed
beside it: what those features cost when on, and so what the scenes that leave them off
do not pay (the loop is compiled once per choice of features). With --hertz,
exadem/sphere with Hertz-Mindlin coefficients is timed against gran/hertz/history and pair
granular hertz/material + mindlin of the same LAMMPS (in.chute's materials).
"""
import argparse
import pathlib
import platform
import statistics
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import benchlib  # noqa: E402

here = pathlib.Path(__file__).resolve().parent
ap = argparse.ArgumentParser()
ap.add_argument("--steps", type=int, default=1000)
ap.add_argument("--rounds", type=int, default=5)
ap.add_argument("--kokkos", action="store_true", help="also time the /kk styles on 1 and 2 threads")
ap.add_argument("--features", action="store_true",
                help="also time exadem/sphere with cohesion and rolling on at negligible strength")
ap.add_argument("--hertz", action="store_true",
                help="also time exadem/sphere with Hertz-Mindlin against gran/hertz/history and "
                     "pair granular hertz/material mindlin")
opt = ap.parse_args()

data = benchlib.lammps_root() / "bench" / "data.chute"
common = ["-in", "in.chute", "-var", "data", str(data), "-var", "steps", str(opt.steps)]
cases = {
    "exadem/sphere": (common + ["-var", "pair", "exadem"], None),
    "gran/hooke/history": (common + ["-var", "pair", "gran"], None),
}
if opt.features:
    cases["exadem/sphere +coh+roll"] = (common + ["-var", "pair", "exadem_features"], None)
if opt.hertz:
    cases["exadem/sphere hertz"] = (common + ["-var", "pair", "exadem_hertz"], None)
    cases["gran/hertz/history"] = (common + ["-var", "pair", "gran_hertz"], None)
    cases["granular hertz/material"] = (common + ["-var", "pair", "granular_hertz"], None)
if opt.kokkos:
    for threads in (1, 2):
        kk = ["-k", "on", "t", str(threads), "-sf", "kk", "-pk", "kokkos", "neigh", "half", "newton", "off"]
        env = {"OMP_PROC_BIND": "spread", "OMP_PLACES": "threads"}
        cases[f"exadem/sphere/kk t{threads}"] = (kk + common + ["-var", "pair", "exadem"], env)
        cases[f"gran/hooke/history/kk t{threads}"] = (kk + common + ["-var", "pair", "gran"], env)
print(f"bench/chute: {opt.steps} steps, {opt.rounds} alternating rounds, 1 core, "
      f"{time.strftime('%Y-%m-%d')} on {platform.node()} ({platform.processor() or platform.machine()})")
res = benchlib.compare(cases, here, opt.rounds)
ours, ref = res["exadem/sphere"], res["gran/hooke/history"]
for name, (med, all_rates, rss) in res.items():
    print(f"{name:20s} median {med:8.2f} timesteps/s  (min {min(all_rates):.2f}, max {max(all_rates):.2f})"
          f"  max RSS {rss:6.1f} MB")
print(f"ratio exadem/sphere / gran/hooke/history: speed {ours[0] / ref[0]:.3f}x, "
      f"max RSS {ours[2] / ref[2]:.3f}")
# A machine's speed drifts less within a round (seconds) than across rounds: the
# ratio of the two runs of each round too.
per_round = sorted(a / b for a, b in zip(ours[1], ref[1]))
print(f"ratio within each round: median {statistics.median(per_round):.3f}x "
      f"(min {per_round[0]:.3f}, max {per_round[-1]:.3f})")
if opt.features:
    on = res["exadem/sphere +coh+roll"][0]
    print(f"cohesion and rolling on (negligible strength) / off: speed {on / ours[0]:.3f}x "
          f"(off saves {1 - on / ours[0]:.1%})")
if opt.hertz:
    hz = res["exadem/sphere hertz"][0]
    print(f"ratio exadem/sphere hertz / gran/hertz/history: {hz / res['gran/hertz/history'][0]:.3f}x, "
          f"/ granular hertz/material mindlin: {hz / res['granular hertz/material'][0]:.3f}x; "
          f"hertz / the linear law: {hz / ours[0]:.3f}x")
if opt.kokkos:
    kk = {name: res[name][0] for name in res}
    print(f"ratio exadem/sphere/kk / gran/hooke/history/kk, 2 threads: "
          f"{kk['exadem/sphere/kk t2'] / kk['gran/hooke/history/kk t2']:.3f}x (1 thread: "
          f"{kk['exadem/sphere/kk t1'] / kk['gran/hooke/history/kk t1']:.3f}x)")
    print(f"exadem/sphere/kk 2 threads / 1 thread: {kk['exadem/sphere/kk t2'] / kk['exadem/sphere/kk t1']:.3f}x; "
          f"2 threads / plain exadem/sphere on 1 core: {kk['exadem/sphere/kk t2'] / ours[0]:.3f}x")
