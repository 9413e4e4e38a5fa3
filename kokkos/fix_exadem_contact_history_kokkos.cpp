/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix EXADEM/HISTORY/KK
------------------------------------------------------------------------- */

#include "fix_exadem_contact_history_kokkos.h"

#include "exadem_lammps_compat.h"
#include "exadem_sphere_pair.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "comm.h"
#include "error.h"
#include "memory_kokkos.h"
#include "neigh_list_kokkos.h"
#include "pair.h"

#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

// reverse communication modes, numbered as fix_neigh_history.cpp numbers them
// (its pack_reverse_comm and unpack_reverse_comm serve this fix unchanged)
enum { COMM_NPARTNER = 1, COMM_PERPARTNER = 2 };

/* ---------------------------------------------------------------------- */

template <class DeviceType>
FixExaDEMContactHistoryKokkos<DeviceType>::FixExaDEMContactHistoryKokkos(LAMMPS *lmp, int narg,
                                                                          char **arg) :
    FixExaDEMContactHistory(lmp, narg, arg)
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;

  // The partner arrays become Kokkos views (the host arrays alias their host side).
  memory->destroy(npartner);
  memory->sfree(partner);
  memory->sfree(valuepartner);
  npartner = nullptr;
  partner = nullptr;
  valuepartner = nullptr;
  capacity = 0;
  npairs_max = 0;
  grow_partners(atom->nmax, 8);
  for (int i = 0; i < atom->nlocal; i++) npartner[i] = 0;

  // Restart files name the plain style: they are read by plain and /kk runs alike.
  delete[] style;
  style = utils::strdup("EXADEM/HISTORY");
}

template <class DeviceType> FixExaDEMContactHistoryKokkos<DeviceType>::~FixExaDEMContactHistoryKokkos()
{
  if (copymode) return;
  memoryKK->destroy_kokkos(k_npartner, npartner);
  memoryKK->destroy_kokkos(k_partner, partner);
  memoryKK->destroy_kokkos(k_valuepartner, valuepartner);
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void FixExaDEMContactHistoryKokkos<DeviceType>::init()
{
  FixExaDEMContactHistory::init();

  // the sphere history's transfer rule (the /kk styles are sphere styles), a sign per value
  d_transfer_sign = typename ArrayTypes<DeviceType>::t_float_1d("exadem/history:sign", dnum);
  auto h_sign = Kokkos::create_mirror_view(d_transfer_sign);
  for (int k = 0; k < dnum; k++) h_sign(k) = ExaDEM::sphere_history_mirror_sign(k);
  Kokkos::deep_copy(d_transfer_sign, h_sign);
}

/* ----------------------------------------------------------------------
   per-atom partner rows: nmax atoms of at least cap partners, contents kept
------------------------------------------------------------------------- */

template <class DeviceType>
void FixExaDEMContactHistoryKokkos<DeviceType>::grow_partners(int nmax, int cap)
{
  k_npartner.sync_host();
  k_partner.sync_host();
  k_valuepartner.sync_host();
  capacity = MAX(capacity, cap);
  memoryKK->grow_kokkos(k_npartner, npartner, nmax, "exadem/history:npartner");
  memoryKK->grow_kokkos(k_partner, partner, nmax, capacity, "exadem/history:partner");
  memoryKK->grow_kokkos(k_valuepartner, valuepartner, nmax, dnum * capacity,
                        "exadem/history:valuepartner");
  k_npartner.modify_host();
  k_partner.modify_host();
  k_valuepartner.modify_host();
}

template <class DeviceType> void FixExaDEMContactHistoryKokkos<DeviceType>::grow_arrays(int nmax)
{
  grow_partners(nmax, capacity);
}

template <class DeviceType> int FixExaDEMContactHistoryKokkos<DeviceType>::max_partner_count(int n)
{
  auto d_npartner = k_npartner.template view<DeviceType>();
  int most = 0;
  Kokkos::parallel_reduce(
      Kokkos::RangePolicy<DeviceType>(0, n),
      KOKKOS_LAMBDA(int i, int &m) { m = d_npartner(i) > m ? d_npartner(i) : m; },
      Kokkos::Max<int>(most));
  return most;
}

/* ----------------------------------------------------------------------
   copy the history of the contacts in the neighbor lists to the atoms (both
   atoms of a pair keep it, the second with the transfer rule applied), before
   atoms migrate, the neighbor lists are rebuilt or a restart file is written
------------------------------------------------------------------------- */

template <class DeviceType> void FixExaDEMContactHistoryKokkos<DeviceType>::pre_exchange()
{
  if (!pair->list || nall_neigh == 0) return;
  atomKK->sync(execution_space, TAG_MASK);
  k_offset.template sync<DeviceType>();
  k_firstflag.template sync<DeviceType>();
  k_firstvalue.template sync<DeviceType>();
  k_npartner.template sync<DeviceType>();
  k_partner.template sync<DeviceType>();
  k_valuepartner.template sync<DeviceType>();

  auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(pair->list);
  const auto d_ilist = k_list->d_ilist;
  const auto d_numneigh = k_list->d_numneigh;
  const auto d_neighbors = k_list->d_neighbors;
  const auto d_offset = k_offset.template view<DeviceType>();
  const auto d_flag = k_firstflag.template view<DeviceType>();
  const auto d_value = k_firstvalue.template view<DeviceType>();
  const auto d_tag = atomKK->k_tag.template view<DeviceType>();
  const auto d_sign = d_transfer_sign;
  const int inum = pair->list->inum;
  const int nlocal = nlocal_neigh;
  const int nv = dnum;
  // with newton on a pair with a ghost is listed on one rank only: the ghost's
  // copy goes to its owner by reverse communication
  const bool to_ghosts = newton_pair;
  const auto all = std::make_pair(0, nall_neigh);

  // count the partners of each atom
  auto d_npartner = k_npartner.template view<DeviceType>();
  Kokkos::deep_copy(Kokkos::subview(d_npartner, all), 0);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, inum), KOKKOS_LAMBDA(int ii) {
        const int i = d_ilist(ii);
        for (int jj = 0; jj < d_numneigh(i); jj++) {
          if (!d_flag(d_offset(i) + jj)) continue;
          const int j = d_neighbors(i, jj) & NEIGHMASK;
          Kokkos::atomic_increment(&d_npartner(i));
          if (to_ghosts || j < nlocal) Kokkos::atomic_increment(&d_npartner(j));
        }
      });
  k_npartner.template modify<DeviceType>();
  int most;
  if (to_ghosts) {
    k_npartner.sync_host();
    commflag = COMM_NPARTNER;
    ExaDEM::reverse_comm_fix(comm, this);
    k_npartner.modify_host();
    most = 0;
    for (int i = 0; i < nall_neigh; i++) most = MAX(most, npartner[i]);
  } else {
    most = max_partner_count(nall_neigh);
  }
  if (most > capacity) grow_partners(atom->nmax, most + 4);

  // fill the rows
  k_npartner.template sync<DeviceType>();
  k_partner.template sync<DeviceType>();
  k_valuepartner.template sync<DeviceType>();
  d_npartner = k_npartner.template view<DeviceType>();
  const auto d_partner = k_partner.template view<DeviceType>();
  const auto d_valuepartner = k_valuepartner.template view<DeviceType>();
  Kokkos::deep_copy(Kokkos::subview(d_npartner, all), 0);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, inum), KOKKOS_LAMBDA(int ii) {
        const int i = d_ilist(ii);
        for (int jj = 0; jj < d_numneigh(i); jj++) {
          const int pair_index = d_offset(i) + jj;
          if (!d_flag(pair_index)) continue;
          const int j = d_neighbors(i, jj) & NEIGHMASK;
          int m = Kokkos::atomic_fetch_add(&d_npartner(i), 1);
          d_partner(i, m) = d_tag(j);
          for (int k = 0; k < nv; k++) d_valuepartner(i, nv * m + k) = d_value(nv * pair_index + k);
          if (to_ghosts || j < nlocal) {
            m = Kokkos::atomic_fetch_add(&d_npartner(j), 1);
            d_partner(j, m) = d_tag(i);
            for (int k = 0; k < nv; k++)
              d_valuepartner(j, nv * m + k) = d_sign(k) * d_value(nv * pair_index + k);
          }
        }
      });
  k_npartner.template modify<DeviceType>();
  k_partner.template modify<DeviceType>();
  k_valuepartner.template modify<DeviceType>();

  k_npartner.sync_host();
  if (to_ghosts) {
    k_partner.sync_host();
    k_valuepartner.sync_host();
    commflag = COMM_PERPARTNER;
    ExaDEM::reverse_comm_fix_variable(comm, this);
    k_npartner.modify_host();
    k_partner.modify_host();
    k_valuepartner.modify_host();
  }

  maxpartner = 0;
  for (int i = 0; i < nlocal_neigh; i++) maxpartner = MAX(maxpartner, npartner[i]);
  update_exchange_size();
  // atoms added since the lists were built have no partners
  for (int i = nlocal_neigh; i < atom->nlocal; i++) npartner[i] = 0;
}

/* ----------------------------------------------------------------------
   fill the per-neighbor history of the new lists from the atoms' partners
------------------------------------------------------------------------- */

template <class DeviceType> void FixExaDEMContactHistoryKokkos<DeviceType>::setup_post_neighbor()
{
  post_neighbor();
}

template <class DeviceType> void FixExaDEMContactHistoryKokkos<DeviceType>::post_neighbor()
{
  const int nlocal = atom->nlocal;
  nlocal_neigh = nlocal;
  nall_neigh = nlocal + atom->nghost;

  auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(pair->list);
  const auto d_ilist = k_list->d_ilist;
  const auto d_numneigh = k_list->d_numneigh;
  const auto d_neighbors = k_list->d_neighbors;
  const int inum = pair->list->inum;

  // where each atom's neighbor pairs start
  if ((int) k_offset.extent(0) < nall_neigh + 1) {
    k_offset = DAT::tdual_int_1d("exadem/history:offset", atom->nmax + 1);
    maxatom = 0;    // the host row pointers follow
  }
  auto d_offset = k_offset.template view<DeviceType>();
  npairs = 0;
  Kokkos::parallel_scan(
      Kokkos::RangePolicy<DeviceType>(0, inum),
      KOKKOS_LAMBDA(int ii, int &sum, bool final) {
        const int i = d_ilist(ii);
        if (final) d_offset(i) = sum;
        sum += d_numneigh(i);
      },
      npairs);
  k_offset.template modify<DeviceType>();
  if (npairs > npairs_max) {
    npairs_max = npairs + npairs / 5 + 64;
    k_firstflag = DAT::tdual_int_1d("exadem/history:flag", npairs_max);
    k_firstvalue = DAT::tdual_float_1d("exadem/history:value", (size_t) npairs_max * dnum);
    k_pair_i = k_pair_j = DAT::tdual_int_1d();
    maxatom = 0;
  }
  // host row pointers for host code (compute exadem/contacts, pair single)
  if (maxatom < nlocal) {
    maxatom = atom->nmax;
    memory->sfree(firstflag);
    memory->sfree(firstvalue);
    firstflag = (int **) memory->smalloc(maxatom * sizeof(int *), "exadem/history:firstflag");
    firstvalue = (double **) memory->smalloc(maxatom * sizeof(double *), "exadem/history:firstvalue");
  }
  k_offset.sync_host();
  for (int i = 0; i < nlocal; i++) {    // (rows of atoms outside the list go unused)
    firstflag[i] = k_firstflag.h_view.data() + k_offset.h_view(i);
    firstvalue[i] = k_firstvalue.h_view.data() + (size_t) dnum * k_offset.h_view(i);
  }

  atomKK->sync(execution_space, TAG_MASK);
  k_npartner.template sync<DeviceType>();
  k_partner.template sync<DeviceType>();
  k_valuepartner.template sync<DeviceType>();
  const auto d_flag = k_firstflag.template view<DeviceType>();
  const auto d_value = k_firstvalue.template view<DeviceType>();
  const auto d_tag = atomKK->k_tag.template view<DeviceType>();
  const auto d_npartner = k_npartner.template view<DeviceType>();
  const auto d_partner = k_partner.template view<DeviceType>();
  const auto d_valuepartner = k_valuepartner.template view<DeviceType>();
  const int nv = dnum;
  const int keep_all = pair->beyond_contact;
  const bool flat = flat_pairs;
  if (flat && (int) k_pair_i.extent(0) < npairs_max) {
    k_pair_i = DAT::tdual_int_1d("exadem/history:pair_i", npairs_max);
    k_pair_j = DAT::tdual_int_1d("exadem/history:pair_j", npairs_max);
  }
  const auto d_pair_i = k_pair_i.template view<DeviceType>();
  const auto d_pair_j = k_pair_j.template view<DeviceType>();

  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, inum), KOKKOS_LAMBDA(int ii) {
        const int i = d_ilist(ii);
        const int np = d_npartner(i);
        const int first = d_offset(i);
        for (int jj = 0; jj < d_numneigh(i); jj++) {
          const int jraw = d_neighbors(i, jj);
          if (flat) {
            d_pair_i(first + jj) = i;
            d_pair_j(first + jj) = jraw & NEIGHMASK;
          }
          // kept: overlapping at the build (history bit) or any pair when the
          // pair style keeps flags beyond contact
          const int kept = ((jraw >> ExaDEM::TOUCHING_SHIFT) & ExaDEM::TOUCHING_MASK) | keep_all;
          const tagint jtag = d_tag(jraw & NEIGHMASK);
          int m = np;
          if (kept)
            for (m = 0; m < np; m++)
              if (d_partner(i, m) == jtag) break;
          d_flag(first + jj) = m < np;
          for (int k = 0; k < nv; k++)
            d_value(nv * (first + jj) + k) = m < np ? d_valuepartner(i, nv * m + k) : 0.0;
        }
      });
  k_firstflag.template modify<DeviceType>();
  k_firstvalue.template modify<DeviceType>();
  if (flat) {
    k_pair_i.template modify<DeviceType>();
    k_pair_j.template modify<DeviceType>();
  }
}

template <class DeviceType> void FixExaDEMContactHistoryKokkos<DeviceType>::sync_to_host()
{
  k_offset.sync_host();
  k_firstflag.sync_host();
  k_firstvalue.sync_host();
}

/* ----------------------------------------------------------------------
   per-atom arrays on the host: sorting, migration, restart files
------------------------------------------------------------------------- */

template <class DeviceType>
void FixExaDEMContactHistoryKokkos<DeviceType>::copy_arrays(int i, int j, int /*delflag*/)
{
  k_npartner.sync_host();
  k_partner.sync_host();
  k_valuepartner.sync_host();
  npartner[j] = npartner[i];
  for (int m = 0; m < npartner[i]; m++) partner[j][m] = partner[i][m];
  memcpy(valuepartner[j], valuepartner[i], sizeof(double) * dnum * npartner[i]);
  k_npartner.modify_host();
  k_partner.modify_host();
  k_valuepartner.modify_host();
}

template <class DeviceType> void FixExaDEMContactHistoryKokkos<DeviceType>::set_arrays(int i)
{
  k_npartner.sync_host();
  npartner[i] = 0;
  k_npartner.modify_host();
}

template <class DeviceType>
int FixExaDEMContactHistoryKokkos<DeviceType>::pack_exchange(int i, double *buf)
{
  k_npartner.sync_host();
  k_partner.sync_host();
  k_valuepartner.sync_host();
  return FixExaDEMContactHistory::pack_exchange(i, buf);
}

// atom i's partners from buf (count, then tag and values of each); returns the
// values read
template <class DeviceType>
int FixExaDEMContactHistoryKokkos<DeviceType>::unpack_partners(int i, const double *buf)
{
  const int n = static_cast<int>(buf[0]);
  if (n > capacity) grow_partners(atom->nmax, n + 4);
  k_npartner.sync_host();
  k_partner.sync_host();
  k_valuepartner.sync_host();
  int m = 1;
  npartner[i] = n;
  for (int p = 0; p < n; p++) {
    partner[i][p] = static_cast<tagint>(buf[m++]);
    memcpy(&valuepartner[i][dnum * p], &buf[m], sizeof(double) * dnum);
    m += dnum;
  }
  maxpartner = MAX(maxpartner, n);
  k_npartner.modify_host();
  k_partner.modify_host();
  k_valuepartner.modify_host();
  return m;
}

template <class DeviceType>
int FixExaDEMContactHistoryKokkos<DeviceType>::unpack_exchange(int nlocal, double *buf)
{
  return unpack_partners(nlocal, buf);
}

template <class DeviceType>
int FixExaDEMContactHistoryKokkos<DeviceType>::pack_restart(int i, double *buf)
{
  k_npartner.sync_host();
  k_partner.sync_host();
  k_valuepartner.sync_host();
  return FixExaDEMContactHistory::pack_restart(i, buf);
}

template <class DeviceType>
void FixExaDEMContactHistoryKokkos<DeviceType>::unpack_restart(int nlocal, int nth)
{
  // the values of this fix among the atom's restart values: see FixNeighHistory
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;    // (the size of this fix's values)
  unpack_partners(nlocal, &extra[nlocal][m]);
}

template <class DeviceType> double FixExaDEMContactHistoryKokkos<DeviceType>::memory_usage()
{
  double bytes = (double) k_firstflag.extent(0) * sizeof(int);
  bytes += (double) k_firstvalue.extent(0) * sizeof(double);
  bytes += (double) k_offset.extent(0) * sizeof(int);
  bytes += (double) (k_pair_i.extent(0) + k_pair_j.extent(0)) * sizeof(int);
  bytes += (double) k_npartner.extent(0) * sizeof(int);
  bytes += (double) k_partner.extent(0) * k_partner.extent(1) * sizeof(tagint);
  bytes += (double) k_valuepartner.extent(0) * k_valuepartner.extent(1) * sizeof(double);
  return bytes;
}

namespace LAMMPS_NS {
template class FixExaDEMContactHistoryKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class FixExaDEMContactHistoryKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
