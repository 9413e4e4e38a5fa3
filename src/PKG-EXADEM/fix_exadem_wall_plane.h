/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/plane

   An infinite plane, fixed or translating at constant velocity, in contact
   with spheres through the package's contact law (the wall has infinite
   mass). The tangential spring of each particle-wall contact is kept per atom:
   it migrates with the atom and is stored in restart files.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(exadem/wall/plane,FixExaDEMWallPlane);
// clang-format on
#else

#ifndef LMP_FIX_EXADEM_WALL_PLANE_H
#define LMP_FIX_EXADEM_WALL_PLANE_H

#include "exadem_contact_law.h"
#include "fix.h"

namespace LAMMPS_NS {

class FixExaDEMWallPlane : public Fix {
 public:
  FixExaDEMWallPlane(class LAMMPS *, int, char **);
  ~FixExaDEMWallPlane() override;
  int setmask() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;

  void write_restart(FILE *) override;
  void restart(char *) override;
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

 private:
  ExaDEM::ContactParams law;
  ExaDEM::Vec3 origin, normal, wall_velocity;    // plane through origin at time_origin
  bigint time_origin;
  double **history;        // per atom: spring (3), drift velocity, dashpot force, contact flag
  double energy;           // elastic energy of the contacts
  double wall_load[6];     // force and torque (about the point) the particles exert
  double energy_all, wall_load_all[6];
  int reduced;

  ExaDEM::Vec3 point_at(bigint step) const;
  void check_start_side();
};

}    // namespace LAMMPS_NS

#endif
#endif
