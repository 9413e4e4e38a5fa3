#!/usr/bin/env python3
# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""bench/octahedra_memory: max RSS per octahedron of a packing at contact (in.memory) at
several sizes, one serial lmp each; the marginal cost per octahedron between the sizes
(LAMMPS's own fixed footprint removed) and the octahedra that would fit in a memory.

Usage: bench/octahedra_memory/run.py [--n 46 100] [--steps 20] [--memory-gib 24]
(n^3 octahedra: 46 -> 97,336; 100 -> 1,000,000). Prints, per size, the feature contacts
per octahedron (compute exadem/feature/counts), the timesteps/s and the max RSS.
"""
import argparse
import pathlib
import platform
import re
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import benchlib  # noqa: E402

here = pathlib.Path(__file__).resolve().parent
ap = argparse.ArgumentParser()
ap.add_argument("--n", type=int, nargs="+", default=[46, 100])
ap.add_argument("--steps", type=int, default=20)
ap.add_argument("--memory-gib", type=float, default=24.0)
opt = ap.parse_args()

print(f"bench/octahedra_memory: {', '.join(f'{n ** 3:,}' for n in opt.n)} octahedra, {opt.steps} "
      f"steps, 1 core, {time.strftime('%Y-%m-%d')} on {platform.node()} "
      f"({platform.processor() or platform.machine()})")
rows = []
for n in opt.n:
    args = ["-in", "in.memory", "-var", "n", str(n), "-var", "steps", str(opt.steps)]
    rate, out = benchlib.run_once(args, here)
    thermo = re.findall(r"^\s*\d+\s+\S+\s+(\S+)\s*$", out, re.M)
    contacts = float(thermo[-1]) if thermo else float("nan")
    rss = benchlib.max_rss_mb(args, here)
    rows.append((n ** 3, contacts, rate, rss))
    print(f"  {n ** 3:>9,} octahedra: {contacts:.2f} feature contacts each, {rate:.3g} timesteps/s, "
          f"max RSS {rss:.1f} MB = {rss * 1024 / n ** 3:.3f} kB per octahedron", flush=True)
if len(rows) > 1:
    (n0, _, _, m0), (n1, _, _, m1) = rows[0], rows[-1]
    marginal = (m1 - m0) * 1024 / (n1 - n0)
    fixed = m0 - marginal * n0 / 1024
    fit = (opt.memory_gib * 1024 - fixed) * 1024 / marginal
    print(f"  marginal {marginal:.3f} kB per octahedron (fixed part {fixed:.0f} MB): "
          f"{fit:.3g} octahedra in {opt.memory_gib:g} GiB")
