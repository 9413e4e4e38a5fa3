/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

// Feature-pair contact detection (exadem_polyhedron_geometry.h) against libccd's
// GJK+EPA penetration of the rounded bodies, on thousands of random poses; swap
// symmetry and rigid-motion invariance. The insertion's overlap test
// (exadem_body_overlap.h) against libccd's GJK intersection, deep overlaps included.

#include "exadem_body_overlap.h"
#include "test_bodies.h"

#include <ccd/ccd.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace ExaDEM;
using namespace ExaDEM::test;

namespace {

// libccd support of a rounded body (core support plus the radius along dir)
void support(const void *obj, const ccd_vec3_t *dir, ccd_vec3_t *out)
{
  const Placed *p = static_cast<const Placed *>(obj);
  const Vec3 d = {ccdVec3X(dir), ccdVec3Y(dir), ccdVec3Z(dir)};
  double best = -1e300;
  Vec3 arg = p->vertex[0];
  for (const Vec3 &v : p->vertex)
    if (dot(v, d) > best) {
      best = dot(v, d);
      arg = v;
    }
  const double len = std::sqrt(dot(d, d));
  const Vec3 s = arg + (p->radius / len) * d;
  ccdVec3Set(out, s.x, s.y, s.z);
}

void center(const void *obj, ccd_vec3_t *out)
{
  const Placed *p = static_cast<const Placed *>(obj);
  ccdVec3Set(out, p->x.x, p->x.y, p->x.z);
}

// Exact distance between two disjoint convex cores by brute force over every
// vertex-face pair (projection inside the face) and every pair of (clamped)
// segments: no Voronoi regions, no pruning.
double segment_distance(Vec3 a, Vec3 b, Vec3 c, Vec3 d)
{
  // minimize over s, t in [0, 1]: coarse-to-fine on the convex function
  double best = 1e300;
  for (int ka = 0; ka <= 1; ka++) {
    const Vec3 p = ka ? b : a;
    const Vec3 cd = d - c;
    double t = std::min(1.0, std::max(0.0, dot(p - c, cd) / dot(cd, cd)));
    const Vec3 q = c + t * cd;
    best = std::min(best, std::sqrt(dot(p - q, p - q)));
    const Vec3 q2 = ka ? d : c;
    const Vec3 ab = b - a;
    double s = std::min(1.0, std::max(0.0, dot(q2 - a, ab) / dot(ab, ab)));
    const Vec3 p2 = a + s * ab;
    best = std::min(best, std::sqrt(dot(p2 - q2, p2 - q2)));
  }
  const Vec3 u = b - a, v = d - c, w = a - c;
  const double uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), uw = dot(u, w), vw = dot(v, w);
  const double det = uu * vv - uv * uv;
  if (det > 1e-14 * uu * vv) {
    const double s = (uv * vw - vv * uw) / det, t = (uu * vw - uv * uw) / det;
    if (s >= 0 && s <= 1 && t >= 0 && t <= 1) {
      const Vec3 e = (a + s * u) - (c + t * v);
      best = std::min(best, std::sqrt(dot(e, e)));
    }
  }
  return best;
}

double point_face_distance(Vec3 p, const Placed &b, int f)
{
  const Shape &s = *b.shape;
  const Vec3 n = rotate(b.q, s.face_normals[f]);    // (turned here, not as the view turns it)
  const int *fv = s.face(f);
  const int m = s.face_size(f);
  const double h = dot(p - b.vertex[fv[0]], n);
  const Vec3 q = p - h * n;
  for (int k = 0; k < m; k++)
    if (dot(cross(b.vertex[fv[(k + 1) % m]] - b.vertex[fv[k]], q - b.vertex[fv[k]]), n) < 0.0) return 1e300;
  return std::fabs(h);
}

double core_distance(const Placed &a, const Placed &b)
{
  double best = 1e300;
  for (int pass = 0; pass < 2; pass++) {
    const Placed &p = pass ? b : a, &q = pass ? a : b;
    for (const Vec3 &v : p.vertex) {
      for (const Vec3 &w : q.vertex) best = std::min(best, std::sqrt(dot(v - w, v - w)));
      for (int f = 0; f < q.shape->nfaces(); f++) best = std::min(best, point_face_distance(v, q, f));
    }
  }
  for (int e = 0; e < a.shape->nedges(); e++)
    for (int g = 0; g < b.shape->nedges(); g++)
      best = std::min(best, segment_distance(a.vertex[a.shape->edges[2 * e]], a.vertex[a.shape->edges[2 * e + 1]],
                                             b.vertex[b.shape->edges[2 * g]], b.vertex[b.shape->edges[2 * g + 1]]));
  return best;
}

struct Found {
  int kind;
  FeatureContact c;
};

std::vector<Found> contacts_of(const Placed &i, const Placed &j)
{
  std::vector<Found> out;
  feature_contacts(i.view(), j.view(), [&](int kind, int, int, const FeatureContact &c) {
    out.push_back({kind, c});
  });
  return out;
}

}    // namespace

TEST(PolyhedronContacts, DeepestContactIsTheRoundedBodiesPenetration)
{
  const std::vector<Shape> shapes = test_shapes();
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = ccd.support2 = support;
  ccd.center1 = ccd.center2 = center;
  ccd.max_iterations = 20000;
  ccd.epa_tolerance = 1e-12;

  int tested = 0, kinds[8] = {0};
  double worst_dn = 0.0, worst_n = 0.0, worst_exact = 0.0;
  for (int trial = 0; tested < 3000 && trial < 200000; trial++) {
    const Shape &a = shapes[trial % shapes.size()];
    const Shape &b = shapes[(trial / shapes.size()) % shapes.size()];
    const Placed pi(a, {0.0, 0.0, 0.0}, random_quat(rng));
    // j along a random direction, at a distance where the rounded bodies may touch
    Vec3 u = {uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5};
    u = (1.0 / std::sqrt(dot(u, u))) * u;
    const double reach = a.bounding_radius + b.bounding_radius;
    const Placed pj(b, (reach * (0.3 + 0.7 * uni(rng))) * u, random_quat(rng));
    // cores apart, rounded bodies overlapping
    Placed ci(a, pi.x, pi.q, 0.0), cj(b, pj.x, pj.q, 0.0);
    if (ccdGJKIntersect(&ci, &cj, &ccd)) continue;
    ccd_real_t depth;
    ccd_vec3_t dir, pos;
    if (ccdGJKPenetration(&pi, &pj, &ccd, &depth, &dir, &pos) != 0) continue;
    tested++;
    const std::vector<Found> found = contacts_of(pi, pj);
    ASSERT_FALSE(found.empty()) << "trial " << trial << " depth " << depth;
    const Found *deepest = &found[0];
    for (const Found &f : found) {
      if (f.c.dn > deepest->c.dn) deepest = &f;
      EXPECT_GT(f.c.dn, 0.0);
      EXPECT_NEAR(std::sqrt(dot(f.c.n, f.c.n)), 1.0, 1e-12);
    }
    kinds[deepest->kind]++;
    const double scale = a.radius + b.radius;
    // exactly r_i + r_j less the distance of the cores
    const double exact = scale - core_distance(pi, pj);
    EXPECT_NEAR(deepest->c.dn, exact, 1e-12 * scale) << "trial " << trial;
    worst_exact = std::max(worst_exact, std::fabs(deepest->c.dn - exact) / scale);
    worst_dn = std::max(worst_dn, std::fabs(deepest->c.dn - depth) / scale);
    // libccd's direction is the one to move obj2 along to separate them: -n
    const Vec3 d = {ccdVec3X(&dir), ccdVec3Y(&dir), ccdVec3Z(&dir)};
    worst_n = std::max(worst_n, 1.0 + dot(deepest->c.n, d));
  }
  EXPECT_EQ(tested, 3000);
  std::printf("[ measured ] %d poses: max |dn - ccd depth| / (r_i + r_j) = %.2e, max 1 - |n.dir| = %.2e,"
              " max |dn - brute-force depth| / (r_i + r_j) = %.2e; deepest by kind VV %d VE %d VF %d"
              " EE %d EV %d FV %d\n", tested, worst_dn, worst_n, worst_exact, kinds[0], kinds[1],
              kinds[2], kinds[3], kinds[5], kinds[6]);
  // EPA stops short on curved surfaces: its direction is off by up to ~0.015 rad
  // here, its depth (stationary in the direction) by its square
  EXPECT_LT(worst_dn, 5e-5);
  EXPECT_LT(worst_n, 5e-4);
  for (int k : {0, 1, 2, 3, 5, 6}) EXPECT_GT(kinds[k], 0) << "kind " << k;
}

TEST(PolyhedronContacts, SwapSymmetryAndRigidMotion)
{
  const std::vector<Shape> shapes = test_shapes();
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  int compared = 0;
  for (int trial = 0; compared < 1000 && trial < 100000; trial++) {
    const Shape &a = shapes[trial % shapes.size()];
    const Shape &b = shapes[(trial * 7 + 3) % shapes.size()];
    Vec3 u = {uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5};
    u = (1.0 / std::sqrt(dot(u, u))) * u;
    const Quat qa = random_quat(rng), qb = random_quat(rng);
    const Vec3 xb = ((a.bounding_radius + b.bounding_radius) * (0.4 + 0.6 * uni(rng))) * u;
    const std::vector<Found> ij = contacts_of(Placed(a, {0, 0, 0}, qa), Placed(b, xb, qb));
    if (ij.empty()) continue;
    compared++;
    // swapped: the same contacts, normals reversed
    std::vector<Found> ji = contacts_of(Placed(b, xb, qb), Placed(a, {0, 0, 0}, qa));
    ASSERT_EQ(ij.size(), ji.size()) << "trial " << trial;
    auto key = [](const Found &f) { return f.c.dn * 1e6 + f.c.point.x; };
    std::vector<Found> s1 = ij, s2 = ji;
    std::sort(s1.begin(), s1.end(), [&](const Found &p, const Found &q) { return key(p) < key(q); });
    std::sort(s2.begin(), s2.end(), [&](const Found &p, const Found &q) { return key(p) < key(q); });
    for (size_t k = 0; k < s1.size(); k++) {
      EXPECT_NEAR(s1[k].c.dn, s2[k].c.dn, 1e-12);
      const Vec3 dp = s1[k].c.point - s2[k].c.point, dn = s1[k].c.n + s2[k].c.n;
      EXPECT_LT(std::sqrt(dot(dp, dp)), 1e-12);
      EXPECT_LT(std::sqrt(dot(dn, dn)), 1e-12);
    }
    // both moved rigidly: the same overlaps, points and normals moved with them
    const Quat g = random_quat(rng);
    const Vec3 shift = {uni(rng) * 10, uni(rng) * 10 - 5, uni(rng)};
    const std::vector<Found> moved =
        contacts_of(Placed(a, shift, multiply(g, qa)), Placed(b, shift + rotate(g, xb), multiply(g, qb)));
    ASSERT_EQ(moved.size(), ij.size());
    for (size_t k = 0; k < ij.size(); k++) {
      EXPECT_NEAR(moved[k].c.dn, ij[k].c.dn, 1e-12);
      const Vec3 dp = moved[k].c.point - (shift + rotate(g, ij[k].c.point));
      const Vec3 dn = moved[k].c.n - rotate(g, ij[k].c.n);
      EXPECT_LT(std::sqrt(dot(dp, dp)), 1e-10);
      EXPECT_LT(std::sqrt(dot(dn, dn)), 1e-10);
    }
  }
  EXPECT_EQ(compared, 1000);
}

// The geometry of a feature pair found again from its kind and features (for the
// settlement of a contact that ended): the contact itself where the pair is in
// contact, and, moved apart, the distance of the two features' cores by brute force
// (a vertex beside a face: to the face's boundary).
TEST(PolyhedronContacts, FeaturePairGeometryIsTheContactAndTheFeaturesDistance)
{
  const std::vector<Shape> shapes = test_shapes();
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  int compared = 0, apart = 0, kinds[7] = {0};
  double worst_edge = 0.0;
  for (int trial = 0; compared < 2000 && trial < 200000; trial++) {
    const Shape &a = shapes[trial % shapes.size()];
    const Shape &b = shapes[(trial * 5 + 1) % shapes.size()];
    Vec3 u = {uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5};
    u = (1.0 / std::sqrt(dot(u, u))) * u;
    const Quat qa = random_quat(rng), qb = random_quat(rng);
    const Vec3 xb = ((a.bounding_radius + b.bounding_radius) * (0.4 + 0.6 * uni(rng))) * u;
    const Placed pi(a, {0, 0, 0}, qa), pj(b, xb, qb);
    struct Contact {
      int kind, fi, fj;
      FeatureContact c;
    };
    std::vector<Contact> found;
    feature_contacts(pi.view(), pj.view(), [&](int kind, int fi, int fj, const FeatureContact &c) {
      found.push_back({kind, fi, fj, c});
    });
    for (const Contact &f : found) {
      compared++;
      kinds[f.kind]++;
      const FeatureContact g = feature_pair_geometry(pi.view(), pj.view(), f.kind, f.fi, f.fj);
      ASSERT_TRUE(g.contact);
      EXPECT_NEAR(g.dn, f.c.dn, 1e-12) << "kind " << f.kind;
      const Vec3 dp = g.point - f.c.point, dn = g.n - f.c.n;
      EXPECT_LT(std::sqrt(dot(dp, dp)), 1e-12) << "kind " << f.kind;
      EXPECT_LT(std::sqrt(dot(dn, dn)), 1e-12) << "kind " << f.kind;
      if (f.kind == EDGE_EDGE) worst_edge = std::max(worst_edge, std::sqrt(dot(dn, dn)));

      // j moved away along u: the features' cores by brute force
      const Placed far_j(b, xb + (a.radius + b.radius) * u, qb);
      const FeatureContact h = feature_pair_geometry(pi.view(), far_j.view(), f.kind, f.fi, f.fj);
      ASSERT_TRUE(h.contact);
      const bool vertex_i = f.kind <= VERTEX_FACE || f.kind == VERTEX_VERTEX + 4;
      const bool vertex_j = f.kind == VERTEX_VERTEX || f.kind >= VERTEX_VERTEX + 4;
      double d;
      auto edge_of = [](const Placed &p, int e, int end) { return p.vertex[p.shape->edges[2 * e + end]]; };
      if (f.kind == VERTEX_FACE || f.kind == VERTEX_FACE + 4) {
        // over the face: its plane's height; beside it: the closest boundary point
        const Placed &face_body = f.kind == VERTEX_FACE ? far_j : pi;
        const int face = f.kind == VERTEX_FACE ? f.fj : f.fi;
        const Vec3 p = f.kind == VERTEX_FACE ? pi.vertex[f.fi] : far_j.vertex[f.fj];
        const Vec3 n = rotate(face_body.q, face_body.shape->face_normals[face]);
        const int *fv = face_body.shape->face(face);
        d = point_face_distance(p, face_body, face) < 1e300
            ? dot(p - face_body.vertex[fv[0]], n) : 1e300;
        for (int k = 0; d == 1e300 && k < face_body.shape->face_size(face); k++) {
          const int m = face_body.shape->face_size(face);
          double edge_min = 1e300;
          for (int e = 0; e < m; e++)
            edge_min = std::min(edge_min, segment_distance(p, p, face_body.vertex[fv[e]],
                                                           face_body.vertex[fv[(e + 1) % m]]));
          d = edge_min;
        }
      } else if (vertex_i && vertex_j) {
        const Vec3 e = pi.vertex[f.fi] - far_j.vertex[f.fj];
        d = std::sqrt(dot(e, e));
      } else if (vertex_i) {
        d = segment_distance(pi.vertex[f.fi], pi.vertex[f.fi], edge_of(far_j, f.fj, 0), edge_of(far_j, f.fj, 1));
      } else if (vertex_j) {
        d = segment_distance(far_j.vertex[f.fj], far_j.vertex[f.fj], edge_of(pi, f.fi, 0), edge_of(pi, f.fi, 1));
      } else {
        d = segment_distance(edge_of(pi, f.fi, 0), edge_of(pi, f.fi, 1), edge_of(far_j, f.fj, 0),
                             edge_of(far_j, f.fj, 1));
      }
      EXPECT_NEAR(h.dn, a.radius + b.radius - d, 1e-12) << "kind " << f.kind;
      EXPECT_NEAR(std::sqrt(dot(h.n, h.n)), 1.0, 1e-12);
      apart += h.dn < 0.0;
    }
  }
  std::printf("[ measured ] %d contacts, %d apart once moved; edge pairs' normals within %.1e of "
              "the contacts'\n", compared, apart, worst_edge);
  EXPECT_GE(compared, 2000);
  EXPECT_GT(apart, compared / 2);
  for (int k : {0, 1, 2, 3, 5, 6}) EXPECT_GT(kinds[k], 0) << "kind " << k;
}

TEST(PolyhedronContacts, CubeFaceOnFaceGivesItsCornersAndCrossings)
{
  // a cube of edge 1 on a larger box's top face, centred, turned 45 degrees about z:
  // its 4 bottom corners over the top face (vertex-face), the box's corners are
  // far outside, and the bottom square crosses no edge of the top face
  Shape small, big;
  regular_solid("cube", 1.0, 0.1, small);
  finish_shape(small);
  big = box_shape(4.0, 4.0, 1.0, 0.1);
  finish_shape(big);
  const double gap = 0.19;    // core distance: overlap 0.2 - 0.19 = 0.01 at every corner
  const Quat turn = {std::cos(M_PI / 8), 0.0, 0.0, std::sin(M_PI / 8)};
  const std::vector<Found> f =
      contacts_of(Placed(small, {0.0, 0.0, 1.0 + gap}, turn), Placed(big, {0.0, 0.0, 0.0}, {1, 0, 0, 0}));
  ASSERT_EQ(f.size(), 4u);
  for (const Found &c : f) {
    EXPECT_EQ(c.kind, VERTEX_FACE);
    EXPECT_NEAR(c.c.dn, 0.01, 1e-12);
    EXPECT_NEAR(c.c.n.z, 1.0, 1e-12);
    EXPECT_NEAR(c.c.point.z, 0.5 + 0.1 - 0.005, 1e-12);
  }
  // the same cube over the box's edge, half off: 2 corners over the face, 2 corner
  // balls beside the edge (vertex-edge) and the 2 crossings of its bottom edges
  const std::vector<Found> g =
      contacts_of(Placed(small, {2.0, 0.0, 1.0 + gap}, {1, 0, 0, 0}), Placed(big, {0.0, 0.0, 0.0}, {1, 0, 0, 0}));
  int vf = 0, ee = 0, other = 0;
  for (const Found &c : g) (c.kind == VERTEX_FACE ? vf : c.kind == EDGE_EDGE ? ee : other)++;
  EXPECT_EQ(vf, 2);
  EXPECT_EQ(ee, 2);
  EXPECT_EQ(other, 0);
}

// Whether two rounded convex bodies overlap, against libccd's GJK intersection of the
// rounded bodies, at every depth (cores in each other too) and near touching.
TEST(BodyOverlap, AgreesWithGJKAtAnyDepth)
{
  std::vector<Shape> shapes;
  for (const Shape &s : test_shapes())
    if (s.nfaces() > 0 || s.nvertices() <= 2) shapes.push_back(s);    // (convex: libccd's support)
  Shape ball = sphere_shape(0.3);
  finish_shape(ball);
  shapes.push_back(ball);
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = ccd.support2 = support;
  ccd.center1 = ccd.center2 = center;
  ccd.max_iterations = 20000;
  int overlapping = 0, apart = 0, deep = 0, near_touch = 0;
  for (int trial = 0; trial < 20000; trial++) {
    const Shape &a = shapes[trial % shapes.size()];
    const Shape &b = shapes[(trial / shapes.size()) % shapes.size()];
    Vec3 u = {uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5};
    u = (1.0 / std::sqrt(dot(u, u))) * u;
    const double reach = a.bounding_radius + b.bounding_radius;
    const Placed pi(a, {0.1, -0.2, 0.3}, random_quat(rng));
    const Placed pj(b, pi.x + (reach * 1.05 * uni(rng)) * u, random_quat(rng));
    const bool ours = rounded_bodies_overlap(pi.view(), pj.view());
    EXPECT_EQ(ours, rounded_bodies_overlap(pj.view(), pi.view())) << "trial " << trial;
    const bool gjk = ccdGJKIntersect(&pi, &pj, &ccd);
    if (ours != gjk) {
      // only at touching, within libccd's tolerance: the cores apart by the radii
      const double gap = core_distance(pi, pj) - (pi.radius + pj.radius);
      EXPECT_LT(std::fabs(gap), 1e-6 * reach) << "trial " << trial << ": ours " << ours << " GJK " << gjk;
      near_touch++;
      continue;
    }
    (ours ? overlapping : apart)++;
    const Placed ci(a, pi.x, pi.q, 0.0), cj(b, pj.x, pj.q, 0.0);
    if (ours && ccdGJKIntersect(&ci, &cj, &ccd)) deep++;
  }
  std::printf("[ measured ] 20000 poses: %d overlapping (%d with the cores in each other), %d apart, "
              "%d at touching within 1e-6\n", overlapping, deep, apart, near_touch);
  EXPECT_GT(deep, 1000);
  EXPECT_GT(apart, 1000);
  EXPECT_GT(overlapping - deep, 1000);
}

// GJK's answer for convex cores (the hulls' distance against the radii) is the full
// test's (every feature pair, separating axes), for shapes of up to 72 vertices, at
// every depth; within 1e-5 of the size of touching (a third of the poses: the radii
// made to touch within 5e-10), where the faces of a shape file may be planar only to
// 1e-5, it leaves the answer to the full test.
TEST(BodyOverlap, GJKAgreesWithEveryFeaturePair)
{
  std::vector<Shape> shapes;
  for (const Shape &s : test_shapes())
    if (s.nfaces() > 0) shapes.push_back(s);
  shapes.push_back(prism(36, 0.06));
  shapes.push_back(prism(5, 0.0));    // (sharp: touching cores are the boundary)
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  int overlapping = 0, apart = 0, undecided = 0, differ = 0;
  for (int trial = 0; trial < 30000; trial++) {
    const Shape &a = shapes[trial % shapes.size()];
    const Shape &b = shapes[(trial / shapes.size()) % shapes.size()];
    Vec3 u = {uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5};
    u = (1.0 / std::sqrt(dot(u, u))) * u;
    const double span = a.bounding_radius + b.bounding_radius;
    Placed pi(a, {0.1, -0.2, 0.3}, random_quat(rng));
    Placed pj(b, pi.x + (span * 1.05 * uni(rng)) * u, random_quat(rng));
    if (trial % 3 == 0) {    // the radii made to touch within 1e-9, the cores apart
      const Placed ci(a, pi.x, pi.q, 0.0), cj(b, pj.x, pj.q, 0.0);
      if (!rounded_bodies_overlap_in_full(ci.view(), cj.view())) {
        const double half = 0.5 * core_distance(ci, cj) * (1.0 + 1e-9 * (uni(rng) - 0.5));
        pi = Placed(a, pi.x, pi.q, half);
        pj = Placed(b, pj.x, pj.q, half);
      }
    }
    const BodyView vi = pi.view(), vj = pj.view();
    const double reach = vi.bound + vj.bound;
    const bool full = rounded_bodies_overlap_in_full(vi, vj);
    const int gjk = dot(vi.center - vj.center, vi.center - vj.center) < reach * reach ?
        hulls_closer_than(vi, vj, vi.radius + vj.radius) : -2;
    if (gjk == -2) continue;
    if (gjk == -1) {
      undecided++;
    } else if (gjk != (int) full) {
      differ++;
      ADD_FAILURE() << "trial " << trial << ": full " << full << " GJK " << gjk << ", the gap "
                    << core_distance(pi, pj) - (pi.radius + pj.radius);
    } else {
      (full ? overlapping : apart)++;
    }
    EXPECT_EQ(rounded_bodies_overlap(vi, vj), full) << "trial " << trial;
  }
  std::printf("[ measured ] GJK against every feature pair: %d overlapping, %d apart, %d left to the "
              "full test, %d differ\n", overlapping, apart, undecided, differ);
  EXPECT_GT(overlapping, 5000);
  EXPECT_GT(apart, 3000);
  EXPECT_GT(undecided, 1000);    // (the poses made to touch)
  EXPECT_LT(undecided, 12000);
}
