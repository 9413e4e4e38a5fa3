/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM: sphere contacts evaluated in batches (host loops).

   A contact's force is a long chain of dependent square roots and divisions;
   evaluated one after the other, contacts wait on it. The loops of
   exadem/sphere (and of exadem/sphere/kk on the host) gather the pairs in
   contact instead, BATCH at a time, into arrays of one value per pair
   (SphereContactBatch::add), evaluate them with sphere_contact() in a loop the
   compiler vectorizes (evaluate(): the contacts of a batch are independent),
   and scatter the forces, torques and history back themselves.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_SPHERE_BATCH_H
#define LMP_EXADEM_SPHERE_BATCH_H

#include "exadem_sphere_pair.h"
#include "lmptype.h"    // NEIGHMASK

namespace ExaDEM {

// Neighbor screening: most neighbor pairs of a granular scene are not in contact,
// so the loops first keep, branch-free, the neighbors jj of atom i (jlist, jnum;
// touch[jj] its flags; x and radius flat arrays) within reach (overlapping, or
// closer than the largest cohesion distance 'reach') or that interacted at the
// previous step (touch[jj] != 0). Returns their count; their indices go to cand.
template <bool COHESION>
inline int screen_sphere_neighbors(const int *jlist, int jnum, const int *touch, const double *x,
                                   const double *radius, const double *xi, double radi,
                                   double reach, int *cand)
{
  int n = 0;
  for (int jj = 0; jj < jnum; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    const double dx = xi[0] - x[3 * j], dy = xi[1] - x[3 * j + 1], dz = xi[2] - x[3 * j + 2];
    const double radsum = COHESION ? radi + radius[j] + reach : radi + radius[j];
    cand[n] = jj;
    // written so that a NaN distance is kept too, and reported by the caller
    n += !(dx * dx + dy * dy + dz * dz >= radsum * radsum) | (touch[jj] != 0);
  }
  return n;
}

// The same over npairs consecutive pairs of a flat list (see
// FixExaDEMContactHistory::flat_pairs): pair q is atoms ilist[ii] and jlist[q],
// ii advanced by step[q] first, with flags touch[q]; one loop over pairs, with
// no per-atom loop whose short, varying trip count the branch predictor misses.
// The kept pairs' indices go to cand, their atoms i to cand_i; ii is left at the
// last pair's.
template <bool COHESION>
inline int screen_sphere_pairs(const unsigned char *step, const int *jlist, const int *touch,
                               int npairs, const int *ilist, int &ii, const double *x,
                               const double *radius, double reach, int *cand, int *cand_i)
{
  int n = 0, at = ii;
  for (int q = 0; q < npairs; q++) {
    at += step[q];
    const int i = ilist[at], j = jlist[q];
    const double dx = x[3 * i] - x[3 * j], dy = x[3 * i + 1] - x[3 * j + 1],
                 dz = x[3 * i + 2] - x[3 * j + 2];
    const double radsum = COHESION ? radius[i] + radius[j] + reach : radius[i] + radius[j];
    cand[n] = q;
    cand_i[n] = i;
    n += !(dx * dx + dy * dy + dz * dz >= radsum * radsum) | (touch[q] != 0);
  }
  ii = at;
  return n;
}

constexpr int SPHERE_BATCH = 64;

template <int NHIST> struct SphereContactBatch {
  static constexpr int B = SPHERE_BATCH;
  int n = 0;
  int touched[B];    // whether the pair has history from the last step
  // the coefficients, one array per field (vector loads; a table lookup per
  // contact would not vectorize)
  double kn[B], kt[B], mu[B], damp_ratio[B], gamman[B], fc[B], dncut[B], kr[B], mur[B];
  double del[3][B], dv[3][B], wi[3][B], wj[3][B];
  double rsq[B], radi[B], radj[B];
  double mass_i[B], mass_j[B];    // a frozen atom's negated (effective_mass() in evaluate())
  double hist[NHIST][B];    // in: the last step's; out: this step's
  double force[3][B], torque_i[3][B], torque_j[3][B], evdwl[B];

  bool full() const { return n == B; }

  // A pair in contact (0 < rsq < (radi + radj)^2), as sphere_contact() takes it
  // but for the masses of the two atoms (and whether each is frozen) in place of
  // the effective mass, whose division is done with the batch's: touch, whether it
  // has history from the last step, and h its history (null: zeros). Returns its
  // place in the batch.
  int add(const ContactParams &p, Vec3 d, double r2, double ri, double rj, Vec3 dvel, Vec3 spin_i,
          Vec3 spin_j, double mi, double mj, bool frozen_i, bool frozen_j, bool touch,
          const double *h)
  {
    const int k = n++;
    kn[k] = p.kn;
    kt[k] = p.kt;
    mu[k] = p.mu;
    damp_ratio[k] = p.damp_ratio;
    gamman[k] = p.gamman;
    fc[k] = p.fc;
    dncut[k] = p.dncut;
    kr[k] = p.kr;
    mur[k] = p.mur;
    set3(del, k, d);
    set3(dv, k, dvel);
    set3(wi, k, spin_i);
    set3(wj, k, spin_j);
    rsq[k] = r2;
    radi[k] = ri;
    radj[k] = rj;
    mass_i[k] = frozen_i ? -mi : mi;
    mass_j[k] = frozen_j ? -mj : mj;
    touched[k] = touch;
    for (int q = 0; q < NHIST; q++) hist[q][k] = h ? h[q] : 0.0;
    return k;
  }

  Vec3 force_of(int k) const { return get3(force, k); }
  Vec3 torque_i_of(int k) const { return get3(torque_i, k); }
  Vec3 torque_j_of(int k) const { return get3(torque_j, k); }
  Vec3 del_of(int k) const { return get3(del, k); }

  template <bool ROLLING, bool ENERGY> void evaluate(double dt);

 private:
  static void set3(double a[3][B], int k, Vec3 v)
  {
    a[0][k] = v.x;
    a[1][k] = v.y;
    a[2][k] = v.z;
  }
  static Vec3 get3(const double a[3][B], int k) { return {a[0][k], a[1][k], a[2][k]}; }
};

// (internal linkage: each library file that uses it has its own, processor-picked
// copies)
namespace {
template <bool ROLLING, bool ENERGY, int NHIST>
EXADEM_VECTOR_CLONES void evaluate_sphere_batch(SphereContactBatch<NHIST> &b, double dt)
{
  const int n = b.n;
  // (the contacts are independent; not 'omp simd', whose per-lane copies of the
  // locals would be loads in memory the branches of the law cannot be merged over)
#pragma GCC ivdep
  for (int k = 0; k < n; k++) {
    double h[NHIST];
#pragma GCC unroll 8
    for (int m = 0; m < NHIST; m++) h[m] = b.hist[m][k];
    ContactParams p;
    p.kn = b.kn[k];
    p.kt = b.kt[k];
    p.mu = b.mu[k];
    p.damp_ratio = b.damp_ratio[k];
    p.gamman = b.gamman[k];
    p.fc = b.fc[k];
    p.dncut = b.dncut[k];
    if (ROLLING) {
      p.kr = b.kr[k];
      p.mur = b.mur[k];
    }
    const double mi = b.mass_i[k], mj = b.mass_j[k];
    const double meff = effective_mass(std::fabs(mi), std::fabs(mj), mi < 0.0, mj < 0.0);
    SpherePairForce out;
    sphere_contact<ROLLING>(p, {b.del[0][k], b.del[1][k], b.del[2][k]}, b.rsq[k], b.radi[k],
                            b.radj[k], {b.dv[0][k], b.dv[1][k], b.dv[2][k]},
                            {b.wi[0][k], b.wi[1][k], b.wi[2][k]},
                            {b.wj[0][k], b.wj[1][k], b.wj[2][k]}, meff, dt, true, ENERGY,
                            b.touched[k] != 0, h, out);
#pragma GCC unroll 8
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
    if (ENERGY) b.evdwl[k] = out.evdwl;
  }
}
}    // namespace

template <int NHIST>
template <bool ROLLING, bool ENERGY>
inline void SphereContactBatch<NHIST>::evaluate(double dt)
{
  evaluate_sphere_batch<ROLLING, ENERGY, NHIST>(*this, dt);
}

}    // namespace ExaDEM

#endif
