/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: the history of one contact, by name, and the step around the
   law that sphere pairs, wall contacts and feature contacts all take with it.

   Every contact keeps the same record: the tangential spring force on i, the
   normal velocity of the last drift (the next step extrapolates from it), and
   the dashpot force of the last step, or the settlement of a contact that just
   ended, which the setup of a continued run replays. Where it sits among each
   style's values per contact:
     sphere pair      record (5), then with rolling resistance the moment on i (3)
     wall contact     record (5), contact flag, with rolling the moment (3)
     feature contact  feature-pair key, record (5)
   Seen from the other atom (history transfer) the spring force and the rolling
   moment reverse; the velocity and the dashpot force do not.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_CONTACT_RECORD_H
#define LMP_EXADEM_CONTACT_RECORD_H

#include "exadem_compat_law.h"
#include "exadem_contact_law.h"
#include "exadem_hertz_law.h"

namespace ExaDEM {

struct ContactRecord {
  Vec3 ft;           // tangential spring force on i
  double vn_half;    // normal velocity of the last drift
  double fdamp;      // dashpot force of the last step, or the settlement of an ending
};
constexpr int RECORD_VALUES = 5;

EXADEM_INLINE ContactRecord load_record(const double *h)
{
  return {{h[0], h[1], h[2]}, h[3], h[4]};
}

EXADEM_INLINE void store_record(double *h, const ContactRecord &r)
{
  h[0] = r.ft.x;
  h[1] = r.ft.y;
  h[2] = r.ft.z;
  h[3] = r.vn_half;
  h[4] = r.fdamp;
}

// The record as the other atom of the pair sees it: value k times its mirror sign
// (the spring force reverses; the velocity and the dashpot force do not).
EXADEM_INLINE double record_mirror_sign(int k)
{
  return k < 3 ? -1.0 : 1.0;
}

EXADEM_INLINE void mirror_record(const double *source, double *target)
{
  for (int k = 0; k < RECORD_VALUES; k++) target[k] = record_mirror_sign(k) * source[k];
}

// The record after a contact force c (stepping), or c replaced by the last step's
// force from the record (at a setup).
EXADEM_INLINE void record_step(const ContactParams &p, Vec3 n, double dn, bool update_history,
                               bool had, ContactRecord &rec, ContactForce &c)
{
  if (update_history) {
    rec = {c.ft, c.vn_half, c.fn - static_normal_force(p, dn)};
  } else if (had) {
    c.fn = static_normal_force(p, dn) + rec.fdamp;
    c.ft = rec.ft;
    c.force = c.fn * n + c.ft;
  }
}

// A contact in overlap (dn > 0) at this step, along n, with relative velocity vrel
// (half a step behind) and overlap dn_prev one step back (<= 0 at its first step).
// had: it has a record from the last step (else it overlapped from the start and
// has no last velocity). Stepping (update_history): the law with the
// velocity-Verlet corrections of its onset, the record updated. At a setup: the
// last step replayed from the record (the velocities are not half a step back).
EXADEM_INLINE ContactForce contact_step(const ContactParams &p, Vec3 n, double dn, double dn_prev,
                                        Vec3 vrel, double meff, double dt, bool update_history,
                                        bool had, ContactRecord &rec)
{
  const double vn_half_last = had ? rec.vn_half : dot(vrel, n);
  ContactForce c = contact_force(p, n, dn, dn_prev, vrel, vn_half_last, meff, dt, rec.ft);
  record_step(p, n, dn, update_history, had, rec, c);
  return c;
}

// A contact apart now (overlap dn <= 0) that had a record, stepping: the normal force
// that settles the dashpot impulse owed when it ended during the last drift (overlap
// dn_prev > 0 one step back; 0 otherwise), kept in the cleared record for a setup to
// replay (at a setup the caller applies rec.fdamp instead).
EXADEM_INLINE double separation_step(const ContactParams &p, double dn_prev, double dn,
                                     double vn_half, double meff, double dt, ContactRecord &rec)
{
  const double f = dn_prev > 0.0 ? separation_force(p, dn_prev, dn, vn_half, meff, dt) : 0.0;
  rec = {{0.0, 0.0, 0.0}, 0.0, f};
  return f;
}

// Hertz-Mindlin (law.law == LAW_HERTZ): contact_step() with the linear law at this
// overlap for a contact of effective radius reff, the kept tangential spring first
// brought to this overlap's stiffness (exadem_hertz_law.h).
EXADEM_INLINE ContactForce hertz_contact_step(const ContactParams &law, double reff, Vec3 n,
                                              double dn, double dn_prev, Vec3 vrel, double meff,
                                              double dt, bool update_history, bool had,
                                              ContactRecord &rec)
{
  if (update_history && had) rec.ft = hertz_kept_tangential(law, rec.ft, dn, dot(vrel, n), dt);
  return contact_step(hertz_at_overlap(law, reff, dn), n, dn, dn_prev, vrel, meff, dt,
                      update_history, had, rec);
}

// separation_step() of a Hertz-Mindlin contact: its dashpot as it was at the last
// overlap dn_prev.
EXADEM_INLINE double hertz_separation_step(const ContactParams &law, double reff, double dn_prev,
                                           double dn, double vn_half, double meff, double dt,
                                           ContactRecord &rec)
{
  const ContactParams last = dn_prev > 0.0 ? hertz_at_overlap(law, reff, dn_prev) : law;
  return separation_step(last, dn_prev, dn, vn_half, meff, dt, rec);
}

// contact_step() of a contact of any law, of effective radius reff (Hertz-Mindlin's).
// OTHER_LAWS: the scene has coefficient sets of a law other than the linear one
// (without, only the linear law's code is compiled in).
template <bool OTHER_LAWS>
EXADEM_INLINE ContactForce law_contact_step(const ContactParams &law, double reff, Vec3 n,
                                            double dn, double dn_prev, Vec3 vrel, double meff,
                                            double dt, bool update_history, bool had,
                                            ContactRecord &rec)
{
  if (OTHER_LAWS && law.law == LAW_HERTZ)
    return hertz_contact_step(law, reff, n, dn, dn_prev, vrel, meff, dt, update_history, had, rec);
  if (OTHER_LAWS && law.law == LAW_EXADEM) {
    ContactForce c = compat_contact_force(law, n, dn, vrel, meff, dt, rec.ft);
    record_step(law, n, dn, update_history, had, rec, c);
    return c;
  }
  return contact_step(law, n, dn, dn_prev, vrel, meff, dt, update_history, had, rec);
}

// separation_step() of a contact of any law (ExaDEM's settles nothing).
template <bool OTHER_LAWS>
EXADEM_INLINE double ending_step(const ContactParams &law, double reff, double dn_prev, double dn,
                                 double vn_half, double meff, double dt, ContactRecord &rec)
{
  if (OTHER_LAWS && law.law == LAW_HERTZ)
    return hertz_separation_step(law, reff, dn_prev, dn, vn_half, meff, dt, rec);
  if (OTHER_LAWS && law.law == LAW_EXADEM) {
    rec = {{0.0, 0.0, 0.0}, 0.0, 0.0};
    return 0.0;
  }
  return separation_step(law, dn_prev, dn, vn_half, meff, dt, rec);
}

// elastic_energy() of a Hertz-Mindlin contact: the normal part is 2/5 kn dn^2 (the
// integral of 4/3 E* sqrt(R*) dn^(3/2)), not the linear spring's 1/2 kn dn^2.
EXADEM_INLINE double hertz_elastic_energy(const ContactParams &law, double reff, double dn, Vec3 ft)
{
  if (!(dn > 0.0)) return elastic_energy(law, dn, ft);
  const ContactParams p = hertz_at_overlap(law, reff, dn);
  return elastic_energy(p, dn, ft) - 0.1 * p.kn * dn * dn;
}

// elastic_energy() of a contact of any law.
template <bool OTHER_LAWS>
EXADEM_INLINE double law_elastic_energy(const ContactParams &law, double reff, double dn, Vec3 ft)
{
  if (OTHER_LAWS && law.law == LAW_HERTZ) return hertz_elastic_energy(law, reff, dn, ft);
  return elastic_energy(law, dn, ft);
}

}    // namespace ExaDEM

#endif
