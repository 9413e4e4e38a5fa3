/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: surface meshes of rounded shapes
------------------------------------------------------------------------- */

#include "exadem_shape_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace ExaDEM {

namespace {

double norm(Vec3 a) { return std::sqrt(dot(a, a)); }
Vec3 unit(Vec3 a) { return (1.0 / norm(a)) * a; }

// great-circle interpolation between unit vectors a and b (not opposite)
Vec3 slerp(Vec3 a, Vec3 b, double t)
{
  const double ang = std::acos(std::max(-1.0, std::min(1.0, dot(a, b))));
  if (ang < 1e-12) return a;
  const double s = std::sin(ang);
  return (std::sin((1.0 - t) * ang) / s) * a + (std::sin(t * ang) / s) * b;
}

int segments(double angle, int resolution)
{
  return std::max(1, (int) std::ceil(angle / (0.5 * M_PI) * resolution - 1e-9));
}

struct Builder {
  SurfaceMesh m;
  int point(Vec3 p)
  {
    m.points.push_back(p);
    return (int) m.points.size() - 1;
  }
  void polygon(const std::vector<int> &ids)
  {
    if (m.offsets.empty()) m.offsets.push_back(0);
    m.indices.insert(m.indices.end(), ids.begin(), ids.end());
    m.offsets.push_back((int) m.indices.size());
  }
};

// a sphere of radius r about c (latitude-longitude quads, triangles at the poles)
void add_sphere(Builder &b, Vec3 c, double r, int resolution)
{
  const int nlat = 2 * resolution, nlon = 4 * resolution;
  std::vector<std::vector<int>> ring(nlat + 1);
  for (int i = 0; i <= nlat; i++) {
    const double th = M_PI * i / nlat;
    const int n = (i == 0 || i == nlat) ? 1 : nlon;
    for (int j = 0; j < n; j++) {
      const double ph = 2.0 * M_PI * j / nlon;
      ring[i].push_back(b.point(c + r * Vec3{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)}));
    }
  }
  for (int i = 0; i < nlat; i++)
    for (int j = 0; j < nlon; j++) {
      const int j1 = (j + 1) % nlon;
      if (i == 0)
        b.polygon({ring[0][0], ring[1][j], ring[1][j1]});
      else if (i == nlat - 1)
        b.polygon({ring[i][j], ring[i + 1][0], ring[i][j1]});
      else
        b.polygon({ring[i][j], ring[i + 1][j], ring[i + 1][j1], ring[i][j1]});
    }
}

// a tube of radius r from p to q
void add_tube(Builder &b, Vec3 p, Vec3 q, double r, int resolution)
{
  const Vec3 d = unit(q - p);
  const Vec3 seed = std::fabs(d.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
  const Vec3 e1 = unit(cross(d, seed)), e2 = cross(d, e1);
  const int n = 4 * resolution;
  std::vector<int> lo, hi;
  for (int j = 0; j < n; j++) {
    const double ph = 2.0 * M_PI * j / n;
    const Vec3 u = std::cos(ph) * e1 + std::sin(ph) * e2;
    lo.push_back(b.point(p + r * u));
    hi.push_back(b.point(q + r * u));
  }
  for (int j = 0; j < n; j++) b.polygon({lo[j], lo[(j + 1) % n], hi[(j + 1) % n], hi[j]});
}

}    // namespace

SurfaceMesh surface_mesh(const Shape &s, int resolution)
{
  Builder b;
  const double r = s.radius;
  const int nf = s.nfaces();
  if (nf == 0) {
    for (const Vec3 &v : s.vertices) add_sphere(b, v, r, resolution);
    for (int e = 0; e < s.nedges(); e++)
      add_tube(b, s.vertices[s.edges[2 * e]], s.vertices[s.edges[2 * e + 1]], r, resolution);
    return b.m;
  }

  // the faces, moved out along their normals (counter-clockwise from outside)
  std::vector<Vec3> normal(nf);
  std::map<std::pair<int, int>, int> face_of_edge;    // directed edge -> face
  for (int k = 0; k < nf; k++) {
    const int m = s.face_size(k);
    const int *f = s.face(k);
    Vec3 n = {0.0, 0.0, 0.0};
    for (int i = 0; i < m; i++) n = n + cross(s.vertices[f[i]], s.vertices[f[(i + 1) % m]]);
    normal[k] = unit(n);
    std::vector<int> ids;
    for (int i = 0; i < m; i++) {
      ids.push_back(b.point(s.vertices[f[i]] + r * normal[k]));
      face_of_edge[{f[i], f[(i + 1) % m]}] = k;
    }
    b.polygon(ids);
  }
  if (!(r > 0.0)) return b.m;

  // edges: strips turning from one face's normal to the other's
  for (int e = 0; e < s.nedges(); e++) {
    const int ia = s.edges[2 * e], ib = s.edges[2 * e + 1];
    const auto f1 = face_of_edge.find({ia, ib}), f2 = face_of_edge.find({ib, ia});
    if (f1 == face_of_edge.end() || f2 == face_of_edge.end()) continue;
    const Vec3 n1 = normal[f1->second], n2 = normal[f2->second];
    const int ns = segments(std::acos(std::max(-1.0, std::min(1.0, dot(n1, n2)))), resolution);
    std::vector<int> pa, pb;
    for (int j = 0; j <= ns; j++) {
      const Vec3 u = slerp(n1, n2, double(j) / ns);
      pa.push_back(b.point(s.vertices[ia] + r * u));
      pb.push_back(b.point(s.vertices[ib] + r * u));
    }
    // a -> b lies along face f1 counter-clockwise: the strip faces outward this way
    for (int j = 0; j < ns; j++) b.polygon({pa[j], pa[j + 1], pb[j + 1], pb[j]});
  }

  // vertices: fans over the spherical polygon of the normals of their faces
  for (int v = 0; v < s.nvertices(); v++) {
    std::vector<Vec3> cone;
    int k0 = -1;
    for (int k = 0; k < nf && k0 < 0; k++)
      for (int i = 0; i < s.face_size(k); i++)
        if (s.face(k)[i] == v) k0 = k;
    if (k0 < 0) continue;
    int k = k0;
    do {
      cone.push_back(normal[k]);
      int next = -1;
      for (int i = 0; i < s.face_size(k); i++)
        if (s.face(k)[i] == v) next = s.face(k)[(i + 1) % s.face_size(k)];
      const auto it = face_of_edge.find({next, v});
      if (it == face_of_edge.end()) break;
      k = it->second;
    } while (k != k0 && (int) cone.size() <= nf);
    Vec3 c = {0.0, 0.0, 0.0};
    for (const Vec3 &n : cone) c = c + n;
    c = unit(c);
    const int apex = b.point(s.vertices[v] + r * c);
    const int m = (int) cone.size();
    for (int i = 0; i < m; i++) {
      const Vec3 a = cone[i], bb = cone[(i + 1) % m];
      const int ns = segments(std::acos(std::max(-1.0, std::min(1.0, dot(a, bb)))), resolution);
      std::vector<int> arc;
      for (int j = 0; j <= ns; j++) arc.push_back(b.point(s.vertices[v] + r * slerp(a, bb, double(j) / ns)));
      for (int j = 0; j < ns; j++) b.polygon({apex, arc[j + 1], arc[j]});
    }
  }
  return b.m;
}

}    // namespace ExaDEM
