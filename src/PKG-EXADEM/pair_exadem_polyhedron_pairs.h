/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: pair_style exadem/polyhedron, the pairs of one listed atom

   PairExaDEMPolyhedron::evaluate_atom() finds the feature contacts of atom i
   with each of its listed neighbors and applies the law at each. What it
   changes outside the pair's own history slots goes through a sink: the
   forces and torques, the tallies and counts, the slots a contact opens or
   frees, the pair's chain of slots, the errors. The plain style's sink
   (PairExaDEMPolyhedron::DirectSink) writes at once; the threads of
   exadem/polyhedron/kk each have one that keeps its part for after the loop.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_EXADEM_POLYHEDRON_PAIRS_H
#define LMP_PAIR_EXADEM_POLYHEDRON_PAIRS_H

#include "pair_exadem_polyhedron.h"

#include "atom_vec_polyhedron.h"
#include "exadem_compat_features.h"
#include "exadem_contact_record.h"
#include "fix_exadem_contact_history.h"

#include "atom.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include <algorithm>
#include <cmath>

namespace LAMMPS_NS {
namespace ExaDEMPolyhedronSlots {

  // A history slot per feature contact (the history fix chains a pair's slots): its
  // key, then the contact record of exadem_contact_record.h. The key is negative for
  // a contact that ended at the last step and was settled then (kept one step, for a
  // setup to replay the settlement). The geometry of an ending contact is found
  // again from its key (feature_pair_geometry()), not kept in every slot.
  constexpr int SLOT = 1 + ExaDEM::RECORD_VALUES;

  // key of a feature pair: kind (0..6, see feature_contacts()) and the features of
  // i and j, exact in a double; 0 means none
  inline double slot_key(int kind, int fi, int fj)
  {
    return 1.0 + (double) kind * 1099511627776.0 + (double) fi * 1048576.0 + (double) fj;
  }

  // the feature pair of a key (either sign)
  inline void key_features(double key, int &kind, int &fi, int &fj)
  {
    const long long k = (long long) (std::fabs(key) - 1.0);
    kind = (int) (k >> 40);
    fi = (int) ((k >> 20) & 0xFFFFF);
    fj = (int) (k & 0xFFFFF);
  }

  inline int count_class(int kind)
  {
    static const int cls[7] = {0, 1, 2, 3, 0, 1, 2};
    return cls[kind];
  }

  // A feature contact of a law other than the linear one, out of the loop's body: the
  // linear law's scenes keep the loop they had before the other laws.
  __attribute__((noinline)) inline ExaDEM::ContactForce
  other_law_step(const ExaDEM::ContactParams &p, double reff, const ExaDEM::FeatureContact &c,
                 double dn_prev, ExaDEM::Vec3 vrel, double meff, double dt, bool update_history,
                 bool had, ExaDEM::ContactRecord &rec)
  {
    return ExaDEM::law_contact_step<true>(p, reff, c.n, c.dn, dn_prev, vrel, meff, dt,
                                          update_history, had, rec);
  }

}    // namespace ExaDEMPolyhedronSlots

template <class Sink>
void PairExaDEMPolyhedron::evaluate_atom(int ii, PairScratch &scratch, Sink &sink)
{
  using namespace ExaDEMPolyhedronSlots;
  using ExaDEM::ContactParams;
  using ExaDEM::FeatureContact;
  using ExaDEM::Vec3;

  const bool update_history = !update->setupflag;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double reach = max_cohesion_distance;
  std::vector<Found> &found = scratch.found;
  std::vector<int> &kept = scratch.kept;    // the slots of one pair's contacts after this step
  FixExaDEMContactHistory *store = fix_history;

  const int i = list->ilist[ii];
  const int *jlist = list->firstneigh[i];
  int *touch = fix_history->firstflag[i];    // 0, or 1 + the pair's first slot
  const Vec3 xi = {x[i][0], x[i][1], x[i][2]};
  if (list->numneigh[i] == 0) return;
  const ExaDEM::BodyView bi = view(i);

  for (int jj = 0; jj < list->numneigh[i]; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    const Vec3 xj = {x[j][0], x[j][1], x[j][2]};
    const Vec3 del = xi - xj;
    const double radsum = radius[i] + radius[j] + reach;
    const int first = touch[jj] - 1;    // the pair's slots: a chain from here
    const bool near = dot(del, del) < radsum * radsum;    // bounding spheres overlap
    if (!near && first < 0) continue;
    const ContactParams &p = params(type[i], type[j]);
    // Hertz-Mindlin: each feature contact's effective radius from the two Minkowski radii
    const bool hertz = p.law == ExaDEM::LAW_HERTZ;
    const double bj_radius = hertz ? view(j).radius : 0.0;
    found.clear();
    double rounding = 1.0;    // (the two Minkowski radii: what an overlap is measured by)
    if (near) {
      if (!(dot(del, del) > 0.0)) {
        sink.coincident(atom->tag[i], atom->tag[j]);
        continue;
      }
      // cores in each other beyond their inner balls: features miss such contacts
      const double inner = core_inradius[type[i]] * avec->scale[i] + core_inradius[type[j]] * avec->scale[j];
      if (dot(del, del) < inner * inner) sink.deep_contact();

      // With cohesion, features attract out to a gap dncut: they are looked for with
      // both radii grown by dncut/2 (the contact point, mid-overlap, is unchanged)
      const double grow = -0.5 * ExaDEM::interaction_overlap(p);
      ExaDEM::BodyView vi_grown = bi, vj_grown = view(j);
      vi_grown.radius += grow;
      vi_grown.bound += grow;
      vj_grown.radius += grow;
      vj_grown.bound += grow;
      rounding = bi.radius + vj_grown.radius - grow;
      const auto add = [&](int kind, int fi, int fj, FeatureContact c) {
        c.dn -= 2.0 * grow;
        found.push_back({kind, fi, fj, c});
      };
      int ncand = -1;
      const ExaDEM::FeatureCandidate *cand = listed_types[type[i] * (atom->ntypes + 1) + type[j]] ?
          cache.of_pair(cache.first_pair(ii) + jj, i, j, del, [&](auto out) {
            return ExaDEM::feature_candidates(vi_grown, vj_grown, margin, out);
          }, ncand, scratch.candidates) : nullptr;
      if (exadem_features)
        ExaDEM::compat_feature_contacts(vi_grown, vj_grown, add);
      else if (ncand >= 0)
        ExaDEM::candidate_contacts(vi_grown, vj_grown, cand, ncand, add);
      else
        ExaDEM::feature_contacts(vi_grown, vj_grown, add);
    }
    if (found.empty() && first < 0) continue;

    // damping per_pair: each of the n contacts in overlap takes m_eff / n
    int in_overlap = 0;
    if (p.damping_per_pair)
      for (const Found &fc : found) in_overlap += fc.c.dn > 0.0;
    const double meff_pair = ExaDEM::effective_mass(rmass[i], rmass[j], mask[i] & freeze_group_bit,
                                                    mask[j] & freeze_group_bit);
    const double meff = ExaDEM::contact_mass(p, meff_pair, in_overlap);
    const Vec3 vi = {v[i][0], v[i][1], v[i][2]}, vj = {v[j][0], v[j][1], v[j][2]};
    const Vec3 wi = {omega[i][0], omega[i][1], omega[i][2]};
    const Vec3 wj = {omega[j][0], omega[j][1], omega[j][2]};
    kept.clear();    // the slots of contacts in overlap now (then those kept one step more)
    Vec3 fij = {0.0, 0.0, 0.0}, ti = {0.0, 0.0, 0.0}, tj = {0.0, 0.0, 0.0};
    double evdwl = 0.0;
    const auto apply = [&](const Vec3 &arm_i, const Vec3 &arm_j, const Vec3 &force) {
      fij = fij + force;
      ti = ti + cross(arm_i, force);
      tj = tj - cross(arm_j, force);
    };

    bool touching = false;    // (one pair of bodies in contact, however many feature pairs)
    for (const Found &fc : found) {
      const FeatureContact &c = fc.c;
      if (c.dn <= 0.0) {
        // apart, within the cohesion distance: the attraction alone, no history
        apply(c.point - xi, c.point - xj, ExaDEM::static_normal_force(p, c.dn) * c.n);
        if (eflag_either) evdwl += ExaDEM::elastic_energy(p, c.dn, {0.0, 0.0, 0.0});
        continue;
      }
      // this feature pair's slot, if it has one; in overlap at the last step if its
      // key is positive (else it ended and was settled: this is a new onset)
      const double key = slot_key(fc.kind, fc.fi, fc.fj);
      int slot = first;
      while (slot >= 0 && std::fabs(store->slot_values(slot)[0]) != key) slot = store->next_slot(slot);
      double fresh[SLOT] = {};
      double *h = slot >= 0 ? store->slot_values(slot) : fresh;
      const bool had = h[0] > 0.0;

      const Vec3 arm_i = c.point - xi, arm_j = c.point - xj;
      const Vec3 vrel = ExaDEM::contact_velocity(vi, wi, arm_i, vj, wj, arm_j);
      // one step back the overlap was smaller by the approach of the last drift
      const double dn_prev = had ? c.dn : c.dn + dot(vrel, c.n) * dt;
      ExaDEM::ContactRecord rec = ExaDEM::load_record(h + 1);
      const double reff = hertz ? ExaDEM::feature_contact_radius(fc.kind, bi.radius, bj_radius) : 0.0;
      const ExaDEM::ContactForce cf =
          p.law == ExaDEM::LAW_HOOKE
          ? ExaDEM::contact_step(p, c.n, c.dn, dn_prev, vrel, meff, dt, update_history, had, rec)
          : other_law_step(p, reff, c, dn_prev, vrel, meff, dt, update_history, had, rec);
      if (update_history) {
        if (slot < 0) h = sink.open_slot(slot);    // (the sink's slot: a new one, or one for later)
        h[0] = key;
        ExaDEM::store_record(h + 1, rec);
      }
      if (slot != -1) kept.push_back(slot);
      apply(arm_i, arm_j, cf.force);
      if (eflag_either) evdwl += ExaDEM::law_elastic_energy<true>(p, reff, c.dn, cf.ft);
      if (i < nlocal) {
        sink.count(count_class(fc.kind), (newton_pair || j < nlocal) ? 1.0 : 0.5);
        sink.overlap(c.dn / rounding);
      }
      touching = true;
    }
    if (touching && i < nlocal) sink.count(4, (newton_pair || j < nlocal) ? 1.0 : 0.5);

    // The pair's contacts of the last step not in overlap now. One that ended during
    // the last drift owes the settlement of its dashpot (separation_step, with the
    // mass share of the last step's contacts), applied where its feature pair is now
    // (so that the pair's angular momentum is kept), and is kept one step more,
    // its key negative, for a setup to replay; one settled at the last step is let
    // go. (A contact that changed kind, a vertex sliding off a face, goes on under
    // another key.)
    const size_t matched = kept.size();
    size_t chained = 0;    // (most pairs: every slot matched, nothing ended)
    for (int s = first; s >= 0; s = store->next_slot(s)) chained++;
    if (chained > matched) {
      int in_overlap_last = 0;
      if (p.damping_per_pair)
        for (int s = first; s >= 0; s = store->next_slot(s))
          in_overlap_last += store->slot_values(s)[0] > 0.0;
      const double meff_last = ExaDEM::contact_mass(p, meff_pair, in_overlap_last);
      const ExaDEM::BodyView bj = view(j);
      for (int s = first; s >= 0; s = store->next_slot(s)) {
        if (std::find(kept.begin(), kept.begin() + matched, s) != kept.begin() + matched) continue;
        double *h = store->slot_values(s);
        // (stepping: only contacts in overlap at the last step; at a setup only those
        // settled at the last step)
        if ((h[0] > 0.0) != update_history) continue;
        int kind, fi, fj;
        key_features(h[0], kind, fi, fj);
        const FeatureContact g = ExaDEM::feature_pair_geometry(bi, bj, kind, fi, fj);
        if (!g.contact) continue;
        const Vec3 arm_i = g.point - xi, arm_j = g.point - xj;
        ExaDEM::ContactRecord rec = ExaDEM::load_record(h + 1);
        double settle = rec.fdamp;    // (setup: what the last step applied)
        if (update_history) {
          const double vn_half = dot(ExaDEM::contact_velocity(vi, wi, arm_i, vj, wj, arm_j), g.n);
          const double dn_last = g.dn + vn_half * dt;    // before this drift
          if (!(g.dn < 0.0)) continue;
          const double reff = hertz ? ExaDEM::feature_contact_radius(kind, bi.radius, bj.radius) : 0.0;
          settle = ExaDEM::ending_step<true>(p, reff, dn_last, g.dn, vn_half, meff_last, dt, rec);
          if (settle == 0.0) continue;
          ExaDEM::store_record(h + 1, rec);
          h[0] = -h[0];
          kept.push_back(s);
        }
        apply(arm_i, arm_j, settle * g.n);
      }
    }

    // the pair's chain becomes the slots kept; those of contacts that ended are freed
    if (update_history) {
      if ((int) kept.size() > max_contacts) {
        sink.too_many_contacts(atom->tag[i], atom->tag[j], (int) kept.size());
        continue;
      }
      sink.relink(touch[jj], first, kept);
    }

    sink.add(i, j, newton_pair || j < nlocal, fij, ti, tj);
    if (evflag) sink.tally(i, j, evdwl, fij, del);
  }
}

// The sink of the plain style: everything at once.
struct PairExaDEMPolyhedron::DirectSink {
  PairExaDEMPolyhedron *pair;
  FixExaDEMContactHistory *store;
  double **f, **torque;

  double *open_slot(int &slot)    // (open_slot may move the pool: h is taken after it)
  {
    slot = store->open_slot();
    return store->slot_values(slot);
  }
  void relink(int &touch, int first, const std::vector<int> &kept)
  {
    for (int s = first; s >= 0;) {
      const int after = store->next_slot(s);
      if (std::find(kept.begin(), kept.end(), s) == kept.end()) store->close_slot(s);
      s = after;
    }
    for (size_t k = 0; k < kept.size(); k++)
      store->next_slot(kept[k]) = k + 1 < kept.size() ? kept[k + 1] : -1;
    touch = kept.empty() ? 0 : kept[0] + 1;
  }
  void add(int i, int j, bool to_j, ExaDEM::Vec3 fij, ExaDEM::Vec3 ti, ExaDEM::Vec3 tj)
  {
    f[i][0] += fij.x;
    f[i][1] += fij.y;
    f[i][2] += fij.z;
    torque[i][0] += ti.x;
    torque[i][1] += ti.y;
    torque[i][2] += ti.z;
    if (!to_j) return;
    f[j][0] -= fij.x;
    f[j][1] -= fij.y;
    f[j][2] -= fij.z;
    torque[j][0] += tj.x;
    torque[j][1] += tj.y;
    torque[j][2] += tj.z;
  }
  void tally(int i, int j, double evdwl, ExaDEM::Vec3 fij, ExaDEM::Vec3 del)
  {
    pair->ev_tally_xyz(i, j, pair->atom->nlocal, pair->force->newton_pair, evdwl, 0.0, fij.x, fij.y,
                       fij.z, del.x, del.y, del.z);
  }
  void count(int cls, double w) { pair->local_counts[cls] += w; }
  void overlap(double fraction) { pair->local_counts[5] = std::max(pair->local_counts[5], fraction); }
  void deep_contact() { pair->deep_contacts++; }
  void coincident(tagint i, tagint j) { pair->coincident_error(i, j); }
  void too_many_contacts(tagint i, tagint j, int n) { pair->too_many_error(i, j, n); }
};

}    // namespace LAMMPS_NS

#endif
