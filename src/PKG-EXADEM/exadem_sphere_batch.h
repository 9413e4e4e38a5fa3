/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: sphere contacts evaluated in batches (host loops).

   A contact's force is a long chain of dependent square roots and divisions;
   evaluated one after the other, contacts wait on it. The loops of
   exadem/sphere (and of exadem/sphere/kk on the host) collect the pairs in
   contact instead, BATCH at a time (SphereContactBatch::add: their atoms and
   history), evaluate them with sphere_contact() in a loop the compiler
   vectorizes (evaluate(): the contacts of a batch are independent; it reads
   the atoms' data itself, straight into the vector lanes), and scatter the
   forces, torques and history back themselves.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_SPHERE_BATCH_H
#define LMP_EXADEM_SPHERE_BATCH_H

#include "exadem_sphere_pair.h"
#include "lmptype.h"    // NEIGHMASK

namespace ExaDEM {

// Screening: most neighbor pairs of a granular scene are not in contact, so the
// loops first keep, branch-free, the pairs within reach (overlapping, or closer
// than the largest cohesion distance 'reach') or that interacted at the last step
// (touch[q] != 0), over npairs consecutive pairs of a flat list: pair q is atoms
// atom_i(q) (called once per pair, in order) and jlist[q]; x and radius are flat
// arrays. One loop over pairs, with no per-atom loop whose short, varying trip
// count the branch predictor misses. The kept pairs' indices go to cand, their
// atoms i to cand_i; returns their count.
template <bool COHESION, class AtomI>
inline int screen_sphere_pairs(int npairs, AtomI &&atom_i, const int *jlist, const int *touch,
                               const double *x, const double *radius, double reach, int *cand,
                               int *cand_i)
{
  int n = 0;
  for (int q = 0; q < npairs; q++) {
    const int i = atom_i(q), j = jlist[q];
    const double dx = x[3 * i] - x[3 * j], dy = x[3 * i + 1] - x[3 * j + 1],
                 dz = x[3 * i + 2] - x[3 * j + 2];
    const double radsum = COHESION ? radius[i] + radius[j] + reach : radius[i] + radius[j];
    cand[n] = q;
    cand_i[n] = i;
    // written so that a NaN distance is kept too, and reported by the caller
    n += !(dx * dx + dy * dy + dz * dz >= radsum * radsum) | (touch[q] != 0);
  }
  return n;
}

constexpr int SPHERE_BATCH = 32;

// The per-atom arrays (flat, 3 values per atom for vectors) that a batch reads,
// and the coefficient sets.
struct SphereAtoms {
  const double *x, *v, *omega, *radius, *rmass;
  const int *mask;
  int freeze_bit;    // atoms with it in their mask are frozen (walls of infinite mass)
  const ContactParams *coeffs;
};

template <int NHIST> struct SphereContactBatch {
  static constexpr int B = SPHERE_BATCH;
  int n = 0;
  // in: the pairs' atoms, coefficient sets (index in SphereAtoms::coeffs), and
  // whether each has history from the last step
  int atom_i[B], atom_j[B], param[B], touched[B];
  double hist[NHIST][B];    // in: the last step's; out: this step's
  // out: the forces on i, the torques, energies, and the atoms' separation
  double force[3][B], torque_i[3][B], torque_j[3][B], evdwl[B], del[3][B];

  bool full() const { return n == B; }

  // A pair of atoms i and j in contact (0 < rsq < (radi + radj)^2), with
  // coefficient set coeff: touch, whether it has history from the last step, and
  // h its history (null: zeros). Returns its place in the batch.
  int add(int i, int j, int coeff, bool touch, const double *h)
  {
    const int k = n++;
    atom_i[k] = i;
    atom_j[k] = j;
    param[k] = coeff;
    touched[k] = touch;
    for (int q = 0; q < NHIST; q++) hist[q][k] = h ? h[q] : 0.0;
    return k;
  }

  Vec3 force_of(int k) const { return get3(force, k); }
  Vec3 torque_i_of(int k) const { return get3(torque_i, k); }
  Vec3 torque_j_of(int k) const { return get3(torque_j, k); }
  Vec3 del_of(int k) const { return get3(del, k); }

  // The batch's pairs through sphere_contact(), their atoms' data read from a.
  template <bool ROLLING, bool ENERGY, bool OTHER_LAWS> void evaluate(double dt, const SphereAtoms &a);

 private:
  static Vec3 get3(const double v[3][B], int k) { return {v[0][k], v[1][k], v[2][k]}; }
};

// (internal linkage: each library file that uses it has its own, processor-picked
// copies)
namespace {
template <bool ROLLING, bool ENERGY, bool OTHER_LAWS, int NHIST>
EXADEM_VECTOR_CLONES void evaluate_sphere_batch(SphereContactBatch<NHIST> &b, const SphereAtoms &a,
                                                double dt)
{
  const int n = b.n;
  // (the contacts are independent; their atoms' data are read here, into the
  // lanes, not copied into the batch first; not 'omp simd', whose per-lane copies
  // of the locals would be loads in memory the branches of the law cannot be
  // merged over)
EXADEM_INDEPENDENT_ITERATIONS
  for (int k = 0; k < n; k++) {
    const int i = b.atom_i[k], j = b.atom_j[k];
    const Vec3 del = {a.x[3 * i] - a.x[3 * j], a.x[3 * i + 1] - a.x[3 * j + 1],
                      a.x[3 * i + 2] - a.x[3 * j + 2]};
    const Vec3 dv = {a.v[3 * i] - a.v[3 * j], a.v[3 * i + 1] - a.v[3 * j + 1],
                     a.v[3 * i + 2] - a.v[3 * j + 2]};
    const Vec3 wi = {a.omega[3 * i], a.omega[3 * i + 1], a.omega[3 * i + 2]};
    const Vec3 wj = {a.omega[3 * j], a.omega[3 * j + 1], a.omega[3 * j + 2]};
    const double meff = effective_mass(a.rmass[i], a.rmass[j], a.mask[i] & a.freeze_bit,
                                       a.mask[j] & a.freeze_bit);
    double h[NHIST];
EXADEM_UNROLL_8
    for (int m = 0; m < NHIST; m++) h[m] = b.hist[m][k];
    // (field by field: the fields a scene without rolling never reads stay unread)
    const ContactParams &c = a.coeffs[b.param[k]];
    ContactParams p;
    p.kn = c.kn;
    p.kt = c.kt;
    p.mu = c.mu;
    p.damp_ratio = c.damp_ratio;
    p.gamman = c.gamman;
    p.fc = c.fc;
    p.dncut = c.dncut;
    if (ROLLING) {
      p.kr = c.kr;
      p.mur = c.mur;
    }
    if (OTHER_LAWS) {
      p.law = c.law;
      p.estar = c.estar;
      p.gstar = c.gstar;
      p.tangential_displacement = c.tangential_displacement;
    }
    SpherePairForce out;
    sphere_contact<ROLLING, OTHER_LAWS>(p, del, dot(del, del), a.radius[i], a.radius[j], dv, wi, wj, meff, dt,
                            true, ENERGY, b.touched[k] != 0, h, out);
EXADEM_UNROLL_8
    for (int m = 0; m < NHIST; m++) b.hist[m][k] = h[m];
    b.force[0][k] = out.force.x;
    b.force[1][k] = out.force.y;
    b.force[2][k] = out.force.z;
    b.torque_i[0][k] = out.torque_i.x;
    b.torque_i[1][k] = out.torque_i.y;
    b.torque_i[2][k] = out.torque_i.z;
    b.torque_j[0][k] = out.torque_j.x;
    b.torque_j[1][k] = out.torque_j.y;
    b.torque_j[2][k] = out.torque_j.z;
    b.del[0][k] = del.x;
    b.del[1][k] = del.y;
    b.del[2][k] = del.z;
    if (ENERGY) b.evdwl[k] = out.evdwl;
  }
}
}    // namespace

template <int NHIST>
template <bool ROLLING, bool ENERGY, bool OTHER_LAWS>
inline void SphereContactBatch<NHIST>::evaluate(double dt, const SphereAtoms &a)
{
  evaluate_sphere_batch<ROLLING, ENERGY, OTHER_LAWS, NHIST>(*this, a, dt);
}

}    // namespace ExaDEM

#endif
