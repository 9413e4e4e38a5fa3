# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Shared runner for the side-by-side benchmarks: alternating runs of lmp inputs,
timesteps/s parsed from LAMMPS's "Loop time" line, max RSS from the kernel."""
import os
import pathlib
import re
import statistics
import subprocess
import sys

REPO = pathlib.Path(__file__).resolve().parents[1]
BUILD = pathlib.Path(os.environ.get("EXADEM_BUILD", REPO / "build"))
LMP = BUILD / "lmp"


def lammps_root():
    """The LAMMPS source tree the build was configured with (for data files)."""
    cache = (BUILD / "CMakeCache.txt").read_text()
    return pathlib.Path(re.search(r"^LAMMPS_ROOT:PATH=(.*)$", cache, re.M).group(1))


def _first_args(lmp):
    """The binary and its quiet options (LIGGGHTS, from LAMMPS of 2013, has no -nocite)."""
    exe = str(lmp or LMP)
    return [exe] + ([] if pathlib.Path(exe).name.startswith("liggghts") else ["-nocite"])


def run_once(args, cwd, env=None, mpi=1, lmp=None):
    """Runs lmp (default LMP; or LIGGGHTS) once; returns (timesteps per second, output text)."""
    cmd = _first_args(lmp) + ["-log", "none", "-echo", "none", *args]
    if mpi > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(mpi)] + cmd
    proc = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, env={**os.environ, **(env or {})})
    out = proc.stdout
    if proc.returncode != 0:
        sys.exit(f"lmp failed: {' '.join(cmd)}\n{out[-3000:]}")
    m = re.search(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps", out)
    if not m:
        sys.exit(f"no 'Loop time' line in output of {' '.join(cmd)}\n{out[-3000:]}")
    rate = int(m.group(2)) / float(m.group(1))
    return rate, out


def max_rss_mb(args, cwd, env=None, lmp=None):
    """Max resident set size of one serial lmp (default LMP) run, in MB."""
    # (LIGGGHTS 3.8 reading an STL mesh writes to the screen unchecked: -screen none
    # would crash it)
    quiet = "/dev/null" if _first_args(lmp)[1:] == [] else "none"
    cmd = _first_args(lmp) + ["-log", "none", "-echo", "none", "-screen", quiet, *args]
    proc = subprocess.Popen(cmd, cwd=cwd, env={**os.environ, **(env or {})})
    _, status, usage = os.wait4(proc.pid, 0)
    if status != 0:
        sys.exit(f"lmp failed: {' '.join(cmd)}")
    return usage.ru_maxrss / 1024.0


def compare(cases, cwd, rounds=3):
    """cases: {name: (args, env)} or {name: (args, env, lmp)} (another binary than LMP);
    runs them alternately `rounds` times.
    Returns {name: (median timesteps/s, list of all, max RSS MB)}."""
    rates = {name: [] for name in cases}
    for r in range(rounds):
        for name, (args, env, *lmp) in cases.items():
            rate, _ = run_once(args, cwd, env, lmp=lmp[0] if lmp else None)
            rates[name].append(rate)
            print(f"  round {r + 1}: {name:28s} {rate:9.2f} timesteps/s", flush=True)
    out = {}
    for name, (args, env, *lmp) in cases.items():
        out[name] = (statistics.median(rates[name]), rates[name],
                     max_rss_mb(args, cwd, env, lmp=lmp[0] if lmp else None))
    return out
