/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: a triangle mesh as a wall surface

   The triangles of an STL file with their corners welded (equal coordinates
   are one vertex), so that each triangle knows its neighbours across its
   edges and around its corners; binned in space for the triangles near a
   point. The mesh is two-sided: a ball touches whichever side it is on.

   The contacts of a ball with the mesh are the local minima of the distance
   from its center to the surface, the union of the triangles: a triangle's
   closest point in its interior is one; one on an edge or a corner is one
   only when no triangle sharing that edge or corner comes closer (the point
   is then where the surface is convex, or at its boundary). Several triangles
   that find the same point (a ball over a shared edge or corner of a flat or
   convex region) give one contact. So a ball on a flat triangulated floor has
   one contact wherever it is, one on a convex edge one along the edge normal,
   and one in a concave crease one per face it touches.

   A curved surface drawn with flat facets (a drum, a cone) bends a little at
   each edge; from its concave side a ball overlaps several facets at once,
   each a local minimum. Edges that bend by less than a given angle are smooth:
   the contacts on triangles joined through smooth edges (within the ball's
   reach) are one contact, the deepest, so that a ball in a faceted drum
   feels one contact as in the drum it stands for, and only a real crease
   gives one per face.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_TRIANGLE_MESH_H
#define LMP_EXADEM_TRIANGLE_MESH_H

#include "exadem_mesh_contacts.h"

#include <cmath>
#include <vector>

namespace ExaDEM {

class TriangleMesh {
 public:
  // The triangles of xyz (9 coordinates each); those of zero area are left out and
  // counted (degenerate()); kept_from(t) is the index in xyz of triangle t. Edges
  // shared by two triangles that bend by less than smooth_angle (radians) are smooth.
  void build(const std::vector<double> &xyz, double smooth_angle);
  int smooth_edges() const { return nsmooth; }
  int ntri() const { return (int) normal.size(); }
  int nvertices() const { return (int) vertex.size(); }
  int nedges() const { return (int) edge_start.size() - 1; }
  int degenerate() const { return dropped; }
  int kept_from(int t) const { return file_index[t]; }
  Vec3 corner(int t, int k) const { return vertex[corners[3 * t + k]]; }
  int corner_vertex(int t, int k) const { return corners[3 * t + k]; }
  Vec3 vertex_at(int v) const { return vertex[v]; }
  int edge_end(int e, int k) const { return edge_ends[2 * e + k]; }
  int side_edge_of(int t, int k) const { return side_edge[3 * t + k]; }
  // the triangles around edge e, around vertex v
  const int *edge_triangles(int e, int &n) const
  {
    n = edge_start[e + 1] - edge_start[e];
    return &edge_tri[edge_start[e]];
  }
  const int *vertex_triangles(int v, int &n) const
  {
    n = vertex_start[v + 1] - vertex_start[v];
    return &vertex_tri[vertex_start[v]];
  }
  // an edge between two triangles of one plane, a vertex all of whose edges are such
  // (no feature of a body can touch them but through the faces around them)
  bool edge_is_flat(int e) const { return flat_edge[e]; }
  bool vertex_is_flat(int v) const { return flat_vertex[v]; }
  Vec3 lower() const { return lo; }
  Vec3 upper() const { return hi; }
  double longest_edge() const { return longest; }
  double memory_usage() const
  {
    const double ints = (double) (corners.size() + file_index.size() + side_edge.size() +
                                  edge_ends.size() + edge_start.size() + edge_tri.size() +
                                  vertex_start.size() + vertex_tri.size() + bin_start.size() +
                                  bin_tri.size() + seen.size() + slot_of.size());
    return ints * sizeof(int) + (double) (vertex.size() + normal.size()) * sizeof(Vec3) +
        (double) extent.size() * sizeof(double);
  }

  // Bins of width at least cell for the queries below.
  void bin(double cell);
  bool binned() const { return !bin_start.empty(); }
  // The triangles within distance reach of point p (binned() first), appended to out,
  // and their distances to p to distances if given.
  void triangles_near(Vec3 p, double reach, std::vector<int> &out,
                      std::vector<double> *distances = nullptr) const;

  // The contacts of a ball centered at p with the triangles tris[0..n), those at
  // distance below reach (the local minima of the distance, see above), nearest
  // first, at most most of them; returns their count.
  int ball_contacts(Vec3 p, double reach, const int *tris, int n, MeshContact *out, int most) const;

  // The arrays the queries read (exadem_mesh_contacts.h), on the host, and their
  // lengths: 3 per triangle (corners, side_edge, smooth_across), 2 per edge
  // (edge_ends), edge_start nedges() + 1 long, vertex_start nvertices() + 1.
  MeshArrays arrays() const;

  // The distance from p to the nearest of the triangles tris[0..n) (infinity for none).
  double distance(Vec3 p, const int *tris, int n) const;

 private:
  std::vector<Vec3> vertex;
  std::vector<int> corners;             // 3 per triangle, vertex indices
  std::vector<Vec3> normal;             // per triangle, unit (by the corners' order)
  std::vector<double> extent;           // per triangle, its longest edge
  std::vector<int> file_index;
  std::vector<int> side_edge;           // 3 per triangle: the edge of side k (corner k to k+1)
  std::vector<int> smooth_across;       // 3 per triangle: the triangle across a smooth side, or -1
  std::vector<unsigned char> flat_edge, flat_vertex;
  int nsmooth = 0;
  std::vector<int> edge_ends;                   // 2 per edge, its vertices
  std::vector<int> edge_start, edge_tri;        // per edge, the triangles that share it
  std::vector<int> vertex_start, vertex_tri;    // per vertex, the triangles around it
  Vec3 lo = {0, 0, 0}, hi = {0, 0, 0};
  double longest = 0.0;
  int dropped = 0;

  double cell = 0.0;
  int dims[3] = {0, 0, 0};
  std::vector<int> bin_start, bin_tri;
  mutable std::vector<unsigned> seen;    // (triangles_near) a mark per triangle
  mutable unsigned mark = 0;
  mutable std::vector<int> slot_of;     // (ball_contacts) a triangle's slot, or -1
  mutable std::vector<MeshContact> found;
  mutable std::vector<int> order, patch;

  TrianglePoint closest(Vec3 p, int t) const
  {
    return closest_on_triangle(p, corner(t, 0), corner(t, 1), corner(t, 2));
  }
  void bin_range(Vec3 a, Vec3 b, int range[6]) const;
};

}    // namespace ExaDEM

#endif
