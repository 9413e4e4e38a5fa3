/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: pair_style exadem/sphere/kk
------------------------------------------------------------------------- */

#include "pair_exadem_sphere_kokkos.h"

#include "exadem_checks.h"
#include "exadem_kokkos.h"
#include "fix_exadem_contact_history_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "error.h"
#include "force.h"
#include "kokkos.h"
#include "memory_kokkos.h"
#include "neigh_list_kokkos.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include <Kokkos_ScatterView.hpp>
#include <climits>
#include <type_traits>
#include <vector>

#ifdef EXADEM_KK_HOST_BATCHES
#include "exadem_sphere_pipeline.h"
#endif

using namespace LAMMPS_NS;
using ExaDEM::ContactParams;
using ExaDEM::Vec3;

/* ----------------------------------------------------------------------
   The force loop: on a GPU one atom's pairs per work item, the forces and
   torques added atomically with NEIGHFLAG HALFTHREAD (as LAMMPS's own Kokkos
   pair styles do). On the host a segment of the list's pairs, flat, per work
   item (Batched), through the pipeline of the plain style: each item owns a
   range of atoms and writes theirs only, so there are no per-thread copies to
   sum and zero, nor atomic adds. EVFLAG
   tallies energy and virial (global into the reduction, per atom into atomic
   views).
------------------------------------------------------------------------- */

template <class DeviceType, int NEIGHFLAG, int EVFLAG, bool COHESION, bool ROLLING, bool OTHER_LAWS>
struct ExaDEMSphereLoop {
  typedef DeviceType device_type;
  typedef EV_FLOAT value_type;
#ifdef EXADEM_KK_HOST_BATCHES
  typedef Kokkos::Experimental::ScatterNonDuplicated Duplication;    // (the items own atoms)
#else
  typedef typename NeedDup<NEIGHFLAG, DeviceType>::value Duplication;
#endif
  typedef Kokkos::Experimental::ScatterView<F_FLOAT *[3], typename DAT::t_f_array::array_layout,
                                            typename KKDevice<DeviceType>::value,
                                            Kokkos::Experimental::ScatterSum, Duplication>
      ScatterForce;
  ExaDEMSphereLoopData<DeviceType> d;
  ScatterForce dup_f, dup_torque;
  explicit ExaDEMSphereLoop(const ExaDEMSphereLoopData<DeviceType> &data) : d(data)
  {
    using Kokkos::Experimental::ScatterSum;
    dup_f = Kokkos::Experimental::create_scatter_view<ScatterSum, Duplication>(d.f);
    dup_torque = Kokkos::Experimental::create_scatter_view<ScatterSum, Duplication>(d.torque);
  }
  // with per-thread copies kept by the caller (zeroed here)
  ExaDEMSphereLoop(const ExaDEMSphereLoopData<DeviceType> &data, const ScatterForce &f,
                   const ScatterForce &torque) :
      d(data), dup_f(f), dup_torque(torque)
  {
    dup_f.reset();
    dup_torque.reset();
  }
  void contribute()
  {
    Kokkos::Experimental::contribute(d.f, dup_f);
    Kokkos::Experimental::contribute(d.torque, dup_torque);
  }

  // as Pair::ev_tally_xyz
  KOKKOS_INLINE_FUNCTION void tally(EV_FLOAT &ev, int i, int j, double evdwl, Vec3 fij, Vec3 del) const
  {
    Kokkos::View<E_FLOAT *, typename DAT::t_efloat_1d::array_layout, typename KKDevice<DeviceType>::value,
                 Kokkos::MemoryTraits<AtomicF<NEIGHFLAG>::value>>
        a_eatom = d.d_eatom;
    Kokkos::View<F_FLOAT *[6], typename DAT::t_virial_array::array_layout,
                 typename KKDevice<DeviceType>::value, Kokkos::MemoryTraits<AtomicF<NEIGHFLAG>::value>>
        a_vatom = d.d_vatom;
    const bool own_i = d.newton_pair || i < d.nlocal, own_j = d.newton_pair || j < d.nlocal;
    const double share = d.newton_pair ? 1.0 : 0.5 * ((i < d.nlocal) + (j < d.nlocal));
    if (d.eflag_global) ev.evdwl += share * evdwl;
    if (d.eflag_atom) {
      if (own_i) a_eatom(i) += 0.5 * evdwl;
      if (own_j) a_eatom(j) += 0.5 * evdwl;
    }
    if (d.vflag_global || d.vflag_atom) {
      const double v[6] = {del.x * fij.x, del.y * fij.y, del.z * fij.z,
                           del.x * fij.y, del.x * fij.z, del.y * fij.z};
      for (int k = 0; k < 6; k++) {
        if (d.vflag_global) ev.v[k] += share * v[k];
        if (d.vflag_atom) {
          if (own_i) a_vatom(i, k) += 0.5 * v[k];
          if (own_j) a_vatom(j, k) += 0.5 * v[k];
        }
      }
    }
  }

#ifndef EXADEM_KK_HOST_BATCHES
  KOKKOS_INLINE_FUNCTION void operator()(const int ii, EV_FLOAT &ev) const
  {
    auto a_f = dup_f.template access<typename AtomicDup<NEIGHFLAG, DeviceType>::value>();
    auto a_torque = dup_torque.template access<typename AtomicDup<NEIGHFLAG, DeviceType>::value>();
    atom_pairs(ii, ev, a_f, a_torque);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int ii) const
  {
    EV_FLOAT ev;
    (*this)(ii, ev);
  }
#else
  // On the host: the pairs of the list, flat (d_pair_i, d_pair_j), a segment
  // per work item, through the sphere pipeline of the plain style
  // (exadem_sphere_pipeline.h).
  struct Batched {};

  // A segment's pairs: their flags in d_touch, a history row per pair.
  struct SegmentPairs {
    const int *pair_i, *pair_j;
    int *flag;
    double *rows;
    int nhist, p, end;
    const ExaDEM::SphereAtoms &atoms;
    double reach;
    // (out of line: one copy of the screening loop, with the registers to itself)
    EXADEM_NOINLINE int screen(ExaDEM::SphereCandidate *out)
    {
      int n = 0;
      while (p < end && n < ExaDEM::SPHERE_CHUNK) {
        const int count = p + ExaDEM::SPHERE_SCREEN < end ? ExaDEM::SPHERE_SCREEN : end - p;
        const int *first_i = pair_i + p;
        auto atom_i = [first_i](int k) { return first_i[k]; };
        n = ExaDEM::append_sphere_candidates<COHESION>(count, p, atom_i, pair_j + p, flag + p,
                                                       atoms, reach, *this, out, n);
        p += count;
      }
      return n;
    }
    int touch(int q) const { return flag[q]; }
    double *history(int q) { return rows + (size_t) nhist * q; }
    double *open(int q)
    {
      flag[q] = 1;
      return rows + (size_t) nhist * q;
    }
    void close(int q) { flag[q] = 0; }
    void prefetch(int q) { EXADEM_PREFETCH_WRITE(rows + (size_t) nhist * q); }
  };

  // Where a work item's forces go: its own atoms' directly, the others' deferred.
  struct SegmentSink {
    const ExaDEMSphereLoop *loop;
    typename ArrayTypes<DeviceType>::t_f_array f, torque;
    EV_FLOAT &ev;
    int own_lo, own_hi;    // the atoms this work item writes
    std::vector<ExaDEMDeferredShare> *deferred;    // the shares of the others
    void prefetch(int j)
    {
      EXADEM_PREFETCH_WRITE(&f(j, 0));
      EXADEM_PREFETCH_WRITE(&torque(j, 0));
    }
    void to_i(int i, Vec3 force, Vec3 ti) { loop->apply_to_i(f, torque, i, force, ti); }
    void to_j(int i, int j, Vec3 force, Vec3 tj, double evdwl, Vec3 del)
    {
      if (j >= own_lo && j < own_hi)
        loop->apply_to_j(f, torque, j, force, tj);
      else if (loop->d.newton_pair || j < loop->d.nlocal)
        deferred->push_back({j, {force.x, force.y, force.z}, {tj.x, tj.y, tj.z}});
      if (EVFLAG) loop->tally(ev, i, j, evdwl, force, del);
    }
    void bad_pair(int i, int j) { loop->note_bad_pair(i, j); }
  };

  void operator()(Batched, const int segment, EV_FLOAT &ev) const
  {
    static_assert(std::is_same<typename decltype(d.x)::array_layout, Kokkos::LayoutRight>::value,
                  "positions in rows");
    const ExaDEM::SphereAtoms atoms = {d.x.data(),      d.v.data(),     d.omega.data(),
                                       d.radius.data(), d.rmass.data(), d.mask.data(),
                                       d.freeze_bit,    d.coeffs.data()};
    SegmentPairs pairs = {d.d_pair_i.data(), d.d_pair_j.data(), d.d_touch.data(),
                          d.d_history.data(), d.nhist, d.segment_first[segment],
                          d.segment_first[segment + 1], atoms, d.reach};
    SegmentSink sink = {this, d.f, d.torque, ev, d.segment_atom[segment],
                        segment + 1 < d.nsegments ? d.segment_atom[segment + 1] : INT_MAX,
                        &d.deferred[segment]};
    sink.deferred->clear();
    ExaDEM::SphereCandidate buffers[2 * ExaDEM::SPHERE_CHUNK_CAPACITY];
    ExaDEM::SpherePipeline<COHESION, ROLLING, OTHER_LAWS, SegmentPairs, SegmentSink> pipeline(
        pairs, sink, atoms, d.type.data(), d.stride, d.dt, d.update_history,
        EVFLAG && d.eflag_either);
    pipeline.run(buffers);
  }

  void operator()(Batched tag, const int segment) const
  {
    EV_FLOAT ev;
    (*this)(tag, segment, ev);
  }
#endif

  // a pair at the same or a NaN position: the first one is reported after the loop
  KOKKOS_INLINE_FUNCTION void note_bad_pair(int i, int j) const
  {
    if (Kokkos::atomic_fetch_add(&d.bad_pair(0), 1) == 0) {
      d.bad_pair(1) = i;
      d.bad_pair(2) = j;
    }
  }

  // i's share of a pair: its force and torque
  template <class AF, class AT>
  KOKKOS_INLINE_FUNCTION void apply_to_i(AF &a_f, AT &a_torque, int i, Vec3 force, Vec3 ti) const
  {
    a_f(i, 0) += force.x;
    a_f(i, 1) += force.y;
    a_f(i, 2) += force.z;
    a_torque(i, 0) += ti.x;
    a_torque(i, 1) += ti.y;
    a_torque(i, 2) += ti.z;
  }

  // j's share of a pair: the opposite of the force on i, and its torque (ghosts only
  // with newton on)
  template <class AF, class AT>
  KOKKOS_INLINE_FUNCTION void apply_to_j(AF &a_f, AT &a_torque, int j, Vec3 force, Vec3 tj) const
  {
    if (!(d.newton_pair || j < d.nlocal)) return;
    a_f(j, 0) -= force.x;
    a_f(j, 1) -= force.y;
    a_f(j, 2) -= force.z;
    a_torque(j, 0) += tj.x;
    a_torque(j, 1) += tj.y;
    a_torque(j, 2) += tj.z;
  }

  // Atom ii's pairs, one after the other (the loop of a GPU build).
  template <class AF, class AT>
  KOKKOS_INLINE_FUNCTION void atom_pairs(const int ii, EV_FLOAT &ev, AF &a_f, AT &a_torque) const
  {
    const int i = d.d_ilist(ii);
    const Vec3 xi = {d.x(i, 0), d.x(i, 1), d.x(i, 2)};
    const Vec3 vi = {d.v(i, 0), d.v(i, 1), d.v(i, 2)};
    const Vec3 wi = {d.omega(i, 0), d.omega(i, 1), d.omega(i, 2)};
    const double radi = d.radius(i), mi = d.rmass(i);
    const bool frozen_i = d.mask(i) & d.freeze_bit;
    const int row = d.type(i) * d.stride;
    Vec3 fsum = {0.0, 0.0, 0.0}, tsum = {0.0, 0.0, 0.0};

    // Neighbors are screened a block at a time, branch-free: most are apart and
    // were apart at the last step. The pairs kept are then evaluated.
    constexpr int BLOCK = 32;
    int cand[BLOCK];
    const int jnum = d.d_numneigh(i);
    const int first = d.d_offset(i);
    for (int jstart = 0; jstart < jnum; jstart += BLOCK) {
      const int jend = jstart + BLOCK < jnum ? jstart + BLOCK : jnum;
      int ncand = 0;
      {
        for (int jj = jstart; jj < jend; jj++) {
          const int j = d.d_neighbors(i, jj) & NEIGHMASK;
          const double dx = xi.x - d.x(j, 0), dy = xi.y - d.x(j, 1), dz = xi.z - d.x(j, 2);
          const double reach = COHESION ? radi + d.radius(j) + d.reach : radi + d.radius(j);
          cand[ncand] = jj;
          // written so that a NaN distance is kept too
          ncand += !(dx * dx + dy * dy + dz * dz >= reach * reach) | (d.d_touch(first + jj) != 0);
        }
      }
#if !defined(KOKKOS_ENABLE_CUDA) || !defined(__CUDA_ARCH__)
      // the candidates' data are scattered in memory: fetch them all before use
      for (int k = 0; k < ncand; k++) {
        const int j = d.d_neighbors(i, cand[k]) & NEIGHMASK;
        EXADEM_PREFETCH(&d.v(j, 0));
        EXADEM_PREFETCH(&d.omega(j, 0));
        EXADEM_PREFETCH_WRITE(&d.f(j, 0));
        EXADEM_PREFETCH_WRITE(&d.torque(j, 0));
        EXADEM_PREFETCH_WRITE(&d.d_history(d.nhist * (first + cand[k])));
      }
#endif
      for (int k = 0; k < ncand; k++) {
        const int jj = cand[k];
        const int j = d.d_neighbors(i, jj) & NEIGHMASK;
        const Vec3 del = xi - Vec3{d.x(j, 0), d.x(j, 1), d.x(j, 2)};
        const Vec3 dv = vi - Vec3{d.v(j, 0), d.v(j, 1), d.v(j, 2)};
        const Vec3 wj = {d.omega(j, 0), d.omega(j, 1), d.omega(j, 2)};
        const bool frozen_j = d.mask(j) & d.freeze_bit;
        double *hist = &d.d_history(d.nhist * (first + jj));
        const double meff = ExaDEM::effective_mass(mi, d.rmass(j), frozen_i, frozen_j);
        ExaDEM::SpherePairForce out;
        const int outcome = ExaDEM::sphere_pair<COHESION, ROLLING, OTHER_LAWS>(
            d.coeffs(row + d.type(j)), del, radi, d.radius(j), dv, wi, wj, meff, d.dt,
            d.update_history, EVFLAG && d.eflag_either, d.d_touch(first + jj), hist, out);
        if (outcome == ExaDEM::PAIR_APART) continue;
        if (outcome == ExaDEM::PAIR_BAD_DISTANCE) {
          note_bad_pair(i, j);
          continue;
        }
        fsum = fsum + out.force;
        tsum = tsum + out.torque_i;
        apply_to_j(a_f, a_torque, j, out.force, out.torque_j);
        if (EVFLAG) tally(ev, i, j, out.evdwl, out.force, del);
      }
    }
    apply_to_i(a_f, a_torque, i, fsum, tsum);
  }
};

/* ---------------------------------------------------------------------- */

template <class DeviceType>
PairExaDEMSphereKokkos<DeviceType>::PairExaDEMSphereKokkos(LAMMPS *lmp) :
    PairExaDEMSphere(require_kokkos(lmp, "pair exadem/sphere/kk"))
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = X_MASK | V_MASK | OMEGA_MASK | F_MASK | TORQUE_MASK | TYPE_MASK | MASK_MASK |
      ENERGY_MASK | VIRIAL_MASK | RMASS_MASK | RADIUS_MASK;
  datamask_modify = F_MASK | TORQUE_MASK | ENERGY_MASK | VIRIAL_MASK;
  label = std::is_same<DeviceType, LMPHostType>::value && !std::is_same<DeviceType, LMPDeviceType>::value
      ? "pair exadem/sphere/kk/host"
      : "pair exadem/sphere/kk";
  fix_history_kk = nullptr;
  neighflag = 0;
}

template <class DeviceType> PairExaDEMSphereKokkos<DeviceType>::~PairExaDEMSphereKokkos()
{
  if (copymode) return;
  memoryKK->destroy_kokkos(k_eatom, eatom);
  memoryKK->destroy_kokkos(k_vatom, vatom);
}

template <class DeviceType> const char *PairExaDEMSphereKokkos<DeviceType>::history_style() const
{
  return execution_space == Device ? "EXADEM/HISTORY/KK/DEVICE" : "EXADEM/HISTORY/KK/HOST";
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void PairExaDEMSphereKokkos<DeviceType>::init_style()
{
  PairExaDEMSphere::init_style();
  fix_history_kk = dynamic_cast<FixExaDEMContactHistoryKokkos<DeviceType> *>(fix_history);
  if (!fix_history_kk)
    error->all(FLERR, "{}: its contact history is not a Kokkos history (the pair style was"
               " replaced by a plain one between runs?)", label);

  neighflag = lmp->kokkos->neighflag;
  if (neighflag != HALF && neighflag != HALFTHREAD)
    error->all(FLERR, "{} needs a half neighbor list: use 'package kokkos neigh half'", label);
  NeighRequest *request = neighbor->requests[neighbor->nrequest - 1];
  request->kokkos_host = std::is_same<DeviceType, LMPHostType>::value &&
      !std::is_same<DeviceType, LMPDeviceType>::value;
  request->kokkos_device = std::is_same<DeviceType, LMPDeviceType>::value;
  request->full = 0;
  request->half = 1;

  // the coefficient table where the loop runs
  d_coeffs = Kokkos::View<ContactParams *, DeviceType>("exadem/sphere/kk:coeffs", coeffs.size());
  auto h_coeffs = Kokkos::create_mirror_view(d_coeffs);
  for (size_t k = 0; k < coeffs.size(); k++) h_coeffs(k) = coeffs[k];
  Kokkos::deep_copy(d_coeffs, h_coeffs);
}

/* ---------------------------------------------------------------------- */

// The loop with the kept per-thread copies where it uses such copies, else its own.
template <class Loop, class Data, class Kept>
static Loop make_loop(const Data &data, const Kept &f, const Kept &torque)
{
  if constexpr (std::is_same<typename Loop::ScatterForce, Kept>::value)
    return Loop(data, f, torque);
  else
    return Loop(data);
}

template <class DeviceType>
template <int NEIGHFLAG, int EVFLAG, bool COHESION, bool ROLLING, bool OTHER_LAWS>
void PairExaDEMSphereKokkos<DeviceType>::run_loop(ExaDEMSphereLoopData<DeviceType> &data, EV_FLOAT &ev)
{
  typedef ExaDEMSphereLoop<DeviceType, NEIGHFLAG, EVFLAG, COHESION, ROLLING, OTHER_LAWS> Loop;
  // the per-thread copies, where there are some, from the last step's
  // (compiled only for loops that use copies: a GPU build's device loop adds
  // atomically, the host loop without a GPU backend owns atom ranges)
  if constexpr (std::is_same<typename Loop::ScatterForce, DuplicatedForce>::value) {
    if (kept_atoms != (int) data.f.extent(0)) {
      using namespace Kokkos::Experimental;
      kept_f = create_scatter_view<ScatterSum, ScatterDuplicated>(data.f);
      kept_torque = create_scatter_view<ScatterSum, ScatterDuplicated>(data.torque);
      kept_atoms = (int) data.f.extent(0);
    }
  }
  Loop loop = make_loop<Loop>(data, kept_f, kept_torque);
#ifdef EXADEM_KK_HOST_BATCHES
  Kokkos::RangePolicy<DeviceType, typename Loop::Batched> policy(0, data.nsegments);
#else
  Kokkos::RangePolicy<DeviceType> policy(0, list->inum);
#endif
  if (EVFLAG)
    Kokkos::parallel_reduce(policy, loop, ev);
  else
    Kokkos::parallel_for(policy, loop);
  loop.contribute();
#ifdef EXADEM_KK_HOST_BATCHES
  // the shares the work items left for atoms they do not own (pairs across the
  // segments' boundaries), in a fixed order: the sums do not depend on the threads' timing
  for (int s = 0; s < data.nsegments; s++)
    for (const ExaDEMDeferredShare &share : deferred[s])
      for (int k = 0; k < 3; k++) {
        data.f(share.j, k) -= share.force[k];
        data.torque(share.j, k) += share.torque[k];
      }
#endif
}

#ifdef EXADEM_KK_HOST_BATCHES
/* ----------------------------------------------------------------------
   The host loop's segments, one per thread, each the pairs of a range of atoms
   i, made at each neighbor build. A pair in contact (its flag as the build left
   it) weighs CONTACT_WEIGHT pairs only screened: the segments take about equal
   weights (unweighted, a contact-dense part of the scene left one thread 25%
   more work). Pairs are laid out in the list's order of atoms i; when that
   order is not the atoms' own (LAMMPS's Kokkos lists keep it), atom ranges
   cannot be owned and one segment takes all.
------------------------------------------------------------------------- */

template <class DeviceType>
void PairExaDEMSphereKokkos<DeviceType>::split_pairs(ExaDEMSphereLoopData<DeviceType> &data)
{
  const int nthreads = (int) typename DeviceType::execution_space().concurrency();
  if (neighbor->ncalls != split_build || (int) deferred.size() != nthreads) {
    split_build = neighbor->ncalls;
    if ((int) deferred.size() != nthreads) deferred.assign(nthreads, {});
    constexpr long CONTACT_WEIGHT = 8;
    const int inum = list->inum;
    const auto &ilist = data.d_ilist;
    const auto &numneigh = data.d_numneigh;
    const auto &touch = data.d_touch;
    bool ordered = true;
    for (int ii = 1; ii < inum && ordered; ii++) ordered = ilist(ii) > ilist(ii - 1);
    if (!ordered && !warned_unordered) {
      error->warning(FLERR, "{}: the neighbor list's atoms are not in order; the pairs run on one thread", label);
      warned_unordered = true;
    }
    const int nsegments = ordered ? nthreads : 1;
    long total = 0;
    for (int p = 0; p < data.npairs; p++) total += 1 + CONTACT_WEIGHT * (touch(p) != 0);
    segment_first.assign(nsegments + 1, data.npairs);
    segment_atom.assign(nsegments, 0);
    segment_first[0] = 0;
    // each segment from the first atom whose pairs start at or beyond its share
    long weight = 0;
    int s = 1, p = 0;
    for (int ii = 0; ii < inum && s < nsegments; ii++) {
      while (s < nsegments && weight >= total * s / nsegments) {
        segment_first[s] = p;
        segment_atom[s++] = ilist(ii);
      }
      for (const int end = p + numneigh(ilist(ii)); p < end; p++)
        weight += 1 + CONTACT_WEIGHT * (touch(p) != 0);
    }
    for (; s < nsegments; s++) segment_atom[s] = atom->nlocal;    // (empty ones at the end)
  }
  data.nsegments = (int) segment_atom.size();
  data.segment_first = segment_first.data();
  data.segment_atom = segment_atom.data();
  data.deferred = deferred.data();
}
#endif

// One place turns the run-time choices into the loop's template arguments.
template <class DeviceType, int NEIGHFLAG, int EVFLAG, bool OTHER_LAWS, class Pair, class Data>
static void dispatch_features(Pair *pair, bool cohesion, bool rolling, Data &data, EV_FLOAT &ev)
{
  if (cohesion) {
    if (rolling)
      pair->template run_loop<NEIGHFLAG, EVFLAG, true, true, OTHER_LAWS>(data, ev);
    else
      pair->template run_loop<NEIGHFLAG, EVFLAG, true, false, OTHER_LAWS>(data, ev);
  } else {
    if (rolling)
      pair->template run_loop<NEIGHFLAG, EVFLAG, false, true, OTHER_LAWS>(data, ev);
    else
      pair->template run_loop<NEIGHFLAG, EVFLAG, false, false, OTHER_LAWS>(data, ev);
  }
}
template <class DeviceType, int NEIGHFLAG, int EVFLAG, class Pair, class Data>
static void dispatch_law(Pair *pair, bool cohesion, bool rolling, bool other_laws, Data &data,
                         EV_FLOAT &ev)
{
  if (other_laws)
    dispatch_features<DeviceType, NEIGHFLAG, EVFLAG, true>(pair, cohesion, rolling, data, ev);
  else
    dispatch_features<DeviceType, NEIGHFLAG, EVFLAG, false>(pair, cohesion, rolling, data, ev);
}

template <class DeviceType> void PairExaDEMSphereKokkos<DeviceType>::compute(int eflag_in, int vflag_in)
{
  ev_init(eflag_in, vflag_in, 0);
  // (collective: before an empty rank returns)
  if (with_hertz && neighbor->ago == 0 && !hertz_warned) check_hertz_overlaps();
  if (list->inum == 0) return;

  if (eflag_atom) {
    memoryKK->destroy_kokkos(k_eatom, eatom);
    memoryKK->create_kokkos(k_eatom, eatom, maxeatom, "pair:eatom");
  }
  if (vflag_atom) {
    memoryKK->destroy_kokkos(k_vatom, vatom);
    memoryKK->create_kokkos(k_vatom, vatom, maxvatom, "pair:vatom");
  }

  atomKK->sync(execution_space, datamask_read);
  if (eflag_in || vflag_in)
    atomKK->modified(execution_space, datamask_modify);
  else
    atomKK->modified(execution_space, F_MASK | TORQUE_MASK);
  fix_history_kk->k_offset.template sync<DeviceType>();
  fix_history_kk->k_firstflag.template sync<DeviceType>();
  fix_history_kk->k_firstvalue.template sync<DeviceType>();
  if (fix_history_kk->k_pair_i.extent(0)) {    // (a GPU build has none)
    fix_history_kk->k_pair_i.template sync<DeviceType>();
    fix_history_kk->k_pair_j.template sync<DeviceType>();
  }

  ExaDEMSphereLoopData<DeviceType> d;
  d.x = atomKK->k_x.view<DeviceType>();
  d.v = atomKK->k_v.view<DeviceType>();
  d.omega = atomKK->k_omega.view<DeviceType>();
  d.f = atomKK->k_f.view<DeviceType>();
  d.torque = atomKK->k_torque.view<DeviceType>();
  d.radius = atomKK->k_radius.view<DeviceType>();
  d.rmass = atomKK->k_rmass.view<DeviceType>();
  d.type = atomKK->k_type.view<DeviceType>();
  d.mask = atomKK->k_mask.view<DeviceType>();
  auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(list);
  d.d_neighbors = k_list->d_neighbors;
  d.d_ilist = k_list->d_ilist;
  d.d_numneigh = k_list->d_numneigh;
  d.d_offset = fix_history_kk->k_offset.template view<DeviceType>();
  d.d_touch = fix_history_kk->k_firstflag.template view<DeviceType>();
  d.d_history = fix_history_kk->k_firstvalue.template view<DeviceType>();
  d.d_pair_i = fix_history_kk->k_pair_i.template view<DeviceType>();
  d.d_pair_j = fix_history_kk->k_pair_j.template view<DeviceType>();
  d.npairs = fix_history_kk->npairs;
  d.coeffs = d_coeffs;
  if (eflag_atom) d.d_eatom = k_eatom.view<DeviceType>();
  if (vflag_atom) d.d_vatom = k_vatom.view<DeviceType>();
  if (!d_bad_pair.data()) d_bad_pair = Kokkos::View<int[3], DeviceType>("exadem/sphere/kk:bad_pair");
  d.bad_pair = d_bad_pair;
  d.stride = ntypes_alloc + 1;
  d.nlocal = atom->nlocal;
  d.inum = list->inum;
  d.newton_pair = force->newton_pair;
  d.freeze_bit = freeze_group_bit;
  d.nhist = nhistory;
  d.eflag_global = eflag_global;
  d.vflag_global = vflag_global;
  d.eflag_atom = eflag_atom;
  d.vflag_atom = vflag_atom;
  d.eflag_either = eflag_either;
  d.dt = dt;
  d.reach = max_cohesion_distance;
  d.update_history = !update->setupflag;

#ifdef EXADEM_KK_HOST_BATCHES
  split_pairs(d);
#endif

  copymode = 1;
  EV_FLOAT ev;
  const bool tally = evflag;
  if (neighflag == HALF) {
    if (tally)
      dispatch_law<DeviceType, HALF, 1>(this, with_cohesion, with_rolling, with_other_laws, d, ev);
    else
      dispatch_law<DeviceType, HALF, 0>(this, with_cohesion, with_rolling, with_other_laws, d, ev);
  } else {
    if (tally)
      dispatch_law<DeviceType, HALFTHREAD, 1>(this, with_cohesion, with_rolling, with_other_laws, d, ev);
    else
      dispatch_law<DeviceType, HALFTHREAD, 0>(this, with_cohesion, with_rolling, with_other_laws, d, ev);
  }
  copymode = 0;
  fix_history_kk->k_firstflag.template modify<DeviceType>();
  fix_history_kk->k_firstvalue.template modify<DeviceType>();

  // (three integers back from the device each step: the loop has just ended there)
  auto h_bad = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d_bad_pair);
  if (h_bad(0) > 0)
    ExaDEM::error_one(this->lmp, FLERR, "{}: atoms {} and {} at the same or a NaN position", label,
                      atom->tag[h_bad(1)], atom->tag[h_bad(2)]);

  if (eflag_global) eng_vdwl += ev.evdwl;
  if (vflag_global)
    for (int k = 0; k < 6; k++) virial[k] += ev.v[k];
  if (eflag_atom) {
    k_eatom.template modify<DeviceType>();
    k_eatom.template sync<LMPHostType>();
  }
  if (vflag_atom) {
    k_vatom.template modify<DeviceType>();
    k_vatom.template sync<LMPHostType>();
  }
}

/* ----------------------------------------------------------------------
   The plain style's search where the atoms are: the worst ratio and its atom i
   by a reduction over the list, then that atom's row again for its partner.
------------------------------------------------------------------------- */

template <class DeviceType>
double PairExaDEMSphereKokkos<DeviceType>::deepest_hertz_contact(double found[3])
{
  if (list->inum == 0) return 0.0;
  atomKK->sync(execution_space, X_MASK | RADIUS_MASK | RMASS_MASK | TYPE_MASK | MASK_MASK | TAG_MASK);
  const auto x = atomKK->k_x.view<DeviceType>();
  const auto radius = atomKK->k_radius.view<DeviceType>();
  const auto rmass = atomKK->k_rmass.view<DeviceType>();
  const auto type = atomKK->k_type.view<DeviceType>();
  const auto mask = atomKK->k_mask.view<DeviceType>();
  const auto tag = atomKK->k_tag.view<DeviceType>();
  auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(list);
  const auto d_neighbors = k_list->d_neighbors;
  const auto d_ilist = k_list->d_ilist;
  const auto d_numneigh = k_list->d_numneigh;
  const auto coeffs = d_coeffs;
  const int stride = ntypes_alloc + 1, freeze_bit = freeze_group_bit;
  const double step = dt;
  // dt over the stable timestep of i's pair with its jj-th neighbor (0: no Hertz contact)
  const auto ratio_of = KOKKOS_LAMBDA(int i, int jj, double &dn)
  {
    const int j = d_neighbors(i, jj) & NEIGHMASK;
    const ExaDEM::ContactParams &p = coeffs(type(i) * stride + type(j));
    if (p.law != ExaDEM::LAW_HERTZ) return 0.0;
    const double dx = x(i, 0) - x(j, 0), dy = x(i, 1) - x(j, 1), dz = x(i, 2) - x(j, 2);
    const double radsum = radius(i) + radius(j);
    dn = radsum - sqrt(dx * dx + dy * dy + dz * dz);
    if (!(dn > 0.0)) return 0.0;
    const double meff = ExaDEM::effective_mass(rmass(i), rmass(j), mask(i) & freeze_bit,
                                               mask(j) & freeze_bit);
    return step / ExaDEM::hertz_stable_timestep(p, radius(i) * radius(j) / radsum, meff, dn);
  };
  typedef Kokkos::MaxLoc<double, int, DeviceType> Reducer;
  typename Reducer::value_type worst;
  Kokkos::parallel_reduce(
      Kokkos::RangePolicy<DeviceType>(0, list->inum),
      KOKKOS_LAMBDA(int ii, typename Reducer::value_type &w) {
        const int i = d_ilist(ii);
        for (int jj = 0; jj < d_numneigh(i); jj++) {
          double dn;
          const double r = ratio_of(i, jj, dn);
          if (r > w.val) {
            w.val = r;
            w.loc = i;
          }
        }
      },
      Reducer(worst));
  if (!(worst.val > 0.0)) return 0.0;
  Kokkos::View<double[3], DeviceType> d_found("exadem/sphere/kk:deepest_hertz");
  const int i = worst.loc;
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, 1), KOKKOS_LAMBDA(int) {
        double best = 0.0;
        for (int jj = 0; jj < d_numneigh(i); jj++) {
          double dn;
          const double r = ratio_of(i, jj, dn);
          if (r > best) {
            best = r;
            d_found(0) = dn;
            d_found(1) = (double) tag(i);
            d_found(2) = (double) tag(d_neighbors(i, jj) & NEIGHMASK);
          }
        }
      });
  auto h_found = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d_found);
  for (int k = 0; k < 3; k++) found[k] = h_found(k);
  return worst.val;
}

/* ----------------------------------------------------------------------
   The contact outputs on the host. compute exadem/contacts reads a host copy of
   the Kokkos list and of the history (made on the steps it is invoked);
   compute pair/local, which needs single(), is refused.
------------------------------------------------------------------------- */

template <class DeviceType>
double PairExaDEMSphereKokkos<DeviceType>::single(int, int, int, int, double, double, double, double &)
{
  error->all(FLERR, "{}: compute pair/local is not available with the Kokkos style; use"
             " compute exadem/contacts, or the plain exadem/sphere", label);
  return 0.0;
}

template <class DeviceType>
int PairExaDEMSphereKokkos<DeviceType>::contacts(int groupbit, double **rows) const
{
  if (!list || !fix_history_kk) return 0;
  atomKK->sync(Host, X_MASK | RADIUS_MASK | MASK_MASK | TYPE_MASK | TAG_MASK);
  fix_history_kk->sync_to_host();
  auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(list);
  auto h_ilist = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), k_list->d_ilist);
  auto h_numneigh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), k_list->d_numneigh);
  auto h_neighbors = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), k_list->d_neighbors);
  // each atom's neighbors in a row of their own (a GPU list keeps them strided)
  const int inum = list->inum;
  std::vector<int> offset(atom->nlocal + 1, 0), packed;
  std::vector<int *> firstneigh(atom->nlocal, nullptr);
  for (int ii = 0; ii < inum; ii++) offset[h_ilist(ii) + 1] = h_numneigh(h_ilist(ii));
  for (int i = 0; i < atom->nlocal; i++) offset[i + 1] += offset[i];
  packed.resize(offset[atom->nlocal]);
  for (int ii = 0; ii < inum; ii++) {
    const int i = h_ilist(ii);
    for (int jj = 0; jj < h_numneigh(i); jj++) packed[offset[i] + jj] = h_neighbors(i, jj);
    firstneigh[i] = packed.data() + offset[i];
  }
  return contacts_from(inum, h_ilist.data(), h_numneigh.data(), firstneigh.data(), groupbit, rows);
}

template <class DeviceType> double PairExaDEMSphereKokkos<DeviceType>::memory_usage()
{
  double bytes = PairExaDEMSphere::memory_usage();
  if (kept_atoms > 0)    // the per-thread copies of forces and torques
    bytes += 2.0 * kept_atoms * 3 * sizeof(F_FLOAT) *
        typename DeviceType::execution_space().concurrency();
  return bytes;
}

template <class DeviceType> bool PairExaDEMSphereKokkos<DeviceType>::loops_over_flat_pairs() const
{
#ifdef EXADEM_KK_HOST_BATCHES
  return true;
#else
  return false;
#endif
}

namespace LAMMPS_NS {
template class PairExaDEMSphereKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class PairExaDEMSphereKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
