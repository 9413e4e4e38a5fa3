#!/usr/bin/env python3
# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""bench/octahedra_drum/balance.py: the turning octahedra drum (in.drum's scene, from a
restart file of its settled bed) on 1 MPI rank, and on 2 with LAMMPS's brick
decomposition, with comm_style tiled + RCB balancing by particle count, by neighbor
pairs and by measured time. Prints timesteps/s, the speed-up over 1 rank and the
imbalance LAMMPS reports (max over average of the ranks' atoms).

Usage: bench/octahedra_drum/balance.py [--steps 1000] [--ranks 2] [--rounds 3] [--restart FILE]
The variants run in turn, --rounds times; the medians are reported (a shared machine's
speed drifts by tens of percent between runs).
The restart file is made on the first call (6000 steps settling, 200 turning; a few
minutes), by default /tmp/exadem_octahedra_turning.restart.
"""
import argparse
import pathlib
import platform
import re
import statistics
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
import benchlib  # noqa: E402
from instructions import TURNING, make_restart  # noqa: E402

# instructions.py's turning drum, with newton off for pairs (the pair style's history
# under comm_style tiled needs it; all runs alike), the decomposition and the balancing
TURNING = TURNING.replace("comm_modify", "newton          off on\n{comm}\ncomm_modify", 1) \
    .replace("thermo ", "{balance}\nthermo ", 1)
# name: (comm settings, balancing)
VARIANTS = {
    "brick": ("", ""),
    "rcb count": ("comm_style      tiled\nbalance         1.0 rcb",
                  "fix             lb all balance 200 1.05 rcb"),
    "rcb neigh": ("comm_style      tiled\nbalance         1.0 rcb",
                  "fix             lb all balance 200 1.05 rcb weight neigh 1.0"),
    "rcb time": ("comm_style      tiled\nbalance         1.0 rcb",
                 "fix             lb all balance 200 1.05 rcb weight time 1.0"),
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--restart", default="/tmp/exadem_octahedra_turning.restart")
    opt = ap.parse_args()
    restart = pathlib.Path(opt.restart).resolve()
    if not restart.exists():
        make_restart(benchlib.LMP, restart)
    print(f"bench/octahedra_drum/balance.py: the turning drum, {opt.steps} steps, "
          f"{time.strftime('%Y-%m-%d')} on {platform.node()} ({platform.processor() or platform.machine()})")
    work = pathlib.Path(tempfile.mkdtemp(prefix="exadem-balance-"))
    runs = [("1 rank", 1, "brick")] + [(f"{opt.ranks} ranks, {v}", opt.ranks, v) for v in VARIANTS]
    rates = {label: [] for label, _, _ in runs}
    facts = {}
    for r in range(opt.rounds):
        for label, ranks, variant in runs:
            comm, balance = VARIANTS[variant]
            script = work / f"in.{variant.replace(' ', '_')}"
            script.write_text(TURNING.format(restart=restart, comm=comm, balance=balance,
                                             steps=opt.steps))
            rate, out = benchlib.run_once(["-in", script.name], work, mpi=ranks)
            rates[label].append(rate)
            # LAMMPS's histogram of atoms per rank at the end: max over average
            m = re.search(r"^Nlocal:\s+([0-9.eE+-]+) ave\s+([0-9.eE+-]+) max", out, re.M)
            facts[label] = float(m.group(2)) / float(m.group(1)) if m else float("nan")
            print(f"  round {r + 1}: {label:24s} {rate:8.2f} timesteps/s", flush=True)
    base = statistics.median(rates["1 rank"])
    for label, _, _ in runs:
        med = statistics.median(rates[label])
        print(f"  {label:24s} {med:8.2f} timesteps/s (median of {opt.rounds})  {med / base:5.2f}x  "
              f"atoms max/avg {facts[label]:.2f}", flush=True)

if __name__ == "__main__":
    main()
