/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

// Unit tests of the shape library (exadem_shape.h, exadem_shape_io.h) against
// closed forms, an independent numerical integration, and real .shp files.

#include "exadem_shape.h"
#include "exadem_shape_io.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ExaDEM;

namespace {

const char *SHAPES_DIR = "examples/shapes/";    // run from the repository root

double norm(Vec3 a) { return std::sqrt(dot(a, a)); }

Shape finished(Shape s)
{
  const std::string err = finish_shape(s);
  EXPECT_EQ(err, "");
  return s;
}

// Inertia per unit mass about the center, of a rounded cube (edge a, radius r),
// about any axis through the center (the body is cubically symmetric). By hand,
// piece by piece for I_zz = int (x^2 + y^2) dV, h = a/2:
double rounded_cube_izz(double a, double r)
{
  const double h = a / 2, pi = M_PI;
  double izz = std::pow(a, 5) / 6.0;                                     // core
  izz += r * std::pow(a, 4) / 3.0;                                        // slabs on +-z
  izz += 4.0 * a * (a * (std::pow(h + r, 3) - h * h * h) / 3.0 + r * a * a * a / 12.0);  // sides
  izz += 4.0 * a * (pi * h * h * r * r / 2.0 + 4.0 * h * r * r * r / 3.0 + pi * std::pow(r, 4) / 8.0);
  izz += 8.0 * (a * a * a / 12.0 * pi * r * r / 4.0 +
                a * (h * h * pi * r * r / 4.0 + 2.0 * h * r * r * r / 3.0 + pi * std::pow(r, 4) / 16.0));
  izz += 8.0 * (pi * h * h * r * r * r / 3.0 + pi * h * std::pow(r, 4) / 4.0 + pi * std::pow(r, 5) / 15.0);
  const double volume = a * a * a + 6 * a * a * r + 3 * pi * a * r * r + 4.0 / 3.0 * pi * r * r * r;
  return izz / volume;
}

Shape file_shape(const std::string &file, int k)
{
  std::vector<Shape> shapes;
  std::string err;
  EXPECT_TRUE(read_shp(std::string(SHAPES_DIR) + file, shapes, err)) << err;
  return shapes.at(k);
}

std::string parse_error(const std::string &text)
{
  std::vector<Shape> shapes;
  std::string err;
  if (parse_shp(text, "bad.shp", shapes, err)) {
    Shape s = shapes[0];
    err = finish_shape(s);
  }
  return err;
}

}    // namespace

TEST(MassProperties, RoundedCubeClosedForm)
{
  for (double r : {0.0, 0.05, 0.3, 1.0}) {
    const double a = 1.3;
    Shape s = box_shape(a, a, a, r);
    s = finished(s);
    const double v = a * a * a + 6 * a * a * r + 3 * M_PI * a * r * r + 4.0 / 3.0 * M_PI * r * r * r;
    EXPECT_NEAR(s.volume / v, 1.0, 1e-13) << "r = " << r;
    const double i = rounded_cube_izz(a, r);
    for (double m : {s.inertia_per_mass.x, s.inertia_per_mass.y, s.inertia_per_mass.z})
      EXPECT_NEAR(m / i, 1.0, 1e-12) << "r = " << r;
  }
  EXPECT_NEAR(rounded_cube_izz(1.0, 0.0), 1.0 / 6.0, 1e-15);
}

TEST(MassProperties, RegularSolidsTextbook)
{
  const double a = 0.7, s5 = std::sqrt(5.0);
  struct Case {
    const char *kind;
    double volume, inertia;    // per a^3, per a^2 (per unit mass)
  } cases[] = {
      {"tetrahedron", 1.0 / (6.0 * std::sqrt(2.0)), 1.0 / 20.0},
      {"cube", 1.0, 1.0 / 6.0},
      {"octahedron", std::sqrt(2.0) / 3.0, 1.0 / 10.0},
      {"dodecahedron", (15.0 + 7.0 * s5) / 4.0, (95.0 + 39.0 * s5) / 300.0},
      {"icosahedron", 5.0 * (3.0 + s5) / 12.0, (3.0 + s5) / 20.0},
  };
  for (const Case &c : cases) {
    Shape s;
    ASSERT_TRUE(regular_solid(c.kind, a, 0.0, s));
    s = finished(s);
    EXPECT_NEAR(s.volume / (c.volume * a * a * a), 1.0, 1e-12) << c.kind;
    for (double m : {s.inertia_per_mass.x, s.inertia_per_mass.y, s.inertia_per_mass.z})
      EXPECT_NEAR(m / (c.inertia * a * a), 1.0, 1e-12) << c.kind;
    // every edge of length a
    for (int e = 0; e < s.nedges(); e++)
      EXPECT_NEAR(norm(s.vertices[s.edges[2 * e]] - s.vertices[s.edges[2 * e + 1]]), a, 1e-12) << c.kind;
  }
}

TEST(MassProperties, SphereAndSpherocylinder)
{
  Shape ball = finished(sphere_shape(0.4));
  EXPECT_NEAR(ball.volume, 4.0 / 3.0 * M_PI * 0.064, 1e-15);
  EXPECT_NEAR(ball.inertia_per_mass.x, 0.4 * 0.16, 1e-15);
  EXPECT_NEAR(ball.bounding_radius, 0.4, 1e-15);

  Shape rod;
  rod.radius = 0.2;
  rod.vertices = {{-0.5, 0.0, 0.0}, {0.5, 0.0, 0.0}};
  rod.edges = {0, 1};
  rod = finished(rod);
  const double r = 0.2, len = 1.0;
  const double vc = M_PI * r * r * len, vh = 2.0 / 3.0 * M_PI * r * r * r;
  const double axial = vc * r * r / 2.0 + 2.0 * vh * 0.4 * r * r;
  const double dc = 3.0 * r / 8.0;    // half ball centroid from its flat face
  const double transverse = vc * (len * len / 12.0 + r * r / 4.0) +
                            2.0 * vh * (0.4 * r * r - dc * dc + std::pow(len / 2 + dc, 2));
  EXPECT_NEAR(rod.volume, vc + 2.0 * vh, 1e-15);
  EXPECT_NEAR(rod.inertia_per_mass.x, axial / rod.volume, 1e-14);    // ascending: the axis first
  EXPECT_NEAR(rod.inertia_per_mass.y, transverse / rod.volume, 1e-14);
  EXPECT_NEAR(rod.inertia_per_mass.z, transverse / rod.volume, 1e-14);
}

TEST(MassProperties, ExactAgreesWithNumericalIntegration)
{
  // the irregular body of mixed_shapes.shp, its mass properties recomputed
  for (int k : {0, 2, 3}) {
    Shape s = file_shape("mixed_shapes.shp", k);
    s.precomputed = false;
    s = finished(s);    // faces turned outward, principal frame
    MassMoments exact, grid;
    ASSERT_TRUE(rounded_moments(s, exact)) << s.name;
    grid = sampled_moments(s, 120);
    EXPECT_NEAR(grid.m0 / exact.m0, 1.0, 5e-3) << s.name;
    const double l2 = exact.m2[0][0] + exact.m2[1][1] + exact.m2[2][2];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) EXPECT_NEAR(grid.m2[i][j], exact.m2[i][j], 1e-2 * l2) << s.name;
  }
}

TEST(MassProperties, SteinerVolumeOfTheOctahedronFile)
{
  Shape s = file_shape("octahedron.shp", 0);
  EXPECT_TRUE(s.precomputed);
  EXPECT_DOUBLE_EQ(s.volume, 0.16666666666666666);    // as given (Monte Carlo in ExaDEM)
  s.precomputed = false;
  s = finished(s);
  // V + A r + (sum of L * exterior angle / 2) r^2 + 4/3 pi r^3 for this octahedron:
  // 8 triangles, 12 edges, by hand from the vertex coordinates
  const double r = 0.1, h = 0.32679491924311227, c = 0.2310789034541148;
  const double base = 2 * c;    // square base side
  const double core = base * base * h * 2.0 / 3.0;
  const Vec3 p = {c, -c, 0.0}, q = {c, c, 0.0}, top = {0.0, 0.0, h};
  const double tri = 0.5 * norm(cross(q - p, top - p));
  const Vec3 n1 = cross(q - p, top - p), n2 = {n1.x, n1.y, -n1.z};    // faces about p-q
  const Vec3 n3 = {-n1.y, n1.x, n1.z};                               // next face about the apex
  const double ang_base = std::acos(dot(n1, n2) / dot(n1, n1));
  const double ang_side = std::acos(dot(n1, n3) / dot(n1, n1));
  const double l_side = norm(top - p);
  const double v = core + 8 * tri * r + (4 * base * ang_base + 8 * l_side * ang_side) / 2 * r * r +
                   4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(s.volume / v, 1.0, 1e-13);
  EXPECT_NEAR(s.volume, 0.159, 1e-3);
}

TEST(MassProperties, MovedToThePrincipalFrame)
{
  // a box rotated and shifted: finish_shape brings it back to its principal frame
  Shape b = box_shape(1.0, 2.0, 3.0, 0.1);
  Shape ref = finished(b);
  const double ang = 0.7;
  for (Vec3 &v : b.vertices)
    v = Vec3{std::cos(ang) * v.x - std::sin(ang) * v.y, std::sin(ang) * v.x + std::cos(ang) * v.y, v.z} +
        Vec3{1.0, -2.0, 0.5};
  b = finished(b);
  // the box's own frame is principal already and kept (x y z: sides 1 2 3); the
  // rotated one gets the principal axes in ascending order of inertia
  EXPECT_NEAR(b.inertia_per_mass.x, ref.inertia_per_mass.z, 1e-12);
  EXPECT_NEAR(b.inertia_per_mass.y, ref.inertia_per_mass.y, 1e-12);
  EXPECT_NEAR(b.inertia_per_mass.z, ref.inertia_per_mass.x, 1e-12);
  EXPECT_LT(b.inertia_per_mass.x, b.inertia_per_mass.y);
  EXPECT_LT(b.inertia_per_mass.y, b.inertia_per_mass.z);
  EXPECT_NEAR(b.position.x, 1.0, 1e-12);
  EXPECT_NEAR(b.position.y, -2.0, 1e-12);
  Vec3 c = {0.0, 0.0, 0.0};
  for (const Vec3 &v : b.vertices) c = c + v;
  EXPECT_NEAR(norm(c), 0.0, 1e-12);
  // the longest side along the axis of least inertia (x), the shortest along z
  double ext[3] = {0, 0, 0};
  for (const Vec3 &v : b.vertices) {
    ext[0] = std::max(ext[0], std::fabs(v.x));
    ext[1] = std::max(ext[1], std::fabs(v.y));
    ext[2] = std::max(ext[2], std::fabs(v.z));
  }
  EXPECT_NEAR(ext[0], 1.5, 1e-12);
  EXPECT_NEAR(ext[1], 1.0, 1e-12);
  EXPECT_NEAR(ext[2], 0.5, 1e-12);
  EXPECT_NEAR(b.obb.extent.x, 1.6, 1e-12);
  EXPECT_NEAR(b.bounding_radius, std::sqrt(1.5 * 1.5 + 1 + 0.25) + 0.1, 1e-12);
}

TEST(ShpFiles, ReadEveryShape)
{
  std::vector<Shape> all;
  std::string err;
  for (const char *f : {"octahedron.shp", "alpha3.shp", "mixed_shapes.shp"}) {
    std::vector<Shape> shapes;
    ASSERT_TRUE(read_shp(std::string(SHAPES_DIR) + f, shapes, err)) << err;
    for (Shape &s : shapes) {
      EXPECT_EQ(finish_shape(s), "") << f << " " << s.name;
      all.push_back(s);
    }
  }
  ASSERT_EQ(all.size(), 6u);
  EXPECT_EQ(all[1].name, "alpha3");
  EXPECT_EQ(all[1].nfaces(), 0);
  EXPECT_EQ(all[1].nedges(), 3);
  EXPECT_DOUBLE_EQ(all[1].radius, 0.237770037899799);
  EXPECT_DOUBLE_EQ(all[1].inertia_per_mass.y, 0.13266);
  EXPECT_EQ(all[4].name, "PolyType1");
  EXPECT_EQ(all[4].nfaces(), 9);
  EXPECT_EQ(all[4].face_size(6), 4);
  EXPECT_DOUBLE_EQ(all[4].orientation[1], -9.9158359535279725e-02);
  EXPECT_EQ(all[5].face_size(0), 5);
  EXPECT_TRUE(all[3].has_mc_nstep && all[3].mc_nstep == 10000);
}

TEST(ShpFiles, RoundTripKeepsEveryValue)
{
  std::vector<Shape> shapes;
  std::string err;
  ASSERT_TRUE(read_shp(std::string(SHAPES_DIR) + "mixed_shapes.shp", shapes, err)) << err;
  std::vector<Shape> back;
  ASSERT_TRUE(parse_shp(format_shp(shapes), "round trip", back, err)) << err;
  ASSERT_EQ(back.size(), shapes.size());
  EXPECT_EQ(format_shp(back), format_shp(shapes));
  for (size_t k = 0; k < shapes.size(); k++) {
    EXPECT_EQ(back[k].vertices.size(), shapes[k].vertices.size());
    for (size_t v = 0; v < shapes[k].vertices.size(); v++) {
      EXPECT_EQ(back[k].vertices[v].x, shapes[k].vertices[v].x);
      EXPECT_EQ(back[k].vertices[v].z, shapes[k].vertices[v].z);
    }
    EXPECT_EQ(back[k].face_vertices, shapes[k].face_vertices);
    EXPECT_EQ(back[k].obb.e1.y, shapes[k].obb.e1.y);
    EXPECT_EQ(back[k].volume, shapes[k].volume);
  }
}

TEST(ShpFiles, MalformedInputNamesLineAndField)
{
  const std::string head = "<\nname T\nradius 0.1\n";
  const std::string tet = "nv 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\nne 6\n0 1\n0 2\n0 3\n1 2\n1 3\n2 3\n";
  const std::string faces = "nf 4\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  EXPECT_EQ(parse_error(head + tet + faces + ">\n"), "");
  // faces listed either way round (as ExaDEM's files do) are turned outward
  EXPECT_EQ(parse_error(head + tet + "nf 4\n3 0 1 2\n3 0 1 3\n3 0 3 2\n3 1 3 2\n>\n"), "");
  struct Case {
    std::string text, expected;
  } cases[] = {
      {head + ">\n", "bad.shp line 1: field 'nv': missing"},
      {"<\nname T\n" + tet + ">\n", "field 'radius': missing"},
      {"<\nname T\nradius -0.1\n" + tet + ">\n", "bad.shp line 3: field 'radius': the Minkowski radius must be >= 0"},
      {head + "nv 4\n0 0 0\n1 0 0\n0 1 0\n>\n", "line 8: field 'nv': vertex 3 of 4: expected x y z"},
      {head + "nv 2\n0 0 0\n1 0\n>\n", "line 6: field 'nv': vertex 1 of 2: expected x y z"},
      {head + "nv 2\n0 0 0\n1 0 a\n>\n", "line 6: field 'nv'"},
      {head + tet + "ne 1\n0 7\n>\n", "line 17: field 'ne': edge 0: vertex index out of range (nv 4)"},
      {head + tet + "nf 1\n3 0 1 9\n>\n", "line 17: field 'nf': face 0: vertex index '9' out of range"},
      {head + tet + "nf 1\n2 0 1\n>\n", "field 'nf': face 0: expected a vertex count >= 3"},
      {head + tet + "nf 1\n4 0 1 2\n>\n", "field 'nf': face 0: 4 vertices announced, 3 given"},
      {head + tet + "nf 2\n3 0 2 1\n3 0 1 3\n>\n", "faces are open"},
      {head + "nv 4\n0 0 0\n1 0 0\n0 1 0\n1 1 0\nne 0\nnf 2\n3 0 1 2\n3 0 2 1\n>\n", ""},
      {head + tet + faces + "color red\n>\n", "line 21: field 'color': unknown field"},
      {head + tet + faces, "bad.shp line 1: field '<': shape not closed by '>'"},
      {head + "preCompDone y\n" + tet + faces + ">\n", "field 'volume': missing while preCompDone is y"},
      {"name T\n", "bad.shp line 1: field 'name': expected '<' to open a shape"},
      {"\n\n", "bad.shp: no shape found"},
  };
  for (const Case &c : cases) {
    const std::string err = parse_error(c.text);
    if (c.expected.empty())
      EXPECT_NE(err, "") << c.text;
    else
      EXPECT_NE(err.find(c.expected), std::string::npos) << "got: " << err << "\nexpected: " << c.expected;
  }
  // a non-convex core and a flat one
  const std::string dart =
      "nv 5\n0 0 0\n2 0 0\n0 2 0\n0.2 0.2 0.2\n0 0 2\nne 9\n0 1\n0 2\n1 2\n0 3\n1 3\n2 3\n0 4\n1 4\n2 4\n";
  const std::string dart_err =
      parse_error(head + dart + "nf 6\n3 0 2 1\n3 0 1 4\n3 0 4 2\n3 1 3 4\n3 2 4 3\n3 1 2 3\n>\n");
  EXPECT_NE(dart_err.find("not convex"), std::string::npos) << dart_err;
  const std::string flat = "nv 3\n0 0 0\n1 0 0\n0 1 0\nne 3\n0 1\n1 2\n0 2\nnf 2\n3 0 1 2\n3 0 2 1\n";
  EXPECT_NE(parse_error(head + flat + ">\n").find("zero volume"), std::string::npos);
}
