/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/mesh/kk
------------------------------------------------------------------------- */

#include "fix_exadem_wall_mesh_kokkos.h"

#include "exadem_checks.h"
#include "exadem_mesh_contacts.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using ExaDEM::Vec3;

namespace {

// The sums of a step, and the largest ID of an atom that reached more triangles
// than a work item has room for.
struct ExaDEMWallMeshSums : ExaDEMWallSums {
  tagint crowded = 0;
  KOKKOS_INLINE_FUNCTION void operator+=(const ExaDEMWallMeshSums &o)
  {
    ExaDEMWallSums::operator+=(o);
    if (o.crowded > crowded) crowded = o.crowded;
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile ExaDEMWallMeshSums &o) volatile
  {
    ExaDEMWallSums::operator+=(o);
    if (o.crowded > crowded) crowded = o.crowded;
  }
};

}    // namespace

/* ----------------------------------------------------------------------
   The contact loop: one near atom per work item. Its contacts with the
   triangles it can reach (a prefix of its listed ones, nearest first) take
   the keys of the kept contacts whose normals are closest (within 45 degrees)
   or free keys; kept contacts left without one end. As the plain fix's
   atom_contacts() and evaluate_contacts(), for a sphere.
------------------------------------------------------------------------- */

template <class DeviceType, bool ROLLING, bool VATOM> struct ExaDEMWallMeshLoop {
  typedef DeviceType device_type;
  typedef ExaDEMWallMeshSums value_type;
  static constexpr int K = FixExaDEMWallMesh::CONTACTS_PER_BALL;
  static constexpr int ROOM = FixExaDEMWallMeshKokkos<DeviceType>::TRIANGLES_IN_REACH;
  ExaDEMWallLoopData<DeviceType> a;
  ExaDEM::MeshArrays mesh;
  ExaDEM::MeshMotion motion;
  Kokkos::View<int *, DeviceType> near, near_start, near_tri;
  Kokkos::View<double *, DeviceType> near_distance;
  Kokkos::View<Vec3 *, DeviceType> near_x;
  typename ArrayTypes<DeviceType>::t_tagint_1d_randomread tag;
  Kokkos::View<int * [K], DeviceType> load_tri;
  Kokkos::View<double * [K][3], DeviceType> load_force;
  double reach_beyond_radius;    // (the reach of a ball of radius r is r plus this)
  double drift;                  // of the mesh since the listing

  KOKKOS_INLINE_FUNCTION void operator()(const int k, ExaDEMWallMeshSums &sum) const
  {
    for (int c = 0; c < K; c++) load_tri(k, c) = -1;
    const int i = near(k);
    if (!(a.mask(i) & a.groupbit)) return;    // (a dynamic group changes between builds)
    const double r = a.radius(i);
    const Vec3 xi = {a.x(i, 0), a.x(i, 1), a.x(i, 2)};
    const double reach = r + reach_beyond_radius;
    const Vec3 moved = xi - near_x(k);
    const double bound = reach + std::sqrt(dot(moved, moved)) + drift;
    const int first = near_start(k);
    int ntris = 0;
    while (first + ntris < near_start(k + 1) && near_distance(first + ntris) < bound) ntris++;

    ExaDEM::MeshContact found[K], room[ROOM];
    int patch[ROOM], order[ROOM];
    const ExaDEM::MeshQueryScratch scratch = {room, patch, order, ROOM, nullptr};
    const int nfound = ExaDEM::mesh_ball_contacts(mesh, motion.place.to_mesh(xi), reach,
                                                  near_tri.data() + first, ntris, found, K, scratch);
    if (nfound < 0) {
      if (tag(i) > sum.crowded) sum.crowded = tag(i);
      return;
    }

    // keys: the kept contact of the closest normal, else a free one
    const int nh = a.nhist;
    bool taken[K] = {};
    int key_of[K];
    for (int c = 0; c < nfound; c++) {
      const Vec3 nc = found[c].normal;
      int best = -1;
      double closest = std::sqrt(0.5);
      for (int s = 0; s < K; s++) {
        const double *h = &a.history(i, s * nh);
        if (taken[s] || h[ExaDEM::WALL_FLAG] == 0.0) continue;
        const double cosine = h[nh - 3] * nc.x + h[nh - 2] * nc.y + h[nh - 1] * nc.z;
        if (cosine > closest) {
          closest = cosine;
          best = s;
        }
      }
      for (int s = 0; s < K && best < 0; s++)
        if (!taken[s] && a.history(i, s * nh + ExaDEM::WALL_FLAG) == 0.0) {
          best = s;
          for (int q = 0; q < nh; q++) a.history(i, s * nh + q) = 0.0;
        }
      if (best >= 0) taken[best] = true;
      key_of[c] = best;
    }
    for (int s = 0; s < K; s++)
      if (!taken[s] && a.history(i, s * nh + ExaDEM::WALL_FLAG) != 0.0)
        for (int q = 0; q < nh; q++) a.history(i, s * nh + q) = 0.0;

    const Vec3 vi = {a.v(i, 0), a.v(i, 1), a.v(i, 2)};
    const Vec3 wi = {a.omega(i, 0), a.omega(i, 1), a.omega(i, 2)};
    for (int c = 0; c < nfound; c++) {
      if (key_of[c] < 0) continue;
      const ExaDEM::MeshFeatureSurface feature = ExaDEM::mesh_feature_surface(mesh, motion, found[c]);
      Vec3 n;
      const double dn = feature.overlap(xi, r, 0, false, n);
      double *h = &a.history(i, key_of[c] * nh);
      if (!ExaDEM::wall_in_play(a.law, dn, h)) continue;
      ExaDEM::WallContactForce out;
      ExaDEM::wall_contact<true>(a.law, feature, 0, xi, r, dn, n, xi, vi, wi, a.rmass(i), a.dt,
                           a.update_history, ROLLING, false, h, out);
      if (h[ExaDEM::WALL_FLAG] != 0.0) {
        h[nh - 3] = found[c].normal.x;
        h[nh - 2] = found[c].normal.y;
        h[nh - 1] = found[c].normal.z;
      }
      a.template apply<VATOM>(i, xi, out, sum);
      load_tri(k, c) = found[c].tri;
      load_force(k, c, 0) = out.force.x;
      load_force(k, c, 1) = out.force.y;
      load_force(k, c, 2) = out.force.z;
    }
  }
};

/* ---------------------------------------------------------------------- */

template <class DeviceType>
FixExaDEMWallMeshKokkos<DeviceType>::FixExaDEMWallMeshKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixExaDEMWallKokkos<DeviceType, FixExaDEMWallMesh>(lmp, narg, arg)
{
  this->datamask_read |= TAG_MASK;
  mesh_changed();
}

// The mesh's arrays to the device: at the start, and when this rank keeps other
// triangles (it moves as a whole, MeshMotion: its arrays do not change with it).
template <class DeviceType> void FixExaDEMWallMeshKokkos<DeviceType>::mesh_changed()
{
  const ExaDEM::TriangleMesh &m = this->mesh;
  const ExaDEM::MeshArrays h = m.arrays();
  const size_t nt = m.ntri(), nv = m.nvertices(), ne = m.nedges();
  d_vertex = on_device(h.vertex, nv, "exadem/wall/mesh:vertex");
  d_normal = on_device(h.normal, nt, "exadem/wall/mesh:normal");
  d_corners = on_device(h.corners, 3 * nt, "exadem/wall/mesh:corners");
  d_side_edge = on_device(h.side_edge, 3 * nt, "exadem/wall/mesh:side_edge");
  d_smooth_across = on_device(h.smooth_across, 3 * nt, "exadem/wall/mesh:smooth_across");
  d_edge_ends = on_device(h.edge_ends, 2 * ne, "exadem/wall/mesh:edge_ends");
  d_edge_start = on_device(h.edge_start, ne + 1, "exadem/wall/mesh:edge_start");
  d_edge_tri = on_device(h.edge_tri, h.edge_start[ne], "exadem/wall/mesh:edge_tri");
  d_vertex_start = on_device(h.vertex_start, nv + 1, "exadem/wall/mesh:vertex_start");
  d_vertex_tri = on_device(h.vertex_tri, h.vertex_start[nv], "exadem/wall/mesh:vertex_tri");
  d_extent = on_device(h.extent, nt, "exadem/wall/mesh:extent");
  device_mesh = {d_vertex.data(), d_normal.data(), d_corners.data(), d_side_edge.data(),
                 d_smooth_across.data(), d_edge_ends.data(), d_edge_start.data(), d_edge_tri.data(),
                 d_vertex_start.data(), d_vertex_tri.data(), d_extent.data()};
}

template <class DeviceType>
template <class T>
Kokkos::View<T *, DeviceType> FixExaDEMWallMeshKokkos<DeviceType>::on_device(const T *data, size_t n,
                                                                             const char *label)
{
  DeviceArray<T> d(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), n);
  Kokkos::View<const T *, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>> h(data, n);
  Kokkos::deep_copy(d, h);
  return d;
}

template <class DeviceType>
ExaDEMWallSums FixExaDEMWallMeshKokkos<DeviceType>::contact_sums(bool vatom_asked)
{
  loads_gathered = false;
  this->keep_near_triangles();
  const double in_reach = ExaDEM::interaction_overlap(this->law);
  double drift;
  if (this->listing_stale(drift)) {
    // listed on the host, from the positions and the kept contacts there
    this->atomKK->sync(Host, X_MASK | RADIUS_MASK);
    this->k_history.sync_host();
    this->list_near(in_reach);
    this->k_history.template modify<DeviceType>();
    drift = 0.0;
    d_near = on_device(this->near.data(), this->near.size(), "exadem/wall/mesh:near");
    d_near_start = on_device(this->near_start.data(), this->near_start.size(), "exadem/wall/mesh:near_start");
    d_near_tri = on_device(this->near_tri.data(), this->near_tri.size(), "exadem/wall/mesh:near_tri");
    d_near_distance = on_device(this->near_distance.data(), this->near_distance.size(),
                                "exadem/wall/mesh:near_distance");
    d_near_x = on_device(this->near_x.data(), this->near_x.size(), "exadem/wall/mesh:near_x");
  }
  const int nnear = (int) this->near.size();
  if ((int) d_load_tri.extent(0) < nnear) {
    d_load_tri = decltype(d_load_tri)("exadem/wall/mesh:load_tri", nnear);
    d_load_force = decltype(d_load_force)("exadem/wall/mesh:load_force", nnear);
  }

  auto run = [&](auto rolling, auto vatom) {
    ExaDEMWallMeshLoop<DeviceType, decltype(rolling)::value, decltype(vatom)::value> loop;
    loop.a = this->loop_data();
    loop.mesh = device_mesh;
    loop.motion = this->motion();
    loop.near = d_near;
    loop.near_start = d_near_start;
    loop.near_tri = d_near_tri;
    loop.near_distance = d_near_distance;
    loop.near_x = d_near_x;
    loop.tag = this->atomKK->k_tag.template view<DeviceType>();
    loop.load_tri = d_load_tri;
    loop.load_force = d_load_force;
    loop.reach_beyond_radius = this->mesh_radius - std::fmin(in_reach, 0.0) + 0.5 * this->neighbor->skin;
    loop.drift = drift;
    ExaDEMWallMeshSums sums;
    Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType>(0, nnear), loop, sums);
    return sums;
  };
  using yes = std::true_type;
  using no = std::false_type;
  ExaDEMWallMeshSums sums;
  if (this->law.kr > 0.0)
    sums = vatom_asked ? run(yes(), yes()) : run(yes(), no());
  else
    sums = vatom_asked ? run(no(), yes()) : run(no(), no());
  if (sums.crowded)
    ExaDEM::error_one(this->lmp, FLERR, "{}: atom {} reaches more than {} triangles at once (the "
                      "mesh is much finer than the spheres): use the plain style, or a coarser mesh",
                      this->where, (bigint) sums.crowded, TRIANGLES_IN_REACH);
  return sums;
}

// the loads of this step's contacts, summed per triangle on the host
template <class DeviceType> const std::vector<double> &FixExaDEMWallMeshKokkos<DeviceType>::triangle_loads()
{
  if (!loads_gathered) {
    this->clear_triangle_loads();
    auto tri = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d_load_tri);
    auto force = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d_load_force);
    for (int k = 0; k < (int) this->near.size() && k < (int) tri.extent(0); k++)
      for (int c = 0; c < K; c++)
        if (tri(k, c) >= 0) this->add_triangle_load(tri(k, c), {force(k, c, 0), force(k, c, 1), force(k, c, 2)});
    loads_gathered = true;
  }
  return FixExaDEMWallMesh::triangle_loads();
}

template <class DeviceType> double FixExaDEMWallMeshKokkos<DeviceType>::memory_usage()
{
  return FixExaDEMWallKokkos<DeviceType, FixExaDEMWallMesh>::memory_usage() + this->mesh.memory_usage();
}

namespace LAMMPS_NS {
template class FixExaDEMWallMeshKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class FixExaDEMWallMeshKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
