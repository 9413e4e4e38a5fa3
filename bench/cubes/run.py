#!/usr/bin/env python3
# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""bench/cubes: LAMMPS's examples/body/in.cubes scene (432 rounded cubes by default) with
body/rounded/polyhedron and with exadem/polyhedron: same shapes, masses, stiffness, damping,
timestep, steps; same binary; alternating runs.

Usage: bench/cubes/run.py [--r 6] [--steps 2000] [--rounds 3]
Prints timesteps/s of both, their ratio and the max RSS of each run.
"""
import argparse
import pathlib
import platform
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import benchlib  # noqa: E402

here = pathlib.Path(__file__).resolve().parent
ap = argparse.ArgumentParser()
ap.add_argument("--r", type=int, default=6)
ap.add_argument("--steps", type=int, default=2000)
ap.add_argument("--rounds", type=int, default=3)
opt = ap.parse_args()

data = benchlib.lammps_root() / "examples" / "body" / "data.cubes"
common = ["-in", "in.cubes", "-var", "r", str(opt.r), "-var", "steps", str(opt.steps),
          "-var", "data", str(data)]
cases = {
    "exadem/polyhedron": (common + ["-var", "style", "exadem"], None),
    "body/rounded/polyhedron": (common + ["-var", "style", "body"], None),
}
n = 2 * opt.r ** 3
print(f"bench/cubes: {n} rounded cubes, {opt.steps} steps, {opt.rounds} alternating rounds, 1 core, "
      f"{time.strftime('%Y-%m-%d')} on {platform.node()} ({platform.processor() or platform.machine()})")
res = benchlib.compare(cases, here, opt.rounds)
ours, ref = res["exadem/polyhedron"], res["body/rounded/polyhedron"]
for name, (med, all_rates, rss) in res.items():
    print(f"{name:24s} median {med:9.2f} timesteps/s  (min {min(all_rates):.2f}, max {max(all_rates):.2f})"
          f"  max RSS {rss:6.1f} MB  = {med * n:.3g} particle-steps/s")
print(f"ratio exadem/polyhedron / body/rounded/polyhedron: speed {ours[0] / ref[0]:.2f}x, "
      f"max RSS {ours[2] / ref[2]:.3f}")
