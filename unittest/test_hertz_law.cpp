/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

// Unit tests of the Hertz-Mindlin kernels (exadem_hertz_law.h) against closed forms and
// the dimensionless damped Hertz impact, integrated here.

#include "exadem_hertz_law.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ExaDEM;

namespace {

// s'' = -s^(3/2) - 2 Z s^(1/4) s', s(0) = 0, s'(0) = 1 until s returns to 0 (classical
// Runge-Kutta): the impact of any Hertz contact whose dashpot is 2 Z sqrt(kn m*), kn
// the secant stiffness, in units of its velocity and of (m*/k)^(2/5) v^(-1/5).
void dimensionless_impact(double z, double &restitution, double &duration)
{
  auto acceleration = [z](double s, double v) {
    return s > 0.0 ? -s * std::sqrt(s) - 2.0 * z * std::sqrt(std::sqrt(s)) * v : 0.0;
  };
  const double h = 2e-5;
  double s = 0.0, v = 1.0, t = 0.0;
  for (int step = 0; step < 10000000; step++) {
    const double k1s = v, k1v = acceleration(s, v);
    const double k2s = v + 0.5 * h * k1v, k2v = acceleration(s + 0.5 * h * k1s, k2s);
    const double k3s = v + 0.5 * h * k2v, k3v = acceleration(s + 0.5 * h * k2s, k3s);
    const double k4s = v + h * k3v, k4v = acceleration(s + h * k3s, k4s);
    const double s_next = s + h / 6.0 * (k1s + 2.0 * k2s + 2.0 * k3s + k4s);
    const double v_next = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (s_next <= 0.0 && step > 0) {
      const double f = s / (s - s_next);
      duration = t + f * h;
      restitution = -(v + f * (v_next - v));
      return;
    }
    s = s_next;
    v = v_next;
    t += h;
  }
  duration = restitution = NAN;
}

ContactParams hertz(double estar, double gstar)
{
  ContactParams p;
  p.law = LAW_HERTZ;
  p.estar = estar;
  p.gstar = gstar;
  return p;
}

}    // namespace

// LIGGGHTS's mapping of the restitution onto the dashpot gives that restitution exactly
TEST(HertzLaw, RestitutionIsTheOneAsked)
{
  for (double e : {0.05, 0.2, 0.5, 0.8, 0.95, 0.999}) {
    double rest, duration;
    dimensionless_impact(hertz_damping_ratio(e), rest, duration);
    EXPECT_NEAR(rest, e, 2e-7) << "e = " << e;
  }
  EXPECT_EQ(hertz_damping_ratio(1.0), 0.0);
}

// undamped: t_c = (4/5) B(2/5, 1/2) dn_max / v, dn_max = (5/4)^(2/5) in these units
TEST(HertzLaw, UndampedDurationIsHertzs)
{
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  double rest, duration;
  dimensionless_impact(0.0, rest, duration);
  EXPECT_NEAR(rest, 1.0, 1e-8);
  EXPECT_NEAR(duration, 0.8 * beta * std::pow(1.25, 0.4), 1e-5);

  // the same through the code's formulas, in units: k = 4/3 E* sqrt(R*)
  const ContactParams p = hertz(3e7, 1e7);
  const double reff = 0.002, meff = 1e-4, v = 0.7;
  const double k = 4.0 / 3.0 * p.estar * std::sqrt(reff);
  const double unit_time = std::pow(meff / k, 0.4) * std::pow(v, -0.2);
  EXPECT_NEAR(hertz_collision_time(p, reff, meff, v) / (duration * unit_time), 1.0, 1e-5);
  EXPECT_NEAR(hertz_max_overlap(p, reff, meff, v) / (std::pow(1.25, 0.4) * v * unit_time), 1.0,
              1e-12);
}

TEST(HertzLaw, EffectiveModuli)
{
  // one material: E* = E / (2 (1 - nu^2)), G* = E / (4 (2 - nu)(1 + nu))
  const double e = 210e9, nu = 0.3;
  EXPECT_NEAR(hertz_estar(e, nu, e, nu) / (e / (2.0 * (1.0 - nu * nu))), 1.0, 1e-15);
  EXPECT_NEAR(hertz_gstar(e, nu, e, nu) / (e / (4.0 * (2.0 - nu) * (1.0 + nu))), 1.0, 1e-15);
  // a rigid partner leaves the soft body's compliance alone
  EXPECT_NEAR(hertz_estar(1e7, 0.25, 1e300, 0.3), 1e7 / (1.0 - 0.0625), 1e-6);
}

TEST(HertzLaw, StiffnessesAtTheOverlap)
{
  const ContactParams p = hertz(2e8, 7e7);
  const double reff = 0.01, dn = 3e-5;
  const ContactParams local = hertz_at_overlap(p, reff, dn);
  EXPECT_NEAR(local.kn * dn / (4.0 / 3.0 * p.estar * std::sqrt(reff) * std::pow(dn, 1.5)), 1.0, 1e-14);
  EXPECT_NEAR(local.kt / (8.0 * p.gstar * std::sqrt(reff * dn)), 1.0, 1e-14);
  EXPECT_EQ(local.law, LAW_HERTZ);
}

// displacement kept: the force follows kt(dn) / kt(dn one step back)
TEST(HertzLaw, KeptTangentialSpring)
{
  ContactParams p = hertz(2e8, 7e7);
  const Vec3 ft = {1.0, -2.0, 0.5};
  const double dn = 4e-5, vn = -0.01, dt = 1e-3;    // closing: one step back dn was 3e-5
  p.tangential_displacement = 1;
  const Vec3 kept = hertz_kept_tangential(p, ft, dn, vn, dt);
  const double ratio = std::sqrt(dn / (dn + vn * dt));
  EXPECT_NEAR(kept.x, ratio * ft.x, 1e-15);
  EXPECT_NEAR(kept.y, ratio * ft.y, 1e-15);
  EXPECT_NEAR(ratio, std::sqrt(4.0 / 3.0), 1e-12);
  // a contact that began within the step keeps what it has (nothing)
  const Vec3 fresh = hertz_kept_tangential(p, ft, 1e-6, -0.01, dt);
  EXPECT_EQ(fresh.x, ft.x);
  p.tangential_displacement = 0;
  EXPECT_EQ(hertz_kept_tangential(p, ft, dn, vn, dt).y, ft.y);
}

// the stable timestep is the linear law's with the tangent stiffness 3/2 kn
TEST(HertzLaw, StableTimestep)
{
  ContactParams p = hertz(2e8, 1e3);    // (kt negligible)
  const double reff = 0.01, meff = 1e-3, dn = 1e-4;
  const ContactParams local = hertz_at_overlap(p, reff, dn);
  EXPECT_NEAR(hertz_stable_timestep(p, reff, meff, dn), 2.0 / std::sqrt(1.5 * local.kn / meff), 1e-15);
}
