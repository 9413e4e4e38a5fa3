#!/usr/bin/env python3
# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""bench/octahedra_drum/threads.py: the turning octahedra drum (in.drum's scene, from a
restart file of its settled bed) by the plain styles on 1 rank, by the /kk styles
(-k on t N -sf kk: pair exadem/polyhedron/kk on host threads) on 1 and on N threads, and
by the plain styles on N MPI ranks (brick), in one invocation. Prints particle-steps/s
and the speed-ups over the plain 1-rank run.

Usage: bench/octahedra_drum/threads.py [--steps 1000] [--threads 2] [--rounds 3] [--restart FILE]
The variants run in turn, --rounds times; the medians are reported (a shared machine's
speed drifts by tens of percent between runs). The restart file is made on the first
call (balance.py's, by default /tmp/exadem_octahedra_turning.restart).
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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--restart", default="/tmp/exadem_octahedra_turning.restart")
    opt = ap.parse_args()
    restart = pathlib.Path(opt.restart).resolve()
    if not restart.exists():
        make_restart(benchlib.LMP, restart)
    print(f"bench/octahedra_drum/threads.py: the turning drum, {opt.steps} steps, "
          f"{time.strftime('%Y-%m-%d')} on {platform.node()} ({platform.processor() or platform.machine()})")
    work = pathlib.Path(tempfile.mkdtemp(prefix="exadem-threads-"))
    (work / "in.turning").write_text(TURNING.format(restart=restart, steps=opt.steps))
    kk = ["-k", "on", "t", "{t}", "-sf", "kk", "-pk", "kokkos", "neigh", "half", "newton", "off"]
    n = opt.threads
    runs = [("plain, 1 rank", 1, []),
            ("/kk, 1 thread", 1, [a.format(t=1) for a in kk]),
            (f"/kk, {n} threads", 1, [a.format(t=n) for a in kk]),
            (f"plain, {n} ranks", n, [])]
    rates = {label: [] for label, _, _ in runs}
    atoms = 0
    for r in range(opt.rounds):
        for label, ranks, extra in runs:
            rate, out = benchlib.run_once(extra + ["-in", "in.turning"], work, mpi=ranks)
            atoms = int(re.search(r"steps with (\d+) atoms", out).group(1))
            rates[label].append(rate * atoms)
            print(f"  round {r + 1}: {label:18s} {rate * atoms:10.4g} particle-steps/s", flush=True)
    base = statistics.median(rates["plain, 1 rank"])
    for label, _, _ in runs:
        med = statistics.median(rates[label])
        print(f"  {label:18s} {med:10.4g} particle-steps/s (median of {opt.rounds})  {med / base:5.2f}x",
              flush=True)


if __name__ == "__main__":
    main()
