/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: Hertz-Mindlin contacts from material properties, as the
   linear law's parameters at the contact's overlap.

   For a contact of effective radius R* and moduli E*, G* at overlap dn:
     kn = 4/3 E* sqrt(R* dn)   Hertz (1882): kn dn is the normal force, the secant
     kt = 8 G* sqrt(R* dn)     Mindlin (1949): the tangential stiffness
     c  = 2 Z sqrt(kn m*)      the dashpot: Tsuji et al. (1992), LIGGGHTS's
                               2 sqrt(5/6) beta sqrt(Sn m*), Sn = 2 E* sqrt(R* dn) =
                               3/2 kn, is Z = sqrt(5/4) beta
   so that the linear law's functions (exadem_contact_law.h: the onset and end
   corrections, the Coulomb cap, cohesion, rolling) evaluate Hertz-Mindlin
   unchanged. Z is constant over the contact and sets the restitution, the
   same at any impact velocity (hertz_damping_ratio()).

   The tangential spring's history is its force (LAMMPS's mindlin/force), each
   step loaded by the present kt; with 'tangential displacement' it is the
   spring's displacement, so that the force follows kt as the overlap changes
   (LIGGGHTS's 'tangential history', LAMMPS's mindlin): the kept force is scaled
   by kt now / kt one step back.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_HERTZ_LAW_H
#define LMP_EXADEM_HERTZ_LAW_H

#include "exadem_contact_law.h"

namespace ExaDEM {

// Effective modulus of two materials, 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2.
EXADEM_INLINE double hertz_estar(double e1, double nu1, double e2, double nu2)
{
  return 1.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2);
}

// Effective shear modulus, 1/G* = 2 (2 - nu1)(1 + nu1)/E1 + 2 (2 - nu2)(1 + nu2)/E2.
EXADEM_INLINE double hertz_gstar(double e1, double nu1, double e2, double nu2)
{
  return 1.0 / (2.0 * (2.0 - nu1) * (1.0 + nu1) / e1 + 2.0 * (2.0 - nu2) * (1.0 + nu2) / e2);
}

// The linear law's parameters of a Hertz-Mindlin contact (p.law == LAW_HERTZ) of
// effective radius reff at overlap dn > 0: p with kn and kt at that overlap.
EXADEM_INLINE ContactParams hertz_at_overlap(const ContactParams &p, double reff, double dn)
{
  ContactParams local = p;
  const double a = std::sqrt(reff * dn);    // the contact radius
  local.kn = (4.0 / 3.0) * p.estar * a;
  local.kt = 8.0 * p.gstar * a;
  return local;
}

// The tangential spring force kept from the last step, as this step loads it: with
// the displacement kept (p.tangential_displacement), scaled by kt(dn) / kt(dn_last),
// the overlap one step back dn_last = dn + vn dt (vn: the normal velocity of the
// drift, > 0 apart); as it is otherwise, and at a contact's first step.
EXADEM_INLINE Vec3 hertz_kept_tangential(const ContactParams &p, Vec3 ft, double dn, double vn,
                                         double dt)
{
  if (!p.tangential_displacement) return ft;
  const double dn_last = dn + vn * dt;
  return dn_last > 0.0 ? std::sqrt(dn / dn_last) * ft : ft;
}

// Damping ratio Z (relative to the secant stiffness) of a Hertz contact whose
// restitution is e: LIGGGHTS's mapping, Z = sqrt(5/4) beta, beta = -ln e / sqrt(ln^2 e
// + pi^2). With the dashpot growing as dn^(1/4) the restitution is e exactly, at any
// impact velocity (the dimensionless impact, unittest/test_hertz_law.cpp).
EXADEM_INLINE double hertz_damping_ratio(double e)
{
  return std::sqrt(1.25) * damping_ratio_from_restitution(e);
}

// Largest overlap and duration of an undamped Hertz impact at normal velocity v
// (Johnson 1985): dn_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), t_c = 2.9433 dn_max / v,
// 2.9433 = (4/5) B(2/5, 1/2).
EXADEM_INLINE double hertz_max_overlap(const ContactParams &p, double reff, double meff, double v)
{
  return std::pow(15.0 * meff * v * v / (16.0 * p.estar * std::sqrt(reff)), 0.4);
}
EXADEM_INLINE double hertz_collision_time(const ContactParams &p, double reff, double meff, double v)
{
  return 2.9432752 * hertz_max_overlap(p, reff, meff, v) / v;
}

// Largest timestep the integration of a Hertz-Mindlin contact at overlap dn is stable
// at: stable_timestep()'s limits with the normal spring's tangent stiffness at that
// overlap, d(kn dn)/d dn = 3/2 kn, and Mindlin's kt.
EXADEM_INLINE double hertz_stable_timestep(const ContactParams &p, double reff, double meff,
                                           double dn)
{
  const ContactParams local = hertz_at_overlap(p, reff, dn);
  const double tangent = 1.5 * local.kn;
  const double stiffest = tangent > 3.5 * local.kt ? tangent : 3.5 * local.kt;
  double limit = 2.0 / std::sqrt(stiffest / meff);
  const double c = damping_coefficient(local, meff);
  if (c * limit > meff) limit = meff / c;
  return limit;
}

}    // namespace ExaDEM

#endif
