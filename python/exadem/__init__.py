"""PKG-EXADEM's Python side (plain numpy, no LAMMPS needed).

exadem.shapes: Rockable/ExaDEM .shp files, generated shapes, mass properties of rounded bodies.
exadem.drum: LAMMPS text dumps, and the dynamic angle of repose of a rotating drum.
exadem.speed_accuracy: error against cost over timestep, skin and stiffness (runs LAMMPS).
"""
