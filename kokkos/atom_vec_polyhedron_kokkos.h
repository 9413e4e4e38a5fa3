/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: atom_style polyhedron/kk

   atom_style polyhedron for runs with the KOKKOS package (-k on -sf kk): the
   same fields, data file columns and restart data, with LAMMPS's own per-atom
   arrays (positions, velocities, forces, radius, mass, omega, angmom, torque)
   in Kokkos dual views, so that Kokkos styles and LAMMPS's Kokkos
   communication and neighbor lists can run next to the polyhedron styles. The
   orientation and the scale stay host arrays: the styles that read them run on
   the host. Atoms travel by LAMMPS's classic (host) communication, which
   carries every field of the style's lists (the orientation of the ghosts at
   every step); the style sets it at init. Restart files name the plain style,
   so plain and /kk runs read each other's.
------------------------------------------------------------------------- */

#ifdef ATOM_CLASS
// clang-format off
AtomStyle(polyhedron/kk,AtomVecPolyhedronKokkos);
// clang-format on
#else

#ifndef LMP_ATOM_VEC_POLYHEDRON_KOKKOS_H
#define LMP_ATOM_VEC_POLYHEDRON_KOKKOS_H

#include "atom_vec_kokkos.h"
#include "atom_vec_polyhedron.h"
#include "kokkos_type.h"

namespace LAMMPS_NS {

class AtomVecPolyhedronKokkos : public AtomVecKokkos, public PolyhedronAtoms {
 public:
  AtomVecPolyhedronKokkos(class LAMMPS *);
  void process_args(int, char **) override;
  void init() override;
  void grow(int) override;
  void grow_pointers() override;

  void create_atom_post(int i) override { new_atom(lmp, i); }
  void data_atom_post(int i) override { check_data_atom(lmp, i); }
  int property_atom(ExaDEM::PropertyName name) override { return property_index(name); }
  void pack_property_atom(int index, double *buf, int nvalues, int groupbit) override
  {
    pack_property(lmp, index, buf, nvalues, groupbit);
  }

  // The host routines of the field lists (AtomVecKokkos's own move x and v only)
  int pack_comm(int n, int *list, double *buf, int pbc_flag, int *pbc) override
  {
    return AtomVec::pack_comm(n, list, buf, pbc_flag, pbc);
  }
  int pack_comm_vel(int n, int *list, double *buf, int pbc_flag, int *pbc) override
  {
    return AtomVec::pack_comm_vel(n, list, buf, pbc_flag, pbc);
  }
  void unpack_comm(int n, int first, double *buf) override { AtomVec::unpack_comm(n, first, buf); }
  void unpack_comm_vel(int n, int first, double *buf) override
  {
    AtomVec::unpack_comm_vel(n, first, buf);
  }
  int pack_reverse(int n, int first, double *buf) override { return AtomVec::pack_reverse(n, first, buf); }
  void unpack_reverse(int n, int *list, double *buf) override { AtomVec::unpack_reverse(n, list, buf); }
  void data_vel(int i, char **values) override { AtomVec::data_vel(i, values); }
  void pack_vel(double **buf) override { AtomVec::pack_vel(buf); }
  void write_vel(FILE *fp, int n, double **buf) override { AtomVec::write_vel(fp, n, buf); }

  void sync(ExecutionSpace space, unsigned int mask) override;
  void modified(ExecutionSpace space, unsigned int mask) override;
  void sync_overlapping_device(ExecutionSpace space, unsigned int mask) override;

  // Kokkos communication of atoms: not used (init chooses the classic one)
  int pack_border_kokkos(int, DAT::tdual_int_2d, DAT::tdual_xfloat_2d, int, int, int *,
                         ExecutionSpace) override;
  void unpack_border_kokkos(const int &, const int &, const DAT::tdual_xfloat_2d &,
                            ExecutionSpace) override;
  int pack_exchange_kokkos(const int &, DAT::tdual_xfloat_2d &, DAT::tdual_int_1d,
                           DAT::tdual_int_1d, ExecutionSpace, int, X_FLOAT, X_FLOAT) override;
  int unpack_exchange_kokkos(DAT::tdual_xfloat_2d &, int, int, int, X_FLOAT, X_FLOAT,
                             ExecutionSpace) override;

 private:
  void no_kokkos_comm(const char *what);
};

}    // namespace LAMMPS_NS

#endif
#endif
