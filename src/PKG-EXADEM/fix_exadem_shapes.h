/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix EXADEM/SHAPES (internal, ID EXADEM_SHAPES)

   The shapes of the scene and which atom type has which (with the density
   new atoms of the type get). Created by the exadem/shape command, or by
   atom_style polyhedron after read_restart, whose file carries the registry.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(EXADEM/SHAPES,FixExaDEMShapes);
// clang-format on
#else

#ifndef LMP_FIX_EXADEM_SHAPES_H
#define LMP_FIX_EXADEM_SHAPES_H

#include "exadem_shape.h"
#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixExaDEMShapes : public Fix {
 public:
  FixExaDEMShapes(class LAMMPS *, int, char **);
  int setmask() override { return 0; }
  void write_restart(FILE *) override;
  void restart(char *) override;

  // The registry of this LAMMPS instance; created when create is true, else
  // nullptr when there is none.
  static FixExaDEMShapes *of(class LAMMPS *, bool create);

  // Gives the types ilo..ihi shape s (appended to the list) and density.
  void assign(int ilo, int ihi, const ExaDEM::Shape &s, double density);
  // Shape of atom type t (nullptr if none was given).
  const ExaDEM::Shape *shape_of_type(int t) const;
  int shape_index(int t) const { return t < (int) type_shape.size() ? type_shape[t] : -1; }
  double density_of_type(int t) const { return type_density[t]; }
  const std::vector<ExaDEM::Shape> &all() const { return shapes; }
  // Mass and bounding radius of atom i from its type's shape at its scale (density
  // given).
  void set_atom(int i, double density) const;
  // The scale of atom i (1 outside atom_style polyhedron).
  double atom_scale(int i) const;

 private:
  std::vector<ExaDEM::Shape> shapes;
  std::vector<int> type_shape;          // per type (1-based): index into shapes, -1 if none
  std::vector<double> type_density;
  void grow_types();
};

}    // namespace LAMMPS_NS

#endif
#endif
