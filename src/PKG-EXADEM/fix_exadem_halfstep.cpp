/* ----------------------------------------------------------------------
   PKG-EXADEM: fix EXADEM/HALFSTEP
------------------------------------------------------------------------- */

#include "fix_exadem_halfstep.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr int NVALUES = 6;
static constexpr double SPHERE_INERTIA = 0.4;    // I = 0.4 m r^2, as fix nve/sphere

FixExaDEMHalfStep::FixExaDEMHalfStep(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), last_force(nullptr), have_forces(false), shifted(false)
{
  if (narg != 3) error->all(FLERR, "fix EXADEM/HALFSTEP is internal and takes no arguments");
  restart_peratom = 1;
  create_attribute = 1;    // atoms created between runs start with no last force
  maxexchange = NVALUES;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++)
    for (int k = 0; k < NVALUES; k++) last_force[i][k] = 0.0;
}

FixExaDEMHalfStep::~FixExaDEMHalfStep()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(last_force);
}

int FixExaDEMHalfStep::setmask()
{
  return PRE_FORCE;    // for setup_pre_force(); the per-step pre_force() does nothing
}

/* ----------------------------------------------------------------------
   end of a run: atom->f still holds the forces of its last step (a later
   write_restart or run setup may reorder the atoms, which atom->f does not follow)
------------------------------------------------------------------------- */

void FixExaDEMHalfStep::post_run()
{
  double **f = atom->f;
  double **torque = atom->torque;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) {
      last_force[i][k] = f[i][k];
      last_force[i][3 + k] = torque[i][k];
    }
  have_forces = true;
}

void FixExaDEMHalfStep::setup_pre_force(int)
{
  int local = have_forces ? 1 : 0, any = 0;
  MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_MAX, world);
  if (!any) return;
  shift_velocities(-1.0);
  shifted = true;
}

void FixExaDEMHalfStep::setup(int)
{
  if (shifted) shift_velocities(1.0);
  shifted = false;
  have_forces = false;
}

void FixExaDEMHalfStep::min_setup(int)
{
  have_forces = false;    // a minimization moves the atoms: the last forces are stale
}

void FixExaDEMHalfStep::shift_velocities(double sign)
{
  const double half_dt = 0.5 * update->dt * sign;
  double **v = atom->v;
  double **omega = atom->omega;
  const double *rmass = atom->rmass;
  const double *radius = atom->radius;
  for (int i = 0; i < atom->nlocal; i++) {
    const double m = rmass[i];
    if (!(m > 0.0)) continue;
    const double inertia = SPHERE_INERTIA * m * radius[i] * radius[i];
    for (int k = 0; k < 3; k++) {
      v[i][k] += half_dt * last_force[i][k] / m;
      if (inertia > 0.0) omega[i][k] += half_dt * last_force[i][3 + k] / inertia;
    }
  }
  comm->forward_comm();    // ghosts carry the same velocities
}

/* ---------------------------------------------------------------------- */

double FixExaDEMHalfStep::memory_usage()
{
  return (double) atom->nmax * NVALUES * sizeof(double);
}

void FixExaDEMHalfStep::grow_arrays(int nmax)
{
  memory->grow(last_force, nmax, NVALUES, "exadem/halfstep:last_force");
}

void FixExaDEMHalfStep::set_arrays(int i)
{
  for (int k = 0; k < NVALUES; k++) last_force[i][k] = 0.0;
}

void FixExaDEMHalfStep::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < NVALUES; k++) last_force[j][k] = last_force[i][k];
}

int FixExaDEMHalfStep::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NVALUES; k++) buf[k] = last_force[i][k];
  return NVALUES;
}

int FixExaDEMHalfStep::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NVALUES; k++) last_force[nlocal][k] = buf[k];
  return NVALUES;
}

/* ----------------------------------------------------------------------
   restart files hold the forces of the step they were written at: atom->f
   during a run (restart N, at the end of a step), the copy taken at the end of
   the last run for write_restart
------------------------------------------------------------------------- */

int FixExaDEMHalfStep::pack_restart(int i, double *buf)
{
  buf[0] = NVALUES + 1;    // the count first: other fixes skip by it
  const bool in_run = update->whichflag != 0;
  for (int k = 0; k < 3; k++) {
    buf[1 + k] = in_run ? atom->f[i][k] : last_force[i][k];
    buf[4 + k] = in_run ? atom->torque[i][k] : last_force[i][3 + k];
  }
  return NVALUES + 1;
}

void FixExaDEMHalfStep::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < NVALUES; k++) last_force[nlocal][k] = extra[nlocal][m++];
  have_forces = true;
}

int FixExaDEMHalfStep::size_restart(int)
{
  return NVALUES + 1;
}

int FixExaDEMHalfStep::maxsize_restart()
{
  return NVALUES + 1;
}
