/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: pair_style exadem/polyhedron
------------------------------------------------------------------------- */

#include "pair_exadem_polyhedron.h"
#include "pair_exadem_polyhedron_pairs.h"

#include "atom_vec_polyhedron.h"
#include "exadem_checks.h"
#include "exadem_coeffs.h"
#include "exadem_compat_features.h"
#include "exadem_contact_record.h"
#include "fix_exadem_shapes.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_exadem_contact_history.h"
#include "force.h"
#include "math_extra.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using ExaDEM::ContactParams;
using ExaDEM::FeatureContact;
using ExaDEM::Vec3;

using namespace ExaDEMPolyhedronSlots;

// The slot of the layout that kept the contact geometry (restart files of December
// 2026): key, record, overlap (0: ended and settled), normal, two lever arms.
static constexpr int GEOMETRY_SLOT = SLOT + 10, GEOMETRY_SLOT_OVERLAP = SLOT;

// the same feature pair seen from j: features swapped, the one-sided kinds mirrored
// (the sign kept)
static inline double swapped_key(double key)
{
  if (key == 0.0) return 0.0;
  int kind, fi, fj;
  key_features(key, kind, fi, fj);
  static const int mirror[7] = {0, 5, 6, 3, 4, 1, 2};
  const double swapped = slot_key(mirror[kind], fj, fi);
  return key < 0.0 ? -swapped : swapped;
}

PairExaDEMPolyhedron::PairExaDEMPolyhedron(LAMMPS *lmp) :
    PairExaDEM(lmp), max_contacts(16), exadem_features(false), feature_margin(-1.0), margin(0.0),
    any_listed(false),
    cache_build(-1),
    shapes(nullptr), avec(nullptr), counted_step(-1),
    deep_contacts(0), deep_warned(false), deepest_since_check(0.0), cores_warned(false)
{
  single_enable = 0;
  label = "pair exadem/polyhedron";
  for (double &c : local_counts) c = 0.0;
}

void PairExaDEMPolyhedron::settings(int narg, char **arg)
{
  // every option back to its default: a pair_style line says all that differs from it
  stability_warn = false;
  max_contacts = 16;
  exadem_features = false;
  feature_margin = -1.0;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    if (ExaDEM::parse_stability_keyword(lmp, "pair_style exadem/polyhedron", narg, arg, iarg,
                                        stability_warn))
      continue;
    if (strcmp(arg[iarg], "feature_margin") == 0 && iarg + 1 < narg) {
      feature_margin = ExaDEM::finite_number(lmp, "pair_style exadem/polyhedron", "feature_margin",
                                             arg[iarg + 1]);
      if (!(feature_margin >= 0.0))
        error->all(FLERR, "pair_style exadem/polyhedron: feature_margin must be >= 0 (a distance; 0 "
                   "tests every feature pair at every step), got {}", arg[iarg + 1]);
      continue;
    }
    if (strcmp(arg[iarg], "features") == 0 && iarg + 1 < narg) {
      if (strcmp(arg[iarg + 1], "exadem") != 0 && strcmp(arg[iarg + 1], "closest") != 0)
        error->all(FLERR, "pair_style exadem/polyhedron: features must be 'closest' (each vertex "
                   "against its closest point of the other core, the default) or 'exadem' (ExaDEM "
                   "1.2's feature pairs), got '{}'",
                   arg[iarg + 1]);
      exadem_features = strcmp(arg[iarg + 1], "exadem") == 0;
      continue;
    }
    if (strcmp(arg[iarg], "max_contacts") != 0 || iarg + 1 >= narg)
      error->all(FLERR, "pair_style exadem/polyhedron: unknown argument '{}'; expected max_contacts K,"
                 " feature_margin D, features closest|exadem or stability check|warn", arg[iarg]);
    max_contacts = (int) ExaDEM::whole_number(lmp, "pair_style exadem/polyhedron", "max_contacts",
                                              arg[iarg + 1]);
    if (max_contacts < 1 || max_contacts > MOST_CONTACTS)
      error->all(FLERR, "pair_style exadem/polyhedron: max_contacts must be in [1, {}] (contacts "
                 "kept per pair of bodies), got {}", MOST_CONTACTS, arg[iarg + 1]);
  }
  check_atom_style();
}

void PairExaDEMPolyhedron::check_atom_style()
{
  if (!polyhedron_atoms(atom))
    error->all(FLERR, "pair exadem/polyhedron: requires atom_style polyhedron, not {}",
               atom->atom_style);
}

int PairExaDEMPolyhedron::history_size() const
{
  return SLOT;
}

// Two faces lying on each other touch at the corners of either over the other and at
// the crossings of their edges: up to ka + kb contacts (two cubes' faces: 8, aligned or
// turned by 30 degrees), and at most max_contacts; a faceless shape (sphere, segment)
// touches a face at one point.
int PairExaDEMPolyhedron::contacts_at_once(int itype, int jtype)
{
  FixExaDEMShapes *known = FixExaDEMShapes::of(lmp, true);
  const ExaDEM::Shape *a = known->shape_of_type(itype), *b = known->shape_of_type(jtype);
  const int ka = a ? a->largest_face() : 0, kb = b ? b->largest_face() : 0;
  return ka > 1 && kb > 1 ? MIN(ka + kb, max_contacts) : 1;
}

// Each body rocks on the other's face as on a fixed one, its corners' springs counted
// as many times as the contacts at once outnumber them: omega^2 at most kn (F_i / m_i +
// F_j / m_j), the factor on kn / m_eff.
double PairExaDEMPolyhedron::flat_face_factor(int itype, int jtype, double mi, double mj,
                                               double kt_over_kn)
{
  FixExaDEMShapes *known = FixExaDEMShapes::of(lmp, true);
  const ExaDEM::Shape *a = known->shape_of_type(itype), *b = known->shape_of_type(jtype);
  const int k = contacts_at_once(itype, jtype);
  const double fa = a ? a->flat_face_factor(kt_over_kn) * k / MAX(a->largest_face(), 1) : 1.0;
  const double fb = b ? b->flat_face_factor(kt_over_kn) * k / MAX(b->largest_face(), 1) : 1.0;
  return mi * mj / (mi + mj) * (fa / mi + fb / mj);
}

void PairExaDEMPolyhedron::init_style()
{
  deep_warned = cores_warned = false;    // (a warning per run)
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (params(i, j).kr > 0.0)
        error->all(FLERR, "pair exadem/polyhedron: rolling resistance (types {} {}) is for spheres; "
                   "polyhedra resist rolling by their shape", i, j);
  PairExaDEM::init_style();
  avec = polyhedron_atoms(atom);
  shapes = FixExaDEMShapes::of(lmp, true);
  int minimal = 0;
  core_inradius.assign(atom->ntypes + 1, 0.0);
  core_reach.assign(atom->ntypes + 1, 0.0);
  type_vertices.assign(atom->ntypes + 1, 0);
  type_view.assign(atom->ntypes + 1, ExaDEM::BodyView{});
  for (int t = 1; t <= atom->ntypes; t++) {
    const ExaDEM::Shape *s = shapes->shape_of_type(t);
    if (s && !(s->radius > 0.0)) minimal = t;
    // the largest ball about the mass center inside the core (0 without faces)
    double inner = s && s->nfaces() > 0 ? INFINITY : 0.0;
    for (int k = 0; s && k < s->nfaces(); k++)
      inner = MIN(inner, dot(s->vertices[s->face(k)[0]], s->face_normals[k]));
    core_inradius[t] = MAX(inner, 0.0);
    if (s) core_reach[t] = s->bounding_radius - s->radius;
    if (s) type_vertices[t] = s->nvertices();
    if (s) type_view[t] = shape_view(*s);
  }
  margin = feature_margin >= 0.0 ? feature_margin : 0.1 * neighbor->skin;
  cache_build = -1;
  // two spheres have one feature pair: a list of it would only cost memory and time
  listed_types.assign((atom->ntypes + 1) * (atom->ntypes + 1), 0);
  any_listed = false;
  for (int t = 1; t <= atom->ntypes; t++)
    for (int u = 1; u <= atom->ntypes; u++) {
      const ExaDEM::Shape *s = shapes->shape_of_type(t), *r = shapes->shape_of_type(u);
      const bool listed = margin > 0.0 && !exadem_features && s && r &&
          (s->nvertices() > 1 || r->nvertices() > 1);
      listed_types[t * (atom->ntypes + 1) + u] = listed;
      any_listed = any_listed || listed;
    }
  if (minimal)
    error->all(FLERR, "pair exadem/polyhedron: the shape of type {} has Minkowski radius 0: the "
               "contact law needs rounded bodies (radius > 0)", minimal);
  // the candidate lists name up to MAX_WIDE_FEATURES features
  constexpr int W = ExaDEM::MAX_WIDE_FEATURES;
  for (int t = 1; t <= atom->ntypes && comm->me == 0; t++) {
    const ExaDEM::Shape *s = shapes->shape_of_type(t);
    if (s && (s->nvertices() > W || s->nedges() > W || s->nfaces() > W))
      error->warning(FLERR, "pair exadem/polyhedron: the shape of type {} ('{}') has {} vertices, {} "
                     "edges and {} faces, more than {}: its pairs are tested feature pair by feature "
                     "pair at every step (about {} tests per pair of such bodies)", t, s->name,
                     s->nvertices(), s->nedges(), s->nfaces(), W,
                     2 * s->nvertices() * (s->nfaces() + s->nedges()) + s->nedges() * s->nedges());
  }
}

/* ----------------------------------------------------------------------
   vertices and rotation of every atom (local and ghost)
------------------------------------------------------------------------- */

void PairExaDEMPolyhedron::place_bodies()
{
  const int nall = atom->nlocal + atom->nghost;
  const int *type = atom->type;
  vertex_at.resize(nall + 1);
  vertex_at[0] = 0;
  for (int i = 0; i < nall; i++) vertex_at[i + 1] = vertex_at[i] + type_vertices[type[i]];
  space_vertex.resize(vertex_at[nall]);
  rotation.resize(9 * (size_t) nall);
  placed.assign(nall, 0);
}

// (place_bodies() makes them again at the next step)
void PairExaDEMPolyhedron::release_step_buffers()
{
  std::vector<ExaDEM::Vec3>().swap(space_vertex);
  std::vector<int>().swap(vertex_at);
  std::vector<double>().swap(rotation);
  std::vector<char>().swap(placed);
}

// (at its first use in a step: a body without a partner near is never placed)
void PairExaDEMPolyhedron::place(int i)
{
  const ExaDEM::Shape *s = shapes->shape_of_type(atom->type[i]);
  const double si = avec->scale[i];
  double rot[3][3];
  MathExtra::quat_to_mat(avec->quat[i], rot);
  std::memcpy(&rotation[9 * (size_t) i], rot, sizeof rot);
  const Vec3 xi = {atom->x[i][0], atom->x[i][1], atom->x[i][2]};
  for (int v = 0; v < s->nvertices(); v++) {
    const Vec3 b = si * s->vertices[v];
    space_vertex[vertex_at[i] + v] = xi + Vec3{rot[0][0] * b.x + rot[0][1] * b.y + rot[0][2] * b.z,
                                               rot[1][0] * b.x + rot[1][1] * b.y + rot[1][2] * b.z,
                                               rot[2][0] * b.x + rot[2][1] * b.y + rot[2][2] * b.z};
  }
  placed[i] = 1;
}

// A shape's part of the views of its bodies: its features, at scale 1, not placed.
ExaDEM::BodyView PairExaDEMPolyhedron::shape_view(const ExaDEM::Shape &s)
{
  return {nullptr,
          nullptr,
          s.face_normals.data(),
          nullptr,
          s.edge_inward.data(),
          s.edges.data(),
          s.edge_faces.data(),
          s.face_offsets.empty() ? nullptr : s.face_offsets.data(),
          s.face_vertices.data(),
          s.vertex_edge_offsets.data(),
          s.vertex_edges.data(),
          s.nvertices(),
          s.nedges(),
          s.nfaces(),
          s.radius,
          {0.0, 0.0, 0.0},
          s.bounding_radius};
}

// (the type's view completed: a view per neighbor pair, made from the shape's own
// arrays, was 4% of the instructions of a settled octahedra bed)
ExaDEM::BodyView PairExaDEMPolyhedron::view(int i)
{
  if (!placed[i]) place(i);
  ExaDEM::BodyView b = type_view[atom->type[i]];
  const double si = avec->scale[i];
  b.vertex = space_vertex.data() + vertex_at[i];
  b.rot = rotation.data() + 9 * (size_t) i;
  b.radius *= si;
  b.center = {atom->x[i][0], atom->x[i][1], atom->x[i][2]};
  b.bound *= si;
  return b;
}

/* ---------------------------------------------------------------------- */

void PairExaDEMPolyhedron::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  for (double &c : local_counts) c = 0.0;
  // (collective: every rank builds together; a setup is checked after its evaluation,
  // so that bodies created in each other are reported before the first step)
  if (neighbor->ago == 0 && !update->setupflag) check_deep_contacts();
  if (list->inum > 0) evaluate_pairs();
  // (bodies without rounding have an infinite ratio: they are sharp by choice)
  if (std::isfinite(local_counts[5])) deepest_since_check = MAX(deepest_since_check, local_counts[5]);
  if (update->setupflag) check_deep_contacts();
}

void PairExaDEMPolyhedron::evaluate_pairs()
{
  prepare_pairs();
  DirectSink sink{this, fix_history, atom->f, atom->torque};
  for (int ii = 0; ii < list->inum; ii++) evaluate_atom(ii, scratch, sink);
}

// the candidate lists opened and their motion counted, and the bodies' placement
// (after the lists: the memory that opening them takes for a while is back by then)
void PairExaDEMPolyhedron::prepare_pairs()
{
  if (any_listed && (neighbor->ncalls != cache_build || update->setupflag ||
                     atom->nlocal + atom->nghost != cache.atoms())) {
    // (a setup starts afresh: shapes and coefficients may have changed)
    const bool carry = !update->setupflag && cache_build >= 0 && atom->tag_enable;
    cache.open(margin, neighbor->cutneighmax, carry, atom->nlocal + atom->nghost, atom->tag,
               avec->quat, list->inum, list->ilist, list->numneigh, list->firstneigh, NEIGHMASK);
    cache_build = neighbor->ncalls;
  }
  place_bodies();
  if (any_listed) account_motion();
}

void PairExaDEMPolyhedron::account_motion()
{
  cache.account(atom->nlocal + atom->nghost, avec->quat, atom->type, core_reach.data(), avec->scale);
}

void PairExaDEMPolyhedron::coincident_error(tagint i, tagint j)
{
  ExaDEM::error_one(lmp, FLERR, "pair exadem/polyhedron: atoms {} and {} at the same or a NaN "
                    "position", i, j);
}

void PairExaDEMPolyhedron::too_many_error(tagint i, tagint j, int n)
{
  ExaDEM::error_one(lmp, FLERR, "pair exadem/polyhedron: atoms {} and {}: {} feature contacts > "
                    "max_contacts {}", i, j, n, max_contacts);
}

// Cores that overlap deeply have no well-defined contact normal: the feature
// tests see the rounded surfaces only, and the bodies may pass through each
// other. Said once per run, at a neighbor list build.
void PairExaDEMPolyhedron::check_deep_contacts()
{
  // a feature contact deeper than this fraction of the two roundings: the cores
  // nearly touch, and the features that touch next are those of the cores
  constexpr double CORES_NEAR = 0.9;
  double deepest = 0.0;
  MPI_Allreduce(&deepest_since_check, &deepest, 1, MPI_DOUBLE, MPI_MAX, world);
  deepest_since_check = 0.0;
  if (deepest > CORES_NEAR && !cores_warned) {
    cores_warned = true;
    if (comm->me == 0)
      error->warning(FLERR, "pair exadem/polyhedron: a feature contact overlapped by {:.3g} of "
                     "the two bodies' roundings (the sum of their Minkowski radii) since the last "
                     "neighbor list build, more than {}: their cores nearly touch, where contacts "
                     "are missed and forces jump (a larger rounding, kn against the load and the "
                     "impact speeds, or a smaller timestep)", deepest, CORES_NEAR);
  }
  bigint total = 0;
  MPI_Allreduce(&deep_contacts, &total, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  deep_contacts = 0;
  if (total == 0 || deep_warned) return;
  deep_warned = true;
  if (comm->me == 0)
    error->warning(FLERR, "pair exadem/polyhedron: {} pair evaluations since the last neighbor "
                   "list build found two bodies closer than the balls inside their cores: their contact is "
                   "ill-defined and they may pass through each other (check the timestep against "
                   "the collision time, kn against the load, the initial positions)", total);
}

// summed over the ranks when asked (by compute exadem/feature/counts, on every rank),
// the deepest overlap the largest of them
void PairExaDEMPolyhedron::feature_counts(double *counts)
{
  MPI_Allreduce(local_counts, counts, 5, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&local_counts[5], &counts[5], 1, MPI_DOUBLE, MPI_MAX, world);
}

/* ----------------------------------------------------------------------
   a pair's history seen from the other atom: keys mirrored, springs and normals
   reversed, lever arms swapped
------------------------------------------------------------------------- */

void PairExaDEMPolyhedron::transfer_history(double *source, double *target EXADEM_TRANSFER_HISTORY_TYPES)
{
  target[0] = swapped_key(source[0]);
  ExaDEM::mirror_record(source + 1, target + 1);
}

// A feature contact of a restart file written when the slots kept the contact's
// geometry: its key (negative if its overlap was 0: it ended and was settled) and
// its record.
int PairExaDEMPolyhedron::older_history_size() const
{
  return GEOMETRY_SLOT;
}

void PairExaDEMPolyhedron::convert_history(const double *old, double *values) const
{
  values[0] = old[GEOMETRY_SLOT_OVERLAP] > 0.0 ? old[0] : -old[0];
  for (int k = 1; k < SLOT; k++) values[k] = old[k];
}

// restart: a layout tag, max_contacts and the feature rule, then the coefficients
// (feature_margin, which changes no result, is not kept). Files of December 2026
// have the first tag and no rule (the default); older ones start with max_contacts.
static constexpr int POLYHEDRON_SETTINGS_TAG = 0x45584450;    // "PDXE"
static constexpr int POLYHEDRON_RULE_TAG = 0x45584451;        // "QDXE"

void PairExaDEMPolyhedron::write_restart(FILE *fp)
{
  const int head[3] = {POLYHEDRON_RULE_TAG, max_contacts, exadem_features ? 1 : 0};
  fwrite(head, sizeof(int), 3, fp);
  PairExaDEM::write_restart(fp);
}

void PairExaDEMPolyhedron::read_restart(FILE *fp)
{
  int rule = 0;
  if (comm->me == 0) {
    utils::sfread(FLERR, &max_contacts, sizeof(int), 1, fp, nullptr, error);
    const int tag = max_contacts;
    if (tag == POLYHEDRON_SETTINGS_TAG || tag == POLYHEDRON_RULE_TAG)
      utils::sfread(FLERR, &max_contacts, sizeof(int), 1, fp, nullptr, error);
    if (tag == POLYHEDRON_RULE_TAG) utils::sfread(FLERR, &rule, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&max_contacts, 1, MPI_INT, 0, world);
  MPI_Bcast(&rule, 1, MPI_INT, 0, world);
  if (max_contacts < 1 || max_contacts > MOST_CONTACTS || rule < 0 || rule > 1)
    error->all(FLERR, "pair_style exadem/polyhedron: the restart file's max_contacts {} (in [1, {}]) "
               "or feature rule {} (0 or 1) is out of range: the file is damaged", max_contacts,
               MOST_CONTACTS, rule);
  exadem_features = rule == 1;
  PairExaDEM::read_restart(fp);
}

double PairExaDEMPolyhedron::memory_usage()
{
  return PairExaDEM::memory_usage() +
      (double) space_vertex.capacity() * sizeof(Vec3) + (double) rotation.capacity() * sizeof(double) +
      cache.memory_usage();
}
