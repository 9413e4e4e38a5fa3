/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: ExaDEM's own linear spring-dashpot (law LAW_EXADEM, keyword
   exadem_law), for regressions against ExaDEM like for like.

   It differs from the package's linear law (exadem_contact_law.h) where
   ExaDEM 1.2 evaluates a contact differently:
     - the dashpot sees the relative velocity as the step hands it over, half
       a step behind the positions: no velocity-Verlet corrections at the
       onset, during or at the end of a contact, and nothing settled after it;
     - the normal force never pulls: kn dn - c vn is clamped at 0 (with
       cohesion the total at -fc);
     - the tangential spring is loaded by kt vt dt without being brought
       onto the present tangent plane first;
     - friction is capped at mu kn dn, the spring's part of the normal force
       (with cohesion mu (fn + fc), fn the clamped total).
   Restitution and contact time then carry the O(dt) error of an unextrapolated
   dashpot, and a rotating contact's spring keeps a normal component.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_COMPAT_LAW_H
#define LMP_EXADEM_COMPAT_LAW_H

#include "exadem_contact_law.h"

namespace ExaDEM {

// One contact in overlap (dn > 0) along n with relative velocity vrel, its spring
// force ft_old kept from the last step.
EXADEM_INLINE ContactForce compat_contact_force(const ContactParams &p, Vec3 n, double dn,
                                                Vec3 vrel, double meff, double dt, Vec3 ft_old)
{
  ContactForce c;
  c.vn_half = c.vn = dot(vrel, n);
  const double push = p.kn * dn - damping_coefficient(p, meff) * c.vn;
  c.fn = (push > 0.0 ? push : 0.0) - p.fc;
  Vec3 ft = ft_old - (p.kt * dt) * (vrel - c.vn * n);
  const double cap = p.mu * (p.fc > 0.0 ? c.fn + p.fc : p.kn * dn);
  const double ftsq = dot(ft, ft);
  if (ftsq > cap * cap) ft = (cap / std::sqrt(ftsq)) * ft;
  c.ft = ft;
  c.force = c.fn * n + c.ft;
  return c;
}

}    // namespace ExaDEM

#endif
