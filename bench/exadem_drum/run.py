#!/usr/bin/env python3
# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""bench/exadem_drum/run.py: ExaDEM's own rotating-drum example (polyhedra/rotating_drum,
5520 octahedra) in the package (in.exadem_drum) and, when EXADEM_BIN names an exaDEM
binary, in ExaDEM, alternating, on the same cores. Reports per phase the particle-steps
per second (from each code's own clock at every log interval), the feature contacts by
kind and the mean kinetic energy per particle.

Usage: bench/exadem_drum/run.py [--steps 150000] [--log 10000] [--rounds 1] [--ranks 2]
       [--exadem-ranks 1] [--exadem-threads 2] [--features closest|exadem] [--example DIR]
       [--keep DIR [--reparse]]

Phases (steps): free fall 0-40,000 (0.4 s: the lattice falls apart, no contact but
neighbors), forming bed 40,000-150,000 (the bed lands on the drum and forms; ExaDEM's
example ends here), settling bed 150,000-200,000, turning bed from 200,000 to --steps
when it is longer (250,000: 0.5 s of the bed turning with the drum). --example: ExaDEM's directory example/polyhedra/rotating_drum (default: found
from EXADEM_BIN, as bench/exadem_drum/build_exadem.sh lays it out).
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

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
import benchlib  # noqa: E402

PHASES = [("free fall", 0, 40000), ("forming bed", 40000, 150000), ("settling bed", 150000, 200000),
          ("turning bed", 200000, None)]
KINDS = ["vertex-vertex", "vertex-edge", "vertex-face", "edge-edge"]
# ExaDEM's "avg. Erot" is the mean of m |omega|^2 / 2 (its simulation_state.hpp): times the
# octahedron's I/m (0.05 m^2, isotropic) it is the rotational energy the package reports
OCTAHEDRON_I_PER_M = 0.05
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none"]


def phases(steps):
    out = []
    for name, lo, hi in PHASES:
        hi = steps if hi is None else min(hi, steps)
        if hi > lo:
            out.append((name, lo, hi))
    return out


def package_run(opt, work):
    """The package on opt.ranks MPI ranks: rows of (step, cpu seconds, atoms, ec, erot,
    contacts by kind)."""
    cmd = [str(benchlib.LMP), "-nocite", "-log", "none", "-in", str(HERE / "in.exadem_drum"),
           "-var", "steps", str(opt.steps), "-var", "log", str(opt.log),
           "-var", "shapes", str(benchlib.REPO / "examples" / "shapes"), "-var", "features", opt.features]
    if opt.ranks > 1:
        cmd = MPIRUN + ["-np", str(opt.ranks)] + cmd
    if not opt.reparse:
        proc = subprocess.run(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              env={**os.environ, "OMP_NUM_THREADS": "1"})
        (work / "package.out").write_text(proc.stdout)
        if proc.returncode != 0:
            sys.exit(f"lmp failed: {' '.join(cmd)}\n{proc.stdout[-3000:]}")
    rows = []
    for line in (work / "package.out").read_text().splitlines():
        f = line.split()
        if len(f) == 11 and re.fullmatch(r"\d+", f[0]):
            step, cpu, atoms = int(f[0]), float(f[2]), int(f[3])
            rows.append({"step": step, "clock": cpu, "atoms": atoms, "ec": float(f[4]),
                         "erot": float(f[5]), "contacts": [float(v) for v in f[6:10]]})
    return rows


EXADEM_LINE = re.compile(r"^\s*(\d+)\s+(\S+)\s+(\d+)\s.*?((?:\s+\S+){8})\s*$")


def exadem_msp(opt, example, work):
    """ExaDEM's example files, with the run's length and logs set by a file that includes
    them; no ParaView output (the package writes none), a checkpoint (with its
    interaction statistics) at each phase's end."""
    for f in example.iterdir():
        if f.suffix in (".msp", ".shp"):
            shutil.copy(f, work / f.name)
    (work / "bench.msp").write_text(f"""includes:
  - rotating-drum.msp

global:
  simulation_end_iteration: {opt.steps}
  simulation_log_frequency: {opt.log}
  simulation_paraview_frequency: -1
  simulation_dump_frequency: 10000
  dt: 0.00001 s
  rcut_inc: 0.1
  enable_contact_network: false
""")
    return work / "bench.msp"


def exadem_run(opt, example, work):
    """ExaDEM: rows as package_run's (clock from its throughput column), and the active
    contacts by kind at each checkpoint."""
    if not opt.reparse:
        msp = exadem_msp(opt, example, work)
        cmd = [opt.exadem, msp.name]
        if opt.exadem_ranks > 1:
            cmd = MPIRUN + ["-np", str(opt.exadem_ranks)] + cmd
        env = {**os.environ, "OMP_NUM_THREADS": str(opt.exadem_threads)}
        proc = subprocess.run(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
        (work / "exadem.out").write_text(proc.stdout)
        if proc.returncode != 0:
            sys.exit(f"exaDEM failed: {' '.join(cmd)}\n{proc.stdout[-3000:]}")
    rows, clock, last = [], 0.0, None
    stats, counts = {}, None
    for line in (work / "exadem.out").read_text().splitlines():
        m = EXADEM_LINE.match(line)
        if m and "." in m.group(2):
            step, atoms = int(m.group(1)), int(m.group(3))
            tail = [float(v) for v in m.group(4).split()]
            throughput = tail[7]
            if last is not None and throughput > 0:
                clock += atoms * (step - last) / throughput
            rows.append({"step": step, "clock": clock, "atoms": atoms, "ec": tail[3],
                         "erot": OCTAHEDRON_I_PER_M * tail[4], "contacts": None})
            last = step
            if counts is not None:    # (a checkpoint's statistics come before its log line)
                stats[step] = counts
                counts = None
        k = re.match(r"\* (Vertex|Edge)\s+- (Vertex|Edge|Face)\s+= (\d+) / (\d+) / (\d+)", line)
        if k:
            counts = counts or {}
            counts[f"{k.group(1).lower()}-{k.group(2).lower()}"] = int(k.group(3))
    if counts is not None and rows:    # (the final checkpoint's, after the last line)
        stats[rows[-1]["step"]] = counts
    for r in rows:
        if r["step"] in stats:
            r["contacts"] = [stats[r["step"]].get(kind, 0) for kind in KINDS]
    return rows


def phase_rate(rows, lo, hi):
    """Particle-steps per second over the log intervals inside [lo, hi], and the median
    of the intervals' own rates (which a pause of the machine in one interval leaves)."""
    by_step = {r["step"]: r for r in rows}
    if lo not in by_step or hi not in by_step:
        return float("nan"), float("nan")
    inside = [r for r in rows if lo <= r["step"] <= hi]
    own = [b["atoms"] * (b["step"] - a["step"]) / (b["clock"] - a["clock"])
           for a, b in zip(inside, inside[1:]) if b["clock"] > a["clock"]]
    whole = by_step[hi]["atoms"] * (hi - lo) / (by_step[hi]["clock"] - by_step[lo]["clock"])
    return whole, statistics.median(own) if own else float("nan")


def summary(rows, step):
    r = next((r for r in rows if r["step"] == step), None)
    return r


def find_example(opt):
    if opt.example:
        return pathlib.Path(opt.example)
    bin_dir = pathlib.Path(opt.exadem).resolve().parent
    for root in (bin_dir, *bin_dir.parents):
        for cand in (root / "example", root / "src" / "exaDEM" / "example"):
            if (cand / "polyhedra" / "rotating_drum" / "rotating-drum.msp").exists():
                return cand / "polyhedra" / "rotating_drum"
    sys.exit("bench/exadem_drum: ExaDEM's example/polyhedra/rotating_drum not found from "
             f"{opt.exadem}: give --example DIR")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=150000)
    ap.add_argument("--log", type=int, default=10000)
    ap.add_argument("--rounds", type=int, default=1)
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--exadem-ranks", type=int, default=1)
    ap.add_argument("--exadem-threads", type=int, default=2)
    ap.add_argument("--example", default=None)
    ap.add_argument("--features", default="closest", choices=["closest", "exadem"],
                    help="the package's feature pairs (pair_style exadem/polyhedron features)")
    ap.add_argument("--keep", default=None, help="keep the runs' outputs in this directory")
    ap.add_argument("--reparse", action="store_true",
                    help="run nothing: report from the outputs --keep holds (the same options)")
    opt = ap.parse_args()
    opt.exadem = os.environ.get("EXADEM_BIN")
    if opt.steps % opt.log or any(lo % opt.log for _, lo, _ in PHASES):
        sys.exit("bench/exadem_drum: --steps and the phase bounds must be multiples of --log")
    if opt.reparse and not opt.keep:
        sys.exit("bench/exadem_drum: --reparse reads the outputs of --keep DIR")
    example = find_example(opt) if opt.exadem and not opt.reparse else None

    print(f"bench/exadem_drum: ExaDEM's rotating drum (5520 octahedra), {opt.steps} steps, "
          f"{opt.rounds} round(s); {platform.node()}, {os.cpu_count()} cores")
    print(f"  package: {benchlib.LMP}, {opt.ranks} MPI rank(s), comm_style tiled + RCB, "
          f"features {opt.features}")
    if opt.exadem:
        print(f"  ExaDEM: {opt.exadem}, {opt.exadem_ranks} MPI rank(s) x {opt.exadem_threads} "
              f"OpenMP thread(s), example {example}")
    else:
        print("  ExaDEM: EXADEM_BIN not set, the package alone")
    base = pathlib.Path(opt.keep or tempfile.mkdtemp(prefix="exadem-drum-"))
    runs = {"package": [], "ExaDEM": []}
    for r in range(opt.rounds):
        order = ["package", "ExaDEM"] if r % 2 == 0 else ["ExaDEM", "package"]
        for code in order:
            if code == "ExaDEM" and not opt.exadem:
                continue
            work = base / f"{code}-{r}"
            work.mkdir(parents=True, exist_ok=True)
            rows = package_run(opt, work) if code == "package" else exadem_run(opt, example, work)
            runs[code].append(rows)
            print(f"  round {r + 1}, {code}: {rows[-1]['clock']:.1f} s")

    codes = [c for c in runs if runs[c]]
    print("\nparticle-steps/s by phase (median over rounds): over the phase, and in brackets "
          f"the median of its {opt.log}-step intervals")
    print("| phase | steps | " + " | ".join(codes) + (" | package / ExaDEM |" if len(codes) == 2 else " |"))
    print("|---|---|" + "---|" * len(codes) + ("---|" if len(codes) == 2 else ""))
    for name, lo, hi in phases(opt.steps):
        rates = [[statistics.median(phase_rate(rows, lo, hi)[k] for rows in runs[c]) for k in (0, 1)]
                 for c in codes]
        cells = " | ".join(f"{x[0]:.3g} ({x[1]:.3g})" for x in rates)
        ratio = (f" | {rates[0][0] / rates[1][0]:.2f} ({rates[0][1] / rates[1][1]:.2f}) |"
                 if len(codes) == 2 else " |")
        print(f"| {name} | {lo}-{hi} | {cells}{ratio}")
    total = [statistics.median(rows[-1]["clock"] for rows in runs[c]) for c in codes]
    print(f"| whole run (s) | 0-{opt.steps} | " + " | ".join(f"{t:.1f}" for t in total) +
          (f" | {total[1] / total[0]:.2f} |" if len(codes) == 2 else " |"))

    print("\nat the end of each phase (first round): mean kinetic energy per particle "
          "(translational, rotational; J) and the feature contacts by kind "
          "(" + ", ".join(KINDS) + ")")
    for name, lo, hi in phases(opt.steps):
        for c in codes:
            r = summary(runs[c][0], hi)
            contacts = " ".join(f"{v:.0f}" for v in r["contacts"]) if r and r["contacts"] else "-"
            print(f"  {name:12s} step {hi:7d} {c:8s} ec {r['ec']:.4e} erot {r['erot']:.4e} "
                  f"contacts {contacts}")
    print(f"\noutputs in {base}")


if __name__ == "__main__":
    main()
