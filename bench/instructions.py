#!/usr/bin/env python3
# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""bench/instructions.py: instructions per step of fixed runs, counted by callgrind, for one
or more lmp binaries (the current build and, say, a build of an earlier commit): the
stable signal of a change to a hot loop, which the machine's load leaves alone.

Usage: bench/instructions.py [LMP ...] [--cases chute,chute_kk,cubes,octahedra]
         [--restart FILE]
Each case runs a short and a long run of the same input; (long - short) / (steps apart) is
the count per step, without the set-up. The octahedra case continues the turning drum of
bench/octahedra_drum from a restart file (made here on the first call with the first
binary, if --restart names none: 6000 steps settling and 200 turning, a few minutes).
Prints the count per step of each binary and its ratio to the first.
"""
import argparse
import pathlib
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import benchlib  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
KK = ["-k", "on", "t", "1", "-sf", "kk", "-pk", "kokkos", "neigh", "half", "newton", "off"]

TURNING = """read_restart    {restart}
comm_modify     vel yes
neighbor        0.001 bin
neigh_modify    every 1 delay 0
fix             move all nve/polyhedron
fix             g all gravity 9.81 vector 0 0 -1
fix             drum all exadem/wall/cylinder axis y center 0 0 0 radius 0.2 omega 2.2 &
                caps 0 0.1 kn 1000 kt 285.7 mu 0.7 restitution 0.5
thermo          100
run             {steps}
"""


def instructions(lmp, args, cwd):
    cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", str(lmp), "-nocite",
           "-log", "none", "-echo", "none", "-screen", "none", *args]
    proc = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    m = re.search(r"Collected : (\d+)", proc.stdout)
    if proc.returncode != 0 or not m:
        sys.exit(f"callgrind run failed: {' '.join(cmd)}\n{proc.stdout[-3000:]}")
    return int(m.group(1))


def make_restart(lmp, path):
    text = (HERE / "octahedra_drum" / "in.drum").read_text()
    text += f"\nwrite_restart {path}\n"
    script = pathlib.Path(tempfile.mkdtemp()) / "in.make_restart"
    script.write_text(text.replace("../../examples/shapes", str(HERE.parent / "examples" / "shapes")))
    print(f"making {path} with {lmp} (6000 + 200 steps)", flush=True)
    benchlib.run_once(["-in", script.name, "-var", "steps", "200"], script.parent, lmp=lmp)
    script.unlink()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("lmp", nargs="*", default=[str(benchlib.LMP)])
    ap.add_argument("--cases", default="chute,chute_kk,cubes,octahedra")
    ap.add_argument("--restart", default=None)
    opt = ap.parse_args()
    data = benchlib.lammps_root() / "bench" / "data.chute"
    chute = ["-in", "in.chute", "-var", "data", str(data), "-var", "pair", "exadem", "-var", "steps"]
    cases = {
        "chute": (HERE / "chute", lambda n: chute + [str(n)], 20, 60),
        "chute_kk": (HERE / "chute", lambda n: KK + chute + [str(n)], 20, 60),
        "cubes": (HERE / "cubes", lambda n: ["-in", "in.cubes", "-var", "steps", str(n)], 100, 300),
    }
    wanted = opt.cases.split(",")
    if "octahedra" in wanted:
        restart = pathlib.Path(opt.restart or "/tmp/exadem_octahedra_turning.restart").resolve()
        if not restart.exists():
            make_restart(opt.lmp[0], restart)
        script = pathlib.Path(tempfile.mkdtemp()) / "in.turning"
        script.write_text(TURNING.format(restart=restart, steps="${steps}"))
        cases["octahedra"] = (script.parent, lambda n: ["-in", script.name, "-var", "steps", str(n)], 5, 25)
    for name in wanted:
        cwd, args, short, long = cases[name]
        counts = []
        for lmp in opt.lmp:
            per_step = (instructions(lmp, args(long), cwd) - instructions(lmp, args(short), cwd)) / (long - short)
            counts.append(per_step)
            print(f"{name:10s} {lmp}: {per_step / 1e6:10.3f}e6 instructions per step"
                  f"  ({per_step / counts[0]:.4f} x the first)", flush=True)


if __name__ == "__main__":
    main()
