/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: whether two rounded bodies overlap, exactly, however deep

   The contact features of exadem_polyhedron_geometry.h see the rounded
   surfaces and miss cores that have gone into each other; a body about to be
   inserted must be refused in that case too. Here a body's core is its convex
   polyhedron (a shape with faces) or the union of its vertices and edges (a
   sphere, a spherocylinder, a cross of sticks), and two bodies overlap when
   their cores intersect or come closer than the sum of the radii. Convex cores
   are decided by GJK's distance of their vertices' hulls (a few passes over
   the vertices); the rest, and a GJK that does not settle, by brute force
   (every feature pair). For insertion, not for the force loop.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_BODY_OVERLAP_H
#define LMP_EXADEM_BODY_OVERLAP_H

#include "exadem_polyhedron_geometry.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace ExaDEM {

// The extent of b's core along axis.
inline void core_extent(const BodyView &b, Vec3 axis, double &lo, double &hi)
{
  lo = INFINITY;
  hi = -INFINITY;
  for (int v = 0; v < b.nv; v++) {
    const double h = dot(b.vertex[v], axis);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
}

// Whether axis separates the cores of a and b (an axis of zero length does not).
inline bool separates(const BodyView &a, const BodyView &b, Vec3 axis)
{
  const double len = length(axis);
  if (!(len > 1e-12 * (a.bound + b.bound))) return false;
  axis = (1.0 / len) * axis;
  double alo, ahi, blo, bhi;
  core_extent(a, axis, alo, ahi);
  core_extent(b, axis, blo, bhi);
  return ahi < blo || bhi < alo;
}

// Two convex polyhedral cores intersect unless a face normal of either, or the
// cross product of an edge of each, separates them (separating axis theorem).
inline bool polyhedra_intersect(const BodyView &a, const BodyView &b)
{
  for (int f = 0; f < a.nf; f++)
    if (separates(a, b, face_normal_of(a, f))) return false;
  for (int f = 0; f < b.nf; f++)
    if (separates(a, b, face_normal_of(b, f))) return false;
  for (int e = 0; e < a.ne; e++) {
    const Vec3 u = a.vertex[a.edges[2 * e + 1]] - a.vertex[a.edges[2 * e]];
    for (int k = 0; k < b.ne; k++)
      if (separates(a, b, cross(u, b.vertex[b.edges[2 * k + 1]] - b.vertex[b.edges[2 * k]])))
        return false;
  }
  return true;
}

// Whether the segment p..q meets the convex polyhedral core of b (clipped by its
// face planes).
inline bool segment_meets_polyhedron(const BodyView &b, Vec3 p, Vec3 q)
{
  double t0 = 0.0, t1 = 1.0;
  const Vec3 d = q - p;
  for (int f = 0; f < b.nf; f++) {
    const Vec3 n = face_normal_of(b, f);
    const double h = dot(p - b.vertex[b.face_vertices[b.face_offsets[f]]], n), dh = dot(d, n);
    if (dh == 0.0) {
      if (h > 0.0) return false;
    } else if (dh > 0.0) {
      t1 = std::min(t1, -h / dh);
    } else {
      t0 = std::max(t0, -h / dh);
    }
    if (t0 > t1) return false;
  }
  return true;
}

inline double point_segment_distance(Vec3 p, Vec3 a, Vec3 b)
{
  const Vec3 u = b - a;
  const double uu = dot(u, u);
  const double t = uu > 0.0 ? std::min(1.0, std::max(0.0, dot(p - a, u) / uu)) : 0.0;
  return length(p - (a + t * u));
}

// Closest points of two segments (clamped parameters; Ericson, Real-Time Collision
// Detection, 5.1.9).
inline double segment_segment_distance(Vec3 p1, Vec3 q1, Vec3 p2, Vec3 q2)
{
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  double s = 0.0, t = 0.0;
  if (a <= 0.0 && e <= 0.0) return length(r);
  if (a <= 0.0) {
    t = std::min(1.0, std::max(0.0, f / e));
  } else {
    const double c = dot(d1, r);
    if (e <= 0.0) {
      s = std::min(1.0, std::max(0.0, -c / a));
    } else {
      const double b = dot(d1, d2), denom = a * e - b * b;
      s = denom > 0.0 ? std::min(1.0, std::max(0.0, (b * f - c * e) / denom)) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::min(1.0, std::max(0.0, -c / a));
      } else if (t > 1.0) {
        t = 1.0;
        s = std::min(1.0, std::max(0.0, (b - c) / a));
      }
    }
  }
  return length((p1 + s * d1) - (p2 + t * d2));
}

// Distance from p to face f of b where p projects into the face's interior
// (INFINITY elsewhere: the face's edges and vertices answer there).
inline double point_over_face_distance(Vec3 p, const BodyView &b, int f)
{
  const Vec3 n = face_normal_of(b, f);
  const int *ids = b.face_vertices + b.face_offsets[f];
  const int m = b.face_offsets[f + 1] - b.face_offsets[f];
  const double h = dot(p - b.vertex[ids[0]], n);
  const Vec3 q = p - h * n;
  for (int k = 0; k < m; k++) {
    const Vec3 u = b.vertex[ids[(k + 1) % m]] - b.vertex[ids[k]];
    if (dot(cross(u, q - b.vertex[ids[k]]), n) < 0.0) return INFINITY;
  }
  return std::fabs(h);
}

// Smallest distance between the features of a and those of b (vertices, edges,
// faces); the distance between the cores when they do not intersect.
inline double feature_distance(const BodyView &a, const BodyView &b)
{
  double d = INFINITY;
  auto vertex_against = [&](const BodyView &p, const BodyView &q) {
    for (int v = 0; v < p.nv; v++) {
      const Vec3 x = p.vertex[v];
      for (int w = 0; w < q.nv; w++) d = std::min(d, length(x - q.vertex[w]));
      for (int e = 0; e < q.ne; e++)
        d = std::min(d, point_segment_distance(x, q.vertex[q.edges[2 * e]], q.vertex[q.edges[2 * e + 1]]));
      for (int f = 0; f < q.nf; f++) d = std::min(d, point_over_face_distance(x, q, f));
    }
  };
  vertex_against(a, b);
  vertex_against(b, a);
  for (int e = 0; e < a.ne; e++)
    for (int k = 0; k < b.ne; k++)
      d = std::min(d, segment_segment_distance(a.vertex[a.edges[2 * e]], a.vertex[a.edges[2 * e + 1]],
                                               b.vertex[b.edges[2 * k]], b.vertex[b.edges[2 * k + 1]]));
  return d;
}

// Whether a face-less body's sticks (or its one vertex) go into b's polyhedral core.
inline bool sticks_meet_polyhedron(const BodyView &sticks, const BodyView &b)
{
  if (sticks.ne == 0) return segment_meets_polyhedron(b, sticks.vertex[0], sticks.vertex[0]);
  for (int e = 0; e < sticks.ne; e++)
    if (segment_meets_polyhedron(b, sticks.vertex[sticks.edges[2 * e]], sticks.vertex[sticks.edges[2 * e + 1]]))
      return true;
  return false;
}

// Whether the rounded bodies a and b overlap (closer than touching), every feature
// pair tested.
inline bool rounded_bodies_overlap_in_full(const BodyView &a, const BodyView &b)
{
  const Vec3 dc = a.center - b.center;
  if (dot(dc, dc) >= (a.bound + b.bound) * (a.bound + b.bound)) return false;
  if (a.nf > 0 && b.nf > 0 && polyhedra_intersect(a, b)) return true;
  if (a.nf > 0 && b.nf == 0 && sticks_meet_polyhedron(b, a)) return true;
  if (b.nf > 0 && a.nf == 0 && sticks_meet_polyhedron(a, b)) return true;
  return feature_distance(a, b) < a.radius + b.radius;
}

// ---------------------------------------------------------------------------
// GJK on the Minkowski difference of two vertex hulls (Gilbert, Johnson and
// Keerthi 1988; the simplex's closest point by its Voronoi regions)

// The vertex of b farthest along d.
inline Vec3 hull_support(const BodyView &b, Vec3 d)
{
  int best = 0;
  double h = dot(b.vertex[0], d);
  for (int v = 1; v < b.nv; v++) {
    const double t = dot(b.vertex[v], d);
    if (t > h) {
      h = t;
      best = v;
    }
  }
  return b.vertex[best];
}

// A simplex of up to 4 points of the difference, reduced to the face (vertex,
// edge, triangle) whose interior holds the point closest to the origin.
struct DifferenceSimplex {
  Vec3 w[4];
  int n = 0;

  void keep(std::initializer_list<int> ids)
  {
    Vec3 kept[4];
    int m = 0;
    for (int k : ids) kept[m++] = w[k];
    for (int k = 0; k < m; k++) w[k] = kept[k];
    n = m;
  }

  // The closest point of the segment w[i] w[j] to the origin; reduces to it.
  Vec3 segment(int i, int j)
  {
    const Vec3 a = w[i], ab = w[j] - w[i];
    const double t = -dot(a, ab), len2 = dot(ab, ab);
    if (t <= 0.0 || !(len2 > 0.0)) {
      keep({i});
      return a;
    }
    if (t >= len2) {
      keep({j});
      return w[0];
    }
    keep({i, j});
    return a + (t / len2) * ab;
  }

  // The closest point of the triangle w[i] w[j] w[k] (Ericson, Real-Time Collision
  // Detection 5.1.5, the query point at the origin); reduces to its feature.
  Vec3 triangle(int i, int j, int k)
  {
    const Vec3 a = w[i], b = w[j], c = w[k], ab = b - a, ac = c - a;
    const double d1 = -dot(ab, a), d2 = -dot(ac, a);
    if (d1 <= 0.0 && d2 <= 0.0) return keep({i}), a;
    const double d3 = -dot(ab, b), d4 = -dot(ac, b);
    if (d3 >= 0.0 && d4 <= d3) return keep({j}), b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return keep({i, j}), a + (d1 / (d1 - d3)) * ab;
    const double d5 = -dot(ab, c), d6 = -dot(ac, c);
    if (d6 >= 0.0 && d5 <= d6) return keep({k}), c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return keep({i, k}), a + (d2 / (d2 - d6)) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
      return keep({j, k}), b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    const double denom = va + vb + vc;
    if (!(std::fabs(denom) > 0.0)) return segment(i, j);    // (a degenerate triangle)
    keep({i, j, k});
    return a + (vb / denom) * ab + (vc / denom) * ac;
  }

  // The closest point of the tetrahedron to the origin: 1 and reduced to the nearest
  // of the faces the origin is beyond, 0 with the origin inside, -1 if it is flat.
  int tetrahedron(Vec3 &closest, double scale)
  {
    static const int face[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
    const Vec3 all[4] = {w[0], w[1], w[2], w[3]};
    const double volume = dot(all[3] - all[0], cross(all[1] - all[0], all[2] - all[0]));
    if (!(std::fabs(volume) > 1e-12 * scale * scale * scale)) return -1;
    double best = INFINITY;
    Vec3 kept[3];
    int nkept = 0;
    for (const int *f : face) {
      const Vec3 normal = cross(all[f[1]] - all[f[0]], all[f[2]] - all[f[0]]);
      const double origin_side = -dot(all[f[0]], normal), inner_side = dot(all[f[3]] - all[f[0]], normal);
      if (origin_side * inner_side >= 0.0) continue;    // the origin is on the tetrahedron's side
      w[0] = all[f[0]];
      w[1] = all[f[1]];
      w[2] = all[f[2]];
      n = 3;
      const Vec3 p = triangle(0, 1, 2);
      if (dot(p, p) < best) {
        best = dot(p, p);
        closest = p;
        nkept = n;
        for (int k = 0; k < n; k++) kept[k] = w[k];
      }
    }
    if (nkept == 0) return 0;
    for (int k = 0; k < nkept; k++) w[k] = kept[k];
    n = nkept;
    return 1;
  }
};

// Whether the hulls of a's and b's vertices come closer than gap: 1 yes, 0 no, -1
// undecided: within 1e-5 of the bodies' size of gap (where the hull and the faces
// may part: a face of a shape file need only be planar to 1e-5 of its size), GJK
// not settled, or a degenerate simplex.
inline int hulls_closer_than(const BodyView &a, const BodyView &b, double gap)
{
  const double scale = a.bound + b.bound, tol = 1e-12 * scale * scale;
  const double inside = std::max(0.0, gap - 1e-5 * scale), beyond = gap + 1e-5 * scale;
  DifferenceSimplex s;
  Vec3 v = a.center - b.center;    // (a point of the difference's hull)
  s.w[0] = hull_support(a, -1.0 * v) - hull_support(b, v);
  s.n = 1;
  v = s.w[0];
  for (int pass = 0; pass < 64; pass++) {
    const double vv = dot(v, v);
    if (vv < inside * inside) return 1;    // a point of the difference within gap
    const Vec3 w = hull_support(a, -1.0 * v) - hull_support(b, v);
    const double vw = dot(v, w);
    if (vw > 0.0 && vw * vw >= beyond * beyond * vv) return 0;    // a plane separating them by gap
    if (vv - vw <= tol) return -1;    // settled at the distance gap itself
    for (int k = 0; k < s.n; k++)
      if (dot(s.w[k] - w, s.w[k] - w) <= tol) return -1;    // (no progress)
    s.w[s.n++] = w;
    if (s.n == 2) v = s.segment(0, 1);
    else if (s.n == 3) v = s.triangle(0, 1, 2);
    else {
      const int beyond = s.tetrahedron(v, scale);
      if (beyond <= 0) return beyond == 0 ? 1 : -1;    // the origin inside: the cores intersect
    }
  }
  return -1;
}

// Whether the rounded bodies a and b overlap (closer than touching).
inline bool rounded_bodies_overlap(const BodyView &a, const BodyView &b)
{
  const Vec3 dc = a.center - b.center;
  if (dot(dc, dc) >= (a.bound + b.bound) * (a.bound + b.bound)) return false;
  if (a.nf > 0 && b.nf > 0) {    // (convex cores: the hulls of their vertices)
    const int closer = hulls_closer_than(a, b, a.radius + b.radius);
    if (closer >= 0) return closer == 1;
  }
  return rounded_bodies_overlap_in_full(a, b);
}

}    // namespace ExaDEM

#endif
