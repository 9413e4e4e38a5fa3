/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: the contact-law keywords
------------------------------------------------------------------------- */

#include "exadem_coeffs.h"

#include "exadem_checks.h"
#include "exadem_hertz_law.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "update.h"
#include "lammps.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

namespace ExaDEM {

static const char *LAW_KEYWORDS = "kn, kt, mu, damp, restitution, gamman, cohesion, rolling, "
                                  "damping, hertz, E, nu, tangential or exadem_law";
enum GivenBit { KN, KT, MU, COHESION, ROLLING, DAMPING, HERTZ, YOUNG, POISSON, TANGENTIAL, EXADEM_LAW };

static double value_of(LAMMPS *lmp, const std::string &where, int narg, char **arg, int iarg)
{
  if (iarg + 1 >= narg)
    lmp->error->all(FLERR, "{}: keyword '{}' expects a value", where, arg[iarg]);
  return finite_number(lmp, where, arg[iarg], arg[iarg + 1]);
}

int parse_contact_keyword(LAMMPS *lmp, const std::string &where, int narg, char **arg, int iarg,
                          ContactSpec &spec)
{
  Error *error = lmp->error;
  const std::string key = arg[iarg];
  ContactParams &p = spec.params;
  static const char *keys[] = {"kn", "kt", "mu", "cohesion", "rolling", "damping",
                               "hertz", "E", "nu", "tangential", "exadem_law"};
  for (int k = 0; k < 11; k++)
    if (key == keys[k]) {
      if (spec.given & (1u << k)) error->all(FLERR, "{}: keyword '{}' given twice", where, key);
      spec.given |= 1u << k;
    }

  if (key == "kn") {
    p.kn = value_of(lmp, where, narg, arg, iarg);
    if (!(p.kn > 0.0)) error->all(FLERR, "{}: kn must be > 0, got {}", where, arg[iarg + 1]);
    spec.has_kn = true;
    return 2;
  }
  if (key == "kt") {
    p.kt = value_of(lmp, where, narg, arg, iarg);
    if (!(p.kt >= 0.0)) error->all(FLERR, "{}: kt must be >= 0, got {}", where, arg[iarg + 1]);
    spec.has_kt = true;
    return 2;
  }
  if (key == "mu") {
    p.mu = value_of(lmp, where, narg, arg, iarg);
    if (!(p.mu >= 0.0)) error->all(FLERR, "{}: mu must be >= 0, got {}", where, arg[iarg + 1]);
    spec.has_mu = true;
    return 2;
  }
  if (key == "damp" || key == "restitution" || key == "gamman") {
    if (spec.damping == key) error->all(FLERR, "{}: keyword '{}' given twice", where, key);
    if (!spec.damping.empty())
      error->all(FLERR, "{}: '{}' given after '{}': use one of damp, restitution or gamman", where,
                 key, spec.damping);
    const double value = value_of(lmp, where, narg, arg, iarg);
    p.damp_ratio = p.gamman = 0.0;
    if (key == "damp") {
      if (!(value >= 0.0 && value <= 1.0))
        error->all(FLERR, "{}: damp (damping ratio) must be in [0, 1], got {}", where, arg[iarg + 1]);
      p.damp_ratio = value;
    } else if (key == "restitution") {
      if (!(value > 0.0 && value <= 1.0))
        error->all(FLERR, "{}: restitution must be in (0, 1], got {}", where, arg[iarg + 1]);
      p.damp_ratio = damping_ratio_from_restitution(value);
      spec.restitution = value;
    } else {
      if (!(value >= 0.0)) error->all(FLERR, "{}: gamman must be >= 0, got {}", where, arg[iarg + 1]);
      p.gamman = value;
    }
    spec.damping = key;
    return 2;
  }
  if (key == "damping") {
    const std::string how = iarg + 1 < narg ? arg[iarg + 1] : "";
    if (how != "per_contact" && how != "per_pair")
      error->all(FLERR, "{}: keyword 'damping' expects per_contact or per_pair, got '{}'", where,
                 iarg + 1 < narg ? arg[iarg + 1] : "nothing");
    p.damping_per_pair = how == "per_pair";
    return 2;
  }
  if (key == "hertz") {
    p.law = LAW_HERTZ;
    return 1;
  }
  if (key == "exadem_law") {
    p.law = LAW_EXADEM;
    return 1;
  }
  if (key == "E" || key == "nu") {
    // one value, or two: the first body's and the second's (a wall's)
    double *values = key == "E" ? spec.young : spec.poisson;
    int count = 0;
    for (; count < 2 && iarg + 1 + count < narg; count++) {
      if (count == 1 && !utils::is_double(arg[iarg + 2])) break;
      values[count] = finite_number(lmp, where, key, arg[iarg + 1 + count]);
      const double v = values[count];
      if (key == "E" && !(v > 0.0))
        error->all(FLERR, "{}: E (Young's modulus) must be > 0, got {}", where, arg[iarg + 1 + count]);
      if (key == "nu" && !(v > -1.0 && v <= 0.5))
        error->all(FLERR, "{}: nu (Poisson's ratio) must be in (-1, 0.5], got {}", where,
                   arg[iarg + 1 + count]);
    }
    if (count == 0) error->all(FLERR, "{}: keyword '{}' expects a value", where, key);
    if (count == 1) values[1] = values[0];
    return 1 + count;
  }
  if (key == "tangential") {
    const std::string how = iarg + 1 < narg ? arg[iarg + 1] : "";
    if (how != "displacement" && how != "incremental")
      error->all(FLERR, "{}: keyword 'tangential' expects displacement or incremental, got '{}'",
                 where, iarg + 1 < narg ? arg[iarg + 1] : "nothing");
    p.tangential_displacement = how == "displacement";
    return 2;
  }
  if (key == "cohesion" || key == "rolling") {
    if (iarg + 2 >= narg) error->all(FLERR, "{}: keyword '{}' expects 2 values", where, key);
    const double a = finite_number(lmp, where, key, arg[iarg + 1]);
    const double b = finite_number(lmp, where, key, arg[iarg + 2]);
    if (key == "cohesion") {
      if (!(a >= 0.0)) error->all(FLERR, "{}: cohesion force FC must be >= 0, got {}", where, arg[iarg + 1]);
      if (!(b > 0.0)) error->all(FLERR, "{}: cohesion distance DNCUT must be > 0, got {}", where, arg[iarg + 2]);
      p.fc = a;
      p.dncut = b;
    } else {
      if (!(a >= 0.0)) error->all(FLERR, "{}: rolling stiffness KR must be >= 0, got {}", where, arg[iarg + 1]);
      if (!(b >= 0.0)) error->all(FLERR, "{}: rolling friction MUR must be >= 0, got {}", where, arg[iarg + 2]);
      p.kr = a;
      p.mur = b;
    }
    return 3;
  }
  return 0;
}

ContactParams finish_contact_keywords(LAMMPS *lmp, const std::string &where, const ContactSpec &spec)
{
  Error *error = lmp->error;
  ContactParams p = spec.params;
  const bool hertz = spec.given & (1u << HERTZ);
  if (hertz && (spec.given & (1u << EXADEM_LAW)))
    error->all(FLERR, "{}: keywords 'hertz' and 'exadem_law' exclude each other: exadem_law is "
               "ExaDEM's linear spring-dashpot", where);
  // one law per coefficient set: the linear law's stiffnesses or Hertz-Mindlin's materials
  if (hertz && (spec.given & ((1u << KN) | (1u << KT))))
    error->all(FLERR, "{}: keyword '{}' is the linear law's: a 'hertz' coefficient set takes the "
               "materials' E and nu instead of kn and kt", where, spec.given & (1u << KN) ? "kn" : "kt");
  if (!hertz && (spec.given & ((1u << YOUNG) | (1u << POISSON) | (1u << TANGENTIAL))))
    error->all(FLERR, "{}: keyword '{}' is Hertz-Mindlin's: add the keyword 'hertz' (or give kn and "
               "kt for the linear law)", where, spec.given & (1u << YOUNG) ? "E" :
               spec.given & (1u << POISSON) ? "nu" : "tangential");
  if (hertz && spec.damping == "gamman")
    error->all(FLERR, "{}: a 'hertz' coefficient set takes restitution or damp, not gamman", where);

  const char *missing = nullptr;
  if (hertz && !(spec.given & (1u << YOUNG)))
    missing = "E";
  else if (hertz && !(spec.given & (1u << POISSON)))
    missing = "nu";
  else if (!hertz && !spec.has_kn)
    missing = "kn";
  else if (!hertz && !spec.has_kt)
    missing = "kt";
  else if (!spec.has_mu)
    missing = "mu";
  else if (spec.damping.empty())
    missing = hertz ? "restitution or damp" : "damp, restitution or gamman";
  if (missing) error->all(FLERR, "{}: missing keyword {}", where, missing);

  if (hertz) {
    // the spring's displacement kept unless told (LIGGGHTS's and LAMMPS's mindlin default)
    if (!(spec.given & (1u << TANGENTIAL))) p.tangential_displacement = 1;
    p.estar = hertz_estar(spec.young[0], spec.poisson[0], spec.young[1], spec.poisson[1]);
    p.gstar = hertz_gstar(spec.young[0], spec.poisson[0], spec.young[1], spec.poisson[1]);
    // the restitution's damping ratio, relative to the secant stiffness
    if (spec.damping == "restitution") p.damp_ratio = hertz_damping_ratio(spec.restitution);
  }
  return p;
}

ContactParams parse_contact_keywords(LAMMPS *lmp, const std::string &where, int narg, char **arg)
{
  ContactSpec spec;
  int iarg = 0;
  while (iarg < narg) {
    const int used = parse_contact_keyword(lmp, where, narg, arg, iarg, spec);
    if (used == 0)
      lmp->error->all(FLERR, "{}: unknown keyword '{}'; expected {}", where, arg[iarg], LAW_KEYWORDS);
    iarg += used;
  }
  return finish_contact_keywords(lmp, where, spec);
}

std::string contact_params_problem(const ContactParams &p)
{
  const double all[] = {p.kn,    p.kt, p.mu,  p.damp_ratio, p.gamman, p.fc,
                        p.dncut, p.kr, p.mur, p.estar,      p.gstar};
  for (double v : all)
    if (!std::isfinite(v)) return "a value is not a finite number";
  if (p.law != LAW_HOOKE && p.law != LAW_HERTZ && p.law != LAW_EXADEM)
    return fmt::format("law {} is unknown", p.law);
  if (p.tangential_displacement != 0 && p.tangential_displacement != 1)
    return fmt::format("tangential flag {} is neither 0 nor 1", p.tangential_displacement);
  if (p.law != LAW_HERTZ && !(p.kn > 0.0)) return fmt::format("kn {} is not > 0", p.kn);
  if (p.law == LAW_HERTZ && !(p.estar > 0.0 && p.gstar > 0.0))
    return fmt::format("E* {} or G* {} is not > 0", p.estar, p.gstar);
  if (p.kt < 0.0 || p.mu < 0.0 || p.gamman < 0.0 || p.fc < 0.0 || p.kr < 0.0 || p.mur < 0.0)
    return "kt, mu, gamman, cohesion or rolling is negative";
  // (Hertz's restitution maps onto damping ratios up to sqrt(5/4))
  const double most_damping = p.law == LAW_HERTZ ? std::sqrt(1.25) : 1.0;
  if (p.damp_ratio < 0.0 || p.damp_ratio > most_damping)
    return fmt::format("damping ratio {} is outside [0, {:.6g}]", p.damp_ratio, most_damping);
  if (p.fc > 0.0 && !(p.dncut > 0.0)) return fmt::format("cohesion distance {} is not > 0", p.dncut);
  if (p.damping_per_pair != 0 && p.damping_per_pair != 1)
    return fmt::format("damping flag {} is neither 0 nor 1", p.damping_per_pair);
  return "";
}

void report_time_scale(LAMMPS *lmp, const std::string &who, const std::string &what,
                       const std::string &symbol, const std::string &detail, double t,
                       const std::string &advice)
{
  if (lmp->comm->me != 0) return;
  const double dt = lmp->update->dt;
  // For a collision: velocity Verlet errs on the oscillator's restitution and
  // duration by at most (w0 dt)^2 / 2 with the onset and end corrections of the law
  // (about a third of that measured, validation/impacts).
  std::string accuracy;
  if (symbol == "t_c")
    accuracy = fmt::format(": restitution and contact time within {:.2g}% ((pi dt/t_c)^2/2)",
                           50.0 * (M_PI * dt / t) * (M_PI * dt / t));
  utils::logmesg(lmp, "{}: {} {} = {:.6g}{}, timestep = {}/{:.4g}{}\n", who, what, symbol, t,
                 detail, symbol, t / dt, accuracy);
  if (t / dt < 10.0)
    lmp->error->warning(FLERR, "{}: timestep {:.6g} > {}/10 = {:.6g} ({} {} = {:.6g}): {}", who, dt,
                        symbol, t / 10.0, what, symbol, t, advice);
}

void warn_unstable_face(LAMMPS *lmp, const std::string &who, const std::string &what,
                        double stable_dt)
{
  const double dt = lmp->update->dt;
  if (!(dt > stable_dt) || lmp->comm->me != 0) return;
  lmp->error->warning(FLERR, "{}: timestep {:.6g} is beyond the stability limit {:.6g} of {}: "
                      "bodies resting flat would gain energy at every step and blow the run up; "
                      "lower the timestep unless flat faces never meet", who, dt, stable_dt, what);
}

void check_stable_timestep(LAMMPS *lmp, const std::string &who, const std::string &what,
                           double stable_dt, bool warn_only)
{
  const double dt = lmp->update->dt;
  if (!(dt > stable_dt)) return;
  const std::string msg = fmt::format(
      "{}: timestep {:.6g} is beyond the stability limit {:.6g} of {}: the contacts would "
      "gain energy at every step until the run blows up; lower the timestep{}", who, dt,
      stable_dt, what, warn_only ? " (running anyway: 'stability warn')" : ", or insist with the keyword 'stability warn'");
  if (warn_only) {
    if (lmp->comm->me == 0) lmp->error->warning(FLERR, msg);
  } else {
    lmp->error->all(FLERR, msg);
  }
}

int parse_stability_keyword(LAMMPS *lmp, const std::string &where, int narg, char **arg, int iarg,
                            bool &warn_only)
{
  if (strcmp(arg[iarg], "stability") != 0) return 0;
  if (iarg + 1 >= narg || (strcmp(arg[iarg + 1], "check") != 0 && strcmp(arg[iarg + 1], "warn") != 0))
    lmp->error->all(FLERR, "{}: keyword 'stability' expects check or warn, got '{}'", where,
                    iarg + 1 < narg ? arg[iarg + 1] : "nothing");
  warn_only = arg[iarg + 1][0] == 'w';
  return 2;
}

void require_sphere_atoms(LAMMPS *lmp, const std::string &where)
{
  const Atom *atom = lmp->atom;
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    lmp->error->all(FLERR, "{}: atom_style {} lacks radius/rmass/omega/torque; use atom_style "
                    "sphere", where, atom->atom_style);
}

}    // namespace ExaDEM
