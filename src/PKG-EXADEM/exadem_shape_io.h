/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: Rockable/ExaDEM .shp shape files.

   Each shape between a line '<' and a line '>', its fields in any order:
   name, radius, preCompDone y|n, nv N (then N lines x y z), ne M (M lines
   i j), nf K (K lines n i1 .. in), obb.extent, obb.e1, obb.e2, obb.e3,
   obb.center, position, orientation (w x y z), volume, I/m (3 values),
   OBBtreeLevel, MCnstep. With preCompDone y volume, I/m and the OBB are used
   as given (ExaDEM's convention: the vertex frame is the principal frame);
   otherwise they are computed (exadem_shape.h).
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_SHAPE_IO_H
#define LMP_EXADEM_SHAPE_IO_H

#include "exadem_shape.h"

#include <string>
#include <vector>

namespace ExaDEM {

// Parses the text of a .shp file; 'source' names it in errors. On error returns
// false with error = "source line L: field 'F': what".
bool parse_shp(const std::string &text, const std::string &source, std::vector<Shape> &shapes,
               std::string &error);

// Reads and parses a file (finish_shape() is not applied).
bool read_shp(const std::string &path, std::vector<Shape> &shapes, std::string &error);

// The .shp text of shapes, every value written so that it reads back exactly.
std::string format_shp(const std::vector<Shape> &shapes);

}    // namespace ExaDEM

#endif
