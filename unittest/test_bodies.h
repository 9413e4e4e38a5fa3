/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

// Bodies placed in space for the geometry tests: random orientations, the
// space-frame arrays a BodyView needs, and a set of shapes of every kind.

#ifndef EXADEM_TEST_BODIES_H
#define EXADEM_TEST_BODIES_H

#include "exadem_polyhedron_geometry.h"
#include "exadem_shape.h"
#include "exadem_shape_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace ExaDEM {
namespace test {

struct Quat {
  double w, x, y, z;
};

inline Vec3 rotate(const Quat &q, Vec3 v)
{
  const Vec3 u = {q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}

inline Quat random_quat(std::mt19937 &rng)
{
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double u1 = uni(rng), u2 = 2 * M_PI * uni(rng), u3 = 2 * M_PI * uni(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return {b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3)};
}

inline Quat multiply(const Quat &a, const Quat &b)
{
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// A shape placed at x with orientation q: its vertices in space, its rotation (the
// view turns the normals, as the pair style's does).
struct Placed {
  const Shape *shape;
  Vec3 x;
  Quat q;
  double radius;
  std::vector<Vec3> vertex;
  double rot[9];    // by rows; its columns are the axes turned
  Placed(const Shape &s, Vec3 pos, Quat q_in, double r_override = -1.0) :
      shape(&s), x(pos), q(q_in), radius(r_override >= 0 ? r_override : s.radius)
  {
    for (const Vec3 &v : s.vertices) vertex.push_back(pos + rotate(q, v));
    const Vec3 axes[3] = {rotate(q, {1.0, 0.0, 0.0}), rotate(q, {0.0, 1.0, 0.0}), rotate(q, {0.0, 0.0, 1.0})};
    for (int c = 0; c < 3; c++) {
      rot[c] = axes[c].x;
      rot[3 + c] = axes[c].y;
      rot[6 + c] = axes[c].z;
    }
  }
  BodyView view() const
  {
    const Shape &s = *shape;
    return {vertex.data(), nullptr, s.face_normals.data(), rot, s.edge_inward.data(),
            s.edges.data(), s.edge_faces.data(),
            s.face_offsets.empty() ? nullptr : s.face_offsets.data(), s.face_vertices.data(),
            s.vertex_edge_offsets.data(), s.vertex_edges.data(), s.nvertices(), s.nedges(),
            s.nfaces(), radius, x, s.bounding_radius - s.radius + radius};
  }
};

// A prism over a regular n-gon: 2n vertices, more than a one-word list names for
// n > 32 (its pairs' lists take two words per candidate)
inline Shape prism(int n, double radius)
{
  Shape s;
  s.name = "prism";
  s.radius = radius;
  for (int z = 0; z < 2; z++)
    for (int k = 0; k < n; k++)
      s.vertices.push_back({0.5 * std::cos(2 * M_PI * k / n), 0.5 * std::sin(2 * M_PI * k / n),
                            z ? 0.3 : -0.3});
  auto face = [&](std::vector<int> v) {
    if (s.face_offsets.empty()) s.face_offsets.push_back(0);
    s.face_vertices.insert(s.face_vertices.end(), v.begin(), v.end());
    s.face_offsets.push_back((int) s.face_vertices.size());
  };
  std::vector<int> bottom, top;
  for (int k = 0; k < n; k++) {
    bottom.push_back(n - 1 - k);
    top.push_back(n + k);
    face({k, (k + 1) % n, n + (k + 1) % n, n + k});
    for (int e : {k, (k + 1) % n, k, n + k, n + k, n + (k + 1) % n}) s.edges.push_back(e);
  }
  face(bottom);
  face(top);
  EXPECT_EQ(finish_shape(s), "");
  return s;
}

inline std::vector<Shape> test_shapes()
{
  std::vector<Shape> shapes;
  Shape s;
  for (const char *kind : {"tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"}) {
    regular_solid(kind, 1.0, 0.08, s);
    finish_shape(s);
    shapes.push_back(s);
  }
  s = box_shape(0.4, 0.9, 1.6, 0.05);
  finish_shape(s);
  shapes.push_back(s);
  std::vector<Shape> file;
  std::string err;
  EXPECT_TRUE(read_shp("examples/shapes/mixed_shapes.shp", file, err)) << err;
  for (int k : {0, 2, 3}) {
    file[k].precomputed = false;
    EXPECT_EQ(finish_shape(file[k]), "");
    shapes.push_back(file[k]);
  }
  return shapes;
}

}    // namespace test
}    // namespace ExaDEM

#endif
