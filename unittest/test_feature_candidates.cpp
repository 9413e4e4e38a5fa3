/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

// Candidate feature pairs (exadem_feature_candidates.h) and the cache that keeps
// them between steps (exadem_candidate_cache.h): the contacts found among the
// candidates are those of the full test (feature_contacts) while the bodies
// have moved within the margin, and only then.

#include "exadem_candidate_cache.h"
#include "test_bodies.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

using namespace ExaDEM;
using namespace ExaDEM::test;

namespace {

struct Found {
  int kind, fi, fj;
  FeatureContact c;
};

std::vector<Found> full_test(const BodyView &i, const BodyView &j)
{
  std::vector<Found> out;
  feature_contacts(i, j, [&](int kind, int fi, int fj, const FeatureContact &c) {
    out.push_back({kind, fi, fj, c});
  });
  return out;
}

std::vector<Found> among(const BodyView &i, const BodyView &j, const std::vector<FeatureCandidate> &cand)
{
  std::vector<Found> out;
  candidate_contacts(i, j, cand.data(), (int) cand.size(), [&](int kind, int fi, int fj,
                                                              const FeatureContact &c) {
    out.push_back({kind, fi, fj, c});
  });
  return out;
}

std::vector<FeatureCandidate> candidates_of(const BodyView &i, const BodyView &j, double margin)
{
  std::vector<FeatureCandidate> cand;
  EXPECT_GE(feature_candidates(i, j, margin, [&](FeatureCandidate c) { cand.push_back(c); }), 0);
  return cand;
}

// the same contacts, in the same order, with the same values to round-off (an edge
// pair's closest points, nearly parallel edges, amplify it: the two tests are compiled
// into different code, fused multiply-adds placed differently). Bodies of size 1.
double worst_value = 0.0;
bool same_contacts(const std::vector<Found> &a, const std::vector<Found> &b)
{
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); k++) {
    if (a[k].kind != b[k].kind || a[k].fi != b[k].fi || a[k].fj != b[k].fj) return false;
    const Vec3 dp = a[k].c.point - b[k].c.point, dn = a[k].c.n - b[k].c.n;
    const double off = std::max({std::fabs(a[k].c.dn - b[k].c.dn), length(dp), length(dn)});
    worst_value = std::max(worst_value, off);
    if (off > 1e-10) return false;
  }
  return true;
}

// a turn about a random axis, by angle up to max_angle; q(f): by f times that angle
struct Turn {
  Vec3 axis;
  double angle;
  Quat q(double f = 1.0) const
  {
    const double h = 0.5 * f * angle, sh = std::sin(h);
    return {std::cos(h), sh * axis.x, sh * axis.y, sh * axis.z};
  }
};

Turn random_turn(std::mt19937 &rng, double max_angle)
{
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  Vec3 u = {g(rng), g(rng), g(rng)};
  return {(1.0 / std::sqrt(dot(u, u))) * u, max_angle * uni(rng)};
}

// the cache's bound on how far a turn from q0 to q moves a point at r
double turn_bound(const Quat &q0, const Quat &q, double r)
{
  const double minus = (q.w - q0.w) * (q.w - q0.w) + (q.x - q0.x) * (q.x - q0.x) +
      (q.y - q0.y) * (q.y - q0.y) + (q.z - q0.z) * (q.z - q0.z);
  const double plus = (q.w + q0.w) * (q.w + q0.w) + (q.x + q0.x) * (q.x + q0.x) +
      (q.y + q0.y) * (q.y + q0.y) + (q.z + q0.z) * (q.z + q0.z);
  return 2.0 * r * std::sqrt(std::min(minus, plus));
}

// Random pairs near contact, listed at one pose and tested at another: motions whose
// bound is within the margin find the full test's contacts exactly; motions of four
// margins miss some (the margin is what makes the list hold). With a prism of 72
// vertices and 108 edges among the shapes: its pairs' lists take two words a candidate.
void moved_pairs(double motion_in_margins, int &compared, int &differ, int &new_contacts, int &wide)
{
  std::vector<Shape> shapes = test_shapes();
  shapes.push_back(prism(36, 0.06));
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double margin = 0.05;
  compared = differ = new_contacts = wide = 0;
  for (int trial = 0; compared < 3000 && trial < 100000; trial++) {
    const Shape &a = shapes[trial % shapes.size()];
    const Shape &b = shapes[(trial / shapes.size()) % shapes.size()];
    Vec3 u = {uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5};
    u = (1.0 / std::sqrt(dot(u, u))) * u;
    const Quat qi = random_quat(rng), qj = random_quat(rng);
    const Vec3 xj = ((a.bounding_radius + b.bounding_radius) * (0.45 + 0.55 * uni(rng))) * u;
    const Placed i0(a, {0, 0, 0}, qi), j0(b, xj, qj);
    const std::vector<FeatureCandidate> cand = candidates_of(i0.view(), j0.view(), margin);
    // a motion: j shifted, both turned, scaled down until its bound is at most the
    // motion asked for (at a random fraction of it)
    const Vec3 shift = {uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5};
    const Turn ti = random_turn(rng, 1.0), tj = random_turn(rng, 1.0);
    const double ri = a.bounding_radius - a.radius, rj = b.bounding_radius - b.radius;
    const double target = motion_in_margins * margin * uni(rng);
    auto bound = [&](double f) {
      return f * std::sqrt(dot(shift, shift)) + turn_bound(qi, multiply(ti.q(f), qi), ri) +
          turn_bound(qj, multiply(tj.q(f), qj), rj);
    };
    double f = 1.0;
    while (bound(f) > target) f *= 0.95;
    const Quat si = ti.q(f), sj = tj.q(f);
    const Placed i1(a, {0, 0, 0}, multiply(si, qi)), j1(b, xj + f * shift, multiply(sj, qj));
    const std::vector<Found> full = full_test(i1.view(), j1.view());
    if (full.empty()) continue;
    compared++;
    wide += wide_candidates(i1.view(), j1.view());
    const std::vector<Found> before = full_test(i0.view(), j0.view());
    for (const Found &c : full)
      if (std::none_of(before.begin(), before.end(), [&](const Found &o) {
            return o.kind == c.kind && o.fi == c.fi && o.fj == c.fj;
          }))
        new_contacts++;
    if (!same_contacts(full, among(i1.view(), j1.view(), cand))) differ++;
  }
}

}    // namespace

TEST(FeatureCandidates, FindTheFullTestsContactsWithinTheMargin)
{
  int compared, differ, fresh, wide;
  moved_pairs(1.0, compared, differ, fresh, wide);
  std::printf("[ measured ] within the margin: %d touching pairs (%d with the prism's two-word "
              "lists), %d contacts new since the listing, %d pairs differ; the same contacts' "
              "values within %.1e\n", compared, wide, fresh, differ, worst_value);
  EXPECT_EQ(compared, 3000);
  EXPECT_GT(wide, 300);
  EXPECT_GT(fresh, 100);    // the motions make contacts the listing pose did not have
  EXPECT_EQ(differ, 0);
}

TEST(FeatureCandidates, MissContactsBeyondTheMargin)
{
  int compared, differ, fresh, wide;
  moved_pairs(4.0, compared, differ, fresh, wide);
  std::printf("[ measured ] within four margins: %d touching pairs, %d differ\n", compared, differ);
  EXPECT_EQ(compared, 3000);
  EXPECT_GT(differ, 20);
}

// The edge-pair screen (crossing_stays_off): two random segments, each of a body about
// its own center, the lines' closest point on the first beyond one of its ends. Moved
// within the margin as the cache bounds motion (one center shifted, both turned), the
// closest point stays beyond that end whenever the screen said so; the screen holds
// for most such pairs (or it would save nothing); motions of ten margins do bring some
// of them inside (the bound is not far looser than the motion).
void screened_segments(double motion_in_margins, int &screened, int &near, int &broken)
{
  std::mt19937 rng(20261225);
  std::uniform_real_distribution<double> uni(-0.5, 0.5);
  const double margin = 0.01;
  screened = near = broken = 0;
  // height of q's end over the plane through rs across pq's part normal to it, and
  // of p's (closest point beyond q: h_q < 0; beyond p: h_p > 0)
  auto heights = [](Vec3 p, Vec3 q, Vec3 r, Vec3 s, double &h_p, double &h_q) {
    const Vec3 u = q - p, v = s - r;
    const Vec3 w = u - (dot(u, v) / dot(v, v)) * v;
    h_p = dot(p - r, (1.0 / length(w)) * w);
    h_q = h_p + length(w);
  };
  for (int trial = 0; trial < 200000; trial++) {
    const Vec3 ci = {0.0, 0.0, 0.0}, cj = {uni(rng), uni(rng), 0.6 + 0.3 * uni(rng)};
    const Vec3 p = {uni(rng), uni(rng), uni(rng)}, q = {uni(rng), uni(rng), uni(rng)};
    const Vec3 r = cj + Vec3{uni(rng), uni(rng), uni(rng)}, s = cj + Vec3{uni(rng), uni(rng), uni(rng)};
    double h_p, h_q;
    heights(p, q, r, s, h_p, h_q);
    if (!(h_q < 0.0 || h_p > 0.0) || segment_distance_sq(p, q, r, s) > 0.04) continue;
    near++;
    if (!crossing_stays_off(p, q, r, s, margin)) continue;
    screened++;
    const double ri = std::max(length(p - ci), length(q - ci));
    const double rj = std::max(length(r - cj), length(s - cj));
    const Vec3 shift = {uni(rng), uni(rng), uni(rng)};
    const Turn ti = random_turn(rng, 1.0), tj = random_turn(rng, 1.0);
    const Quat one = {1.0, 0.0, 0.0, 0.0};
    const double target = motion_in_margins * margin * (0.5 + uni(rng));
    auto bound = [&](double f) {
      return f * length(shift) + turn_bound(one, ti.q(f), ri) + turn_bound(one, tj.q(f), rj);
    };
    double f = 1.0;
    while (bound(f) > target) f *= 0.99;
    const Quat qi = ti.q(f), qj = tj.q(f);
    const Vec3 dj = cj + f * shift;
    double h_p1, h_q1;
    heights(ci + rotate(qi, p - ci), ci + rotate(qi, q - ci), dj + rotate(qj, r - cj),
            dj + rotate(qj, s - cj), h_p1, h_q1);
    if ((h_q < 0.0 && !(h_q1 < 0.0)) || (h_p > 0.0 && !(h_p1 > 0.0))) broken++;
  }
}

TEST(FeatureCandidates, EdgePairScreenHoldsWithinTheMargin)
{
  int screened, near, broken;
  screened_segments(1.0, screened, near, broken);
  std::printf("[ measured ] edge pairs within 0.2 whose lines' closest point lies beyond an end: "
              "%d, screened %d, crossed within the margin %d\n", near, screened, broken);
  EXPECT_GT(near, 2000);
  EXPECT_GT(screened, near / 2);
  EXPECT_EQ(broken, 0);
  screened_segments(10.0, screened, near, broken);
  std::printf("[ measured ] moved by ten margins: %d of %d screened pairs crossed\n", broken, screened);
  EXPECT_GT(broken, 0);
}

// Bodies moving and turning through one another, their indices shuffled and their
// pairs listed either way round at each "neighbor list build": at every step the
// cache's candidates give the full test's contacts, while most steps reuse lists.
TEST(CandidateCache, KeepsTheFullTestsContactsThroughListBuilds)
{
  std::vector<Shape> shapes = test_shapes();
  shapes.push_back(prism(36, 0.06));
  ASSERT_GT(shapes.back().nvertices(), MAX_CANDIDATE_FEATURES);
  std::mt19937 rng(4127);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const int n = 36;
  const double margin = 0.04, skin = 0.4;
  std::vector<double> core_radius(shapes.size() + 1, 0.0);
  for (size_t s = 0; s < shapes.size(); s++)
    core_radius[s + 1] = shapes[s].bounding_radius - shapes[s].radius;
  // per atom ID: shape, orbit about a center, spin
  std::vector<int> shape_of(n);
  std::vector<Vec3> center(n), amplitude(n), phase(n);
  std::vector<Quat> q(n), spin(n);
  for (int a = 0; a < n; a++) {
    shape_of[a] = a % (int) shapes.size();
    center[a] = {3.6 * uni(rng), 3.6 * uni(rng), 3.6 * uni(rng)};
    amplitude[a] = {0.15 * uni(rng), 0.15 * uni(rng), 0.15 * uni(rng)};
    phase[a] = {6.3 * uni(rng), 6.3 * uni(rng), 6.3 * uni(rng)};
    q[a] = random_quat(rng);
    spin[a] = random_turn(rng, 0.002).q();
  }
  auto position = [&](int a, int step) {
    const double t = 0.01 * step;
    return center[a] + Vec3{amplitude[a].x * std::sin(t + phase[a].x),
                            amplitude[a].y * std::sin(t + phase[a].y),
                            amplitude[a].z * std::sin(t + phase[a].z)};
  };

  CandidateCache cache;
  cache.squeeze_slack = 0;    // (squeezed whenever an eighth of the words lies unused)
  std::vector<int> atom_at(n), tag(n), type(n), ilist, numneigh;
  std::vector<std::vector<int>> neigh;
  std::vector<int *> firstneigh;
  std::vector<double> quat_values(4 * n);
  std::vector<double *> quat(n);
  long long evaluations = 0, touching = 0, differ = 0, relisted_steps = 0, in_full = 0, wide = 0;
  std::iota(atom_at.begin(), atom_at.end(), 0);
  for (int step = 0; step < 240; step++) {
    std::vector<Placed> body;
    if (step % 9 == 0) std::shuffle(atom_at.begin(), atom_at.end(), rng);
    for (int i = 0; i < n; i++) {
      const int a = atom_at[i];
      body.emplace_back(shapes[shape_of[a]], position(a, step), q[a]);
      tag[i] = a + 1;
      type[i] = shape_of[a] + 1;
      const double qa[4] = {q[a].w, q[a].x, q[a].y, q[a].z};
      for (int k = 0; k < 4; k++) quat_values[4 * i + k] = qa[k];
      quat[i] = &quat_values[4 * i];
    }
    if (step % 9 == 0) {    // a build: the pairs within the skin, either way round
      ilist.assign(n, 0);
      std::iota(ilist.begin(), ilist.end(), 0);
      neigh.assign(n, {});
      for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++) {
          const Vec3 d = body[i].x - body[j].x;
          const double cut = body[i].view().bound + body[j].view().bound + skin;
          if (dot(d, d) >= cut * cut) continue;
          if (uni(rng) < 0.5)
            neigh[i].push_back(j);
          else
            neigh[j].push_back(i);
        }
      numneigh.resize(n);
      firstneigh.resize(n);
      // (the farthest two bodies listed may be apart: their bounds and the skin)
      double reach = 0.0;
      for (int i = 0; i < n; i++) reach = std::max(reach, 2 * body[i].view().bound + skin);
      for (int i = 0; i < n; i++) {
        numneigh[i] = (int) neigh[i].size();
        firstneigh[i] = neigh[i].data();
      }
      cache.open(margin, reach, step > 0, n, tag.data(), quat.data(), n, ilist.data(),
                 numneigh.data(), firstneigh.data(), ~0);
    }
    cache.account(n, quat.data(), type.data(), core_radius.data());
    const long long listed_before = cache.listed;
    std::vector<FeatureCandidate> scratch;
    for (int ii = 0; ii < n; ii++) {
      const int i = ilist[ii];
      for (int jj = 0; jj < numneigh[i]; jj++) {
        const int j = firstneigh[i][jj];
        const BodyView vi = body[i].view(), vj = body[j].view();
        // (as the pair style: bounding spheres apart, the cache is not asked)
        const Vec3 d = body[i].x - body[j].x;
        if (dot(d, d) >= (vi.bound + vj.bound) * (vi.bound + vj.bound)) continue;
        int count = -1;
        const FeatureCandidate *cand =
            cache.of_pair(cache.first_pair(ii) + jj, i, j, body[i].x - body[j].x, [&](auto out) {
              return feature_candidates(vi, vj, margin, out);
            }, count, scratch);
        std::vector<Found> found;
        const auto add = [&](int kind, int fi, int fj, const FeatureContact &c) {
          found.push_back({kind, fi, fj, c});
        };
        const bool big = vi.nv > MAX_CANDIDATE_FEATURES || vj.nv > MAX_CANDIDATE_FEATURES;
        if (big != wide_candidates(vi, vj)) differ++;    // (the prism's pairs list two words a candidate)
        if (count >= 0)
          candidate_contacts(vi, vj, cand, count, add);
        else
          feature_contacts(vi, vj, add);
        in_full += count < 0;
        wide += big && !found.empty();
        const std::vector<Found> full = full_test(vi, vj);
        evaluations++;
        if (!full.empty()) touching++;
        if (!same_contacts(full, found)) differ++;
      }
    }
    if (cache.listed > listed_before) relisted_steps++;
    for (int a = 0; a < n; a++) q[a] = multiply(spin[a], q[a]);
  }
  std::printf("[ measured ] %lld pair evaluations (%lld touching): %lld lists made, %lld carried "
              "over list builds, %lld squeezes, %lld tested in full, %lld touching pairs with the "
              "prism, %lld differ\n", evaluations, touching, cache.listed.load(), cache.carried,
              cache.squeezed, in_full, wide, differ);
  EXPECT_GT(touching, 2000);
  EXPECT_EQ(differ, 0);
  EXPECT_GT(cache.carried, 500);                 // lists outlive the builds
  EXPECT_LT(cache.listed, evaluations / 3);     // and most steps reuse them
  EXPECT_GT(relisted_steps, 100);               // (the motions do call for new ones)
  EXPECT_GT(cache.squeezed, 5);
  EXPECT_EQ(in_full, 0);    // (the prism's pairs listed too)
  EXPECT_GT(wide, 100);
}
