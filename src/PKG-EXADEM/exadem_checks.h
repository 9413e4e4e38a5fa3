/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: checks shared by the commands' parsers

   Numbers that must be finite, directions made unit without overflow, and
   equal-style variables whose values are checked each time they are
   evaluated; each error names the command, the argument and the value.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_CHECKS_H
#define LMP_EXADEM_CHECKS_H

#include "exadem_contact_law.h"

#include "fmt/format.h"

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace ExaDEM {

// word as a finite number ('where' the command, 'what' the argument).
double finite_number(LAMMPS_NS::LAMMPS *lmp, const std::string &where, const std::string &what,
                     const char *word);

// word as a whole number of magnitude at most 'most' (by default any int).
long long whole_number(LAMMPS_NS::LAMMPS *lmp, const std::string &where, const std::string &what,
                       const char *word, long long most = 2147483647LL);

// v of unit length, divided by its largest component first so that its squares can
// neither overflow nor underflow; an error when v is zero or not finite.
Vec3 unit_direction(LAMMPS_NS::LAMMPS *lmp, const std::string &where, const std::string &what, Vec3 v);

// The present value of equal-style variable ivar (named name), which must be finite.
double finite_variable(LAMMPS_NS::LAMMPS *lmp, const std::string &where, int ivar,
                       const std::string &name);

// Stops the run on this rank alone (error->one), the message also on stderr when this
// rank has no screen (ranks other than 0): LAMMPS writes a one-rank error only to that
// rank's screen and log, so without it a run through the Python API, or with another
// driver than this build's lmp (src/lmp/main.cpp), would show nothing.
[[noreturn]] void error_one_text(LAMMPS_NS::LAMMPS *lmp, const std::string &file, int line,
                                 const std::string &message);
template <typename... Args>
[[noreturn]] void error_one(LAMMPS_NS::LAMMPS *lmp, const std::string &file, int line,
                            const std::string &format, Args &&...args)
{
  error_one_text(lmp, file, line, fmt::vformat(format, fmt::make_format_args(args...)));
}

// Whether error_one has written its message to stderr (the lmp driver then does not).
bool error_one_on_stderr();

}    // namespace ExaDEM

#endif
