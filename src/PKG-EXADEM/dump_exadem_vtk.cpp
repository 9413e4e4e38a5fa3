/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: dump exadem/vtk
------------------------------------------------------------------------- */

#include "dump_exadem_vtk.h"

#include "atom_vec_polyhedron.h"
#include "exadem_checks.h"
#include "fix_exadem_shapes.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "group.h"
#include "math_extra.h"
#include "update.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace LAMMPS_NS;
using ExaDEM::Vec3;

// per particle sent to rank 0: id type x(3) quat(4) v(3) omega(3) scale
static constexpr int RECORD = 16;

DumpExaDEMVTK::DumpExaDEMVTK(LAMMPS *lmp, int narg, char **arg) :
    Dump(lmp, narg, arg), resolution(2), avec(nullptr), shapes(nullptr)
{
  if (narg < 5) error->all(FLERR, "dump exadem/vtk: expected N and FILE.pvd");
  const std::string series = arg[4];
  if (series.size() < 5 || series.substr(series.size() - 4) != ".pvd")
    error->all(FLERR, "dump {} exadem/vtk: the file must end in .pvd, got '{}'", id, series);
  for (int iarg = 5; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "resolution") != 0 || iarg + 1 >= narg)
      error->all(FLERR, "dump {} exadem/vtk: unknown keyword '{}'; expected resolution R", id, arg[iarg]);
    resolution = (int) ExaDEM::whole_number(lmp, fmt::format("dump {} exadem/vtk", id), "resolution",
                                              arg[iarg + 1]);
    // (the file grows as R^2: about 15 kB per octahedron per snapshot at R = 2, 4 MB at 32)
    if (resolution < 1 || resolution > 32)
      error->all(FLERR, "dump {} exadem/vtk: resolution must be in 1..32 (segments per quarter turn "
                 "of the rounded edges and corners), got {}", id, arg[iarg + 1]);
  }
  if (comm->me == 0) files = std::make_unique<ExaDEM::VtkSeries>(series);
}

void DumpExaDEMVTK::init_style()
{
  avec = polyhedron_atoms(atom);
  if (!avec) error->all(FLERR, "dump {} exadem/vtk requires atom_style polyhedron", id);
  shapes = FixExaDEMShapes::of(lmp, true);
  meshes.clear();
  for (const ExaDEM::Shape &s : shapes->all()) meshes.push_back(ExaDEM::surface_mesh(s, resolution));
}

void DumpExaDEMVTK::write()
{
  const bigint step = update->ntimestep;
  if (delay_flag && step < delaystep) return;

  // gather the particles on rank 0
  std::vector<double> mine;
  double **x = atom->x, **v = atom->v, **omega = atom->omega, **quat = avec->quat;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double rec[RECORD] = {(double) atom->tag[i], (double) atom->type[i], x[i][0], x[i][1], x[i][2],
                                quat[i][0], quat[i][1], quat[i][2], quat[i][3], v[i][0], v[i][1],
                                v[i][2], omega[i][0], omega[i][1], omega[i][2], avec->scale[i]};
    mine.insert(mine.end(), rec, rec + RECORD);
  }
  const int count = (int) mine.size();
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  std::vector<double> all;
  if (comm->me == 0) {
    for (int p = 1; p < comm->nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
    all.resize(displs.back() + counts.back());
  }
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE,
              0, world);
  if (comm->me != 0) return;

  const std::string name = files->snapshot_path(step);
  write_snapshot(name, all, (int) all.size() / RECORD);
  if (!files->add(step, update->atime + (step - update->atimestep) * update->dt, name))
    ExaDEM::error_one(lmp, FLERR, "dump {} exadem/vtk: cannot write the series {}", id, filename);
}

/* ----------------------------------------------------------------------
   one snapshot: each particle's mesh moved to its place
------------------------------------------------------------------------- */

void DumpExaDEMVTK::write_snapshot(const std::string &path, const std::vector<double> &all, int n)
{
  std::vector<const ExaDEM::SurfaceMesh *> mesh(n);
  bigint npoints = 0, npolys = 0, nindices = 0;
  for (int p = 0; p < n; p++) {
    const int k = shapes->shape_index((int) all[p * RECORD + 1]);
    if (k < 0)
      ExaDEM::error_one(lmp, FLERR, "dump {} exadem/vtk: atom type without a shape", id);
    mesh[p] = &meshes[k];
    npoints += mesh[p]->points.size();
    npolys += mesh[p]->npolygons();
    nindices += mesh[p]->indices.size();
  }

  FILE *fp = fopen(path.c_str(), "w");
  if (!fp) ExaDEM::error_one(lmp, FLERR, "dump {} exadem/vtk: cannot write {}", id, path);
  fprintf(fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
          "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\"" BIGINT_FORMAT
          "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\""
          BIGINT_FORMAT "\">\n", npoints, npolys);

  // single precision: enough to draw, half the file
  fprintf(fp, "<Points>\n<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (int p = 0; p < n; p++) {
    const double *rec = &all[p * RECORD];
    double rot[3][3];
    MathExtra::quat_to_mat(rec + 5, rot);
    for (const Vec3 &b : mesh[p]->points) {
      double body[3] = {rec[15] * b.x, rec[15] * b.y, rec[15] * b.z}, space[3];
      MathExtra::matvec(rot, body, space);
      fprintf(fp, "%.7g %.7g %.7g\n", rec[2] + space[0], rec[3] + space[1], rec[4] + space[2]);
    }
  }
  fprintf(fp, "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
          "format=\"ascii\">\n");
  bigint base = 0;
  for (int p = 0; p < n; p++) {
    for (int i : mesh[p]->indices) fprintf(fp, BIGINT_FORMAT " ", base + i);
    fprintf(fp, "\n");
    base += mesh[p]->points.size();
  }
  fprintf(fp, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  base = 0;
  for (int p = 0; p < n; p++) {
    const ExaDEM::SurfaceMesh &m = *mesh[p];
    for (int k = 1; k <= m.npolygons(); k++) fprintf(fp, BIGINT_FORMAT " ", base + m.offsets[k]);
    fprintf(fp, "\n");
    base += m.indices.size();
  }
  fprintf(fp, "</DataArray>\n</Polys>\n<CellData Scalars=\"type\" Vectors=\"velocity\">\n");

  auto cell_array = [&](const char *name, const char *type, int first, int ncomp) {
    fprintf(fp, "<DataArray type=\"%s\" Name=\"%s\" NumberOfComponents=\"%d\" format=\"ascii\">\n",
            type, name, ncomp);
    for (int p = 0; p < n; p++) {
      const double *rec = &all[p * RECORD];
      for (int k = 0; k < mesh[p]->npolygons(); k++) {
        for (int c = 0; c < ncomp; c++) {
          if (first < 0)    // the shape index, from 1
            fprintf(fp, "%d ", shapes->shape_index((int) rec[1]) + 1);
          else if (type[0] == 'I')
            fprintf(fp, "%.0f ", rec[first + c]);
          else
            fprintf(fp, "%.7g ", rec[first + c]);
        }
      }
      fprintf(fp, "\n");
    }
    fprintf(fp, "</DataArray>\n");
  };
  cell_array("id", "Int64", 0, 1);
  cell_array("type", "Int32", 1, 1);
  cell_array("shape", "Int32", -1, 1);
  cell_array("velocity", "Float32", 9, 3);
  cell_array("omega", "Float32", 12, 3);
  fprintf(fp, "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n");
  if (fclose(fp) != 0)
    ExaDEM::error_one(lmp, FLERR, "dump {} exadem/vtk: writing {} failed", id, path);
}
