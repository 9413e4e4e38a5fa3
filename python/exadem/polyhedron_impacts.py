# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Single impacts of sphero-polyhedra on a plane wall, for exadem.speed_accuracy (scene
"polyhedra"): a cube and an octahedron falling face, edge and corner first, each at 8
phases of the contact's start within a step, without gravity or friction.

The wall touches a polyhedron at the balls of its vertices (fix exadem/wall/plane), each
contact the linear spring-dashpot kn, m G (gamman G, damping per_contact). Landing on a
face, edge or corner held level, n balls (cube 4, 2, 1; octahedron 3, 2, 1) touch at once
and their forces pass through the mass center, so the body does not turn: it is the
oscillator m x'' = -n kn x - n m G x', whose contact time and restitution are
t_c = pi / sqrt(n kn / m - (n G / 2)^2) and e = exp(-n G t_c / 2). Both rounded bodies
have the mass 1 (their densities from exadem.shapes's volumes; the theory takes the mass
LAMMPS reports); G gives one ball the restitution 0.7, so n balls land harder and lose
more.

The timestep is dt = t_c,1 / N, with t_c,1 the collision time of one ball (what the wall
fix reports); a face of n balls lasts t_c,1 / sqrt(n) or less, so it sees only
N / sqrt(n) steps per contact. The errors are those of the worst phase.
"""
import math
import pathlib

import numpy as np

from . import shapes

__all__ = ["ORIENTATIONS", "theory", "script", "run", "settings"]

# lj units: edge 1, Minkowski radius 0.05, mass 1
EDGE, RADIUS, KN, E_ONE, V_IN, GAP, PHASES = 1.0, 0.05, 1.0e4, 0.7, 1.0, 0.02, 8

# shape: the package's command and exadem.shapes's solid (the package keeps a regular
# solid's frame: the same vertices in the body frame); its density gives the rounded body
# the mass 1
SHAPES = {"cube": (f"cube {EDGE!r}", shapes.cube(EDGE, RADIUS)),
          "octahedron": (f"octahedron {EDGE!r}", shapes.octahedron(EDGE, RADIUS))}
# per landing: the body-frame direction turned to point down, and the balls then touching
ORIENTATIONS = {
    ("cube", "face"): ((0, 0, -1), 4), ("cube", "edge"): ((0, -1, -1), 2),
    ("cube", "corner"): ((-1, -1, -1), 1),
    ("octahedron", "face"): ((-1, -1, -1), 3), ("octahedron", "edge"): ((-1, 0, -1), 2),
    ("octahedron", "corner"): ((0, 0, -1), 1),
}


def _quat_down(d):
    """The unit quaternion (w, x, y, z) of the shortest turn of direction d onto -z."""
    d = np.asarray(d, float) / np.linalg.norm(d)
    down = np.array([0.0, 0.0, -1.0])
    c = float(np.dot(d, down))
    if c > 1.0 - 1e-15:
        return np.array([1.0, 0.0, 0.0, 0.0])
    axis = np.cross(d, down)
    axis /= np.linalg.norm(axis)
    half = 0.5 * math.acos(max(-1.0, min(1.0, c)))
    return np.concatenate([[math.cos(half)], math.sin(half) * axis])


def _turn(q, v):
    w, x, y, z = q
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    return R @ np.asarray(v, float)


def _law(f):
    """Stiffness kn / f, its dashpot G (one ball: restitution E_ONE) and one ball's t_c."""
    kn = KN / f
    l = math.log(E_ONE)
    zeta = -l / math.sqrt(math.pi ** 2 + l * l)
    G = 2.0 * zeta * math.sqrt(kn / 1.0)
    return kn, G, theory(kn, G, 1)["tc"]


def theory(kn, G, n, m=1.0):
    """n balls in parallel on a body of mass m: contact time and restitution."""
    tc = math.pi / math.sqrt(n * kn / m - (n * G / 2.0) ** 2)
    return dict(tc=tc, e=math.exp(-n * G * tc / 2.0))


def script(s):
    """The input of one setting (s: exadem.speed_accuracy.Setting), and its parameters."""
    kn, G, tc1 = _law(s.f)
    dt = tc1 / s.n
    gap = round(GAP / (V_IN * dt)) * V_IN * dt    # (the flight a whole number of steps)
    lines, bodies = [], []
    for b, ((shape, landing), (down, n)) in enumerate(ORIENTATIONS.items()):
        q = _quat_down(down)
        lowest = min(_turn(q, v)[2] for v in SHAPES[shape][1].vertices) - RADIUS
        for k in range(PHASES):
            gap0 = gap + ((k + 0.5) / PHASES) * V_IN * dt
            z = gap0 - lowest
            i = len(bodies) + 1
            t = 1 + list(SHAPES).index(shape)
            lines.append(f"create_atoms {t} single {3.0 * i!r} 0 {z!r} units box\n"
                         f"group one id {i}\nexadem/orient one quat {' '.join(repr(float(c)) for c in q)}\n"
                         f"group one delete\nset atom {i} vz {-V_IN!r}")
            bodies.append(dict(shape=shape, landing=landing, n=n, gap0=gap0, lowest=lowest))
    th_max = max(theory(kn, G, n)["tc"] for (_, n) in ORIENTATIONS.values())
    steps = int(math.ceil((gap + dt) / V_IN / dt + 1.6 * th_max / dt)) + 5
    defined = "".join(f"exadem/shape {1 + k} {command} radius {RADIUS!r} density "
                      f"{1.0 / shapes.mass_properties(solid).volume!r}\n"
                      for k, (command, solid) in enumerate(SHAPES.values()))
    nl = "\n"
    text = f"""# polyhedra landing on a plane wall; {s.long_label}
units           lj
atom_style      polyhedron
atom_modify     map array
boundary        f f f
comm_modify     vel yes
region          box block 0 {3.0 * len(bodies) + 3.0!r} -2 2 -1 3 units box
create_box      2 box
{defined}{nl.join(lines)}
neighbor        {0.3 * EDGE!r} bin
neigh_modify    every 1 delay 0 check yes
pair_style      exadem/polyhedron
pair_coeff      * * kn {kn!r} kt {2.0 / 7.0 * kn!r} mu 0.0 gamman {G!r}
fix             wall all exadem/wall/plane point 0 0 0 normal 0 0 1 kn {kn!r} kt {2.0 / 7.0 * kn!r} &
                mu 0.0 gamman {G!r}
fix             nve all nve/polyhedron
timestep        {dt!r}
thermo          {steps}
run             {steps}
write_dump      all custom final.txt id mass x y z vx vy vz omegax omegay omegaz modify sort id format float %.17g
"""
    return text, dict(dt=dt, steps=steps, kn=kn, G=G, tc1=tc1, bodies=bodies)


def run(lmp, s, workdir, run_lmp, parse_log, read_final):
    """One setting: a row per shape and landing (exadem.speed_accuracy's helpers given)."""
    text, p = script(s)
    log, wall = run_lmp(lmp, text, workdir)
    info = parse_log(log)
    a = read_final(pathlib.Path(workdir) / "final.txt")
    T = p["steps"] * p["dt"]
    _, _, tc1_full = _law(1.0)
    kn_full, G_full, _ = _law(1.0)
    rows = []
    for (shape, landing), (_, n) in ORIENTATIONS.items():
        idx = [k for k, b in enumerate(p["bodies"]) if b["shape"] == shape and b["landing"] == landing]
        m = float(a["mass"][idx[0]])    # (the rounded body's: core and Minkowski shell)
        th = theory(p["kn"], p["G"], n, m)
        th_full = theory(kn_full, G_full, n, m)
        e, tc, spin = [], [], 0.0
        for k in idx:
            b = p["bodies"][k]
            gap_end, v_out = a["z"][k] + b["lowest"], a["vz"][k]
            if not (gap_end > 0 and v_out > 0):
                raise RuntimeError(f"{workdir}: {shape} {landing} impact {k} has not ended")
            e.append(v_out / V_IN)
            tc.append(T - gap_end / v_out - b["gap0"] / V_IN)
            spin = max(spin, math.sqrt(a["omegax"][k] ** 2 + a["omegay"][k] ** 2 + a["omegaz"][k] ** 2))
        e, tc = np.array(e), np.array(tc)
        worst = lambda x: float(x[np.argmax(np.abs(x))])
        rows.append(dict(
            scene=f"polyhedra/{shape} {landing}", setting=s.label, long_setting=s.long_label,
            n=s.n, skin_d=s.skin, kn_factor=s.f, dt=p["dt"], steps_per_tc_full=s.steps_per_tc_full,
            tc_over_dt_own=th["tc"] / p["dt"], balls=n, e_theory=th["e"], e_mean=float(e.mean()),
            e_err=worst((e - th["e"]) / th["e"]), tc_theory=th["tc"], tc_mean=float(tc.mean()),
            tc_err=worst((tc - th["tc"]) / th["tc"]),
            tc_err_vs_full=worst((tc - th_full["tc"]) / th_full["tc"]), spin=spin,
            atoms=len(p["bodies"]), steps=info["steps"], loop_s=info["loop"], wall_s=wall))
    return rows


def settings(Setting, skin, quick):
    """The settings swept: dt = t_c,1 / N, and a softened stiffness."""
    ns = (5, 10, 20, 50) if quick else (5, 10, 20, 50, 100)
    return [Setting(n, skin) for n in ns] + [Setting(20, skin, f) for f in ((10,) if quick else (10, 100))]


def plot(rows, path, machine):
    """|restitution error| and |contact-time error| against N, a line per landing."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = [r for r in rows if r["scene"].startswith("polyhedra") and r["kn_factor"] == 1]
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.8))
    for ax, key, name in ((axs[0], "e_err", "restitution"), (axs[1], "tc_err", "contact time")):
        for landing in dict.fromkeys(r["scene"] for r in rows):
            pts = sorted((r["n"], max(abs(r[key]), 1e-12), r["balls"]) for r in rows if r["scene"] == landing)
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", ms=4,
                      label=f"{landing.split('/')[1]} ({pts[0][2]} balls)")
        ax.axhline(0.01, color="0.6", lw=0.8, ls=":")
        ax.set_xlabel("N = t_c / dt (t_c: one vertex ball's collision time)")
        ax.set_ylabel(f"|relative {name} error| (worst of {PHASES} phases)")
        ax.set_title(f"polyhedra on a plane wall: {name}")
        ax.legend(fontsize=7)
    fig.suptitle(f"exadem.speed_accuracy scene polyhedra (timings: {machine})", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
