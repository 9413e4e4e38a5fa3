/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/mesh

   A wall of the triangles of an STL file (exadem_triangle_mesh.h), two-sided,
   of Minkowski radius R, fixed, translating or turning (numbers or
   equal-style variables), in contact with spheres and with the vertex balls
   of polyhedra through the package's contact law (fix_exadem_wall.h). A ball
   has one contact per local minimum of its distance to the mesh; a contact
   keeps its history while it slides from one triangle onto the next, found
   again each step by its normal (kept in the mesh's frame with the history).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(exadem/wall/mesh,FixExaDEMWallMesh);
// clang-format on
#else

#ifndef LMP_FIX_EXADEM_WALL_MESH_H
#define LMP_FIX_EXADEM_WALL_MESH_H

#include "exadem_triangle_mesh.h"
#include "exadem_wall_surfaces.h"
#include "fix_exadem_wall.h"
#ifndef EXADEM_SPHERES_ONLY
#include "exadem_polyhedron_geometry.h"
#endif

namespace LAMMPS_NS {

class FixExaDEMWallMesh : public FixExaDEMWall {
 public:
  FixExaDEMWallMesh(class LAMMPS *, int, char **);
  void init() override;
  void setup(int) override;
  double compute_array(int, int) override;
  double memory_usage() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  bool overlaps(const std::vector<ExaDEM::Vec3> &balls, double r) const override;

  // For the mesh dump: the triangles where the mesh stands (9 coordinates each; the
  // whole mesh on rank 0), and the load on each (3 per triangle of the whole mesh,
  // summed over the ranks: call on all ranks).
  void placed_triangles(std::vector<double> &xyz) const;
  virtual const std::vector<double> &triangle_loads();

  // contacts one ball can have with the mesh at once (the nearest are kept)
  static constexpr int CONTACTS_PER_BALL = 4;

 protected:
  int nsurfaces() const override { return CONTACTS_PER_BALL; }
  int extra_history() const override { return 3; }    // the contact's normal, mesh frame
  ExaDEM::Vec3 reference_point() const override;
  void move_to(bigint) override;
  void evaluate_contacts(bool update_history) override;
  tagint atom_behind() const override;

  // for the Kokkos variant, which runs the contact loop on the listing below
  ExaDEM::TriangleMesh mesh;
  double mesh_radius;    // Minkowski radius of the triangles
  ExaDEM::MeshMotion motion() const;
  bool listing_stale(double &drift) const;
  void list_near(double in_reach);
  // the atoms near the mesh and their triangles, listed as the other walls list
  // theirs (list_near())
  std::vector<int> near, near_start, near_tri;    // (near_tri: nearest first, per atom)
  std::vector<double> near_distance;              // of each near_tri at the listing
  std::vector<ExaDEM::Vec3> near_x;               // where each near atom was then
  // per-triangle load (force on the wall) on this rank
  void clear_triangle_loads();
  void add_triangle_load(int t, ExaDEM::Vec3 force_on_particle);
  // The triangles this rank keeps (fix_exadem_wall_mesh_ranks.cpp): those near its
  // subdomain and the insertion regions, chosen again when these move off them
  // (collective; rank 0 keeps the whole mesh). mesh_changed() follows a new choice.
  void keep_near_triangles();
  virtual void mesh_changed() {}

 private:
  std::string file;
  ExaDEM::MeshPlacement place;
  double smooth_degrees;    // edges that bend by less are smooth (exadem_triangle_mesh.h)
  double checksum;       // of the triangles, to know the mesh again in a restart file

  // motion: velocity and spin during the drift that ends at placed_step, and those
  // given at that step (each a number or an equal-style variable)
  bool turning;
  ExaDEM::Vec3 velocity, next_velocity;
  double spin, next_spin;
  bigint placed_step;
  bool started;
  std::string velocity_var[3], spin_var;
  int velocity_ivar[3], spin_ivar;
  double reach_from_axis;    // the farthest a mesh point is from the rotation's axis

  // the whole mesh: its triangles, box and longest edge; bins as wide as the queries
  int ntri_all;
  ExaDEM::Vec3 lower_all, upper_all;
  double longest_all;
  double bin_cell = 0.0;
  // the triangles kept (keep_near_triangles()): each one's index in the whole mesh
  // (empty: the whole mesh), the spheres (mesh frame) they cover, when they were
  // last checked and where the mesh stood then, how often they were chosen
  struct KeptSphere {
    ExaDEM::Vec3 center;
    double radius;
  };
  std::vector<int> global_of;
  std::vector<KeptSphere> kept;
  bigint kept_build = -1;
  ExaDEM::Vec3 kept_shift;
  double kept_angle = 0.0;
  int choices = 0;
  void wanted_spheres(std::vector<KeptSphere> &want) const;
  bool kept_cover(const std::vector<KeptSphere> &want) const;
  void choose_triangles(const std::vector<double> &xyz_all, const std::vector<KeptSphere> &want);

  std::vector<int> order, sorted_tri;
  std::vector<double> sorted_distance;
  bigint listed_build = -1;
  int listed_atoms = -1;
  ExaDEM::Vec3 listed_shift;
  double listed_angle = 0.0;

  // per-triangle load, on this rank and summed
  std::vector<double> triangle_load, triangle_load_all;
  std::vector<int> loaded;
  bool load_summed = false;

  // scratch of the contact loop
  struct BallContact {
    int ball, key;             // the feature of the atom (its ball, for a sphere), the key
    ExaDEM::MeshContact at;
    ExaDEM::Vec3 center;       // the ball's center, on the atom's feature (space frame)
  };
  std::vector<BallContact> contacts;
  std::vector<int> stored_keys, keys_taken;
  std::vector<ExaDEM::Vec3> balls;
  std::vector<int> near_edges, near_corners;

  void read_mesh(double scale, ExaDEM::Vec3 move);
  void parse_motion_value(const char *keyword, const char *word, double &value, std::string &var);
  ExaDEM::Vec3 velocity_now();
  double spin_now();
  double atom_contacts(int k, double in_reach, double drift);
  int assign_key(int i, int b, ExaDEM::Vec3 normal);
#ifndef EXADEM_SPHERES_ONLY
  void body_feature_contacts(int i, const int *tris, int ntris, double r, double reach);
  static bool interior_closest_points(const ExaDEM::EdgeLine &a, const ExaDEM::EdgeLine &b,
                                      ExaDEM::Vec3 &pa, ExaDEM::Vec3 &pb);
  int keyed_features(const ExaDEM::Shape &sh) const override;
#endif
};

}    // namespace LAMMPS_NS

#endif
#endif
