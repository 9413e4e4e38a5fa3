# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Feature contacts of a snapshot of rounded polyhedra, counted by two rules, with numpy
only (no code of the package):

  * surface minima: a feature pair (vertex, edge or face of each core) is a contact when
    its closest points p, q lie inside both features, |p - q| is below the sum of the
    Minkowski radii, and neither point can move along its own core's surface and come
    closer to the other: no direction from it towards a vertex of a face that holds its
    feature (the directions that span its moves on the surface) shortens |p - q| at first
    order (beyond 1e-9 of a radian). These are the local minima of the distance between
    the two core surfaces, the points where the rounded surfaces touch, each counted once;
  * vertices' closest points (the package's default, pair_style exadem/polyhedron
    features minima): each vertex outside the other core and within the radii of it,
    against its closest point there (found by trying every face, edge and vertex), which
    names the kind; two vertices only when each is the other's closest; edge pairs as for
    the surface minima. A face lying on a face then touches at each of its corners over
    the other, as it rests;
  * ExaDEM 1.2's rule (its shape_detection_core.hpp, re-expressed): vertex-vertex within
    the radii; vertex-edge and edge-edge with the closest points inside the edges; a
    vertex within the radii of a face's plane, on either side, projected inside it.

    PYTHONPATH=python python3 -m exadem.contact_census SNAPSHOT SHAPE.shp [--radius-scale S]

SNAPSHOT: a LAMMPS `dump custom` text file with id x y z and the quaternion (quatw quati
quatj quatk, or c_q[1..4] of `compute q all property/atom qw qi qj qk`; the last
snapshot is used), or an ExaDEM ASCII ParaView particle file (.vtp/.vtu) with the
fields orient (or quaternion). Prints the counts by kind (vertex-vertex, vertex-edge,
vertex-face, edge-edge) under the three rules, and how many of ExaDEM's are no surface
minimum.
"""
import argparse
import math
import re
import sys

import numpy as np

from .shapes import read_shp

KINDS = ("vertex-vertex", "vertex-edge", "vertex-face", "edge-edge")


def rotation(q):
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


class Core:
    """A shape's core placed in space: vertices, edges, faces with outward normals, and
    for each vertex and edge the faces that hold it."""

    def __init__(self, shape, x, q):
        R = rotation(np.asarray(q, float))
        self.v = np.asarray(shape.vertices) @ R.T + np.asarray(x, float)
        self.edges = np.asarray(shape.edges)
        self.faces = [list(f) for f in shape.faces]
        center = self.v.mean(axis=0)
        self.normal = []
        for f in self.faces:
            p = self.v[f]
            n = np.cross(p[1] - p[0], p[2] - p[0])
            n /= np.linalg.norm(n)
            if n @ (p[0] - center) < 0:    # (a file may list a face clockwise)
                n = -n
                f.reverse()
            self.normal.append(n)
        self.vertex_faces = [[k for k, f in enumerate(self.faces) if v in f] for v in range(len(self.v))]
        self.edge_faces = [[k for k, f in enumerate(self.faces) if a in f and b in f] for a, b in self.edges]

    def surface_directions(self, faces, p):
        """Unit directions from p along the surface: towards each vertex of each face."""
        out = []
        for k in faces:
            for w in self.faces[k]:
                d = self.v[w] - p
                n = np.linalg.norm(d)
                if n > 1e-12:
                    out.append(d / n)
        return out


def _segment_point(a, b, p):
    u = b - a
    t = (p - a) @ u / (u @ u)
    return t, a + t * u


def _segments(a, b, c, d):
    u, v, w = b - a, d - c, a - c
    uu, uv, vv, uw, vw = u @ u, u @ v, v @ v, u @ w, v @ w
    det = uu * vv - uv * uv
    if det <= 1e-12 * uu * vv:
        return None
    s = (uv * vw - vv * uw) / det
    t = (uu * vw - uv * uw) / det
    return s, t, a + s * u, c + t * v


def _inside_face(core, k, p):
    f, n = core.faces[k], core.normal[k]
    m = len(f)
    for i in range(m):
        a, b = core.v[f[i]], core.v[f[(i + 1) % m]]
        if np.cross(b - a, p - a) @ n < 0:
            return False
    return True


def _is_surface_minimum(ci, fi_faces, p, cj, fj_faces, q, tol=1e-9):
    """Neither p (on core i, on the faces fi_faces) nor q can come closer to the other
    by a move along its own surface."""
    d = p - q
    slack = tol * np.linalg.norm(d)
    if any(u @ d < -slack for u in ci.surface_directions(fi_faces, p)):
        return False
    return not any(-(u @ d) < -slack for u in cj.surface_directions(fj_faces, q))


def closest_feature(core, p):
    """(kind, feature, distance) of the point of the core closest to p, p outside it:
    kind 0 a vertex, 1 an edge's interior, 2 a face's interior; None inside the core."""
    if all((p - core.v[f[0]]) @ n <= 0.0 for f, n in zip(core.faces, core.normal)):
        return None
    best = (0, int(np.argmin(np.linalg.norm(core.v - p, axis=1))), np.min(np.linalg.norm(core.v - p, axis=1)))
    for e, (e0, e1) in enumerate(core.edges):
        t, q = _segment_point(core.v[e0], core.v[e1], p)
        if 0.0 < t < 1.0 and np.linalg.norm(p - q) < best[2]:
            best = (1, e, np.linalg.norm(p - q))
    for k, (f, n) in enumerate(zip(core.faces, core.normal)):
        h = (p - core.v[f[0]]) @ n
        if 0.0 < h < best[2] and _inside_face(core, k, p - h * n):
            best = (2, k, h)
    return best


def pair_census(ci, cj, reach):
    """Counts by kind of the pair's feature contacts: (surface minima, vertices' closest
    points, ExaDEM's rule, ExaDEM's that are no surface minimum)."""
    minima, closest, exadem, spurious = [0] * 4, [0] * 4, [0] * 4, [0] * 4

    for a, b in ((ci, cj), (cj, ci)):
        for p in a.v:
            near = closest_feature(b, p)
            if near is not None and near[2] < reach and near[0] > 0:
                closest[near[0]] += 1
    for iv, p in enumerate(ci.v):
        near = closest_feature(cj, p)
        if near is not None and near[0] == 0 and near[2] < reach:
            back = closest_feature(ci, cj.v[near[1]])
            closest[0] += back is not None and back[0] == 0 and back[1] == iv

    def tally(kind, exa, mini):
        exadem[kind] += exa
        minima[kind] += mini
        spurious[kind] += exa and not mini
        if kind == 3:
            closest[kind] += mini

    for a, b in ((ci, cj), (cj, ci)):
        # vertex of a against edge and face of b (both ways); vertex-vertex once
        for iv, p in enumerate(a.v):
            for e, (e0, e1) in enumerate(b.edges):
                t, q = _segment_point(b.v[e0], b.v[e1], p)
                if not (0.0 < t < 1.0):
                    continue
                close = np.linalg.norm(p - q) < reach
                tally(1, close, close and _is_surface_minimum(a, a.vertex_faces[iv], p, b,
                                                              b.edge_faces[e], q))
            for k in range(len(b.faces)):
                h = (p - b.v[b.faces[k][0]]) @ b.normal[k]
                q = p - h * b.normal[k]
                if not _inside_face(b, k, q):
                    continue
                exa = abs(h) < reach
                mini = 0.0 < h < reach and _is_surface_minimum(a, a.vertex_faces[iv], p, b, [k], q)
                tally(2, exa, mini)
    for iv, p in enumerate(ci.v):
        for jv, q in enumerate(cj.v):
            close = np.linalg.norm(p - q) < reach
            tally(0, close, close and _is_surface_minimum(ci, ci.vertex_faces[iv], p, cj,
                                                          cj.vertex_faces[jv], q))
    for e, (a0, a1) in enumerate(ci.edges):
        for g, (b0, b1) in enumerate(cj.edges):
            r = _segments(ci.v[a0], ci.v[a1], cj.v[b0], cj.v[b1])
            if r is None or not (0.0 < r[0] < 1.0 and 0.0 < r[1] < 1.0):
                continue
            close = np.linalg.norm(r[2] - r[3]) < reach
            tally(3, close, close and _is_surface_minimum(ci, ci.edge_faces[e], r[2], cj,
                                                          cj.edge_faces[g], r[3]))
    return minima, closest, exadem, spurious


def close_pairs(x, cutoff, period=None, rows=256):
    """The pairs i < j of points closer than cutoff (the nearest image along the axes
    where period is > 0; numpy only), in order."""
    pairs = []
    for start in range(0, len(x), rows):
        d = x[start:start + rows, None, :] - x[None, :, :]
        if period is not None:
            per = np.asarray(period, float)
            d -= per * np.round(d / np.where(per > 0, per, 1.0))
        near = np.argwhere(np.einsum("ijk,ijk->ij", d, d) < cutoff * cutoff)
        pairs += [(start + a, b) for a, b in near if start + a < b]
    return pairs


def census(positions, quats, shape, box=None, periodic=(False, False, False)):
    """Counts by kind over a snapshot (one shape for all bodies): a dict with 'minima',
    'closest' (vertices' closest points), 'exadem', 'spurious' (ExaDEM's that are no
    surface minimum), 'pairs' (in contact by any rule) and 'pairs_closest', 'pairs_exadem'
    (with a contact by that rule)."""
    x = np.asarray(positions, float)
    bound = np.max(np.linalg.norm(np.asarray(shape.vertices), axis=1)) + shape.radius
    reach = 2.0 * shape.radius
    size = None
    if box is not None and any(periodic):
        size = np.where(periodic, np.asarray(box[1], float) - np.asarray(box[0], float), 0.0)
    out = {key: np.zeros(4, int) for key in ("minima", "closest", "exadem", "spurious")}
    out["pairs"] = out["pairs_closest"] = out["pairs_exadem"] = 0
    for i, j in close_pairs(x, 2.0 * bound, size):
        xj = x[j].copy()
        if size is not None:
            for k in range(3):
                if periodic[k]:
                    xj[k] -= size[k] * round((xj[k] - x[i][k]) / size[k])
        # (about body i: the first-order tests stay clear of the coordinates' round-off)
        m, c, e, s = pair_census(Core(shape, np.zeros(3), quats[i]), Core(shape, xj - x[i], quats[j]), reach)
        for key, v in (("minima", m), ("closest", c), ("exadem", e), ("spurious", s)):
            out[key] += v
        out["pairs"] += any(m) or any(c) or any(e)
        out["pairs_closest"] += any(c)
        out["pairs_exadem"] += any(e)
    return out


def read_lammps_dump(path):
    """The last snapshot of a dump custom file: positions, quaternions, box, periodicity."""
    lines = open(path).read().splitlines()
    starts = [k for k, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP")]
    s = starts[-1]
    n = int(lines[s + 3])
    bounds = lines[s + 4].split()[3:]
    box = np.array([[float(v) for v in lines[s + 5 + d].split()[:2]] for d in range(3)]).T
    cols = lines[s + 8].split()[2:]
    data = np.array([[float(v) for v in l.split()] for l in lines[s + 9:s + 9 + n]])
    c = {name: k for k, name in enumerate(cols)}
    x = data[:, [c["x"], c["y"], c["z"]]]
    names = next(group for group in (("quatw", "quati", "quatj", "quatk"), ("qw", "qi", "qj", "qk"),
                                     ("c_q[1]", "c_q[2]", "c_q[3]", "c_q[4]")) if group[0] in c)
    q = data[:, [c[name] for name in names]]
    return x, q, box, tuple(b == "pp" for b in bounds)


def read_paraview(path):
    """An ASCII ParaView particle file: the points and the orientation field (w x y z)."""
    text = open(path).read()

    def array(name_pattern):
        m = re.search(r"<DataArray[^>]*Name=\"(" + name_pattern + r")\"[^>]*>(.*?)</DataArray>", text, re.S)
        if not m:
            return None
        return m.group(1), np.array([float(v) for v in m.group(2).split()])

    m = re.search(r"<Points>\s*<DataArray[^>]*>(.*?)</DataArray>", text, re.S)
    if not m:
        sys.exit(f"{path}: no ASCII <Points> array (write it with binary: false)")
    x = np.array([float(v) for v in m.group(1).split()]).reshape(-1, 3)
    found = array("orient|orientation|quaternion")
    if found is None:
        sys.exit(f"{path}: no orient field")
    q = found[1].reshape(len(x), 4)
    return x, q


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("snapshot")
    ap.add_argument("shape")
    ap.add_argument("--periodic", default=None, help="for a ParaView file: e.g. 'fpf' and --box")
    ap.add_argument("--box", type=float, nargs=6, default=None, metavar=("XLO", "XHI", "YLO", "YHI", "ZLO", "ZHI"))
    opt = ap.parse_args(argv)
    shape = read_shp(opt.shape)[0]
    if opt.snapshot.endswith((".vtp", ".vtu")):
        x, q = read_paraview(opt.snapshot)
        box = np.array(opt.box).reshape(3, 2).T if opt.box else None
        periodic = tuple(c == "p" for c in opt.periodic) if opt.periodic else (False,) * 3
    else:
        x, q, box, periodic = read_lammps_dump(opt.snapshot)
    out = census(x, q, shape, box, periodic)
    print(f"{opt.snapshot}: {len(x)} bodies, {out['pairs']} pairs in contact")
    print("| rule | " + " | ".join(KINDS) + " | all |")
    print("|---|" + "---|" * 5)
    for name, key in (("surface minima", "minima"), ("vertices' closest points", "closest"),
                      ("ExaDEM 1.2's rule", "exadem"),
                      ("ExaDEM's, no surface minimum", "spurious")):
        v = out[key]
        print(f"| {name} | " + " | ".join(str(int(c)) for c in v) + f" | {int(v.sum())} |")


if __name__ == "__main__":
    main()
