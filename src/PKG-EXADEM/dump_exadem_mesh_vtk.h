/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: dump exadem/mesh/vtk

   dump ID group exadem/mesh/vtk N FILE.pvd fix WALL-ID

   The triangles of a fix exadem/wall/mesh where the mesh stands, for
   ParaView: one VTK XML PolyData file per snapshot (FILE_STEP.vtp) and the
   .pvd time series (exadem_vtk_series.h). Cell data per triangle: the force
   the particles exert on it (that step's), its normal and shear parts per
   area (pressure and shear stress), and its area. Rank 0 writes.
------------------------------------------------------------------------- */

#ifdef DUMP_CLASS
// clang-format off
DumpStyle(exadem/mesh/vtk,DumpExaDEMMeshVTK);
// clang-format on
#else

#ifndef LMP_DUMP_EXADEM_MESH_VTK_H
#define LMP_DUMP_EXADEM_MESH_VTK_H

#include "dump.h"
#include "exadem_vtk_series.h"

#include <memory>
#include <string>

namespace LAMMPS_NS {

class DumpExaDEMMeshVTK : public Dump {
 public:
  DumpExaDEMMeshVTK(class LAMMPS *, int, char **);
  void write() override;

 protected:
  void init_style() override;
  void openfile() override {}
  void write_header(bigint) override {}
  void pack(tagint *) override {}
  void write_data(int, double *) override {}

 private:
  std::string wall_id;
  class FixExaDEMWallMesh *wall;
  std::unique_ptr<ExaDEM::VtkSeries> files;    // (rank 0)
};

}    // namespace LAMMPS_NS

#endif
#endif
