/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: the contacts of a ball with a triangle mesh, on the host or a
   device

   The query of exadem_triangle_mesh.h (TriangleMesh explains which points
   are contacts) over plain arrays of the mesh: the TriangleMesh's own on the
   host, copies of them in Kokkos views for fix exadem/wall/mesh/kk. Also
   where a moving mesh stands (MeshPlacement) and a contact's feature as a
   wall surface in space (exadem_wall_surfaces.h).
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_MESH_CONTACTS_H
#define LMP_EXADEM_MESH_CONTACTS_H

#include "exadem_wall_surfaces.h"

#include <cmath>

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

// The arrays of a mesh a query reads (TriangleMesh's members of the same names).
struct MeshArrays {
  const Vec3 *vertex, *normal;
  const int *corners, *side_edge, *smooth_across, *edge_ends;
  const int *edge_start, *edge_tri, *vertex_start, *vertex_tri;
  const double *extent;

  EXADEM_INLINE Vec3 corner(int t, int k) const { return vertex[corners[3 * t + k]]; }
  EXADEM_INLINE Vec3 edge_direction(int e) const
  {
    const Vec3 d = vertex[edge_ends[2 * e + 1]] - vertex[edge_ends[2 * e]];
    return (1.0 / std::sqrt(dot(d, d))) * d;
  }
};

// Room for one query: found, patch and order hold up to capacity triangles in
// reach. slot_of, where the caller has it (-1 for each triangle of the mesh on
// entry, and so left), finds a triangle's slot at once; without it the slots are
// searched, as suits the few triangles one ball reaches.
struct MeshQueryScratch {
  MeshContact *found;
  int *patch, *order;
  int capacity;
  int *slot_of;
};

// The contacts of a ball centered at p with the triangles tris[0..n), those at
// distance below reach (the local minima of the distance, exadem_triangle_mesh.h),
// nearest first, at most most of them; returns their count, or -1 when more than
// scratch.capacity triangles are in reach.
EXADEM_INLINE int mesh_ball_contacts(const MeshArrays &mesh, Vec3 p, double reach, const int *tris,
                                     int n, MeshContact *out, int most, const MeshQueryScratch &s)
{
  MeshContact *found = s.found;
  int nin = 0;
  double size = 0.0;
  for (int m = 0; m < n; m++) {
    const int t = tris[m];
    // a triangle whose plane is beyond the reach can neither touch the ball nor be
    // closer than a contact (most of the candidates of a ball on a fine mesh)
    const Vec3 a = mesh.corner(t, 0);
    const double height = dot(p - a, mesh.normal[t]);
    if (!(std::fabs(height) < reach)) continue;
    size = std::fmax(size, mesh.extent[t]);
    const TrianglePoint cp = closest_on_triangle(p, a, mesh.corner(t, 1), mesh.corner(t, 2));
    MeshContact c;
    c.tri = t;
    c.kind = cp.kind;
    c.q = cp.q;
    if (cp.kind == MESH_FACE) {
      // the height over the plane, as a plane wall has it
      c.normal = height >= 0.0 ? mesh.normal[t] : -mesh.normal[t];
      c.distance = std::fabs(height);
      c.feature = t;
    } else {
      const Vec3 d = p - cp.q;
      const double dd = dot(d, d);
      if (!(dd < reach * reach)) continue;
      c.distance = std::sqrt(dd);
      c.normal = c.distance > 0.0 ? (1.0 / c.distance) * d : Vec3{0.0, 0.0, 0.0};
      c.feature = cp.kind == MESH_EDGE ? mesh.side_edge[3 * t + cp.index] : mesh.corners[3 * t + cp.index];
    }
    if (nin == s.capacity) {
      if (s.slot_of)
        for (int q = 0; q < nin; q++) s.slot_of[found[q].tri] = -1;
      return -1;
    }
    if (s.slot_of) s.slot_of[t] = nin;
    found[nin++] = c;
  }
  const auto slot = [&](int t) {
    if (s.slot_of) return s.slot_of[t];
    for (int q = 0; q < nin; q++)
      if (found[q].tri == t) return q;
    return -1;
  };
  const auto patch_of = [&](int m) {
    while (s.patch[m] != m) m = s.patch[m] = s.patch[s.patch[m]];
    return m;
  };

  // a point on an edge or a corner counts as dominated when a triangle sharing that
  // feature is closer by more than tol (of the triangles' and the reach's size), two
  // points as one when they are within 3 sqrt(reach tol) (beyond which a neighbour
  // on a flat or convex region is closer by more than tol), so that no pair is neither
  const double tol = 1e-13 * (size + reach);
  const double same = 3.0 * std::sqrt(reach * tol);
  int norder = 0;
  for (int m = 0; m < nin; m++) {
    const MeshContact &c = found[m];
    if (!(c.distance > 0.0)) continue;
    bool dominated = false;
    if (c.kind != MESH_FACE) {
      const int *start = c.kind == MESH_EDGE ? mesh.edge_start : mesh.vertex_start;
      const int *around = c.kind == MESH_EDGE ? mesh.edge_tri : mesh.vertex_tri;
      for (int q = start[c.feature]; q < start[c.feature + 1] && !dominated; q++) {
        const int other = slot(around[q]);
        dominated = other >= 0 && found[other].distance < c.distance - tol;
      }
    }
    if (!dominated) s.order[norder++] = m;
  }

  // patches: the triangles in reach joined through smooth sides (a union-find; not
  // needed for one point or none)
  for (int m = 0; m < nin; m++) s.patch[m] = m;
  for (int m = 0; m < nin && norder > 1; m++)
    for (int k = 0; k < 3; k++) {
      const int across = mesh.smooth_across[3 * found[m].tri + k];
      const int other = across < 0 ? -1 : slot(across);
      if (other < 0) continue;
      const int a = patch_of(m), b = patch_of(other);
      if (a != b) s.patch[a > b ? a : b] = a < b ? a : b;
    }
  // (a handful: by insertion)
  const auto before = [&](int a, int b) {
    return found[a].distance < found[b].distance ||
        (found[a].distance == found[b].distance && found[a].tri < found[b].tri);
  };
  for (int m = 1; m < norder; m++)
    for (int q = m; q > 0 && before(s.order[q], s.order[q - 1]); q--) {
      const int swap = s.order[q];
      s.order[q] = s.order[q - 1];
      s.order[q - 1] = swap;
    }
  // nearest first: one contact per patch, and none where one was taken already
  int count = 0;
  for (int o = 0; o < norder; o++) {
    const int m = s.order[o];
    const MeshContact &c = found[m];
    const int p = patch_of(m);
    bool repeated = false;
    for (int k = 0; k < count && !repeated; k++) {
      const Vec3 d = c.q - out[k].q;
      repeated = dot(d, d) <= same * same || patch_of(slot(out[k].tri)) == p;
    }
    if (repeated) continue;
    if (count == most) break;
    out[count++] = c;
  }
  if (s.slot_of)
    for (int m = 0; m < nin; m++) s.slot_of[found[m].tri] = -1;
  return count;
}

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
  EXADEM_INLINE Vec3 turned(Vec3 v) const
  {
    return {rot[0][0] * v.x + rot[0][1] * v.y + rot[0][2] * v.z,
            rot[1][0] * v.x + rot[1][1] * v.y + rot[1][2] * v.z,
            rot[2][0] * v.x + rot[2][1] * v.y + rot[2][2] * v.z};
  }
  EXADEM_INLINE Vec3 turned_back(Vec3 v) const
  {
    return {rot[0][0] * v.x + rot[1][0] * v.y + rot[2][0] * v.z,
            rot[0][1] * v.x + rot[1][1] * v.y + rot[2][1] * v.z,
            rot[0][2] * v.x + rot[1][2] * v.y + rot[2][2] * v.z};
  }
  EXADEM_INLINE Vec3 to_mesh(Vec3 x) const
  {
    if (angle == 0.0) return x - shift;
    return turned_back(x - shift - pivot) + pivot;
  }
  EXADEM_INLINE Vec3 to_space(Vec3 q) const
  {
    if (angle == 0.0) return q + shift;
    return turned(q - pivot) + pivot + shift;
  }
  EXADEM_INLINE Vec3 direction_to_space(Vec3 n) const { return angle == 0.0 ? n : turned(n); }
  EXADEM_INLINE Vec3 direction_to_mesh(Vec3 n) const { return angle == 0.0 ? n : turned_back(n); }
};

// How a mesh wall stands and moves this step: its placement, its Minkowski radius,
// its velocity and angular velocity (about the pivot, shifted).
struct MeshMotion {
  MeshPlacement place;
  double radius;
  Vec3 velocity, spin;
  double dt;
};

// The feature of contact c placed in space, moving with the mesh.
EXADEM_INLINE MeshFeatureSurface mesh_feature_surface(const MeshArrays &mesh, const MeshMotion &m,
                                                      const MeshContact &c)
{
  MeshFeatureSurface s;
  s.kind = c.kind;
  if (c.kind == MESH_FACE) {
    s.point = m.place.to_space(mesh.corner(c.tri, 0));
    s.dir = m.place.direction_to_space(c.normal);
  } else {
    s.point = m.place.to_space(c.q);
    s.dir = c.kind == MESH_EDGE ? m.place.direction_to_space(mesh.edge_direction(c.feature))
                                : Vec3{0.0, 0.0, 0.0};
  }
  s.radius = m.radius;
  s.velocity = m.velocity;
  s.spin = m.spin;
  s.center = m.place.pivot + m.place.shift;
  s.dt = m.dt;
  return s;
}

}    // namespace ExaDEM

#endif
