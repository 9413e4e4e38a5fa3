# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Shape library of PKG-EXADEM: sphero-polyhedra in the Rockable/ExaDEM `.shp` format.

    PYTHONPATH=python python3 -m exadem.shapes info FILE.shp [--resolution N] [--qmc-points N]

A sphero-polyhedron is a core (vertices, edges, faces) swept by a sphere of radius r, the
Minkowski radius: the body is the set of points within r of the core. A sphere is one vertex;
a spherocylinder two vertices and one edge; "sticks" such as ExaDEM's alpha3 cross are vertices
and edges without faces.

Contents
  Shape                     one shape with every field of the format (kept for writing back)
  read_shp / write_shp      the `.shp` format (format_shp gives the text)
  tetrahedron, cube, octahedron, dodecahedron, icosahedron, box, sphere, spherocylinder,
  hull_shape                generators (edge length a, centred at the origin, faces
                            counter-clockwise seen from outside, each edge listed once)
  convex_hull               convex hull of a point set as polygonal faces
  validate_core             the checks below; returns the outward faces and notes
  mass_properties           volume, centroid, inertia per unit mass of the ROUNDED body
  rounded_surface_mesh      closed, outward triangulated surface of the rounded body
  mesh_moments              volume and moments of a closed triangle mesh (divergence theorem)
  obb                       oriented bounding box of the rounded body
  with_mass_properties      copy of a shape with preCompDone y and computed mass fields

Mass properties (uniform density), `mass_properties(shape, method=...)`:
  "exact"   convex core with closed faces. The rounded body of a convex polyhedron P splits
            into disjoint pieces: P itself; one prism per face (the face extruded by r along its
            outward normal); one cylindrical wedge per edge (radius r, length the edge length,
            angle the exterior dihedral angle between the normals of the two faces); one
            spherical sector per vertex (radius r, over the cone of the vertex's outward normal
            directions, a spherical polygon whose corners are the normals of the faces around
            the vertex). Zeroth, first and second moments of every piece are closed forms:
            simplex fans for the core and the faces; the wedge integrated in its own frame;
            for a vertex sector the solid angle of its spherical polygon (Van Oosterom and
            Strackee 1983, fan of spherical triangles) and the integral of the unit vector
            over it (Arvo 1995: half the sum over the polygon's arcs of arc angle times the
            arc plane's unit normal pointing into the polygon). The vertex cones of a convex
            polyhedron tile the sphere, so the sectors' second moments about their own
            vertices add up to (4/15) pi r^5 * identity; their zeroth and first moments
            enter the shift to the common origin. The volume equals Steiner's formula
            V + A r + (sum over edges of L * angle / 2) r^2 + (4/3) pi r^3.
  "mesh"    the same body integrated over `rounded_surface_mesh(shape, resolution)` by the
            divergence theorem (cubic integrands, exact Gauss rule on each triangle). It is an
            independent check: it converges to the exact values as O(resolution^-2).
  "closed"  one vertex (sphere) or two vertices and one edge (spherocylinder).
  "qmc"     shapes without faces (sticks, clusters of spheres; possibly non-convex): a
            randomised quasi-Monte Carlo estimate. The bounding box of the body is sampled by
            a Halton sequence (bases 2, 3, 5) under K Cranley-Patterson shifts drawn from a
            fixed seed, so the result is deterministic. Each shift gives an independent
            estimate; the value is their mean and the stated error (`volume_error`,
            `moments_error`) is the standard error of that mean over the K shifts (one sigma,
            K - 1 degrees of freedom; defaults K = 16, N = 2^15 points per shift give about
            1e-3 relative for alpha3). It falls roughly as 1/N. The inertia tensor is
            unbiased; its sorted eigenvalues are not when moments are (nearly) equal, as
            for alpha3: noise splits them, so compare the tensor or its trace there.
  "auto"    (default) "closed" for a sphere or spherocylinder, "qmc" without faces, "exact"
            otherwise.
Inputs are validated before "exact" and "mesh": faces closed (each edge shared by exactly two
faces, each vertex on a face), faces planar and the core convex (every vertex on the inner side
of every face plane, within tol times the size of the core), a core of nonzero volume, and the
file's edge list equal to the edges of the faces. Face orientation is repaired: a face whose
normal points inwards is reversed (ExaDEM's own files mix both orientations), and the result
is recorded in `notes`. Violations raise ValueError. For a shape whose faces do not close but
whose vertices are in convex position, `hull=True` (or `shape.with_hull_faces()`) rebuilds the
faces from the convex hull of the vertices.

The `.shp` format as read here: each shape between a line "<" and a line ">"; one key per
line, keys in any order, each at most once: name, radius, preCompDone (y/n), nv N + N lines
"x y z", ne M + M lines "i j", nf K + K lines "n i1 ... in" (n >= 3), volume, I/m (3 values),
obb.extent, obb.center, obb.e1, obb.e2, obb.e3 (3 values each), position (3),
orientation (quaternion w x y z), OBBtreeLevel, MCnstep. Blank lines and trailing blanks are
allowed, fields may be absent (nv is required). `name` takes the rest of its line (ExaDEM
reads one token: keep names free of blanks). Errors raise ShpFormatError (a ValueError)
naming the file, the line and the field. Floats are written with repr, so a read/write/read
round trip keeps every value exactly.
"""
import argparse
import math
import os
import re
import sys
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

__all__ = [
    "Shape", "ShpFormatError", "read_shp", "write_shp", "format_shp",
    "tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron", "box", "sphere",
    "spherocylinder", "hull_shape", "convex_hull", "validate_core", "MassProperties",
    "mass_properties",
    "rounded_surface_mesh", "mesh_moments", "mesh_is_closed", "OBB", "obb",
    "with_mass_properties", "quaternion_from_matrix", "matrix_from_quaternion", "main",
]

# --------------------------------------------------------------------------------------------
# Shape
# --------------------------------------------------------------------------------------------

# optional per-shape fields of the format: key -> (attribute, number of values, kind)
_OPTIONAL_FIELDS = {
    "preCompDone": ("precomp_done", 1, "yn"),
    "volume": ("volume", 1, "float"),
    "I/m": ("inertia_per_mass", 3, "float"),
    "obb.extent": ("obb_extent", 3, "float"),
    "obb.center": ("obb_center", 3, "float"),
    "obb.e1": ("obb_e1", 3, "float"),
    "obb.e2": ("obb_e2", 3, "float"),
    "obb.e3": ("obb_e3", 3, "float"),
    "position": ("position", 3, "float"),
    "orientation": ("orientation", 4, "float"),
    "OBBtreeLevel": ("obb_tree_level", 1, "int"),
    "MCnstep": ("mc_nstep", 1, "int"),
}
_GEOMETRY_KEYS = ("nv", "ne", "nf")
_KNOWN_KEYS = ("name", "radius") + _GEOMETRY_KEYS + tuple(_OPTIONAL_FIELDS)
# order used when writing a shape that was not read from a file
_CANONICAL_ORDER = ("name", "radius", "preCompDone", "nv", "ne", "nf", "obb.extent",
                    "obb.center", "obb.e1", "obb.e2", "obb.e3", "OBBtreeLevel", "position",
                    "orientation", "volume", "I/m", "MCnstep")


@dataclass(eq=False)
class Shape:
    """One sphero-polyhedron: core geometry, Minkowski radius and the format's optional fields.

    vertices (N, 3) float, edges (M, 2) int, faces: list of vertex-index lists (any n >= 3).
    Optional fields are None when absent. `key_order` is the order of the keys in the file
    the shape came from (None for a shape built in Python); writing follows it.
    """
    name: Optional[str] = "shape"
    radius: Optional[float] = 0.0
    vertices: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    edges: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), dtype=np.int64))
    faces: List[List[int]] = field(default_factory=list)
    precomp_done: Optional[bool] = None
    volume: Optional[float] = None
    inertia_per_mass: Optional[np.ndarray] = None
    obb_extent: Optional[np.ndarray] = None
    obb_center: Optional[np.ndarray] = None
    obb_e1: Optional[np.ndarray] = None
    obb_e2: Optional[np.ndarray] = None
    obb_e3: Optional[np.ndarray] = None
    position: Optional[np.ndarray] = None
    orientation: Optional[np.ndarray] = None
    obb_tree_level: Optional[int] = None
    mc_nstep: Optional[int] = None
    key_order: Optional[List[str]] = None
    origin: Optional[str] = None

    def __post_init__(self):
        self.vertices = np.asarray(self.vertices, dtype=float).reshape(-1, 3)
        self.edges = np.asarray(self.edges, dtype=np.int64).reshape(-1, 2)
        self.faces = [[int(i) for i in f] for f in self.faces]
        for attr, n in (("inertia_per_mass", 3), ("obb_extent", 3), ("obb_center", 3),
                        ("obb_e1", 3), ("obb_e2", 3), ("obb_e3", 3), ("position", 3),
                        ("orientation", 4)):
            value = getattr(self, attr)
            if value is not None:
                value = np.asarray(value, dtype=float).reshape(n)
                setattr(self, attr, value)

    @property
    def r(self) -> float:
        """Minkowski radius (0 when the field is absent)."""
        return float(self.radius) if self.radius is not None else 0.0

    @property
    def nv(self) -> int:
        return len(self.vertices)

    @property
    def ne(self) -> int:
        return len(self.edges)

    @property
    def nf(self) -> int:
        return len(self.faces)

    def copy(self) -> "Shape":
        def c(x):
            return None if x is None else np.array(x, copy=True)
        return Shape(name=self.name, radius=self.radius, vertices=self.vertices.copy(),
                     edges=self.edges.copy(), faces=[list(f) for f in self.faces],
                     precomp_done=self.precomp_done, volume=self.volume,
                     inertia_per_mass=c(self.inertia_per_mass), obb_extent=c(self.obb_extent),
                     obb_center=c(self.obb_center), obb_e1=c(self.obb_e1),
                     obb_e2=c(self.obb_e2), obb_e3=c(self.obb_e3), position=c(self.position),
                     orientation=c(self.orientation), obb_tree_level=self.obb_tree_level,
                     mc_nstep=self.mc_nstep,
                     key_order=None if self.key_order is None else list(self.key_order),
                     origin=self.origin)

    def equals(self, other: "Shape") -> bool:
        """True when every value of the format is identical (bit for bit)."""
        if not isinstance(other, Shape):
            return False
        if (self.name, self.radius, self.precomp_done, self.volume, self.obb_tree_level,
                self.mc_nstep) != (other.name, other.radius, other.precomp_done, other.volume,
                                   other.obb_tree_level, other.mc_nstep):
            return False
        if not (np.array_equal(self.vertices, other.vertices)
                and np.array_equal(self.edges, other.edges) and self.faces == other.faces):
            return False
        for attr in ("inertia_per_mass", "obb_extent", "obb_center", "obb_e1", "obb_e2",
                     "obb_e3", "position", "orientation"):
            a, b = getattr(self, attr), getattr(other, attr)
            if (a is None) != (b is None) or (a is not None and not np.array_equal(a, b)):
                return False
        return True

    __eq__ = equals
    __hash__ = None

    def face_edges(self) -> np.ndarray:
        """Undirected edges (i < j) of the faces, in order of first appearance."""
        return _edges_of_faces(self.faces)

    def with_hull_faces(self, tol: float = 1e-6) -> "Shape":
        """Copy whose vertices, edges and faces are those of the convex hull of the vertices.

        Vertices strictly inside the hull are dropped (so indices may change); the other
        fields are kept. Raises ValueError when the vertices span no volume.
        """
        faces = convex_hull(self.vertices, tol=tol)
        used = sorted({i for f in faces for i in f})
        remap = {old: new for new, old in enumerate(used)}
        out = self.copy()
        out.vertices = self.vertices[used].copy()
        out.faces = [[remap[i] for i in f] for f in faces]
        out.edges = _edges_of_faces(out.faces)
        return out

    def __repr__(self):
        return (f"Shape(name={self.name!r}, r={self.r!r}, nv={self.nv}, ne={self.ne}, "
                f"nf={self.nf})")


def _edges_of_faces(faces) -> np.ndarray:
    seen = {}
    for f in faces:
        k = len(f)
        for i in range(k):
            a, b = f[i], f[(i + 1) % k]
            key = (min(a, b), max(a, b))
            if key not in seen:
                seen[key] = len(seen)
    return np.array(list(seen), dtype=np.int64).reshape(-1, 2)


# --------------------------------------------------------------------------------------------
# Reading and writing .shp
# --------------------------------------------------------------------------------------------

class ShpFormatError(ValueError):
    """A malformed .shp input: `source`, `line` (1-based) and `field` name the place."""

    def __init__(self, source, line, fieldname, message):
        self.source, self.line, self.field = source, line, fieldname
        where = f"{source}:{line}" if line is not None else f"{source}"
        what = f"field '{fieldname}': " if fieldname else ""
        super().__init__(f"{where}: {what}{message}")


_FLOAT_RE = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")
_INT_RE = re.compile(r"^[+-]?\d+$")


def _is_text(src) -> bool:
    return isinstance(src, str) and ("\n" in src or src.lstrip().startswith("<")
                                     or src.strip() == "")


def read_shp(path_or_text) -> List[Shape]:
    """Read every shape of a .shp file (a path) or of .shp text (a string with a newline).

    Raises ShpFormatError (a ValueError) naming the file, the line and the field for: text
    outside a shape, a shape without '>' or without nv, a repeated key, an unknown key,
    non-numeric or non-finite values, a wrong number of values, counts that do not match
    the lines that follow, indices out of range, a repeated index in a face or an edge, a
    face with fewer than 3 vertices, a negative radius or volume, preCompDone other than y/n.
    """
    if _is_text(path_or_text):
        source, text = "<text>", path_or_text
    else:
        source = os.fspath(path_or_text)
        with open(source, "r") as fh:
            text = fh.read()
    lines = text.splitlines()
    shapes = []
    i, n = 0, len(lines)
    while i < n:
        stripped = lines[i].strip()
        if not stripped:
            i += 1
            continue
        if stripped != "<":
            raise ShpFormatError(source, i + 1, None,
                                 f"expected '<' to open a shape, found {stripped!r}")
        shape, i = _read_one_shape(lines, i, source)
        shapes.append(shape)
    return shapes


def _parse_float(tok, source, lineno, key):
    if not _FLOAT_RE.match(tok):
        raise ShpFormatError(source, lineno, key, f"non-numeric value {tok!r}")
    value = float(tok)
    if not math.isfinite(value):
        raise ShpFormatError(source, lineno, key, f"value {tok!r} is not finite")
    return value


def _parse_int(tok, source, lineno, key, what="integer"):
    if not _INT_RE.match(tok):
        raise ShpFormatError(source, lineno, key, f"expected an {what}, found {tok!r}")
    return int(tok)


def _read_one_shape(lines, start, source):
    """Parse the shape whose '<' is at index start; return (Shape, index after '>')."""
    n = len(lines)
    values = {}
    key_order = []
    key_line = {}
    vertices, edges, faces = None, [], []
    edge_lines, face_lines = [], []
    last_block = None
    i = start + 1
    while True:
        if i >= n:
            raise ShpFormatError(source, start + 1, None,
                                 "shape opened by '<' is not closed by '>'")
        toks = lines[i].split()
        if not toks:
            i += 1
            continue
        key, args, lineno = toks[0], toks[1:], i + 1
        if key == ">":
            if args:
                raise ShpFormatError(source, lineno, None, f"text after '>': {' '.join(args)!r}")
            i += 1
            break
        if key == "<":
            raise ShpFormatError(source, lineno, None,
                                 f"'<' inside the shape opened at line {start + 1} "
                                 "(missing '>')")
        if key not in _KNOWN_KEYS:
            if _FLOAT_RE.match(key) and last_block is not None:
                raise ShpFormatError(source, lineno, last_block[0],
                                     f"data line {lines[i].strip()!r} after the "
                                     f"{last_block[2]} lines declared at line {last_block[1]}"
                                     " (the count is too small)")
            raise ShpFormatError(source, lineno, key, "unknown key")
        if key in key_line:
            raise ShpFormatError(source, lineno, key,
                                 f"given twice (first at line {key_line[key]})")
        key_line[key] = lineno
        key_order.append(key)
        last_block = None
        i += 1
        if key == "name":
            if not args:
                raise ShpFormatError(source, lineno, key, "missing value")
            values["name"] = " ".join(args)
        elif key == "radius":
            if len(args) != 1:
                raise ShpFormatError(source, lineno, key, f"expects 1 value, got {len(args)}")
            r = _parse_float(args[0], source, lineno, key)
            if r < 0:
                raise ShpFormatError(source, lineno, key, f"negative radius {args[0]}")
            values["radius"] = r
        elif key in _GEOMETRY_KEYS:
            if len(args) != 1:
                raise ShpFormatError(source, lineno, key,
                                     f"expects one count, got {len(args)} values")
            count = _parse_int(args[0], source, lineno, key, "integer count")
            if count < 0 or (key == "nv" and count == 0):
                raise ShpFormatError(source, lineno, key,
                                     f"count must be {'>= 1' if key == 'nv' else '>= 0'}, "
                                     f"got {count}")
            block, i = _read_block(lines, i, count, key, lineno, source)
            last_block = (key, lineno, count)
            if key == "nv":
                vertices = np.array([[_parse_float(t, source, ln, "nv") for t in toks_]
                                     for ln, toks_ in block], dtype=float).reshape(-1, 3)
            elif key == "ne":
                for ln, toks_ in block:
                    edges.append([_parse_int(t, source, ln, "ne", "integer vertex index")
                                  for t in toks_])
                    edge_lines.append(ln)
            else:
                for ln, toks_ in block:
                    m = _parse_int(toks_[0], source, ln, "nf", "integer vertex count")
                    if m < 3:
                        raise ShpFormatError(source, ln, "nf",
                                             f"a face needs at least 3 vertices, got {m}")
                    if len(toks_) - 1 != m:
                        raise ShpFormatError(source, ln, "nf",
                                             f"face declares {m} vertices but lists "
                                             f"{len(toks_) - 1}")
                    faces.append([_parse_int(t, source, ln, "nf", "integer vertex index")
                                  for t in toks_[1:]])
                    face_lines.append(ln)
        else:
            attr, nvals, kind = _OPTIONAL_FIELDS[key]
            if len(args) != nvals:
                raise ShpFormatError(source, lineno, key,
                                     f"expects {nvals} value{'s' if nvals > 1 else ''}, "
                                     f"got {len(args)}")
            if kind == "yn":
                if args[0] not in ("y", "n", "Y", "N"):
                    raise ShpFormatError(source, lineno, key, f"expects y or n, got {args[0]!r}")
                values[attr] = args[0] in ("y", "Y")
            elif kind == "int":
                v = _parse_int(args[0], source, lineno, key)
                if v < 0:
                    raise ShpFormatError(source, lineno, key, f"must be >= 0, got {v}")
                values[attr] = v
            else:
                vals = [_parse_float(t, source, lineno, key) for t in args]
                if key == "volume" and vals[0] < 0:
                    raise ShpFormatError(source, lineno, key, f"negative volume {args[0]}")
                values[attr] = vals[0] if nvals == 1 else np.array(vals)
    close_line = i  # 1-based line number of '>'
    if vertices is None:
        raise ShpFormatError(source, start + 1, "nv",
                             f"missing (shape lines {start + 1}-{close_line})")
    nv = len(vertices)
    for ln, (a, b) in zip(edge_lines, edges):
        for idx in (a, b):
            if not 0 <= idx < nv:
                raise ShpFormatError(source, ln, "ne",
                                     f"vertex index {idx} out of range 0..{nv - 1}")
        if a == b:
            raise ShpFormatError(source, ln, "ne", f"edge joins vertex {a} to itself")
    seen_edges = {}
    for ln, (a, b) in zip(edge_lines, edges):
        k = (min(a, b), max(a, b))
        if k in seen_edges:
            raise ShpFormatError(source, ln, "ne",
                                 f"edge {a} {b} already listed at line {seen_edges[k]}")
        seen_edges[k] = ln
    for ln, f in zip(face_lines, faces):
        for idx in f:
            if not 0 <= idx < nv:
                raise ShpFormatError(source, ln, "nf",
                                     f"vertex index {idx} out of range 0..{nv - 1}")
        if len(set(f)) != len(f):
            raise ShpFormatError(source, ln, "nf", f"repeated vertex in face {f}")
    shape = Shape(name=values.get("name"), radius=values.get("radius"), vertices=vertices,
                  edges=np.array(edges, dtype=np.int64).reshape(-1, 2), faces=faces,
                  key_order=key_order, origin=f"{source}:{start + 1}",
                  **{attr: values.get(attr) for attr, _, _ in _OPTIONAL_FIELDS.values()})
    return shape, i


def _read_block(lines, i, count, key, key_lineno, source):
    """Collect `count` non-blank data lines after a count key.

    Returns (list of (line number, tokens), next index). A line that starts with a known key
    or '<' / '>' before `count` lines were read means the count is wrong.
    """
    expected = {"nv": 3, "ne": 2}.get(key)
    what = {"nv": "vertex", "ne": "edge", "nf": "face"}[key]
    block = []
    n = len(lines)
    while len(block) < count:
        if i >= n:
            raise ShpFormatError(source, key_lineno, key,
                                 f"declares {count} {what} lines but the file ends after "
                                 f"{len(block)}")
        toks = lines[i].split()
        if not toks:
            i += 1
            continue
        if toks[0] in _KNOWN_KEYS or toks[0] in ("<", ">"):
            raise ShpFormatError(source, key_lineno, key,
                                 f"declares {count} {what} lines but {len(block)} follow "
                                 f"(line {i + 1} {lines[i].strip()!r} ends the block)")
        if expected is not None and len(toks) != expected:
            raise ShpFormatError(source, i + 1, key,
                                 f"{what} line needs {expected} values, got {len(toks)}: "
                                 f"{lines[i].strip()!r}")
        block.append((i + 1, toks))
        i += 1
    return block, i


def _fmt(x) -> str:
    return repr(float(x))


def _shape_lines(shape: Shape) -> List[str]:
    present = {"nv"}
    if shape.name is not None:
        present.add("name")
    if shape.radius is not None:
        present.add("radius")
    for key, (attr, _, _) in _OPTIONAL_FIELDS.items():
        if getattr(shape, attr) is not None:
            present.add(key)
    order = list(shape.key_order) if shape.key_order is not None else list(_CANONICAL_ORDER)
    if shape.key_order is None:
        present.update(("ne", "nf"))
    else:
        if shape.ne:
            present.add("ne")
        if shape.nf:
            present.add("nf")
        present.update(k for k in ("ne", "nf") if k in shape.key_order)
    order += [k for k in _CANONICAL_ORDER if k not in order]
    out = ["<"]
    for key in order:
        if key not in present:
            continue
        if key == "name":
            out.append(f"name {shape.name}")
        elif key == "radius":
            out.append(f"radius {_fmt(shape.radius)}")
        elif key == "nv":
            out.append(f"nv {shape.nv}")
            out += [" ".join(_fmt(c) for c in v) for v in shape.vertices]
        elif key == "ne":
            out.append(f"ne {shape.ne}")
            out += [f"{a} {b}" for a, b in shape.edges]
        elif key == "nf":
            out.append(f"nf {shape.nf}")
            out += [" ".join(str(x) for x in [len(f)] + list(f)) for f in shape.faces]
        else:
            attr, nvals, kind = _OPTIONAL_FIELDS[key]
            value = getattr(shape, attr)
            if kind == "yn":
                out.append(f"{key} {'y' if value else 'n'}")
            elif kind == "int":
                out.append(f"{key} {int(value)}")
            elif nvals == 1:
                out.append(f"{key} {_fmt(value)}")
            else:
                out.append(f"{key} " + " ".join(_fmt(c) for c in value))
    out.append(">")
    return out


def format_shp(shapes) -> str:
    """The .shp text of one shape or a list of shapes."""
    if isinstance(shapes, Shape):
        shapes = [shapes]
    lines = []
    for s in shapes:
        lines += _shape_lines(s)
    return "\n".join(lines) + "\n"


def write_shp(shapes, path) -> None:
    """Write one shape or a list of shapes to a .shp file (floats with repr: exact)."""
    with open(path, "w") as fh:
        fh.write(format_shp(shapes))


# --------------------------------------------------------------------------------------------
# Convex hull and generators
# --------------------------------------------------------------------------------------------

def convex_hull(points, tol: float = 1e-9) -> List[List[int]]:
    """Faces of the convex hull of `points` as polygons (coplanar triangles merged).

    Each face lists the indices of all points lying on its plane (within tol times the size
    of the point set), ordered counter-clockwise seen from outside. Brute force over point
    triples, meant for the few tens of vertices of a particle shape. Raises ValueError when
    the points span no volume.
    """
    P = np.asarray(points, dtype=float).reshape(-1, 3)
    n = len(P)
    if n < 4:
        raise ValueError(f"convex hull: needs at least 4 points, got {n}")
    scale = float(np.linalg.norm(P.max(0) - P.min(0)))
    if scale == 0.0:
        raise ValueError("convex hull: all points coincide")
    eps = tol * scale
    planes = {}
    for i in range(n - 2):
        for j in range(i + 1, n - 1):
            ks = np.arange(j + 1, n)
            normals = np.cross(P[j] - P[i], P[ks] - P[i])
            norms = np.linalg.norm(normals, axis=1)
            ok = norms > eps * scale
            if not ok.any():
                continue
            normals = normals[ok] / norms[ok, None]
            heights = (P - P[i]) @ normals.T          # (n, len(ks))
            above = (heights > eps).any(0)
            below = (heights < -eps).any(0)
            for col in np.nonzero(above != below)[0]:
                nrm = normals[col] if below[col] else -normals[col]
                on = tuple(np.nonzero(np.abs(heights[:, col]) <= eps)[0])
                if on not in planes:
                    planes[on] = nrm
    if not planes:
        raise ValueError("convex hull: the points are coplanar (no volume)")
    faces = []
    for on, nrm in planes.items():
        # refit the plane normal to all its points, then order them around it
        Q = P[list(on)]
        c = Q.mean(0)
        u = Q[0] - c
        u -= (u @ nrm) * nrm
        u /= np.linalg.norm(u)
        v = np.cross(nrm, u)
        ang = np.arctan2((Q - c) @ v, (Q - c) @ u)
        faces.append([on[k] for k in np.argsort(ang)])
    faces.sort(key=lambda f: (min(f), f))
    return faces


def hull_shape(points, radius: float = 0.0, name: str = "hull") -> Shape:
    """Shape from the convex hull of points (interior points dropped)."""
    s = Shape(name=name, radius=float(radius), vertices=points)
    return s.with_hull_faces()


def _solid(name, vertices, radius):
    if radius < 0:
        raise ValueError(f"{name}: negative Minkowski radius {radius}")
    faces = convex_hull(vertices)
    return Shape(name=name, radius=float(radius), vertices=vertices, faces=faces,
                 edges=_edges_of_faces(faces))


def _check_length(name, a):
    if not (a > 0 and math.isfinite(a)):
        raise ValueError(f"{name}: edge length must be positive, got {a}")


def tetrahedron(a: float = 1.0, radius: float = 0.0) -> Shape:
    """Regular tetrahedron of edge a centred at the origin."""
    _check_length("tetrahedron", a)
    s = a / (2.0 * math.sqrt(2.0))
    V = s * np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=float)
    return _solid("Tetrahedron", V, radius)


def cube(a: float = 1.0, radius: float = 0.0) -> Shape:
    """Cube of edge a centred at the origin, faces normal to the axes."""
    _check_length("cube", a)
    return box(a, a, a, radius, name="Cube")


def box(lx: float, ly: float, lz: float, radius: float = 0.0, name: str = "Box") -> Shape:
    """Rectangular box lx x ly x lz centred at the origin, faces normal to the axes."""
    for L in (lx, ly, lz):
        _check_length("box", L)
    V = 0.5 * np.array([[sx * lx, sy * ly, sz * lz] for sx in (-1, 1) for sy in (-1, 1)
                        for sz in (-1, 1)], dtype=float)
    return _solid(name, V, radius)


def octahedron(a: float = 1.0, radius: float = 0.0) -> Shape:
    """Regular octahedron of edge a centred at the origin, vertices on the axes."""
    _check_length("octahedron", a)
    s = a / math.sqrt(2.0)
    V = s * np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]],
                     dtype=float)
    return _solid("Octahedron", V, radius)


_PHI = (1.0 + math.sqrt(5.0)) / 2.0


def icosahedron(a: float = 1.0, radius: float = 0.0) -> Shape:
    """Regular icosahedron of edge a centred at the origin."""
    _check_length("icosahedron", a)
    pts = []
    for s1 in (-1, 1):
        for s2 in (-1, 1):
            p = (0.0, s1 * 1.0, s2 * _PHI)
            pts += [p, (p[1], p[2], p[0]), (p[2], p[0], p[1])]
    return _solid("Icosahedron", 0.5 * a * np.array(pts), radius)


def dodecahedron(a: float = 1.0, radius: float = 0.0) -> Shape:
    """Regular dodecahedron of edge a centred at the origin."""
    _check_length("dodecahedron", a)
    pts = [(sx, sy, sz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    for s1 in (-1, 1):
        for s2 in (-1, 1):
            p = (0.0, s1 / _PHI, s2 * _PHI)
            pts += [p, (p[1], p[2], p[0]), (p[2], p[0], p[1])]
    return _solid("Dodecahedron", 0.5 * a * _PHI * np.array(pts), radius)


def sphere(radius: float = 1.0) -> Shape:
    """Sphere: one vertex at the origin, no edges, no faces."""
    if not radius > 0:
        raise ValueError(f"sphere: radius must be positive, got {radius}")
    return Shape(name="Sphere", radius=float(radius), vertices=[[0.0, 0.0, 0.0]])


def spherocylinder(length: float, radius: float, name: str = "Spherocylinder") -> Shape:
    """Spherocylinder (capsule): an edge of the given length along x, centred, swept by r."""
    _check_length("spherocylinder", length)
    if not radius > 0:
        raise ValueError(f"spherocylinder: radius must be positive, got {radius}")
    h = 0.5 * length
    return Shape(name=name, radius=float(radius), vertices=[[-h, 0, 0], [h, 0, 0]],
                 edges=[[0, 1]])


# --------------------------------------------------------------------------------------------
# Convex core: validation and topology
# --------------------------------------------------------------------------------------------

class _Core:
    """Validated convex core: outward faces, unit normals, edges with their two faces and
    the faces around each vertex in counter-clockwise order seen from outside."""


def _newell(P):
    """Area vector (twice the area times the unit normal) of a polygon, by Newell's rule."""
    Q = np.roll(P, -1, axis=0)
    return np.cross(P, Q).sum(axis=0)


def _analyse_core(shape: Shape, tol: float = 1e-6) -> _Core:
    name = shape.name if shape.name is not None else "shape"
    label = f"shape {name!r}" + (f" ({shape.origin})" if shape.origin else "")
    V = shape.vertices
    faces = [list(f) for f in shape.faces]
    if not faces:
        raise ValueError(f"{label}: no faces")
    hint = " (hull=True rebuilds the faces from the convex hull of the vertices)"
    for k, f in enumerate(faces):
        if len(f) < 3 or len(set(f)) != len(f):
            raise ValueError(f"{label}: face {k} {f} needs at least 3 distinct vertices")
        for i in f:
            if not 0 <= i < len(V):
                raise ValueError(f"{label}: face {k} has vertex index {i} out of range")
    used = sorted({i for f in faces for i in f})
    if len(used) != len(V):
        missing = sorted(set(range(len(V))) - set(used))
        raise ValueError(f"{label}: vertices {missing} belong to no face: faces not closed"
                         + hint)
    # closed: every undirected edge in exactly two faces
    incidence = {}
    for k, f in enumerate(faces):
        m = len(f)
        for i in range(m):
            a, b = f[i], f[(i + 1) % m]
            incidence.setdefault((min(a, b), max(a, b)), []).append(k)
    for e, fl in incidence.items():
        if len(fl) != 2:
            raise ValueError(f"{label}: faces not closed: edge {e[0]}-{e[1]} belongs to "
                             f"{len(fl)} face{'s' if len(fl) != 1 else ''} ({fl})" + hint)
    scale = float(np.linalg.norm(V.max(0) - V.min(0)))
    if scale == 0:
        raise ValueError(f"{label}: all vertices coincide")
    eps = tol * scale
    centre = V.mean(axis=0)
    normals = np.zeros((len(faces), 3))
    points = np.zeros((len(faces), 3))
    reversed_faces = []
    for k, f in enumerate(faces):
        P = V[f]
        av = _newell(P)
        area2 = float(np.linalg.norm(av))
        if area2 <= eps * eps:
            raise ValueError(f"{label}: face {k} {f} has zero area")
        nrm = av / area2
        p = P.mean(axis=0)
        if nrm @ (p - centre) < 0:
            reversed_faces.append(k)
            nrm = -nrm
        normals[k], points[k] = nrm, p
    notes = []
    if reversed_faces and len(reversed_faces) == len(faces):
        notes.append("all faces were oriented inwards: reversed")
    elif reversed_faces:
        notes.append(f"{len(reversed_faces)} of {len(faces)} faces were oriented inwards: "
                     f"reversed ({reversed_faces})")
    for k in reversed_faces:
        faces[k] = faces[k][::-1]
    for k, f in enumerate(faces):
        dev = np.abs((V[f] - points[k]) @ normals[k])
        if dev.max() > eps:
            j = f[int(dev.argmax())]
            raise ValueError(f"{label}: face {k} {shape.faces[k]} is not planar: vertex {j} "
                             f"is {dev.max():.3g} off its plane (tolerance {eps:.3g})")
        out = (V - points[k]) @ normals[k]
        if out.max() > eps:
            j = int(out.argmax())
            raise ValueError(f"{label}: core not convex: vertex {j} lies {out.max():.3g} "
                             f"outside the plane of face {k} {shape.faces[k]} "
                             f"(tolerance {eps:.3g})")
    depth = (points - centre) @ normals.T
    if np.diag(depth).min() <= eps:
        raise ValueError(f"{label}: core has zero volume (flat)")
    # orientation consistency: each edge traversed once each way
    directed = {}
    for k, f in enumerate(faces):
        m = len(f)
        for i in range(m):
            d = (f[i], f[(i + 1) % m])
            if d in directed:
                raise ValueError(f"{label}: faces {directed[d]} and {k} traverse edge "
                                 f"{d[0]}->{d[1]} the same way (inconsistent orientation)")
            directed[d] = k
    # the file's edge list must be the faces' edges
    listed = {(min(a, b), max(a, b)) for a, b in shape.edges}
    if listed and listed != set(incidence):
        miss = sorted(set(incidence) - listed)
        extra = sorted(listed - set(incidence))
        raise ValueError(f"{label}: edge list differs from the edges of the faces "
                         f"(missing {miss}, not on any face {extra})")
    edges = np.array(sorted(incidence), dtype=np.int64).reshape(-1, 2)
    edge_faces = np.array([[directed[(a, b)], directed[(b, a)]] for a, b in edges])
    edge_index = {(int(a), int(b)): e for e, (a, b) in enumerate(edges)}
    # faces (and the edges between them) around each vertex, CCW seen from outside
    at_vertex = {v: [] for v in range(len(V))}
    for k, f in enumerate(faces):
        for v in f:
            at_vertex[v].append(k)
    cycles = []
    for v in range(len(V)):
        fl = at_vertex[v]
        order, between = [fl[0]], []
        while True:
            f = faces[order[-1]]
            w = f[(f.index(v) + 1) % len(f)]
            g = directed[(w, v)]
            between.append(edge_index[(min(v, w), max(v, w))])
            if g == order[0]:
                break
            if g in order or len(order) > len(fl):
                raise ValueError(f"{label}: faces around vertex {v} do not form one fan")
            order.append(g)
        if len(order) != len(fl):
            raise ValueError(f"{label}: vertex {v} is not manifold (its faces form several "
                             "fans)")
        nrm = normals[order]
        axis = nrm.sum(axis=0)
        turn = sum(np.linalg.det(np.array([axis, nrm[i], nrm[(i + 1) % len(order)]]))
                   for i in range(len(order)))
        if turn < 0:
            # reverse the cycle; edge i joins faces i and i+1
            order = order[::-1]
            between = list(np.roll(between[::-1], -1))
        cycles.append((order, [int(e) for e in between]))
    core = _Core()
    core.label, core.vertices, core.faces, core.normals = label, V, faces, normals
    core.edges, core.edge_faces, core.cycles, core.notes = edges, edge_faces, cycles, notes
    core.scale, core.eps = scale, eps
    return core


def validate_core(shape: Shape, tol: float = 1e-6):
    """Check a faced shape as the exact method does; return (outward faces, notes).

    The faces come back counter-clockwise seen from outside (reversed where the input had
    them inwards; `notes` says which). Raises ValueError naming the defect: faces not closed,
    a vertex on no face, a non-planar face, a non-convex or flat core, an edge list that
    differs from the faces' edges.
    """
    core = _analyse_core(shape, tol)
    return [list(f) for f in core.faces], list(core.notes)


# --------------------------------------------------------------------------------------------
# Mass properties
# --------------------------------------------------------------------------------------------

@dataclass
class MassProperties:
    """Mass properties of the rounded body for a uniform density.

    inertia: 3x3 inertia tensor per unit mass about the centroid; principal_moments sorted
    ascending; principal_axes: 3x3, column k the axis of principal_moments[k] (right-handed).
    volume_error / moments_error: one-sigma error of the qmc estimate (0 otherwise).
    details: the exact method's pieces (core volume, Steiner terms, solid-angle sum).
    """
    volume: float
    centroid: np.ndarray
    inertia: np.ndarray
    principal_moments: np.ndarray
    principal_axes: np.ndarray
    method: str
    volume_error: float = 0.0
    moments_error: np.ndarray = field(default_factory=lambda: np.zeros(3))
    notes: List[str] = field(default_factory=list)
    details: dict = field(default_factory=dict)


def _finish(volume, m1, m2, origin, method, **kw) -> MassProperties:
    """Mass properties from the moments (about `origin`): M0, M1 = int x, M2 = int x x^T."""
    if not volume > 0:
        raise ValueError(f"{method}: zero volume")
    c = m1 / volume
    S = m2 - volume * np.outer(c, c)
    S = 0.5 * (S + S.T)
    J = (np.trace(S) * np.eye(3) - S) / volume
    w, R = np.linalg.eigh(J)
    if np.linalg.det(R) < 0:
        R[:, 2] = -R[:, 2]
    return MassProperties(volume=float(volume), centroid=c + origin, inertia=J,
                          principal_moments=w, principal_axes=R, method=method, **kw)


def _tri_moments(A, B, C):
    """Signed tetra (origin, A, B, C) moments summed: volume, first, second."""
    det = np.einsum("ij,ij->i", A, np.cross(B, C))
    vol = det / 6.0
    S = A + B + C
    m1 = (vol[:, None] * S).sum(0) / 4.0
    m2 = np.einsum("i,ij,ik->jk", vol / 20.0, A, A) + np.einsum("i,ij,ik->jk", vol / 20.0, B, B)
    m2 += np.einsum("i,ij,ik->jk", vol / 20.0, C, C) + np.einsum("i,ij,ik->jk", vol / 20.0, S, S)
    return vol.sum(), m1, m2


def _angle(u, v):
    return math.atan2(float(np.linalg.norm(np.cross(u, v))), float(u @ v))


def _exact(shape: Shape, tol: float) -> MassProperties:
    core = _analyse_core(shape, tol)
    r = shape.r
    origin = core.vertices.mean(axis=0)
    V = core.vertices - origin
    N = core.normals
    vol = 0.0
    m1 = np.zeros(3)
    m2 = np.zeros((3, 3))
    area_total = 0.0
    # core polyhedron and face prisms, from the fan triangles of each face
    core_vol = 0.0
    for k, f in enumerate(core.faces):
        P = V[f]
        A = np.repeat(P[:1], len(f) - 2, axis=0)
        B, C = P[1:-1], P[2:]
        cv, c1, c2 = _tri_moments(A, B, C)
        core_vol += cv
        vol += cv
        m1 += c1
        m2 += c2
        n = N[k]
        ta = 0.5 * np.cross(B - A, C - A) @ n          # triangle areas
        S = A + B + C
        F0 = ta.sum()
        F1 = (ta[:, None] * S).sum(0) / 3.0
        F2 = (np.einsum("i,ij,ik->jk", ta, A, A) + np.einsum("i,ij,ik->jk", ta, B, B)
              + np.einsum("i,ij,ik->jk", ta, C, C) + np.einsum("i,ij,ik->jk", ta, S, S)) / 12.0
        area_total += F0
        vol += r * F0
        m1 += r * F1 + 0.5 * r * r * F0 * n
        m2 += (r * F2 + 0.5 * r * r * (np.outer(F1, n) + np.outer(n, F1))
               + r ** 3 / 3.0 * F0 * np.outer(n, n))
    # edge wedges
    edge_term = 0.0
    for (a, b), (f, g) in zip(core.edges, core.edge_faces):
        pa, pb = V[a], V[b]
        L = float(np.linalg.norm(pb - pa))
        d = (pb - pa) / L
        e1 = N[f] - (N[f] @ d) * d
        e1 /= np.linalg.norm(e1)
        ng = N[g] - (N[g] @ d) * d
        ng /= np.linalg.norm(ng)
        theta = _angle(e1, ng)
        edge_term += 0.5 * L * theta
        if theta < 1e-12 or r == 0.0:
            continue
        e2 = ng - (ng @ e1) * e1
        e2 /= np.linalg.norm(e2)
        mid = 0.5 * (pa + pb)
        w0 = 0.5 * L * theta * r * r
        q1 = L * r ** 3 / 3.0 * (math.sin(theta) * e1 + (1.0 - math.cos(theta)) * e2)
        c2, s2 = 0.5 * theta + 0.25 * math.sin(2 * theta), 0.5 * theta - 0.25 * math.sin(2 * theta)
        cs = 0.5 * math.sin(theta) ** 2
        q2 = (L ** 3 / 12.0) * (0.5 * r * r * theta) * np.outer(d, d)
        q2 += L * r ** 4 / 4.0 * (c2 * np.outer(e1, e1) + s2 * np.outer(e2, e2)
                                  + cs * (np.outer(e1, e2) + np.outer(e2, e1)))
        vol += w0
        m1 += w0 * mid + q1
        m2 += w0 * np.outer(mid, mid) + np.outer(mid, q1) + np.outer(q1, mid) + q2
    # vertex sectors: solid angle and integral of the unit vector over each normal cone
    omega_total = 0.0
    u_total = np.zeros(3)
    for v, (order, _) in enumerate(core.cycles):
        nrm = [N[order[0]]]
        for k in order[1:]:
            if _angle(nrm[-1], N[k]) > 1e-12:
                nrm.append(N[k])
        while len(nrm) > 1 and _angle(nrm[-1], nrm[0]) <= 1e-12:
            nrm.pop()
        if len(nrm) < 3:
            continue
        omega = 0.0
        n0 = nrm[0]
        for i in range(1, len(nrm) - 1):
            a_, b_ = nrm[i], nrm[i + 1]
            num = float(np.linalg.det(np.array([n0, a_, b_])))
            den = 1.0 + n0 @ a_ + a_ @ b_ + b_ @ n0
            omega += 2.0 * math.atan2(num, den)
        U = np.zeros(3)
        for i in range(len(nrm)):
            a_, b_ = nrm[i], nrm[(i + 1) % len(nrm)]
            m = np.cross(a_, b_)
            U += 0.5 * _angle(a_, b_) * m / np.linalg.norm(m)
        omega_total += omega
        u_total += U
        if r == 0.0:
            continue
        p = V[v]
        w0 = r ** 3 / 3.0 * omega
        q1 = r ** 4 / 4.0 * U
        vol += w0
        m1 += w0 * p + q1
        m2 += w0 * np.outer(p, p) + np.outer(p, q1) + np.outer(q1, p)
    # second moments of all sectors about their own vertices: the cones tile the sphere
    m2 += (4.0 / 15.0) * math.pi * r ** 5 * np.eye(3)
    if abs(omega_total - 4 * math.pi) > 1e-5 * 4 * math.pi or np.linalg.norm(u_total) > 1e-5:
        raise ValueError(f"{core.label}: vertex normal cones do not tile the sphere "
                         f"(solid angles sum to {omega_total:.9g}, expected 4 pi)")
    details = dict(core_volume=core_vol, area=area_total, edge_term=edge_term,
                   solid_angle_sum=omega_total,
                   steiner_volume=core_vol + area_total * r + edge_term * r * r
                   + 4.0 / 3.0 * math.pi * r ** 3)
    return _finish(vol, m1, m2, origin, "exact", notes=list(core.notes), details=details)


def _closed_form(shape: Shape) -> MassProperties:
    r = shape.r
    if r <= 0:
        raise ValueError(f"shape {shape.name!r}: a sphere or stick needs a positive radius")
    if shape.nv == 1:
        vol = 4.0 / 3.0 * math.pi * r ** 3
        J = 0.4 * r * r * np.eye(3)
        return MassProperties(volume=vol, centroid=shape.vertices[0].copy(), inertia=J,
                              principal_moments=np.full(3, 0.4 * r * r),
                              principal_axes=np.eye(3), method="closed (sphere)")
    pa, pb = shape.vertices[0], shape.vertices[1]
    L = float(np.linalg.norm(pb - pa))
    if L == 0.0:
        s = Shape(name=shape.name, radius=r, vertices=[pa])
        return _closed_form(s)
    d = (pb - pa) / L
    vc = math.pi * r * r * L                 # cylinder
    vs = 4.0 / 3.0 * math.pi * r ** 3        # two hemispherical caps
    vol = vc + vs
    # about the axis: disk moments; across it: cylinder + caps shifted by the parallel axis
    i_axis = (vc * r * r / 2.0 + vs * 0.4 * r * r) / vol
    i_perp = (vc * (L * L / 12.0 + r * r / 4.0)
              + vs * (0.4 * r * r + L * L / 4.0 + 3.0 * L * r / 8.0)) / vol
    J = i_perp * (np.eye(3) - np.outer(d, d)) + i_axis * np.outer(d, d)
    w, R = np.linalg.eigh(J)
    if np.linalg.det(R) < 0:
        R[:, 2] = -R[:, 2]
    return MassProperties(volume=vol, centroid=0.5 * (pa + pb), inertia=J,
                          principal_moments=w, principal_axes=R,
                          method="closed (spherocylinder)")


def _halton(n, base, start=1):
    idx = np.arange(start, start + n, dtype=np.int64)
    out = np.zeros(n)
    f = 1.0 / base
    while idx.any():
        out += f * (idx % base)
        idx //= base
        f /= base
    return out


def _skeleton_distance2(X, verts, segs):
    """Squared distance from points X to the nearest vertex or edge segment."""
    d2 = np.full(len(X), np.inf)
    for p in verts:
        d2 = np.minimum(d2, ((X - p) ** 2).sum(1))
    for a, b in segs:
        ab = b - a
        t = np.clip(((X - a) @ ab) / (ab @ ab), 0.0, 1.0)
        d2 = np.minimum(d2, ((X - a - t[:, None] * ab) ** 2).sum(1))
    return d2


def _qmc(shape: Shape, points: int, replicates: int, seed: int) -> MassProperties:
    if shape.nf:
        raise ValueError(f"shape {shape.name!r}: the qmc estimate handles vertices and edges "
                         "only (shapes without faces)")
    r = shape.r
    if r <= 0:
        raise ValueError(f"shape {shape.name!r}: a shape without faces needs a positive radius")
    if replicates < 2:
        raise ValueError("qmc: needs at least 2 replicates for an error estimate")
    verts = shape.vertices
    segs = [(verts[a], verts[b]) for a, b in shape.edges if a != b]
    lo, hi = verts.min(0) - r, verts.max(0) + r
    centre = 0.5 * (lo + hi)
    size = hi - lo
    box_vol = float(np.prod(size))
    base = np.stack([_halton(points, 2), _halton(points, 3), _halton(points, 5)], axis=1)
    shifts = np.random.default_rng(seed).random((replicates, 3))
    est = []
    for s in shifts:
        U = (base + s) % 1.0
        X = lo + U * size
        inside = _skeleton_distance2(X, verts, segs) <= r * r
        Y = X[inside] - centre
        w = box_vol / points
        est.append((w * inside.sum(), w * Y.sum(0), w * Y.T @ Y))
    vols = np.array([e[0] for e in est])
    m1 = np.mean([e[1] for e in est], axis=0)
    m2 = np.mean([e[2] for e in est], axis=0)
    moments = np.array([_finish(e[0], e[1], e[2], centre, "qmc").principal_moments
                        for e in est])
    res = _finish(vols.mean(), m1, m2, centre, "qmc")
    res.volume_error = float(vols.std(ddof=1) / math.sqrt(replicates))
    res.moments_error = moments.std(axis=0, ddof=1) / math.sqrt(replicates)
    res.notes.append(f"randomised QMC: {replicates} shifted Halton sets of {points} points; "
                     "errors are one-sigma standard errors of the mean")
    return res


def mass_properties(shape: Shape, method: str = "auto", tol: float = 1e-6,
                    resolution: int = 16, hull: bool = False, qmc_points: int = 1 << 15,
                    qmc_replicates: int = 16, seed: int = 2025) -> MassProperties:
    """Volume, centroid and inertia per unit mass of the rounded body (uniform density).

    method: "auto", "exact", "mesh" (integration over rounded_surface_mesh at `resolution`),
    "closed" (sphere, spherocylinder) or "qmc" (see the module docstring). hull=True rebuilds
    the faces from the convex hull of the vertices first. tol: relative tolerance of the
    planarity and convexity checks.
    """
    if hull:
        shape = shape.with_hull_faces(tol=tol)
    if method == "auto":
        if shape.nf == 0:
            simple = shape.nv == 1 or (shape.nv == 2 and shape.ne == 1)
            method = "closed" if simple else "qmc"
        else:
            method = "exact"
    if method == "exact":
        return _exact(shape, tol)
    if method == "mesh":
        pts, tris = rounded_surface_mesh(shape, resolution, tol=tol)
        vol, m1, m2, origin = _mesh_moments_about(pts, tris)
        return _finish(vol, m1, m2, origin, f"mesh (resolution {resolution})")
    if method == "closed":
        if shape.nf or not (shape.nv == 1 or (shape.nv == 2 and shape.ne == 1)):
            raise ValueError(f"shape {shape.name!r}: closed forms cover one vertex (sphere) or "
                             "two vertices and one edge (spherocylinder)")
        return _closed_form(shape)
    if method == "qmc":
        return _qmc(shape, qmc_points, qmc_replicates, seed)
    raise ValueError(f"mass_properties: unknown method {method!r} "
                     "(auto, exact, mesh, closed, qmc)")


# --------------------------------------------------------------------------------------------
# Surface mesh of the rounded body
# --------------------------------------------------------------------------------------------

def _slerp(p, q, t):
    th = _angle(p, q)
    if th < 1e-12:
        w = (1 - t) * p + t * q
    else:
        w = (math.sin((1 - t) * th) * p + math.sin(t * th) * q) / math.sin(th)
    return w / np.linalg.norm(w)


class _MeshBuilder:
    def __init__(self):
        self.index = {}
        self.points = []
        self.tris = []

    def point(self, key, xyz):
        k = self.index.get(key)
        if k is None:
            k = self.index[key] = len(self.points)
            self.points.append(np.asarray(xyz, dtype=float))
        return k

    def tri(self, i, j, k, outward):
        if i == j or j == k or k == i:
            return
        P = self.points
        nrm = np.cross(P[j] - P[i], P[k] - P[i])
        if nrm @ outward < 0:
            j, k = k, j
        self.tris.append((i, j, k))

    def result(self):
        pts = np.array(self.points, dtype=float).reshape(-1, 3)
        tris = np.array(self.tris, dtype=np.int64).reshape(-1, 3)
        return pts, tris


def _arc_segments(theta, resolution):
    return max(1, int(math.ceil(resolution * theta / (0.5 * math.pi) - 1e-9)))


def rounded_surface_mesh(shape: Shape, resolution: int = 8, tol: float = 1e-6):
    """Closed, outward-oriented triangle mesh (points (P, 3), triangles (T, 3)) of the
    rounded body's surface, every point on the exact surface.

    Convex core with faces: each face offset by r along its normal, a cylindrical strip
    along each edge, a spherical patch at each vertex; arcs are cut into
    ceil(resolution * angle / 90 degrees) segments and vertex patches into as many rings.
    A sphere or spherocylinder (no faces): latitude-longitude rings, `resolution` segments
    per quarter circle. Points are shared between pieces (no duplicates); with r = 0 the
    mesh is the triangulated core. Other shapes without faces (unions of sticks) raise
    ValueError.
    """
    if resolution < 1:
        raise ValueError(f"rounded_surface_mesh: resolution must be >= 1, got {resolution}")
    if shape.nf == 0:
        return _capsule_mesh(shape, resolution)
    core = _analyse_core(shape, tol)
    r = shape.r
    V, N = core.vertices, core.normals
    mb = _MeshBuilder()
    angle_tol = 1e-8
    # coplanar neighbouring faces share offset points: merge faces across flat edges
    parent = list(range(len(core.faces)))

    def root(k):
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    theta_e = np.array([_angle(N[f], N[g]) for f, g in core.edge_faces])
    for (f, g), th in zip(core.edge_faces, theta_e):
        if th < angle_tol:
            parent[root(f)] = root(g)

    def key_face(v, f):
        return ("v", v) if r == 0 else ("f", v, root(f))

    def fpoint(v, f):
        return mb.point(key_face(v, f), V[v] + r * N[root(f)])

    for k, f in enumerate(core.faces):
        ids = [fpoint(v, k) for v in f]
        for i in range(1, len(f) - 1):
            mb.tri(ids[0], ids[i], ids[i + 1], N[k])
    if r > 0:
        # edge strips; arcs[e] = directions from the normal of edge_faces[e][0] to [1]
        arcs = {}
        for e, ((a, b), (f, g)) in enumerate(zip(core.edges, core.edge_faces)):
            if theta_e[e] < angle_tol:
                continue
            nf_, ng_ = N[root(f)], N[root(g)]
            k = _arc_segments(theta_e[e], resolution)
            dirs = [nf_] + [_slerp(nf_, ng_, j / k) for j in range(1, k)] + [ng_]
            arcs[e] = dirs

            def apoint(v, j, e=e, f=f, g=g, k=k, dirs=dirs):
                if j == 0:
                    return fpoint(v, f)
                if j == k:
                    return fpoint(v, g)
                return mb.point(("e", e, j, v), V[v] + r * dirs[j])
            for j in range(k):
                out = dirs[j] + dirs[j + 1]
                a0, a1, b0, b1 = apoint(a, j), apoint(a, j + 1), apoint(b, j), apoint(b, j + 1)
                mb.tri(a0, b0, b1, out)
                mb.tri(a0, b1, a1, out)
        # vertex patches
        for v, (order, between) in enumerate(core.cycles):
            bkeys, bdirs = [], []
            m = len(order)
            for i in range(m):
                f, g = order[i], order[(i + 1) % m]
                e = between[i]
                if e not in arcs:
                    continue
                dirs = arcs[e]
                k = len(dirs) - 1
                forward = root(core.edge_faces[e][0]) == root(f)
                seq = range(k) if forward else range(k, 0, -1)
                for j in seq:
                    if j == 0 or j == k:
                        ff = core.edge_faces[e][0] if j == 0 else core.edge_faces[e][1]
                        bkeys.append(fpoint(v, ff))
                    else:
                        bkeys.append(mb.point(("e", e, j, v), V[v] + r * dirs[j]))
                    bdirs.append(dirs[j])
            if len(bkeys) < 3:
                continue
            centre = np.sum(bdirs, axis=0)
            centre /= np.linalg.norm(centre)
            spread = max(_angle(centre, d) for d in bdirs)
            levels = _arc_segments(spread, resolution)
            c = mb.point(("c", v), V[v] + r * centre)
            rings = []
            for lev in range(1, levels):
                t = lev / levels
                rings.append([mb.point(("p", v, lev, j), V[v] + r * _slerp(centre, d, t))
                              for j, d in enumerate(bdirs)])
            rings.append(bkeys)
            nb = len(bkeys)
            P = mb.points
            for j in range(nb):
                jn = (j + 1) % nb
                i0, i1 = rings[0][j], rings[0][jn]
                mb.tri(c, i0, i1, P[c] + P[i0] + P[i1] - 3 * V[v])
                for lev in range(len(rings) - 1):
                    p0, p1 = rings[lev][j], rings[lev][jn]
                    q0, q1 = rings[lev + 1][j], rings[lev + 1][jn]
                    out = P[p0] + P[q1] - 2 * V[v]
                    mb.tri(p0, q0, q1, out)
                    mb.tri(p0, q1, p1, out)
    return mb.result()


def _capsule_mesh(shape: Shape, resolution: int):
    r = shape.r
    simple = shape.nv == 1 or (shape.nv == 2 and shape.ne == 1)
    if not simple:
        raise ValueError(f"shape {shape.name!r}: surface mesh needs faces, or one vertex "
                         "(sphere), or two vertices and one edge (spherocylinder)")
    if r <= 0:
        raise ValueError(f"shape {shape.name!r}: a sphere or stick needs a positive radius")
    pa = shape.vertices[0]
    pb = shape.vertices[1] if shape.nv == 2 else pa
    axis = pb - pa
    L = float(np.linalg.norm(axis))
    d = axis / L if L > 0 else np.array([0.0, 0.0, 1.0])
    u = np.cross(d, [1.0, 0.0, 0.0])
    if np.linalg.norm(u) < 0.5:
        u = np.cross(d, [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    w = np.cross(d, u)
    nlon = 4 * resolution
    mb = _MeshBuilder()
    phis = 2 * math.pi * np.arange(nlon) / nlon

    def ring(centre, polar, tag):
        # polar angle from +d; 0 and pi are the poles
        if abs(math.sin(polar)) < 1e-15:
            p = centre + r * math.cos(polar) * d
            return [mb.point((tag, "pole"), p)] * nlon
        return [mb.point((tag, j), centre + r * (math.cos(polar) * d + math.sin(polar)
                                                 * (math.cos(ph) * u + math.sin(ph) * w)))
                for j, ph in enumerate(phis)]
    rings = []
    # cap at pb (polar 0 .. pi/2), then cap at pa (pi/2 .. pi); equators joined by the tube
    for i in range(resolution + 1):
        rings.append((pb, ring(pb, 0.5 * math.pi * i / resolution, ("b", i))))
    start = 1 if L == 0 else 0
    for i in range(start, resolution + 1):
        rings.append((pa, ring(pa, 0.5 * math.pi * (1 + i / resolution), ("a", i))))
    P = mb.points
    for (_, r0), (_, r1) in zip(rings[:-1], rings[1:]):
        for j in range(nlon):
            jn = (j + 1) % nlon
            p0, p1, q0, q1 = r0[j], r0[jn], r1[j], r1[jn]
            # outward: away from the nearest point of the axis segment
            cen = 0.25 * (P[p0] + P[p1] + P[q0] + P[q1])
            t = 0.0 if L == 0 else np.clip((cen - pa) @ d / L, 0.0, 1.0)
            out = cen - (pa + t * axis)
            mb.tri(p0, q0, q1, out)
            mb.tri(p0, q1, p1, out)
    return mb.result()


def mesh_is_closed(triangles) -> bool:
    """True when every directed edge occurs once and its reverse once (closed, consistent)."""
    T = np.asarray(triangles)
    directed = np.concatenate([T[:, [0, 1]], T[:, [1, 2]], T[:, [2, 0]]])
    keys = {tuple(e) for e in directed.tolist()}
    if len(keys) != len(directed):
        return False
    return all((b, a) in keys for a, b in keys)


# Gauss rule on the reference triangle from a collapsed square (Duffy), 3 x 3 points:
# exact for polynomials of degree <= 5 in the triangle, the cubic moment integrands included.
_GL_X, _GL_W = np.polynomial.legendre.leggauss(3)
_GL_X, _GL_W = 0.5 * (_GL_X + 1.0), 0.5 * _GL_W
_TRI_S, _TRI_T = np.meshgrid(_GL_X, _GL_X, indexing="ij")
_TRI_L1 = _TRI_S.ravel()
_TRI_L2 = ((1.0 - _TRI_S) * _TRI_T).ravel()
_TRI_W = (np.outer(_GL_W, _GL_W) * (1.0 - _TRI_S)).ravel()   # sums to 1/2


def _mesh_moments_about(points, triangles):
    pts = np.asarray(points, dtype=float)
    T = np.asarray(triangles, dtype=np.int64)
    origin = pts.mean(axis=0)
    P = pts - origin
    A, B, C = P[T[:, 0]], P[T[:, 1]], P[T[:, 2]]
    nA = np.cross(B - A, C - A)        # outward normal times twice the area
    # quadrature points X[q, t, :] and weights (area element folded into nA)
    X = (A[None] + _TRI_L1[:, None, None] * (B - A)[None]
         + _TRI_L2[:, None, None] * (C - A)[None])
    # int over a triangle of g n dA = nA * (sum of _TRI_W g) since nA = 2 * area * n.
    # divergence theorem: V = 1/3 int x.n ; int x_i = 1/2 int x_i^2 n_i ;
    # int x_i^2 = 1/3 int x_i^3 n_i ; int x_i x_j = int x_i x_j x_k n_k (k != i, j)
    def surf(fvals):
        return float((_TRI_W[:, None] * fvals).sum())
    xn = np.einsum("qtj,tj->qt", X, nA)
    vol = surf(xn) / 3.0
    m1 = np.array([surf(X[..., i] ** 2 * nA[None, :, i]) / 2.0 for i in range(3)])
    m2 = np.zeros((3, 3))
    for i in range(3):
        m2[i, i] = surf(X[..., i] ** 3 * nA[None, :, i]) / 3.0
    for i, j, k in ((0, 1, 2), (0, 2, 1), (1, 2, 0)):
        m2[i, j] = m2[j, i] = surf(X[..., i] * X[..., j] * X[..., k] * nA[None, :, k])
    return vol, m1, m2, origin


def mesh_moments(points, triangles):
    """Volume, first moment int x dV and second moment int x x^T dV (about the coordinate
    origin) of the solid bounded by a closed, outward triangle mesh (divergence theorem)."""
    vol, m1, m2, o = _mesh_moments_about(points, triangles)
    m2o = m2 + np.outer(o, m1) + np.outer(m1, o) + vol * np.outer(o, o)
    return vol, m1 + vol * o, m2o


# --------------------------------------------------------------------------------------------
# Oriented bounding box
# --------------------------------------------------------------------------------------------

@dataclass
class OBB:
    """Oriented box: centre, half-lengths `extent` along the unit axes e1, e2, e3."""
    center: np.ndarray
    extent: np.ndarray
    e1: np.ndarray
    e2: np.ndarray
    e3: np.ndarray
    axes_from: str

    @property
    def axes(self) -> np.ndarray:
        return np.stack([self.e1, self.e2, self.e3], axis=1)

    @property
    def volume(self) -> float:
        return float(8.0 * np.prod(self.extent))


def obb(shape: Shape, props: Optional[MassProperties] = None) -> OBB:
    """Oriented bounding box of the rounded body (its extent includes r).

    Candidate axes: the principal axes of inertia (computed unless given in props), the
    principal axes of the vertex cloud (PCA) and the coordinate axes; the smallest box wins
    (degenerate inertia, as for regular solids, leaves the principal axes undetermined).
    """
    r = shape.r
    V = shape.vertices
    candidates = []
    if props is None:
        try:
            props = mass_properties(shape)
        except ValueError:
            props = None
    if props is not None:
        candidates.append(("principal axes", props.principal_axes))
    if len(V) > 1:
        X = V - V.mean(0)
        _, R = np.linalg.eigh(X.T @ X)
        R = R[:, ::-1].copy()
        if np.linalg.det(R) < 0:
            R[:, 2] = -R[:, 2]
        candidates.append(("vertex PCA", R))
    candidates.append(("coordinate axes", np.eye(3)))
    best = None
    for label, R in candidates:
        proj = V @ R
        lo, hi = proj.min(0) - r, proj.max(0) + r
        ext = 0.5 * (hi - lo)
        vol = float(np.prod(ext))
        if best is None or vol < best[0] * (1.0 - 1e-9):
            best = (vol, label, R, R @ (0.5 * (lo + hi)), ext)
    _, label, R, centre, ext = best
    return OBB(center=centre, extent=ext, e1=R[:, 0].copy(), e2=R[:, 1].copy(),
               e3=R[:, 2].copy(), axes_from=label)


# --------------------------------------------------------------------------------------------
# Rotations
# --------------------------------------------------------------------------------------------

def matrix_from_quaternion(q) -> np.ndarray:
    """Rotation matrix of the quaternion (w, x, y, z) (normalised first)."""
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def quaternion_from_matrix(R) -> np.ndarray:
    """Unit quaternion (w, x, y, z), w >= 0, of a rotation matrix."""
    R = np.asarray(R, dtype=float)
    tr = np.trace(R)
    cands = [1 + tr, 1 + 2 * R[0, 0] - tr, 1 + 2 * R[1, 1] - tr, 1 + 2 * R[2, 2] - tr]
    k = int(np.argmax(cands))
    s = 2.0 * math.sqrt(max(cands[k], 0.0))
    if k == 0:
        q = [s / 4, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    elif k == 1:
        q = [(R[2, 1] - R[1, 2]) / s, s / 4, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s]
    elif k == 2:
        q = [(R[0, 2] - R[2, 0]) / s, (R[0, 1] + R[1, 0]) / s, s / 4, (R[1, 2] + R[2, 1]) / s]
    else:
        q = [(R[1, 0] - R[0, 1]) / s, (R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, s / 4]
    q = np.array(q)
    q /= np.linalg.norm(q)
    return -q if q[0] < 0 else q


def with_mass_properties(shape: Shape, **kwargs) -> Shape:
    """Copy of `shape` with preCompDone y and volume, I/m (principal, ascending), obb.*,
    position (centroid) and orientation (quaternion whose matrix has the principal axes as
    columns) computed by mass_properties(shape, **kwargs)."""
    p = mass_properties(shape, **kwargs)
    b = obb(shape, p)
    out = shape.copy()
    out.precomp_done = True
    out.volume = p.volume
    out.inertia_per_mass = p.principal_moments.copy()
    out.obb_extent, out.obb_center = b.extent.copy(), b.center.copy()
    out.obb_e1, out.obb_e2, out.obb_e3 = b.e1.copy(), b.e2.copy(), b.e3.copy()
    out.position = p.centroid.copy()
    out.orientation = quaternion_from_matrix(p.principal_axes)
    if out.key_order is not None:
        for key in ("preCompDone", "volume", "I/m", "obb.extent", "obb.center", "obb.e1",
                    "obb.e2", "obb.e3", "position", "orientation"):
            if key not in out.key_order:
                out.key_order.append(key)
    return out


# --------------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------------

def _rel(a, b):
    return (a - b) / b if b != 0 else float("nan")


def _info(path, resolution, qmc_points, out=None):
    out = sys.stdout if out is None else out
    shapes = read_shp(path)
    for s in shapes:
        print(f"{s.name}  r={s.r!r}  nv={s.nv} ne={s.ne} nf={s.nf}", file=out)
        notes = []
        hull = False
        try:
            p = mass_properties(s, qmc_points=qmc_points)
        except ValueError as exc:
            try:
                p = mass_properties(s, hull=True)
                hull = True
                notes.append(f"faces rebuilt from the convex hull: {exc}")
            except ValueError:
                print(f"  cannot compute mass properties: {exc}", file=out)
                continue
        notes += p.notes
        print(f"  method {p.method}", file=out)
        for n in notes:
            print(f"  note: {n}", file=out)
        err = f" +- {p.volume_error:.2g}" if p.volume_error else ""
        line = f"  volume    computed {p.volume:.9g}{err}"
        if s.precomp_done and s.volume is not None:
            line += f"   file {s.volume!r}   rel.diff {_rel(s.volume, p.volume):+.3e}"
        print(line, file=out)
        im = " ".join(f"{x:.9g}" for x in p.principal_moments)
        if p.volume_error:
            im += " +- " + " ".join(f"{x:.2g}" for x in p.moments_error)
        line = f"  I/m       computed {im}"
        if s.precomp_done and s.inertia_per_mass is not None:
            fi = np.sort(s.inertia_per_mass)
            rd = " ".join(f"{_rel(a, b):+.3e}" for a, b in zip(fi, p.principal_moments))
            line += ("   file (sorted) " + " ".join(repr(float(x)) for x in fi)
                     + f"   rel.diff {rd}")
        print(line, file=out)
        if p.method == "exact":
            mesh = mass_properties(s, method="mesh", resolution=resolution, hull=hull)
            rd = _rel(mesh.volume, p.volume)
            ri = np.max(np.abs((mesh.principal_moments - p.principal_moments)
                               / p.principal_moments))
            print(f"  mesh check (resolution {resolution}): volume rel.diff {rd:+.2e}, "
                  f"I/m max rel.diff {ri:.2e}", file=out)
        print(f"  centroid  {' '.join(f'{x:.6g}' for x in p.centroid)}"
              + (f"   file position {' '.join(repr(float(x)) for x in s.position)}"
                 if s.position is not None else ""), file=out)
        b = obb(s, p)
        line = f"  obb       extent {' '.join(f'{x:.6g}' for x in b.extent)} ({b.axes_from})"
        if s.obb_extent is not None:
            line += (f"   file {' '.join(repr(float(x)) for x in s.obb_extent)}"
                     f"   box volume rel.diff "
                     f"{_rel(8 * np.prod(s.obb_extent), b.volume):+.3e}")
        print(line, file=out)
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m exadem.shapes",
                                     description="Rockable/ExaDEM .shp shape tools")
    sub = parser.add_subparsers(dest="command", required=True)
    p_info = sub.add_parser("info", help="each shape's counts, computed volume and I/m "
                            "against the file's values")
    p_info.add_argument("files", nargs="+", metavar="FILE.shp")
    p_info.add_argument("--resolution", type=int, default=16,
                        help="surface-mesh resolution of the cross-check (default 16)")
    p_info.add_argument("--qmc-points", type=int, default=1 << 15,
                        help="points per replicate of the qmc estimate (default 32768)")
    args = parser.parse_args(argv)
    status = 0
    for path in args.files:
        print(f"== {path}")
        try:
            status |= _info(path, args.resolution, args.qmc_points)
        except (OSError, ValueError) as exc:
            print(f"error: {exc}", file=sys.stderr)
            status = 1
    return status


if __name__ == "__main__":
    sys.exit(main())
