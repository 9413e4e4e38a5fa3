/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: one neighbor pair of spheres, with its contact history.

   The body of pair_style exadem/sphere's loop, shared by the plain style and
   exadem/sphere/kk, so both update the same history and apply the same forces:
   whether the pair interacts, the velocity-Verlet corrections of the onset and
   end of a contact, the setup replay of the last step, and the law of
   exadem_contact_law.h, by the step of exadem_contact_record.h.

   History of a contact (nhist values at hist): the contact record of
   exadem_contact_record.h (5 values), then with rolling resistance the rolling
   moment on i (3 values).
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_SPHERE_PAIR_H
#define LMP_EXADEM_SPHERE_PAIR_H

#include "exadem_contact_record.h"


namespace ExaDEM {

constexpr int SPHERE_HISTORY = RECORD_VALUES;              // values per contact
constexpr int SPHERE_HISTORY_ROLLING = RECORD_VALUES + 3;  // with rolling resistance

// A sphere pair's history seen from the other atom: value k times this sign (the
// record's rule, and the rolling moment reverses).
EXADEM_INLINE double sphere_history_mirror_sign(int k)
{
  return k < RECORD_VALUES ? record_mirror_sign(k) : -1.0;
}

// What one pair applies: force on i (j gets its opposite), torques on i and j.
struct SpherePairForce {
  Vec3 force, torque_i, torque_j;
  double evdwl;
};

enum SpherePairOutcome { PAIR_APART = 0, PAIR_FORCE = 1, PAIR_BAD_DISTANCE = -1 };

// The history of a pair apart: the record that separation_step() left, no moment.
template <bool ROLLING> EXADEM_FORCE_INLINE void clear_history(double *hist, const ContactRecord &rec)
{
  store_record(hist, rec);
  if (ROLLING)
    for (int m = RECORD_VALUES; m < SPHERE_HISTORY_ROLLING; m++) hist[m] = 0.0;
}

// A pair in contact, 0 < rsq < (radi + radj)^2 (rsq = |del|^2): the rest of
// sphere_pair() below, which calls it, and the batches of exadem/sphere's loop.
// touch: whether the pair has history (hist) from the last step. The caller
// raises the pair's flag when update_history is set. OTHER_LAWS: the scene has
// coefficient sets of other laws than the linear one (p.law says this pair's).
template <bool ROLLING, bool OTHER_LAWS = false>
EXADEM_FORCE_INLINE void sphere_contact(const ContactParams &p, Vec3 del, double rsq, double radi,
                                       double radj, Vec3 dv, Vec3 wi, Vec3 wj, double meff,
                                       double dt, bool update_history, bool energy, bool touch,
                                       double *hist, SpherePairForce &out)
{
  const double radsum = radi + radj;
  const double r = std::sqrt(rsq);
  const Vec3 n = (1.0 / r) * del;
  const double dn = radsum - r;

  // One step back the overlap differs by at most |dv| dt: look only when it may
  // have been open then (only its sign matters).
  double dn_prev = dn;
  if (dn * dn < dot(dv, dv) * dt * dt) {
    const Vec3 del_prev = del - dt * dv;
    dn_prev = radsum - std::sqrt(dot(del_prev, del_prev));
  }

  // Contact point at the middle of the overlap: lever arms along -n (i) and +n (j).
  const double arm_i = radi - 0.5 * dn;
  const double arm_j = radj - 0.5 * dn;
  const Vec3 vrel = dv - cross(arm_i * wi + arm_j * wj, n);

  const double reff = radi * radj / radsum;
  ContactRecord rec = load_record(hist);
  const ContactForce c = law_contact_step<OTHER_LAWS>(p, reff, n, dn, dn_prev, vrel, meff, dt,
                                                      update_history, touch, rec);
  if (update_history) store_record(hist, rec);
  const bool replay = !update_history && touch;

  Vec3 mroll = {0.0, 0.0, 0.0};    // rolling moment on i
  if (ROLLING && p.kr > 0.0) {
    double *moment = hist + RECORD_VALUES;
    mroll = {moment[0], moment[1], moment[2]};
    if (!replay) mroll = rolling_moment(p, n, wi - wj, c.fn, reff, dt, mroll);
    if (update_history) {
      moment[0] = mroll.x;
      moment[1] = mroll.y;
      moment[2] = mroll.z;
    }
  }

  // torque = arm x ft with arm = -arm_i n on i and +arm_j n on j (force -ft)
  const Vec3 nxft = cross(n, c.ft);
  out.force = c.force;
  out.torque_i = ROLLING ? mroll - arm_i * nxft : -arm_i * nxft;
  out.torque_j = ROLLING ? -(arm_j * nxft + mroll) : -(arm_j * nxft);
  out.evdwl = 0.0;
  if (energy) {
    out.evdwl = law_elastic_energy<OTHER_LAWS>(p, reff, dn, c.ft);
    if (ROLLING) out.evdwl += rolling_energy(p, mroll);
  }
}

// Pair i-j at del = x_i - x_j with radii radi, radj, relative velocity dv = v_i - v_j,
// spins wi, wj. touch: the pair's flag (kept in contact or one step after it);
// hist: its history. update_history is false for a setup evaluation, which
// replays the last step from the history. Returns PAIR_FORCE with out filled,
// PAIR_APART (nothing to apply) or PAIR_BAD_DISTANCE (coincident or NaN positions).
template <bool COHESION, bool ROLLING, bool OTHER_LAWS = false>
EXADEM_FORCE_INLINE int sphere_pair(const ContactParams &p, Vec3 del, double radi, double radj, Vec3 dv,
                              Vec3 wi, Vec3 wj, double meff, double dt, bool update_history,
                              bool energy, int &touch, double *hist, SpherePairForce &out)
{
  const double rsq = dot(del, del);
  const double radsum = radi + radj;
  const double range = COHESION ? radsum - interaction_overlap(p) : radsum;
  out.torque_i = out.torque_j = {0.0, 0.0, 0.0};
  out.evdwl = 0.0;

  // Positions one step back are x - v dt (the drift of the step), which tells
  // whether a contact started or ended during that drift. A setup evaluation
  // (the first of a run continued by 'run' or read_restart) replays the last
  // step from the history instead: its velocities are not half a step back.
  if (rsq >= range * range) {
    if (!touch) return PAIR_APART;
    double fc = load_record(hist).fdamp;    // setup: the settlement the last step applied
    if (update_history) {
      const Vec3 del_prev = del - dt * dv;
      const double dn_prev = radsum - std::sqrt(dot(del_prev, del_prev));
      const double r = std::sqrt(rsq);
      ContactRecord rec;
      fc = ending_step<OTHER_LAWS>(p, radi * radj / radsum, dn_prev, radsum - r, dot(dv, (1.0 / r) * del),
                              meff, dt, rec);
      clear_history<ROLLING>(hist, rec);
      // the flag stays up one step after a separation, for a setup to replay it
      touch = dn_prev > 0.0;
    }
    if (fc == 0.0) return PAIR_APART;
    out.force = (fc / std::sqrt(rsq)) * del;
    return PAIR_FORCE;
  }

  if (!(rsq > 0.0)) return PAIR_BAD_DISTANCE;    // also true for a NaN distance

  if (COHESION && rsq >= radsum * radsum) {
    // apart, within the cohesion distance: the attraction, and the settlement
    // of an overlap that ended during the last drift
    const double r = std::sqrt(rsq);
    const Vec3 n = (1.0 / r) * del;
    const double dn = radsum - r;
    double fsettle = load_record(hist).fdamp;
    if (update_history) {
      const Vec3 del_prev = del - dt * dv;
      const double dn_prev = radsum - std::sqrt(dot(del_prev, del_prev));
      ContactRecord rec;
      fsettle = ending_step<OTHER_LAWS>(p, radi * radj / radsum, dn_prev, dn, dot(dv, n), meff, dt, rec);
      clear_history<ROLLING>(hist, rec);
      touch = 1;
    }
    if (energy) out.evdwl = elastic_energy(p, dn, {0.0, 0.0, 0.0});
    out.force = (static_normal_force(p, dn) + fsettle) * n;
    return PAIR_FORCE;
  }

  sphere_contact<ROLLING, OTHER_LAWS>(p, del, rsq, radi, radj, dv, wi, wj, meff, dt, update_history,
                                 energy, touch != 0, hist, out);
  if (update_history) touch = 1;
  return PAIR_FORCE;
}

}    // namespace ExaDEM

#endif
