/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: the feature pairs of two sphero-polyhedra that can touch within
   a margin of motion, and the contacts found among them alone.

   feature_candidates() lists every feature pair that feature_contacts() could
   find in contact whose cores are closer than the reach r_i + r_j plus a
   margin. A rigid motion moves the distance between two core features by no
   more than it moves their points, so until the points of the two cores have
   moved by the margin in all (one center against the other, plus each body's
   turn; the caller keeps that account) no other feature pair comes within
   reach (edge pairs whose lines' closest points stay beyond an end of an edge
   meanwhile are left out: they make no edge-edge contact). candidate_contacts()
   then finds the contacts feature_contacts() finds,
   in the same order and with the same values, testing only the listed pairs
   with the same feature functions (in the turning octahedra drum, 7 candidates
   per pair of overlapping bounding spheres, of the 420 feature pairs of two
   octahedra).

   A candidate is one 16-bit word: kind (a FeaturePair, 5 and 6 for a vertex of
   j against an edge or a face of i), i's feature, j's feature (6 bits each).
   A pair with a body of more than 64 vertices, edges or faces lists each
   candidate in two words (kind and i's feature in 12 bits, j's feature), and
   without the screens that hold 64 features as bits: more candidates, each tested
   as the full test would. The list holds, in order: for each vertex of i in turn
   its candidate faces, edges and vertices of j; for each vertex of j its faces and
   edges of i; the edge pairs, by i's edge then j's.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_FEATURE_CANDIDATES_H
#define LMP_EXADEM_FEATURE_CANDIDATES_H

#include "exadem_polyhedron_geometry.h"

#include <cstdint>

namespace ExaDEM {

using FeatureCandidate = std::uint16_t;

// a pair of shapes with at most this many vertices, edges and faces each lists one
// word per candidate; others two (shapes of up to MAX_WIDE_FEATURES features; beyond
// that, or for more than MAX_LIST_WORDS words, the pair is tested in full each step)
constexpr int MAX_CANDIDATE_FEATURES = 64;
constexpr int MAX_WIDE_FEATURES = 4095;
constexpr int MAX_LIST_WORDS = 65534;

EXADEM_INLINE FeatureCandidate candidate(int kind, int fi, int fj)
{
  return (FeatureCandidate) (kind << 12 | fi << 6 | fj);
}
EXADEM_INLINE int candidate_kind(FeatureCandidate c) { return c >> 12; }
EXADEM_INLINE int candidate_i(FeatureCandidate c) { return (c >> 6) & 63; }
EXADEM_INLINE int candidate_j(FeatureCandidate c) { return c & 63; }

EXADEM_INLINE bool wide_candidates(const BodyView &i, const BodyView &j)
{
  constexpr int M = MAX_CANDIDATE_FEATURES;
  return i.nv > M || i.ne > M || i.nf > M || j.nv > M || j.ne > M || j.nf > M;
}

// the k-th candidate of a list, of one word or of two
template <bool Wide> struct CandidateList {
  const FeatureCandidate *c;
  EXADEM_INLINE int kind(int k) const { return Wide ? c[2 * k] >> 12 : candidate_kind(c[k]); }
  EXADEM_INLINE int fi(int k) const { return Wide ? c[2 * k] & 4095 : candidate_i(c[k]); }
  EXADEM_INLINE int fj(int k) const { return Wide ? c[2 * k + 1] : candidate_j(c[k]); }
};

EXADEM_INLINE double point_segment_distance_sq(Vec3 p, Vec3 a, Vec3 b)
{
  const Vec3 ab = b - a;
  const double nt = dot(p - a, ab), abab = dot(ab, ab);
  const double t = nt <= 0.0 ? 0.0 : (nt >= abab ? 1.0 : nt / abab);
  const Vec3 d = p - (a + t * ab);
  return dot(d, d);
}

// The closest points of two segments are an end of one and its closest point on
// the other, or the lines' closest points when both lie inside the segments.
EXADEM_INLINE double segment_distance_sq(Vec3 a, Vec3 b, Vec3 c, Vec3 d)
{
  const auto lower = [](double p, double q) { return q < p ? q : p; };
  double best = point_segment_distance_sq(a, c, d);
  best = lower(best, point_segment_distance_sq(b, c, d));
  best = lower(best, point_segment_distance_sq(c, a, b));
  best = lower(best, point_segment_distance_sq(d, a, b));
  const Vec3 u = b - a, v = d - c, w = a - c;
  const double uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), uw = dot(u, w), vw = dot(v, w);
  const double det = uu * vv - uv * uv;
  if (det > 1e-12 * uu * vv) {
    const double ns = uv * vw - vv * uw, nt = uu * vw - uv * uw;
    if (ns > 0.0 && ns < det && nt > 0.0 && nt < det) {
      const Vec3 e = (a + (ns / det) * u) - (c + (nt / det) * v);
      best = lower(best, dot(e, e));
    }
  }
  return best;
}

// Whether the closest points of the lines through edges pq (of one body) and rs (of the
// other) stay off the interior of pq until the points of the two cores have moved by
// the margin in all: then no edge-edge contact of the two comes within it. The lines'
// closest point on pq is where pq crosses the plane through line rs whose normal n is
// the part of u = q - p across v = s - r; an end of pq beyond that plane by h stays
// beyond it while h exceeds the margin (the end against rs) plus the end's distance to
// rs times the turn of n. The turns move the ends by at most the margin in all, so
// |du|/|u| + |dv|/|v| <= 2 margin / l (l the shorter edge); the unit vectors along u and
// v turn by at most (pi/2) of that, w (the part of u/|u| across v/|v|, |w| = the sine of
// the edges' angle) changes by at most twice their turns, 2 pi margin / l, and n = w/|w|
// turns by at most asin(2 pi margin / (l |w|)) <= pi^2 margin / (l |w|). (Two thirds of
// the edge pairs within reach in the settled octahedra bed of bench/exadem_drum lie so.)
EXADEM_INLINE bool crossing_stays_off(Vec3 p, Vec3 q, Vec3 r, Vec3 s, double margin)
{
  const Vec3 u = q - p, v = s - r;
  const double uu = dot(u, u), vv = dot(v, v);
  if (!(uu > 0.0 && vv > 0.0)) return false;
  const Vec3 w = u - (dot(u, v) / vv) * v;    // |w| = |u| sin(angle)
  const double wl = length(w), ul = std::sqrt(uu), ell = std::min(ul, std::sqrt(vv));
  const double sin_angle = wl / ul;
  constexpr double PI = 3.14159265358979323846;
  if (!(2.0 * PI * margin < ell * sin_angle)) return false;    // (no bound on n's turn)
  const double turn_n = PI * PI * margin / (ell * sin_angle);
  const Vec3 n = (1.0 / wl) * w;
  const double h_p = dot(p - r, n), h_q = h_p + wl;    // heights of p and q over the plane
  auto slack = [&](Vec3 end) {
    return (margin + std::sqrt(point_segment_distance_sq(end, r, s)) * turn_n) * (1.0 + 1e-9);
  };
  return (h_q < 0.0 && -h_q > slack(q)) || (h_p > 0.0 && h_p > slack(p));
}

// An edge pair within reach whose lines' closest points stay off either edge's interior
// (crossing_stays_off) makes no edge-edge contact within the margin.
EXADEM_INLINE bool edges_may_cross(Vec3 p, Vec3 q, Vec3 r, Vec3 s, double margin)
{
  return !crossing_stays_off(p, q, r, s, margin) && !crossing_stays_off(r, s, p, q, margin);
}

// A wide pair's edge pairs within reach, put(EDGE_EDGE, ei, ej): the edges near the
// other body's bounding sphere (of a body of more than NW edges, all of them, screened
// in the loop), each pair's bounding spheres first.
template <class Put>
void wide_edge_candidates(const BodyView &i, const BodyView &j, double margin, double reach, Put &&put)
{
  constexpr int NW = 256;
  int near_i[NW], near_j[NW];
  auto near_other = [&](const BodyView &a, int e, const BodyView &b) {
    const Vec3 p = a.vertex[a.edges[2 * e]], q = a.vertex[a.edges[2 * e + 1]];
    const double r = b.bound + a.radius + margin;
    return point_segment_distance_sq(b.center, p, q) <= r * r;
  };
  auto near = [&](const BodyView &a, const BodyView &b, int *out) {
    if (a.ne > NW) return a.ne;
    int n = 0;
    for (int e = 0; e < a.ne; e++)
      if (near_other(a, e, b)) out[n++] = e;
    return n;
  };
  const bool all_i = i.ne > NW, all_j = j.ne > NW;
  const int ni = near(i, j, near_i), nj = near(j, i, near_j);
  for (int a = 0; a < ni; a++) {
    const int ei = all_i ? a : near_i[a];
    if (all_i && !near_other(i, ei, j)) continue;
    const Vec3 p = i.vertex[i.edges[2 * ei]], q = i.vertex[i.edges[2 * ei + 1]];
    const Vec3 mid_i = 0.5 * (p + q);
    const double lim_i = 0.5 * length(q - p) + reach;
    for (int b = 0; b < nj; b++) {
      const int ej = all_j ? b : near_j[b];
      if (all_j && !near_other(j, ej, i)) continue;
      const Vec3 pj = j.vertex[j.edges[2 * ej]], qj = j.vertex[j.edges[2 * ej + 1]];
      const Vec3 dm = mid_i - 0.5 * (pj + qj);
      const double lim = lim_i + 0.5 * length(qj - pj);
      if (dot(dm, dm) > lim * lim) continue;
      if (segment_distance_sq(p, q, pj, qj) < reach * reach && edges_may_cross(p, q, pj, qj, margin))
        put(EDGE_EDGE, ei, ej);
    }
  }
}

// (Wide: the pair's kind of list, fixed at compile time so that the one-word lists'
// code has none of the two-word lists' branches)
template <bool Wide, class Out>
int feature_candidates_of(const BodyView &i_turned, const BodyView &j_turned, double margin, Out &&out)
{
  constexpr int M = MAX_CANDIDATE_FEATURES;
  Vec3 normals_i[M], normals_j[M];    // (every vertex meets every face plane: turned once)
  const BodyView i = with_placed_normals(i_turned, normals_i, M);
  const BodyView j = with_placed_normals(j_turned, normals_j, M);
  // the bodies grown by half the margin each: what touches them now is a candidate
  BodyView ig = i, jg = j;
  ig.radius += 0.5 * margin;
  ig.bound += 0.5 * margin;
  jg.radius += 0.5 * margin;
  jg.bound += 0.5 * margin;
  if (separated_along_centers(ig, jg)) return 0;
  const double reach = (ig.radius + jg.radius) * (1.0 + 1e-12);    // (round-off on the safe side)
  double planes_i[MAX_PLANES], planes_j[MAX_PLANES];
  const double *plane_i = face_planes(i, planes_i), *plane_j = face_planes(j, planes_j);
  // i's vertices over j's faces, j's over i's (a wide pair: asked of the vertices near
  // the other body only). All of a body's vertices beyond one face plane of the other
  // by the reach: a separating plane.
  OverFaces over_j[M], over_i[M];
  if constexpr (!Wide) {
    unsigned long long all_far = ~0ull;
    for (int v = 0; v < i.nv; v++) {
      over_j[v] = over_faces(j, plane_j, i.vertex[v], reach);
      all_far &= over_j[v].far;
    }
    if (all_far && j.nf > 0) return 0;
    all_far = ~0ull;
    for (int v = 0; v < j.nv; v++) {
      over_i[v] = over_faces(i, plane_i, j.vertex[v], reach);
      all_far &= over_i[v].far;
    }
    if (all_far && i.nf > 0) return 0;
  }

  // The wedge of an edge, where a vertex-edge or edge-edge contact lies, is above one of
  // the edge's two face planes. While the points move by the margin in all, a point's
  // height over a plane of body b changes by the margin plus the turn of the plane's
  // normal times the distance (< reach): by a turn a, at most reach a <= 1.6 reach
  // margin / r_b for b's farthest vertex at r_b. So what is below both planes by more
  // than that cannot reach the wedge (and below a face's plane by the margin, the face).
  auto below = [&](const BodyView &b) {
    const double r = b.bound - b.radius;
    return r > 0.0 ? margin * (1.0 + 1.6 * reach / r) : 1e300;
  };
  const double below_i = below(i), below_j = below(j);
  // i's vertices that high over j's face planes, j's (wide: not screened, all bits)
  unsigned long long up_j[M], up_i[M];
  for (int v = 0; v < i.nv && !Wide; v++) {
    up_j[v] = 0;
    for (int f = 0; f < j.nf; f++)
      up_j[v] |= (unsigned long long) (height_over_face(j, plane_j, f, i.vertex[v]) > -below_j) << f;
  }
  for (int v = 0; v < j.nv && !Wide; v++) {
    up_i[v] = 0;
    for (int f = 0; f < i.nf; f++)
      up_i[v] |= (unsigned long long) (height_over_face(i, plane_i, f, j.vertex[v]) > -below_i) << f;
  }
  // whether a point that high over b's face planes (up) may reach the wedge of b's edge
  // e (an edge without two faces: always)
  auto beside = [](unsigned long long up, const BodyView &b, int e) {
    const int f1 = b.edge_faces[2 * e], f2 = b.edge_faces[2 * e + 1];
    return Wide || f1 < 0 || f2 < 0 || (up & ((1ull << f1) | (1ull << f2))) != 0;
  };

  int count = 0;    // (words)
  auto put = [&](int kind, int fi, int fj) {
    if constexpr (Wide) {
      out((FeatureCandidate) (kind << 12 | fi));
      out((FeatureCandidate) fj);
      count += 2;
    } else {
      out(candidate(kind, fi, fj));
      count++;
    }
  };
  // vertex va of body a against the faces, edges (and vertices) of body b
  auto vertex_candidates = [&](const BodyView &a, int va, const BodyView &b, const double *plane_b,
                               const OverFaces &o, unsigned long long up, bool of_i)
                               EXADEM_LAMBDA_FORCE_INLINE {
    const Vec3 p = a.vertex[va];
    if (o.hmax >= reach) return;
    const Vec3 dc = p - b.center;
    const double lim = b.bound + a.radius + margin;
    if (dot(dc, dc) > lim * lim) return;
    auto emit = [&](int kind, int feature) {
      if (of_i)
        put(kind, va, feature);
      else
        put(kind + 4, feature, va);
    };
    for (int f = 0; f < b.nf; f++) {
      // within reach of the face: of its plane, and of the ball about its vertices
      const double h = height_over_face(b, plane_b, f, p);
      if (!(h > -margin && h < reach)) continue;
      const int *fv = b.face_vertices + b.face_offsets[f];
      const int m = b.face_offsets[f + 1] - b.face_offsets[f];
      Vec3 mid = {0.0, 0.0, 0.0};
      for (int k = 0; k < m; k++) mid = mid + b.vertex[fv[k]];
      mid = (1.0 / m) * mid;
      double rsq = 0.0;
      for (int k = 0; k < m; k++) {
        const Vec3 d = b.vertex[fv[k]] - mid;
        rsq = dot(d, d) > rsq ? dot(d, d) : rsq;
      }
      const double r = std::sqrt(rsq) + reach;
      if (dot(p - mid, p - mid) < r * r) emit(VERTEX_FACE, f);
    }
    for (int e = 0; e < b.ne; e++)
      if (beside(up, b, e) &&
          point_segment_distance_sq(p, b.vertex[b.edges[2 * e]], b.vertex[b.edges[2 * e + 1]]) <
              reach * reach)
        emit(VERTEX_EDGE, e);
    if (of_i)
      for (int v = 0; v < b.nv; v++)
        if (dot(p - b.vertex[v], p - b.vertex[v]) < reach * reach) emit(VERTEX_VERTEX, v);
  };
  if constexpr (Wide) {
    // the vertices within the other's bounding sphere alone
    auto near_vertex = [&](const BodyView &a, int v, const BodyView &b) {
      const Vec3 dc = a.vertex[v] - b.center;
      const double lim = b.bound + a.radius + margin;
      return dot(dc, dc) <= lim * lim;
    };
    for (int v = 0; v < i.nv; v++)
      if (near_vertex(i, v, j))
        vertex_candidates(i, v, j, plane_j, over_faces(j, plane_j, i.vertex[v], reach), ~0ull, true);
    for (int v = 0; v < j.nv; v++)
      if (near_vertex(j, v, i))
        vertex_candidates(j, v, i, plane_i, over_faces(i, plane_i, j.vertex[v], reach), ~0ull, false);
    wide_edge_candidates(i, j, margin, reach, put);
  } else {
    for (int v = 0; v < i.nv; v++) vertex_candidates(i, v, j, plane_j, over_j[v], up_j[v], true);
    for (int v = 0; v < j.nv; v++) vertex_candidates(j, v, i, plane_i, over_i[v], up_i[v], false);
    int near_i[M], near_j[M];
    const int ni = near_edges(ig, jg, over_j, near_i, M);
    const int nj = near_edges(jg, ig, over_i, near_j, M);
    for (int a = 0; a < ni; a++) {
      const int ei = near_i[a];
      const Vec3 p = i.vertex[i.edges[2 * ei]], q = i.vertex[i.edges[2 * ei + 1]];
      const unsigned long long up_ei = up_j[i.edges[2 * ei]] | up_j[i.edges[2 * ei + 1]];
      for (int b = 0; b < nj; b++) {
        const int ej = near_j[b];
        // (the closest point of each edge in the other's wedge: an end of it that high)
        if (!beside(up_ei, j, ej) || !beside(up_i[j.edges[2 * ej]] | up_i[j.edges[2 * ej + 1]], i, ei))
          continue;
        const Vec3 r = j.vertex[j.edges[2 * ej]], s = j.vertex[j.edges[2 * ej + 1]];
        if (segment_distance_sq(p, q, r, s) < reach * reach && edges_may_cross(p, q, r, s, margin))
          put(EDGE_EDGE, ei, ej);
      }
    }
  }
  return count <= MAX_LIST_WORDS ? count : -1;
}

// The candidate feature pairs of bodies i and j within the margin, through out(word)
// in the order above. Returns the count of words, or -1 for a body with more than
// MAX_WIDE_FEATURES vertices, edges or faces or a list of more than MAX_LIST_WORDS
// (feature_contacts() then).
template <class Out>
int feature_candidates(const BodyView &i, const BodyView &j, double margin, Out &&out)
{
  constexpr int W = MAX_WIDE_FEATURES;
  if (i.nv > W || i.ne > W || i.nf > W || j.nv > W || j.ne > W || j.nf > W) return -1;
  if (wide_candidates(i, j)) return feature_candidates_of<true>(i, j, margin, out);
  return feature_candidates_of<false>(i, j, margin, out);
}

// Whether p is beyond one of the two face planes beside edge e of b (heights as
// face_planes() makes them; an edge without two faces: yes). A contact in the edge's
// wedge is; the wedge test alone, with its tolerance, also takes points inside a flat
// edge's faces, which feature_contacts() passes over by this test too (asked here of
// the contacts found only: it cost 15% of the turning drum when asked of each candidate).
EXADEM_INLINE bool beyond_a_face_beside(const BodyView &b, int e, Vec3 p)
{
  const int f1 = b.edge_faces[2 * e], f2 = b.edge_faces[2 * e + 1];
  if (f1 < 0 || f2 < 0) return true;
  for (int s = 0; s < 2; s++) {
    const int f = s ? f2 : f1;
    const Vec3 n = face_normal_of(b, f);
    if (dot(p, n) - dot(b.vertex[b.face_vertices[b.face_offsets[f]]], n) > 0.0) return true;
  }
  return false;
}

// The contacts among the n candidates of a list, as feature_contacts() gives them:
// per vertex the one closest feature (the face it is farthest beyond, if it lies over
// it, else the first edge, then vertex, in reach), then the edge pairs. Returns the
// count.
template <bool Wide, class Emit>
EXADEM_FEATURE_LOOP int listed_contacts(const BodyView &i, const BodyView &j, const FeatureCandidate *words,
                                        int n, Emit &&emit, double tol)
{
  const CandidateList<Wide> cand = {words};
  const double reach = i.radius + j.radius;
  int count = 0, k = 0;
  while (k < n && cand.kind(k) != EDGE_EDGE) {
    const bool of_i = cand.kind(k) <= VERTEX_FACE;
    const int v = of_i ? cand.fi(k) : cand.fj(k);
    const BodyView &a = of_i ? i : j, &b = of_i ? j : i;
    // this vertex's candidates: kinds face, edge, vertex (of b) in turn
    int end = k + 1;
    while (end < n && cand.kind(end) != EDGE_EDGE &&
           (cand.kind(end) <= VERTEX_FACE) == of_i &&
           (of_i ? cand.fi(end) : cand.fj(end)) == v)
      end++;
    const int face_kind = of_i ? VERTEX_FACE : VERTEX_FACE + 4;
    const int edge_kind = of_i ? VERTEX_EDGE : VERTEX_EDGE + 4;
    auto feature_of_b = [&](int kc) { return of_i ? cand.fj(kc) : cand.fi(kc); };
    const Vec3 p = a.vertex[v], dc = p - b.center;
    int kind = -1, feature = 0;
    FeatureContact c;
    if (dot(dc, dc) <= (b.bound + a.radius) * (b.bound + a.radius)) {
      // the candidate face p is farthest beyond (heights as face_planes() makes them)
      double hmax = -1e300;
      int fmax = -1, kk = k;
      for (; kk < end && cand.kind(kk) == face_kind; kk++) {
        const int f = feature_of_b(kk);
        const Vec3 nf = face_normal_of(b, f);
        const double h = dot(p, nf) - dot(b.vertex[b.face_vertices[b.face_offsets[f]]], nf);
        if (h > hmax) {
          hmax = h;
          fmax = f;
        }
      }
      if (hmax < reach) {
        if (hmax > 0.0) {
          c = vertex_face(a, v, b, fmax);
          if (c.contact) {
            kind = VERTEX_FACE;
            feature = fmax;
          }
        }
        for (; kind < 0 && kk < end && cand.kind(kk) == edge_kind; kk++) {
          const int e = feature_of_b(kk);
          c = vertex_edge(a, v, b, e, tol);
          if (c.contact && beyond_a_face_beside(b, e, p)) {
            kind = VERTEX_EDGE;
            feature = e;
          }
        }
        for (; kind < 0 && kk < end; kk++) {
          if (cand.kind(kk) != VERTEX_VERTEX) continue;
          const int w = cand.fj(kk);
          c = vertex_vertex(a, v, b, w, tol);
          if (c.contact) {
            kind = VERTEX_VERTEX;
            feature = w;
          }
        }
      }
    }
    if (kind >= 0) {
      if (of_i) {
        emit(kind, v, feature, c);
      } else {
        c.n = -c.n;    // seen from i
        emit(kind + 4, feature, v, c);
      }
      count++;
    }
    k = end;
  }
  EdgeLine line_i = {};
  int line_of = -1;
  for (; k < n; k++) {
    const int ei = cand.fi(k), ej = cand.fj(k);
    if (ei != line_of) {
      line_i = edge_line(i, ei);
      line_of = ei;
    }
    const FeatureContact c = edge_edge(i, ei, line_i, j, ej, edge_line(j, ej), tol);
    // (each edge's closest point beyond a face plane beside the other: an end of it is)
    const Vec3 ai = i.vertex[i.edges[2 * ei]], bi = i.vertex[i.edges[2 * ei + 1]];
    const Vec3 aj = j.vertex[j.edges[2 * ej]], bj = j.vertex[j.edges[2 * ej + 1]];
    if (c.contact && (beyond_a_face_beside(j, ej, ai) || beyond_a_face_beside(j, ej, bi)) &&
        (beyond_a_face_beside(i, ei, aj) || beyond_a_face_beside(i, ei, bj))) {
      emit(EDGE_EDGE, ei, ej, c);
      count++;
    }
  }
  return count;
}

// The contacts among the candidates cand[0..n) (n words) of feature_candidates(), as
// feature_contacts() gives them.
// (each kind of list its own function, compiled for each processor)
template <class Emit>
EXADEM_INLINE int candidate_contacts(const BodyView &i, const BodyView &j, const FeatureCandidate *cand, int n,
                                     Emit &&emit, double tol = 1e-9)
{
  if (wide_candidates(i, j)) return listed_contacts<true>(i, j, cand, n / 2, emit, tol);
  return listed_contacts<false>(i, j, cand, n, emit, tol);
}

}    // namespace ExaDEM

#endif
