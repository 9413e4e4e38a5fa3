/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: the sphere loop of the host, over a sequence of listed pairs.

   One pipeline for exadem/sphere and for exadem/sphere/kk on the host:
     screen  the pairs a chunk ahead of those worked on, branch-free
             (screen_sphere_pairs), the candidates' scattered data fetched
             meanwhile;
     batch   the candidates in contact, evaluated SPHERE_BATCH at a time in a
             vectorized loop (SphereContactBatch); the others (a contact that
             just ended, a pair within cohesion reach, a setup) one by one
             through sphere_pair();
     flush   histories back, forces to the atoms (the sums of one atom i's
             consecutive pairs once).
   What differs between the two loops is where the pairs and their histories
   are (Pairs) and where the forces go (Sink):

   Pairs
     int screen(SphereCandidate *out)   the next candidates, CHUNK or more unless
                                        the pairs are done (then 0)
     int touch(int q)                   pair q's flag: it has history
     double *history(int q)             its values (touch(q) != 0)
     double *open(int q)                a contact that began: its values (zeroed),
                                        flag raised; may move every history
     void close(int q)                  a contact that ended: flag dropped
     void prefetch(int q)               its history into the cache
   Sink
     void prefetch(int j)               j's force and torque into the cache
     void to_i(int i, Vec3 force, Vec3 torque)
     void to_j(int i, int j, Vec3 force, Vec3 torque_j, double evdwl, Vec3 del)
                                        j's share (the opposite force), and the tally
     void bad_pair(int i, int j)        coincident or NaN positions
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_SPHERE_PIPELINE_H
#define LMP_EXADEM_SPHERE_PIPELINE_H

#include "exadem_sphere_batch.h"

namespace ExaDEM {

struct SphereCandidate {
  int i, q, j;    // atoms i and j, and the pair's place in the flat list
};

// Candidates screened a chunk ahead; blocks of SPHERE_SCREEN pairs at a time.
constexpr int SPHERE_CHUNK = 32, SPHERE_SCREEN = 128;
constexpr int SPHERE_CHUNK_CAPACITY = SPHERE_CHUNK + SPHERE_SCREEN;

// The candidates of count consecutive pairs, the first at place q0 (atom_i(k), jlist[k],
// flags[k] for k < count), appended to out at n; their atoms' velocities and spins
// and their histories fetched. Returns the new n.
template <bool COHESION, class AtomI, class Pairs>
inline int append_sphere_candidates(int count, int q0, AtomI &&atom_i, const int *jlist,
                                    const int *flags, const SphereAtoms &a, double reach,
                                    Pairs &pairs, SphereCandidate *out, int n)
{
  int found[SPHERE_SCREEN], found_i[SPHERE_SCREEN];
  const int nfound = screen_sphere_pairs<COHESION>(count, atom_i, jlist, flags, a.x, a.radius,
                                                   reach, found, found_i);
  for (int k = 0; k < nfound; k++) {
    const int q = q0 + found[k], j = jlist[found[k]];
    EXADEM_PREFETCH(&a.v[3 * j]);
    EXADEM_PREFETCH(&a.omega[3 * j]);
    if (flags[found[k]]) pairs.prefetch(q);
    out[n++] = {found_i[k], q, j};
  }
  return n;
}

// OTHER_LAWS: the scene has coefficient sets of other laws than the linear one.
template <bool COHESION, bool ROLLING, bool OTHER_LAWS, class Pairs, class Sink> class SpherePipeline {
 public:
  static constexpr int NHIST = ROLLING ? SPHERE_HISTORY_ROLLING : SPHERE_HISTORY;

  // type: per atom; the coefficient set of atoms i, j is a.coeffs[type[i] * stride + type[j]].
  // buffers: room for 2 SPHERE_CHUNK_CAPACITY candidates.
  SpherePipeline(Pairs &pairs_in, Sink &sink_in, const SphereAtoms &atoms, const int *type_in,
                 int stride_in, double dt_in, bool update_history_in, bool energy_in) :
      pairs(pairs_in), sink(sink_in), a(atoms), type(type_in), stride(stride_in), dt(dt_in),
      update_history(update_history_in), energy(energy_in)
  {
  }

  void run(SphereCandidate *buffers)
  {
    SphereCandidate *chunk = buffers, *chunk_next = buffers + SPHERE_CHUNK_CAPACITY;
    int ncand = pairs.screen(chunk);
    while (ncand > 0) {
      const int ncand_next = pairs.screen(chunk_next);
      for (int k = 0; k < ncand; k++) candidate(chunk[k]);
      SphereCandidate *done = chunk;
      chunk = chunk_next;
      chunk_next = done;
      ncand = ncand_next;
    }
    flush();
  }

 private:
  Pairs &pairs;
  Sink &sink;
  const SphereAtoms a;
  const int *type;
  const int stride;
  const double dt;
  const bool update_history, energy;
  SphereContactBatch<NHIST> batch;
  int batch_pair[SPHERE_BATCH];    // the place of each pair of the batch in the list
  double fresh[NHIST] = {};        // the history a contact that begins starts from (zeros)

  Vec3 at(const double *v, int i) const { return {v[3 * i], v[3 * i + 1], v[3 * i + 2]}; }

  // A candidate: in contact (stepping), it joins the batch; otherwise it is evaluated here.
  void candidate(const SphereCandidate &c)
  {
    const int i = c.i, q = c.q, j = c.j;
    const double radi = a.radius[i], radj = a.radius[j];
    const Vec3 del = at(a.x, i) - at(a.x, j);
    const int coeff = type[i] * stride + type[j];
    const double rsq = dot(del, del);
    const double radsum = radi + radj;
    const int touching = pairs.touch(q);

    if (update_history && rsq < radsum * radsum && rsq > 0.0) {
      const int b = batch.add(i, j, coeff, touching != 0, touching ? pairs.history(q) : nullptr);
      batch_pair[b] = q;
      if (batch.full()) flush();
      return;
    }

    // apart (a contact that just ended, or within the cohesion distance), or a setup
    const double meff = effective_mass(a.rmass[i], a.rmass[j], a.mask[i] & a.freeze_bit,
                                       a.mask[j] & a.freeze_bit);
    int touch = touching != 0;
    double *hist = touch ? pairs.history(q) : fresh;
    SpherePairForce out;
    const int outcome = sphere_pair<COHESION, ROLLING, OTHER_LAWS>(
        a.coeffs[coeff], del, radi, radj, at(a.v, i) - at(a.v, j), at(a.omega, i), at(a.omega, j),
        meff, dt, update_history, energy, touch, hist, out);
    if (touch != (touching != 0)) {
      if (touch) {
        double *h = pairs.open(q);
        for (int m = 0; m < NHIST; m++) {
          h[m] = fresh[m];
          fresh[m] = 0.0;
        }
      } else {
        pairs.close(q);
      }
    }
    if (outcome == PAIR_APART) return;
    if (outcome == PAIR_BAD_DISTANCE) {
      sink.bad_pair(i, j);
      return;
    }
    sink.to_i(i, out.force, out.torque_i);
    sink.to_j(i, j, out.force, out.torque_j, out.evdwl, del);
  }

  void flush()
  {
    if (energy)
      batch.template evaluate<ROLLING, true, OTHER_LAWS>(dt, a);
    else
      batch.template evaluate<ROLLING, false, OTHER_LAWS>(dt, a);
    // The batch is in list order: the pairs of one atom i follow each other, and
    // their sums go to i once (not through memory, one pair after the other).
    int i_run = batch.n ? batch.atom_i[0] : -1;
    Vec3 f_run = {0.0, 0.0, 0.0}, t_run = {0.0, 0.0, 0.0};
    // (the atoms j, whose forces are updated in place, fetched a few pairs ahead)
    constexpr int AHEAD = 8;
    for (int k = 0; k < AHEAD && k < batch.n; k++) sink.prefetch(batch.atom_j[k]);
    for (int k = 0; k < batch.n; k++) {
      if (k + AHEAD < batch.n) sink.prefetch(batch.atom_j[k + AHEAD]);
      const int q = batch_pair[k];
      double *h = batch.touched[k] ? pairs.history(q) : pairs.open(q);
      for (int m = 0; m < NHIST; m++) h[m] = batch.hist[m][k];
      const int i = batch.atom_i[k];
      if (i != i_run) {
        sink.to_i(i_run, f_run, t_run);
        i_run = i;
        f_run = t_run = {0.0, 0.0, 0.0};
      }
      const Vec3 force = batch.force_of(k);
      f_run = f_run + force;
      t_run = t_run + batch.torque_i_of(k);
      sink.to_j(i, batch.atom_j[k], force, batch.torque_j_of(k), energy ? batch.evdwl[k] : 0.0,
                batch.del_of(k));
    }
    if (batch.n) sink.to_i(i_run, f_run, t_run);
    batch.n = 0;
  }
};

}    // namespace ExaDEM

#endif
