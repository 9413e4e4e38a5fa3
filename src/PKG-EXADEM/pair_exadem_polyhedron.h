/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: pair_style exadem/polyhedron

   Sphero-polyhedra (atom_style polyhedron; spheres are one-vertex shapes)
   interacting through the package's contact law, evaluated at each feature
   contact (exadem_polyhedron_geometry.h) with its own tangential history,
   keyed by the feature pair. pair_coeff as exadem/sphere (no rolling
   resistance: shapes resist rolling themselves).

   pair_style exadem/polyhedron [max_contacts K] [feature_margin D]
                                [features closest|exadem] [stability check|warn]
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(exadem/polyhedron,PairExaDEMPolyhedron);
// clang-format on
#else

#ifndef LMP_PAIR_EXADEM_POLYHEDRON_H
#define LMP_PAIR_EXADEM_POLYHEDRON_H

#include "exadem_candidate_cache.h"
#include "exadem_lammps_compat.h"
#include "exadem_polyhedron_geometry.h"
#include "pair_exadem.h"

#include <vector>

namespace ExaDEM {
struct Shape;
}

namespace LAMMPS_NS {

class PairExaDEMPolyhedron : public PairExaDEM {
 public:
  PairExaDEMPolyhedron(class LAMMPS *);
  void compute(int, int) override;
  void settings(int, char **) override;
  void init_style() override;
  void transfer_history(double *, double * EXADEM_TRANSFER_HISTORY_TYPES) override;
  int older_history_size() const override;
  void convert_history(const double *, double *) const override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  double memory_usage() override;
  void release_step_buffers() override;

  // The feature contacts of each kind at the last step, summed over the ranks (a
  // collective call): vertex-vertex, vertex-edge (either way), vertex-face (either
  // way), edge-edge.
  void feature_counts(double *counts);

 protected:
  void check_atom_style() override;
  int history_size() const override;
  int contacts_at_once(int itype, int jtype) override;
  double flat_face_factor(int itype, int jtype, double mi, double mj, double kt_over_kn) override;

 protected:
  static constexpr int MOST_CONTACTS = 256;    // bound on max_contacts (history per pair grows with it)
  int max_contacts;    // feature contacts one pair may have (a bound checked each step)
  bool exadem_features;    // ExaDEM 1.2's feature pairs (exadem_compat_features.h)
  // candidate feature pairs kept between steps within this margin of motion
  // (exadem_candidate_cache.h): as given (< 0: a tenth of the neighbor skin), in use
  double feature_margin, margin;
  ExaDEM::CandidateCache cache;
  std::vector<char> listed_types;    // per type pair (ntypes + 1 square): whether the cache lists it
  bool any_listed;
  bigint cache_build;             // the neighbor list build the cache was opened at
  std::vector<double> core_reach;    // per type: the distance of the farthest vertex
  class FixExaDEMShapes *shapes;
  class PolyhedronAtoms *avec;
  // per atom (local and ghost): its vertices in space and its rotation (9, by rows:
  // the face normals are turned where a test asks for one), whether they are
  // placed at this step; per type: the shape's vertices
  std::vector<ExaDEM::Vec3> space_vertex;
  std::vector<int> vertex_at;
  std::vector<double> rotation;
  std::vector<char> placed;
  std::vector<int> type_vertices;
  std::vector<ExaDEM::BodyView> type_view;    // per type: the shape's part of view()
  bigint counted_step;
  double local_counts[6];    // the feature kinds, the pairs of bodies in contact, the deepest overlap
  // per type: the radius of the ball about the mass center inside the core; pair
  // evaluations closer than two such balls since the last check, here; whether
  // this run has warned of them
  std::vector<double> core_inradius;
  bigint deep_contacts;
  bool deep_warned;
  // the deepest feature contact since the last check, of the two roundings; whether
  // this run has warned of one beyond CORES_NEAR
  double deepest_since_check;
  bool cores_warned;

  // A feature contact found, and what the pairs of one listed atom use for
  // themselves (each thread of the /kk style has its own)
  struct Found {
    int kind, fi, fj;
    ExaDEM::FeatureContact c;
  };
  struct PairScratch {
    std::vector<Found> found;
    std::vector<int> kept;    // the slots of one pair's contacts after this step
    std::vector<ExaDEM::FeatureCandidate> candidates;
  };
  PairScratch scratch;
  struct DirectSink;

  void place_bodies();
  void place(int i);
  void prepare_pairs();
  virtual void account_motion();    // (each atom's turn since its lists were made)
  virtual void evaluate_pairs();    // (compute()'s loop over the listed pairs)
  // the pairs of the atom listed at ii (pair_exadem_polyhedron_pairs.h)
  template <class Sink> void evaluate_atom(int ii, PairScratch &scratch, Sink &sink);
  [[noreturn]] void coincident_error(tagint i, tagint j);
  [[noreturn]] void too_many_error(tagint i, tagint j, int n);
  void check_deep_contacts();
  ExaDEM::BodyView view(int i);
  static ExaDEM::BodyView shape_view(const ExaDEM::Shape &s);
};

}    // namespace LAMMPS_NS

#endif
#endif
