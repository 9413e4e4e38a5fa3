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

// A history slot per feature contact (the history fix chains a pair's slots): its
// key, then the contact record of exadem_contact_record.h. The key is negative for
// a contact that ended at the last step and was settled then (kept one step, for a
// setup to replay the settlement). The geometry of an ending contact is found
// again from its key (feature_pair_geometry()), not kept in every slot.
static constexpr int SLOT = 1 + ExaDEM::RECORD_VALUES;
// The slot of the layout that kept the contact geometry (restart files of December
// 2026): key, record, overlap (0: ended and settled), normal, two lever arms.
static constexpr int GEOMETRY_SLOT = SLOT + 10, GEOMETRY_SLOT_OVERLAP = SLOT;

// key of a feature pair: kind (0..6, see feature_contacts()) and the features of
// i and j, exact in a double; 0 means none
static inline double slot_key(int kind, int fi, int fj)
{
  return 1.0 + (double) kind * 1099511627776.0 + (double) fi * 1048576.0 + (double) fj;
}

// the feature pair of a key (either sign)
static inline void key_features(double key, int &kind, int &fi, int &fj)
{
  const long long k = (long long) (std::fabs(key) - 1.0);
  kind = (int) (k >> 40);
  fi = (int) ((k >> 20) & 0xFFFFF);
  fj = (int) (k & 0xFFFFF);
}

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

// A feature contact of a law other than the linear one, out of the loop's body: the
// linear law's scenes keep the loop they had before the other laws.
__attribute__((noinline)) static ExaDEM::ContactForce
other_law_step(const ContactParams &p, double reff, const FeatureContact &c, double dn_prev,
               Vec3 vrel, double meff, double dt, bool update_history, bool had,
               ExaDEM::ContactRecord &rec)
{
  return ExaDEM::law_contact_step<true>(p, reff, c.n, c.dn, dn_prev, vrel, meff, dt,
                                        update_history, had, rec);
}

static inline int count_class(int kind)
{
  static const int cls[7] = {0, 1, 2, 3, 0, 1, 2};
  return cls[kind];
}

PairExaDEMPolyhedron::PairExaDEMPolyhedron(LAMMPS *lmp) :
    PairExaDEM(lmp), max_contacts(16), exadem_features(false), feature_margin(-1.0), margin(0.0),
    any_listed(false),
    cache_build(-1),
    shapes(nullptr), avec(nullptr), counted_step(-1),
    deep_contacts(0), deep_warned(false)
{
  single_enable = 0;
  label = "pair exadem/polyhedron";
  for (int k = 0; k < 4; k++) local_counts[k] = 0.0;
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
  if (!atom->style_match("polyhedron"))
    error->all(FLERR, "pair exadem/polyhedron: requires atom_style polyhedron, not {}",
               atom->atom_style);
}

int PairExaDEMPolyhedron::history_size() const
{
  return SLOT;
}

void PairExaDEMPolyhedron::init_style()
{
  deep_warned = false;    // (a warning per run)
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (params(i, j).kr > 0.0)
        error->all(FLERR, "pair exadem/polyhedron: rolling resistance (types {} {}) is for spheres; "
                   "polyhedra resist rolling by their shape", i, j);
  PairExaDEM::init_style();
  avec = dynamic_cast<AtomVecPolyhedron *>(atom->style_match("polyhedron"));
  shapes = FixExaDEMShapes::of(lmp, true);
  int minimal = 0;
  core_inradius.assign(atom->ntypes + 1, 0.0);
  core_reach.assign(atom->ntypes + 1, 0.0);
  type_vertices.assign(atom->ntypes + 1, 0);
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
  // the candidate lists and the branch-free feature screens hold up to 64 features
  for (int t = 1; t <= atom->ntypes && comm->me == 0; t++) {
    const ExaDEM::Shape *s = shapes->shape_of_type(t);
    if (s && (s->nvertices() > 64 || s->nedges() > 64 || s->nfaces() > 64))
      error->warning(FLERR, "pair exadem/polyhedron: the shape of type {} ('{}') has {} vertices, {} "
                     "edges and {} faces, more than 64: its pairs are tested feature pair by feature "
                     "pair at every step (about {} tests per pair of such bodies)", t, s->name,
                     s->nvertices(), s->nedges(), s->nfaces(),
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

ExaDEM::BodyView PairExaDEMPolyhedron::view(int i)
{
  if (!placed[i]) place(i);
  const ExaDEM::Shape &s = *shapes->shape_of_type(atom->type[i]);
  const double si = avec->scale[i];
  return {space_vertex.data() + vertex_at[i],
          nullptr,
          s.face_normals.data(),
          rotation.data() + 9 * (size_t) i,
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
          si * s.radius,
          {atom->x[i][0], atom->x[i][1], atom->x[i][2]},
          si * s.bounding_radius};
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
  if (update->setupflag) check_deep_contacts();
}

void PairExaDEMPolyhedron::evaluate_pairs()
{
  place_bodies();
  if (any_listed) {
    if (neighbor->ncalls != cache_build || update->setupflag ||
        atom->nlocal + atom->nghost != cache.atoms()) {
      // (a setup starts afresh: shapes and coefficients may have changed)
      const bool carry = !update->setupflag && cache_build >= 0 && atom->tag_enable;
      cache.open(margin, carry, atom->nlocal + atom->nghost,
                 atom->tag, avec->quat, list->inum, list->ilist, list->numneigh, list->firstneigh,
                 NEIGHMASK);
      cache_build = neighbor->ncalls;
    }
    cache.account(atom->nlocal + atom->nghost, avec->quat, atom->type, core_reach.data(), avec->scale);
  }

  const bool update_history = !update->setupflag;
  double **x = atom->x, **v = atom->v, **omega = atom->omega, **f = atom->f, **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double reach = max_cohesion_distance;

  struct Found {
    int kind, fi, fj;
    FeatureContact c;
  };
  std::vector<Found> found;
  std::vector<int> kept;    // the slots of one pair's contacts after this step
  FixExaDEMContactHistory *store = fix_history;

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    int *touch = fix_history->firstflag[i];    // 0, or 1 + the pair's first slot
    const Vec3 xi = {x[i][0], x[i][1], x[i][2]};
    if (list->numneigh[i] == 0) continue;
    const ExaDEM::BodyView bi = view(i);

    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const Vec3 xj = {x[j][0], x[j][1], x[j][2]};
      const Vec3 del = xi - xj;
      const double radsum = radius[i] + radius[j] + reach;
      const int first = touch[jj] - 1;    // the pair's slots: a chain from here
      const bool near = dot(del, del) < radsum * radsum;    // bounding spheres overlap
      if (!near && first < 0) continue;
      const ContactParams &p = params(type[i], type[j]);
      // Hertz-Mindlin: each feature contact's effective radius from the two Minkowski radii
      const bool hertz = p.law == ExaDEM::LAW_HERTZ;
      const double bj_radius = hertz ? view(j).radius : 0.0;
      found.clear();
      if (near) {
        if (!(dot(del, del) > 0.0))
          ExaDEM::error_one(lmp, FLERR, "pair exadem/polyhedron: atoms {} and {} at the same or a "
                            "NaN position", atom->tag[i], atom->tag[j]);
        // cores in each other beyond their inner balls: features miss such contacts
        const double inner = core_inradius[type[i]] * avec->scale[i] + core_inradius[type[j]] * avec->scale[j];
        if (dot(del, del) < inner * inner) deep_contacts++;

        // With cohesion, features attract out to a gap dncut: they are looked for with
        // both radii grown by dncut/2 (the contact point, mid-overlap, is unchanged)
        const double grow = -0.5 * ExaDEM::interaction_overlap(p);
        ExaDEM::BodyView vi_grown = bi, vj_grown = view(j);
        vi_grown.radius += grow;
        vi_grown.bound += grow;
        vj_grown.radius += grow;
        vj_grown.bound += grow;
        const auto add = [&](int kind, int fi, int fj, FeatureContact c) {
          c.dn -= 2.0 * grow;
          found.push_back({kind, fi, fj, c});
        };
        int ncand = -1;
        const ExaDEM::FeatureCandidate *cand = listed_types[type[i] * (atom->ntypes + 1) + type[j]] ?
            cache.of_pair(cache.first_pair(ii) + jj, i, j, del, [&](auto out) {
              return ExaDEM::feature_candidates(vi_grown, vj_grown, margin, out);
            }, ncand) : nullptr;
        if (exadem_features)
          ExaDEM::compat_feature_contacts(vi_grown, vj_grown, add);
        else if (ncand >= 0)
          ExaDEM::candidate_contacts(vi_grown, vj_grown, cand, ncand, add);
        else
          ExaDEM::feature_contacts(vi_grown, vj_grown, add);
      }
      if (found.empty() && first < 0) continue;

      // damping per_pair: each of the n contacts in overlap takes m_eff / n
      int in_overlap = 0;
      if (p.damping_per_pair)
        for (const Found &fc : found) in_overlap += fc.c.dn > 0.0;
      const double meff_pair = ExaDEM::effective_mass(rmass[i], rmass[j], mask[i] & freeze_group_bit,
                                                      mask[j] & freeze_group_bit);
      const double meff = ExaDEM::contact_mass(p, meff_pair, in_overlap);
      const Vec3 vi = {v[i][0], v[i][1], v[i][2]}, vj = {v[j][0], v[j][1], v[j][2]};
      const Vec3 wi = {omega[i][0], omega[i][1], omega[i][2]};
      const Vec3 wj = {omega[j][0], omega[j][1], omega[j][2]};
      kept.clear();    // the slots of contacts in overlap now (then those kept one step more)
      Vec3 fij = {0.0, 0.0, 0.0}, ti = {0.0, 0.0, 0.0}, tj = {0.0, 0.0, 0.0};
      double evdwl = 0.0;
      const auto apply = [&](const Vec3 &arm_i, const Vec3 &arm_j, const Vec3 &force) {
        fij = fij + force;
        ti = ti + cross(arm_i, force);
        tj = tj - cross(arm_j, force);
      };

      for (const Found &fc : found) {
        const FeatureContact &c = fc.c;
        if (c.dn <= 0.0) {
          // apart, within the cohesion distance: the attraction alone, no history
          apply(c.point - xi, c.point - xj, ExaDEM::static_normal_force(p, c.dn) * c.n);
          if (eflag_either) evdwl += ExaDEM::elastic_energy(p, c.dn, {0.0, 0.0, 0.0});
          continue;
        }
        // this feature pair's slot, if it has one; in overlap at the last step if its
        // key is positive (else it ended and was settled: this is a new onset)
        const double key = slot_key(fc.kind, fc.fi, fc.fj);
        int slot = first;
        while (slot >= 0 && std::fabs(store->slot_values(slot)[0]) != key) slot = store->next_slot(slot);
        double fresh[SLOT] = {};
        double *h = slot >= 0 ? store->slot_values(slot) : fresh;
        const bool had = h[0] > 0.0;

        const Vec3 arm_i = c.point - xi, arm_j = c.point - xj;
        const Vec3 vrel = ExaDEM::contact_velocity(vi, wi, arm_i, vj, wj, arm_j);
        // one step back the overlap was smaller by the approach of the last drift
        const double dn_prev = had ? c.dn : c.dn + dot(vrel, c.n) * dt;
        ExaDEM::ContactRecord rec = ExaDEM::load_record(h + 1);
        const double reff = hertz ? ExaDEM::feature_contact_radius(fc.kind, bi.radius, bj_radius) : 0.0;
        const ExaDEM::ContactForce cf =
            p.law == ExaDEM::LAW_HOOKE
            ? ExaDEM::contact_step(p, c.n, c.dn, dn_prev, vrel, meff, dt, update_history, had, rec)
            : other_law_step(p, reff, c, dn_prev, vrel, meff, dt, update_history, had, rec);
        if (update_history) {
          if (slot < 0) {    // (open_slot may move the pool: h is taken after it)
            slot = store->open_slot();
            h = store->slot_values(slot);
          }
          h[0] = key;
          ExaDEM::store_record(h + 1, rec);
        }
        if (slot >= 0) kept.push_back(slot);
        apply(arm_i, arm_j, cf.force);
        if (eflag_either)
          evdwl += ExaDEM::law_elastic_energy<true>(p, reff, c.dn, cf.ft);
        if (i < nlocal) local_counts[count_class(fc.kind)] += (newton_pair || j < nlocal) ? 1.0 : 0.5;
      }

      // The pair's contacts of the last step not in overlap now. One that ended during
      // the last drift owes the settlement of its dashpot (separation_step, with the
      // mass share of the last step's contacts), applied where its feature pair is now
      // (so that the pair's angular momentum is kept), and is kept one step more,
      // its key negative, for a setup to replay; one settled at the last step is let
      // go. (A contact that changed kind, a vertex sliding off a face, goes on under
      // another key.)
      const size_t matched = kept.size();
      size_t chained = 0;    // (most pairs: every slot matched, nothing ended)
      for (int s = first; s >= 0; s = store->next_slot(s)) chained++;
      if (chained > matched) {
        int in_overlap_last = 0;
        if (p.damping_per_pair)
          for (int s = first; s >= 0; s = store->next_slot(s))
            in_overlap_last += store->slot_values(s)[0] > 0.0;
        const double meff_last = ExaDEM::contact_mass(p, meff_pair, in_overlap_last);
        const ExaDEM::BodyView bj = view(j);
        for (int s = first; s >= 0; s = store->next_slot(s)) {
          if (std::find(kept.begin(), kept.begin() + matched, s) != kept.begin() + matched) continue;
          double *h = store->slot_values(s);
          // (stepping: only contacts in overlap at the last step; at a setup only those
          // settled at the last step)
          if ((h[0] > 0.0) != update_history) continue;
          int kind, fi, fj;
          key_features(h[0], kind, fi, fj);
          const FeatureContact g = ExaDEM::feature_pair_geometry(bi, bj, kind, fi, fj);
          if (!g.contact) continue;
          const Vec3 arm_i = g.point - xi, arm_j = g.point - xj;
          ExaDEM::ContactRecord rec = ExaDEM::load_record(h + 1);
          double settle = rec.fdamp;    // (setup: what the last step applied)
          if (update_history) {
            const double vn_half = dot(ExaDEM::contact_velocity(vi, wi, arm_i, vj, wj, arm_j), g.n);
            const double dn_last = g.dn + vn_half * dt;    // before this drift
            if (!(g.dn < 0.0)) continue;
            const double reff = hertz ? ExaDEM::feature_contact_radius(kind, bi.radius, bj.radius) : 0.0;
            settle = ExaDEM::ending_step<true>(p, reff, dn_last, g.dn, vn_half, meff_last, dt, rec);
            if (settle == 0.0) continue;
            ExaDEM::store_record(h + 1, rec);
            h[0] = -h[0];
            kept.push_back(s);
          }
          apply(arm_i, arm_j, settle * g.n);
        }
      }

      // the pair's chain becomes the slots kept; those of contacts that ended are freed
      if (update_history) {
        if ((int) kept.size() > max_contacts)
          ExaDEM::error_one(lmp, FLERR, "pair exadem/polyhedron: atoms {} and {}: {} feature "
                            "contacts > max_contacts {}", atom->tag[i], atom->tag[j], kept.size(),
                            max_contacts);
        for (int s = first; s >= 0;) {
          const int after = store->next_slot(s);
          if (std::find(kept.begin(), kept.end(), s) == kept.end()) store->close_slot(s);
          s = after;
        }
        for (size_t k = 0; k < kept.size(); k++)
          store->next_slot(kept[k]) = k + 1 < kept.size() ? kept[k + 1] : -1;
        touch[jj] = kept.empty() ? 0 : kept[0] + 1;
      }

      f[i][0] += fij.x;
      f[i][1] += fij.y;
      f[i][2] += fij.z;
      torque[i][0] += ti.x;
      torque[i][1] += ti.y;
      torque[i][2] += ti.z;
      if (newton_pair || j < nlocal) {
        f[j][0] -= fij.x;
        f[j][1] -= fij.y;
        f[j][2] -= fij.z;
        torque[j][0] += tj.x;
        torque[j][1] += tj.y;
        torque[j][2] += tj.z;
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fij.x, fij.y, fij.z, del.x, del.y, del.z);
    }
  }
}

// Cores that overlap deeply have no well-defined contact normal: the feature
// tests see the rounded surfaces only, and the bodies may pass through each
// other. Said once per run, at a neighbor list build.
void PairExaDEMPolyhedron::check_deep_contacts()
{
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

// summed over the ranks when asked (by compute exadem/feature/counts, on every rank)
void PairExaDEMPolyhedron::feature_counts(double *counts)
{
  MPI_Allreduce(local_counts, counts, 4, MPI_DOUBLE, MPI_SUM, world);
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
