/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: surface meshes of rounded shapes, for drawing them.

   The surface of a sphero-polyhedron: its faces moved out by the Minkowski
   radius, a cylindrical strip along each edge between the faces' normals, a
   spherical patch at each vertex over the normals of its faces; for shapes
   without faces, spheres at the vertices and tubes along the edges. The first
   nfaces() polygons are the moved faces, in the shape's face order.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_SHAPE_MESH_H
#define LMP_EXADEM_SHAPE_MESH_H

#include "exadem_shape.h"

#include <vector>

namespace ExaDEM {

struct SurfaceMesh {
  std::vector<Vec3> points;          // body frame
  std::vector<int> offsets;          // polygon k: indices[offsets[k] .. offsets[k+1])
  std::vector<int> indices;
  int npolygons() const { return offsets.empty() ? 0 : (int) offsets.size() - 1; }
};

// resolution: segments per quarter turn of the rounded parts (>= 1).
SurfaceMesh surface_mesh(const Shape &s, int resolution);

}    // namespace ExaDEM

#endif
