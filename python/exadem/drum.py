# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Dynamic angle of repose of the free surface in a rotating drum, from LAMMPS text dumps.

    PYTHONPATH=python python3 -m exadem.drum RUN.dump [RUN2.dump ...] [--dt DT]
        [--steady-from T] [--axis y] [--gravity -z] [--center X Y Z] [--radius R]
        [--plot angles.png] [--cross-section surface.png] [--out table.txt]

Input: LAMMPS `dump custom` text files (any number of snapshots, optionally gzipped) with
the columns id, x y z (or xu yu zu, or xs ys zs) and preferably radius (or diameter).

Method, for each snapshot, in the plane perpendicular to the drum axis (coordinates u
horizontal, w up, against gravity, both relative to the drum center):
  1. free-surface profile: the plane is cut into vertical bins along u (default width
     2 mean diameters); in each bin the particles are sorted from the top down and their
     solid volume is counted per unit horizontal area (bin width x thickness of the slice
     along the axis). The particles of the top `layer` mean diameters of solid (default
     0.25, about half a dense monolayer) are skipped: the few saltating above the bed hold
     less than that, and a plain maximum would follow them. The surface height of the bin
     is the mean center height of the particles of the next 2 `layer` of solid (the top
     layer of the bed; averaging over several particles smooths the bin's value).
  2. a straight line w = a + b u is fitted (least squares) through the bins of the middle
     `chord` fraction (default 0.6) of the chord, the segment of the line inside the drum:
     starting from the horizontal extent of the bed, the chord is recomputed from the
     line's intersections with the drum circle until it no longer changes. The bins near
     the walls, where the surface bends, are left out.
  3. the angle of repose is atan|b| in degrees; its uncertainty is the standard error of
     the fitted slope (from the scatter of the bins about the line, bins taken as
     independent), converted to degrees.
Over a run, the mean and standard deviation of the angle are taken over the snapshots at
times >= --steady-from (the steady part, after the start-up).

Python use:
    from exadem import drum
    snaps = drum.read_dump("run.dump")
    frame = drum.DrumFrame(axis="y", gravity="-z")
    fit = drum.measure(snaps[-1], frame)            # fit.angle, fit.error (degrees)
    table = drum.measure_run(snaps, frame, dt=1.7e-5)
    mean, std, n = drum.steady_stats(table, 0.8)
    drum.plot_cross_section(snaps[-1], fit, frame, "surface.png")
    drum.plot_angles([("run", table)], "angles.png", steady_from=0.8)
    prof = drum.layer_profile(snaps[0], table[0]["fit"], frame)
    for s, r in zip(snaps[1:], table[1:]):
        prof = prof + drum.layer_profile(s, r["fit"], frame)
    prof.depth()          # flowing-layer depth: where the downslope velocity turns
"""
import argparse
import gzip
import math
import pathlib
import sys
from dataclasses import dataclass, field

import numpy as np

__all__ = ["Snapshot", "read_dump", "write_dump", "DrumFrame", "SurfaceFit", "surface_profile",
           "measure", "measure_run", "steady_stats", "LayerProfile", "layer_profile",
           "plot_cross_section", "plot_angles", "main"]


# ---------------------------------------------------------------------------------------
# LAMMPS text dumps

@dataclass
class Snapshot:
    """One snapshot of a `dump custom` text file."""
    step: int
    box: np.ndarray                       # (3, 2): lo, hi of x, y, z (first two values of each line)
    columns: dict = field(default_factory=dict)    # column name -> 1-d array
    box_header: str = "pp pp pp"           # the rest of the ITEM: BOX BOUNDS line

    @property
    def natoms(self):
        return len(next(iter(self.columns.values()))) if self.columns else 0

    def positions(self):
        """(n, 3) positions: x y z, else xu yu zu, else xs ys zs scaled by the box."""
        c = self.columns
        for names in (("x", "y", "z"), ("xu", "yu", "zu")):
            if all(k in c for k in names):
                return np.column_stack([c[k] for k in names])
        if all(k in c for k in ("xs", "ys", "zs")):
            lo, hi = self.box[:, 0], self.box[:, 1]
            return lo + np.column_stack([c["xs"], c["ys"], c["zs"]]) * (hi - lo)
        raise ValueError(f"snapshot at step {self.step}: no x y z, xu yu zu or xs ys zs columns "
                         f"(has {' '.join(c)})")

    def radii(self):
        """Per-particle radius (radius column, or diameter / 2), or None."""
        if "radius" in self.columns:
            return self.columns["radius"]
        if "diameter" in self.columns:
            return 0.5 * self.columns["diameter"]
        return None

    def velocities(self):
        c = self.columns
        if all(k in c for k in ("vx", "vy", "vz")):
            return np.column_stack([c["vx"], c["vy"], c["vz"]])
        return None


def _open_text(path):
    path = pathlib.Path(path)
    if path.suffix == ".gz":
        return gzip.open(path, "rt")
    return open(path, "r")


_INT_COLUMNS = {"id", "type", "mol", "proc", "procp1", "ix", "iy", "iz"}


def read_dump(path):
    """All snapshots of a LAMMPS `dump custom` (or `dump atom`) text file, in file order.
    Atoms keep the file's order within a snapshot (use the id column to match them)."""
    with _open_text(path) as fh:
        lines = fh.read().splitlines()
    snaps = []
    i, n = 0, len(lines)
    step, natoms, box, header = None, None, None, "pp pp pp"
    while i < n:
        line = lines[i].strip()
        if not line:
            i += 1
            continue
        if not line.startswith("ITEM:"):
            raise ValueError(f"{path}:{i + 1}: expected an ITEM: line, got {line[:60]!r}")
        item = line[5:].strip()
        if item.startswith("TIMESTEP"):
            step = int(lines[i + 1].split()[0])
            i += 2
        elif item.startswith("NUMBER OF ATOMS"):
            natoms = int(lines[i + 1].split()[0])
            i += 2
        elif item.startswith("BOX BOUNDS"):
            header = item[len("BOX BOUNDS"):].strip()
            box = np.array([[float(v) for v in lines[i + 1 + k].split()[:2]] for k in range(3)])
            i += 4
        elif item.startswith("ATOMS"):
            names = item.split()[1:]
            if step is None or natoms is None:
                raise ValueError(f"{path}:{i + 1}: ATOMS before TIMESTEP / NUMBER OF ATOMS")
            block = lines[i + 1:i + 1 + natoms]
            if len(block) < natoms:
                raise ValueError(f"{path}: snapshot at step {step} is truncated "
                                 f"({len(block)} of {natoms} atoms)")
            if natoms:
                data = np.array(" ".join(block).split(), dtype=float)
                if data.size != natoms * len(names):
                    raise ValueError(f"{path}: snapshot at step {step}: {data.size} values for "
                                     f"{natoms} atoms x {len(names)} columns")
                data = data.reshape(natoms, len(names))
            else:
                data = np.zeros((0, len(names)))
            cols = {}
            for k, name in enumerate(names):
                col = data[:, k]
                cols[name] = col.astype(np.int64) if name in _INT_COLUMNS else col
            if box is None:
                box = np.zeros((3, 2))
            snaps.append(Snapshot(step, box.copy(), cols, header))
            i += 1 + natoms
            step, natoms = None, None
        else:
            raise ValueError(f"{path}:{i + 1}: unknown item {item!r}")
    return snaps


def write_dump(path, snapshots, fmt="%.10g"):
    """Write snapshots as a LAMMPS `dump custom` text file (columns in dict order)."""
    with open(path, "w") as fh:
        for s in snapshots:
            names = list(s.columns)
            fh.write(f"ITEM: TIMESTEP\n{s.step}\nITEM: NUMBER OF ATOMS\n{s.natoms}\n")
            fh.write(f"ITEM: BOX BOUNDS {s.box_header}\n")
            for lo, hi in s.box:
                fh.write(f"{lo:.10g} {hi:.10g}\n")
            fh.write("ITEM: ATOMS " + " ".join(names) + "\n")
            cols = [s.columns[k] for k in names]
            for row in zip(*cols):
                fh.write(" ".join(str(int(v)) if isinstance(v, (np.integer, int)) else fmt % v
                                  for v in row) + "\n")


# ---------------------------------------------------------------------------------------
# geometry

_AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}


def as_vector(spec):
    """'x', '-z', '+y', 'x y z' text, or 3 numbers -> float array of 3."""
    if isinstance(spec, str):
        s = spec.strip().lower()
        sign = -1.0 if s.startswith("-") else 1.0
        key = s.lstrip("+-")
        if key in _AXES:
            return sign * np.array(_AXES[key])
        spec = s.replace(",", " ").split()
    v = np.array([float(c) for c in spec], dtype=float)
    if v.shape != (3,):
        raise ValueError(f"a direction is x, y, z (optionally signed) or 3 numbers, got {spec!r}")
    return v


class DrumFrame:
    """Coordinates in the plane perpendicular to the drum axis: u horizontal, w up (against
    gravity), both from the drum center; u = axis x up, so that (u, axis, w) is right-handed
    (axis y, gravity -z: u = x, w = z)."""

    def __init__(self, axis="y", gravity="-z", center=(0.0, 0.0, 0.0)):
        a = as_vector(axis)
        if not np.linalg.norm(a) > 0:
            raise ValueError("the drum axis has zero length")
        self.axis = a / np.linalg.norm(a)
        g = as_vector(gravity)
        gp = g - np.dot(g, self.axis) * self.axis
        if not np.linalg.norm(gp) > 1e-12 * max(np.linalg.norm(g), 1e-300):
            raise ValueError("gravity is parallel to the drum axis: no free surface to measure")
        self.up = -gp / np.linalg.norm(gp)
        self.horizontal = np.cross(self.axis, self.up)
        self.center = np.asarray(center, dtype=float).reshape(3)

    def project(self, x):
        """(n, 3) positions -> (u, w, s): horizontal, vertical and along-axis coordinates."""
        d = np.asarray(x, dtype=float) - self.center
        return d @ self.horizontal, d @ self.up, d @ self.axis

    def project_vectors(self, v):
        v = np.asarray(v, dtype=float)
        return v @ self.horizontal, v @ self.up, v @ self.axis


# ---------------------------------------------------------------------------------------
# measurement

@dataclass
class SurfaceFit:
    angle: float             # degrees, >= 0 (nan if it could not be measured)
    error: float             # standard error of the angle, degrees
    slope: float             # dw/du of the fitted line (its sign tells the high side)
    intercept: float         # w of the line at u = 0 (the drum center's vertical)
    chord: tuple             # (u1, u2): the line's intersections with the drum circle
    fit_range: tuple         # (u_lo, u_hi): the bins fitted
    profile_u: np.ndarray    # centers of all bins with a surface height
    profile_w: np.ndarray    # their surface heights
    used: np.ndarray         # bins of the profile used in the fit
    rms: float               # rms distance of the fitted bins from the line (in w)
    radius: float            # drum radius used
    diameter: float          # mean particle diameter used


def surface_profile(u, w, volume, bin_width, area_per_unit_u, layer):
    """Surface height per bin: bins of width bin_width along u; in each, with the solid
    volume V counted from the top down and V1 = layer * bin_width * area_per_unit_u
    (layer: a thickness of solid, length units; area_per_unit_u: the slice's thickness
    along the axis), the mean center height of the particles from V = V1 to V = 3 V1.
    Returns (bin centers, heights) of the bins that hold at least 4 V1."""
    u = np.asarray(u, dtype=float)
    if u.size == 0:
        return np.zeros(0), np.zeros(0)
    k0 = math.floor(u.min() / bin_width)
    k1 = math.floor(u.max() / bin_width)
    idx = np.floor(u / bin_width).astype(np.int64) - k0
    target = layer * bin_width * area_per_unit_u
    centers, heights = [], []
    order = np.lexsort((-w, idx))            # by bin, then from the top down
    idx_sorted = idx[order]
    bounds = np.searchsorted(idx_sorted, np.arange(k1 - k0 + 2))
    for b in range(k1 - k0 + 1):
        sel = order[bounds[b]:bounds[b + 1]]
        if sel.size == 0:
            continue
        cum = np.cumsum(volume[sel])
        if cum[-1] < 4.0 * target:
            continue
        j0 = int(np.searchsorted(cum, target))
        j1 = int(np.searchsorted(cum, 3.0 * target)) + 1
        centers.append((k0 + b + 0.5) * bin_width)
        heights.append(float(np.mean(w[sel[j0:j1]])))
    return np.array(centers), np.array(heights)


def _line_fit(x, y):
    xm, ym = x.mean(), y.mean()
    sxx = np.sum((x - xm) ** 2)
    b = np.sum((x - xm) * (y - ym)) / sxx
    a = ym - b * xm
    res = y - (a + b * x)
    dof = max(len(x) - 2, 1)
    sb = math.sqrt(np.sum(res ** 2) / dof / sxx) if len(x) > 2 else float("nan")
    return a, b, sb, math.sqrt(np.mean(res ** 2))


def _chord(a, b, radius):
    """u of the intersections of w = a + b u with the circle u^2 + w^2 = radius^2."""
    qa, qb, qc = 1.0 + b * b, 2.0 * a * b, a * a - radius * radius
    disc = qb * qb - 4.0 * qa * qc
    if disc <= 0.0:
        return None
    s = math.sqrt(disc)
    return (-qb - s) / (2.0 * qa), (-qb + s) / (2.0 * qa)


def measure(snapshot, frame=None, radius=None, diameter=None, bin_width=None, layer=0.25,
            chord=0.6, thickness=None):
    """Angle of repose of one snapshot (a Snapshot, or an (n, 3) array of positions with
    diameter given). radius: drum radius (default: the largest distance of a particle's
    surface from the axis). diameter: mean particle diameter (default from the radius
    column). bin_width: default 2 diameters. layer: in diameters. chord: fraction of the
    chord fitted. thickness: extent of the slice along the axis (default: that of the
    particles plus one diameter)."""
    frame = frame or DrumFrame()
    if isinstance(snapshot, Snapshot):
        x, r = snapshot.positions(), snapshot.radii()
    else:
        x, r = np.asarray(snapshot, dtype=float), None
    if r is None:
        if diameter is None:
            raise ValueError("no radius or diameter column: give the mean particle diameter")
        r = np.full(len(x), 0.5 * diameter)
    if diameter is None:
        diameter = 2.0 * float(np.mean(r))
    u, w, s = frame.project(x)
    rho = np.hypot(u, w)
    if radius is None:
        radius = float(np.max(rho + r))
    if thickness is None:
        thickness = float(s.max() - s.min()) + diameter
    bin_width = bin_width or 2.0 * diameter
    volume = 4.0 / 3.0 * math.pi * r ** 3
    pu, pw = surface_profile(u, w, volume, bin_width, thickness, layer * diameter)
    nan = float("nan")
    bad = SurfaceFit(nan, nan, nan, nan, (nan, nan), (nan, nan), pu, pw,
                     np.zeros(len(pu), bool), nan, radius, diameter)
    if len(pu) < 3:
        return bad
    lo, hi = pu.min(), pu.max()
    a = b = sb = rms = nan
    used = np.zeros(len(pu), bool)
    c = (lo, hi)
    for _ in range(20):
        mid, half = 0.5 * (lo + hi), 0.5 * chord * (hi - lo)
        sel = np.abs(pu - mid) <= half
        if sel.sum() < 3:
            break
        used = sel
        a, b, sb, rms = _line_fit(pu[sel], pw[sel])
        # the particle centers of the surface meet the wall one radius inside it
        c = _chord(a, b, radius - 0.5 * diameter)
        if c is None:
            break
        if abs(c[0] - lo) < 1e-3 * bin_width and abs(c[1] - hi) < 1e-3 * bin_width:
            break
        lo, hi = c
    if not used.any():
        return bad
    u_used = pu[used]
    angle = math.degrees(math.atan(abs(b)))
    err = math.degrees(sb / (1.0 + b * b))
    return SurfaceFit(angle, err, b, a, tuple(c) if c else (nan, nan),
                      (float(u_used.min()), float(u_used.max())), pu, pw, used, rms,
                      radius, diameter)


def measure_run(snapshots, frame=None, dt=None, **kw):
    """One row per snapshot: dict(step, time, angle, error, bins, fit). time = step * dt
    (or the step if dt is None)."""
    rows = []
    for s in snapshots:
        f = measure(s, frame, **kw)
        rows.append(dict(step=s.step, time=s.step * dt if dt else float(s.step),
                         angle=f.angle, error=f.error, bins=int(f.used.sum()), fit=f))
    return rows


def steady_stats(rows, steady_from=0.0):
    """Mean and standard deviation of the angle over the rows with time >= steady_from
    (measured snapshots only); returns (mean, std, count)."""
    a = np.array([r["angle"] for r in rows if r["time"] >= steady_from and np.isfinite(r["angle"])])
    if a.size == 0:
        return float("nan"), float("nan"), 0
    return float(a.mean()), float(a.std(ddof=1)) if a.size > 1 else 0.0, int(a.size)



@dataclass
class LayerProfile:
    """Velocity along the free surface against depth, on the normal to the fitted surface
    through the middle of its chord; sums over snapshots, so that profiles add up."""
    bin_width: float                   # of the depth bins
    sums: np.ndarray                   # per depth bin: sum of downslope velocities
    counts: np.ndarray                 # per depth bin: particle count
    depth_sums: np.ndarray             # per depth bin: sum of the particles' depths

    @property
    def depths(self):
        """The particles' mean depth per bin (the bin center where it is empty)."""
        mid = (np.arange(len(self.sums)) + 0.5) * self.bin_width
        return np.where(self.counts > 0, self.depth_sums / np.maximum(self.counts, 1), mid)

    @property
    def velocity(self):
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(self.counts > 0, self.sums / np.maximum(self.counts, 1), np.nan)

    def __add__(self, other):
        n = max(len(self.sums), len(other.sums))
        pad = lambda a: np.pad(a, (0, n - len(a)))
        return LayerProfile(self.bin_width, pad(self.sums) + pad(other.sums),
                            pad(self.counts) + pad(other.counts),
                            pad(self.depth_sums) + pad(other.depth_sums))

    def depth(self):
        """Flowing-layer depth: where the downslope velocity first changes sign going down
        from the surface (linear between the bins' mean depths); nan if it never does."""
        d, v = self.depths, self.velocity
        ok = np.isfinite(v)
        d, v = d[ok], v[ok]
        for k in range(1, len(v)):
            if v[k - 1] > 0.0 >= v[k]:
                return float(d[k - 1] + v[k - 1] / (v[k - 1] - v[k]) * (d[k] - d[k - 1]))
        return float("nan")


def layer_profile(snapshot, fit, frame=None, strip=4.0, bin_width=0.5):
    """Downslope velocity against depth below the fitted surface of one snapshot: the
    particles within strip/2 mean diameters (along the surface) of the normal through the
    middle of the chord, in depth bins of bin_width diameters (depth 0: the fitted line,
    through the centers of the top particles). Downslope: along the surface, toward its
    low end. Needs velocities in the snapshot."""
    frame = frame or DrumFrame()
    v = snapshot.velocities()
    if v is None:
        raise ValueError(f"snapshot at step {snapshot.step}: no vx vy vz columns")
    if not np.isfinite(fit.angle):
        return LayerProfile(bin_width * fit.diameter, np.zeros(0), np.zeros(0, int), np.zeros(0))
    u, w, _ = frame.project(snapshot.positions())
    vu, vw, _ = frame.project_vectors(v)
    um = 0.5 * (fit.chord[0] + fit.chord[1])
    mid = np.array([um, fit.intercept + fit.slope * um])
    down = -np.sign(fit.slope) * np.array([1.0, fit.slope]) / math.hypot(1.0, fit.slope)
    normal_up = np.array([-fit.slope, 1.0]) / math.hypot(1.0, fit.slope)
    du, dw = u - mid[0], w - mid[1]
    along = du * down[0] + dw * down[1]
    depth = -(du * normal_up[0] + dw * normal_up[1])
    sel = (np.abs(along) <= 0.5 * strip * fit.diameter) & (depth >= 0.0)
    width = bin_width * fit.diameter
    k = (depth[sel] / width).astype(np.int64)
    n = int(k.max()) + 1 if k.size else 0
    vd = vu[sel] * down[0] + vw[sel] * down[1]
    return LayerProfile(width, np.bincount(k, vd, n), np.bincount(k, minlength=n),
                        np.bincount(k, depth[sel], n))


# ---------------------------------------------------------------------------------------
# plots

def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def plot_cross_section(snapshot, fit, frame=None, path=None, ax=None, title=None, color="speed"):
    """The particles seen along the axis (circles of their true size; colour: in-plane
    speed when velocities are in the dump), the drum, the surface profile (bins used in
    the fit filled) and the fitted line across the chord. Saves to path if given;
    returns the axes."""
    plt = _pyplot()
    from matplotlib.collections import EllipseCollection
    frame = frame or DrumFrame()
    x, r = snapshot.positions(), snapshot.radii()
    if r is None:
        r = np.full(len(x), 0.5 * fit.diameter)
    u, w, s = frame.project(x)
    own = ax is None
    if own:
        fig, ax = plt.subplots(figsize=(6.4, 6.0))
    # the view looks along +axis (u right, w up): the nearest particles (smallest s) last
    order = np.argsort(-s)
    v = snapshot.velocities()
    if v is not None and color == "speed":
        vu, vw, _ = frame.project_vectors(v)
        c = np.hypot(vu, vw)[order]
        coll = EllipseCollection(2 * r[order], 2 * r[order], 0.0, units="xy",
                                 offsets=np.column_stack([u[order], w[order]]),
                                 transOffset=ax.transData, cmap="viridis", edgecolors="none")
        coll.set_array(c)
        coll.set_clim(0.0, max(float(np.percentile(c, 99)), 1e-30))
        ax.add_collection(coll)
        ax.figure.colorbar(coll, ax=ax, shrink=0.8, label="in-plane speed")
    else:
        coll = EllipseCollection(2 * r, 2 * r, 0.0, units="xy", offsets=np.column_stack([u, w]),
                                 transOffset=ax.transData, facecolors="0.6", edgecolors="none")
        ax.add_collection(coll)
    R = fit.radius
    t = np.linspace(0, 2 * math.pi, 400)
    ax.plot(R * np.cos(t), R * np.sin(t), "k-", lw=1.5)
    if len(fit.profile_u):
        ax.plot(fit.profile_u[~fit.used], fit.profile_w[~fit.used], "o", mfc="none", mec="C3", ms=4)
        ax.plot(fit.profile_u[fit.used], fit.profile_w[fit.used], "o", color="C3", ms=4,
                label="surface profile (filled: fitted)")
    if np.isfinite(fit.angle):
        uu = np.linspace(fit.chord[0], fit.chord[1], 2)
        ax.plot(uu, fit.intercept + fit.slope * uu, "--", color="C1", lw=1.2)
        uu = np.linspace(*fit.fit_range, 2)
        ax.plot(uu, fit.intercept + fit.slope * uu, "-", color="C1", lw=2.5,
                label=f"fit: {fit.angle:.1f} $\\pm$ {fit.error:.1f} deg")
    ax.set_aspect("equal")
    ax.set_xlim(-1.05 * R, 1.05 * R)
    ax.set_ylim(-1.05 * R, 1.05 * R)
    ax.set_xlabel("horizontal")
    ax.set_ylabel("up")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(title or f"step {snapshot.step}")
    if own and path:
        ax.figure.tight_layout()
        ax.figure.savefig(path, dpi=130)
        plt.close(ax.figure)
    return ax


def plot_angles(runs, path=None, steady_from=None, ax=None, time_label="time"):
    """Angle against time for runs = [(label, rows), ...] (rows from measure_run), with the
    steady mean +- std as a band when steady_from is given."""
    plt = _pyplot()
    own = ax is None
    if own:
        fig, ax = plt.subplots(figsize=(7.0, 4.2))
    for k, (label, rows) in enumerate(runs):
        t = np.array([r["time"] for r in rows])
        a = np.array([r["angle"] for r in rows])
        e = np.array([r["error"] for r in rows])
        col = f"C{k}"
        if steady_from is not None:
            m, sd, n = steady_stats(rows, steady_from)
            if n:
                label = f"{label}: {m:.2f} $\\pm$ {sd:.2f} deg"
                ax.axhspan(m - sd, m + sd, xmin=0, xmax=1, color=col, alpha=0.12)
                ax.axhline(m, color=col, lw=0.8, ls="--")
        ax.errorbar(t, a, yerr=e, fmt="o-", ms=3, lw=1, capsize=2, color=col, label=label)
    if steady_from is not None:
        ax.axvline(steady_from, color="0.5", lw=0.8, ls=":")
    ax.set_xlabel(time_label)
    ax.set_ylabel("dynamic angle of repose (deg)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=9)
    if own and path:
        ax.figure.tight_layout()
        ax.figure.savefig(path, dpi=130)
        plt.close(ax.figure)
    return ax


# ---------------------------------------------------------------------------------------
# command line

def _parser():
    p = argparse.ArgumentParser(
        prog="python3 -m exadem.drum",
        description="Dynamic angle of repose of a rotating drum from LAMMPS text dumps "
                    "(one table per dump file; each file is one run).")
    p.add_argument("dumps", nargs="+", help="LAMMPS dump custom text files (.gz allowed)")
    p.add_argument("--labels", nargs="+", help="names of the runs (default: the file names)")
    p.add_argument("--axis", nargs="+", default=["y"],
                   help="drum axis: x, y, z or AX AY AZ (default y)")
    p.add_argument("--gravity", nargs="+", default=["-z"],
                   help="gravity direction: -z, +x, ... or GX GY GZ (default -z)")
    p.add_argument("--center", nargs=3, type=float, default=(0.0, 0.0, 0.0),
                   metavar=("X", "Y", "Z"), help="a point of the drum axis (default 0 0 0)")
    p.add_argument("--radius", type=float,
                   help="drum radius (default: the outermost particle surface)")
    p.add_argument("--diameter", type=float,
                   help="mean particle diameter (default: from the radius column)")
    p.add_argument("--dt", type=float, help="timestep: the time column is step * dt "
                   "(default: the time column is the step)")
    p.add_argument("--steady-from", type=float, default=0.0,
                   help="start of the steady part, in the units of the time column (default 0)")
    p.add_argument("--bin", type=float, help="bin width along the horizontal (default 2 d)")
    p.add_argument("--layer", type=float, default=0.25,
                   help="solid layer above the surface ignored, in diameters (default 0.25)")
    p.add_argument("--chord", type=float, default=0.6,
                   help="central fraction of the chord fitted (default 0.6)")
    p.add_argument("--plot", help="write the angle against time of all runs to this PNG")
    p.add_argument("--cross-section", help="write a cross-section of one snapshot to this PNG")
    p.add_argument("--snapshot", type=int, default=-1,
                   help="index of the snapshot drawn by --cross-section (default -1, the last)")
    p.add_argument("--snapshot-run", type=int, default=0,
                   help="index of the run (dump file) drawn by --cross-section (default 0)")
    p.add_argument("--time-label", help="x label of --plot (default: time or step)")
    p.add_argument("--out", help="also write the tables to this text file")
    return p


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    # '--gravity -z': a value that looks like an option
    for i in range(len(argv) - 1):
        if argv[i] in ("--gravity", "--axis") and argv[i + 1] in ("-x", "-y", "-z"):
            argv[i], argv[i + 1] = f"{argv[i]}={argv[i + 1]}", None
    opt = _parser().parse_args([a for a in argv if a is not None])
    opt.axis, opt.gravity = " ".join(opt.axis), " ".join(opt.gravity)
    frame = DrumFrame(opt.axis, opt.gravity, opt.center)
    labels = opt.labels or [pathlib.Path(d).name for d in opt.dumps]
    if len(labels) != len(opt.dumps):
        sys.exit("--labels: give one label per dump file")
    tlabel = "time" if opt.dt else "step"
    kw = dict(radius=opt.radius, diameter=opt.diameter, bin_width=opt.bin, layer=opt.layer,
              chord=opt.chord)
    out, runs, snapshots = [], [], []
    for path, label in zip(opt.dumps, labels):
        snaps = read_dump(path)
        if not snaps:
            sys.exit(f"{path}: no snapshot")
        rows = measure_run(snaps, frame, opt.dt, **kw)
        runs.append((label, rows))
        snapshots.append(snaps if len(snapshots) == opt.snapshot_run else None)
        f0 = rows[0]["fit"]
        out.append(f"# run {label}: {path}, {len(snaps)} snapshots, {snaps[0].natoms} particles; "
                   f"axis {opt.axis}, gravity {opt.gravity}, drum radius {f0.radius:.6g}"
                   f"{'' if opt.radius else ' (outermost particle)'}, mean diameter "
                   f"{f0.diameter:.4g}, bin {opt.bin or 2 * f0.diameter:.4g}, layer "
                   f"{opt.layer} d, central {opt.chord:.0%} of the chord")
        out.append(f"# {tlabel:>12s} {'step':>10s} {'angle(deg)':>11s} {'err(deg)':>9s} {'bins':>5s}")
        for r in rows:
            out.append(f"  {r['time']:12.6g} {r['step']:10d} {r['angle']:11.3f} {r['error']:9.3f} "
                       f"{r['bins']:5d}")
        m, sd, n = steady_stats(rows, opt.steady_from)
        out.append(f"# {label}: steady ({tlabel} >= {opt.steady_from:g}): angle of repose = "
                   f"{m:.2f} +- {sd:.2f} deg (mean +- std over {n} snapshots)")
        out.append("")
    text = "\n".join(out)
    print(text)
    if opt.out:
        pathlib.Path(opt.out).write_text(text + "\n")
    if opt.plot:
        plot_angles(runs, opt.plot, steady_from=opt.steady_from if opt.steady_from else None,
                    time_label=opt.time_label or tlabel)
    if opt.cross_section:
        if not 0 <= opt.snapshot_run < len(runs):
            sys.exit(f"--snapshot-run {opt.snapshot_run}: there are {len(runs)} runs")
        label, rows = runs[opt.snapshot_run]
        snaps, k = snapshots[opt.snapshot_run], opt.snapshot
        when = f", time {rows[k]['time']:.3f}" if opt.dt else ""
        plot_cross_section(snaps[k], rows[k]["fit"], frame, opt.cross_section,
                           title=f"{label}: step {snaps[k].step}{when}")
    return runs


if __name__ == "__main__":
    main()
