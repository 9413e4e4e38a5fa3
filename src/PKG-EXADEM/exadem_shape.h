/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: sphero-polyhedral shapes.

   A shape is a convex polyhedron (its core) swept by a sphere of radius r, the
   Minkowski radius; a single vertex is a sphere, two vertices and an edge a
   spherocylinder. Geometry in flat arrays (vertices, edge index pairs, faces in
   offset form) in the body frame, which is the principal frame of the rounded
   body with its mass center at the origin. Mass properties are those of the
   rounded body.

   Shapes are read from Rockable/ExaDEM .shp files (exadem_shape_io.cpp) or
   generated (regular solids, boxes, spheres).
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_SHAPE_H
#define LMP_EXADEM_SHAPE_H

#include "exadem_contact_law.h"

#include <string>
#include <vector>

namespace ExaDEM {

// Oriented bounding box of the rounded body, in the body frame.
struct OBB {
  Vec3 center = {0.0, 0.0, 0.0};
  Vec3 e1 = {1.0, 0.0, 0.0}, e2 = {0.0, 1.0, 0.0}, e3 = {0.0, 0.0, 1.0};
  Vec3 extent = {0.0, 0.0, 0.0};    // half lengths along e1 e2 e3
};

struct Shape {
  std::string name;
  double radius = 0.0;              // Minkowski radius
  std::vector<Vec3> vertices;       // body frame
  std::vector<int> edges;           // vertex index pairs: 2 per edge
  std::vector<int> face_offsets;    // face k: face_vertices[face_offsets[k] .. face_offsets[k+1])
  std::vector<int> face_vertices;   // counter-clockwise seen from outside

  // topology for contact detection (finish_shape() sets it)
  std::vector<Vec3> face_normals;      // outward unit normals, body frame
  std::vector<int> edge_faces;         // 2 per edge: the faces on its two sides (-1: none)
  std::vector<Vec3> edge_inward;       // 2 per edge: the unit vector in the face beside it,
                                       // across the edge into the face (0: no face)
  std::vector<int> vertex_edge_offsets, vertex_edges;    // edges at vertex v:
                                                         // vertex_edges[offsets[v] .. offsets[v+1])

  double volume = 0.0;                          // of the rounded body
  Vec3 inertia_per_mass = {0.0, 0.0, 0.0};     // principal moments / mass, body axes
  OBB obb;
  double bounding_radius = 0.0;                 // max |vertex| + radius

  // .shp fields kept for writing back (not used by the dynamics)
  bool precomputed = false;                     // preCompDone y: mass properties as given
  Vec3 position = {0.0, 0.0, 0.0};              // mass center in the file's frame
  double orientation[4] = {1.0, 0.0, 0.0, 0.0};   // principal axes in the file's frame
  int obb_tree_level = 0, mc_nstep = 0;
  bool has_obb_tree_level = false, has_mc_nstep = false;

  int nvertices() const { return (int) vertices.size(); }
  int nedges() const { return (int) edges.size() / 2; }
  int nfaces() const { return face_offsets.empty() ? 0 : (int) face_offsets.size() - 1; }
  int face_size(int k) const { return face_offsets[k + 1] - face_offsets[k]; }
  // The stiffest free mode of the body lying flat on a face against a fixed plane, a
  // normal spring kn and tangential springs kt at each corner ball's contact point:
  // omega^2 = factor * kn / m, the largest over the faces (translation and rotation
  // coupled: k for the normal translation of a face of k corners, more as the body
  // rocks on them). 1 without faces.
  double flat_face_factor(double kt_over_kn) const;
  // the most vertices of one face (0 without faces)
  int largest_face() const
  {
    int most = 0;
    for (int k = 0; k < nfaces(); k++) most = face_size(k) > most ? face_size(k) : most;
    return most;
  }
  const int *face(int k) const { return face_vertices.data() + face_offsets[k]; }
  void add_face(const std::vector<int> &ids);
};

// Mass properties of a rounded body about the origin of its vertex frame.
struct MassMoments {
  double m0 = 0.0;                                       // volume
  Vec3 m1 = {0.0, 0.0, 0.0};                             // first moment
  double m2[3][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};   // int x x^T
};

// Checks the shape (indices, faces closed, convex core, consistent orientation,
// every face edge listed) and returns an empty string, or what is wrong.
std::string check_shape(const Shape &s);

// Exact moments of the rounded body of a convex shape with faces (turned outward,
// as finish_shape() leaves them), a sphere or a spherocylinder: core + face
// prisms + edge wedges + vertex sectors.
// Returns false for shapes without faces beyond those (sticks, crosses).
bool rounded_moments(const Shape &s, MassMoments &out);

// Moments by deterministic numerical integration (any shape, faces or not):
// midpoint rule on an n^3 grid over the bounding box of the rounded body.
MassMoments sampled_moments(const Shape &s, int n);

// Completes a shape: without precomputed values, computes volume and inertia,
// moves the vertices to the principal frame of the rounded body (mass center at
// the origin; position and orientation record the move), and the OBB; always
// the bounding radius. Returns an empty string or an error.
std::string finish_shape(Shape &s);

// Face normals, the faces beside each edge and the edges at each vertex (called
// by finish_shape()).
void build_topology(Shape &s);

// Generated shapes (edge length a, centered, faces outward): "tetrahedron",
// "cube", "octahedron", "dodecahedron", "icosahedron"; box(lx, ly, lz); sphere.
bool regular_solid(const std::string &kind, double a, double radius, Shape &s);
Shape box_shape(double lx, double ly, double lz, double radius);
Shape sphere_shape(double radius);

}    // namespace ExaDEM

#endif
