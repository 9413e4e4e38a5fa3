/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: checks shared by the commands' parsers
------------------------------------------------------------------------- */

#include "exadem_checks.h"

#include "error.h"
#include "input.h"
#include "lammps.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <mpi.h>

using namespace LAMMPS_NS;

namespace ExaDEM {

double finite_number(LAMMPS *lmp, const std::string &where, const std::string &what, const char *word)
{
  // (all of the word must be the number: '1e4x' or '' is no number)
  char *end = nullptr;
  const double value = std::strtod(word, &end);
  if (end == word || *end != '\0')
    lmp->error->all(FLERR, "{}: {} expects a number, got '{}'", where, what, word);
  if (!std::isfinite(value))
    lmp->error->all(FLERR, "{}: {} {} is not a finite number", where, what, word);
  return value;
}

long long whole_number(LAMMPS *lmp, const std::string &where, const std::string &what,
                       const char *word, long long most)
{
  char *end = nullptr;
  errno = 0;
  const long long value = std::strtoll(word, &end, 10);
  if (end == word || *end != '\0')
    lmp->error->all(FLERR, "{}: {} expects a whole number, got '{}'", where, what, word);
  if (errno == ERANGE || value > most || value < -most)
    lmp->error->all(FLERR, "{}: {} {} is too large (at most {})", where, what, word, most);
  return value;
}

Vec3 unit_direction(LAMMPS *lmp, const std::string &where, const std::string &what, Vec3 v)
{
  const double big = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  if (!std::isfinite(big) || !(big > 0.0))
    lmp->error->all(FLERR, "{}: {} {} {} {} must be a finite vector of nonzero length", where, what,
                    v.x, v.y, v.z);
  const Vec3 u = (1.0 / big) * v;
  return (1.0 / std::sqrt(dot(u, u))) * u;
}

double finite_variable(LAMMPS *lmp, const std::string &where, int ivar, const std::string &name)
{
  const double value = lmp->input->variable->compute_equal(ivar);
  if (!std::isfinite(value))
    lmp->error->all(FLERR, "{}: variable {} is {} at step {} (expected a finite number)", where, name,
                    value, lmp->update->ntimestep);
  return value;
}

static bool on_stderr = false;

bool error_one_on_stderr()
{
  return on_stderr;
}

void error_one_text(LAMMPS *lmp, const std::string &file, int line, const std::string &message)
{
  // error->one writes to this rank's screen and log, flushed by the lmp driver
  // before it aborts; a rank with no screen (all but 0) also needs stderr
  if (!lmp->screen) {
    int me = 0;
    MPI_Comm_rank(lmp->world, &me);
    fputs(fmt::format("ERROR on proc {}: {}\n", me, message).c_str(), stderr);
    fflush(stderr);
    on_stderr = true;
  }
  lmp->error->one(file, line, message);
}

}    // namespace ExaDEM
