# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Speed against accuracy of pair_style exadem/sphere: what the timestep, the neighbor skin
and a softer normal stiffness cost in accuracy, and what they save in run time.

    cd python && /usr/bin/python3 -m exadem.speed_accuracy [--quick] [--out DIR]
        [--scenes impact hertz polyhedra packet drum polydrum polybed] [--lmp PATH]
        [--keep DIR] [--knobs KNOB ...]

(or python3 python/exadem/speed_accuracy.py ...). LAMMPS with PKG-EXADEM: --lmp, else
$EXADEM_BUILD/lmp, else <repo>/build/lmp. The runs are serial, one at a time.

Knobs. A setting is (N, skin, f): timestep dt = t_c / N, where t_c is the shortest
collision time of the scene's pair law (lightest pair, as the pair style prints it);
neighbor skin in mean particle diameters (neigh_modify every 1 delay 0 check yes, so the
skin sets the cost only: no contact is missed); normal and tangential stiffness divided by
f (kn / f, kt / f; the damping follows so that the restitution stays), so t_c grows by
sqrt(f) and dt with it: sqrt(f) fewer steps per unit of physical time.

Scenes and errors:
  impact  single normal impacts without gravity, linear spring-dashpot with the normal
          dashpot -m_eff G v_n (gamman G), mu 0: a sphere on fix exadem/wall/plane
          (m_eff = m) and two equal spheres (m_eff = m / 2), each at 8 phases of the
          contact's start within a step. Against the analytic solution
          t_c = pi / sqrt(kn/m_eff - (G/2)^2), e = exp(-G t_c / 2)
          = exp(-pi zeta / sqrt(1 - zeta^2)), zeta = G / (2 sqrt(kn/m_eff)):
          relative restitution error and contact-time error (largest over the phases).
          The contact time is read off the free flights before and after the contact
          (exact in velocity Verlet), so it is not rounded to whole steps.
          tc_err_vs_full: the contact time against the full-stiffness material's, the
          error a softer kn makes on purpose.
  hertz   the same impacts with Hertz-Mindlin (pair_coeff ... hertz E .. nu .. restitution
          .., the wall of the same material): t_c is that of the impact speed (the
          pair style's report, impact_velocity), the softening divides E by f, which
          lengthens t_c by f^(2/5). Against Hertz's impact with the Tsuji dashpot
          (exadem.hertz: restitution e at every speed, the contact time from the
          dimensionless impact).
  polyhedra  a cube and an octahedron landing on a plane wall face, edge and corner
          first (exadem.polyhedron_impacts), 8 phases each, mu 0, gamman: n vertex
          balls in parallel (4/3 face, 2 edge, 1 corner), against the oscillator
          m x'' = -n kn x - n m G x'; dt = t_c / N with t_c one ball's.
  packet  an undamped multi-contact scene: 64 spheres (diameters 0.9..1.1) in a periodic
          box, mu 0, damp 0, random velocities; relative drift of the total energy
          (kinetic + rotational + pair energy, thermo_modify norm no) over a fixed
          physical time (the mean over the last 10% of the run against the start,
          where no two spheres touch), rms over several packets (one packet's drift is
          a random walk at fine timesteps).
  drum    the sphere drum of examples/drum_spheres scaled down (R/d = 12.5, a periodic
          slice of 5 d, 1024 beads, Froude 0.15: at 0.03 this small drum avalanches
          intermittently, its angle swinging by +-4.5 deg): one bed is settled and turned
          into the steady regime at (N = 20, full kn), then each setting continues it for
          a short adaptation and a steady window; error = |dynamic angle of repose - that
          of the finest setting (t_c/100, full kn)|, measured with exadem.drum, with the
          standard error of the mean from 5 block means (the snapshots are correlated).
          Also: the largest overlap, and how far the bed turns with the drum.
  polydrum, polybed  bulk scenes of polyhedra (exadem.polyhedron_bulk): an octahedra
          drum (angle of repose, flowing-layer depth, torque) and a poured bed (packing
          fraction, coordination), swept over dt, the Minkowski radius, feature_margin
          and the shape resolution, and spheres of the same volume with and without
          rolling resistance; --knobs runs some knobs only, the others' rows kept from
          the polyhedron_bulk.csv already in --out (a full run of one of the two
          keeps the other's rows; the bed alone takes its tuned spheres from them).
Cost: particle-steps per second (atoms x steps / LAMMPS's "Loop time"), physical time
simulated per wall-clock second, and steps per collision time of the full-stiffness
material (t_c,full / dt = N / sqrt(f), machine independent).

Output in --out (default ./speed_accuracy): speed_accuracy.png (error against cost, one
panel per scene and error kind, points labelled by setting, the front of the settings no
other beats in both drawn as a line), speed_accuracy.csv (every measured value) and
speed_accuracy.md (the tables); polyhedra.png for the polyhedron landings;
polyhedron_bulk.png, .csv and .md for the bulk scenes of polyhedra (each set written when
its scenes ran). Timings depend on the machine; the tables say which.
"""
import argparse
import csv
import math
import os
import pathlib
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time
import dataclasses
from dataclasses import dataclass

import numpy as np

if __package__ in (None, ""):          # run as a script: make `exadem` importable
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
    from exadem import drum as drumlib
    from exadem import hertz
    from exadem import polyhedron_impacts
    from exadem import polyhedron_bulk
else:
    from . import drum as drumlib
    from . import hertz
    from . import polyhedron_impacts
    from . import polyhedron_bulk

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parents[1]

__all__ = ["Setting", "find_lmp", "run_lmp", "parse_log", "impact_theory", "run_impacts",
           "run_packet", "DrumScene", "prepare_drum", "run_drum", "sweep", "front",
           "write_tables", "plot", "main"]


# ---------------------------------------------------------------------------------------
# running LAMMPS

def find_lmp(path=None):
    """The LAMMPS binary: path, else $EXADEM_BUILD/lmp, else <repo>/build/lmp."""
    lmp = pathlib.Path(path) if path else \
        pathlib.Path(os.environ.get("EXADEM_BUILD", REPO / "build")) / "lmp"
    if not lmp.is_file():
        raise FileNotFoundError(f"LAMMPS with PKG-EXADEM not found at {lmp} "
                                f"(set EXADEM_BUILD to the directory holding lmp)")
    return lmp


def run_lmp(lmp, script, workdir, timeout=900):
    """Run an input script (text) in workdir; returns (log text, wall seconds)."""
    workdir = pathlib.Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "in.run").write_text(script)
    # one thread, and no MPI singleton variables of a calling process
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
    env["OMP_NUM_THREADS"] = "1"
    t0 = time.perf_counter()
    res = subprocess.run([str(lmp), "-nocite", "-in", "in.run", "-log", "log.run",
                          "-screen", "none"], cwd=workdir, capture_output=True, text=True,
                         timeout=timeout, stdin=subprocess.DEVNULL, env=env)
    wall = time.perf_counter() - t0
    log = (workdir / "log.run").read_text() if (workdir / "log.run").exists() else ""
    if res.returncode != 0 or "ERROR" in log:
        tail = "\n".join(l for l in log.splitlines()[-15:])
        raise RuntimeError(f"lmp failed in {workdir} (exit {res.returncode}):\n{tail}\n"
                           f"{res.stdout[-800:]}{res.stderr[-800:]}")
    return log, wall


_LOOP = re.compile(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def parse_log(log):
    """Sums over the runs of a log: loop time, steps, particle-steps; neighbor list builds,
    dangerous builds; the t_c/dt the pair style printed (first run)."""
    loops = [(float(a), int(s), int(n)) for a, _, s, n in _LOOP.findall(log)]
    builds = [int(x) for x in re.findall(r"Neighbor list builds = (\d+)", log)]
    danger = [int(x) for x in re.findall(r"Dangerous builds = (\d+)", log)]
    ratio = re.search(r"pair exadem/sphere: shortest collision time .*?timestep = t_c/(\S+):", log)
    return dict(loop=sum(l[0] for l in loops), steps=sum(l[1] for l in loops),
                particle_steps=sum(l[1] * l[2] for l in loops),
                builds=sum(builds), dangerous=sum(danger),
                printed_tc_over_dt=float(ratio.group(1)) if ratio else float("nan"))


# ---------------------------------------------------------------------------------------
# settings

@dataclass(frozen=True)
class Setting:
    n: float            # dt = t_c / n
    skin: float         # neighbor skin, in mean particle diameters
    f: float = 1.0      # kn and kt divided by f (Hertz-Mindlin: E divided by f)
    law: str = "linear"     # or "hertz"

    @property
    def softened(self):
        return "E" if self.law == "hertz" else "kn"

    @property
    def label(self):
        s = f"1/{self.n:g}"
        if self.f != 1:
            s += f" {self.softened}/{self.f:g}"
        return s

    @property
    def long_label(self):
        return f"dt=t_c/{self.n:g} skin={self.skin:g}d {self.softened}/{self.f:g}"

    @property
    def steps_per_tc_full(self):
        # t_c grows as f^(1/2) (linear) or f^(2/5) (Hertz: t_c ~ E*^(-2/5))
        return self.n / self.f ** (0.4 if self.law == "hertz" else 0.5)


def _zeta_of_restitution(e):
    l = math.log(e)
    return -l / math.sqrt(math.pi ** 2 + l * l)


def _tc(kn, meff, zeta):
    return math.pi / math.sqrt(kn / meff * (1.0 - zeta * zeta))


# ---------------------------------------------------------------------------------------
# scene 1a: single normal impacts

# lj units, d = 1, density 1 (m = pi/6); overlaps below 1% of d at these speeds (Hertz:
# 0.8 % for two spheres at 1)
IMPACT = dict(kn=1.0e4, e_wall=0.7, v_wall=1.0, v_pair=1.0, gap=0.02, phases=8)
HERTZ_IMPACT = dict(E=1.0e5, nu=0.3)


def impact_theory(kn, meff, G):
    """Linear spring-dashpot m_eff x'' = -kn x - m_eff G x': contact time and restitution."""
    tc = math.pi / math.sqrt(kn / meff - (G / 2.0) ** 2)
    return dict(tc=tc, e=math.exp(-G * tc / 2.0))


def _impact_law(f, law="linear"):
    """The impact scene's law with the stiffness divided by f: (m, the coefficient keywords
    of pair_coeff and the wall, theory(m_eff, R*, v) -> dict(tc, e)). The linear law's G is
    chosen for the restitution e_wall of a sphere on the wall, and scaled by 1/sqrt(f) to
    keep it; Hertz-Mindlin's restitution is e_wall by construction, at every f and speed."""
    m = math.pi / 6.0
    e = IMPACT["e_wall"]
    if law == "hertz":
        young, nu = HERTZ_IMPACT["E"] / f, HERTZ_IMPACT["nu"]
        estar = hertz.effective_modulus(young, nu)
        coeffs = f"hertz E {young!r} nu {nu!r} mu 0.0 restitution {e!r}"
        return m, coeffs, lambda meff, reff, v: hertz.normal_impact(estar, reff, meff, v, e)
    kn = IMPACT["kn"] / f
    G = 2.0 * _zeta_of_restitution(e) * math.sqrt(kn / m)
    coeffs = f"kn {kn!r} kt {2.0 / 7.0 * kn!r} mu 0.0 gamman {G!r}"
    return m, coeffs, lambda meff, reff, v: impact_theory(kn, meff, G)


def impact_script(s):
    m, coeffs, theory = _impact_law(s.f, s.law)
    P = IMPACT
    # dt from the shortest collision time the pair style sees: two spheres, m_eff = m/2
    tc_pair = theory(m / 2, 0.25, P["v_pair"])["tc"]
    tc_wall = theory(m, 0.5, P["v_wall"])["tc"]
    dt = tc_pair / s.n
    nph = P["phases"]
    # the flight before contact a whole number of steps, so that impact k starts its
    # contact a fraction (k + 1/2)/nph into a step at every setting
    gap = {v: round(P["gap"] / (v * dt)) * v * dt for v in (P["v_wall"], P["v_pair"])}
    lines, vel = [], []
    # wall impacts: sphere k starts its contact a fraction k/nph of a step later
    for k in range(nph):
        z = 0.5 + gap[P["v_wall"]] + ((k + 0.5) / nph) * P["v_wall"] * dt
        lines.append(f"create_atoms 1 single {3.0 * k!r} 0 {z!r} units box")
        vel.append(f"set atom {k + 1} vz {-P['v_wall']!r}")
    # two-sphere impacts at z = 3, approaching at v_pair
    for k in range(nph):
        g = gap[P["v_pair"]] + ((k + 0.5) / nph) * P["v_pair"] * dt
        xa, xb = 3.0 * k - 0.5 - g / 2, 3.0 * k + 0.5 + g / 2
        i = nph + 2 * k + 1
        lines.append(f"create_atoms 1 single {xa!r} 0 3.0 units box")
        lines.append(f"create_atoms 1 single {xb!r} 0 3.0 units box")
        vel.append(f"set atom {i} vx {P['v_pair'] / 2!r}")
        vel.append(f"set atom {i + 1} vx {-P['v_pair'] / 2!r}")
    t_end = (max(gap.values()) + dt) / min(P["v_wall"], P["v_pair"]) + 1.6 * max(tc_wall, tc_pair)
    steps = int(math.ceil(t_end / dt)) + 5
    nl = "\n"
    script = f"""# single normal impacts: {nph} on the wall, {nph} two-sphere; {s.long_label}
units           lj
atom_style      sphere
atom_modify     map array
boundary        f f f
comm_modify     vel yes
region          box block -2 {3 * nph + 2} -2 2 -1 5 units box
create_box      1 box
{nl.join(lines)}
set             type 1 diameter 1.0
set             type 1 density 1.0
{nl.join(vel)}
group           onwall id 1:{nph}
neighbor        {s.skin!r} bin
neigh_modify    every 1 delay 0 check yes
pair_style      exadem/sphere impact_velocity {P["v_pair"]!r}
pair_coeff      * * {coeffs}
fix             wall onwall exadem/wall/plane point 0 0 0 normal 0 0 1 {coeffs}
fix             nve all nve/sphere
timestep        {dt!r}
thermo          {steps}
run             {steps}
write_dump      all custom final.txt id x y z vx vy vz modify sort id format float %.17g
"""
    return script, dict(dt=dt, steps=steps, m=m, theory=theory, gap=gap, tc_wall=tc_wall, tc_pair=tc_pair)


def _read_final(path):
    lines = pathlib.Path(path).read_text().splitlines()
    k = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[k].split()[2:]
    data = np.array([[float(v) for v in l.split()] for l in lines[k + 1:]])
    data = data[np.argsort(data[:, 0])]
    return {c: data[:, j] for j, c in enumerate(cols)}


def run_impacts(lmp, s, workdir):
    """Both impact kinds at one setting: two result rows (wall, pair)."""
    script, p = impact_script(s)
    log, wall = run_lmp(lmp, script, workdir)
    info = parse_log(log)
    a = _read_final(pathlib.Path(workdir) / "final.txt")
    T = p["steps"] * p["dt"]
    nph, P = IMPACT["phases"], IMPACT
    m = p["m"]
    theory_full = _impact_law(1.0, s.law)[2]
    rows = []
    for kind in ("wall", "pair"):
        meff, reff, v = (m, 0.5, P["v_wall"]) if kind == "wall" else (m / 2, 0.25, P["v_pair"])
        th = p["theory"](meff, reff, v)
        th_full = theory_full(meff, reff, v)
        e, tc = [], []
        for k in range(nph):
            if kind == "wall":
                v_in = P["v_wall"]
                gap0 = p["gap"][v_in] + ((k + 0.5) / nph) * v_in * p["dt"]
                gap, v_out = a["z"][k] - 0.5, a["vz"][k]
            else:
                i, j = nph + 2 * k, nph + 2 * k + 1
                v_in = P["v_pair"]
                gap0 = p["gap"][v_in] + ((k + 0.5) / nph) * v_in * p["dt"]
                gap, v_out = a["x"][j] - a["x"][i] - 1.0, a["vx"][j] - a["vx"][i]
            if not (gap > 0 and v_out > 0):
                raise RuntimeError(f"{workdir}: impact {kind} {k} has not ended at the end of the run")
            # both flights are free: the contact began at gap0 / v_in, ended at T - gap / v_out
            e.append(v_out / v_in)
            tc.append(T - gap / v_out - gap0 / v_in)
        e, tc = np.array(e), np.array(tc)
        e_err = (e - th["e"]) / th["e"]
        tc_err = (tc - th["tc"]) / th["tc"]
        worst = lambda x: float(x[np.argmax(np.abs(x))])
        rows.append(dict(
            scene=f"{'hertz' if s.law == 'hertz' else 'impact'}/{kind}", setting=s.label, long_setting=s.long_label, n=s.n,
            skin_d=s.skin, kn_factor=s.f, dt=p["dt"], steps_per_tc_full=s.steps_per_tc_full,
            tc_over_dt_own=th["tc"] / p["dt"], printed_tc_over_dt=info["printed_tc_over_dt"],
            e_theory=th["e"], e_mean=float(e.mean()), e_err=worst(e_err),
            e_err_mean=float(e_err.mean()), tc_theory=th["tc"], tc_mean=float(tc.mean()),
            tc_err=worst(tc_err), tc_err_mean=float(tc_err.mean()),
            tc_err_vs_full=worst((tc - th_full["tc"]) / th_full["tc"]),
            atoms=3 * nph, steps=info["steps"], loop_s=info["loop"], wall_s=wall))
    return rows


# ---------------------------------------------------------------------------------------
# scene 1b: an undamped packet of spheres, energy drift

PACKET = dict(kn=1.0e4, cells=4, spacing=1.2, dmin=0.9, dmax=1.1, temp=1.0, time=20.0,
              samples=200, seed=4711, replicas=4)


def packet_script(s, time_total, replicas):
    """One input running the packet `replicas` times (different diameters and velocities),
    separated by `clear`: one LAMMPS start-up for all."""
    P = PACKET
    kn = P["kn"] / s.f
    m_min = math.pi / 6.0 * P["dmin"] ** 3           # density 1
    dt = _tc(kn, m_min / 2, 0.0) / s.n                # the lightest possible pair
    steps = int(round(time_total / dt))
    every = max(1, steps // P["samples"])
    steps = every * (steps // every)
    L = P["cells"] * P["spacing"]
    blocks = []
    for r in range(replicas):
        seed = P["seed"] + 100 * r
        blocks.append(f"""# undamped packet {r + 1} of {replicas}: {P['cells'] ** 3} spheres, periodic, mu 0, damp 0; {s.long_label}
clear
units           lj
atom_style      sphere
atom_modify     map array
boundary        p p p
comm_modify     vel yes
lattice         sc {P['spacing']!r} origin 0.5 0.5 0.5
region          box block 0 {L!r} 0 {L!r} 0 {L!r} units box
create_box      1 box
create_atoms    1 box
variable        d atom {P['dmin']!r}+{P['dmax'] - P['dmin']!r}*random(0,1,{seed})
set             type 1 diameter v_d
set             type 1 density 1.0
velocity        all create {P['temp']!r} {seed + 1} mom yes rot no dist gaussian
neighbor        {s.skin!r} bin
neigh_modify    every 1 delay 0 check yes
pair_style      exadem/sphere
pair_coeff      * * kn {kn!r} kt {2.0 / 7.0 * kn!r} mu 0.0 damp 0.0
fix             nve all nve/sphere
timestep        {dt!r}
compute         rot all erotate/sphere
variable        etot equal ke+c_rot+pe
thermo_style    custom step time ke c_rot pe v_etot
thermo_modify   norm no format float %.16g
thermo          {every}
run             {steps}
""")
    return "\n".join(blocks), dict(dt=dt, steps=steps, every=every)


def _thermo_blocks(log, first="Step"):
    """The numeric rows of each thermo block of a log: a list of 2-d arrays."""
    blocks, rows, on = [], [], False
    for line in log.splitlines():
        w = line.split()
        if w and w[0] == first:
            on, rows = True, []
            continue
        if on:
            try:
                rows.append([float(x) for x in w])
                continue
            except ValueError:
                pass
            on = False
            blocks.append(np.array(rows))
    if on:
        blocks.append(np.array(rows))
    return blocks


def _thermo_table(log, first="Step"):
    """All thermo rows of a log in one 2-d array."""
    b = [x for x in _thermo_blocks(log, first) if x.size]
    return np.vstack(b) if b else np.zeros((0, 0))


def run_packet(lmp, s, workdir, time_total=None, replicas=None):
    """Relative energy drift of the packet at one setting, over `replicas` packets: each
    one's drift is (mean E over the last 10% of the run - E(0)) / E(0); the row has their
    rms (drift_rms), mean (drift) and the largest |E - E(0)| / E(0) met (fluct)."""
    time_total = time_total or PACKET["time"]
    replicas = replicas or PACKET["replicas"]
    script, p = packet_script(s, time_total, replicas)
    log, wall = run_lmp(lmp, script, workdir)
    info = parse_log(log)
    drifts, flucts = [], []
    for th in _thermo_blocks(log):
        E = th[:, 5]
        E0 = E[0]
        tail = E[-max(2, len(E) // 10):]
        drifts.append((float(tail.mean()) - E0) / E0)
        flucts.append(float(np.max(np.abs(E - E0))) / E0)
    if len(drifts) != replicas:
        raise RuntimeError(f"{workdir}: {len(drifts)} thermo blocks for {replicas} packets")
    d = np.array(drifts)
    return [dict(scene="packet", setting=s.label, long_setting=s.long_label, n=s.n,
                 skin_d=s.skin, kn_factor=s.f, dt=p["dt"],
                 steps_per_tc_full=s.steps_per_tc_full,
                 printed_tc_over_dt=info["printed_tc_over_dt"], sim_time=time_total,
                 replicas=replicas, drift=float(d.mean()),
                 drift_rms=float(np.sqrt(np.mean(d * d))), fluct=max(flucts),
                 atoms=PACKET["cells"] ** 3, steps=info["steps"] // replicas,
                 loop_s=info["loop"] / replicas, wall_s=wall,
                 particle_steps_per_s=info["particle_steps"] / info["loop"],
                 phys_per_wall=time_total * replicas / info["loop"])]


# ---------------------------------------------------------------------------------------
# scene 2: the sphere drum, scaled down

@dataclass
class DrumScene:
    """examples/drum_spheres scaled down: SI units, beads 1.8..2.2 mm of 2500 kg/m^3,
    kn 400 N/m, kt 2/7 kn, restitution 0.7, mu 0.5 (0.8 on the drum)."""
    R: float = 0.025           # drum radius (m): R/d = 12.5
    slice: float = 0.010       # periodic slice along the axis (m): 5 d
    fill: float = 0.9          # beads are created on a loose lattice within fill * R
    lattice: float = 0.0025
    froude: float = 0.15       # 0.03 avalanches intermittently in this small drum
    kn: float = 400.0
    e: float = 0.7
    settle: float = 0.25       # s, drum at rest (preparation)
    spinup: float = 1.0        # s, turning, into the steady regime (preparation)
    prep_n: float = 20         # preparation at t_c/prep_n, full kn
    adapt: float = 0.1         # s, each setting, before its window
    window: float = 1.0        # s, the steady window measured
    snapshots: int = 50        # snapshots over the window (plus its start)
    seed: int = 4711

    @property
    def omega(self):
        return math.sqrt(self.froude * 9.81 / self.R)

    def tc(self, f=1.0):
        """Shortest collision time: two 1.8 mm beads."""
        m = 2500.0 * math.pi / 6.0 * 0.0018 ** 3
        return _tc(self.kn / f, m / 2, _zeta_of_restitution(self.e))

    def law(self, f=1.0, mu=0.5):
        kn = self.kn / f
        return f"kn {kn!r} kt {2.0 / 7.0 * kn!r} mu {mu} restitution {self.e}"

    def header(self):
        return f"""units           si
atom_style      sphere
atom_modify     map array
boundary        f p f
newton          off
comm_modify     vel yes
"""

    def box(self):
        h = 1.04 * self.R
        return f"region          box block {-h!r} {h!r} 0 {self.slice!r} {-h!r} {h!r} units box"


_DRUM_THERMO = """compute         rot all erotate/sphere
compute         pairs all pair/local p5
if "$(version) >= 20250204" then "compute maxdn all reduce max c_pairs inputs local" &
  else "compute maxdn all reduce max c_pairs"
variable        ovmax equal (c_maxdn>0.0)*c_maxdn/0.002
thermo_style    custom step time ke c_rot f_drum[5] v_ovmax
thermo_modify   norm no
"""


def prepare_drum(lmp, scene, workdir):
    """Settle a bed in the drum at rest, turn the drum into the steady rolling regime;
    write the state to workdir/bed.data. Returns its path and the wall time."""
    dt = scene.tc() / scene.prep_n
    skin = 0.2 * 0.002
    script = f"""# drum preparation: settle {scene.settle} s, turn {scene.spinup} s at t_c/{scene.prep_n:g}
{scene.header()}
{scene.box()}
create_box      1 box
lattice         sc {scene.lattice!r} origin 0.5 0.5 0.5
region          fill cylinder y 0 0 {scene.fill * scene.R!r} INF INF side in units box
create_atoms    1 region fill
variable        diam atom 0.0018+0.0004*random(0,1,{scene.seed})
set             type 1 diameter v_diam
set             type 1 density 2500.0
variable        vx0 atom 0.05*(random(0,1,{scene.seed + 1})-0.5)
variable        vy0 atom 0.05*(random(0,1,{scene.seed + 2})-0.5)
variable        vz0 atom 0.05*(random(0,1,{scene.seed + 3})-0.5)
velocity        all set v_vx0 v_vy0 v_vz0
pair_style      exadem/sphere
pair_coeff      1 1 {scene.law()}
neighbor        {skin!r} bin
neigh_modify    every 1 delay 0 check yes
fix             integrate all nve/sphere
fix             gravity all gravity 9.81 vector 0 0 -1
fix             drum all exadem/wall/cylinder axis y center 0 0 0 radius {scene.R!r} {scene.law(mu=0.8)}
timestep        {dt!r}
{_DRUM_THERMO}
thermo          {int(0.05 / dt)}
run             {int(round(scene.settle / dt))}
unfix           drum
fix             drum all exadem/wall/cylinder axis y center 0 0 0 radius {scene.R!r} omega {scene.omega!r} {scene.law(mu=0.8)}
run             {int(round(scene.spinup / dt))}
write_data      bed.data nocoeff
"""
    log, wall = run_lmp(lmp, script, workdir)
    return pathlib.Path(workdir) / "bed.data", wall


def _bed_follow(snaps, scene, d=0.002):
    """How far the bed turns with the drum: the mean over the snapshots of v_t / (omega rho)
    of the beads 0.5 to 1.5 d in from the mantle in the lower half of the drum (v_t the
    velocity along the drum's motion, rho the distance from the axis); 1: no slip."""
    vals = []
    for sn in snaps:
        x, v, r = sn.positions(), sn.velocities(), sn.radii()
        u, w = x[:, 0], x[:, 2]
        rho = np.hypot(u, w)
        gap = scene.R - r - rho
        sel = (w < -0.5 * scene.R) & (gap > 0.5 * d) & (gap < 1.5 * d)
        if sel.any():
            # omega about +y moves a point (u, w) along (w, -u) / rho
            vt = (v[sel, 0] * w[sel] - v[sel, 2] * u[sel]) / rho[sel]
            vals.append(float(np.mean(vt / (scene.omega * rho[sel]))))
    return float(np.mean(vals)) if vals else float("nan")


def run_drum(lmp, scene, s, bed, workdir, keep_dump=False):
    """Continue the prepared bed at setting s: adaptation, then the measured window."""
    dt = scene.tc(s.f) / s.n
    n_adapt = int(round(scene.adapt / dt))
    every = max(1, int(round(scene.window / scene.snapshots / dt)))
    n_win = every * scene.snapshots
    script = f"""# drum at {s.long_label}: {scene.adapt} s adaptation, {scene.window} s window
{scene.header()}
read_data       {pathlib.Path(bed).resolve()}
pair_style      exadem/sphere
pair_coeff      1 1 {scene.law(s.f)}
neighbor        {s.skin * 0.002!r} bin
neigh_modify    every 1 delay 0 check yes
fix             integrate all nve/sphere
fix             gravity all gravity 9.81 vector 0 0 -1
fix             drum all exadem/wall/cylinder axis y center 0 0 0 radius {scene.R!r} omega {scene.omega!r} {scene.law(s.f, mu=0.8)}
timestep        {dt!r}
{_DRUM_THERMO}
thermo          {max(1, every // 2)}
run             {n_adapt}
reset_timestep  0
dump            snap all custom {every} drum.dump id type radius x y z vx vy vz
run             {n_win}
"""
    log, wall = run_lmp(lmp, script, workdir)
    info = parse_log(log)
    dump = pathlib.Path(workdir) / "drum.dump"
    snaps = drumlib.read_dump(dump)
    frame = drumlib.DrumFrame(axis="y", gravity="-z")
    table = drumlib.measure_run(snaps, frame, dt=dt, radius=scene.R)
    mean, std, count = drumlib.steady_stats(table, 0.0)
    # the snapshots are correlated (avalanches): the error of the mean from 5 block means
    a = np.array([r["angle"] for r in table if np.isfinite(r["angle"])])
    blocks = [b.mean() for b in np.array_split(a, 5) if b.size]
    sem = float(np.std(blocks, ddof=1) / math.sqrt(len(blocks))) if len(blocks) > 1 else float("nan")
    follow = _bed_follow(snaps, scene)
    th = _thermo_table(log)
    if not keep_dump:
        dump.unlink()
    return dict(scene="drum", setting=s.label if s.skin == SKIN else f"{s.label} skin {s.skin:g}",
                long_setting=s.long_label, n=s.n, skin_d=s.skin, kn_factor=s.f, dt=dt,
                steps_per_tc_full=s.steps_per_tc_full,
                printed_tc_over_dt=info["printed_tc_over_dt"], sim_time=scene.adapt + n_win * dt,
                angle=mean, angle_std=std, angle_sem=sem, snapshots=count, bed_follow=follow,
                ovmax=float(np.max(th[:, 5])) if th.size else float("nan"),
                atoms=snaps[0].natoms, steps=info["steps"], loop_s=info["loop"], wall_s=wall,
                particle_steps_per_s=info["particle_steps"] / info["loop"],
                phys_per_wall=(n_adapt + n_win) * dt / info["loop"],
                neigh_builds=info["builds"], dangerous=info["dangerous"])


# ---------------------------------------------------------------------------------------
# the sweeps

SKIN = 0.2        # default skin, in diameters
SCENES = ["impact", "hertz", "polyhedra", "packet", "drum", "polydrum", "polybed"]


def _impact_settings(quick):
    ns = (5, 10, 20, 50, 100)
    out = [Setting(n, SKIN) for n in ns]
    out += [Setting(20, SKIN, f) for f in (10, 100)]
    return out


def _hertz_settings(quick):
    return [dataclasses.replace(s, law="hertz") for s in _impact_settings(quick)]


def _packet_settings(quick):
    ns = (5, 10, 20, 50) if quick else (5, 10, 20, 50, 100)
    out = [Setting(n, SKIN) for n in ns]
    out += [Setting(20, SKIN, f) for f in ((10,) if quick else (10, 100))]
    return out


def _drum_settings(quick):
    if quick:
        return [Setting(100, SKIN), Setting(50, SKIN), Setting(10, SKIN), Setting(20, SKIN, 10)]
    out = [Setting(n, SKIN) for n in (100, 50, 20, 10, 5)]
    out += [Setting(20, sk) for sk in (0.05, 0.1, 0.4)]
    out += [Setting(20, SKIN, f) for f in (10, 100)]
    return out


QUICK_DRUM = dict(settle=0.2, spinup=0.6, prep_n=10, adapt=0.05, window=0.3,
                  snapshots=15)


def sweep(lmp, scenes=("impact", "hertz", "polyhedra", "packet", "drum"), quick=False, workroot=None,
          log=print, keep_dumps=False):
    """Run the sweep; returns (rows, info dict with run times and the drum reference)."""
    workroot = pathlib.Path(workroot)
    rows, info = [], dict(times={})
    for scene, settings in (("impact", _impact_settings), ("hertz", _hertz_settings)):
        if scene not in scenes:
            continue
        t0 = time.perf_counter()
        for s in settings(quick):
            r = run_impacts(lmp, s, workroot / scene / s.long_label.replace("/", "_"))
            rows += r
            log(f"{scene:7s} {s.long_label:32s} e err wall {r[0]['e_err']:+.2e} pair "
                f"{r[1]['e_err']:+.2e}; t_c err wall {r[0]['tc_err']:+.2e} pair {r[1]['tc_err']:+.2e}")
        info["times"][scene] = time.perf_counter() - t0
    if "polyhedra" in scenes:
        t0 = time.perf_counter()
        for s in polyhedron_impacts.settings(Setting, SKIN, quick):
            r = polyhedron_impacts.run(lmp, s, workroot / "polyhedra" / s.long_label.replace("/", "_"),
                                       run_lmp, parse_log, _read_final)
            rows += r
            log(f"polyhedra {s.long_label:30s} e err " + ", ".join(
                f"{x['scene'].split('/')[1]} {x['e_err']:+.1e}" for x in r))
        info["times"]["polyhedra"] = time.perf_counter() - t0
    if "packet" in scenes:
        t0 = time.perf_counter()
        T, nrep = (5.0, 3) if quick else (PACKET["time"], PACKET["replicas"])
        for s in _packet_settings(quick):
            r = run_packet(lmp, s, workroot / "packet" / s.long_label.replace("/", "_"), T, nrep)
            rows += r
            log(f"packet  {s.long_label:32s} drift rms {r[0]['drift_rms']:.2e} mean "
                f"{r[0]['drift']:+.2e} (max dev {r[0]['fluct']:.2e}), {r[0]['wall_s']:.1f} s")
        info["times"]["packet"] = time.perf_counter() - t0
    if "drum" in scenes:
        t0 = time.perf_counter()
        scene = DrumScene(**QUICK_DRUM) if quick else DrumScene()
        info["drum_scene"] = scene
        bed, wall = prepare_drum(lmp, scene, workroot / "drum" / "prep")
        info["drum_prep_wall"] = wall
        log(f"drum    bed prepared ({wall:.1f} s)")
        drows = []
        for s in _drum_settings(quick):
            r = run_drum(lmp, scene, s, bed, workroot / "drum" / s.long_label.replace("/", "_"),
                         keep_dumps)
            drows.append(r)
            log(f"drum    {s.long_label:32s} angle {r['angle']:.2f} +- {r['angle_std']:.2f} deg, "
                f"ovmax {r['ovmax']:.4f} d, {r['phys_per_wall']:.4f} s/s, "
                f"{r['particle_steps_per_s']:.3g} particle-steps/s, {r['wall_s']:.1f} s")
        ref = drows[0]            # the finest: t_c/100, full kn
        for r in drows:
            r["angle_ref"] = ref["angle"]
            r["angle_err"] = abs(r["angle"] - ref["angle"])
            # the statistical error of that difference (0 for the reference itself)
            r["angle_err_sem"] = 0.0 if r is ref else math.hypot(r["angle_sem"], ref["angle_sem"])
        rows += drows
        info["times"]["drum"] = time.perf_counter() - t0
    return rows, info


# ---------------------------------------------------------------------------------------
# the front, the tables, the plot

def front(points):
    """Indices of the points (cost, error) no other point beats in both (lower cost and
    lower error), sorted by cost."""
    idx = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    out, best = [], math.inf
    for i in idx:
        if points[i][1] < best:
            out.append(i)
            best = points[i][1]
    return out


COLUMNS = ["scene", "setting", "long_setting", "n", "skin_d", "kn_factor", "dt",
           "steps_per_tc_full", "tc_over_dt_own", "printed_tc_over_dt", "e_theory", "e_mean",
           "e_err", "e_err_mean", "tc_theory", "tc_mean", "tc_err", "tc_err_mean",
           "tc_err_vs_full", "balls", "spin", "sim_time", "replicas", "drift_rms", "drift", "fluct", "angle", "angle_std", "angle_sem", "snapshots",
           "angle_ref", "angle_err", "angle_err_sem", "bed_follow", "ovmax", "atoms", "steps", "loop_s", "wall_s",
           "particle_steps_per_s", "phys_per_wall", "neigh_builds", "dangerous"]


def _machine():
    cpu = ""
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{platform.node()}: {os.cpu_count()} cores {cpu}, 1 MPI rank, 1 thread"


def _fmt(v, spec):
    if v is None or v == "" or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return format(v, spec)


def _impact_rows(rows):
    return [f"| {r['scene']} | {r['setting']} | {r['steps_per_tc_full']:.3g} | "
            f"{r['e_theory']:.5f} | {r['e_err']:+.2e} | {r['tc_err']:+.2e} | "
            f"{r['tc_err_vs_full']:+.3g} |" for r in rows] + [""]


def write_csv(path, rows, columns):
    """The rows' values of the columns (empty where a row has none)."""
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=columns, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in columns})


def write_tables(rows, info, out, quick, machine_note=None):
    out = pathlib.Path(out)
    write_csv(out / "speed_accuracy.csv", rows, COLUMNS)
    md = [f"# Speed and accuracy of exadem/sphere and of polyhedra ({'quick' if quick else 'full'} sweep)", "",
          f"Machine: {machine_note or _machine()}. Timings from this machine only "
          f"(loop times from LAMMPS's `Loop time`; wall times include start-up).", ""]
    imp = [r for r in rows if r["scene"].startswith("impact")]
    if imp:
        md += ["## Single normal impacts (lj units, mu 0, gamman; worst of 8 phases)", "",
               "dt = t_c/N with t_c the pair's (shortest) collision time; kn/f: stiffness "
               "divided by f, G by sqrt(f) (same restitution). t_c err vs full: the "
               "contact time against the full-stiffness law.", "",
               "| scene | setting | steps per t_c,full | e theory | e err | t_c err | "
               "t_c err vs full |", "|---|---|---|---|---|---|---|"]
        md += _impact_rows(imp)
    hz = [r for r in rows if r["scene"].startswith("hertz")]
    if hz:
        md += ["## Single normal impacts with Hertz-Mindlin (lj units, E = "
               f"{HERTZ_IMPACT['E']:g}, nu = {HERTZ_IMPACT['nu']:g}, mu 0, restitution "
               f"{IMPACT['e_wall']:g} asked; worst of 8 phases)", "",
               "dt = t_c/N with t_c the Hertz collision time of two spheres at the impact "
               f"speed ({IMPACT['v_pair']:g}); E/f: the modulus divided by f (t_c grows by "
               "f^(2/5)). Theory: Hertz's impact with the Tsuji dashpot (exadem.hertz).", "",
               "| scene | setting | steps per t_c,full | e theory | e err | t_c err | "
               "t_c err vs full |", "|---|---|---|---|---|---|---|"]
        md += _impact_rows(hz)
    po = [r for r in rows if r["scene"].startswith("polyhedra")]
    if po:
        md += ["## Polyhedra landing on a plane wall (lj units, edge 1, Minkowski radius "
               f"{polyhedron_impacts.RADIUS:g}, mass 1, mu 0, gamman; worst of "
               f"{polyhedron_impacts.PHASES} phases)", "",
               "dt = t_c/N with t_c the collision time of one vertex ball; a face or an edge "
               "lands on n balls at once, whose collision time is shorter: t_c,n/dt says "
               "how many steps it has. Theory: n parallel spring-dashpots. spin: the largest "
               "angular velocity after the impact (0 by symmetry).", "",
               "| landing | setting | balls | t_c,n / dt | e theory | e err | t_c err | spin |",
               "|---|---|---|---|---|---|---|---|"]
        md += [f"| {r['scene'].split('/')[1]} | {r['setting']} | {r['balls']} | "
               f"{r['tc_over_dt_own']:.3g} | {r['e_theory']:.4f} | {r['e_err']:+.2e} | "
               f"{r['tc_err']:+.2e} | {r['spin']:.0e} |" for r in po] + [""]
    pk = [r for r in rows if r["scene"] == "packet"]
    if pk:
        md += [f"## Undamped packet (64 spheres, periodic, mu 0, damp 0, "
               f"{pk[0]['sim_time']:g} time units, {pk[0]['replicas']} packets per setting)", "",
               "Energy drift: (E at the end - E(0)) / E(0) per packet, rms and mean over the "
               "packets; max deviation: the largest |E - E(0)| / E(0) met.", "",
               "| setting | steps per t_c,full | steps | drift rms | drift mean | max deviation | "
               "loop per packet (s) | particle-steps/s |", "|---|---|---|---|---|---|---|---|"]
        for r in pk:
            md.append(f"| {r['setting']} | {r['steps_per_tc_full']:.3g} | {r['steps']} | "
                      f"{r['drift_rms']:.2e} | {r['drift']:+.2e} | {r['fluct']:.2e} | "
                      f"{r['loop_s']:.2f} | {r['particle_steps_per_s']:.3g} |")
        md.append("")
    dr = [r for r in rows if r["scene"] == "drum"]
    if dr:
        sc = info.get("drum_scene")
        md += [f"## Drum ({dr[0]['atoms']} beads, R = {sc.R * 1e3:g} mm, slice "
               f"{sc.slice * 1e3:g} mm, Froude {sc.froude:g}; window {sc.window:g} s after "
               f"{sc.adapt:g} s)", "",
               f"Reference: t_c/100, full kn (kn = {sc.kn:g} N/m, t_c = {sc.tc():.3e} s): "
               f"{dr[0]['angle']:.2f} deg, std {dr[0]['angle_std']:.2f} deg over "
               f"{dr[0]['snapshots']} snapshots, standard error of the mean "
               f"{dr[0]['angle_sem']:.2f} deg (5 blocks). Skin in bead diameters (2 mm); "
               f"default {SKIN:g} d. |dev|: |angle - reference| +- its standard error.", "",
               "bed follows: v_t / (omega rho) of the beads 0.5..1.5 d in from the mantle, "
               "lower half (1 = turning with the drum, no slip).", "",
               "| setting | skin (d) | dt (s) | angle (deg) | std | sem | abs dev from ref | "
               "bed follows | max overlap (d) | steps | loop (s) | particle-steps/s | "
               "sim s per wall s | neigh builds | dangerous |",
               "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in dr:
            md.append(f"| {r['setting']} | {r['skin_d']:g} | {r['dt']:.3e} | {r['angle']:.2f} | "
                      f"{r['angle_std']:.2f} | {r['angle_sem']:.2f} | {r['angle_err']:.2f} +- "
                      f"{r['angle_err_sem']:.2f} | {r['bed_follow']:.2f} | {r['ovmax']:.4f} | "
                      f"{r['steps']} | {r['loop_s']:.1f} | {r['particle_steps_per_s']:.3g} | "
                      f"{r['phys_per_wall']:.4f} | {r['neigh_builds']} | {r['dangerous']} |")
        md.append("")
    t = info.get("times", {})
    if t:
        md.append("Run times of the sweep: " + ", ".join(f"{k} {v:.1f} s" for k, v in t.items())
                  + f" (total {sum(t.values()):.1f} s).")
    (out / "speed_accuracy.md").write_text("\n".join(md) + "\n")


def _panel(ax, pts, xlabel, ylabel, title, logx=True, logy=True, cheap_is_high=False,
           draw_front=True, label_groups=None):
    """pts: [(x, y, label, marker group)]; draws the points, their labels (of the groups
    numbered in label_groups only, where groups share the settings; default all), the
    front."""
    groups = {}
    for x, y, lab, g in pts:
        groups.setdefault(g, []).append((x, y, lab))
    for k, (g, gp) in enumerate(groups.items()):
        ax.plot([p[0] for p in gp], [p[1] for p in gp], "os^vD"[k % 5], color=f"C{k}",
                label=g, ms=5, ls="none")
        # neighbouring points of a group get their labels on alternating sides
        offsets = ((4, 3), (4, -9), (-4, 3), (-4, -9))
        if label_groups is not None and k not in label_groups:
            continue
        for j, (x, y, lab) in enumerate(sorted(gp)):
            dx, dy = offsets[j % len(offsets)] if len(gp) > 2 else offsets[0]
            ax.annotate(lab, (x, y), textcoords="offset points", xytext=(dx, dy), fontsize=7,
                        ha="left" if dx > 0 else "right")
    # the front: cost is x (or 1/x when a higher x is cheaper)
    cost = [(1.0 / p[0] if cheap_is_high else p[0], p[1]) for p in pts]
    fr = front(cost) if draw_front else []
    if len(fr) > 1:
        ax.plot([pts[i][0] for i in fr], [pts[i][1] for i in fr], "-", color="0.5", lw=1,
                zorder=0, label="front")
    if logx:
        from matplotlib.ticker import NullFormatter
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)


def plot(rows, path, quick=False, machine_note=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(2, 3, figsize=(16, 9.5))
    tiny = 1e-12
    imp = [r for r in rows if r["scene"].startswith(("impact", "hertz"))]
    xl = "steps per collision time of the full-stiffness law (t_c,full / dt)"
    if imp:
        _panel(axs[0, 0], [(r["steps_per_tc_full"], max(abs(r["e_err"]), tiny), r["setting"],
                            r["scene"]) for r in imp], xl, "|relative restitution error|",
               "single impacts (impact: linear, hertz: Hertz-Mindlin): restitution "
               "(worst of 8 phases)", label_groups=(0,))
        _panel(axs[0, 1], [(r["steps_per_tc_full"], max(abs(r["tc_err"]), tiny), r["setting"],
                            r["scene"] + " (own law)") for r in imp] +
               [(r["steps_per_tc_full"], max(abs(r["tc_err_vs_full"]), tiny), r["setting"],
                 r["scene"] + " vs full stiffness") for r in imp if r["kn_factor"] != 1],
               xl, "|relative contact-time error|", "single impacts: contact time",
               label_groups=(0, 2))
    else:
        axs[0, 0].set_visible(False)
        axs[0, 1].set_visible(False)
    pk = [r for r in rows if r["scene"] == "packet"]
    if pk:
        _panel(axs[0, 2], [(r["steps_per_tc_full"], max(r["drift_rms"], tiny), r["setting"],
                            "drift (rms over packets)") for r in pk] +
               [(r["steps_per_tc_full"], max(r["fluct"], tiny), r["setting"], "max deviation")
                for r in pk], xl, "|relative total-energy change|",
               f"undamped packet: energy over {pk[0]['sim_time']:g} time units",
               label_groups=(0,))
    else:
        axs[0, 2].set_visible(False)
    dr = [r for r in rows if r["scene"] == "drum"]
    if dr:
        def grp(r):
            if r["kn_factor"] != 1:
                return "kn reduced (dt = t_c/20)"
            if r["n"] == 20 and r["skin_d"] != SKIN:
                return "skin (dt = t_c/20)"
            return f"dt sweep (skin {SKIN:g} d)"
        def lab(r):      # the group names the timestep of the skin points
            return f"skin {r['skin_d']:g}" if grp(r).startswith("skin") else r["setting"]
        _panel(axs[1, 0], [(r["phys_per_wall"], r["angle_err"], lab(r), grp(r)) for r in dr],
               "simulated seconds per wall-clock second", "|angle - reference| (deg)",
               "drum: angle of repose against speed", logy=False, cheap_is_high=True)
        _panel(axs[1, 1], [(r["particle_steps_per_s"], r["angle_err"], lab(r), grp(r))
                           for r in dr], "particle-steps per second (Loop time)",
               "|angle - reference| (deg)", "drum: angle against throughput per step "
               "(the skin sets it)", logx=False, logy=False, draw_front=False)
        _panel(axs[1, 2], [(r["phys_per_wall"], r["ovmax"], lab(r), grp(r)) for r in dr],
               "simulated seconds per wall-clock second", "largest overlap / d",
               "drum: largest bead-bead overlap in the window", draw_front=False)
        # the statistical resolution of a deviation: twice the reference's standard error
        # combined with itself
        noise = 2.0 * math.sqrt(2.0) * dr[0]["angle_sem"]
        for ax in axs[1, :2]:
            ax.errorbar([r["phys_per_wall"] if ax is axs[1, 0] else r["particle_steps_per_s"]
                         for r in dr], [r["angle_err"] for r in dr],
                        yerr=[r["angle_err_sem"] for r in dr], fmt="none", ecolor="0.6", lw=0.8)
            ax.axhline(noise, color="C3", lw=0.8, ls=":")
            ax.text(ax.get_xlim()[0], noise, " 2 sigma of a difference (statistics)",
                    fontsize=7, color="C3", va="bottom")
    else:
        for a in axs[1]:
            a.set_visible(False)
    fig.suptitle(f"exadem/sphere: error against cost ({'quick' if quick else 'full'} sweep; "
                 f"timings: {machine_note or _machine()})", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ---------------------------------------------------------------------------------------
# command line

def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m exadem.speed_accuracy",
                                description="Sweep timestep, skin and stiffness reduction of "
                                "exadem/sphere on single impacts, an undamped packet and a drum; "
                                "tables and a plot of error against cost.")
    p.add_argument("--out", default="speed_accuracy", help="output directory (default ./speed_accuracy)")
    p.add_argument("--quick", action="store_true", help="a reduced sweep (under a minute)")
    p.add_argument("--scenes", nargs="+", default=SCENES, choices=SCENES)
    p.add_argument("--knobs", nargs="+", choices=polyhedron_bulk.KNOBS,
                   help="polydrum and polybed: these knobs only (the others' rows kept from "
                   "OUT/polyhedron_bulk.csv)")
    p.add_argument("--lmp", help="LAMMPS binary (default $EXADEM_BUILD/lmp or <repo>/build/lmp)")
    p.add_argument("--keep", help="keep the run directories (inputs, logs, drum dumps) here")
    p.add_argument("--machine", help="machine description written with the timings")
    opt = p.parse_args(argv)
    lmp = find_lmp(opt.lmp)
    out = pathlib.Path(opt.out)
    out.mkdir(parents=True, exist_ok=True)
    work = pathlib.Path(opt.keep) if opt.keep else pathlib.Path(tempfile.mkdtemp(prefix="exadem_sa_"))
    t0 = time.perf_counter()
    bulk_scenes = [s for s in opt.scenes if s in polyhedron_bulk.SCENES]
    try:
        rows, info = sweep(lmp, [s for s in opt.scenes if s not in bulk_scenes], opt.quick, work,
                           keep_dumps=bool(opt.keep))
        bulk, binfo = polyhedron_bulk.sweep(
            lmp, bulk_scenes, opt.quick, work, knobs=opt.knobs,
            earlier=polyhedron_bulk.read_rows(out / "polyhedron_bulk.csv") if not opt.quick else ()) \
            if bulk_scenes else ([], dict(times={}))
    finally:
        if not opt.keep:
            shutil.rmtree(work, ignore_errors=True)
    tt = time.perf_counter() - t0
    machine = opt.machine or _machine()
    wrote = []
    if rows:
        write_tables(rows, info, out, opt.quick, opt.machine)
        plot(rows, out / "speed_accuracy.png", opt.quick, opt.machine)
        wrote += ["speed_accuracy.png", "speed_accuracy.csv", "speed_accuracy.md"]
        if any(r["scene"].startswith("polyhedra") for r in rows):
            polyhedron_impacts.plot(rows, out / "polyhedra.png", machine)
            wrote.append("polyhedra.png")
    if bulk_scenes:
        if opt.knobs or not opt.quick:    # (a full sweep of one scene keeps the other's rows)
            bulk = polyhedron_bulk.merge(out / "polyhedron_bulk.csv", bulk, bulk_scenes,
                                         opt.knobs or polyhedron_bulk.KNOBS)
        polyhedron_bulk.write(bulk, binfo, out, opt.quick, machine)
        polyhedron_bulk.plot(bulk, out / "polyhedron_bulk.png", machine)
        wrote += ["polyhedron_bulk.png", "polyhedron_bulk.csv", "polyhedron_bulk.md"]
    print(f"total {tt:.1f} s; wrote " + ", ".join(str(out / w) for w in wrote))
    return rows + bulk, info


if __name__ == "__main__":
    main()
