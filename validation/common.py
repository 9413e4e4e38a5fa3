# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Shared machinery of the validation cases: the two codes, dumps, comparisons, markdown."""
import dataclasses
import math
import os
import pathlib
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent


def exadem_lmp():
    """The LAMMPS binary with PKG-EXADEM: $EXADEM_BUILD/lmp, default <repo>/build/lmp."""
    build = pathlib.Path(os.environ.get("EXADEM_BUILD", REPO / "build"))
    lmp = build / "lmp"
    if not lmp.is_file():
        raise RuntimeError(f"LAMMPS with PKG-EXADEM not found at {lmp} (set EXADEM_BUILD)")
    return lmp


def liggghts_bin():
    """The LIGGGHTS binary: $LIGGGHTS, else `liggghts` on the PATH."""
    exe = os.environ.get("LIGGGHTS") or shutil.which("liggghts")
    if not exe or not pathlib.Path(exe).is_file():
        raise RuntimeError("LIGGGHTS not found: install the Debian package liggghts "
                           "(binary /usr/bin/liggghts) or set LIGGGHTS to its binary")
    return pathlib.Path(exe)


def _clean_env():
    # An MPI singleton of a calling process (the LAMMPS Python module in pytest) must not
    # leak into the codes started here.
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
    env.setdefault("OMP_NUM_THREADS", "1")
    return env


def run_code(code, script, workdir, timeout=300):
    """Run an input script (text) in workdir with 'exadem' (lmp) or 'liggghts'."""
    workdir = pathlib.Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "in.run").write_text(script)
    if code == "exadem":
        cmd = [str(exadem_lmp()), "-nocite", "-in", "in.run", "-log", "log.run", "-screen", "none"]
    elif code == "liggghts":
        # (LIGGGHTS 3.8 reading an STL mesh writes to the screen unchecked: with -screen
        # none it crashes)
        cmd = [str(liggghts_bin()), "-in", "in.run", "-log", "log.run", "-screen", "screen.run"]
    else:
        raise ValueError(code)
    res = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout,
                         stdin=subprocess.DEVNULL, env=_clean_env())
    log = (workdir / "log.run").read_text() if (workdir / "log.run").exists() else ""
    # an error message in the log fails the run as well as the exit status
    if res.returncode != 0 or "ERROR" in log:
        raise RuntimeError(f"{code} failed in {workdir} ({res.returncode}):\n"
                           f"{res.stdout[-2000:]}\n{res.stderr[-2000:]}\n{log[-3000:]}")
    return log


def run_many(jobs, workers=None):
    """Run (code, script, workdir) jobs, two at a time by default (they are serial codes)."""
    workers = workers or min(2, os.cpu_count() or 1)
    with ThreadPoolExecutor(max_workers=workers) as pool:
        futures = [pool.submit(run_code, *job) for job in jobs]
        return [f.result() for f in futures]


def read_dump_frames(path):
    """All frames of a text 'dump custom' (same columns each frame, every atom each frame).

    Returns (steps, {column: array[frame, atom]}) with atoms sorted by id.
    """
    lines = pathlib.Path(path).read_text().splitlines()
    steps, frames, cols = [], [], None
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            steps.append(int(lines[i + 1]))
            n = int(lines[i + 3])
            j = i + 4
            while not lines[j].startswith("ITEM: ATOMS"):
                j += 1
            cols = lines[j].split()[2:]
            rows = np.array([[float(v) for v in l.split()] for l in lines[j + 1:j + 1 + n]])
            frames.append(rows[np.argsort(rows[:, cols.index("id")])])
            i = j + 1 + n
        else:
            i += 1
    data = np.array(frames)
    return np.array(steps), {c: data[:, :, k] for k, c in enumerate(cols)}


@dataclasses.dataclass(frozen=True)
class SphereLaw:
    """Slightly polydisperse glass spheres and the linear spring-dashpot law both codes
    run (the cases derive their parameters from it): normal dashpot -m_eff G v_n with G
    set by the restitution e of two spheres of the mean diameter, no tangential dashpot."""
    d: float = 4.0e-3          # mean diameter (m)
    spread: float = 0.10       # diameters uniform in d (1 - spread, 1 + spread)
    rho: float = 2500.0        # density (kg/m^3), glass
    kn: float = 2000.0         # normal stiffness (N/m)
    kt_over_kn: float = 2.0 / 7.0
    e: float = 0.5             # sets G: the restitution of two spheres of diameter d
    g: float = 9.81
    tc_div: int = 30           # dt = t_c / tc_div, t_c of the two lightest spheres

    @property
    def kt(self):
        return self.kn * self.kt_over_kn

    def mass(self, diam):
        return self.rho * math.pi / 6.0 * diam ** 3

    @property
    def m(self):
        return self.mass(self.d)

    def gamman_for(self, e):
        """G (1/s) of the dashpot -m_eff G v_n that gives e for two spheres of diameter d."""
        l = math.log(e)
        zeta = -l / math.sqrt(math.pi ** 2 + l * l)
        return 2.0 * zeta * math.sqrt(self.kn / (self.m / 2.0))

    @property
    def gamman(self):
        return self.gamman_for(self.e)

    @property
    def e_shift(self):
        """The largest change of a collision's restitution between the two codes' dashpots
        (LIGGGHTS's acts for whole steps at the ends of a contact): (1 + e) G dt."""
        return (1.0 + self.e) * self.gamman * self.dt

    template_suffix = ""       # the input templates in.<code><suffix> of this law

    def law_values(self):
        """The law's placeholders of the input templates."""
        return dict(kn=repr(self.kn), kt=repr(self.kt), gamman=repr(self.gamman))

    def tc(self, meff):
        w0 = math.sqrt(self.kn / meff)
        return math.pi / (w0 * math.sqrt(1.0 - (self.gamman / (2.0 * w0)) ** 2))

    @property
    def dt(self):
        return self.tc(self.mass(self.d * (1 - self.spread)) / 2.0) / self.tc_div

    @property
    def mean_volume(self):
        """Mean sphere volume of the diameter distribution (uniform in diameter)."""
        a, b = 1 - self.spread, 1 + self.spread
        return math.pi / 6.0 * self.d ** 3 * (b ** 4 - a ** 4) / (4 * (b - a))

    def table_rows(self, n, what="spheres"):
        """The report's parameter rows for the spheres (n of them) and the law."""
        return [(what, f"{n}, diameter {self.d:g} m (uniform +-{self.spread:.0%}), density "
                       f"{self.rho:g} kg/m^3"),
                ("kn, kt", f"{self.kn:g}, {self.kt:g} N/m ({self.kt_over_kn:.4g} kn)"),
                ("normal damping G", f"{self.gamman:.6g} 1/s (e = {self.e:g} for two spheres of "
                                     "diameter d)"),
                ("tangential damping", "none"),
                ("timestep", f"{self.dt:.4g} s = t_c/{self.tc_div} of the two lightest spheres")]


def case_head(title, text, elapsed, parameters):
    """A case's report section up to its tolerances: title, description, run time and the
    parameter table; the lines to continue."""
    return [f"## {title}", "", text, "", f"Run time {elapsed:.0f} s.", "", "### Parameters", "",
            md_table(["parameter", "value"], parameters), "", "### Tolerances", ""]


@dataclasses.dataclass
class Check:
    """One quantitative comparison: |value - reference| <= tol (absolute, in the units shown)."""
    test: str
    what: str
    value: float
    reference: float
    tol: float
    label: str = ""        # e.g. "ExaDEM vs analytic"
    where: str = ""        # e.g. the timestep and the impact it is the worst of
    at_least: bool = False  # one-sided: value >= reference - tol

    @property
    def ratio(self):
        if self.at_least:
            if self.tol > 0:
                return max(-self.error, 0.0) / self.tol
            return 0.0 if self.error >= 0 else math.inf
        return abs(self.error) / self.tol if self.tol > 0 else math.inf

    @property
    def error(self):
        return self.value - self.reference

    @property
    def passed(self):
        if self.at_least:
            return bool(np.isfinite(self.value) and self.error >= -self.tol)
        return bool(np.isfinite(self.value) and abs(self.error) <= self.tol)


@dataclasses.dataclass
class CaseResult:
    name: str
    markdown: str                       # the case's section of the report
    checks: list
    figures: list = dataclasses.field(default_factory=list)

    @property
    def failures(self):
        return [c for c in self.checks if not c.passed]


def fmt(x, digits=5):
    if x is None or (isinstance(x, float) and not np.isfinite(x)):
        return "-"
    if isinstance(x, (int, np.integer)):
        return str(x)
    return f"{x:.{digits}g}"


def md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(fmt(v) if not isinstance(v, str) else v for v in r) + " |" for r in rows]
    return "\n".join(out)


def checks_table(checks):
    rows = [(c.label, c.what, c.where, fmt(c.value, 6),
             (">= " if c.at_least else "") + fmt(c.reference, 6), f"{c.error:+.3g}",
             f"{c.tol:.3g}", f"{c.ratio:.2f}", "pass" if c.passed else "**FAIL**") for c in checks]
    return md_table(["comparison", "quantity", "where (worst case)", "value", "reference",
                     "difference", "tolerance", "\\|diff\\|/tol", "result"], rows)


def python_info():
    return f"Python {sys.version.split()[0]}, numpy {np.__version__}"
