/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: one ball against one surface of a wall, with its history.

   The body of the wall fixes' loop, shared by the plain fixes and their Kokkos
   variants: the law of exadem_contact_law.h with infinite mass and radius on
   the wall's side (Hertz-Mindlin: R* is the ball's radius), by the step of
   exadem_contact_record.h (the velocity-Verlet
   corrections of the onset and end of a contact, the setup replay of the last
   step). The wall is any type with the members of the surfaces in
   exadem_wall_surfaces.h.

   History of a contact (at h): the contact record (5 values), the contact flag
   (kept one step after a separation); with rolling resistance the rolling
   moment (3).
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_WALL_CONTACT_H
#define LMP_EXADEM_WALL_CONTACT_H

#include "exadem_sphere_pair.h"

namespace ExaDEM {

constexpr int WALL_FLAG = RECORD_VALUES;                  // (index of the contact flag)
constexpr int WALL_HISTORY = RECORD_VALUES + 1;           // values per contact
constexpr int WALL_HISTORY_ROLLING = RECORD_VALUES + 4;   // with rolling resistance

// What the wall applies to the particle: force and torque (the rolling moment,
// couple, included) at the contact point, and the elastic energy stored.
struct WallContactForce {
  Vec3 force, torque, couple, contact;
  double energy;
};

// Whether a ball at overlap dn with a surface, its contact history at h, interacts
// with it: in reach, or in contact at the last step. Most atoms, most steps, do not;
// the loops ask this before they read anything else of the atom.
EXADEM_INLINE bool wall_in_play(const ContactParams &law, double dn, const double *h)
{
  return dn > interaction_overlap(law) || h[WALL_FLAG] != 0.0;
}

// The ball of radius r centered at ball, at overlap dn with surface s of wall along
// its normal n (wall.overlap()), in play (wall_in_play()), on a particle centered at
// xi with velocity vi, spin wi and mass m. body: the ball sits on a rigid body (a
// polyhedron's vertex), not at its center. OTHER_LAWS: the law may be another than the
// linear one (their branches compiled in; a linear law's wall loop goes without them).
template <bool OTHER_LAWS, class Surface>
EXADEM_FORCE_INLINE void wall_contact(const ContactParams &law, const Surface &wall, int s,
                                     Vec3 ball, double r, double dn, Vec3 n, Vec3 xi, Vec3 vi,
                                     Vec3 wi, double m, double dt, bool update_history,
                                     bool rolling, bool body, double *h, WallContactForce &out)
{
  const bool in_reach = dn > interaction_overlap(law);
  // (Hertz-Mindlin: the wall's radius is infinite, so R* is the ball's)
  if (body) vi = vi + cross(wi, ball - xi);    // the ball's center moves with the body
  const double arm = r - 0.5 * std::fmax(dn, 0.0);    // ball center to contact point, along -n
  out.contact = ball - arm * n;
  const Vec3 dv = vi - wall.velocity_at(out.contact);
  out.torque = out.couple = {0.0, 0.0, 0.0};
  out.energy = 0.0;

  // Positions one step back are the ball at x - v dt and the wall as it was. A
  // setup evaluation (update_history false: the first of a continued run)
  // replays the last step from the history.
  if (dn <= 0.0) {
    // apart: the cohesive attraction if within reach, and the settlement of an
    // overlap that ended during the last drift
    double fc = load_record(h).fdamp;    // setup: the settlement the last step applied
    if (update_history) {
      Vec3 n_prev;
      const double dn_prev = wall.overlap(ball - dt * vi, r, s, true, n_prev);
      ContactRecord rec;
      fc = ending_step<OTHER_LAWS>(law, r, dn_prev, dn, dot(dv, n), m, dt, rec);
      store_record(h, rec);
      if (rolling)
        for (int k = WALL_HISTORY; k < WALL_HISTORY_ROLLING; k++) h[k] = 0.0;
      h[WALL_FLAG] = (dn_prev > 0.0 || in_reach) ? 1.0 : 0.0;
    }
    out.force = (static_normal_force(law, dn) + fc) * n;
    if (body) out.torque = cross(out.contact - xi, out.force);
    if (in_reach) out.energy = elastic_energy(law, dn, {0.0, 0.0, 0.0});
    return;
  }

  double dn_prev = dn;
  if (dn * dn < dot(dv, dv) * dt * dt) {    // may have started during the last drift
    Vec3 n_prev;
    dn_prev = wall.overlap(ball - dt * vi, r, s, true, n_prev);
  }
  const Vec3 vrel = dv - arm * cross(wi, n);
  const bool touched = h[WALL_FLAG] != 0.0;
  ContactRecord rec = load_record(h);
  const ContactForce c = law_contact_step<OTHER_LAWS>(law, r, n, dn, dn_prev, vrel, m, dt,
                                                      update_history, touched, rec);
  if (update_history) {
    store_record(h, rec);
    h[WALL_FLAG] = 1.0;
  }
  const bool replay = !update_history && touched;
  out.force = c.force;
  // (fn n passes through a sphere's center, not through a body's)
  out.torque = cross(out.contact - xi, body ? c.force : c.ft);
  out.energy = law_elastic_energy<OTHER_LAWS>(law, r, dn, c.ft);
  if (rolling) {
    Vec3 couple = {h[WALL_HISTORY], h[WALL_HISTORY + 1], h[WALL_HISTORY + 2]};
    if (!replay) couple = rolling_moment(law, n, wi - wall.omega(), c.fn, r, dt, couple);
    if (update_history) {
      h[WALL_HISTORY] = couple.x;
      h[WALL_HISTORY + 1] = couple.y;
      h[WALL_HISTORY + 2] = couple.z;
    }
    out.couple = couple;
    out.torque = out.torque + couple;
    out.energy += rolling_energy(law, couple);
  }
}

// The reaction on the wall, added to load (force, then torque about ref), and the
// contact's virial vir (about the particle's center xi, as LAMMPS wall fixes).
EXADEM_INLINE void wall_load_and_virial(const WallContactForce &c, Vec3 xi, Vec3 ref,
                                        double load[6], double vir[6])
{
  const Vec3 on_wall = cross(c.contact - ref, -c.force) - c.couple;
  load[0] -= c.force.x;
  load[1] -= c.force.y;
  load[2] -= c.force.z;
  load[3] += on_wall.x;
  load[4] += on_wall.y;
  load[5] += on_wall.z;
  const Vec3 del = xi - c.contact;
  vir[0] = c.force.x * del.x;
  vir[1] = c.force.y * del.y;
  vir[2] = c.force.z * del.z;
  vir[3] = c.force.x * del.y;
  vir[4] = c.force.x * del.z;
  vir[5] = c.force.y * del.z;
}

}    // namespace ExaDEM

#endif
