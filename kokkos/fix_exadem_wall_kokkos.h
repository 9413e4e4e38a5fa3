/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: common part of the exadem wall fixes on Kokkos (not a style)

   FixExaDEMWallKokkos<DeviceType, PlainWall> is the plain wall fix PlainWall
   (its arguments, geometry, motion, restart data and reports) with the contact
   loop run where the atoms live: the history is a Kokkos view of one row per
   atom, whose host side the plain fix's migration and restart code uses, and
   the contact itself is exadem_wall_contact.h's, as in the plain fix. Energy,
   wall load and virial come back in one reduction. The loop is the subclass's
   (contact_sums()): FixExaDEMWallSurfaceKokkos hands the wall's surface
   (exadem_wall_surfaces.h) to the device by value each step.

   On polyhedra (atom_style polyhedron/kk) the fix is the plain one, on the
   host: its contacts at the vertex balls keep the plain fix's history, and
   its loop over the bodies runs on the host's threads (for_each_near()).
------------------------------------------------------------------------- */

#ifndef LMP_FIX_EXADEM_WALL_KOKKOS_H
#define LMP_FIX_EXADEM_WALL_KOKKOS_H

#include "exadem_wall_contact.h"

#include "kokkos_type.h"

namespace LAMMPS_NS {

// What one step of the loop sums over the atoms.
struct ExaDEMWallSums {
  double energy, load[6], virial[6];
  KOKKOS_INLINE_FUNCTION ExaDEMWallSums() : energy(0.0)
  {
    for (int k = 0; k < 6; k++) load[k] = virial[k] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const ExaDEMWallSums &o)
  {
    energy += o.energy;
    for (int k = 0; k < 6; k++) {
      load[k] += o.load[k];
      virial[k] += o.virial[k];
    }
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile ExaDEMWallSums &o) volatile
  {
    energy += o.energy;
    for (int k = 0; k < 6; k++) {
      load[k] += o.load[k];
      virial[k] += o.virial[k];
    }
  }
};

// What a wall's contact loop reads and writes of the atoms, and the law: each work
// item applies the contacts of its own atom only.
template <class DeviceType> struct ExaDEMWallLoopData {
  typedef ArrayTypes<DeviceType> AT;
  typename AT::t_x_array_randomread x;
  typename AT::t_v_array_randomread v, omega;
  typename AT::t_f_array f, torque;
  typename AT::t_float_1d_randomread radius, rmass;
  typename AT::t_int_1d_randomread mask;
  typename AT::t_float_2d history;
  typename AT::t_virial_array vatom;
  ExaDEM::Vec3 ref;    // (the torque on the wall is taken about it)
  ExaDEM::ContactParams law;
  double dt;
  int groupbit, nhist;
  bool update_history;

  // the force and torque of contact out on atom i (centered at xi), into sum
  template <bool VATOM>
  KOKKOS_INLINE_FUNCTION void apply(int i, ExaDEM::Vec3 xi, const ExaDEM::WallContactForce &out,
                                    ExaDEMWallSums &sum) const
  {
    f(i, 0) += out.force.x;
    f(i, 1) += out.force.y;
    f(i, 2) += out.force.z;
    torque(i, 0) += out.torque.x;
    torque(i, 1) += out.torque.y;
    torque(i, 2) += out.torque.z;
    sum.energy += out.energy;
    double vir[6];
    ExaDEM::wall_load_and_virial(out, xi, ref, sum.load, vir);
    for (int k = 0; k < 6; k++) {
      sum.virial[k] += vir[k];
      if (VATOM) vatom(i, k) += vir[k];
    }
  }
};

template <class DeviceType, class PlainWall> class FixExaDEMWallKokkos : public PlainWall {
 public:
  FixExaDEMWallKokkos(class LAMMPS *, int, char **);
  ~FixExaDEMWallKokkos() override;
  void post_constructor() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

 protected:
  // dense: every atom has a row of nsurfaces() contacts (spheres only)
  const double *stored_contact(int i, int key) const override;
  double *new_contact(int i, int key) override;
  void clear_contacts(int i) override;
  void set_keys(int) override;
  bool has_contacts(int i) const override;

  // One step's contact loop over the local atoms (their data and the history on
  // the device, the wall where it stands now), and its sums.
  virtual ExaDEMWallSums contact_sums(bool vatom_asked) = 0;
  ExaDEMWallLoopData<DeviceType> loop_data() const;

  // polyhedra: every call goes to the plain fix, on the host, whose loop over the
  // bodies near the wall this runs on the host's threads
  bool plain_polyhedra;
  void for_each_near(int n, const std::function<void(int, typename PlainWall::WallShare &)> &body) override;
  DAT::tdual_float_2d k_history;
  double **history = nullptr;    // its host side
  int nvalues;                   // per atom
  typename ArrayTypes<DeviceType>::t_virial_array d_vatom;    // when per-atom virial is asked
};

// A wall of analytic surfaces, each asked by every atom.
template <class DeviceType, class PlainWall>
class FixExaDEMWallSurfaceKokkos : public FixExaDEMWallKokkos<DeviceType, PlainWall> {
 public:
  using FixExaDEMWallKokkos<DeviceType, PlainWall>::FixExaDEMWallKokkos;

 protected:
  ExaDEMWallSums contact_sums(bool vatom_asked) override;
};

}    // namespace LAMMPS_NS

#endif
