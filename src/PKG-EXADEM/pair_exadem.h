/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: what the exadem pair styles share

   The coefficient table (pair_coeff, write_data, restart files), the contact
   history fix (EXADEM/HISTORY) created at the first init, the neighbor
   request, the cutoffs from the radii and the time-scale report with its
   stability check. The styles (exadem/sphere, exadem/polyhedron) are siblings
   that add their force loop, their history layout and their settings.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_EXADEM_H
#define LMP_PAIR_EXADEM_H

#include "exadem_contact_law.h"
#include "exadem_lammps_compat.h"
#include "pair.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairExaDEM : public Pair {
 public:
  PairExaDEM(class LAMMPS *);
  ~PairExaDEM() override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void reset_dt() override;
  double memory_usage() override;
  EXADEM_SIZE_CUTOFF_METHODS

  // The values per contact of an older history layout this style reads from restart
  // files (0: none), and one such contact into the present layout.
  virtual int older_history_size() const { return 0; }
  virtual void convert_history(const double *, double *) const {}

  // Gives back what a step rebuilds (the history fix calls it before a neighbor
  // list build: the peak of memory is then the partner lists, not those too).
  virtual void release_step_buffers() {}

  // Coefficients of type pair (i,j), 1-based types.
  const ExaDEM::ContactParams &params(int i, int j) const { return coeffs[i * (ntypes_alloc + 1) + j]; }

 protected:
  double dt;
  int freeze_group_bit;
  int ntypes_alloc;
  std::vector<ExaDEM::ContactParams> coeffs;    // (ntypes+1)^2, symmetric
  std::vector<int> coeff_given;                  // pair_coeff seen for (i,j)
  std::vector<double> maxrad_dynamic, maxrad_frozen;
  bool with_cohesion, with_rolling;    // some type pair has cohesion / rolling resistance
  bool with_hertz;                     // some type pair is Hertz-Mindlin
  bool with_other_laws;                // some type pair's law is not the linear one
  double max_cohesion_distance;        // largest dncut of the cohesive pairs
  int nhistory;                        // values per contact history
  int restart_nhistory;                // as the restart file read had it (0: none read)

  class FixDummy *fix_dummy;
  class FixExaDEMContactHistory *fix_history;
  std::string history_id;

  void allocate();
  // the atom style this pair style needs (an error otherwise)
  virtual void check_atom_style() = 0;
  // values per contact in the history fix
  virtual int history_size() const = 0;
  // the fix style that keeps the history (the /kk styles keep it in Kokkos views)
  virtual const char *history_style() const { return "EXADEM/HISTORY"; }
  // whether the force loop reads the history fix's flat pair list
  virtual bool loops_over_flat_pairs() const { return false; }
  void check_cohesion_range();
  void report_collision_time();
  // the most contacts a pair of these types may have at once along one normal (a
  // polyhedron's face lying flat); 1 for spheres
  virtual int contacts_at_once(int /*itype*/, int /*jtype*/) { return 1; }
  // the stiffest free mode of two such bodies, of the lightest masses mi and mj, lying
  // face on face: omega^2 = factor * kn / m_eff
  virtual double flat_face_factor(int /*itype*/, int /*jtype*/, double /*mi*/, double /*mj*/,
                                  double /*kt_over_kn*/)
  {
    return 1.0;
  }
  bool stability_warn = false;    // 'stability warn': a timestep beyond the limit only warns
  double impact_velocity = 0.0;   // 'impact_velocity V': Hertz-Mindlin's time scale for V (0: none)
  bool hertz_warned = false;      // this run warned of a Hertz-Mindlin contact too deep
  const char *label;    // "pair_style NAME", for messages
};

}    // namespace LAMMPS_NS

#endif
