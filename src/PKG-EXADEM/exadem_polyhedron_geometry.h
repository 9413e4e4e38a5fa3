/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: contact detection between sphero-polyhedra by feature pairs.

   Two rounded bodies touch where a vertex ball, an edge cylinder or a face
   slab of one overlaps a part of the other. Each feature pair has one small
   stateless function returning one contact record; the pair is a contact
   when the distance d between the core features is below r_i + r_j and the
   direction between them lies in the Voronoi region of the feature(s) it
   must be the closest one of:

     vertex-face   a vertex of i over the interior of a face of j
     vertex-edge   a vertex of i beside an edge of j, in the edge's wedge
     vertex-vertex two vertices, each in the other's normal cone
     edge-edge     two edge interiors, each in the other's wedge

   A face lying on a face so gives a contact at every vertex of either face
   over the other and at every crossing of their edges. Every vertex of both
   bodies is tested against the other body (vertex-vertex from i's side only),
   every edge of i against every edge of j. The deepest contact is the
   closest pair of core points: its overlap is r_i + r_j minus the distance
   between the cores (the tests check it against libccd).

   Conventions as the contact law's: n from j to i, overlap dn > 0 in contact,
   the contact point at the middle of the overlap.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_POLYHEDRON_GEOMETRY_H
#define LMP_EXADEM_POLYHEDRON_GEOMETRY_H

#include "exadem_contact_law.h"

// A pair's feature loop: inlined on the device, compiled on the host also for AVX2 and
// AVX-512 (EXADEM_VECTOR_CLONES)
#if defined(__CUDACC__)
#define EXADEM_FEATURE_LOOP EXADEM_INLINE
#else
#define EXADEM_FEATURE_LOOP EXADEM_VECTOR_CLONES
#endif

namespace ExaDEM {

// A body placed in space: its vertices in the space frame, its face normals turned
// there when asked (face_normal_of()), the topology (flat arrays) as the shape has
// it. (Normals placed per body cost 24 bytes per face, 192 per octahedron; turning
// the few a pair asks for costs about as much time as reading them.)
struct BodyView {
  const Vec3 *vertex;          // nv
  const Vec3 *face_normal;     // nf in the space frame, or null: body_normal turned by rot
  const Vec3 *body_normal;     // nf in the body frame
  const double *rot;           // 9: body to space frame, by rows
  const Vec3 *edge_inward;     // 2 per edge: into each face beside it, body frame (0: none)
  const int *edges;            // 2 per edge
  const int *edge_faces;       // 2 per edge: the faces beside it, -1 for none
  const int *face_offsets;     // nf + 1
  const int *face_vertices;
  const int *vertex_edge_offsets;    // nv + 1
  const int *vertex_edges;
  int nv, ne, nf;
  double radius;    // Minkowski radius
  Vec3 center;      // bounding sphere of the rounded body: center and radius
  double bound;
};

// A body-frame vector of b in the space frame.
EXADEM_INLINE Vec3 turned(const BodyView &b, Vec3 v)
{
  const double *r = b.rot;
  return {r[0] * v.x + r[1] * v.y + r[2] * v.z, r[3] * v.x + r[4] * v.y + r[5] * v.z,
          r[6] * v.x + r[7] * v.y + r[8] * v.z};
}

// Face f's outward normal in the space frame.
EXADEM_INLINE Vec3 face_normal_of(const BodyView &b, int f)
{
  return b.face_normal ? b.face_normal[f] : turned(b, b.body_normal[f]);
}

// b with all its normals turned into normal[0..nf) (room for max), for the loops over
// every face; b itself when it has more faces or normals placed already.
EXADEM_INLINE BodyView with_placed_normals(const BodyView &b, Vec3 *normal, int max)
{
  if (b.face_normal || b.nf > max) return b;
  for (int f = 0; f < b.nf; f++) normal[f] = face_normal_of(b, f);
  BodyView placed = b;
  placed.face_normal = normal;
  return placed;
}

enum FeaturePair { VERTEX_VERTEX = 0, VERTEX_EDGE = 1, VERTEX_FACE = 2, EDGE_EDGE = 3 };

// Hertz's effective radius of a feature contact (kind + 4: the vertex is j's) between
// bodies of Minkowski radii ri, rj, sqrt(R' R'') of the relative principal radii: two
// balls, ri rj / (ri + rj); a ball on an edge's cylinder, 1 / sqrt((1/rv + 1/re) / rv);
// a ball on a face (flat), the ball's radius; two edges, crossed cylinders taken at right
// angles, sqrt(ri rj). Two faces flat on each other meet as vertex-face contacts.
EXADEM_INLINE double feature_contact_radius(int kind, double ri, double rj)
{
  const bool of_i = kind < 4;
  const double rv = of_i ? ri : rj, ro = of_i ? rj : ri;    // the vertex's body, the other
  switch (kind % 4) {
    case VERTEX_VERTEX: return ri * rj / (ri + rj);
    case VERTEX_EDGE: return 1.0 / std::sqrt((1.0 / rv + 1.0 / ro) / rv);
    case VERTEX_FACE: return rv;
    default: return std::sqrt(ri * rj);
  }
}

struct FeatureContact {
  bool contact = false;
  double dn = 0.0;                  // overlap
  Vec3 n = {0.0, 0.0, 0.0};         // unit normal, from j to i
  Vec3 point = {0.0, 0.0, 0.0};     // middle of the overlap
};

EXADEM_INLINE double length(Vec3 a) { return std::sqrt(dot(a, a)); }

// A contact between core points pi (on i) and pj (on j), d = pi - pj.
EXADEM_INLINE FeatureContact contact_between(Vec3 pi, Vec3 pj, double ri, double rj)
{
  FeatureContact c;
  const Vec3 d = pi - pj;
  const double dsq = dot(d, d);
  if (!(dsq < (ri + rj) * (ri + rj))) return c;    // (most pairs: no square root)
  const double dist = std::sqrt(dsq);
  if (!(dist > 0.0)) return c;    // touching cores: no direction (deep overlap)
  c.dn = ri + rj - dist;
  if (!(c.dn > 0.0)) return c;
  c.contact = true;
  c.n = (1.0 / dist) * d;
  c.point = pj + (rj - 0.5 * c.dn) * c.n;
  return c;
}

// Direction d (away from vertex v of body b) in the normal cone of v: no edge
// at v leads towards it. tol: relative slack for directions on the boundary.
EXADEM_INLINE bool in_vertex_cone(const BodyView &b, int v, Vec3 d, double tol)
{
  const double dl = length(d);
  for (int k = b.vertex_edge_offsets[v]; k < b.vertex_edge_offsets[v + 1]; k++) {
    const int e = b.vertex_edges[k];
    const int w = b.edges[2 * e] == v ? b.edges[2 * e + 1] : b.edges[2 * e];
    const Vec3 u = b.vertex[w] - b.vertex[v];
    if (dot(d, u) > tol * dl * length(u)) return false;
  }
  return true;
}

// Direction d (perpendicular to edge e of body b, away from it) in the edge's
// wedge: towards the inside of neither adjacent face.
EXADEM_INLINE bool in_edge_wedge(const BodyView &b, int e, Vec3 d, double tol)
{
  const double dl = length(d);
  for (int s = 0; s < 2; s++) {
    if (b.edge_faces[2 * e + s] < 0) continue;
    if (dot(d, turned(b, b.edge_inward[2 * e + s])) > tol * dl) return false;
  }
  return true;
}

// Vertex vi of i against vertex vj of j (each in the other's normal cone).
EXADEM_INLINE FeatureContact vertex_vertex(const BodyView &i, int vi, const BodyView &j, int vj,
                                           double tol)
{
  const Vec3 p = i.vertex[vi], q = j.vertex[vj];
  FeatureContact c = contact_between(p, q, i.radius, j.radius);
  if (c.contact && !(in_vertex_cone(j, vj, p - q, tol) && in_vertex_cone(i, vi, q - p, tol)))
    c.contact = false;
  return c;
}

// Vertex vi of i against the interior of edge ej of j.
EXADEM_INLINE FeatureContact vertex_edge(const BodyView &i, int vi, const BodyView &j, int ej,
                                         double tol)
{
  FeatureContact c;
  const Vec3 p = i.vertex[vi];
  const Vec3 a = j.vertex[j.edges[2 * ej]], b = j.vertex[j.edges[2 * ej + 1]];
  const Vec3 ab = b - a;
  const double nt = dot(p - a, ab), abab = dot(ab, ab);
  if (!(nt > 0.0 && nt < abab)) return c;    // beside an end (no division)
  const double t = nt / abab;
  if (!(t > 0.0 && t < 1.0)) return c;
  const Vec3 q = a + t * ab;
  c = contact_between(p, q, i.radius, j.radius);
  if (c.contact && !in_edge_wedge(j, ej, p - q, tol)) c.contact = false;
  return c;
}

// Vertex vi of i over the interior of face fj of j (on its outer side).
EXADEM_INLINE FeatureContact vertex_face(const BodyView &i, int vi, const BodyView &j, int fj)
{
  FeatureContact c;
  const Vec3 p = i.vertex[vi];
  const Vec3 n = face_normal_of(j, fj);
  const int *f = j.face_vertices + j.face_offsets[fj];
  const int m = j.face_offsets[fj + 1] - j.face_offsets[fj];
  const double h = dot(p - j.vertex[f[0]], n);
  if (!(h > 0.0 && h < i.radius + j.radius)) return c;
  const Vec3 q = p - h * n;
  for (int k = 0; k < m; k++) {
    const Vec3 a = j.vertex[f[k]], b = j.vertex[f[(k + 1) % m]];
    if (dot(cross(b - a, q - a), n) < 0.0) return c;
  }
  return contact_between(p, q, i.radius, j.radius);
}

// An edge of a body placed in space: its first end a, the vector u to the other.
struct EdgeLine {
  Vec3 a, u;
  double uu;
};

EXADEM_INLINE EdgeLine edge_line(const BodyView &b, int e)
{
  const Vec3 a = b.vertex[b.edges[2 * e]], u = b.vertex[b.edges[2 * e + 1]] - a;
  return {a, u, dot(u, u)};
}

// Interior of edge ei of i (li = edge_line(i, ei)) against the interior of edge ej
// of j (lj) (each in the other's wedge; parallel edges have no single closest pair
// and make none).
EXADEM_INLINE FeatureContact edge_edge(const BodyView &i, int ei, const EdgeLine &li,
                                       const BodyView &j, int ej, const EdgeLine &lj, double tol)
{
  FeatureContact c;
  const Vec3 u = li.u, v = lj.u, w = li.a - lj.a;
  const double uu = li.uu, uv = dot(u, v), vv = lj.uu, uw = dot(u, w), vw = dot(v, w);
  const double det = uu * vv - uv * uv;
  if (!(det > 1e-12 * uu * vv)) return c;
  // the lines' closest points beyond an end of either edge (most pairs): no division
  const double ns = uv * vw - vv * uw, nt = uu * vw - uv * uw;
  if (!(ns > 0.0 && ns < det && nt > 0.0 && nt < det)) return c;
  const double s = ns / det;    // on i's edge
  const double t = nt / det;    // on j's edge
  if (!(s > 0.0 && s < 1.0 && t > 0.0 && t < 1.0)) return c;
  const Vec3 ci = li.a + s * u, cj = lj.a + t * v;
  c = contact_between(ci, cj, i.radius, j.radius);
  if (c.contact && !(in_edge_wedge(j, ej, ci - cj, tol) && in_edge_wedge(i, ei, cj - ci, tol)))
    c.contact = false;
  return c;
}

// Points pa on segment a and pb on segment b closest to each other (parallel
// segments, which have no single pair: from a's middle).
EXADEM_INLINE void closest_edge_points(const EdgeLine &a, const EdgeLine &b, Vec3 &pa, Vec3 &pb)
{
  auto clamp01 = [](double t) { return t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t); };
  const Vec3 w = a.a - b.a;
  const double uv = dot(a.u, b.u), uw = dot(a.u, w), vw = dot(b.u, w);
  const double det = a.uu * b.uu - uv * uv;
  const double s0 = det > 1e-12 * a.uu * b.uu ? clamp01((uv * vw - b.uu * uw) / det) : 0.5;
  // then the closest point of b to it, and of a to that (within the segments)
  const double t = b.uu > 0.0 ? clamp01((uv * s0 + vw) / b.uu) : 0.0;
  const double s = a.uu > 0.0 ? clamp01((uv * t - uw) / a.uu) : 0.0;
  pa = a.a + s * a.u;
  pb = b.a + t * b.u;
}

// Feature pair (kind, fi, fj) of a contact that ended (apart now, or slid off
// its feature), placed where the bodies are now: the closest points of the two
// features' cores (within the edges and the face: a vertex over a face along its
// normal, a vertex beside it against its closest boundary point), the normal from
// j to i, the point mid-gap and the overlap (< 0: apart). Kinds as
// feature_contacts() emits them; contact is false only for coincident core points.
EXADEM_INLINE FeatureContact feature_pair_geometry(const BodyView &i, const BodyView &j, int kind,
                                                   int fi, int fj)
{
  FeatureContact c;
  auto clamp01 = [](double t) { return t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t); };
  auto on_edge = [&](const BodyView &b, int e, Vec3 p) {
    const EdgeLine l = edge_line(b, e);
    return l.a + clamp01(l.uu > 0.0 ? dot(p - l.a, l.u) / l.uu : 0.0) * l.u;
  };
  Vec3 pi, pj;
  if (kind == VERTEX_FACE || kind == VERTEX_FACE + 4) {
    const bool of_i = kind == VERTEX_FACE;
    const BodyView &a = of_i ? i : j, &b = of_i ? j : i;
    const int v = of_i ? fi : fj, f = of_i ? fj : fi;
    const Vec3 n = face_normal_of(b, f), p = a.vertex[v];
    const int *fv = b.face_vertices + b.face_offsets[f];
    const int m = b.face_offsets[f + 1] - b.face_offsets[f];
    const double h = dot(p - b.vertex[fv[0]], n);
    const Vec3 q = p - h * n;
    bool inside = true;
    for (int k = 0; k < m && inside; k++) {
      const Vec3 e0 = b.vertex[fv[k]], e1 = b.vertex[fv[(k + 1) % m]];
      inside = dot(cross(e1 - e0, q - e0), n) >= 0.0;
    }
    if (inside) {
      // over the face: along its normal, whatever the side (a vertex that went
      // through the face plane overlaps by more than the radii)
      c.contact = true;
      c.dn = i.radius + j.radius - h;
      c.n = of_i ? n : -n;
      c.point = p - (a.radius - 0.5 * c.dn) * (of_i ? c.n : -c.n);
      return c;
    }
    // beside it: the face's closest boundary point
    Vec3 best = b.vertex[fv[0]];
    double best_sq = INFINITY;
    for (int k = 0; k < m; k++) {
      const Vec3 e0 = b.vertex[fv[k]], u = b.vertex[fv[(k + 1) % m]] - e0;
      const double uu = dot(u, u), t = uu > 0.0 ? clamp01(dot(p - e0, u) / uu) : 0.0;
      const Vec3 e = e0 + t * u, d = p - e;
      if (dot(d, d) < best_sq) {
        best_sq = dot(d, d);
        best = e;
      }
    }
    pi = of_i ? p : best;
    pj = of_i ? best : p;
  } else if (kind == VERTEX_VERTEX || kind == VERTEX_VERTEX + 4) {
    pi = i.vertex[fi];
    pj = j.vertex[fj];
  } else if (kind == VERTEX_EDGE) {
    pi = i.vertex[fi];
    pj = on_edge(j, fj, pi);
  } else if (kind == VERTEX_EDGE + 4) {
    pj = j.vertex[fj];
    pi = on_edge(i, fi, pj);
  } else {    // EDGE_EDGE: the segments' closest points, from both sides, averaged
    Vec3 qi, qj;
    closest_edge_points(edge_line(i, fi), edge_line(j, fj), pi, pj);
    closest_edge_points(edge_line(j, fj), edge_line(i, fi), qj, qi);
    pi = 0.5 * (pi + qi);
    pj = 0.5 * (pj + qj);
  }
  const Vec3 d = pi - pj;
  const double dist = length(d);
  if (!(dist > 0.0)) return c;
  c.contact = true;
  c.dn = i.radius + j.radius - dist;
  c.n = (1.0 / dist) * d;
  c.point = pj + (j.radius - 0.5 * c.dn) * c.n;
  return c;
}

// Face planes of body b: p is height_over_face(b, plane, f, p) beyond face f's plane.
// plane[f] = n_f . (a vertex of f), for a body of at most MAX_PLANES faces with its
// normals placed (with_placed_normals()); other bodies leave plane null and the
// heights are taken from the vertices.
constexpr int MAX_PLANES = 64;
EXADEM_INLINE const double *face_planes(const BodyView &b, double *plane)
{
  if (b.nf > MAX_PLANES || !b.face_normal) return nullptr;
  for (int f = 0; f < b.nf; f++)
    plane[f] = dot(b.vertex[b.face_vertices[b.face_offsets[f]]], b.face_normal[f]);
  return plane;
}

EXADEM_INLINE double height_over_face(const BodyView &b, const double *plane, int f, Vec3 p)
{
  if (plane) return dot(p, b.face_normal[f]) - plane[f];
  return dot(p - b.vertex[b.face_vertices[b.face_offsets[f]]], face_normal_of(b, f));
}

// Where a point p is against the face planes of body b, the reach being reach:
// the faces (the first 64, as bits) whose planes it is beyond, those it is beyond by
// the reach or more, and the face it is farthest beyond (at height hmax).
struct OverFaces {
  unsigned long long above, far;
  double hmax;
  int fmax;
};

EXADEM_FORCE_INLINE OverFaces over_faces(const BodyView &b, const double *plane, Vec3 p, double reach)
{
  OverFaces o = {0ull, 0ull, -1e300, -1};
  if (plane) {    // (at most 64 faces) branch-free: whether p is beyond a plane is not predictable
    for (int f = 0; f < b.nf; f++) {
      const double h = dot(p, b.face_normal[f]) - plane[f];
      o.above |= (unsigned long long) (h > 0.0) << f;
      o.far |= (unsigned long long) (h >= reach) << f;
      const bool higher = h > o.hmax;
      o.hmax = higher ? h : o.hmax;
      o.fmax = higher ? f : o.fmax;
    }
    return o;
  }
  for (int f = 0; f < b.nf; f++) {
    const double h = height_over_face(b, plane, f, p);
    if (f < 64) {
      if (h > 0.0) o.above |= 1ull << f;
      if (h >= reach) o.far |= 1ull << f;
    }
    if (h > o.hmax) {
      o.hmax = h;
      o.fmax = f;
    }
  }
  return o;
}

// Vertex vi of i against body j, o being the vertex against j's face planes
// (over_faces()): the one feature of j closest to it, if in reach. Returns the
// feature pair kind (-1: none) and j's feature index.
EXADEM_INLINE int vertex_against_body(const BodyView &i, int vi, const BodyView &j,
                                      const OverFaces &o, bool with_vv, double tol, int &feature,
                                      FeatureContact &c)
{
  const Vec3 p = i.vertex[vi];
  const double reach = i.radius + j.radius;
  // beyond one of j's face planes by the reach, or beyond its bounding sphere:
  // out of reach
  if (o.hmax >= reach) return -1;
  const Vec3 dc = p - j.center;
  if (dot(dc, dc) > (j.bound + i.radius) * (j.bound + i.radius)) return -1;
  // over a face's interior, that face is the one p is farthest beyond (the distance
  // to a convex core bounds every face plane's): only it can be
  if (o.hmax > 0.0) {
    c = vertex_face(i, vi, j, o.fmax);
    if (c.contact) {
      feature = o.fmax;
      return VERTEX_FACE;
    }
  }
  for (int e = 0; e < j.ne; e++) {
    // in an edge's wedge p is beyond one of its two faces' planes at least
    const int f1 = j.edge_faces[2 * e], f2 = j.edge_faces[2 * e + 1];
    if (f1 >= 0 && f2 >= 0 && f1 < 64 && f2 < 64 && j.nf <= 64 &&
        !(o.above & ((1ull << f1) | (1ull << f2))))
      continue;
    c = vertex_edge(i, vi, j, e, tol);
    if (c.contact) {
      feature = e;
      return VERTEX_EDGE;
    }
  }
  if (with_vv)
    for (int v = 0; v < j.nv; v++) {
      c = vertex_vertex(i, vi, j, v, tol);
      if (c.contact) {
        feature = v;
        return VERTEX_VERTEX;
      }
    }
  return -1;
}

// The edges of body a within reach of b's bounding sphere and not beyond one of its
// face planes, into out (when a has at most max edges and vertices; otherwise
// returns a.ne and every edge is to be tried). far: per vertex of a, the faces of b
// whose planes it is beyond by the reach (over_faces()); an edge both of whose ends
// are beyond the same face plane cannot touch b.
EXADEM_INLINE int near_edges(const BodyView &a, const BodyView &b, const OverFaces *over, int *out,
                             int max)
{
  if (a.ne > max || a.nv > max) return a.ne;
  const double r = b.bound + a.radius;
  int n = 0;
  for (int e = 0; e < a.ne; e++) {
    if (over[a.edges[2 * e]].far & over[a.edges[2 * e + 1]].far) continue;
    const Vec3 p = a.vertex[a.edges[2 * e]], q = a.vertex[a.edges[2 * e + 1]];
    const Vec3 pq = q - p, pc = b.center - p;
    const double nt = dot(pc, pq), pqpq = dot(pq, pq);
    const double t = nt <= 0.0 ? 0.0 : (nt >= pqpq ? 1.0 : nt / pqpq);
    const Vec3 d = pc - t * pq;
    if (dot(d, d) <= r * r) out[n++] = e;
  }
  return n;
}

// A cheap separating axis: the line through the two centers. The cores' extents
// along it leave a gap wider than the reach: no feature is in contact.
EXADEM_INLINE bool separated_along_centers(const BodyView &i, const BodyView &j)
{
  const Vec3 u = i.center - j.center;    // towards i
  double lo_i = 1e300, hi_j = -1e300;
  for (int v = 0; v < i.nv; v++) {
    const double h = dot(i.vertex[v], u);
    lo_i = h < lo_i ? h : lo_i;
  }
  for (int v = 0; v < j.nv; v++) {
    const double h = dot(j.vertex[v], u);
    hi_j = h > hi_j ? h : hi_j;
  }
  // gap >= reach |u|, without the square root
  const double gap = lo_i - hi_j, reach = i.radius + j.radius;
  return gap >= 0.0 && gap * gap >= reach * reach * dot(u, u);
}

// All feature contacts between bodies i and j: emit(kind, feature_of_i,
// feature_of_j, contact) for each, kind a FeaturePair (for a vertex of j
// against a feature of i, kind is VERTEX_EDGE or VERTEX_FACE and the contact
// is still given from i's side: n from j to i). Returns the count.
// (on the host compiled for the processor's vector width too)
template <class Emit>
EXADEM_FEATURE_LOOP int feature_contacts(const BodyView &i_turned, const BodyView &j_turned,
                                         Emit &&emit, double tol = 1e-9)
{
  int count = 0;
  int feature = 0;
  FeatureContact c;
  if (separated_along_centers(i_turned, j_turned)) return 0;
  // (every vertex meets every face plane: the normals turned once)
  Vec3 normals_i[MAX_PLANES], normals_j[MAX_PLANES];
  const BodyView i = with_placed_normals(i_turned, normals_i, MAX_PLANES);
  const BodyView j = with_placed_normals(j_turned, normals_j, MAX_PLANES);
  double planes_i[MAX_PLANES], planes_j[MAX_PLANES];
  const double *plane_i = face_planes(i, planes_i), *plane_j = face_planes(j, planes_j);
  const double reach = i.radius + j.radius;
  // each body's vertices against the other's face planes (the first MAXE vertices;
  // those of a body with more are placed when tested). All of a body's vertices
  // beyond one face plane of the other by the reach: a separating plane.
  constexpr int MAXE = 64;
  OverFaces over_j[MAXE], over_i[MAXE];    // i's vertices over j's faces, j's over i's
  unsigned long long all_far = ~0ull;
  for (int v = 0; v < i.nv && v < MAXE; v++) {
    over_j[v] = over_faces(j, plane_j, i.vertex[v], reach);
    all_far &= over_j[v].far;
  }
  if (i.nv <= MAXE && all_far) return 0;
  all_far = ~0ull;
  for (int v = 0; v < j.nv && v < MAXE; v++) {
    over_i[v] = over_faces(i, plane_i, j.vertex[v], reach);
    all_far &= over_i[v].far;
  }
  if (j.nv <= MAXE && all_far) return 0;

  // (a vertex beyond a face plane by the reach, as most are, is passed over here:
  // vertex_against_body() is not inlined, and the call cost 3% of the octahedra drum's run)
  for (int v = 0; v < i.nv; v++) {
    const OverFaces o = v < MAXE ? over_j[v] : over_faces(j, plane_j, i.vertex[v], reach);
    if (o.hmax >= reach) continue;
    const int kind = vertex_against_body(i, v, j, o, true, tol, feature, c);
    if (kind >= 0) {
      emit(kind, v, feature, c);
      count++;
    }
  }
  for (int v = 0; v < j.nv; v++) {
    const OverFaces o = v < MAXE ? over_i[v] : over_faces(i, plane_i, j.vertex[v], reach);
    if (o.hmax >= reach) continue;
    const int kind = vertex_against_body(j, v, i, o, false, tol, feature, c);
    if (kind >= 0) {
      c.n = -c.n;    // seen from i
      emit(kind + 4, feature, v, c);    // 5: edge-vertex, 6: face-vertex
      count++;
    }
  }
  // edges within reach of the other body's bounding sphere (all of a body's, when it
  // has more than MAXE edges or vertices)
  int near_i[MAXE], near_j[MAXE];
  const bool all_i = i.ne > MAXE || i.nv > MAXE, all_j = j.ne > MAXE || j.nv > MAXE;
  const int ni = near_edges(i, j, over_j, near_i, MAXE);
  const int nj = near_edges(j, i, over_i, near_j, MAXE);
  // An edge-edge contact's direction lies in both edges' wedges: the closest point
  // of each edge is beyond a face plane beside the other edge, so one end of it is.
  // Per edge: the faces of the other body an end of it is beyond (up), the faces of
  // its own body beside it (side); all bits where they are unknown.
  const bool bits = i.nf <= 64 && j.nf <= 64 && !all_i && !all_j;
  auto side_bits = [&](const BodyView &b, int e) {
    const int f1 = b.edge_faces[2 * e], f2 = b.edge_faces[2 * e + 1];
    return (bits && f1 >= 0 && f2 >= 0) ? (1ull << f1) | (1ull << f2) : ~0ull;
  };
  // j's edges, their bounding spheres (about their midpoints) and wedge bits, once
  EdgeLine line_j[MAXE];
  Vec3 mid_j[MAXE];
  double half_j[MAXE];
  unsigned long long up_j[MAXE], side_j[MAXE];
  for (int b = 0; b < nj && b < MAXE; b++) {
    const int ej = all_j ? b : near_j[b];
    line_j[b] = edge_line(j, ej);
    mid_j[b] = line_j[b].a + 0.5 * line_j[b].u;
    half_j[b] = 0.5 * std::sqrt(line_j[b].uu);
    up_j[b] = bits ? over_i[j.edges[2 * ej]].above | over_i[j.edges[2 * ej + 1]].above : ~0ull;
    side_j[b] = side_bits(j, ej);
  }
  for (int a = 0; a < ni; a++) {
    const int ei = all_i ? a : near_i[a];
    const EdgeLine line_i = edge_line(i, ei);
    const Vec3 mid_i = line_i.a + 0.5 * line_i.u;
    const double half_i = 0.5 * std::sqrt(line_i.uu);
    const unsigned long long up_i =
        bits ? over_j[i.edges[2 * ei]].above | over_j[i.edges[2 * ei + 1]].above : ~0ull;
    const unsigned long long side_i = side_bits(i, ei);
    for (int b = 0; b < nj; b++) {
      const int ej = all_j ? b : near_j[b];
      const EdgeLine lj = b < MAXE ? line_j[b] : edge_line(j, ej);
      if (b < MAXE && (!(up_i & side_j[b]) || !(up_j[b] & side_i))) continue;
      // the edges' bounding spheres enlarged by the reach
      const Vec3 dm = mid_i - (b < MAXE ? mid_j[b] : lj.a + 0.5 * lj.u);
      const double lim = half_i + (b < MAXE ? half_j[b] : 0.5 * std::sqrt(lj.uu)) + reach;
      if (dot(dm, dm) > lim * lim) continue;
      c = edge_edge(i, ei, line_i, j, ej, lj, tol);
      if (c.contact) {
        emit(EDGE_EDGE, ei, ej, c);
        count++;
      }
    }
  }
  return count;
}

}    // namespace ExaDEM

#endif
