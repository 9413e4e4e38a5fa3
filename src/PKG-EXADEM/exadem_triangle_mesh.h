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

#include "exadem_contact_law.h"

#include <cmath>
#include <vector>

namespace ExaDEM {

// Where on a triangle its point closest to another lies.
enum MeshFeature { MESH_FACE = 0, MESH_EDGE = 1, MESH_CORNER = 2 };

struct TrianglePoint {
  Vec3 q;        // the closest point
  int kind;      // MeshFeature
  int index;     // the edge (0: corners 0-1, 1: 1-2, 2: 2-0) or the corner
};

// The point of triangle (a, b, c) closest to p, by the triangle's regions of the
// corners, the edges and the interior (each found from the same dot products, so
// that the regions tile space without gaps).
EXADEM_INLINE TrianglePoint closest_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, MESH_CORNER, 0};
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, MESH_CORNER, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return {a + (d1 / (d1 - d3)) * ab, MESH_EDGE, 0};
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, MESH_CORNER, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return {a + (d2 / (d2 - d6)) * ac, MESH_EDGE, 2};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
    return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), MESH_EDGE, 1};
  const double s = 1.0 / (va + vb + vc);
  return {a + (vb * s) * ab + (vc * s) * ac, MESH_FACE, 0};
}

// One contact of a ball with the mesh, in the mesh's frame: the closest point q of
// triangle tri, on its feature (kind; for an edge or a corner, the mesh's edge or
// vertex index), the unit normal from the surface to the ball's center and the
// distance. For a face the normal is the triangle's (towards the ball) and the
// distance the height over its plane, as for a plane wall.
struct MeshContact {
  Vec3 q, normal;
  double distance;
  int tri, kind, feature;
};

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
  // unit direction of edge e (from its first vertex to its second)
  Vec3 edge_direction(int e) const
  {
    const Vec3 d = vertex[edge_ends[2 * e + 1]] - vertex[edge_ends[2 * e]];
    return (1.0 / std::sqrt(dot(d, d))) * d;
  }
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
  mutable std::vector<int> slot_of;     // (ball_contacts) a triangle's candidate, or -1
  mutable std::vector<MeshContact> found;
  mutable std::vector<int> order, patch;

  TrianglePoint closest(Vec3 p, int t) const
  {
    return closest_on_triangle(p, corner(t, 0), corner(t, 1), corner(t, 2));
  }
  void bin_range(Vec3 a, Vec3 b, int range[6]) const;
  bool dominated(const MeshContact &c, double tol) const;
  int patch_of(int m) const;
};

// Where a moving mesh stands: turned by angle about axis through pivot (both in
// the mesh's own frame, the file's), then shifted. The mesh's own frame is the
// space frame at the start; a mesh that has not turned is only shifted (exactly).
struct MeshPlacement {
  Vec3 axis = {0.0, 0.0, 1.0}, pivot = {0.0, 0.0, 0.0}, shift = {0.0, 0.0, 0.0};
  double angle = 0.0;
  double rot[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

  void turn_to(double a)
  {
    angle = a;
    const double c = std::cos(a), s = std::sin(a), t = 1.0 - c;
    const Vec3 u = axis;
    rot[0][0] = c + t * u.x * u.x;
    rot[0][1] = t * u.x * u.y - s * u.z;
    rot[0][2] = t * u.x * u.z + s * u.y;
    rot[1][0] = t * u.x * u.y + s * u.z;
    rot[1][1] = c + t * u.y * u.y;
    rot[1][2] = t * u.y * u.z - s * u.x;
    rot[2][0] = t * u.x * u.z - s * u.y;
    rot[2][1] = t * u.y * u.z + s * u.x;
    rot[2][2] = c + t * u.z * u.z;
  }
  Vec3 turned(Vec3 v) const
  {
    return {rot[0][0] * v.x + rot[0][1] * v.y + rot[0][2] * v.z,
            rot[1][0] * v.x + rot[1][1] * v.y + rot[1][2] * v.z,
            rot[2][0] * v.x + rot[2][1] * v.y + rot[2][2] * v.z};
  }
  Vec3 turned_back(Vec3 v) const
  {
    return {rot[0][0] * v.x + rot[1][0] * v.y + rot[2][0] * v.z,
            rot[0][1] * v.x + rot[1][1] * v.y + rot[2][1] * v.z,
            rot[0][2] * v.x + rot[1][2] * v.y + rot[2][2] * v.z};
  }
  Vec3 to_mesh(Vec3 x) const
  {
    if (angle == 0.0) return x - shift;
    return turned_back(x - shift - pivot) + pivot;
  }
  Vec3 to_space(Vec3 q) const
  {
    if (angle == 0.0) return q + shift;
    return turned(q - pivot) + pivot + shift;
  }
  Vec3 direction_to_space(Vec3 n) const { return angle == 0.0 ? n : turned(n); }
  Vec3 direction_to_mesh(Vec3 n) const { return angle == 0.0 ? n : turned_back(n); }
};

}    // namespace ExaDEM

#endif
