/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/mesh, the triangles each rank keeps

   Rank 0 keeps the whole mesh (it writes the dump, and hands the mesh on).
   Every other rank keeps the triangles near the spheres it needs, in the
   mesh's frame: the sphere about its subdomain and those about the boxes of
   the exadem/insert regions (whose candidates every rank tests), each grown by
   the reach of a query, the longest edge (so that the neighbours of a triangle
   in reach are kept: a contact's test asks them) and a skin. The choice is
   checked at each neighbor build and each half skin the mesh moves (all ranks
   at once), and made again, from rank 0's mesh, when a needed sphere has moved
   off the kept ones (a turning mesh, a balanced subdomain). The kept spheres
   are grown by a quarter, so that a turning mesh is chosen again only every
   so often. Contacts do not depend on the choice: a rank finds the triangles
   in its atoms' reach whichever it keeps.
------------------------------------------------------------------------- */

#include "fix_exadem_wall_mesh.h"

#include "fix_exadem_insert.h"

#include "comm.h"
#include "domain.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using ExaDEM::Vec3;

void FixExaDEMWallMesh::keep_near_triangles()
{
  if (comm->nprocs == 1) return;
  const Vec3 moved = place.shift - kept_shift;
  const double drift = std::sqrt(dot(moved, moved)) + std::fabs(place.angle - kept_angle) * reach_from_axis;
  if (!update->setupflag && neighbor->ncalls == kept_build && drift <= 0.5 * neighbor->skin) return;
  kept_build = neighbor->ncalls;
  kept_shift = place.shift;
  kept_angle = place.angle;

  std::vector<KeptSphere> want;
  wanted_spheres(want);
  int need = comm->me != 0 && !kept_cover(want), any = 0;
  MPI_Allreduce(&need, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) {
    // rank 0's mesh, to the ranks that choose again
    std::vector<double> xyz;
    if (comm->me == 0 || need) xyz.resize(9 * (size_t) ntri_all);
    if (comm->me == 0)
      for (int t = 0; t < ntri_all; t++)
        for (int k = 0; k < 3; k++) {
          const Vec3 c = mesh.corner(t, k);
          xyz[9 * (size_t) t + 3 * k] = c.x;
          xyz[9 * (size_t) t + 3 * k + 1] = c.y;
          xyz[9 * (size_t) t + 3 * k + 2] = c.z;
        }
    // (by pieces, within an int count; a rank that keeps its choice lets them pass)
    constexpr size_t PIECE = 1 << 24;
    std::vector<double> passing;
    for (size_t start = 0; start < 9 * (size_t) ntri_all; start += PIECE) {
      const int count = (int) std::min(PIECE, 9 * (size_t) ntri_all - start);
      if (xyz.empty()) passing.resize(count);
      MPI_Bcast(xyz.empty() ? passing.data() : xyz.data() + start, count, MPI_DOUBLE, 0, world);
    }
    if (need) choose_triangles(xyz, want);
    choices++;
  }
  if (update->setupflag) {
    int range[2] = {-mesh.ntri(), mesh.ntri()}, all[2];
    MPI_Allreduce(range, all, 2, MPI_INT, MPI_MAX, world);
    if (comm->me == 0)
      utils::logmesg(lmp, "{}: the ranks keep {} to {} of the {} triangles (chosen {} times)\n", where,
                     -all[0], all[1], ntri_all, choices);
  }
}

// The spheres this rank's queries need now, in the mesh's frame (infinite: the
// whole mesh).
void FixExaDEMWallMesh::wanted_spheres(std::vector<KeptSphere> &want) const
{
  const double margin = bin_cell + longest_all + neighbor->skin;
  auto box_sphere = [&](const double *lo, const double *hi) {
    const Vec3 a = {lo[0], lo[1], lo[2]}, b = {hi[0], hi[1], hi[2]};
    const Vec3 half = 0.5 * (b - a);
    want.push_back({place.to_mesh(0.5 * (a + b)), std::sqrt(dot(half, half)) + margin});
  };
  box_sphere(domain->sublo, domain->subhi);
  for (int f = 0; f < modify->nfix; f++) {
    if (strcmp(modify->fix[f]->style, "exadem/insert") != 0) continue;
    double lo[3], hi[3];
    if (static_cast<FixExaDEMInsert *>(modify->fix[f])->placement_box(lo, hi))
      box_sphere(lo, hi);
    else
      want.push_back({{0.0, 0.0, 0.0}, INFINITY});
  }
}

// Whether the kept triangles serve every wanted sphere (each inside a kept one).
bool FixExaDEMWallMesh::kept_cover(const std::vector<KeptSphere> &want) const
{
  if (kept.empty()) return false;    // (the whole mesh, from the file, not chosen yet)
  for (const KeptSphere &w : want) {
    bool inside = false;
    for (const KeptSphere &k : kept) {
      const Vec3 d = w.center - k.center;
      inside |= std::isinf(k.radius) || (!std::isinf(w.radius) && std::sqrt(dot(d, d)) + w.radius <= k.radius);
    }
    if (!inside) return false;
  }
  return true;
}

// The triangles of the whole mesh (xyz_all, in its order) that meet the wanted
// spheres grown by a quarter become the mesh of this rank.
void FixExaDEMWallMesh::choose_triangles(const std::vector<double> &xyz_all,
                                         const std::vector<KeptSphere> &want)
{
  clear_triangle_loads();
  kept = want;
  for (KeptSphere &k : kept) k.radius *= 1.25;
  std::vector<double> xyz;
  std::vector<int> chosen;
  for (int t = 0; t < ntri_all; t++) {
    const double *c = &xyz_all[9 * (size_t) t];
    const Vec3 a = {c[0], c[1], c[2]}, b = {c[3], c[4], c[5]}, e = {c[6], c[7], c[8]};
    const Vec3 mid = (1.0 / 3.0) * (a + b + e);
    double extent = 0.0;
    for (const Vec3 &p : {a, b, e}) extent = std::max(extent, std::sqrt(dot(p - mid, p - mid)));
    bool meets = false;
    for (const KeptSphere &k : kept) {
      const Vec3 d = mid - k.center;
      meets |= std::isinf(k.radius) || std::sqrt(dot(d, d)) <= k.radius + extent;
    }
    if (!meets) continue;
    chosen.push_back(t);
    xyz.insert(xyz.end(), c, c + 9);
  }
  mesh = ExaDEM::TriangleMesh();
  mesh.build(xyz, smooth_degrees * M_PI / 180.0);
  global_of.resize(mesh.ntri());
  for (int t = 0; t < mesh.ntri(); t++) global_of[t] = chosen[mesh.kept_from(t)];
  mesh.bin(bin_cell);
  triangle_load.assign(3 * (size_t) mesh.ntri(), 0.0);
  listed_build = -1;    // (the triangles' indices have changed)
  mesh_changed();
}
