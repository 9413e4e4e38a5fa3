/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/mesh/kk (/kk/device, /kk/host)

   fix exadem/wall/mesh with its contact loop on Kokkos, for spheres: the same
   arguments, physics and restart data (fix_exadem_wall_kokkos.h). The mesh is
   copied to the device once; the atoms near it and their triangles are listed
   on the host, as by the plain fix and as often, and copied to the device with
   each listing. Each near atom's work item finds its contacts with
   exadem_mesh_contacts.h's query, matches them with its kept contacts by their
   normals and applies the law; the per-triangle loads are summed on the host
   when they are asked for (the global array, the mesh dump).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(exadem/wall/mesh/kk,FixExaDEMWallMeshKokkos<LMPDeviceType>);
FixStyle(exadem/wall/mesh/kk/device,FixExaDEMWallMeshKokkos<LMPDeviceType>);
FixStyle(exadem/wall/mesh/kk/host,FixExaDEMWallMeshKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_FIX_EXADEM_WALL_MESH_KOKKOS_H
#define LMP_FIX_EXADEM_WALL_MESH_KOKKOS_H

#include "fix_exadem_wall_kokkos.h"
#include "fix_exadem_wall_mesh.h"

namespace LAMMPS_NS {

template <class DeviceType>
class FixExaDEMWallMeshKokkos : public FixExaDEMWallKokkos<DeviceType, FixExaDEMWallMesh> {
 public:
  FixExaDEMWallMeshKokkos(class LAMMPS *, int, char **);
  const std::vector<double> &triangle_loads() override;
  double memory_usage() override;

  // triangles one ball may reach at once on the device (the center of a drum's
  // end cap, where its fan of triangles meets, has 72 to 360 around it; a mesh much
  // finer than the balls needs more: the plain style has no such bound)
  static constexpr int TRIANGLES_IN_REACH = 128;

 protected:
  ExaDEMWallSums contact_sums(bool vatom_asked) override;
  void mesh_changed() override;    // (copied again)

 private:
  template <class T> using DeviceArray = Kokkos::View<T *, DeviceType>;
  static constexpr int K = FixExaDEMWallMesh::CONTACTS_PER_BALL;
  // the mesh's arrays on the device, and the query's view of them
  DeviceArray<ExaDEM::Vec3> d_vertex, d_normal;
  DeviceArray<int> d_corners, d_side_edge, d_smooth_across, d_edge_ends, d_edge_start, d_edge_tri,
      d_vertex_start, d_vertex_tri;
  DeviceArray<double> d_extent;
  ExaDEM::MeshArrays device_mesh;
  // the listing (FixExaDEMWallMesh::near and the rest)
  DeviceArray<int> d_near, d_near_start, d_near_tri;
  DeviceArray<double> d_near_distance;
  DeviceArray<ExaDEM::Vec3> d_near_x;
  // per near atom and contact of this step: its triangle (-1: none), the force on the atom
  Kokkos::View<int * [K], DeviceType> d_load_tri;
  Kokkos::View<double * [K][3], DeviceType> d_load_force;
  bool loads_gathered = true;

  template <class T> static DeviceArray<T> on_device(const T *data, size_t n, const char *label);
};

}    // namespace LAMMPS_NS

#endif
#endif
