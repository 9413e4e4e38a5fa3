/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix EXADEM/HISTORY/KK (internal, created by exadem/sphere/kk)

   The contact history of fix EXADEM/HISTORY with its per-neighbor values in
   Kokkos views, so the /kk pair style reads and updates them where it runs.
   Unlike LAMMPS's fix NEIGH_HISTORY/KK of this version, the copy kept with the
   partner atom follows the pair style's transfer rule (the spring force
   reverses, the normal dashpot values do not), newton on is supported
   (ghost partners go to their owners by reverse communication, as in the
   plain fix), and the per-atom arrays survive sorting, migration and restart
   files. The per-atom layout, and so the restart data, is the plain fix's:
   restart files move between plain and /kk runs.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(EXADEM/HISTORY/KK,FixExaDEMContactHistoryKokkos<LMPDeviceType>);
FixStyle(EXADEM/HISTORY/KK/DEVICE,FixExaDEMContactHistoryKokkos<LMPDeviceType>);
FixStyle(EXADEM/HISTORY/KK/HOST,FixExaDEMContactHistoryKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_FIX_EXADEM_CONTACT_HISTORY_KOKKOS_H
#define LMP_FIX_EXADEM_CONTACT_HISTORY_KOKKOS_H

#include "fix_exadem_contact_history.h"
#include "kokkos_type.h"

namespace LAMMPS_NS {

template <class DeviceType> class FixExaDEMContactHistoryKokkos : public FixExaDEMContactHistory {
 public:
  FixExaDEMContactHistoryKokkos(class LAMMPS *, int, char **);
  ~FixExaDEMContactHistoryKokkos() override;

  void init() override;
  void pre_exchange() override;
  void post_run() override { pre_exchange(); }
  void setup_post_neighbor() override;
  void post_neighbor() override;
  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;

  // Per neighbor pair of the pair style's list, packed atom after atom (neighbor
  // jj of atom i at k_offset(i) + jj): contact flag and dnum values (LAMMPS's
  // per-neighbor layout, packed; the plain fix keeps values per contact instead:
  // a pool on a device would need an allocator shared by the threads).
  DAT::tdual_int_1d k_offset;
  DAT::tdual_int_1d k_firstflag;
  DAT::tdual_float_1d k_firstvalue;
  // with flat_pairs, the same pairs' atoms i and j (bits stripped), and their count
  DAT::tdual_int_1d k_pair_i, k_pair_j;
  int npairs = 0;

  // the per-neighbor data as host arrays (firstflag, firstvalue), for host code
  void sync_to_host();

 protected:
  void store_for_restart() override { pre_exchange(); }

 public:
  // (after sync_to_host) values per neighbor pair here, not in the plain fix's pool
  const double *contact_values(int i, int jj) const override
  {
    return firstflag[i][jj] ? &firstvalue[i][(size_t) dnum * jj] : nullptr;
  }
  // the most partners of atoms 0..n-1 (public: a CUDA device lambda's enclosing
  // function cannot be private)
  int max_partner_count(int n);

 private:
  void grow_partners(int nmax, int capacity);
  int unpack_partners(int i, const double *buf);
  int capacity;    // partners an atom's rows hold (grown on demand)
  int npairs_max;  // neighbor pairs the per-neighbor views hold

  DAT::tdual_int_1d k_npartner;
  DAT::tdual_tagint_2d k_partner;
  DAT::tdual_float_2d k_valuepartner;
  typename ArrayTypes<DeviceType>::t_float_1d d_transfer_sign;    // per value: +1 or -1
};

}    // namespace LAMMPS_NS

#endif
#endif
