/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: common part of the exadem wall fixes (not a style itself)

   A rigid wall of infinite mass in contact with the spheres of the group
   through the package's contact law. A subclass gives the geometry: one or
   more surfaces (a drum's mantle and end caps), the overlap and normal of a
   sphere with each, the velocity and angular velocity of the wall, the torque
   reference point. This class evaluates the law, keeps the contact history per
   contact (migrating with the atom and stored in restart files), and reports
   energy, load and virial.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_EXADEM_WALL_H
#define LMP_FIX_EXADEM_WALL_H

#include "exadem_coeffs.h"
#include "exadem_slot_pool.h"
#include "exadem_wall_contact.h"
#include "fix.h"

#include <functional>
#include <string>
#include <vector>

namespace ExaDEM {
struct Shape;
}

namespace LAMMPS_NS {

class FixExaDEMWall : public Fix {
 public:
  FixExaDEMWall(class LAMMPS *, int, char **);
  ~FixExaDEMWall() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void min_post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;

  // Whether balls of radius r at the given points (a particle about to be inserted)
  // overlap a surface of the wall as it stands.
  virtual bool overlaps(const std::vector<ExaDEM::Vec3> &balls, double r) const = 0;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

 protected:
  std::string where;    // "fix ID style", for messages
  ExaDEM::ContactParams law;

  // Number of surfaces of the wall, each a contact of its own.
  virtual int nsurfaces() const { return 1; }
  // Point the torque on the wall is taken about.
  virtual ExaDEM::Vec3 reference_point() const = 0;
  // A point that moves with the wall (the near atoms are listed again when it has
  // moved by half the neighbor skin).
  virtual ExaDEM::Vec3 surface_offset() const { return {0.0, 0.0, 0.0}; }
  // A moving wall brings itself to timestep step (called before each evaluation,
  // which then asks the wall as it stands now and one step back).
  virtual void move_to(bigint) {}
  // The subclass hands its surface (exadem_wall_surfaces.h) to the loops below:
  // contacts of the group's atoms (post_force), the tag of an atom behind it (or 0).
  virtual void evaluate_contacts(bool update_history) = 0;
  virtual tagint atom_behind() const = 0;
  template <class Surface> void contact_loop(const Surface &wall, bool update_history);
  template <class Surface> tagint atom_behind(const Surface &wall) const;
  template <class Surface>
  bool balls_overlap(const Surface &wall, const std::vector<ExaDEM::Vec3> &balls, double r) const
  {
    ExaDEM::Vec3 n;
    for (int s = 0; s < nsurfaces(); s++)
      for (const ExaDEM::Vec3 &b : balls)
        if (!(wall.overlap(b, r, s, false, n) <= 0.0)) return true;
    return false;
  }
  template <class Surface> void list_near_atoms(const Surface &wall, double in_reach, double margin);
  static constexpr int MOST_HISTORY = 16;
  // A share of the polyhedra's contact loop, one per thread: its scratch, the
  // contacts that began or ended (their slots taken and freed after the loop, when
  // no thread reads the pool) and its sums.
  struct WallShare {
    double fresh[MOST_HISTORY] = {};    // a contact's history before it has a slot
    std::vector<ExaDEM::Vec3> balls;
    std::vector<int> opened;               // atom, key of each contact that began
    std::vector<double> opened_values;     // and its history
    std::vector<int> closed;               // atom, slot of each that ended
    double energy = 0.0, load[6] = {}, virial[6] = {};
  };
  std::vector<WallShare> shares;    // (the plain fix: one)
  // body(k, share) for k in [0, n): in order on one share; the Kokkos variant runs
  // it on the host's threads, a share each.
  virtual void for_each_near(int n, const std::function<void(int, WallShare &)> &body);
  void settle(WallShare &share);
  // (returns the force on the particle; with a share, its slots and sums wait for
  // settle())
  template <class Surface>
  ExaDEM::Vec3 contact_at(const Surface &wall, int i, int key, const ExaDEM::Vec3 &ball, double r,
                          double dn, const ExaDEM::Vec3 &n, bool update_history,
                          const ExaDEM::Vec3 &ref, double mass = 0.0,    // (0: the atom's mass)
                          WallShare *share = nullptr);
  template <class Surface>
  void polyhedron_contacts(const Surface &wall, int i, bool update_history, const ExaDEM::Vec3 &ref,
                           WallShare &share);
  template <class Surface>
  void polyhedron_shared_contacts(const Surface &wall, int i, const std::vector<ExaDEM::Vec3> &balls,
                                  double r, bool update_history, const ExaDEM::Vec3 &ref,
                                  WallShare &share);

  // For the subclass's argument loop: a contact-law keyword at arg[iarg] is parsed
  // and its word count returned (0 if it is none); finish_law() after the loop and
  // the geometry checks (it also sets up the per-atom history).
  int parse_law_keyword(int narg, char **arg, int iarg);
  void finish_law();
  ExaDEM::Vec3 parse_vec3(int narg, char **arg, int iarg);

  // The history of exadem_wall_contact.h, per contact: atom i's contact with
  // surface s at its ball b (a polyhedron's vertex; 0 for a sphere) has key
  // b * nsurfaces() + s. Kept in a pool here (an int per atom without contacts),
  // in a dense view by the Kokkos variant, which overrides the storage:
  // stored_contact() is the history of (i, key), null for none; new_contact() a
  // zeroed one for it; clear_contacts() drops those of an atom that came anew.
  int nhist;    // values per contact
  // Values a subclass keeps per contact after the law's (at the end of each history).
  virtual int extra_history() const { return 0; }
  int nkeys;    // keys per atom: surfaces times the most vertices
  static constexpr int MOST_VERTEX_SLOTS = 1 << 20;    // bound on the vertices a key can name
  virtual const double *stored_contact(int i, int key) const;
  virtual double *new_contact(int i, int key);
  virtual void clear_contacts(int i);
  virtual bool has_contacts(int i) const { return first_contact[i] >= 0; }
  virtual void set_keys(int n);    // more keys (polyhedra with more vertices)
  // The pool's contacts of atom i for a subclass's own loop (plain storage only):
  // the values of key (null for none), the keys it has, one dropped.
  double *contact_values(int i, int key);
  void contact_keys(int i, std::vector<int> &keys) const;
  void drop_contact(int i, int key);

  double energy, wall_load[6];
  int reduced;
  class PolyhedronAtoms *avec;      // polyhedra: contacts at the vertex balls

 private:
  ExaDEM::ContactSpec spec;
  double energy_all, wall_load_all[6];
  bool registered;         // with the atom's callbacks
  int *first_contact;      // per atom: its first slot in the pool, -1 for none
  int nfirst = 0;          // atoms first_contact holds
  ExaDEM::SlotPool pool;
  double fresh[MOST_HISTORY] = {};    // a contact's history before it has a slot
  std::vector<int> near;    // the atoms that may touch (list_near_atoms)
  std::vector<unsigned char> away;    // (list_near_atoms) whether atom i is away from all surfaces
  std::vector<double> bounds;         // (list_near_atoms) bounding radii plus the margin
  bigint near_build = -1;             // the neighbor build near was listed at,
  int near_atoms = -1;                // the local atoms then,
  ExaDEM::Vec3 near_offset;           // and where the wall stood
  bool stability_warn = false;    // 'stability warn': a timestep beyond the limit only warns
  class FixExaDEMShapes *shapes;

  void check_start_side();
  void allocate_history();
  void report_collision_time();

 protected:
  // the balls atom i touches walls with (returns their radius), its bounding radius,
  // its shape (polyhedra; null for spheres)
  double contact_balls(int i, std::vector<ExaDEM::Vec3> &balls) const;
  double polyhedron_bound(int i) const;
  const ExaDEM::Shape *shape_of(int i) const;
  // the features of a shape that key contacts (keys per feature: nsurfaces())
  virtual int keyed_features(const ExaDEM::Shape &sh) const;
};

}    // namespace LAMMPS_NS

#endif
