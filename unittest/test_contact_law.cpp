/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

// Unit tests of the contact-law kernels (exadem_contact_law.h) against closed forms.

#include "exadem_contact_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ExaDEM;

namespace {

ContactParams law(double kn, double kt, double mu, double z)
{
  ContactParams p;
  p.kn = kn;
  p.kt = kt;
  p.mu = mu;
  p.damp_ratio = z;
  return p;
}

double norm(Vec3 a) { return std::sqrt(dot(a, a)); }

// Rotation about a unit axis by angle a (Rodrigues).
Vec3 rotate(Vec3 v, Vec3 k, double a)
{
  return std::cos(a) * v + std::sin(a) * cross(k, v) + (dot(k, v) * (1.0 - std::cos(a))) * k;
}

// Head-on impact of a body of effective mass meff on a fixed one, integrated with
// velocity Verlet (half-step velocity at the force evaluation, as LAMMPS's nve does).
// Returns {contact time, restitution}.
std::pair<double, double> impact(const ContactParams &p, double meff, double v0, double dt)
{
  const Vec3 n = {0.0, 0.0, 1.0};
  double x = 0.3 * v0 * dt, v = -v0, t = 0.0, f = 0.0;    // x = -overlap
  double t_in = -1.0, t_out = -1.0, vn_last = 0.0;
  bool touching = false;
  while (t_out < 0.0 && t < 1e3) {
    v += 0.5 * dt * f / meff;
    const double x_old = x;
    x += dt * v;
    t += dt;
    const double dn = -x, dn_prev = -x_old;
    if (dn > 0.0) {
      const ContactForce c = contact_force(p, n, dn, dn_prev, {0.0, 0.0, v}, vn_last, meff, dt, {0.0, 0.0, 0.0});
      f = c.force.z;
      vn_last = c.vn_half;
      if (!touching) t_in = t - dt * x / (x - x_old);
      touching = true;
    } else if (touching) {
      f = separation_force(p, dn_prev, dn, v, meff, dt);
      t_out = t - dt * x / (x - x_old);
    } else {
      f = 0.0;
    }
    v += 0.5 * dt * f / meff;
  }
  v += 0.5 * dt * f / meff;    // first half-kick of the next step
  return {t_out - t_in, v / v0};
}

}    // namespace

TEST(DampingConversion, RoundTrip)
{
  for (double e : {0.05, 0.3, 0.5, 0.7, 0.9, 0.99}) {
    const double z = damping_ratio_from_restitution(e);
    EXPECT_GT(z, 0.0);
    EXPECT_LT(z, 1.0);
    EXPECT_NEAR(restitution_from_damping_ratio(z), e, 1e-12);
  }
  EXPECT_EQ(damping_ratio_from_restitution(1.0), 0.0);
  EXPECT_EQ(restitution_from_damping_ratio(1.0), 0.0);
  EXPECT_DOUBLE_EQ(restitution_from_damping_ratio(0.0), 1.0);
}

TEST(DampingCoefficient, RatioAndGamma)
{
  ContactParams p = law(1e5, 0, 0, 0.3);
  EXPECT_DOUBLE_EQ(damping_coefficient(p, 2.0), 2.0 * 0.3 * std::sqrt(1e5 * 2.0));
  p.damp_ratio = 0.0;
  p.gamman = 50.0;
  EXPECT_DOUBLE_EQ(damping_coefficient(p, 0.5), 25.0);
}

TEST(CollisionTime, ClosedForm)
{
  const double kn = 2e5, m = 0.01, z = 0.2;
  const ContactParams p = law(kn, 0, 0, z);
  const double w0 = std::sqrt(kn / m);
  EXPECT_NEAR(collision_time(p, m), M_PI / (w0 * std::sqrt(1 - z * z)), 1e-15);
  EXPECT_TRUE(std::isinf(collision_time(law(kn, 0, 0, 1.0), m)));
}

TEST(NormalForce, SpringAndDashpot)
{
  const ContactParams p = law(1000.0, 0, 0, 0.5);
  EXPECT_DOUBLE_EQ(normal_force(p, 0.01, 0.0, 1.0), 10.0);
  // approaching (vn < 0): the dashpot adds repulsion
  const double c = damping_coefficient(p, 1.0);
  EXPECT_DOUBLE_EQ(normal_force(p, 0.01, -2.0, 1.0), 10.0 + 2.0 * c);
  EXPECT_DOUBLE_EQ(normal_force(p, 0.01, 2.0, 1.0), 10.0 - 2.0 * c);
}

// Restitution and contact time of the integrated impact against the analytic
// linear spring-dashpot solution; the error must shrink with dt.
TEST(Impact, MatchesAnalyticSolution)
{
  const double kn = 1e5, m = 1e-3, v0 = 0.7;
  for (double e : {1.0, 0.9, 0.5, 0.2}) {
    const ContactParams p = law(kn, 0, 0, damping_ratio_from_restitution(e));
    const double tc = collision_time(p, m);
    double err[2];
    int k = 0;
    for (int steps : {50, 1000}) {
      const double tol = steps == 50 ? 5e-3 : 2e-4;
      auto [t, e_num] = impact(p, m, v0, tc / steps);
      EXPECT_LT(std::fabs(t - tc) / tc, tol) << "e=" << e << " steps=" << steps;
      EXPECT_LT(std::fabs(e_num - e) / e, tol) << "e=" << e << " steps=" << steps;
      err[k++] = std::fabs(e_num - e) + std::fabs(t - tc) / tc;
    }
    EXPECT_LT(err[1], err[0]) << "e=" << e;
  }
}

TEST(Tangential, StickingSpringIsLinear)
{
  const ContactParams p = law(1e4, 3e3, 0.5, 0.0);
  const Vec3 n = {0, 0, 1}, vt = {0.01, -0.02, 0};
  const double dt = 1e-4, fn = 100.0;
  const Vec3 ft = tangential_force(p, n, vt, fn, dt, {0, 0, 0});
  EXPECT_DOUBLE_EQ(ft.x, -p.kt * dt * vt.x);
  EXPECT_DOUBLE_EQ(ft.y, -p.kt * dt * vt.y);
  EXPECT_DOUBLE_EQ(ft.z, 0.0);
}

TEST(Tangential, CoulombCap)
{
  const ContactParams p = law(1e4, 3e3, 0.4, 0.0);
  const Vec3 n = {0, 0, 1}, vt = {3.0, 4.0, 0};
  const double fn = 10.0;
  const Vec3 ft = tangential_force(p, n, vt, fn, 1.0, {0, 0, 0});
  EXPECT_NEAR(norm(ft), p.mu * fn, 1e-12);
  EXPECT_NEAR(ft.x / norm(ft), -0.6, 1e-12);
  EXPECT_NEAR(ft.y / norm(ft), -0.8, 1e-12);
  // a contact in tension transmits no friction
  EXPECT_EQ(norm(tangential_force(p, n, vt, -fn, 1.0, {0, 0, 0})), 0.0);
  // no friction, no tangential force
  const ContactParams q = law(1e4, 3e3, 0.0, 0.0);
  EXPECT_EQ(norm(tangential_force(q, n, vt, fn, 1.0, {1, 1, 0})), 0.0);
}

TEST(Tangential, HistoryBroughtToTangentPlane)
{
  const ContactParams p = law(1e4, 3e3, 10.0, 0.0);
  const Vec3 n = {0, 0, 1};
  const Vec3 ft = tangential_force(p, n, {0, 0, 0}, 100.0, 1e-4, {1.0, 2.0, 5.0});
  EXPECT_DOUBLE_EQ(ft.x, 1.0);
  EXPECT_DOUBLE_EQ(ft.y, 2.0);
  EXPECT_DOUBLE_EQ(ft.z, 0.0);
}

// Seen from j, the same contact gives the opposite force (action = reaction).
TEST(Contact, SwapSymmetry)
{
  std::mt19937 gen(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const ContactParams p = law(1e4, 2e3, 0.3, 0.4);
  for (int k = 0; k < 1000; k++) {
    Vec3 n = {u(gen), u(gen), u(gen)};
    n = (1.0 / norm(n)) * n;
    const Vec3 vrel = {u(gen), u(gen), u(gen)};
    Vec3 ft0 = {u(gen), u(gen), u(gen)};
    ft0 = ft0 - dot(ft0, n) * n;
    const double dn = 0.01 * (1.0 + u(gen));
    const ContactForce a = contact_force(p, n, dn, dn, vrel, 0.1, 0.7, 1e-3, ft0);
    const ContactForce b = contact_force(p, -n, dn, dn, -vrel, 0.1, 0.7, 1e-3, -ft0);
    EXPECT_NEAR(a.force.x, -b.force.x, 1e-12);
    EXPECT_NEAR(a.force.y, -b.force.y, 1e-12);
    EXPECT_NEAR(a.force.z, -b.force.z, 1e-12);
  }
}

// Rotating the whole contact rotates the force with it.
TEST(Contact, RotationInvariance)
{
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const ContactParams p = law(1e4, 2e3, 0.3, 0.4);
  for (int k = 0; k < 1000; k++) {
    Vec3 n = {u(gen), u(gen), u(gen)};
    n = (1.0 / norm(n)) * n;
    Vec3 axis = {u(gen), u(gen), u(gen)};
    axis = (1.0 / norm(axis)) * axis;
    const double ang = 3.0 * u(gen);
    const Vec3 vrel = {u(gen), u(gen), u(gen)};
    Vec3 ft0 = {u(gen), u(gen), u(gen)};
    ft0 = ft0 - dot(ft0, n) * n;
    const ContactForce a = contact_force(p, n, 0.02, 0.02, vrel, 0.1, 0.5, 1e-3, ft0);
    const ContactForce b = contact_force(p, rotate(n, axis, ang), 0.02, 0.02, rotate(vrel, axis, ang),
                                         0.1, 0.5, 1e-3, rotate(ft0, axis, ang));
    const Vec3 ra = rotate(a.force, axis, ang);
    EXPECT_NEAR(ra.x, b.force.x, 1e-10);
    EXPECT_NEAR(ra.y, b.force.y, 1e-10);
    EXPECT_NEAR(ra.z, b.force.z, 1e-10);
  }
}

TEST(Contact, ElasticEnergy)
{
  const ContactParams p = law(200.0, 50.0, 0.5, 0.0);
  EXPECT_DOUBLE_EQ(elastic_energy(p, 0.1, {1.0, 0.0, 0.0}), 0.5 * 200 * 0.01 + 0.5 / 50.0);
}

TEST(Contact, ContactPointVelocity)
{
  // sphere i (radius 1) above j, spinning about +y: its bottom point moves along -x
  const Vec3 n = {0, 0, 1};
  const Vec3 v = contact_velocity({0, 0, 0}, {0, 2.0, 0}, -1.0 * n, {0, 0, 0}, {0, 0, 0}, n);
  EXPECT_DOUBLE_EQ(v.x, -2.0);
  EXPECT_DOUBLE_EQ(v.y, 0.0);
  EXPECT_DOUBLE_EQ(v.z, 0.0);
}

TEST(Cohesion, StaticForceContinuousAndLinear)
{
  ContactParams p = law(1000.0, 0.0, 0.5, 0.0);
  p.fc = 2.0;
  p.dncut = 0.01;
  // ExaDEM's linear cohesion: -fc at contact, zero at dncut, spring less fc in contact
  EXPECT_DOUBLE_EQ(static_normal_force(p, 0.0), -2.0);
  EXPECT_NEAR(static_normal_force(p, 1e-12), -2.0, 1e-8);
  EXPECT_DOUBLE_EQ(static_normal_force(p, -0.005), -1.0);
  EXPECT_NEAR(static_normal_force(p, -0.01 + 1e-12), 0.0, 1e-8);
  EXPECT_EQ(static_normal_force(p, -0.02), 0.0);
  EXPECT_DOUBLE_EQ(static_normal_force(p, 0.004), 4.0 - 2.0);
  // equilibrium overlap at rest: kn dn = fc
  EXPECT_NEAR(static_normal_force(p, p.fc / p.kn), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(interaction_overlap(p), -0.01);
  p.fc = 0.0;
  EXPECT_EQ(interaction_overlap(p), 0.0);
  EXPECT_EQ(static_normal_force(p, -0.005), 0.0);
}

TEST(Cohesion, EnergyIsThePotentialOfTheForce)
{
  ContactParams p = law(1000.0, 0.0, 0.5, 0.0);
  p.fc = 2.0;
  p.dncut = 0.01;
  const Vec3 zero = {0.0, 0.0, 0.0};
  EXPECT_NEAR(elastic_energy(p, -0.01, zero), 0.0, 1e-15);
  EXPECT_NEAR(elastic_energy(p, -0.5, zero), 0.0, 1e-15);
  EXPECT_NEAR(elastic_energy(p, 0.0, zero), -0.5 * p.fc * p.dncut, 1e-15);
  // dU/d(dn) = force, on both sides of the contact
  for (double dn : {-0.009, -0.005, -0.001, 0.001, 0.002, 0.01}) {
    const double h = 1e-7;
    const double dudn = (elastic_energy(p, dn + h, zero) - elastic_energy(p, dn - h, zero)) / (2 * h);
    EXPECT_NEAR(dudn, static_normal_force(p, dn), 1e-6) << "dn = " << dn;
  }
}

TEST(Cohesion, FrictionCapUsesLoadPlusCohesion)
{
  ContactParams p = law(1000.0, 1e6, 0.5, 0.0);
  p.fc = 2.0;
  p.dncut = 0.01;
  const Vec3 n = {0.0, 0.0, 1.0};
  // in contact at the equilibrium overlap the net normal force is zero, the cap mu fc
  const Vec3 ft = tangential_force(p, n, {1.0, 0.0, 0.0}, 0.0, 1.0, {0.0, 0.0, 0.0});
  EXPECT_NEAR(norm(ft), 0.5 * 2.0, 1e-12);
  // a tension larger than fc transmits no friction
  const Vec3 none = tangential_force(p, n, {1.0, 0.0, 0.0}, -3.0, 1.0, {0.0, 0.0, 0.0});
  EXPECT_EQ(norm(none), 0.0);
}

TEST(Rolling, SpringThenCap)
{
  ContactParams p = law(1000.0, 0.0, 0.5, 0.0);
  p.kr = 10.0;
  p.mur = 0.1;
  const Vec3 n = {0.0, 0.0, 1.0};
  const double dt = 1e-3, reff = 0.5, fn = 100.0;
  // relative rolling about x: the moment on i opposes it, kr times the angle
  Vec3 m = {0.0, 0.0, 0.0};
  for (int k = 0; k < 10; k++) m = rolling_moment(p, n, {0.2, 0.0, 0.0}, fn, reff, dt, m);
  EXPECT_NEAR(m.x, -10.0 * 0.2 * 10 * dt, 1e-12);
  EXPECT_NEAR(m.y, 0.0, 1e-15);
  // the twist about the normal is not resisted
  const Vec3 twist = rolling_moment(p, n, {0.0, 0.0, 5.0}, fn, reff, dt, {0.0, 0.0, 0.0});
  EXPECT_EQ(norm(twist), 0.0);
  // the cap: mur reff (fn + fc)
  const Vec3 big = rolling_moment(p, n, {0.0, 1e6, 0.0}, fn, reff, dt, {0.0, 0.0, 0.0});
  EXPECT_NEAR(norm(big), 0.1 * 0.5 * 100.0, 1e-12);
  EXPECT_LT(big.y, 0.0);
  // a moment kept from the last step is brought back onto the tangent plane
  const Vec3 kept = rolling_moment(p, n, {0.0, 0.0, 0.0}, fn, reff, dt, {0.1, 0.0, 0.3});
  EXPECT_NEAR(kept.z, 0.0, 1e-15);
  EXPECT_NEAR(kept.x, 0.1, 1e-15);
  EXPECT_NEAR(rolling_energy(p, kept), 0.5 * 0.01 / 10.0, 1e-15);
}
