/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: common part of the exadem wall fixes on Kokkos
------------------------------------------------------------------------- */

#include "fix_exadem_wall_kokkos.h"

#include "atom_vec_polyhedron.h"
#include "exadem_checks.h"
#include "exadem_kokkos.h"
#include "exadem_wall_contact.h"
#include "fix_exadem_wall_cylinder.h"
#include "fix_exadem_wall_mesh.h"
#include "fix_exadem_wall_plane.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "error.h"
#include "memory_kokkos.h"
#include "update.h"

#include <Kokkos_UniqueToken.hpp>

using namespace LAMMPS_NS;
using ExaDEM::Vec3;

/* ----------------------------------------------------------------------
   The contact loop: one atom per work item, each against every surface. Only
   the atom's own work item writes its force, torque and history.
------------------------------------------------------------------------- */

template <class DeviceType, class Surface, bool ROLLING, bool VATOM> struct ExaDEMWallLoop {
  typedef DeviceType device_type;
  typedef ExaDEMWallSums value_type;
  ExaDEMWallLoopData<DeviceType> a;
  Surface wall;
  int nsurf;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, ExaDEMWallSums &sum) const
  {
    if (!(a.mask(i) & a.groupbit)) return;
    const Vec3 xi = {a.x(i, 0), a.x(i, 1), a.x(i, 2)};
    for (int s = 0; s < nsurf; s++) {
      double *h = &a.history(i, s * a.nhist);
      Vec3 n;
      const double dn = wall.overlap(xi, a.radius(i), s, false, n);
      if (!ExaDEM::wall_in_play(a.law, dn, h)) continue;
      const Vec3 vi = {a.v(i, 0), a.v(i, 1), a.v(i, 2)};
      const Vec3 wi = {a.omega(i, 0), a.omega(i, 1), a.omega(i, 2)};
      ExaDEM::WallContactForce out;
      ExaDEM::wall_contact<true>(a.law, wall, s, xi, a.radius(i), dn, n, xi, vi, wi, a.rmass(i), a.dt,
                           a.update_history, ROLLING, false, h, out);
      a.template apply<VATOM>(i, xi, out, sum);
    }
  }
};

/* ---------------------------------------------------------------------- */

template <class DeviceType, class PlainWall>
FixExaDEMWallKokkos<DeviceType, PlainWall>::FixExaDEMWallKokkos(LAMMPS *lmp, int narg, char **arg) :
    PlainWall(require_kokkos(lmp, fmt::format("fix {} {}", arg[0], arg[2])), narg, arg)
{
  // messages name this style (a suffix, -sf kk, gives it only after construction)
  if (!utils::strmatch(this->style, "/kk"))
    this->where += std::is_same<DeviceType, LMPHostType>::value &&
            !std::is_same<DeviceType, LMPDeviceType>::value
        ? "/kk/host"
        : "/kk";
  this->kokkosable = 1;
  this->atomKK = (AtomKokkos *) this->atom;
  plain_polyhedra = polyhedron_atoms(this->atom) != nullptr;
  if (plain_polyhedra) {    // (the plain fix's history, all data read and written on the host)
    this->execution_space = Host;
    nvalues = 0;
    return;
  }
  this->execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  this->datamask_read = X_MASK | V_MASK | OMEGA_MASK | F_MASK | TORQUE_MASK | MASK_MASK |
      RMASS_MASK | RADIUS_MASK;
  this->datamask_modify = F_MASK | TORQUE_MASK;

  // the history becomes a Kokkos view, a row per atom
  nvalues = this->nsurfaces() * this->nhist;
  grow_arrays(this->atom->nmax);
  for (int i = 0; i < this->atom->nmax; i++) set_arrays(i);
}

template <class DeviceType, class PlainWall>
FixExaDEMWallKokkos<DeviceType, PlainWall>::~FixExaDEMWallKokkos()
{
  if (this->copymode || plain_polyhedra) return;
  this->memoryKK->destroy_kokkos(k_history, history);
  history = nullptr;
}

// Restart files name the plain style, so plain and /kk runs read each other's: the
// name is set after the suffix is given and before the restart data are matched.
template <class DeviceType, class PlainWall>
void FixExaDEMWallKokkos<DeviceType, PlainWall>::post_constructor()
{
  std::string plain = this->style;
  plain = plain.substr(0, plain.find("/kk"));
  delete[] this->style;
  this->style = utils::strdup(plain);
}

// the plain fix's set-up work reads host data: the masses for the collision
// time, the positions for the side each atom starts on
template <class DeviceType, class PlainWall> void FixExaDEMWallKokkos<DeviceType, PlainWall>::init()
{
  this->atomKK->sync(Host, MASK_MASK | RMASS_MASK);
  PlainWall::init();
}

template <class DeviceType, class PlainWall> void FixExaDEMWallKokkos<DeviceType, PlainWall>::setup(int vflag)
{
  this->atomKK->sync(Host, X_MASK | MASK_MASK | RADIUS_MASK | TAG_MASK);
  PlainWall::setup(vflag);
}

/* ---------------------------------------------------------------------- */

template <class DeviceType, class PlainWall>
void FixExaDEMWallKokkos<DeviceType, PlainWall>::post_force(int vflag)
{
  if (plain_polyhedra) {
    this->atomKK->sync(Host, this->datamask_read);
    PlainWall::post_force(vflag);
    this->atomKK->modified(Host, this->datamask_modify);
    return;
  }
  this->v_init(vflag);
  this->reduced = 0;
  this->move_to(this->update->ntimestep);

  AtomKokkos *atomKK = this->atomKK;
  atomKK->sync(this->execution_space, this->datamask_read);
  atomKK->modified(this->execution_space, this->datamask_modify);
  k_history.template sync<DeviceType>();
  k_history.template modify<DeviceType>();
  const int nlocal = this->atom->nlocal;
  const bool vatom_asked = this->vflag_atom;
  if (vatom_asked) d_vatom = typename ArrayTypes<DeviceType>::t_virial_array("exadem/wall:vatom", nlocal);
  const ExaDEMWallSums sums = contact_sums(vatom_asked);

  this->energy = sums.energy;
  for (int k = 0; k < 6; k++) this->wall_load[k] = sums.load[k];
  if (this->vflag_global)
    for (int k = 0; k < 6; k++) this->virial[k] += sums.virial[k];
  if (vatom_asked) {    // (only on the steps a per-atom virial is asked for)
    auto h_vatom = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d_vatom);
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 6; k++) this->vatom[i][k] += h_vatom(i, k);
  }
}

// (bodies by small chunks, as threads come free: a body flat on the wall has many
// contacts, one in flight none)
template <class DeviceType, class PlainWall>
void FixExaDEMWallKokkos<DeviceType, PlainWall>::for_each_near(
    int n, const std::function<void(int, typename PlainWall::WallShare &)> &body)
{
  Kokkos::Experimental::UniqueToken<LMPHostType> token;
  if ((int) this->shares.size() < token.size()) this->shares.resize(token.size());
  Kokkos::RangePolicy<LMPHostType, Kokkos::Schedule<Kokkos::Dynamic>> bodies(0, n);
  bodies.set_chunk_size(8);
  Kokkos::parallel_for(bodies, [&](const int k) {
    const int t = token.acquire();
    body(k, this->shares[t]);
    token.release(t);
  });
}

template <class DeviceType, class PlainWall>
ExaDEMWallLoopData<DeviceType> FixExaDEMWallKokkos<DeviceType, PlainWall>::loop_data() const
{
  AtomKokkos *atomKK = this->atomKK;
  ExaDEMWallLoopData<DeviceType> a;
  a.x = atomKK->k_x.template view<DeviceType>();
  a.v = atomKK->k_v.template view<DeviceType>();
  a.omega = atomKK->k_omega.template view<DeviceType>();
  a.f = atomKK->k_f.template view<DeviceType>();
  a.torque = atomKK->k_torque.template view<DeviceType>();
  a.radius = atomKK->k_radius.template view<DeviceType>();
  a.rmass = atomKK->k_rmass.template view<DeviceType>();
  a.mask = atomKK->k_mask.template view<DeviceType>();
  a.history = k_history.template view<DeviceType>();
  a.vatom = d_vatom;
  a.ref = this->reference_point();
  a.law = this->law;
  a.dt = this->update->dt;
  a.groupbit = this->groupbit;
  a.nhist = this->nhist;
  a.update_history = !this->update->setupflag;
  return a;
}

// one loop type per choice of rolling resistance and per-atom virial
template <class DeviceType, class PlainWall>
ExaDEMWallSums FixExaDEMWallSurfaceKokkos<DeviceType, PlainWall>::contact_sums(bool vatom_asked)
{
  typedef decltype(this->surface()) Surface;
  auto run = [&](auto rolling, auto vatom) {
    ExaDEMWallLoop<DeviceType, Surface, decltype(rolling)::value, decltype(vatom)::value> loop;
    loop.a = this->loop_data();
    loop.wall = this->surface();
    loop.nsurf = this->nsurfaces();
    ExaDEMWallSums sums;
    Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType>(0, this->atom->nlocal), loop, sums);
    return sums;
  };
  using yes = std::true_type;
  using no = std::false_type;
  if (this->law.kr > 0.0) return vatom_asked ? run(yes(), yes()) : run(yes(), no());
  return vatom_asked ? run(no(), yes()) : run(no(), no());
}

/* ----------------------------------------------------------------------
   per-atom history on the host: sorting, migration, restart files
------------------------------------------------------------------------- */

template <class DeviceType, class PlainWall>
void FixExaDEMWallKokkos<DeviceType, PlainWall>::grow_arrays(int nmax)
{
  if (plain_polyhedra) return PlainWall::grow_arrays(nmax);
  k_history.sync_host();
  this->memoryKK->grow_kokkos(k_history, history, nmax, nvalues, "exadem/wall:history");
  k_history.modify_host();
}

// only a polyhedron's vertices bring more keys, and polyhedra are refused
template <class DeviceType, class PlainWall>
void FixExaDEMWallKokkos<DeviceType, PlainWall>::set_keys(int n)
{
  if (plain_polyhedra) return PlainWall::set_keys(n);
  ExaDEM::error_one(this->lmp, FLERR, "{}: contacts at {} balls per atom are those of polyhedra "
                    "(this style has {}); polyhedra use the plain style", this->where,
                    n / this->nsurfaces(), 1);
}

template <class DeviceType, class PlainWall>
const double *FixExaDEMWallKokkos<DeviceType, PlainWall>::stored_contact(int i, int key) const
{
  if (plain_polyhedra) return PlainWall::stored_contact(i, key);
  const double *h = &history[i][key * this->nhist];
  return h[ExaDEM::WALL_FLAG] != 0.0 ? h : nullptr;    // (a row without the flag is zeros)
}

template <class DeviceType, class PlainWall>
double *FixExaDEMWallKokkos<DeviceType, PlainWall>::new_contact(int i, int key)
{
  if (plain_polyhedra) return PlainWall::new_contact(i, key);
  double *h = &history[i][key * this->nhist];
  for (int k = 0; k < this->nhist; k++) h[k] = 0.0;
  return h;
}

template <class DeviceType, class PlainWall>
bool FixExaDEMWallKokkos<DeviceType, PlainWall>::has_contacts(int i) const
{
  if (plain_polyhedra) return PlainWall::has_contacts(i);
  for (int key = 0; key < this->nsurfaces(); key++)
    if (stored_contact(i, key)) return true;
  return false;
}

template <class DeviceType, class PlainWall>
void FixExaDEMWallKokkos<DeviceType, PlainWall>::clear_contacts(int i)
{
  if (plain_polyhedra) return PlainWall::clear_contacts(i);
  for (int k = 0; k < nvalues; k++) history[i][k] = 0.0;
}

template <class DeviceType, class PlainWall>
void FixExaDEMWallKokkos<DeviceType, PlainWall>::copy_arrays(int i, int j, int delflag)
{
  if (plain_polyhedra) return PlainWall::copy_arrays(i, j, delflag);
  k_history.sync_host();
  for (int k = 0; k < nvalues; k++) history[j][k] = history[i][k];
  k_history.modify_host();
}

template <class DeviceType, class PlainWall>
void FixExaDEMWallKokkos<DeviceType, PlainWall>::set_arrays(int i)
{
  if (plain_polyhedra) return PlainWall::set_arrays(i);
  k_history.sync_host();
  clear_contacts(i);
  k_history.modify_host();
}

template <class DeviceType, class PlainWall>
int FixExaDEMWallKokkos<DeviceType, PlainWall>::size_restart(int i)
{
  k_history.sync_host();
  return PlainWall::size_restart(i);
}

template <class DeviceType, class PlainWall>
int FixExaDEMWallKokkos<DeviceType, PlainWall>::maxsize_restart()
{
  k_history.sync_host();
  return PlainWall::maxsize_restart();
}

template <class DeviceType, class PlainWall>
double FixExaDEMWallKokkos<DeviceType, PlainWall>::memory_usage()
{
  if (plain_polyhedra) return PlainWall::memory_usage();
  return (double) this->atom->nmax * nvalues * sizeof(double);
}

template <class DeviceType, class PlainWall>
int FixExaDEMWallKokkos<DeviceType, PlainWall>::pack_exchange(int i, double *buf)
{
  k_history.sync_host();
  return PlainWall::pack_exchange(i, buf);
}

template <class DeviceType, class PlainWall>
int FixExaDEMWallKokkos<DeviceType, PlainWall>::unpack_exchange(int nlocal, double *buf)
{
  k_history.sync_host();
  const int n = PlainWall::unpack_exchange(nlocal, buf);
  k_history.modify_host();
  return n;
}

template <class DeviceType, class PlainWall>
int FixExaDEMWallKokkos<DeviceType, PlainWall>::pack_restart(int i, double *buf)
{
  k_history.sync_host();
  return PlainWall::pack_restart(i, buf);
}

template <class DeviceType, class PlainWall>
void FixExaDEMWallKokkos<DeviceType, PlainWall>::unpack_restart(int nlocal, int nth)
{
  k_history.sync_host();
  PlainWall::unpack_restart(nlocal, nth);
  k_history.modify_host();
}

namespace LAMMPS_NS {
template class FixExaDEMWallKokkos<LMPDeviceType, FixExaDEMWallPlane>;
template class FixExaDEMWallKokkos<LMPDeviceType, FixExaDEMWallCylinder>;
template class FixExaDEMWallKokkos<LMPDeviceType, FixExaDEMWallMesh>;
template class FixExaDEMWallSurfaceKokkos<LMPDeviceType, FixExaDEMWallPlane>;
template class FixExaDEMWallSurfaceKokkos<LMPDeviceType, FixExaDEMWallCylinder>;
#ifdef LMP_KOKKOS_GPU
template class FixExaDEMWallKokkos<LMPHostType, FixExaDEMWallPlane>;
template class FixExaDEMWallKokkos<LMPHostType, FixExaDEMWallCylinder>;
template class FixExaDEMWallKokkos<LMPHostType, FixExaDEMWallMesh>;
template class FixExaDEMWallSurfaceKokkos<LMPHostType, FixExaDEMWallPlane>;
template class FixExaDEMWallSurfaceKokkos<LMPHostType, FixExaDEMWallCylinder>;
#endif
}    // namespace LAMMPS_NS
