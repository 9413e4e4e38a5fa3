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
   their cores intersect or come closer than the sum of the radii. Exact and
   brute force (every feature pair): for insertion, not for the force loop.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_BODY_OVERLAP_H
#define LMP_EXADEM_BODY_OVERLAP_H

#include "exadem_polyhedron_geometry.h"

#include <algorithm>
#include <cmath>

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

// Whether the rounded bodies a and b overlap (closer than touching).
inline bool rounded_bodies_overlap(const BodyView &a, const BodyView &b)
{
  const Vec3 dc = a.center - b.center;
  if (dot(dc, dc) >= (a.bound + b.bound) * (a.bound + b.bound)) return false;
  if (a.nf > 0 && b.nf > 0 && polyhedra_intersect(a, b)) return true;
  if (a.nf > 0 && b.nf == 0 && sticks_meet_polyhedron(b, a)) return true;
  if (b.nf > 0 && a.nf == 0 && sticks_meet_polyhedron(a, b)) return true;
  return feature_distance(a, b) < a.radius + b.radius;
}

}    // namespace ExaDEM

#endif
