/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: sphero-polyhedral shapes: checks, mass properties, generators
------------------------------------------------------------------------- */

#include "exadem_shape.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace ExaDEM {

namespace {

using Mat3 = double[3][3];

double norm(Vec3 a) { return std::sqrt(dot(a, a)); }
Vec3 normalized(Vec3 a) { return (1.0 / norm(a)) * a; }
double comp(Vec3 a, int k) { return k == 0 ? a.x : (k == 1 ? a.y : a.z); }

// m += s a b^T
void add_outer(Mat3 m, double s, Vec3 a, Vec3 b)
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) m[i][j] += s * comp(a, i) * comp(b, j);
}

void add_identity(Mat3 m, double s)
{
  for (int i = 0; i < 3; i++) m[i][i] += s;
}

// Adds a piece given by its moments about point p: shifted to the origin,
// int (p + w)(p + w)^T = M0 p p^T + p M1^T + M1 p^T + M2.
void add_piece(MassMoments &out, Vec3 p, double m0, Vec3 m1, const Mat3 m2)
{
  out.m0 += m0;
  out.m1 = out.m1 + m0 * p + m1;
  add_outer(out.m2, m0, p, p);
  add_outer(out.m2, 1.0, p, m1);
  add_outer(out.m2, 1.0, m1, p);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) out.m2[i][j] += m2[i][j];
}

// Outward normal (unnormalized: twice the area) of face k, Newell's method.
Vec3 face_area_vector(const Shape &s, int k)
{
  Vec3 n = {0.0, 0.0, 0.0};
  const int m = s.face_size(k);
  const int *f = s.face(k);
  for (int i = 0; i < m; i++) n = n + cross(s.vertices[f[i]], s.vertices[f[(i + 1) % m]]);
  return n;
}

double core_signed_volume(const Shape &s)
{
  double v = 0.0;
  for (int k = 0; k < s.nfaces(); k++) {
    const int *f = s.face(k);
    for (int i = 1; i + 1 < s.face_size(k); i++)
      v += dot(s.vertices[f[0]], cross(s.vertices[f[i]], s.vertices[f[i + 1]])) / 6.0;
  }
  return v;
}

double shape_size(const Shape &s)
{
  double size = 0.0;
  for (const Vec3 &v : s.vertices)
    for (const Vec3 &w : s.vertices) size = std::max(size, norm(v - w));
  return size;
}

// Directed face edges (a, b) -> face.
std::map<std::pair<int, int>, int> directed_edges(const Shape &s)
{
  std::map<std::pair<int, int>, int> de;
  for (int k = 0; k < s.nfaces(); k++) {
    const int m = s.face_size(k);
    const int *f = s.face(k);
    for (int i = 0; i < m; i++) de[{f[i], f[(i + 1) % m]}] = k;
  }
  return de;
}

double distance_to_segment(Vec3 p, Vec3 a, Vec3 b)
{
  const Vec3 ab = b - a;
  const double l2 = dot(ab, ab);
  double t = l2 > 0.0 ? dot(p - a, ab) / l2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return norm(p - (a + t * ab));
}

}    // namespace

void Shape::add_face(const std::vector<int> &ids)
{
  if (face_offsets.empty()) face_offsets.push_back(0);
  face_vertices.insert(face_vertices.end(), ids.begin(), ids.end());
  face_offsets.push_back((int) face_vertices.size());
}

/* ---------------------------------------------------------------------- */

std::string check_shape(const Shape &s)
{
  const int nv = s.nvertices();
  if (nv < 1) return "no vertices";
  if (!(s.radius >= 0.0)) return "negative Minkowski radius";
  if (!std::isfinite(s.radius)) return "the Minkowski radius is not finite";
  // a vertex or an edge listed twice would be a second contact at the same place
  std::map<std::tuple<double, double, double>, int> points;
  for (int v = 0; v < nv; v++) {
    const Vec3 &p = s.vertices[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return "vertex " + std::to_string(v) + " is not finite";
    const auto at = points.emplace(std::make_tuple(p.x, p.y, p.z), v);
    if (!at.second)
      return "vertices " + std::to_string(at.first->second) + " and " + std::to_string(v) +
          " are the same point (each vertex once)";
  }
  std::map<std::pair<int, int>, int> joined;
  for (int e = 0; e < s.nedges(); e++) {
    const int a = s.edges[2 * e], b = s.edges[2 * e + 1];
    if (a < 0 || a >= nv || b < 0 || b >= nv)
      return "edge " + std::to_string(e) + " has a vertex index out of range";
    if (a == b) return "edge " + std::to_string(e) + " joins a vertex to itself";
    const auto at = joined.emplace(std::make_pair(std::min(a, b), std::max(a, b)), e);
    if (!at.second)
      return "edges " + std::to_string(at.first->second) + " and " + std::to_string(e) + " both join " +
          "vertices " + std::to_string(a) + " and " + std::to_string(b) + " (each edge once)";
  }
  if (s.precomputed) {
    if (!(s.volume > 0.0) || !std::isfinite(s.volume))
      return "volume " + std::to_string(s.volume) + " (preCompDone y) must be finite and > 0";
    const Vec3 &im = s.inertia_per_mass;
    if (!(im.x > 0.0 && im.y > 0.0 && im.z > 0.0) || !std::isfinite(im.x + im.y + im.z))
      return "I/m (preCompDone y) must be three finite numbers > 0";
  }
  const int nf = s.nfaces();
  for (int k = 0; k < nf; k++) {
    if (s.face_size(k) < 3) return "face " + std::to_string(k) + " has fewer than 3 vertices";
    for (int i = 0; i < s.face_size(k); i++)
      if (s.face(k)[i] < 0 || s.face(k)[i] >= nv)
        return "face " + std::to_string(k) + " has a vertex index out of range";
  }
  if (nf == 0) return "";

  // closed and consistently oriented: each directed edge once, with its reverse
  std::map<std::pair<int, int>, int> count;
  for (int k = 0; k < nf; k++) {
    const int m = s.face_size(k);
    const int *f = s.face(k);
    for (int i = 0; i < m; i++) count[{f[i], f[(i + 1) % m]}]++;
  }
  std::set<std::pair<int, int>> listed;
  for (int e = 0; e < s.nedges(); e++) {
    listed.insert({s.edges[2 * e], s.edges[2 * e + 1]});
    listed.insert({s.edges[2 * e + 1], s.edges[2 * e]});
  }
  for (const auto &de : count) {
    const auto &ab = de.first;
    // (finish_shape turned every face away from the vertex mean: this fails only
    // for a core that is not convex)
    if (de.second > 1) return "the core is not convex (its faces cannot all face outward: edge " +
          std::to_string(ab.first) + "-" + std::to_string(ab.second) + ")";
    if (!count.count({ab.second, ab.first}))
      return "the faces are open: edge " + std::to_string(ab.first) + "-" +
          std::to_string(ab.second) + " has a face on one side only";
    if (!listed.count(ab))
      return "edge " + std::to_string(ab.first) + "-" + std::to_string(ab.second) +
          " of a face is missing from the edges";
  }

  const double size = shape_size(s);
  const double vol = core_signed_volume(s);
  if (!(std::fabs(vol) > 1e-12 * size * size * size)) return "the core polyhedron has zero volume";

  // planar faces and a convex core: every vertex on the inner side of every face
  const double tol = 1e-5 * size;    // files carry rounded coordinates
  const double sign = vol > 0.0 ? 1.0 : -1.0;
  for (int k = 0; k < nf; k++) {
    const Vec3 n = sign * normalized(face_area_vector(s, k));
    const Vec3 p = s.vertices[s.face(k)[0]];
    for (int i = 0; i < s.face_size(k); i++)
      if (std::fabs(dot(s.vertices[s.face(k)[i]] - p, n)) > tol)
        return "face " + std::to_string(k) + " is not planar";
    for (int v = 0; v < nv; v++)
      if (dot(s.vertices[v] - p, n) > tol)
        return "the core is not convex (vertex " + std::to_string(v) + " is outside face " +
            std::to_string(k) + ")";
  }
  return "";
}

/* ----------------------------------------------------------------------
   exact moments of the rounded body (Minkowski sum of the core and a ball)
------------------------------------------------------------------------- */

bool rounded_moments(const Shape &s, MassMoments &out)
{
  out = MassMoments();
  const double r = s.radius;
  const double r2 = r * r, r3 = r2 * r, r4 = r3 * r, r5 = r4 * r;
  const int nv = s.nvertices(), nf = s.nfaces();

  if (nf == 0 && nv == 1) {    // sphere
    Mat3 m2 = {{0.0}};
    add_identity(m2, 4.0 * M_PI / 15.0 * r5);
    add_piece(out, s.vertices[0], 4.0 / 3.0 * M_PI * r3, {0.0, 0.0, 0.0}, m2);
    return true;
  }
  if (nf == 0 && nv == 2 && s.nedges() == 1) {    // spherocylinder: cylinder and two half balls
    const Vec3 a = s.vertices[0], b = s.vertices[1];
    const double len = norm(b - a);
    const Vec3 d = (1.0 / len) * (b - a);
    Mat3 cyl = {{0.0}};
    add_outer(cyl, M_PI * r2 * len * len * len / 3.0 - len * M_PI * r4 / 4.0, d, d);
    add_identity(cyl, len * M_PI * r4 / 4.0);
    add_piece(out, a, M_PI * r2 * len, (M_PI * r2 * len * len / 2.0) * d, cyl);
    Mat3 half = {{0.0}};
    add_identity(half, 2.0 * M_PI / 15.0 * r5);
    add_piece(out, b, 2.0 / 3.0 * M_PI * r3, (M_PI * r4 / 4.0) * d, half);
    add_piece(out, a, 2.0 / 3.0 * M_PI * r3, (-M_PI * r4 / 4.0) * d, half);
    return true;
  }
  if (nf == 0) return false;

  // core: tetrahedra from the vertex mean to each face's triangle fan
  Vec3 p0 = {0.0, 0.0, 0.0};
  for (const Vec3 &v : s.vertices) p0 = p0 + v;
  p0 = (1.0 / nv) * p0;
  std::vector<Vec3> normal(nf);
  for (int k = 0; k < nf; k++) {
    const int *f = s.face(k);
    normal[k] = normalized(face_area_vector(s, k));
    double area = 0.0;
    Vec3 s1 = {0.0, 0.0, 0.0};
    Mat3 s2 = {{0.0}};
    for (int i = 1; i + 1 < s.face_size(k); i++) {
      const Vec3 a = s.vertices[f[0]], b = s.vertices[f[i]], c = s.vertices[f[i + 1]];
      // tetrahedron p0 a b c: int x x^T = V/20 (sum w w^T + (sum w)(sum w)^T)
      const double vt = dot(a - p0, cross(b - p0, c - p0)) / 6.0;
      const Vec3 sum4 = p0 + a + b + c;
      out.m0 += vt;
      out.m1 = out.m1 + (vt / 4.0) * sum4;
      for (const Vec3 &w : {p0, a, b, c}) add_outer(out.m2, vt / 20.0, w, w);
      add_outer(out.m2, vt / 20.0, sum4, sum4);
      // triangle: int x x^T dA = A/12 (sum w w^T + (sum w)(sum w)^T)
      const double at = 0.5 * norm(cross(b - a, c - a));
      const Vec3 sum3 = a + b + c;
      area += at;
      s1 = s1 + (at / 3.0) * sum3;
      for (const Vec3 &w : {a, b, c}) add_outer(s2, at / 12.0, w, w);
      add_outer(s2, at / 12.0, sum3, sum3);
    }
    // the prism over the face, out to r along its normal
    const Vec3 n = normal[k];
    Mat3 m2 = {{0.0}};
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) m2[i][j] = r * s2[i][j];
    add_outer(m2, r2 / 2.0, s1, n);
    add_outer(m2, r2 / 2.0, n, s1);
    add_outer(m2, r3 / 3.0 * area, n, n);
    add_piece(out, {0.0, 0.0, 0.0}, area * r, r * s1 + (r2 / 2.0 * area) * n, m2);
  }

  // edges: cylindrical wedges between the prisms of their two faces
  const auto de = directed_edges(s);
  for (int e = 0; e < s.nedges(); e++) {
    const int ia = s.edges[2 * e], ib = s.edges[2 * e + 1];
    const Vec3 a = s.vertices[ia], b = s.vertices[ib];
    const Vec3 n1 = normal[de.at({ia, ib})], n2 = normal[de.at({ib, ia})];
    const double len = norm(b - a);
    const Vec3 d = (1.0 / len) * (b - a);
    const Vec3 t = n2 - dot(n2, n1) * n1;
    if (!(norm(t) > 1e-14)) continue;    // coplanar faces: no wedge
    const Vec3 e1 = n1, e2 = normalized(t);
    const double phi = std::atan2(dot(n2, e2), dot(n2, e1));
    const double m0 = 0.5 * len * phi * r2;
    const Vec3 u1 = std::sin(phi) * e1 + (1.0 - std::cos(phi)) * e2;    // int u dalpha
    const Vec3 m1 = (len * len / 2.0 * phi * r2 / 2.0) * d + (len * r3 / 3.0) * u1;
    Mat3 m2 = {{0.0}};
    add_outer(m2, len * len * len / 3.0 * phi * r2 / 2.0, d, d);
    add_outer(m2, len * len / 2.0 * r3 / 3.0, d, u1);
    add_outer(m2, len * len / 2.0 * r3 / 3.0, u1, d);
    const double c = len * r4 / 4.0, s2p = std::sin(2.0 * phi), sp = std::sin(phi);
    add_outer(m2, c * (phi / 2.0 + s2p / 4.0), e1, e1);
    add_outer(m2, c * (phi / 2.0 - s2p / 4.0), e2, e2);
    add_outer(m2, c * sp * sp / 2.0, e1, e2);
    add_outer(m2, c * sp * sp / 2.0, e2, e1);
    add_piece(out, a, m0, m1, m2);
  }

  // vertices: ball sectors over their normal cones (spherical polygons of the
  // normals of the faces around the vertex); the cones tile the sphere, so their
  // second moments about their vertices add up to that of a ball
  double total_solid_angle = 0.0;
  for (int v = 0; v < nv; v++) {
    // the faces around v, from one to the next across the edges out of v
    std::vector<Vec3> cone;
    int k0 = -1;
    for (int k = 0; k < nf && k0 < 0; k++)
      for (int i = 0; i < s.face_size(k); i++)
        if (s.face(k)[i] == v) k0 = k;
    if (k0 < 0) continue;    // a vertex on no face adds nothing to a convex body
    int k = k0;
    do {
      cone.push_back(normal[k]);
      const int m = s.face_size(k);
      int next = -1;
      for (int i = 0; i < m; i++)
        if (s.face(k)[i] == v) next = s.face(k)[(i + 1) % m];
      k = de.at({next, v});
    } while (k != k0 && (int) cone.size() <= nf);
    // solid angle (fan of spherical triangles) and int u dOmega (Arvo 1995)
    double omega = 0.0;
    Vec3 u1 = {0.0, 0.0, 0.0};
    const int m = (int) cone.size();
    for (int i = 1; i + 1 < m; i++) {
      const Vec3 a = cone[0], b = cone[i], c = cone[i + 1];
      omega += 2.0 * std::atan2(dot(a, cross(b, c)), 1.0 + dot(a, b) + dot(b, c) + dot(c, a));
    }
    for (int i = 0; i < m; i++) {
      const Vec3 a = cone[i], b = cone[(i + 1) % m];
      const Vec3 ab = cross(a, b);
      const double s_ab = norm(ab);
      if (s_ab > 1e-15) u1 = u1 + (0.5 * std::atan2(s_ab, dot(a, b)) / s_ab) * ab;
    }
    const double sgn = omega < 0.0 ? -1.0 : 1.0;    // the walk may go either way round
    omega *= sgn;
    u1 = sgn * u1;
    total_solid_angle += omega;
    Mat3 none = {{0.0}};
    add_piece(out, s.vertices[v], r3 / 3.0 * omega, (r4 / 4.0) * u1, none);
  }
  add_identity(out.m2, 4.0 * M_PI / 15.0 * r5);
  // a convex closed core: the normal cones make the whole sphere
  return std::fabs(total_solid_angle - 4.0 * M_PI) < 1e-8;
}

/* ---------------------------------------------------------------------- */

MassMoments sampled_moments(const Shape &s, int n)
{
  Vec3 lo = s.vertices[0], hi = s.vertices[0];
  for (const Vec3 &v : s.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  const double r = s.radius;
  lo = lo - Vec3{r, r, r};
  hi = hi + Vec3{r, r, r};
  const Vec3 h = (1.0 / n) * (hi - lo);
  const double dv = h.x * h.y * h.z;
  const int nf = s.nfaces();
  std::vector<Vec3> normal(nf);
  for (int k = 0; k < nf; k++) normal[k] = normalized(face_area_vector(s, k));

  auto inside = [&](Vec3 p) {
    // in the core, or within r of a face, an edge or a vertex
    bool in_core = nf > 0;
    for (int k = 0; k < nf && in_core; k++)
      if (dot(p - s.vertices[s.face(k)[0]], normal[k]) > 0.0) in_core = false;
    if (in_core) return true;
    for (const Vec3 &v : s.vertices)
      if (dot(p - v, p - v) <= r * r) return true;
    for (int e = 0; e < s.nedges(); e++)
      if (distance_to_segment(p, s.vertices[s.edges[2 * e]], s.vertices[s.edges[2 * e + 1]]) <= r)
        return true;
    for (int k = 0; k < nf; k++) {
      const double dist = dot(p - s.vertices[s.face(k)[0]], normal[k]);
      if (dist < 0.0 || dist > r) continue;
      const Vec3 q = p - dist * normal[k];    // projection inside the (convex) face?
      bool in_face = true;
      const int m = s.face_size(k);
      for (int i = 0; i < m && in_face; i++) {
        const Vec3 a = s.vertices[s.face(k)[i]], b = s.vertices[s.face(k)[(i + 1) % m]];
        if (dot(cross(b - a, q - a), normal[k]) < 0.0) in_face = false;
      }
      if (in_face) return true;
    }
    return false;
  };

  MassMoments out;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++)
      for (int k = 0; k < n; k++) {
        const Vec3 p = lo + Vec3{(i + 0.5) * h.x, (j + 0.5) * h.y, (k + 0.5) * h.z};
        if (!inside(p)) continue;
        out.m0 += dv;
        out.m1 = out.m1 + dv * p;
        add_outer(out.m2, dv, p, p);
      }
  return out;
}

/* ---------------------------------------------------------------------- */

std::string finish_shape(Shape &s)
{
  // Files list a face's vertices in either direction round it: turn each face
  // outward, away from the vertex mean (inside a convex core).
  Vec3 mean = {0.0, 0.0, 0.0};
  for (const Vec3 &v : s.vertices) mean = mean + v;
  mean = (1.0 / s.nvertices()) * mean;
  for (int k = 0; k < s.nfaces(); k++) {
    const bool in_range = std::all_of(s.face(k), s.face(k) + s.face_size(k),
                                      [&](int v) { return v >= 0 && v < s.nvertices(); });
    if (in_range && dot(face_area_vector(s, k), s.vertices[s.face(k)[0]] - mean) < 0.0)
      std::reverse(s.face_vertices.begin() + s.face_offsets[k],
                   s.face_vertices.begin() + s.face_offsets[k + 1]);
  }
  std::string err = check_shape(s);
  if (!err.empty()) return err;

  if (!s.precomputed) {
    MassMoments m;
    if (!rounded_moments(s, m)) m = sampled_moments(s, 200);
    const Vec3 c = (1.0 / m.m0) * m.m1;
    Eigen::Matrix3d inertia;    // per unit mass, about the mass center
    double trace = 0.0;
    for (int i = 0; i < 3; i++) trace += m.m2[i][i] / m.m0 - comp(c, i) * comp(c, i);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        inertia(i, j) = (i == j ? trace : 0.0) - (m.m2[i][j] / m.m0 - comp(c, i) * comp(c, j));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
    Eigen::Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0.0) axes.col(2) *= -1.0;
    // keep the vertex frame where it already is principal (no needless rotation)
    const double scale = std::max(std::fabs(eig.eigenvalues()(2)), 1e-300);
    if ((inertia - Eigen::Matrix3d(inertia.diagonal().asDiagonal())).norm() < 1e-12 * scale)
      axes.setIdentity();
    for (Vec3 &v : s.vertices) {
      const Eigen::Vector3d w = axes.transpose() * Eigen::Vector3d(v.x - c.x, v.y - c.y, v.z - c.z);
      v = {w(0), w(1), w(2)};
    }
    const Eigen::Vector3d moments = (axes.transpose() * inertia * axes).diagonal();
    s.volume = m.m0;
    s.inertia_per_mass = {moments(0), moments(1), moments(2)};
    s.position = c;
    const Eigen::Quaterniond q(axes);
    s.orientation[0] = q.w();
    s.orientation[1] = q.x();
    s.orientation[2] = q.y();
    s.orientation[3] = q.z();
    // OBB along the body axes
    Vec3 lo = s.vertices[0], hi = s.vertices[0];
    for (const Vec3 &v : s.vertices) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
    s.obb = OBB();
    s.obb.center = 0.5 * (lo + hi);
    s.obb.extent = 0.5 * (hi - lo) + Vec3{s.radius, s.radius, s.radius};
  }
  s.bounding_radius = 0.0;
  for (const Vec3 &v : s.vertices) s.bounding_radius = std::max(s.bounding_radius, norm(v));
  s.bounding_radius += s.radius;
  build_topology(s);
  return "";
}

/* ----------------------------------------------------------------------
   topology for contact detection, in the final (body) frame
------------------------------------------------------------------------- */

void build_topology(Shape &s)
{
  const int nf = s.nfaces(), ne = s.nedges(), nv = s.nvertices();
  s.face_normals.resize(nf);
  for (int k = 0; k < nf; k++) s.face_normals[k] = normalized(face_area_vector(s, k));
  const auto de = directed_edges(s);
  s.edge_faces.assign(2 * ne, -1);
  s.edge_inward.assign(2 * ne, Vec3{0.0, 0.0, 0.0});
  for (int e = 0; e < ne; e++) {
    const int a = s.edges[2 * e], b = s.edges[2 * e + 1];
    const auto f1 = de.find({a, b});
    const auto f2 = de.find({b, a});
    if (f1 != de.end()) s.edge_faces[2 * e] = f1->second;
    if (f2 != de.end()) s.edge_faces[2 * e + 1] = f2->second;
    for (int k = 0; k < 2; k++) {
      const int f = s.edge_faces[2 * e + k];
      if (f < 0) continue;
      // perpendicular to the edge in the face's plane, towards the face's other vertices
      const Vec3 across = cross(s.face_normals[f], s.vertices[b] - s.vertices[a]);
      double side = 0.0;
      for (int i = 0; i < s.face_size(f); i++) side += dot(s.vertices[s.face(f)[i]] - s.vertices[a], across);
      s.edge_inward[2 * e + k] = ((side < 0.0 ? -1.0 : 1.0) / std::sqrt(dot(across, across))) * across;
    }
  }
  s.vertex_edge_offsets.assign(nv + 1, 0);
  for (int e = 0; e < ne; e++) {
    s.vertex_edge_offsets[s.edges[2 * e] + 1]++;
    s.vertex_edge_offsets[s.edges[2 * e + 1] + 1]++;
  }
  for (int v = 0; v < nv; v++) s.vertex_edge_offsets[v + 1] += s.vertex_edge_offsets[v];
  s.vertex_edges.assign(2 * ne, 0);
  std::vector<int> fill(s.vertex_edge_offsets.begin(), s.vertex_edge_offsets.end() - 1);
  for (int e = 0; e < ne; e++) {
    s.vertex_edges[fill[s.edges[2 * e]]++] = e;
    s.vertex_edges[fill[s.edges[2 * e + 1]]++] = e;
  }
}

/* ----------------------------------------------------------------------
   generated shapes: convex hulls of vertex sets
------------------------------------------------------------------------- */

static void hull_faces(Shape &s)
{
  const int nv = s.nvertices();
  const double tol = 1e-9 * shape_size(s);
  std::set<std::vector<int>> seen;
  for (int i = 0; i < nv; i++)
    for (int j = i + 1; j < nv; j++)
      for (int k = j + 1; k < nv; k++) {
        const Vec3 a = s.vertices[i];
        Vec3 n = cross(s.vertices[j] - a, s.vertices[k] - a);
        if (norm(n) < tol * tol) continue;
        n = normalized(n);
        int above = 0, below = 0;
        std::vector<int> on;
        for (int v = 0; v < nv; v++) {
          const double d = dot(s.vertices[v] - a, n);
          if (d > tol) above++;
          else if (d < -tol) below++;
          else on.push_back(v);
        }
        if (above && below) continue;
        if (above) n = -n;    // outward: every vertex below
        if (!seen.insert(on).second) continue;
        // counter-clockwise about the outward normal
        Vec3 c = {0.0, 0.0, 0.0};
        for (int v : on) c = c + s.vertices[v];
        c = (1.0 / on.size()) * c;
        const Vec3 u = normalized(s.vertices[on[0]] - c), w = cross(n, u);
        std::sort(on.begin(), on.end(), [&](int p, int q) {
          const Vec3 dp = s.vertices[p] - c, dq = s.vertices[q] - c;
          return std::atan2(dot(dp, w), dot(dp, u)) < std::atan2(dot(dq, w), dot(dq, u));
        });
        s.add_face(on);
      }
  std::set<std::pair<int, int>> edges;
  for (int k = 0; k < s.nfaces(); k++)
    for (int i = 0; i < s.face_size(k); i++) {
      const int a = s.face(k)[i], b = s.face(k)[(i + 1) % s.face_size(k)];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  for (const auto &e : edges) {
    s.edges.push_back(e.first);
    s.edges.push_back(e.second);
  }
}

bool regular_solid(const std::string &kind, double a, double radius, Shape &s)
{
  s = Shape();
  s.name = kind;
  s.radius = radius;
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  std::vector<Vec3> v;
  double scale = 1.0;
  if (kind == "tetrahedron") {
    v = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    scale = a / (2.0 * std::sqrt(2.0));
  } else if (kind == "cube") {
    for (int i = 0; i < 8; i++) v.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
    scale = a / 2.0;
  } else if (kind == "octahedron") {
    v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    scale = a / std::sqrt(2.0);
  } else if (kind == "icosahedron") {
    for (double p : {-1.0, 1.0})
      for (double q : {-phi, phi}) v.insert(v.end(), {{0, p, q}, {p, q, 0}, {q, 0, p}});
    scale = a / 2.0;
  } else if (kind == "dodecahedron") {
    for (int i = 0; i < 8; i++) v.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
    for (double p : {-1.0 / phi, 1.0 / phi})
      for (double q : {-phi, phi}) v.insert(v.end(), {{0, p, q}, {p, q, 0}, {q, 0, p}});
    scale = a * phi / 2.0;
  } else {
    return false;
  }
  for (const Vec3 &w : v) s.vertices.push_back(scale * w);
  hull_faces(s);
  return true;
}

Shape box_shape(double lx, double ly, double lz, double radius)
{
  Shape s;
  s.name = "box";
  s.radius = radius;
  for (int i = 0; i < 8; i++)
    s.vertices.push_back({(i & 1 ? 0.5 : -0.5) * lx, (i & 2 ? 0.5 : -0.5) * ly, (i & 4 ? 0.5 : -0.5) * lz});
  hull_faces(s);
  return s;
}

Shape sphere_shape(double radius)
{
  Shape s;
  s.name = "sphere";
  s.radius = radius;
  s.vertices.push_back({0.0, 0.0, 0.0});
  return s;
}

}    // namespace ExaDEM

namespace ExaDEM {

// Per unit mass and per unit kn, the springs at the contact points of the face's corner
// balls (the vertex less the radius along the normal) act on the body's translation and
// rotation (principal axes): the normal one, kn, through g = (n, p x n), the two
// tangential ones, kt, likewise; the mass matrix is diag(1, 1, 1, I/m). The stiffest
// mode is the largest eigenvalue of D^-1/2 K D^-1/2.
double Shape::flat_face_factor(double kt_over_kn) const
{
  typedef Eigen::Matrix<double, 6, 1> Vector6;
  typedef Eigen::Matrix<double, 6, 6> Matrix6;
  double most = 1.0;
  for (int f = 0; f < nfaces(); f++) {
    const Vec3 n = face_normals[f];
    // two tangents
    const Vec3 other = std::fabs(n.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
    Vec3 t1 = cross(n, other);
    t1 = (1.0 / std::sqrt(dot(t1, t1))) * t1;
    const Vec3 t2 = cross(n, t1);
    Matrix6 stiffness = Matrix6::Zero();
    for (int c = 0; c < face_size(f); c++) {
      const Vec3 p = vertices[face(f)[c]] + radius * n;
      const Vec3 dirs[3] = {n, t1, t2};
      for (int d = 0; d < 3; d++) {
        const Vec3 lever = cross(p, dirs[d]);
        Vector6 g;
        g << dirs[d].x, dirs[d].y, dirs[d].z, lever.x, lever.y, lever.z;
        stiffness += (d == 0 ? 1.0 : kt_over_kn) * g * g.transpose();
      }
    }
    Vector6 scale;
    scale << 1.0, 1.0, 1.0, 1.0 / std::sqrt(inertia_per_mass.x), 1.0 / std::sqrt(inertia_per_mass.y),
        1.0 / std::sqrt(inertia_per_mass.z);
    const Matrix6 a = scale.asDiagonal() * stiffness * scale.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Matrix6> eig(a, Eigen::EigenvaluesOnly);
    most = std::max(most, eig.eigenvalues()(5));
  }
  return most;
}

}    // namespace ExaDEM
