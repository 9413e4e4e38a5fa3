/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM: fix EXADEM/HALFSTEP (internal, created by the exadem pair styles)

   Velocity-Verlet hands force routines velocities half a step behind the
   positions, and the contact law relies on that (normal_velocity_vv). The setup
   force evaluation of a run, however, sees the full-step velocities that the
   previous step left, so a run continued by a second 'run' command or through
   a restart file would start from forces that differ from those of an unsplit
   run. This fix keeps the last forces and torques of each atom (migrating with
   it and stored in restart files) and, during the setup force evaluation only,
   presents the velocities half a step back: v - dt/2 f/m, omega - dt/2 t/I.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(EXADEM/HALFSTEP,FixExaDEMHalfStep);
// clang-format on
#else

#ifndef LMP_FIX_EXADEM_HALFSTEP_H
#define LMP_FIX_EXADEM_HALFSTEP_H

#include "fix.h"

namespace LAMMPS_NS {

class FixExaDEMHalfStep : public Fix {
 public:
  FixExaDEMHalfStep(class LAMMPS *, int, char **);
  ~FixExaDEMHalfStep() override;
  int setmask() override;
  void post_run() override;
  void setup_pre_force(int) override;
  void setup(int) override;
  void min_setup(int) override;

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
  double **last_force;    // per atom: fx fy fz tx ty tz of the last step
  bool have_forces;       // last_force holds the forces of the last step taken
  bool shifted;           // velocities are shifted back right now

  void shift_velocities(double sign);
};

}    // namespace LAMMPS_NS

#endif
#endif
