/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: dump exadem/mesh/vtk
------------------------------------------------------------------------- */

#include "dump_exadem_mesh_vtk.h"

#include "exadem_checks.h"
#include "fix_exadem_wall_mesh.h"

#include "comm.h"
#include "error.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstdio>
#include <cstring>

using namespace LAMMPS_NS;
using ExaDEM::Vec3;

DumpExaDEMMeshVTK::DumpExaDEMMeshVTK(LAMMPS *lmp, int narg, char **arg) :
    Dump(lmp, narg, arg), wall(nullptr)
{
  const std::string series = narg > 4 ? arg[4] : "";
  if (series.size() < 5 || series.substr(series.size() - 4) != ".pvd")
    error->all(FLERR, "dump {} exadem/mesh/vtk: the file must end in .pvd, got '{}'", id, series);
  if (narg != 7 || strcmp(arg[5], "fix") != 0)
    error->all(FLERR, "dump {} exadem/mesh/vtk: expected N FILE.pvd fix WALL-ID", id);
  wall_id = arg[6];
  if (comm->me == 0) files = std::make_unique<ExaDEM::VtkSeries>(series);
}

void DumpExaDEMMeshVTK::init_style()
{
  const int ifix = modify->find_fix(wall_id.c_str());
  wall = ifix < 0 ? nullptr : dynamic_cast<FixExaDEMWallMesh *>(modify->fix[ifix]);
  if (!wall)
    error->all(FLERR, "dump {} exadem/mesh/vtk: fix {} is not a fix exadem/wall/mesh", id, wall_id);
}

void DumpExaDEMMeshVTK::write()
{
  const bigint step = update->ntimestep;
  if (delay_flag && step < delaystep) return;
  std::vector<double> corners;
  wall->placed_triangles(corners);
  const std::vector<double> &load = wall->triangle_loads();    // (all ranks: a sum)
  if (comm->me != 0) return;

  const int ntri = (int) corners.size() / 9;
  const std::string path = files->snapshot_path(step);
  FILE *fp = fopen(path.c_str(), "w");
  if (!fp) ExaDEM::error_one(lmp, FLERR, "dump {} exadem/mesh/vtk: cannot write {}", id, path);
  fprintf(fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
          "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\"%d\" NumberOfVerts=\"0\" "
          "NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"%d\">\n", 3 * ntri, ntri);
  fprintf(fp, "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (int t = 0; t < ntri; t++)
    for (int k = 0; k < 3; k++)
      fprintf(fp, "%.10g %.10g %.10g\n", corners[9 * t + 3 * k], corners[9 * t + 3 * k + 1],
              corners[9 * t + 3 * k + 2]);
  fprintf(fp, "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
          "format=\"ascii\">\n");
  for (int t = 0; t < ntri; t++) fprintf(fp, "%d %d %d\n", 3 * t, 3 * t + 1, 3 * t + 2);
  fprintf(fp, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (int t = 0; t < ntri; t++) fprintf(fp, "%d\n", 3 * t + 3);
  fprintf(fp, "</DataArray>\n</Polys>\n<CellData Vectors=\"force\" Scalars=\"pressure\">\n");

  // per triangle: its area and unit normal (by the corners' order), and the load's parts
  std::vector<double> area(ntri), normal_part(ntri), shear_part(ntri);
  for (int t = 0; t < ntri; t++) {
    const double *c = &corners[9 * t];
    const Vec3 a = {c[0], c[1], c[2]}, b = {c[3], c[4], c[5]}, d = {c[6], c[7], c[8]};
    const Vec3 n2 = cross(b - a, d - a);
    const double twice = std::sqrt(dot(n2, n2));
    const Vec3 n = (1.0 / twice) * n2, f = {load[3 * t], load[3 * t + 1], load[3 * t + 2]};
    area[t] = 0.5 * twice;
    normal_part[t] = dot(f, n);
    const Vec3 shear = f - normal_part[t] * n;
    shear_part[t] = std::sqrt(dot(shear, shear)) / area[t];
    normal_part[t] = std::fabs(normal_part[t]) / area[t];    // (a two-sided wall: pushed on)
  }
  fprintf(fp, "<DataArray type=\"Float64\" Name=\"force\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (int t = 0; t < ntri; t++)
    fprintf(fp, "%.8g %.8g %.8g\n", load[3 * t], load[3 * t + 1], load[3 * t + 2]);
  fprintf(fp, "</DataArray>\n");
  auto scalars = [&](const char *name, const std::vector<double> &values) {
    fprintf(fp, "<DataArray type=\"Float64\" Name=\"%s\" format=\"ascii\">\n", name);
    for (double v : values) fprintf(fp, "%.8g\n", v);
    fprintf(fp, "</DataArray>\n");
  };
  scalars("pressure", normal_part);
  scalars("shear", shear_part);
  scalars("area", area);
  fprintf(fp, "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n");
  if (fclose(fp) != 0)
    ExaDEM::error_one(lmp, FLERR, "dump {} exadem/mesh/vtk: writing {} failed", id, path);
  if (!files->add(step, update->atime + (step - update->atimestep) * update->dt, path))
    ExaDEM::error_one(lmp, FLERR, "dump {} exadem/mesh/vtk: cannot write the series {}", id, filename);
}
