/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: pair_style exadem/polyhedron/kk
------------------------------------------------------------------------- */

#include "pair_exadem_polyhedron_kokkos.h"

#include "exadem_kokkos.h"
#include "pair_exadem_polyhedron_pairs.h"

#include "kokkos_type.h"

#include <Kokkos_UniqueToken.hpp>

#include <cstring>

using namespace LAMMPS_NS;
using ExaDEM::Vec3;
using ExaDEMPolyhedronSlots::SLOT;

// A thread's share of a step: its forces and torques (6 per atom, local and ghost),
// the slots its new contacts will take (values here, slot -2 - k for the k-th) and
// the chains that name them, the slots its ended contacts free, its counts, the
// first error it met.
struct PairExaDEMPolyhedronKokkos::ThreadSink {
  PairExaDEMPolyhedronKokkos *pair = nullptr;
  FixExaDEMContactHistory *store = nullptr;
  PairScratch scratch;
  std::vector<double> load;    // f then torque per atom
  std::vector<double> opened;
  struct Chain {
    int *touch;
    int first;
    std::vector<int> kept;
  };
  std::vector<Chain> chains;
  std::vector<int> freed;
  double counts[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  bigint deep = 0;
  int error = 0;    // 1: coincident atoms, 2: too many contacts
  tagint error_i = 0, error_j = 0;
  int error_n = 0;

  double *open_slot(int &slot)
  {
    const size_t k = opened.size() / SLOT;
    slot = -2 - (int) k;
    opened.resize(opened.size() + SLOT, 0.0);
    return &opened[k * SLOT];
  }
  // the chain's slots not kept are freed after the loop, when no thread reads the
  // pool; a chain with new slots is made then too
  void relink(int &touch, int first, const std::vector<int> &kept)
  {
    for (int s = first; s >= 0; s = store->next_slot(s))
      if (std::find(kept.begin(), kept.end(), s) == kept.end()) freed.push_back(s);
    for (int s : kept)
      if (s < 0) {
        chains.push_back({&touch, first, kept});
        return;
      }
    link(touch, kept);
  }
  void link(int &touch, const std::vector<int> &kept)
  {
    for (size_t k = 0; k < kept.size(); k++)
      store->next_slot(kept[k]) = k + 1 < kept.size() ? kept[k + 1] : -1;
    touch = kept.empty() ? 0 : kept[0] + 1;
  }
  void add(int i, int j, bool to_j, Vec3 fij, Vec3 ti, Vec3 tj)
  {
    double *a = &load[6 * (size_t) i];
    a[0] += fij.x;
    a[1] += fij.y;
    a[2] += fij.z;
    a[3] += ti.x;
    a[4] += ti.y;
    a[5] += ti.z;
    if (!to_j) return;
    double *b = &load[6 * (size_t) j];
    b[0] -= fij.x;
    b[1] -= fij.y;
    b[2] -= fij.z;
    b[3] += tj.x;
    b[4] += tj.y;
    b[5] += tj.z;
  }
  void tally(int i, int j, double evdwl, Vec3 fij, Vec3 del)
  {
    std::lock_guard<std::mutex> one_at_a_time(pair->tallying);
    pair->ev_tally_xyz(i, j, pair->atom->nlocal, pair->force->newton_pair, evdwl, 0.0, fij.x, fij.y,
                       fij.z, del.x, del.y, del.z);
  }
  void count(int cls, double w) { counts[cls] += w; }
  void overlap(double fraction) { counts[5] = std::max(counts[5], fraction); }
  void deep_contact() { deep++; }
  void coincident(tagint i, tagint j) { fail(1, i, j, 0); }
  void too_many_contacts(tagint i, tagint j, int n) { fail(2, i, j, n); }
  void fail(int kind, tagint i, tagint j, int n)
  {
    if (error) return;
    error = kind;
    error_i = i;
    error_j = j;
    error_n = n;
  }
};

PairExaDEMPolyhedronKokkos::PairExaDEMPolyhedronKokkos(LAMMPS *lmp) :
    PairExaDEMPolyhedron(require_kokkos(lmp, "pair_style exadem/polyhedron/kk"))
{
  label = "pair exadem/polyhedron/kk";
}

PairExaDEMPolyhedronKokkos::~PairExaDEMPolyhedronKokkos() = default;

// Restart files name the plain style, so plain and /kk runs read each other's (the
// name is set at the init write_restart calls).
void PairExaDEMPolyhedronKokkos::init_style()
{
  PairExaDEMPolyhedron::init_style();
  cache.reserve_for_threads();
  if (force->pair == this && strcmp(force->pair_style, "exadem/polyhedron") != 0) {
    delete[] force->pair_style;
    force->pair_style = utils::strdup("exadem/polyhedron");
  }
}

void PairExaDEMPolyhedronKokkos::evaluate_pairs()
{
  Kokkos::Experimental::UniqueToken<LMPHostType> token;
  const int nthreads = token.size();
  prepare_pairs();
  const int nall = atom->nlocal + atom->nghost;
  // every body placed, each by one thread: the loop only reads them
  Kokkos::parallel_for(Kokkos::RangePolicy<LMPHostType>(0, nall), [&](const int i) { place(i); });

  if ((int) sinks.size() < nthreads) sinks.resize(nthreads);
  for (ThreadSink &s : sinks) {
    s.pair = this;
    s.store = fix_history;
    s.load.resize(6 * (size_t) nall);
  }
  // (atoms by small chunks, as threads come free: their pairs' costs differ widely)
  Kokkos::RangePolicy<LMPHostType, Kokkos::Schedule<Kokkos::Dynamic>> atoms(0, list->inum);
  atoms.set_chunk_size(16);
  Kokkos::parallel_for(
      atoms,
      [&](const int ii) {
        const int t = token.acquire();
        ThreadSink &sink = sinks[t];
        if (!sink.error) evaluate_atom(ii, sink.scratch, sink);
        token.release(t);
      });
  settle_threads();
}

void PairExaDEMPolyhedronKokkos::account_motion()
{
  Kokkos::parallel_for(Kokkos::RangePolicy<LMPHostType>(0, atom->nlocal + atom->nghost), [&](const int i) {
    cache.account_atom(i, avec->quat, atom->type, core_reach.data(), avec->scale);
  });
}

// after the loop: the errors, the forces and torques summed, the new slots taken and
// chained, the freed ones given back, the counts summed
void PairExaDEMPolyhedronKokkos::settle_threads()
{
  for (ThreadSink &s : sinks) {
    const int error = s.error;
    s.error = 0;    // (a caller that catches the error may go on with this style)
    if (error == 1) coincident_error(s.error_i, s.error_j);
    if (error == 2) too_many_error(s.error_i, s.error_j, s.error_n);
  }
  const int nall = atom->nlocal + atom->nghost;
  double **f = atom->f, **torque = atom->torque;
  const int nsinks = (int) sinks.size();
  Kokkos::parallel_for(Kokkos::RangePolicy<LMPHostType>(0, nall), [&](const int i) {
    for (int t = 0; t < nsinks; t++) {
      double *a = &sinks[t].load[6 * (size_t) i];
      for (int k = 0; k < 3; k++) {
        f[i][k] += a[k];
        torque[i][k] += a[3 + k];
      }
      for (int k = 0; k < 6; k++) a[k] = 0.0;
    }
  });
  for (ThreadSink &s : sinks) {
    for (ThreadSink::Chain &c : s.chains) {
      for (int &slot : c.kept)
        if (slot < 0) {
          const double *values = &s.opened[(size_t) (-2 - slot) * SLOT];
          slot = fix_history->open_slot();
          std::copy(values, values + SLOT, fix_history->slot_values(slot));
        }
      s.link(*c.touch, c.kept);
    }
    for (int slot : s.freed) fix_history->close_slot(slot);
    for (int k = 0; k < 5; k++) local_counts[k] += s.counts[k];
    local_counts[5] = std::max(local_counts[5], s.counts[5]);
    deep_contacts += s.deep;
    s.chains.clear();
    s.freed.clear();
    s.opened.clear();
    for (double &c : s.counts) c = 0.0;
    s.deep = 0;
  }
}

double PairExaDEMPolyhedronKokkos::memory_usage()
{
  double bytes = PairExaDEMPolyhedron::memory_usage();
  for (const ThreadSink &s : sinks) bytes += (double) s.load.capacity() * sizeof(double);
  return bytes;
}
