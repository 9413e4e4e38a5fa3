/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix nve/polyhedron
------------------------------------------------------------------------- */

#include "fix_nve_polyhedron.h"

#include "atom_vec_polyhedron.h"
#include "fix_exadem_shapes.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "math_extra.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace FixConst;

FixNVEPolyhedron::FixNVEPolyhedron(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dtv(0.0), dtf(0.0), avec(nullptr), shapes(nullptr)
{
  if (narg != 3) error->all(FLERR, "fix {} nve/polyhedron takes no arguments, got '{}'", id, arg[3]);
  if (!polyhedron_atoms(atom))
    error->all(FLERR, "fix {} nve/polyhedron requires atom_style polyhedron, not {}", id,
               atom->atom_style);
  time_integrate = 1;
}

int FixNVEPolyhedron::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

void FixNVEPolyhedron::init()
{
  avec = polyhedron_atoms(atom);
  shapes = FixExaDEMShapes::of(lmp, true);
  moments_per_mass.assign(3 * (atom->ntypes + 1), 0.0);
  spherical_top.assign(atom->ntypes + 1, 0);
  for (int t = 1; t <= atom->ntypes; t++) {
    const ExaDEM::Shape *s = shapes->shape_of_type(t);
    if (!s) continue;
    const ExaDEM::Vec3 ipm = s->inertia_per_mass;
    // (moments computed from a shape's faces may differ in their last digits: their
    // precession would be below round-off for as many turns)
    const double lo = MIN(ipm.x, MIN(ipm.y, ipm.z)), hi = MAX(ipm.x, MAX(ipm.y, ipm.z));
    spherical_top[t] = hi - lo <= 1e-12 * hi;
    const double mean = (ipm.x + ipm.y + ipm.z) / 3.0;
    moments_per_mass[3 * t] = spherical_top[t] ? mean : ipm.x;
    moments_per_mass[3 * t + 1] = spherical_top[t] ? mean : ipm.y;
    moments_per_mass[3 * t + 2] = spherical_top[t] ? mean : ipm.z;
  }
  reset_dt();
  // the angular velocity the setup forces see follows the (given) momentum
  update_omega();
}

void FixNVEPolyhedron::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

// principal moments of inertia of atom i (mass times the shape's I/m, which grows
// with the square of the scale)
void FixNVEPolyhedron::principal_moments(int i, double *moments) const
{
  const double m = atom->rmass[i] * avec->scale[i] * avec->scale[i];
  const double *ipm = &moments_per_mass[3 * atom->type[i]];
  moments[0] = m * ipm[0];
  moments[1] = m * ipm[1];
  moments[2] = m * ipm[2];
}

void FixNVEPolyhedron::update_omega()
{
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) omega_of(i);
}

// omega from the angular momentum and the orientation
void FixNVEPolyhedron::omega_of(int i)
{
  double moments[3];
  principal_moments(i, moments);
  if (spherical_top[atom->type[i]]) {
    for (int k = 0; k < 3; k++) atom->omega[i][k] = atom->angmom[i][k] / moments[0];
  } else {
    MathExtra::mq_to_omega(atom->angmom[i], avec->quat[i], moments, atom->omega[i]);
  }
}

void FixNVEPolyhedron::initial_integrate(int)
{
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) initial_step(i);
}

void FixNVEPolyhedron::final_integrate()
{
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) final_step(i);
}

// the first half kick, the drift, the turn
void FixNVEPolyhedron::initial_step(int i)
{
  double *x = atom->x[i], *v = atom->v[i], *f = atom->f[i];
  double *l = atom->angmom[i], *torque = atom->torque[i], *omega = atom->omega[i];
  const double dtq = 0.5 * dtv;
  const double dtfm = dtf / atom->rmass[i];
  for (int k = 0; k < 3; k++) {
    v[k] += dtfm * f[k];
    x[k] += dtv * v[k];
    l[k] += dtf * torque[k];
  }

  // The free rotation over dt. The space-frame angular momentum is constant in a
  // free rotation: it is kept as it is (exactly), only the orientation moves.
  if (l[0] == 0.0 && l[1] == 0.0 && l[2] == 0.0) {
    omega[0] = omega[1] = omega[2] = 0.0;
    return;
  }
  double moments[3], rot[3][3], lbody[3], p[4];
  principal_moments(i, moments);
  double *q = avec->quat[i];
  if (spherical_top[atom->type[i]]) {
    // omega = L / I stays fixed in space: a turn by |omega| dt about it
    const double w[3] = {l[0] / moments[0], l[1] / moments[0], l[2] / moments[0]};
    const double wnorm = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const double half = 0.5 * wnorm * dtv;
    const double along = std::sin(half) / wnorm;
    double turn[4] = {std::cos(half), along * w[0], along * w[1], along * w[2]};
    double before[4] = {q[0], q[1], q[2], q[3]};
    MathExtra::quatquat(turn, before, q);
    MathExtra::qnormalize(q);
    for (int k = 0; k < 3; k++) omega[k] = w[k];
    return;
  }
  // body-frame momentum as the conjugate quaternion momentum p = 2 q (0, L_body),
  // split into rotations about the principal axes
  MathExtra::quat_to_mat(q, rot);
  MathExtra::transpose_matvec(rot, l, lbody);
  MathExtra::quatvec(q, lbody, p);
  for (int k = 0; k < 4; k++) p[k] *= 2.0;
  MathExtra::no_squish_rotate(3, p, q, moments, dtq);
  MathExtra::no_squish_rotate(2, p, q, moments, dtq);
  MathExtra::no_squish_rotate(1, p, q, moments, dtv);
  MathExtra::no_squish_rotate(2, p, q, moments, dtq);
  MathExtra::no_squish_rotate(3, p, q, moments, dtq);
  MathExtra::qnormalize(q);
  MathExtra::mq_to_omega(l, q, moments, omega);
}

// the second half kick
void FixNVEPolyhedron::final_step(int i)
{
  double *v = atom->v[i], *f = atom->f[i], *l = atom->angmom[i], *torque = atom->torque[i];
  const double dtfm = dtf / atom->rmass[i];
  for (int k = 0; k < 3; k++) {
    v[k] += dtfm * f[k];
    l[k] += dtf * torque[k];
  }
  omega_of(i);
}
