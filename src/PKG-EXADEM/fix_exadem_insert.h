/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix exadem/insert

   Fills a region with particles during a run: every N steps up to M new
   spheres (atom_style sphere) or shaped bodies (atom_style polyhedron, any
   types with shapes, mixed by number fractions), at random places, sizes and
   orientations, none overlapping a particle or a wall. Every rank draws the
   same candidates and tests them against the same gathered neighbours, so the
   particles do not depend on the number of ranks; restart files continue the
   feed.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(exadem/insert,FixExaDEMInsert);
// clang-format on
#else

#ifndef LMP_FIX_EXADEM_INSERT_H
#define LMP_FIX_EXADEM_INSERT_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixExaDEMInsert : public Fix {
 public:
  FixExaDEMInsert(class LAMMPS *, int, char **);
  ~FixExaDEMInsert() override;
  void post_constructor() override;
  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void *extract(const char *, int &) override;

  // The box the bodies this fix places lie in (the region's, grown by their largest
  // bounding radius); false when the region has no fixed box (or none yet).
  bool placement_box(double lo[3], double hi[3]) const;

  // A particle already in place near the region, or one this event inserted.
  struct Body {
    double x[3], quat[4];
    double bound;     // bounding radius
    double scale;
    int type;
    double volume;
  };

 private:
  std::string where;    // "fix ID exadem/insert", for messages
  int nevery, nmax;     // every N steps, up to M particles
  std::string region_id;
  class Region *region;
  int seed, orient_seed;
  bool orient_random;
  enum { COUNT, RATE, FRACTION } mode;
  double rate, target_fraction;
  bigint total;       // stop after this many (-1: no limit)
  int attempts;       // tries per particle before its place counts as unfilled
  std::vector<int> types;
  std::vector<double> fractions;    // cumulative
  std::vector<double> diameter, density;    // per listed type (atom_style sphere)
  enum { FIXED, UNIFORM, GAUSSIAN } scale_kind;
  double scale_a, scale_b;    // min max, or mean sd
  double velocity[3];
  bool polyhedra;               // atom_style polyhedron
  class PolyhedronAtoms *avec;
  class FixExaDEMShapes *shapes;
  std::vector<class FixExaDEMWall *> walls;    // (at each insertion) the exadem walls

  // the feed, kept in restart files
  bigint first_step;     // the first insertion step; then every nevery
  bigint events;         // insertion events done
  bigint inserted, unfilled;
  double owed;           // rate mode: particles due but not yet inserted (fraction)
  double region_volume;  // of the region within the box (0: not yet measured)
  double fraction_now;   // volume fraction of the region after the last event
  double extracted_radius;    // (extract())
  bool warned = false;        // about unfilled places, this run
  bool spans[3] = {false, false, false};    // the region spans a periodic dimension

  bool done() const;

  double scale_max() const;
  double type_volume(int t) const;
  double type_bound(int t) const;
  void measure_region();
  std::vector<Body> images_near(const Body &b, const double *lo, const double *hi, double reach) const;
  void gather_near(const double *lo, const double *hi, double reach, std::vector<Body> &near,
                   double &volume_in) const;
  bool fits(const Body &b, const std::vector<Body> &near, const std::vector<std::vector<int>> &bins,
            const double *lo, double cell, const int *nbin) const;
  bool clear_of_walls(const Body &b) const;
  bool overlap_pair(const Body &a, const Body &b) const;
  void create(const std::vector<Body> &made, tagint first_tag);
  double draw_scale(class RanPark &random) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
