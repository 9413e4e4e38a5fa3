/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: the LAMMPS interfaces that changed between 29 Sep 2021 and
   4 Feb 2025, in one place

   Each EXADEM_LMP_* definition says that the LAMMPS tree being built has the
   newer form of one interface; the package's CMake reads them from the tree's
   headers (cmake/ExaDEMPackage.cmake, exadem_lammps_api()), since each changed
   in a release of its own. The styles call the functions below and behave the
   same on either form.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_LAMMPS_COMPAT_H
#define LMP_EXADEM_LAMMPS_COMPAT_H

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "lmptype.h"
#include "modify.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair.h"

#include <cstring>
#include <string>
#include <vector>

namespace ExaDEM {

// Pair::transfer_history's parameters after the two history arrays (the pair's
// atom types, in the newer form): void transfer_history(double *, double *
// EXADEM_TRANSFER_HISTORY_TYPES) override;
#ifdef EXADEM_LMP_HISTORY_TYPES
#define EXADEM_TRANSFER_HISTORY_TYPES , int, int
#else
#define EXADEM_TRANSFER_HISTORY_TYPES
#endif

// The history of pair (i, j) as pair (j, i) sees it (the atoms' types as well, in the
// newer form).
inline void transfer_history(LAMMPS_NS::Pair *pair, double *source, double *target, int itype,
                             int jtype)
{
#ifdef EXADEM_LMP_HISTORY_TYPES
  pair->transfer_history(source, target, itype, jtype);
#else
  (void) itype;
  (void) jtype;
  pair->transfer_history(source, target);
#endif
}

// Pair::atom2cut and radii2cut, the neighbor cutoffs of finite-size atoms, in a pair
// style's class: gone in 22 Jul 2025, whose Neighbor takes twice the radius and the sum
// of the radii itself, as these do.
#ifdef EXADEM_LMP_NO_SIZE_CUTOFF_METHODS
#define EXADEM_SIZE_CUTOFF_METHODS
#else
#define EXADEM_SIZE_CUTOFF_METHODS                                            \
  double atom2cut(int i) override { return 2.0 * atom->radius[i]; }          \
  double radii2cut(double r1, double r2) override { return r1 + r2; }
#endif

// AtomVec::property_atom's parameter.
#ifdef EXADEM_LMP_FIELDS_AS_STRINGS
using PropertyName = const std::string &;
#else
using PropertyName = char *;
#endif

// Where a size-history list marks neighbor j as possibly touching at the build: the
// two special bits, later a history bit of its own. Constants, so that device code
// (the Kokkos history fix) reads the same mark.
#ifdef HISTBITS
constexpr int TOUCHING_SHIFT = HISTBITS;
constexpr int TOUCHING_MASK = 1;
#else
constexpr int TOUCHING_SHIFT = SBBITS;
constexpr int TOUCHING_MASK = 3;
#endif
inline bool marked_touching(int j)
{
  return (j >> TOUCHING_SHIFT) & TOUCHING_MASK;
}

// A perpetual half list for a granular pair style: within the sum of the radii
// plus the skin when size is set (else the type cutoffs), with contact history.
inline void request_granular_list(LAMMPS_NS::Neighbor *neighbor, LAMMPS_NS::Pair *pair,
                                  int instance, bool size)
{
#ifdef EXADEM_LMP_ADD_REQUEST
  (void) instance;
  neighbor->add_request(pair, (size ? LAMMPS_NS::NeighConst::REQ_SIZE : 0) |
                        LAMMPS_NS::NeighConst::REQ_HISTORY);
#else
  const int irequest = neighbor->request(pair, instance);
  neighbor->requests[irequest]->size = size ? 1 : 0;
  neighbor->requests[irequest]->history = 1;
#endif
}

// The region of that ID, or null.
inline LAMMPS_NS::Region *region_by_id(LAMMPS_NS::Domain *domain, const std::string &id)
{
#ifdef EXADEM_LMP_REGION_BY_ID
  return domain->get_region_by_id(id);
#else
  const int iregion = domain->find_region(id);
  return iregion < 0 ? nullptr : domain->regions[iregion];
#endif
}

// The first fix whose style matches the pattern (utils::strmatch), or null.
inline LAMMPS_NS::Fix *first_fix_by_style(LAMMPS_NS::Modify *modify, const std::string &pattern)
{
#ifdef EXADEM_LMP_FIX_BY_STYLE_LIST
  const auto fixes = modify->get_fix_by_style(pattern);
  return fixes.empty() ? nullptr : fixes.front();
#else
  const int ifix = modify->find_fix_by_style(pattern.c_str());
  return ifix < 0 ? nullptr : modify->fix[ifix];
#endif
}

// Reverse communication of a fix's per-atom values: a fixed size, or the variable
// size of its pack_reverse_comm_size().
inline void reverse_comm_fix(LAMMPS_NS::Comm *comm, LAMMPS_NS::Fix *fix, int size = 0)
{
#ifdef EXADEM_LMP_REVERSE_COMM_OVERLOADS
  comm->reverse_comm(fix, size);
#else
  comm->reverse_comm_fix(fix, size);
#endif
}
inline void reverse_comm_fix_variable(LAMMPS_NS::Comm *comm, LAMMPS_NS::Fix *fix)
{
#ifdef EXADEM_LMP_REVERSE_COMM_OVERLOADS
  comm->reverse_comm_variable(fix);
#else
  comm->reverse_comm_fix_variable(fix);
#endif
}

// An AtomVec field list given as names separated by spaces.
inline void set_fields(char *&fields, const char *names)
{
  fields = const_cast<char *>(names);
}
inline void set_fields(std::vector<std::string> &fields, const char *names)
{
  fields.clear();
  std::string word;
  for (const char *c = names;; c++) {
    if (*c == ' ' || *c == '\0') {
      if (!word.empty()) fields.push_back(word);
      word.clear();
      if (*c == '\0') break;
    } else {
      word += *c;
    }
  }
}

// A per-atom array of the atom style's own registered with Atom (an entry of that
// name left by an earlier atom style is given this address).
inline void register_peratom(LAMMPS_NS::Atom *atom, const char *name, void *address, int cols)
{
#ifdef EXADEM_LMP_PERATOM_VECTOR
  for (auto &entry : atom->peratom)
    if (entry.name == name) {
      entry.address = address;
      return;
    }
#else
  for (int k = 0; k < atom->nperatom; k++)
    if (strcmp(atom->peratom[k].name, name) == 0) {
      atom->peratom[k].address = address;
      return;
    }
#endif
  atom->add_peratom(name, address, LAMMPS_NS::Atom::DOUBLE, cols);
}

}    // namespace ExaDEM

#endif
