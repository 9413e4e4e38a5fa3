/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: atom_style polyhedron/kk
------------------------------------------------------------------------- */

#include "atom_vec_polyhedron_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "error.h"
#include "exadem_kokkos.h"
#include "fix.h"
#include "kokkos.h"
#include "memory.h"
#include "memory_kokkos.h"
#include "modify.h"

#include <cstring>

using namespace LAMMPS_NS;

AtomVecPolyhedronKokkos::AtomVecPolyhedronKokkos(LAMMPS *lmp) :
    AtomVecKokkos(require_kokkos(lmp, "atom_style polyhedron/kk"))
{
  mass_type = PER_ATOM;
  molecular = Atom::ATOMIC;
  declare_arrays(atom);
  PolyhedronAtoms::set_fields(fields_grow, fields_copy, fields_comm, fields_comm_vel, fields_reverse,
                              fields_border, fields_border_vel, fields_exchange, fields_restart,
                              fields_create, fields_data_atom, fields_data_vel);
}

void AtomVecPolyhedronKokkos::process_args(int narg, char **arg)
{
  if (narg > 0) error->all(FLERR, "atom_style polyhedron/kk takes no arguments, got '{}'", arg[0]);
  setup_fields();
}

// Restart files name the plain style (a run under -sf kk reads it as this one, a
// plain run as the plain one): the name is set before any restart file is written,
// at the init write_restart calls. The classic communication is chosen before
// comm's init, which reads the choice.
void AtomVecPolyhedronKokkos::init()
{
  AtomVecKokkos::init();
  if (atom->avec == this && strcmp(atom->atom_style, "polyhedron") != 0) {
    delete[] atom->atom_style;
    atom->atom_style = utils::strdup("polyhedron");
  }
  lmp->kokkos->forward_comm_classic = 1;
  lmp->kokkos->reverse_comm_classic = 1;
  lmp->kokkos->exchange_comm_classic = 1;
  check_shapes(lmp);
}

void AtomVecPolyhedronKokkos::grow(int n)
{
  const int step = MAX(LMP_KOKKOS_AV_DELTA, nmax * 0.01);
  nmax = n == 0 ? nmax + step : n;
  atom->nmax = nmax;
  if (nmax < 0 || nmax > MAXSMALLINT) error->one(FLERR, "Per-processor system is too big");

  // (the views are resized where they are valid)
  atomKK->sync(Device, ALL_MASK);
  atomKK->modified(Device, ALL_MASK);
  memoryKK->grow_kokkos(atomKK->k_tag, atomKK->tag, nmax, "atom:tag");
  memoryKK->grow_kokkos(atomKK->k_type, atomKK->type, nmax, "atom:type");
  memoryKK->grow_kokkos(atomKK->k_mask, atomKK->mask, nmax, "atom:mask");
  memoryKK->grow_kokkos(atomKK->k_image, atomKK->image, nmax, "atom:image");
  memoryKK->grow_kokkos(atomKK->k_x, atomKK->x, nmax, "atom:x");
  memoryKK->grow_kokkos(atomKK->k_v, atomKK->v, nmax, "atom:v");
  memoryKK->grow_kokkos(atomKK->k_f, atomKK->f, nmax, "atom:f");
  memoryKK->grow_kokkos(atomKK->k_radius, atomKK->radius, nmax, "atom:radius");
  memoryKK->grow_kokkos(atomKK->k_rmass, atomKK->rmass, nmax, "atom:rmass");
  memoryKK->grow_kokkos(atomKK->k_omega, atomKK->omega, nmax, "atom:omega");
  memoryKK->grow_kokkos(atomKK->k_angmom, atomKK->angmom, nmax, "atom:angmom");
  memoryKK->grow_kokkos(atomKK->k_torque, atomKK->torque, nmax, "atom:torque");
  memory->grow(quat, nmax, 4, "atom:quat");
  memory->grow(scale, nmax, "atom:scale");

  for (int iextra = 0; iextra < atom->nextra_grow; iextra++)
    modify->fix[atom->extra_grow[iextra]]->grow_arrays(nmax);
  grow_pointers();
  atomKK->sync(Host, ALL_MASK);
}

// the pointers of the field lists' host routines
void AtomVecPolyhedronKokkos::grow_pointers()
{
  tag = atomKK->tag;
  type = atomKK->type;
  mask = atomKK->mask;
  image = atomKK->image;
  x = atomKK->x;
  v = atomKK->v;
  f = atomKK->f;
  h_x = atomKK->k_x.h_view;
  h_v = atomKK->k_v.h_view;
  h_f = atomKK->k_f.h_view;
}

/* ----------------------------------------------------------------------
   the dual views of the arrays named by mask
------------------------------------------------------------------------- */

template <class Op> static void for_each_array(AtomKokkos *a, unsigned int mask, Op op)
{
  if (mask & X_MASK) op(a->k_x);
  if (mask & V_MASK) op(a->k_v);
  if (mask & F_MASK) op(a->k_f);
  if (mask & TAG_MASK) op(a->k_tag);
  if (mask & TYPE_MASK) op(a->k_type);
  if (mask & MASK_MASK) op(a->k_mask);
  if (mask & IMAGE_MASK) op(a->k_image);
  if (mask & RADIUS_MASK) op(a->k_radius);
  if (mask & RMASS_MASK) op(a->k_rmass);
  if (mask & OMEGA_MASK) op(a->k_omega);
  if (mask & ANGMOM_MASK) op(a->k_angmom);
  if (mask & TORQUE_MASK) op(a->k_torque);
}

void AtomVecPolyhedronKokkos::sync(ExecutionSpace space, unsigned int mask)
{
  for_each_array(atomKK, mask, [&](auto &k) {
    if (space == Device)
      k.template sync<LMPDeviceType>();
    else
      k.template sync<LMPHostType>();
  });
}

void AtomVecPolyhedronKokkos::modified(ExecutionSpace space, unsigned int mask)
{
  for_each_array(atomKK, mask, [&](auto &k) {
    if (space == Device)
      k.template modify<LMPDeviceType>();
    else
      k.template modify<LMPHostType>();
  });
}

void AtomVecPolyhedronKokkos::sync_overlapping_device(ExecutionSpace space, unsigned int mask)
{
  for_each_array(atomKK, mask, [&](auto &k) {
    if (space == Device ? k.template need_sync<LMPDeviceType>() : k.template need_sync<LMPHostType>())
      perform_async_copy(k, space);
  });
}

/* ---------------------------------------------------------------------- */

void AtomVecPolyhedronKokkos::no_kokkos_comm(const char *what)
{
  error->one(FLERR, "atom_style polyhedron/kk: {} by Kokkos communication was asked for; the style "
             "moves atoms by the classic communication only", what);
}

int AtomVecPolyhedronKokkos::pack_border_kokkos(int, DAT::tdual_int_2d, DAT::tdual_xfloat_2d, int,
                                                int, int *, ExecutionSpace)
{
  no_kokkos_comm("ghost atoms");
  return 0;
}

void AtomVecPolyhedronKokkos::unpack_border_kokkos(const int &, const int &,
                                                   const DAT::tdual_xfloat_2d &, ExecutionSpace)
{
  no_kokkos_comm("ghost atoms");
}

int AtomVecPolyhedronKokkos::pack_exchange_kokkos(const int &, DAT::tdual_xfloat_2d &,
                                                  DAT::tdual_int_1d, DAT::tdual_int_1d,
                                                  ExecutionSpace, int, X_FLOAT, X_FLOAT)
{
  no_kokkos_comm("migration");
  return 0;
}

int AtomVecPolyhedronKokkos::unpack_exchange_kokkos(DAT::tdual_xfloat_2d &, int, int, int, X_FLOAT,
                                                    X_FLOAT, ExecutionSpace)
{
  no_kokkos_comm("migration");
  return 0;
}
