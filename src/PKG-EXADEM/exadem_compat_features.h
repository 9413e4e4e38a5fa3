/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: the feature contacts of two bodies as ExaDEM 1.2 finds them
   (pair_style exadem/polyhedron features exadem), for regressions against
   ExaDEM like for like. (Checked against python/exadem/contact_census.py.)

   feature_contacts() (exadem_polyhedron_geometry.h) gives each vertex within
   reach of the other core one contact, against its closest point there (a
   face's interior, an edge's interior in its wedge, a vertex in its cone: two
   vertices only when each is the other's closest), and an edge pair where
   each edge's closest point is in the other's wedge. ExaDEM keeps every
   feature pair whose closest points lie inside both features and closer than
   the radii: two vertices; a vertex and an edge; a vertex and a face, on
   either side of its plane; two edges. So where two faces overlap slightly
   tilted it keeps each crossing of their edges (the package the lowest), and
   near a vertex or an edge also the pairs beside the closest one. The
   tests are the geometry's own feature functions with their tests of
   direction left open, but for a vertex and a face, which ExaDEM takes on
   either side of the face's plane.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_COMPAT_FEATURES_H
#define LMP_EXADEM_COMPAT_FEATURES_H

#include "exadem_polyhedron_geometry.h"

namespace ExaDEM {

// Vertex p of one body over the interior of face f of body b, on either side of its
// plane: the contact from b to p (its normal towards p's side).
EXADEM_INLINE FeatureContact compat_vertex_face(Vec3 p, double rp, const BodyView &b, int f)
{
  FeatureContact c;
  const Vec3 n = face_normal_of(b, f);
  const int *fv = b.face_vertices + b.face_offsets[f];
  const int m = b.face_offsets[f + 1] - b.face_offsets[f];
  const double h = dot(p - b.vertex[fv[0]], n);
  if (!(h < rp + b.radius && -h < rp + b.radius)) return c;
  const Vec3 q = p - h * n;
  for (int k = 0; k < m; k++) {
    const Vec3 a = b.vertex[fv[k]], e = b.vertex[fv[(k + 1) % m]];
    if (dot(cross(e - a, q - a), n) < 0.0) return c;
  }
  return contact_between(p, q, rp, b.radius);
}

// feature_contacts()'s tests of direction, left open: any direction passes
constexpr double ANY_DIRECTION = 1e300;

// Whether point p (ball radius rp) may reach body b: within b's bounding sphere.
EXADEM_INLINE bool within_bound(Vec3 p, double rp, const BodyView &b)
{
  const Vec3 d = p - b.center;
  return dot(d, d) < (b.bound + rp) * (b.bound + rp);
}

// Whether edge e of a may reach body b: the segment within b's bounding sphere.
EXADEM_INLINE bool edge_within_bound(const BodyView &a, int e, const BodyView &b)
{
  const EdgeLine l = edge_line(a, e);
  const Vec3 pc = b.center - l.a;
  const double nt = dot(pc, l.u);
  const double t = nt <= 0.0 ? 0.0 : (nt >= l.uu ? 1.0 : nt / l.uu);
  const Vec3 d = pc - t * l.u;
  return dot(d, d) < (b.bound + a.radius) * (b.bound + a.radius);
}

// Every feature contact of bodies i and j by ExaDEM's rule: emit(kind, feature_of_i,
// feature_of_j, contact) as feature_contacts() does (n from j to i). Returns the count.
// (Features beyond the other body's bounding sphere are passed over: they reach none
// of its features.)
template <class Emit>
EXADEM_INLINE int compat_feature_contacts(const BodyView &i, const BodyView &j, Emit &&emit)
{
  int count = 0;
  const Vec3 dc = i.center - j.center;
  if (dot(dc, dc) >= (i.bound + j.bound) * (i.bound + j.bound)) return 0;
  const auto flipped = [](FeatureContact c) {
    c.n = -c.n;
    return c;
  };
  for (int v = 0; v < i.nv; v++) {
    if (!within_bound(i.vertex[v], i.radius, j)) continue;
    for (int w = 0; w < j.nv; w++) {
      const FeatureContact c = vertex_vertex(i, v, j, w, ANY_DIRECTION);
      if (c.contact) count++, emit(VERTEX_VERTEX, v, w, c);
    }
    for (int e = 0; e < j.ne; e++) {
      const FeatureContact c = vertex_edge(i, v, j, e, ANY_DIRECTION);
      if (c.contact) count++, emit(VERTEX_EDGE, v, e, c);
    }
    for (int f = 0; f < j.nf; f++) {
      const FeatureContact c = compat_vertex_face(i.vertex[v], i.radius, j, f);
      if (c.contact) count++, emit(VERTEX_FACE, v, f, c);
    }
  }
  for (int w = 0; w < j.nv; w++) {
    if (!within_bound(j.vertex[w], j.radius, i)) continue;
    for (int e = 0; e < i.ne; e++) {
      const FeatureContact c = vertex_edge(j, w, i, e, ANY_DIRECTION);
      if (c.contact) count++, emit(VERTEX_EDGE + 4, e, w, flipped(c));
    }
    for (int f = 0; f < i.nf; f++) {
      const FeatureContact c = compat_vertex_face(j.vertex[w], j.radius, i, f);
      if (c.contact) count++, emit(VERTEX_FACE + 4, f, w, flipped(c));
    }
  }
  // j's edges within i's bounding sphere, once (the first 64; beyond, each is tried)
  constexpr int MAXE = 64;
  int near_j[MAXE], nj = 0;
  for (int b = 0; b < j.ne && j.ne <= MAXE; b++)
    if (edge_within_bound(j, b, i)) near_j[nj++] = b;
  if (j.ne > MAXE) nj = j.ne;
  for (int a = 0; a < i.ne; a++) {
    if (!edge_within_bound(i, a, j)) continue;
    const EdgeLine li = edge_line(i, a);
    for (int k = 0; k < nj; k++) {
      const int b = j.ne > MAXE ? k : near_j[k];
      const FeatureContact c = edge_edge(i, a, li, j, b, edge_line(j, b), ANY_DIRECTION);
      if (c.contact) count++, emit(EDGE_EDGE, a, b, c);
    }
  }
  return count;
}

}    // namespace ExaDEM

#endif
