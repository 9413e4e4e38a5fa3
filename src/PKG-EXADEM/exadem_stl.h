/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: STL files, ASCII and binary

   The triangles of a file as 9 coordinates each (the normals a file gives
   are not kept: a mesh wall is two-sided). A file that cannot be read, is
   cut short, holds a number that is not finite or no triangle at all is
   refused with a message that names the file and the line (ASCII) or the
   triangle (binary).
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_STL_H
#define LMP_EXADEM_STL_H

#include <stdexcept>
#include <string>
#include <vector>

namespace ExaDEM {

struct StlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The triangles of STL file path (x, y, z of the three corners each, in the file's
// order), or an StlError.
std::vector<double> read_stl(const std::string &path);

}    // namespace ExaDEM

#endif
