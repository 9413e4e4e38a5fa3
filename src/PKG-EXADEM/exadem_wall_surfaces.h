/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: the geometry of the wall fixes, as small value types

   Each describes a wall as it stands at the present step, and answers three
   questions for the contact of exadem_wall_contact.h: the overlap of a ball
   with surface s and the unit normal from the wall towards it (now, or one
   step back for the velocity-Verlet corrections), the velocity of the wall's
   material at a point, and the wall's angular velocity. The plain fixes and
   their Kokkos variants ask the same objects, on the host or a device.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_WALL_SURFACES_H
#define LMP_EXADEM_WALL_SURFACES_H

#include "exadem_contact_law.h"

#include <cmath>

namespace ExaDEM {

// An infinite plane through point with unit normal (towards the particles),
// translating with velocity; one step back it stood at point - dt velocity.
struct PlaneSurface {
  Vec3 point, normal, velocity;
  double dt;

  EXADEM_INLINE double overlap(Vec3 x, double r, int, bool previous, Vec3 &n) const
  {
    const Vec3 at = previous ? point - dt * velocity : point;
    n = normal;
    return r - dot(x - at, normal);
  }
  EXADEM_INLINE Vec3 velocity_at(Vec3) const { return velocity; }
  EXADEM_INLINE Vec3 omega() const { return {0.0, 0.0, 0.0}; }
};

// A circular cylinder of radius about the unit axis through center, spinning
// at omega (right-handed) about it; particles inside (a drum) or outside (a
// post). Surface 0 is the mantle; with caps, surfaces 1 and 2 are the flat end
// plates across the axis at cap_lo and cap_hi from center, facing into the
// drum (particles inside the drum are within their disks). The surfaces are
// axisymmetric: one step back they stood where they stand now.
struct CylinderSurface {
  Vec3 axis, center;
  double radius, spin;
  bool inside;
  double cap_lo, cap_hi;

  EXADEM_INLINE double overlap(Vec3 x, double r, int s, bool, Vec3 &n) const
  {
    const Vec3 d = x - center;
    const double along = dot(d, axis);
    if (s == 1) {
      n = axis;
      return r - (along - cap_lo);
    }
    if (s == 2) {
      n = -axis;
      return r - (cap_hi - along);
    }
    // inside, the ball reaches out to rho + r from the axis; outside, in to rho - r
    const Vec3 perp = d - along * axis;
    const double rho = std::sqrt(dot(perp, perp));
    if (!(rho > 0.0)) {    // on the axis: no defined normal
      n = {0.0, 0.0, 0.0};
      return inside ? r - radius : INFINITY;
    }
    const Vec3 out = (1.0 / rho) * perp;
    n = inside ? -out : out;
    return inside ? rho + r - radius : radius + r - rho;
  }
  EXADEM_INLINE Vec3 velocity_at(Vec3 q) const { return cross(spin * axis, q - center); }
  EXADEM_INLINE Vec3 omega() const { return spin * axis; }

  // Whether the overlap of a ball (x, r) with the mantle is certainly at most dmin,
  // without the square root of overlap() (most of a drum's particles are away
  // from it); false when in doubt.
  EXADEM_INLINE bool mantle_beyond(Vec3 x, double r, double dmin) const
  {
    const Vec3 d = x - center;
    const Vec3 perp = d - dot(d, axis) * axis;
    const double rhosq = dot(perp, perp);
    // inside: rho + r - radius <= dmin; outside: radius + r - rho <= dmin (a margin
    // of 1e-12 keeps the answer on the safe side of rounding)
    const double edge = inside ? radius - r + dmin : radius + r - dmin;
    if (!(edge > 0.0)) return false;
    return inside ? rhosq < edge * edge * (1.0 - 1e-12) : rhosq > edge * edge * (1.0 + 1e-12);
  }
};

// The feature of a mesh wall that one contact is with, placed in space: the plane
// of a face (point on it, unit normal dir towards the ball), an edge (a point of
// it, unit direction dir) or a corner (point), thickened by the mesh's radius. The
// mesh moves rigidly (velocity, spin about center); one step back the feature
// stood where its point moved from. Any surface index names the feature.
struct MeshFeatureSurface {
  int kind;    // MeshFeature (exadem_triangle_mesh.h): 0 face, 1 edge, 2 corner
  Vec3 point, dir;
  double radius;
  Vec3 velocity, spin, center;
  double dt;

  EXADEM_INLINE double overlap(Vec3 x, double r, int, bool previous, Vec3 &n) const
  {
    const Vec3 at = previous ? point - dt * velocity_at(point) : point;
    const Vec3 d = x - at;
    if (kind == 0) {
      n = dir;
      return r + radius - dot(d, dir);
    }
    const Vec3 perp = kind == 1 ? d - dot(d, dir) * dir : d;
    const double dist = std::sqrt(dot(perp, perp));
    if (!(dist > 0.0)) {    // on the edge or the corner: no defined normal
      n = {0.0, 0.0, 0.0};
      return INFINITY;
    }
    n = (1.0 / dist) * perp;
    return r + radius - dist;
  }
  EXADEM_INLINE Vec3 velocity_at(Vec3 q) const { return velocity + cross(spin, q - center); }
  EXADEM_INLINE Vec3 omega() const { return spin; }
};

// A ball without history whose overlap with surface s is certainly at most dmin
// is not in play: a quick test (no square root; false when in doubt).
EXADEM_INLINE bool surface_beyond(const PlaneSurface &wall, Vec3 x, double r, int s, double dmin)
{
  Vec3 n;
  return wall.overlap(x, r, s, false, n) <= dmin;
}
EXADEM_INLINE bool surface_beyond(const CylinderSurface &wall, Vec3 x, double r, int s, double dmin)
{
  if (s == 0) return wall.mantle_beyond(x, r, dmin);
  Vec3 n;
  return wall.overlap(x, r, s, false, n) <= dmin;    // (an end cap: a plane)
}

}    // namespace ExaDEM

#endif
