/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM: common part of the exadem wall fixes (not a style itself)

   A rigid wall of infinite mass in contact with the spheres of the group
   through the package's contact law. A subclass gives the geometry (overlap and
   normal of a sphere, velocity of the surface, torque reference point); this
   class evaluates the law, keeps the tangential history per atom (migrating
   with it and stored in restart files), and reports energy, load and virial.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_EXADEM_WALL_H
#define LMP_FIX_EXADEM_WALL_H

#include "exadem_coeffs.h"
#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixExaDEMWall : public Fix {
 public:
  FixExaDEMWall(class LAMMPS *, int, char **);
  ~FixExaDEMWall() override;
  int setmask() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;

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

  // Overlap of a sphere (center x, radius r) with the wall at timestep step, and
  // the unit normal from the wall towards the sphere. <= 0 when apart.
  virtual double overlap(const ExaDEM::Vec3 &x, double r, bigint step,
                         ExaDEM::Vec3 &normal) const = 0;
  // Velocity of the wall's material at point q.
  virtual ExaDEM::Vec3 surface_velocity(const ExaDEM::Vec3 &q, bigint step) const = 0;
  // Point the torque on the wall is taken about.
  virtual ExaDEM::Vec3 reference_point(bigint step) const = 0;
  // A moving wall brings itself to timestep step (called before each evaluation:
  // overlap() is then asked about step and step - 1).
  virtual void move_to(bigint) {}

  // For the subclass's argument loop: a contact-law keyword at arg[iarg] is parsed
  // and its word count returned (0 if it is none); finish_law() after the loop and
  // the geometry checks (it also sets up the per-atom history).
  int parse_law_keyword(int narg, char **arg, int iarg);
  void finish_law();
  ExaDEM::Vec3 parse_vec3(int narg, char **arg, int iarg);

 private:
  ExaDEM::ContactSpec spec;
  double **history;    // per atom: spring (3), drift velocity, dashpot force, contact flag
  double energy, wall_load[6];
  double energy_all, wall_load_all[6];
  int reduced;

  void check_start_side();
  void allocate_history();
};

}    // namespace LAMMPS_NS

#endif
