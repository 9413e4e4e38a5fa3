# PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
# Copyright (2026) the PKG-EXADEM developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""PKG-EXADEM's Python side (plain numpy, no LAMMPS needed).

exadem.shapes: Rockable/ExaDEM .shp files, generated shapes, mass properties of rounded bodies.
exadem.drum: LAMMPS text dumps, and the dynamic angle of repose of a rotating drum.
exadem.stl: STL files of equipment (plane, drum with caps, hopper, funnel) for fix exadem/wall/mesh.
exadem.speed_accuracy: error against cost over timestep, skin and stiffness (runs LAMMPS).
"""
