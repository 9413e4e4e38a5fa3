/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM: pair_style exadem/sphere

   Spheres (atom_style sphere) interacting through the ExaDEM contact law
   (exadem_contact_law.h): Hooke normal spring with viscous damping, tangential
   spring with Coulomb cap, optional linear cohesion and rolling resistance.
   Coefficients per type pair. Contact history is kept by fix neigh/history,
   so it follows neighbor rebuilds, migration between ranks and restart files.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(exadem/sphere,PairExaDEMSphere);
// clang-format on
#else

#ifndef LMP_PAIR_EXADEM_SPHERE_H
#define LMP_PAIR_EXADEM_SPHERE_H

#include "exadem_contact_law.h"
#include "pair.h"

#include <vector>

namespace LAMMPS_NS {

class PairExaDEMSphere : public Pair {
 public:
  PairExaDEMSphere(class LAMMPS *);
  ~PairExaDEMSphere() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void write_data_all(FILE *) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void reset_dt() override;
  double memory_usage() override;
  void transfer_history(double *, double *) override;
  double atom2cut(int) override;
  double radii2cut(double, double) override;

  // The interacting pairs with both atoms in the group, each once over all ranks,
  // as the last step evaluated them; rows of CONTACT_COLUMNS values (see the
  // page of compute exadem/contacts, doc/src/compute_exadem_contacts.rst) go to rows when given. Returns the count.
  static constexpr int CONTACT_COLUMNS = 13;
  virtual int contacts(int groupbit, double **rows) const;

  // The values per contact of an older history layout this style reads from restart
  // files (0: none), and one such contact into the present layout.
  virtual int older_history_size() const { return 0; }
  virtual void widen_history(const double *, double *) const {}

  // Coefficients of type pair (i,j), 1-based types.
  const ExaDEM::ContactParams &params(int i, int j) const { return coeffs[i * (ntypes_alloc + 1) + j]; }

 protected:
  // contacts() over a neighbor list given by its arrays (the plain list's, or a host
  // copy of a Kokkos list) and the history fix's host rows
  int contacts_from(int inum, const int *ilist, const int *numneigh, int *const *firstneigh,
                    int groupbit, double **rows) const;

  double dt;
  int freeze_group_bit;
  int ntypes_alloc;
  std::vector<ExaDEM::ContactParams> coeffs;    // (ntypes+1)^2, symmetric
  std::vector<int> coeff_given;                  // pair_coeff seen for (i,j)
  std::vector<double> maxrad_dynamic, maxrad_frozen;
  struct Candidate {
    int i, q, j;    // atoms i and j, and the pair's place in the flat list
  };
  std::vector<Candidate> candidates;    // neighbor pairs that may be in contact
  std::vector<int> screened;            // those of one block of pairs, as screened
  bool with_cohesion, with_rolling;    // some type pair has cohesion / rolling resistance
  double max_cohesion_distance;        // largest dncut of the cohesive pairs
  int nhistory;                        // values per contact history
  int restart_nhistory;                // as the restart file read had it (0: none read)

  class FixDummy *fix_dummy;
  class FixExaDEMContactHistory *fix_history;
  std::string history_id;

  template <bool COHESION, bool ROLLING> void eval();
  void allocate();
  virtual void check_atom_style();
  // values per contact in the history fix
  virtual int history_size() const;
  // the fix style that keeps the history (the /kk styles keep it in Kokkos views)
  virtual const char *history_style() const { return "EXADEM/HISTORY"; }
  // whether the force loop reads the history fix's flat pair list
  virtual bool loops_over_flat_pairs() const { return true; }
  void check_cohesion_range();
  void report_collision_time();
  bool stability_warn = false;    // 'stability warn': a timestep beyond the limit only warns
  const char *label;    // "pair_style NAME", for messages
};

}    // namespace LAMMPS_NS

#endif
#endif
