/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: dump exadem/vtk

   dump ID group exadem/vtk N FILE.pvd [resolution R]

   The particles of atom_style polyhedron drawn as their real rounded surfaces
   for ParaView: one VTK XML PolyData file per snapshot (FILE_STEP.vtp, beside
   FILE.pvd) and the .pvd time series listing them, rewritten after each
   snapshot so that it stays valid if the run stops. Cell data per polygon: id,
   type, shape, velocity, omega. Rank 0 writes; every rank sends its atoms.
------------------------------------------------------------------------- */

#ifdef DUMP_CLASS
// clang-format off
DumpStyle(exadem/vtk,DumpExaDEMVTK);
// clang-format on
#else

#ifndef LMP_DUMP_EXADEM_VTK_H
#define LMP_DUMP_EXADEM_VTK_H

#include "dump.h"
#include "exadem_shape_mesh.h"
#include "exadem_vtk_series.h"

#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class DumpExaDEMVTK : public Dump {
 public:
  DumpExaDEMVTK(class LAMMPS *, int, char **);
  void write() override;

 protected:
  void init_style() override;
  void openfile() override {}
  void write_header(bigint) override {}
  void pack(tagint *) override {}
  void write_data(int, double *) override {}

 private:
  int resolution;
  std::unique_ptr<ExaDEM::VtkSeries> files;    // FILE.pvd and its snapshots (rank 0)
  std::vector<ExaDEM::SurfaceMesh> meshes;     // per shape, body frame
  class PolyhedronAtoms *avec;
  class FixExaDEMShapes *shapes;

  void write_snapshot(const std::string &path, const std::vector<double> &all, int n);
};

}    // namespace LAMMPS_NS

#endif
#endif
