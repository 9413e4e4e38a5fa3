/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: pair_style exadem/sphere/kk (/kk/device, /kk/host)

   pair_style exadem/sphere on Kokkos: the same coefficients, the same per-pair
   evaluation (exadem_sphere_pair.h) and the same history layout, with the
   atoms, the neighbor list and the history (fix EXADEM/HISTORY/KK) in Kokkos
   views. Only the force loop is overridden; settings, coefficients, restart
   and checks are the plain style's.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(exadem/sphere/kk,PairExaDEMSphereKokkos<LMPDeviceType>);
PairStyle(exadem/sphere/kk/device,PairExaDEMSphereKokkos<LMPDeviceType>);
PairStyle(exadem/sphere/kk/host,PairExaDEMSphereKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_PAIR_EXADEM_SPHERE_KOKKOS_H
#define LMP_PAIR_EXADEM_SPHERE_KOKKOS_H

#include "exadem_sphere_pair.h"
#include "kokkos_type.h"

#include <Kokkos_ScatterView.hpp>
#include "pair_exadem_sphere.h"

#include <vector>

// Without a GPU backend the loop runs on the host over the flat list of pairs,
// through the plain style's pipeline (exadem_sphere_pipeline.h: screening, vectorized
// batches of the pairs in contact).
#if !defined(KOKKOS_ENABLE_CUDA) && !defined(KOKKOS_ENABLE_HIP) && !defined(KOKKOS_ENABLE_SYCL)
#define EXADEM_KK_HOST_BATCHES
#endif

namespace LAMMPS_NS {

// (host loop) a pair's share for an atom j that another work item owns, added
// after the loop
struct ExaDEMDeferredShare {
  int j;
  double force[3], torque[3];
};

template <class DeviceType> class FixExaDEMContactHistoryKokkos;

// What the force loop reads and writes: views and scalars only, so the loop
// body copies cheaply to the device.
template <class DeviceType> struct ExaDEMSphereLoopData {
  typedef ArrayTypes<DeviceType> AT;
  typename AT::t_x_array_randomread x;
  typename AT::t_v_array_randomread v, omega;
  typename AT::t_f_array f, torque;
  typename AT::t_float_1d_randomread radius, rmass;
  typename AT::t_int_1d_randomread type, mask;
  typename AT::t_neighbors_2d d_neighbors;
  typename AT::t_int_1d_randomread d_ilist, d_numneigh;
  typename AT::t_int_1d d_offset, d_touch;    // neighbor jj of i: d_offset(i) + jj
  typename AT::t_int_1d d_pair_i, d_pair_j;    // (host loop) the same pairs' atoms
  typename AT::t_float_1d d_history;
  Kokkos::View<ExaDEM::ContactParams *, DeviceType> coeffs;
  typename AT::t_efloat_1d d_eatom;
  typename AT::t_virial_array d_vatom;
  Kokkos::View<int[3], DeviceType> bad_pair;    // count, i, j of coincident or NaN positions
  int stride, nlocal, inum, npairs, newton_pair, freeze_bit, nhist;
  int eflag_global, vflag_global, eflag_atom, vflag_atom, eflag_either;
  double dt, reach;
  bool update_history;
#ifdef EXADEM_KK_HOST_BATCHES
  // (host loop) work item s takes the pairs segment_first[s] .. segment_first[s+1]
  // - those of atoms segment_atom[s] .. segment_atom[s+1] - and writes the
  // forces and torques of those atoms only; the shares of other atoms go to
  // deferred[s]. The last item owns the ghosts too.
  const int *segment_first, *segment_atom;
  std::vector<ExaDEMDeferredShare> *deferred;
  int nsegments;
#endif
};

template <class DeviceType> class PairExaDEMSphereKokkos : public PairExaDEMSphere {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;

  PairExaDEMSphereKokkos(class LAMMPS *);
  ~PairExaDEMSphereKokkos() override;
  void compute(int, int) override;
  void init_style() override;
  double single(int, int, int, int, double, double, double, double &) override;
  int contacts(int groupbit, double **rows) const override;
  double memory_usage() override;

  template <int NEIGHFLAG, int EVFLAG, bool COHESION, bool ROLLING, bool OTHER_LAWS>
  void run_loop(ExaDEMSphereLoopData<DeviceType> &data, EV_FLOAT &ev);
  // (public: a CUDA device lambda's enclosing function cannot be protected)
  double deepest_hertz_contact(double found[3]) override;

 protected:
  const char *history_style() const override;
  bool loops_over_flat_pairs() const override;

  int neighflag;
  DAT::tdual_efloat_1d k_eatom;
  DAT::tdual_virial_array k_vatom;
  Kokkos::View<ExaDEM::ContactParams *, DeviceType> d_coeffs;
  Kokkos::View<int[3], DeviceType> d_bad_pair;
  FixExaDEMContactHistoryKokkos<DeviceType> *fix_history_kk;
#ifdef EXADEM_KK_HOST_BATCHES
  void split_pairs(ExaDEMSphereLoopData<DeviceType> &data);
  std::vector<int> segment_first, segment_atom;
  std::vector<std::vector<ExaDEMDeferredShare>> deferred;
  bigint split_build = -1;    // the neighbor build the segments were made at
  bool warned_unordered = false;
#endif

 public:
  // Per-thread copies of the forces and torques for the per-atom loop on the host
  // (a GPU build's /kk/host on several threads; a build without a GPU backend owns
  // atom ranges instead), kept from step to step: made anew at each step, as a
  // scatter view is made, their pages were allocated and faulted in every step.
  typedef Kokkos::Experimental::ScatterView<F_FLOAT *[3], typename DAT::t_f_array::array_layout,
                                            typename KKDevice<DeviceType>::value,
                                            Kokkos::Experimental::ScatterSum,
                                            Kokkos::Experimental::ScatterDuplicated>
      DuplicatedForce;

 private:
  DuplicatedForce kept_f, kept_torque;
  int kept_atoms = -1;    // the atoms they hold
};

}    // namespace LAMMPS_NS

#endif
#endif
