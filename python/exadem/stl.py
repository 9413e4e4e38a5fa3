# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""STL files of equipment for fix exadem/wall/mesh: a triangulated plane, a drum with caps,
a conical hopper with its outlet, a funnel, a flat-bottomed silo.

    PYTHONPATH=python python3 -m exadem.stl drum OUT.stl --radius R --length L [--facets N]
        [--axis y] [--center X Y Z] [--segments K] [--no-caps] [--binary]
    PYTHONPATH=python python3 -m exadem.stl hopper OUT.stl --top-radius RT --outlet-radius RO
        --height H [--facets N] [--binary]
    PYTHONPATH=python python3 -m exadem.stl funnel OUT.stl --top-radius RT --outlet-radius RO
        --height H --spout S [--facets N] [--binary]
    PYTHONPATH=python python3 -m exadem.stl plane OUT.stl --size LX LY --cells NX NY [--binary]

Each function returns the triangles as an (n, 3, 3) array (corner, coordinate); write()
saves them as ASCII or binary STL. The mesh walls are two-sided, so the corners' order
(the facet normal) does not matter to them; it is kept outward-consistent anyway, as
other readers expect.
"""
import argparse
import math
import struct

import numpy as np


def write(path, triangles, binary=False, name="exadem"):
    """Save triangles ((n, 3, 3)) as an STL file."""
    tri = np.asarray(triangles, dtype=float)
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    length = np.linalg.norm(normals, axis=1)
    normals = normals / np.where(length > 0, length, 1.0)[:, None]
    if binary:
        with open(path, "wb") as out:
            out.write(name.encode()[:80].ljust(80, b" "))
            out.write(struct.pack("<I", len(tri)))
            for n, t in zip(normals, tri):
                out.write(struct.pack("<12fH", *n, *t.ravel(), 0))
        return
    with open(path, "w") as out:
        out.write(f"solid {name}\n")
        for n, t in zip(normals, tri):
            out.write(f"  facet normal {n[0]:.17g} {n[1]:.17g} {n[2]:.17g}\n    outer loop\n")
            for c in t:
                out.write(f"      vertex {c[0]:.17g} {c[1]:.17g} {c[2]:.17g}\n")
            out.write("    endloop\n  endfacet\n")
        out.write(f"endsolid {name}\n")


def read(path):
    """The triangles of an STL file (ASCII or binary) as an (n, 3, 3) array."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) >= 84:
        count = struct.unpack("<I", data[80:84])[0]
        if len(data) == 84 + 50 * count and (not data.startswith(b"solid") or b"\0" in data):
            rec = np.frombuffer(data[84:], dtype=np.dtype([("n", "<3f4"), ("v", "<9f4"), ("a", "<u2")]))
            return rec["v"].astype(float).reshape(-1, 3, 3)
    words = data.decode().split()
    corners = [[float(w) for w in words[k + 1:k + 4]] for k, w in enumerate(words) if w == "vertex"]
    return np.array(corners, dtype=float).reshape(-1, 3, 3)


def plane(size=(1.0, 1.0), cells=(1, 1), origin=(0.0, 0.0, 0.0), jitter=0.0, seed=1):
    """The rectangle [0, LX] x [0, LY] (shifted by origin) at z = origin z, normal +z, as
    2 NX NY triangles. jitter moves the inner grid points in the plane at random by up to
    that fraction of a cell, for irregular triangulations."""
    (lx, ly), (nx, ny) = size, cells
    xs, ys = np.linspace(0.0, lx, nx + 1), np.linspace(0.0, ly, ny + 1)
    grid = np.zeros((nx + 1, ny + 1, 3))
    grid[..., 0], grid[..., 1] = np.meshgrid(xs, ys, indexing="ij")
    if jitter:
        rng = np.random.default_rng(seed)
        inner = grid[1:-1, 1:-1]
        inner[..., 0] += jitter * lx / nx * rng.uniform(-1, 1, inner.shape[:2])
        inner[..., 1] += jitter * ly / ny * rng.uniform(-1, 1, inner.shape[:2])
    grid += np.asarray(origin, dtype=float)
    tris = []
    for i in range(nx):
        for j in range(ny):
            a, b, c, d = grid[i, j], grid[i + 1, j], grid[i + 1, j + 1], grid[i, j + 1]
            if (i + j) % 2:    # alternate diagonals: corners shared by 4 and by 8 triangles
                tris += [(a, b, c), (a, c, d)]
            else:
                tris += [(a, b, d), (b, c, d)]
    return np.array(tris)


def _frame(axis):
    """Unit axis and two unit vectors across it (right-handed)."""
    a = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}.get(axis, axis)
    a = np.asarray(a, dtype=float)
    a = a / np.linalg.norm(a)
    helper = np.array([1.0, 0, 0]) if abs(a[0]) < 0.9 else np.array([0, 1.0, 0])
    u = np.cross(helper, a)
    u /= np.linalg.norm(u)
    return a, u, np.cross(a, u)


def _ring(center, radius, along, facets, axis):
    a, u, w = _frame(axis)
    phi = 2 * math.pi * np.arange(facets) / facets
    return (np.asarray(center, dtype=float) + along * a +
            radius * (np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * w))


def _band(ring_lo, ring_hi):
    """The triangles between two rings of the same count (facing away from the axis for
    rings ordered along it)."""
    n = len(ring_lo)
    tris = []
    for k in range(n):
        m = (k + 1) % n
        tris += [(ring_lo[k], ring_lo[m], ring_hi[m]), (ring_lo[k], ring_hi[m], ring_hi[k])]
    return tris


def _disk(center, ring, facing_along):
    """A fan from center to ring; facing_along: the normal along +axis."""
    n = len(ring)
    tris = [(center, ring[k], ring[(k + 1) % n]) for k in range(n)]
    return [t if facing_along else (t[0], t[2], t[1]) for t in tris]


def drum(radius, length, facets=360, axis="y", center=(0.0, 0.0, 0.0), caps=True, segments=1):
    """A cylinder of facets flat facets per turn (its corners on the circle of radius),
    from -length/2 to +length/2 along axis about center, each facet cut into segments
    along the axis, closed by two flat caps."""
    a = _frame(axis)[0]
    rings = [_ring(center, radius, (k / segments - 0.5) * length, facets, axis) for k in range(segments + 1)]
    lo, hi = rings[0], rings[-1]
    tris = [t for k in range(segments) for t in _band(rings[k], rings[k + 1])]
    if caps:
        c = np.asarray(center, dtype=float)
        tris += _disk(c - 0.5 * length * a, lo, False) + _disk(c + 0.5 * length * a, hi, True)
    return np.array(tris)


def hopper(top_radius, outlet_radius, height, facets=72, axis="z", center=(0.0, 0.0, 0.0)):
    """A conical hopper: the cone from the outlet circle (radius outlet_radius, at center)
    up to the top circle (top_radius, height above), open at both ends."""
    rings = [_ring(center, outlet_radius, 0.0, facets, axis),
             _ring(center, top_radius, height, facets, axis)]
    return np.array(_band(*rings))


def funnel(top_radius, outlet_radius, height, spout, facets=72, axis="z", center=(0.0, 0.0, 0.0)):
    """A funnel: the cone of hopper() above a straight spout of the outlet's radius, spout
    long, below it (the spout's lower end at center)."""
    rings = [_ring(center, outlet_radius, 0.0, facets, axis),
             _ring(center, outlet_radius, spout, facets, axis),
             _ring(center, top_radius, spout + height, facets, axis)]
    return np.array(_band(rings[0], rings[1]) + _band(rings[1], rings[2]))


def disk(radius, facets=72, axis="z", center=(0.0, 0.0, 0.0)):
    """A flat disk (a fan of facets triangles) across axis at center: the lid or the
    gate of an outlet of the other pieces of the same facets."""
    return np.array(_disk(np.asarray(center, dtype=float), _ring(center, radius, 0.0, facets, axis), True))


def silo(radius, height, outlet_radius, facets=72, axis="z", center=(0.0, 0.0, 0.0)):
    """A flat-bottomed cylindrical silo: the mantle of radius from the bottom (at center)
    up to height, and the bottom, an annulus around a circular outlet of outlet_radius."""
    rings = [_ring(center, outlet_radius, 0.0, facets, axis), _ring(center, radius, 0.0, facets, axis),
             _ring(center, radius, height, facets, axis)]
    return np.array(_band(rings[0], rings[1]) + _band(rings[1], rings[2]))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="kind", required=True)
    for kind in ("drum", "hopper", "funnel", "plane"):
        s = sub.add_parser(kind)
        s.add_argument("out")
        s.add_argument("--binary", action="store_true")
        if kind == "plane":
            s.add_argument("--size", type=float, nargs=2, required=True)
            s.add_argument("--cells", type=int, nargs=2, required=True)
            continue
        s.add_argument("--facets", type=int, default=360 if kind == "drum" else 72)
        s.add_argument("--axis", default="y" if kind == "drum" else "z")
        s.add_argument("--center", type=float, nargs=3, default=(0.0, 0.0, 0.0),
                       help="the drum's center, or the outlet's (default 0 0 0)")
        if kind == "drum":
            s.add_argument("--radius", type=float, required=True)
            s.add_argument("--length", type=float, required=True)
            s.add_argument("--segments", type=int, default=1, help="pieces of each facet along the axis")
            s.add_argument("--no-caps", action="store_true")
        else:
            s.add_argument("--top-radius", type=float, required=True)
            s.add_argument("--outlet-radius", type=float, required=True)
            s.add_argument("--height", type=float, required=True)
            if kind == "funnel":
                s.add_argument("--spout", type=float, required=True)
    args = p.parse_args(argv)
    if args.kind == "drum":
        tris = drum(args.radius, args.length, args.facets, args.axis, args.center, not args.no_caps,
                    args.segments)
    elif args.kind == "hopper":
        tris = hopper(args.top_radius, args.outlet_radius, args.height, args.facets, args.axis, args.center)
    elif args.kind == "funnel":
        tris = funnel(args.top_radius, args.outlet_radius, args.height, args.spout, args.facets, args.axis,
                      args.center)
    else:
        tris = plane(tuple(args.size), tuple(args.cells))
    write(args.out, tris, binary=args.binary)
    print(f"{args.out}: {len(tris)} triangles")


if __name__ == "__main__":
    main()
