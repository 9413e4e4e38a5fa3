/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: the contact law, shared by every user of it.

   Small stateless functions: parameters in a plain struct, inputs by value.
   The sphere pair style, the walls, the polyhedron pair style and the Kokkos
   variants all call these, so they evaluate the very same expressions.

   Conventions for one contact between bodies i and j:
     n     unit normal pointing from j to i
     dn    overlap (> 0 in contact)
     vrel  velocity of i's material point at the contact minus j's
     force returned is the force on i; j receives its opposite.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_CONTACT_LAW_H
#define LMP_EXADEM_CONTACT_LAW_H

#include "exadem_compiler.h"

#include <cmath>

namespace ExaDEM {

struct Vec3 {
  double x, y, z;
};

EXADEM_INLINE Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
EXADEM_INLINE Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
EXADEM_INLINE Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
EXADEM_INLINE Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
EXADEM_INLINE double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
EXADEM_INLINE Vec3 cross(Vec3 a, Vec3 b)
{
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// The contact law of a coefficient set: the package's linear spring-dashpot,
// Hertz-Mindlin (exadem_hertz_law.h), ExaDEM's own linear law (exadem_compat_law.h).
enum ContactLaw { LAW_HOOKE = 0, LAW_HERTZ = 1, LAW_EXADEM = 2 };

// Coefficients of one type pair (or of a wall).
struct ContactParams {
  double kn = 0.0;          // normal spring stiffness
  double kt = 0.0;          // tangential spring stiffness
  double mu = 0.0;          // Coulomb friction coefficient
  double damp_ratio = 0.0;  // normal damping as a fraction of critical: c = 2 Z sqrt(kn meff)
  double gamman = 0.0;      // normal damping per unit mass: c = meff gamman
  double fc = 0.0;          // cohesive force at contact (0: no cohesion)
  double dncut = 0.0;       // separation at which the cohesive force has fallen to zero
  double kr = 0.0;          // rolling spring stiffness, moment per radian (0: no rolling resistance)
  double mur = 0.0;         // rolling friction: moment cap mur R_eff F_n
  // Sphero-polyhedra: 0 sizes each feature contact's dashpot with the pair's whole
  // m_eff (ExaDEM's choice: n simultaneous contacts damp like n dashpots), 1 with
  // m_eff / n, so that the n together give the pair the restitution asked for.
  int damping_per_pair = 0;
  // Hertz-Mindlin (law LAW_HERTZ, exadem_hertz_law.h): the effective moduli; kn and kt
  // are then those at a contact's overlap (hertz_at_overlap()), damp_ratio relative to
  // that kn. (After the members above: restart files of the layout without these
  // are read into the front of this one.)
  double estar = 0.0;    // effective Young's modulus E*
  double gstar = 0.0;    // effective shear modulus G*
  int law = LAW_HOOKE;
  int tangential_displacement = 0;    // 1: the tangential spring's displacement is kept
};

// The mass a feature contact's law is evaluated with when the pair (or a body and a
// wall surface) has n contacts in overlap at once.
EXADEM_INLINE double contact_mass(const ContactParams &p, double meff, int n)
{
  return (p.damping_per_pair && n > 1) ? meff / n : meff;
}

// Effective mass of a contact; a frozen particle acts as a wall of infinite mass.
EXADEM_INLINE double effective_mass(double mi, double mj, bool frozen_i, bool frozen_j)
{
  if (frozen_i) return mj;
  if (frozen_j) return mi;
  return mi * mj / (mi + mj);
}

// Damping ratio of the linear spring-dashpot whose coefficient of restitution is e,
// from e = exp(-pi Z / sqrt(1 - Z^2)) (damped oscillator, contact ends at zero overlap).
EXADEM_INLINE double damping_ratio_from_restitution(double e)
{
  if (e >= 1.0) return 0.0;
  const double l = std::log(e);
  return -l / std::sqrt(M_PI * M_PI + l * l);
}

EXADEM_INLINE double restitution_from_damping_ratio(double z)
{
  if (z >= 1.0) return 0.0;
  return std::exp(-M_PI * z / std::sqrt(1.0 - z * z));
}

// Viscous normal damping coefficient c of the pair, force = -c vn.
EXADEM_INLINE double damping_coefficient(const ContactParams &p, double meff)
{
  double c = meff * p.gamman;
  if (p.damp_ratio > 0.0) c += 2.0 * p.damp_ratio * std::sqrt(p.kn * meff);
  return c;
}

// Duration of a linear spring-dashpot collision: half a damped period, pi / omega_d.
// Infinite at or beyond critical damping (the bodies never separate).
EXADEM_INLINE double collision_time(const ContactParams &p, double meff)
{
  const double w0sq = p.kn / meff;
  const double g = damping_coefficient(p, meff) / (2.0 * meff);
  const double wdsq = w0sq - g * g;
  if (wdsq <= 0.0) return INFINITY;
  return M_PI / std::sqrt(wdsq);
}

// The law of k equal contacts of one pair acting at once along one normal, as a single
// contact (a face lying flat on a face or a wall touches at its k corners): k times the
// springs and, with damping per_contact, k times the dashpot (with per_pair each contact
// takes m_eff / k, and the dashpot of the whole is the one contact's).
EXADEM_INLINE ContactParams parallel_contacts(const ContactParams &p, int k)
{
  ContactParams q = p;
  q.kn *= k;
  q.kt *= k;
  if (!p.damping_per_pair) {
    q.gamman *= k;
    q.damp_ratio *= std::sqrt((double) k);
  }
  return q;
}

// The law whose normal spring is k, the stiffest mode of the springs of several
// contacts with their tangential ones counted in (no tangential spring left), with the
// dashpot of p.
EXADEM_INLINE ContactParams stiffest_mode(const ContactParams &p, double k)
{
  ContactParams q = p;
  q.damp_ratio *= std::sqrt(p.kn / k);    // (the same coefficient c)
  q.kn = k;
  q.kt = 0.0;
  return q;
}

// Largest timestep the integration of a contact is stable at. Velocity Verlet on a
// spring of angular frequency w is stable for w dt < 2; the stiffest mode is the
// normal spring (kn / m_eff) or the tangential one, whose effective mass for solid
// spheres is 2/7 m_eff (sliding and turning together: 3.5 kt / m_eff). The dashpot,
// with the extrapolated normal velocity, is stable for c dt / m_eff < 1.
EXADEM_INLINE double stable_timestep(const ContactParams &p, double meff)
{
  const double stiffest = p.kn > 3.5 * p.kt ? p.kn : 3.5 * p.kt;
  double limit = 2.0 / std::sqrt(stiffest / meff);
  const double c = damping_coefficient(p, meff);
  if (c * limit > meff) limit = meff / c;
  return limit;
}

// Normal force magnitude (positive: repulsive): Hooke spring plus viscous dashpot,
// F = kn dn - c vn  (Cundall & Strack 1979), less the cohesive force fc if any.
// vn = dot(vrel, n) < 0 while approaching.
EXADEM_INLINE double normal_force(const ContactParams &p, double dn, double vn, double meff)
{
  return p.kn * dn - damping_coefficient(p, meff) * vn - p.fc;
}

// The part of the normal force fixed by the overlap alone (no dashpot), for any dn:
// in contact the spring less the cohesion, kn dn - fc; apart, ExaDEM's linear
// cohesive attraction, from fc at contact to zero at the separation dncut,
// -fc (1 + dn / dncut) for -dncut < dn <= 0. Continuous at dn = 0.
EXADEM_INLINE double static_normal_force(const ContactParams &p, double dn)
{
  if (dn > 0.0) return p.kn * dn - p.fc;
  if (dn > -p.dncut) return -p.fc * (1.0 + dn / p.dncut);
  return 0.0;
}

// Overlap below which a pair interacts: 0 without cohesion, -dncut with it.
EXADEM_INLINE double interaction_overlap(const ContactParams &p)
{
  return p.fc > 0.0 ? -p.dncut : 0.0;
}

// Velocity-Verlet hands force routines velocities half a step behind the
// positions (vn_half): a dashpot evaluated with them lags by dt/2, an O(dt) error
// in restitution and contact time. This is the normal velocity at the step:
//  - during a contact, extrapolated from the half-step velocities of this step and
//    of the last one, vn = (3 vn_half - vn_half_last) / 2: it follows the whole
//    relative acceleration (other contacts, gravity), is exact at rest, and is
//    stable for c dt / meff < 1 (beyond what the timestep warning allows);
//  - at the first step (overlap dn_prev <= 0 one step back), predicted from the
//    contact's own force, implicit in the dashpot.
EXADEM_INLINE double normal_velocity_vv(const ContactParams &p, double dn, double dn_prev,
                                        double vn_half, double vn_half_last, double meff,
                                        double dt)
{
  if (dn_prev > 0.0) return 1.5 * vn_half - 0.5 * vn_half_last;
  const double c = damping_coefficient(p, meff);
  const double h = 0.5 * dt;
  // vn = vn_half + (dt/2) (kn dn - c vn) / meff, solved for vn
  return (meff * vn_half + h * p.kn * dn) / (meff + h * c);
}

// The normal force as a velocity-Verlet step of length dt should see it, vn being
// the velocity from normal_velocity_vv(). The step turns the force at t into a
// kick over the window [t - dt/2, t + dt/2]; the dashpot jumps from zero when a
// contact starts, so at its first step (dn_prev <= 0) it is weighted by the time
// the contact spent in this window and in the previous one, which saw no contact:
// dt/2 + tau, tau = dt dn / (dn - dn_prev) being the time since the onset. The end
// of a contact is settled by separation_force() one step later. The law is
// unchanged as dt -> 0; restitution and contact time converge at O(dt^2).
EXADEM_INLINE double normal_force_vv(const ContactParams &p, double dn, double dn_prev, double vn,
                                     double meff)
{
  const double c = damping_coefficient(p, meff);
  if (c == 0.0) return p.kn * dn - p.fc;
  const double w = (dn_prev <= 0.0) ? 0.5 + dn / (dn - dn_prev) : 1.0;
  return p.kn * dn - w * c * vn - p.fc;
}

// Dashpot impulse owed by a contact that ended during the last drift (overlap
// dn_prev > 0 one step back, dn <= 0 now), applied as a normal force (along n,
// on i). The last contact step credited its whole kick window; the contact
// lasted dt/2 + tau_off within that window and the present one, tau_off =
// dt dn_prev / (dn_prev - dn) being the time from that step to the separation,
// so the difference is settled here.
EXADEM_INLINE double separation_force(const ContactParams &p, double dn_prev, double dn,
                                      double vn_half, double meff, double dt)
{
  const double c = damping_coefficient(p, meff);
  if (c == 0.0) return 0.0;
  const double tau_off = dn_prev / (dn_prev - dn);    // in units of dt
  return -(tau_off - 0.5) * c * vn_half;
}

// Tangential spring force with Coulomb cap (Cundall & Strack 1979).
// ft is the spring force on i kept from the previous step: it is first brought
// back onto the current tangent plane, then loaded by the tangential velocity
// vt over dt, then capped at mu times the normal load (gross sliding). The load
// is the normal force plus the cohesive force, fn + fc (ExaDEM's choice: a
// cohesive contact resists sliding as if pressed by fc); a contact whose load is
// negative (the dashpot pulling at the end of an impact) transmits no friction.
// Returns the new force; the caller stores it as the contact's history.
EXADEM_INLINE Vec3 tangential_force(const ContactParams &p, Vec3 n, Vec3 vt, double fn,
                                    double dt, Vec3 ft)
{
  ft = ft - dot(ft, n) * n;
  ft = ft - (p.kt * dt) * vt;
  const double load = fn + p.fc;
  const double cap = load > 0.0 ? p.mu * load : 0.0;
  const double ftsq = dot(ft, ft);
  if (ftsq > cap * cap) ft = (cap / std::sqrt(ftsq)) * ft;
  return ft;
}

// Rolling resistance: a rolling spring (elastic-plastic spring-dashpot model
// without its dashpot, Ai et al. 2011; ExaDEM's rolling moment). m is the moment
// on i kept from the previous step; it is brought back onto the tangent plane,
// loaded by the relative rolling velocity (the tangential part of w_i - w_j;
// the twist about n is left free) over dt, and capped at mur R_eff times the
// normal load fn + fc. Returns the new moment on i (j receives its opposite).
EXADEM_INLINE Vec3 rolling_moment(const ContactParams &p, Vec3 n, Vec3 wrel, double fn,
                                  double reff, double dt, Vec3 m)
{
  m = m - dot(m, n) * n;
  const Vec3 wroll = wrel - dot(wrel, n) * n;
  m = m - (p.kr * dt) * wroll;
  const double load = fn + p.fc;
  const double cap = load > 0.0 ? p.mur * reff * load : 0.0;
  const double msq = dot(m, m);
  if (msq > cap * cap) m = (cap / std::sqrt(msq)) * m;
  return m;
}

// Elastic energy stored in a contact: normal and tangential springs and the
// cohesive potential, whose zero is at the separation dncut (the integral of
// static_normal_force over the overlap, from -dncut).
EXADEM_INLINE double elastic_energy(const ContactParams &p, double dn, Vec3 ft)
{
  double e = 0.0;
  if (dn > 0.0) e = 0.5 * p.kn * dn * dn;
  if (p.fc > 0.0) {
    const double d = dn > 0.0 ? 0.0 : (dn > -p.dncut ? dn : -p.dncut);    // cohesive zone's part
    e -= p.fc * (d + 0.5 * d * d / p.dncut + 0.5 * p.dncut);
    if (dn > 0.0) e -= p.fc * dn;
  }
  if (p.kt > 0.0) e += 0.5 * dot(ft, ft) / p.kt;
  return e;
}

// Energy of the rolling spring.
EXADEM_INLINE double rolling_energy(const ContactParams &p, Vec3 m)
{
  return p.kr > 0.0 ? 0.5 * dot(m, m) / p.kr : 0.0;
}

// Relative velocity at the contact point of two spheres (or of any two bodies
// given their contact-point lever arms): arm_i = contact - x_i, arm_j = contact - x_j.
EXADEM_INLINE Vec3 contact_velocity(Vec3 vi, Vec3 wi, Vec3 arm_i, Vec3 vj, Vec3 wj, Vec3 arm_j)
{
  return (vi + cross(wi, arm_i)) - (vj + cross(wj, arm_j));
}

// One contact evaluated within a velocity-Verlet step of length dt (vrel half a
// step behind the positions): total force on i and the new history.
struct ContactForce {
  Vec3 force;    // on i (fn n + ft)
  Vec3 ft;       // tangential spring force, to store as history
  double fn;         // normal force magnitude
  double vn_half;    // normal velocity of this step's drift, to store as history
  double vn;         // normal velocity the dashpot used, to store as history
};

// dn_prev: overlap one step back, <= 0 at the first step of the contact (only its
// sign matters afterwards); vn_half_last: the stored vn_half of the last step.
EXADEM_INLINE ContactForce contact_force(const ContactParams &p, Vec3 n, double dn, double dn_prev,
                                         Vec3 vrel, double vn_half_last, double meff, double dt,
                                         Vec3 ft_old)
{
  ContactForce c;
  c.vn_half = dot(vrel, n);
  const Vec3 vt = vrel - c.vn_half * n;
  c.vn = normal_velocity_vv(p, dn, dn_prev, c.vn_half, vn_half_last, meff, dt);
  c.fn = normal_force_vv(p, dn, dn_prev, c.vn, meff);
  c.ft = tangential_force(p, n, vt, c.fn, dt, ft_old);
  c.force = c.fn * n + c.ft;
  return c;
}

}    // namespace ExaDEM

#endif
