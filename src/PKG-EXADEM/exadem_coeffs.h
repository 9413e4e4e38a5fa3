/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: the contact-law keywords, parsed once for every user.

   kn K kt K mu M (damp Z | restitution E | gamman G) [cohesion FC DNCUT] [rolling KR MUR]
   [damping per_contact | per_pair]
   hertz E E1 [E2] nu NU1 [NU2] mu M (damp Z | restitution E) [tangential displacement |
   incremental] [cohesion ...] [rolling ...]       (Hertz-Mindlin: exadem_hertz_law.h)

   pair_coeff lines and wall fixes accept the same words with the same checks.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_COEFFS_H
#define LMP_EXADEM_COEFFS_H

#include "exadem_contact_law.h"

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace ExaDEM {

// Law keywords collected so far, with what was given.
struct ContactSpec {
  ContactParams params;
  bool has_kn = false, has_kt = false, has_mu = false;
  std::string damping;    // the damping keyword used, empty if none yet
  unsigned given = 0;     // the keywords given (bits: kn kt mu cohesion rolling damping
                          // hertz E nu tangential), each once
  // Hertz-Mindlin: the two bodies' materials (one value: the same for both)
  double young[2] = {0.0, 0.0}, poisson[2] = {0.0, 0.0};
  double restitution = 0.0;    // as given (its damping ratio depends on the law)
};

// Parses the law keyword at arg[iarg] and its values into spec. Returns the number
// of words consumed, or 0 when arg[iarg] is not a law keyword. 'where' names the
// command in error messages.
int parse_contact_keyword(LAMMPS_NS::LAMMPS *lmp, const std::string &where, int narg, char **arg,
                          int iarg, ContactSpec &spec);

// Checks that the required keywords were all given and returns the parameters.
ContactParams finish_contact_keywords(LAMMPS_NS::LAMMPS *lmp, const std::string &where,
                                      const ContactSpec &spec);

// Parses a list made only of law keywords (a pair_coeff line past I J).
ContactParams parse_contact_keywords(LAMMPS_NS::LAMMPS *lmp, const std::string &where, int narg,
                                     char **arg);

// What is wrong with a parameter set read back from a file (a restart file's
// table), with the checks the keywords apply; empty when nothing is.
std::string contact_params_problem(const ContactParams &p);

// On rank 0: logs a time scale of the contacts ('what', e.g. "shortest collision
// time", its symbol, e.g. "t_c", and a detail such as the types) with the ratio to
// the timestep and, for a collision time, the accuracy that ratio gives; warns when
// the timestep exceeds a tenth of it (what to do: advice).
void report_time_scale(LAMMPS_NS::LAMMPS *lmp, const std::string &who, const std::string &what,
                       const std::string &symbol, const std::string &detail, double t,
                       const std::string &advice);

// Stops (or, with warn_only, warns) when the timestep is beyond the stability limit
// stable_dt of the contacts ('what' says which), where the integration blows up.
// A warning when the timestep is beyond the stability limit of k contacts at once (a
// face lying flat): a configuration a run may or may not meet, so not refused.
void warn_unstable_face(LAMMPS_NS::LAMMPS *lmp, const std::string &who, const std::string &what,
                        double stable_dt);
void check_stable_timestep(LAMMPS_NS::LAMMPS *lmp, const std::string &who, const std::string &what,
                           double stable_dt, bool warn_only);

// A 'stability check|warn' keyword at arg[iarg] (pair styles, walls): sets warn_only
// and returns the words used (2), or 0 when arg[iarg] is another keyword.
int parse_stability_keyword(LAMMPS_NS::LAMMPS *lmp, const std::string &where, int narg,
                            char **arg, int iarg, bool &warn_only);

// Stops with an error naming the command when the atom style lacks what a
// rotating sphere needs (radius, rmass, omega, torque).
void require_sphere_atoms(LAMMPS_NS::LAMMPS *lmp, const std::string &where);

}    // namespace ExaDEM

#endif
