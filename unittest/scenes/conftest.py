# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Shared helpers for the LAMMPS-driven scene tests (LAMMPS Python API and lmp)."""
import os
import pathlib
import subprocess

import numpy as np
import pytest
from lammps import lammps

REPO = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("EXADEM_BUILD", REPO / "build"))
LMP = BUILD / "lmp"
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe"]


def _build_facts(lmp=LMP):
    """The LAMMPS release of a build (yyyymmdd) and its installed packages, from lmp -h."""
    import datetime
    text = subprocess.run([str(lmp), "-h"], capture_output=True, text=True, stdin=subprocess.DEVNULL).stdout
    day = text.split("Simulator - ", 1)[1].split("\n", 1)[0].split(" - ")[0].strip()
    release = int(datetime.datetime.strptime(day, "%d %b %Y").strftime("%Y%m%d"))
    packages = text.split("Installed packages:", 1)[1].strip().split("\n\n", 1)[0].split()
    return release, packages


LAMMPS_RELEASE, PACKAGES = _build_facts() if LMP.exists() else (0, [])
# LAMMPS 4 Feb 2025 refuses an out-of-range number in a data file itself, before the
# atom style sees it (29 Sep 2021 reads it as inf)
LAMMPS_RANGE_ERROR = "Floating point number 1e999 in input script or data file is out of range"
NUMBERS_CHECKED_BY_LAMMPS = LAMMPS_RELEASE >= 20250204

# A build of the package in another LAMMPS release, for the tests across releases
# (marked two_releases): scripts/test.sh names the default build for the pass on
# LAMMPS 4 Feb 2025.
OTHER_LMP = pathlib.Path(os.environ.get("EXADEM_OTHER_BUILD", "/nonexistent")) / "lmp"
OTHER_RELEASE = _build_facts(OTHER_LMP)[0] if OTHER_LMP.exists() else 0


def pytest_configure(config):
    config.addinivalue_line("markers", "kokkos: runs the /kk styles (needs the KOKKOS package)")
    config.addinivalue_line("markers", "two_releases: compares this build with one in another "
                            "LAMMPS release (EXADEM_OTHER_BUILD)")


def pytest_collection_modifyitems(config, items):
    """Without KOKKOS in the build (the LAMMPS 2025 one), the tests of the /kk styles are
    deselected, and without a build in another release (EXADEM_OTHER_BUILD) those across
    releases: counted as deselected in the summary (not as passed or skipped)."""
    absent = set()
    if "KOKKOS" not in PACKAGES:
        absent.add("kokkos")
    if OTHER_RELEASE in (0, LAMMPS_RELEASE):
        absent.add("two_releases")
    dropped = [item for item in items if any(item.get_closest_marker(m) for m in absent)]
    if dropped:
        config.hook.pytest_deselected(items=dropped)
        items[:] = [item for item in items if item not in dropped]


def new_lammps():
    return lammps(cmdargs=["-nocite", "-log", "none", "-screen", "none"])


@pytest.fixture
def lmp():
    instance = new_lammps()
    yield instance
    instance.close()


def commands(instance, text):
    """Run a block of LAMMPS input lines."""
    for line in text.strip().splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            instance.command(line)


def error_of(text):
    """The LAMMPS error message a block of input lines ends with, or None."""
    instance = new_lammps()
    try:
        commands(instance, text)
    except Exception as err:    # LAMMPS raises with its error message
        return str(err)
    finally:
        instance.close()
    return None


def run_lmp(script_text, workdir, nprocs=1, extra=(), lmp=LMP):
    """Run an input through the lmp binary (under mpirun when nprocs > 1)."""
    workdir = pathlib.Path(workdir)
    (workdir / "in.test").write_text(script_text)
    cmd = [str(lmp), "-nocite", "-in", "in.test", "-log", "log.lammps", "-screen", "none", *extra]
    if nprocs > 1:
        cmd = MPIRUN + ["-np", str(nprocs)] + cmd
    # The LAMMPS module initialised MPI in this process (singleton); its variables
    # must not leak into a new mpirun.
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
    res = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=600,
                         stdin=subprocess.DEVNULL, env=env)
    if res.returncode != 0:
        log = (workdir / "log.lammps").read_text() if (workdir / "log.lammps").exists() else ""
        raise RuntimeError(f"lmp failed ({res.returncode}):\n{res.stdout}\n{res.stderr}\n{log[-3000:]}")
    return (workdir / "log.lammps").read_text()


def lmp_error(text, workdir, nprocs=1, timeout=120, extra=(), lmp=LMP):
    """The error an input stops with, run by lmp (under mpirun when nprocs > 1) with the
    screen and the log in files, as on a batch queue. The first ERROR line must be in the
    output and, when all ranks raise it ("ERROR: ..."), in log.lammps too; an error of one
    rank ("ERROR on proc N: ...") reaches the output of every rank. A run that ends without
    an error, or hangs, fails. (The Python API's messages stop at 100 characters in this
    LAMMPS: the binary shows them whole.)"""
    workdir = pathlib.Path(workdir)
    (workdir / "in.bad").write_text(text)
    cmd = f"{lmp} -nocite -in in.bad -log log.lammps " + " ".join(extra)
    if nprocs > 1:
        cmd = " ".join(MPIRUN + ["-np", str(nprocs)]) + " " + cmd
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
    res = subprocess.run(cmd + " > out.txt 2>&1", shell=True, cwd=workdir, stdin=subprocess.DEVNULL,
                         env=env, timeout=timeout)
    out = (workdir / "out.txt").read_text(errors="replace")
    assert res.returncode != 0, f"the input ran without an error:\n{out[-2000:]}"
    log_path = workdir / "log.lammps"
    log = log_path.read_text(errors="replace") if log_path.exists() else ""
    lines = [l for l in out.splitlines() if l.startswith("ERROR")]
    assert lines, f"no ERROR line in the output:\n{out[-2000:]}"
    if lines[0].startswith("ERROR:"):
        assert lines[0] in log, f"the error is not in the log:\n{log[-2000:]}"
    return lines[0]


def read_dump(path):
    """Last frame of a 'dump custom ... id x y z ...' text dump, sorted by id."""
    lines = pathlib.Path(path).read_text().splitlines()
    start = max(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[start].split()[2:]
    data = np.array([[float(v) for v in l.split()] for l in lines[start + 1:]])
    data = data[np.argsort(data[:, cols.index("id")])]
    return {c: data[:, k] for k, c in enumerate(cols)}


STATE = ("xu", "yu", "zu", "vx", "vy", "vz", "omegax", "omegay", "omegaz")


def max_diff(a, b, keys=STATE):
    """Largest difference between two read_dump() frames over the given columns."""
    return max(float(np.max(np.abs(a[k] - b[k]))) for k in keys)


def rotation(q):
    """Rotation matrix of a unit quaternion (w, x, y, z), body to space."""
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def atoms_array(instance, name, n=3):
    """Per-atom array of the local atoms as a numpy copy, indexed by atom id - 1."""
    nlocal = instance.extract_global("nlocal")
    ids = np.ctypeslib.as_array(instance.extract_atom("id"), shape=(nlocal,)).copy()
    ptr = instance.extract_atom(name)
    if n == 1:
        vals = np.ctypeslib.as_array(ptr, shape=(nlocal,)).copy()
    else:
        vals = np.array([[ptr[i][k] for k in range(n)] for i in range(nlocal)])
    out = np.empty_like(vals)
    out[ids - 1] = vals
    return out


# Measured figures that tests report beside pass/fail (printed after the run).
REPORTS = []


def report(line):
    REPORTS.append(line)


def pytest_terminal_summary(terminalreporter):
    if REPORTS:
        terminalreporter.section("exadem measurements")
        for line in REPORTS:
            terminalreporter.write_line(line)
