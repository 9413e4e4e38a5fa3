/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: pair_style exadem/sphere
------------------------------------------------------------------------- */

#include "pair_exadem_sphere.h"

#include "atom_vec_polyhedron.h"
#include "exadem_checks.h"
#include "exadem_coeffs.h"
#include "exadem_hertz_law.h"
#include "exadem_sphere_pipeline.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_dummy.h"
#include "fix_exadem_contact_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstring>
#include <utility>

using namespace LAMMPS_NS;
using ExaDEM::ContactParams;
using ExaDEM::Vec3;

// History of a contact: see exadem_sphere_pair.h.
static constexpr int HISTORY_BASE = ExaDEM::SPHERE_HISTORY;
static constexpr int HISTORY_ROLLING = ExaDEM::SPHERE_HISTORY_ROLLING;

/* ---------------------------------------------------------------------- */

PairExaDEMSphere::PairExaDEMSphere(LAMMPS *lmp) : PairExaDEM(lmp)
{
  single_enable = 1;
  single_extra = 5;
  svector = new double[single_extra];
  nhistory = HISTORY_BASE;
  label = "pair exadem/sphere";
}

PairExaDEMSphere::~PairExaDEMSphere()
{
  if (copymode) return;
  delete[] svector;
}

/* ---------------------------------------------------------------------- */

void PairExaDEMSphere::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  // (collective: before an empty rank returns)
  if (with_hertz && neighbor->ago == 0 && !hertz_warned) check_hertz_overlaps();
  if (list->inum == 0) return;    // (an empty rank may have no per-atom arrays)

  // A scene pays only for the parts of the law its coefficients use.
  if (with_other_laws) {
    eval_with<true>();
  } else {
    eval_with<false>();
  }
}

void PairExaDEMSphere::check_hertz_overlaps()
{
  struct {
    double ratio;
    int rank;
  } worst = {0.0, comm->me}, all;
  double found[3] = {0.0, 0.0, 0.0};    // overlap, the two atoms' IDs
  worst.ratio = deepest_hertz_contact(found);
  MPI_Allreduce(&worst, &all, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  if (!(all.ratio > 1.0)) return;
  MPI_Bcast(found, 3, MPI_DOUBLE, all.rank, world);
  hertz_warned = true;
  if (comm->me == 0)
    error->warning(FLERR, "{}: atoms {} and {} overlap by {:.6g}: a Hertz-Mindlin contact this "
                   "deep is stable only for a timestep up to {:.6g}, not {}: the impacts are "
                   "faster, or the loads higher, than the timestep report assumed "
                   "(impact_velocity); lower the timestep", label,
                   (tagint) found[1], (tagint) found[2], found[0], dt / all.ratio, dt);
}

double PairExaDEMSphere::deepest_hertz_contact(double found[3])
{
  const double *const *x = atom->x;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *type = atom->type, *mask = atom->mask;
  double worst = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const ContactParams &p = params(type[i], type[j]);
      if (p.law != ExaDEM::LAW_HERTZ) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double radsum = radius[i] + radius[j];
      const double dn = radsum - std::sqrt(dx * dx + dy * dy + dz * dz);
      if (!(dn > 0.0)) continue;
      const double meff = ExaDEM::effective_mass(rmass[i], rmass[j], mask[i] & freeze_group_bit,
                                                 mask[j] & freeze_group_bit);
      const double ratio =
          dt / ExaDEM::hertz_stable_timestep(p, radius[i] * radius[j] / radsum, meff, dn);
      if (ratio > worst) {
        worst = ratio;
        found[0] = dn;
        found[1] = (double) atom->tag[i];
        found[2] = (double) atom->tag[j];
      }
    }
  }
  return worst;
}

template <bool OTHER_LAWS> void PairExaDEMSphere::eval_with()
{
  if (with_cohesion) {
    if (with_rolling)
      eval<true, true, OTHER_LAWS>();
    else
      eval<true, false, OTHER_LAWS>();
  } else {
    if (with_rolling)
      eval<false, true, OTHER_LAWS>();
    else
      eval<false, false, OTHER_LAWS>();
  }
}

namespace {

// The plain style's pairs: the runs of the flat layout, their flags in the history
// fix's pair_flags (0, or 1 + the pair's slot), each contact's NHIST values in a slot
// of the fix's pool.
template <bool COHESION, int NHIST> struct PoolPairs {
  const ExaDEM::FlatPairLayout &layout;
  const int *ilist;
  int *flag;
  FixExaDEMContactHistory *store;
  double *slots;    // the pool's values (they move when a slot is opened)
  const ExaDEM::SphereAtoms &atoms;
  double reach;
  // where screening is: run r, pair p, the atom of the last pair screened ilist[ii]
  size_t r = 0;
  int p = 0, ii = 0;

  PoolPairs(const ExaDEM::FlatPairLayout &l, const int *il, int *flags, FixExaDEMContactHistory *s,
            const ExaDEM::SphereAtoms &a, double reach_in) :
      layout(l), ilist(il), flag(flags), store(s), slots(s->slot_values(0)), atoms(a),
      reach(reach_in)
  {
    if (!layout.runs.empty()) {
      p = layout.runs[0].first;
      ii = layout.runs[0].ii;
    }
  }

  // (out of line: one copy of the screening loop, with the registers to itself)
  EXADEM_NOINLINE int screen(ExaDEM::SphereCandidate *out)
  {
    int n = 0;
    const size_t nruns = layout.runs.size();
    while (r < nruns && n < ExaDEM::SPHERE_CHUNK) {
      const ExaDEM::FlatPairLayout::Run &run = layout.runs[r];
      const int count = MIN(ExaDEM::SPHERE_SCREEN, run.end - p);
      const unsigned char *steps = layout.step.data() + p;    // (to the next pair's atom i in ilist)
      // (a local copy of ii, which the candidates' stores could otherwise alias)
      int at = ii;
      const int *il = ilist;
      auto atom_i = [&at, il, steps](int k) { return il[at += steps[k]]; };
      n = ExaDEM::append_sphere_candidates<COHESION>(count, p, atom_i, run.jlist + (p - run.first),
                                                     flag + p, atoms, reach, *this, out, n);
      ii = at;
      p += count;
      if (p == run.end && ++r < nruns) {
        p = layout.runs[r].first;
        ii = layout.runs[r].ii;
      }
    }
    return n;
  }
  int touch(int q) const { return flag[q]; }
  double *history(int q) { return slots + NHIST * (flag[q] - 1); }
  double *open(int q)
  {
    const int s = store->open_slot();
    slots = store->slot_values(0);
    flag[q] = s + 1;
    return slots + NHIST * s;
  }
  void close(int q)
  {
    store->close_slot(flag[q] - 1);
    flag[q] = 0;
  }
  void prefetch(int q) { EXADEM_PREFETCH_WRITE(slots + NHIST * (flag[q] - 1)); }
};

}    // namespace

template <bool COHESION, bool ROLLING, bool OTHER_LAWS> void PairExaDEMSphere::eval()
{
  FixExaDEMContactHistory *store = fix_history;
  if (neighbor->ncalls != layout_build || layout.pairs() != store->pair_flags.size()) {
    layout.build(list->inum, list->ilist, list->numneigh, list->firstneigh);
    layout_build = neighbor->ncalls;
  }
  if (layout.pairs() != store->pair_flags.size())
    ExaDEM::error_one(lmp, FLERR, "{}: the history fix holds no flags of the listed pairs", label);

  const ExaDEM::SphereAtoms atoms = {atom->x[0],     atom->v[0],   atom->omega[0],
                                     atom->radius,   atom->rmass,  atom->mask,
                                     freeze_group_bit, coeffs.data()};
  constexpr int NHIST = ROLLING ? ExaDEM::SPHERE_HISTORY_ROLLING : ExaDEM::SPHERE_HISTORY;
  PoolPairs<COHESION, NHIST> pairs(layout, list->ilist, store->pair_flags.data(), store, atoms,
                                   max_cohesion_distance);

  // where the forces go: atom i's, and j's (the opposite force) where this rank
  // owns it or newton is on; energy and virial
  struct Sink {
    PairExaDEMSphere *pair;
    double *f, *torque;
    int nlocal, newton_pair;
    void prefetch(int j)
    {
      EXADEM_PREFETCH_WRITE(&f[3 * j]);
      EXADEM_PREFETCH_WRITE(&torque[3 * j]);
    }
    void to_i(int i, Vec3 force, Vec3 ti)
    {
      f[3 * i] += force.x;
      f[3 * i + 1] += force.y;
      f[3 * i + 2] += force.z;
      torque[3 * i] += ti.x;
      torque[3 * i + 1] += ti.y;
      torque[3 * i + 2] += ti.z;
    }
    void to_j(int i, int j, Vec3 force, Vec3 tj, double evdwl, Vec3 del)
    {
      if (newton_pair || j < nlocal) {
        f[3 * j] -= force.x;
        f[3 * j + 1] -= force.y;
        f[3 * j + 2] -= force.z;
        torque[3 * j] += tj.x;
        torque[3 * j + 1] += tj.y;
        torque[3 * j + 2] += tj.z;
      }
      if (pair->evflag)
        pair->ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, force.x, force.y, force.z, del.x,
                           del.y, del.z);
    }
    void bad_pair(int i, int j)
    {
      ExaDEM::error_one(pair->lmp, FLERR, "{}: atoms {} and {} at the same or a NaN position",
                        pair->label, pair->atom->tag[i], pair->atom->tag[j]);
    }
  } sink = {this, atom->f[0], atom->torque[0], atom->nlocal, force->newton_pair};

  if ((int) candidates.size() < 2 * ExaDEM::SPHERE_CHUNK_CAPACITY)
    candidates.resize(2 * ExaDEM::SPHERE_CHUNK_CAPACITY);
  // (the setup force evaluation must not advance the springs)
  ExaDEM::SpherePipeline<COHESION, ROLLING, OTHER_LAWS, PoolPairs<COHESION, NHIST>, Sink> pipeline(
      pairs, sink, atoms, atom->type, ntypes_alloc + 1, dt, !update->setupflag, eflag_either);
  pipeline.run(candidates.data());
}

/* ---------------------------------------------------------------------- */

void PairExaDEMSphere::settings(int narg, char **arg)
{
  stability_warn = false;
  impact_velocity = 0.0;
  const std::string where = "pair_style exadem/sphere";
  for (int iarg = 0; iarg < narg;) {
    int used = ExaDEM::parse_stability_keyword(lmp, where, narg, arg, iarg, stability_warn);
    if (!used && strcmp(arg[iarg], "impact_velocity") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword 'impact_velocity' expects a value", where);
      impact_velocity = ExaDEM::finite_number(lmp, where, "impact_velocity", arg[iarg + 1]);
      if (!(impact_velocity > 0.0))
        error->all(FLERR, "{}: impact_velocity must be > 0, got {}", where, arg[iarg + 1]);
      used = 2;
    }
    if (!used)
      error->all(FLERR, "{}: unknown argument '{}'; expected stability check|warn or "
                 "impact_velocity V", where, arg[iarg]);
    iarg += used;
  }
  check_atom_style();
}

/* ---------------------------------------------------------------------- */

int PairExaDEMSphere::history_size() const
{
  return with_rolling ? HISTORY_ROLLING : HISTORY_BASE;
}

void PairExaDEMSphere::check_atom_style()
{
  if (polyhedron_atoms(atom))
    error->all(FLERR, "pair exadem/sphere: for atom_style polyhedron use pair_style exadem/polyhedron");
  ExaDEM::require_sphere_atoms(lmp, "pair exadem/sphere");
}

/* ----------------------------------------------------------------------
   one pair for compute pair/local: the normal force as the last step saw it
   (without the step's velocity corrections) and the tangential spring as stored.
   svector: fn, ft (x y z, on i), overlap. Returns the elastic energy.
------------------------------------------------------------------------- */

double PairExaDEMSphere::single(int i, int j, int itype, int jtype, double rsq, double,
                                double, double &fforce)
{
  for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
  fforce = 0.0;
  const ContactParams &p = params(itype, jtype);
  const double radsum = atom->radius[i] + atom->radius[j];
  const double range = radsum - ExaDEM::interaction_overlap(p);
  if (rsq >= range * range || !(rsq > 0.0)) return 0.0;

  const double r = std::sqrt(rsq);
  const Vec3 n = (1.0 / r) * Vec3{atom->x[i][0] - atom->x[j][0], atom->x[i][1] - atom->x[j][1],
                                  atom->x[i][2] - atom->x[j][2]};
  const double dn = radsum - r;
  const Vec3 dv = {atom->v[i][0] - atom->v[j][0], atom->v[i][1] - atom->v[j][1],
                   atom->v[i][2] - atom->v[j][2]};
  const int *mask = atom->mask;
  const double meff = ExaDEM::effective_mass(atom->rmass[i], atom->rmass[j], mask[i] & freeze_group_bit,
                                     mask[j] & freeze_group_bit);
  const double reff = atom->radius[i] * atom->radius[j] / radsum;
  const bool hertz = p.law == ExaDEM::LAW_HERTZ;
  const double fn =
      dn > 0.0 ? ExaDEM::normal_force(hertz ? ExaDEM::hertz_at_overlap(p, reff, dn) : p, dn,
                                      dot(dv, n), meff)
               : ExaDEM::static_normal_force(p, dn);

  Vec3 ft = {0.0, 0.0, 0.0};
  const int jnum = list->numneigh[i];
  const int *jlist = list->firstneigh[i];
  for (int jj = 0; jj < jnum && dn > 0.0; jj++)
    if ((jlist[jj] & NEIGHMASK) == j) {
      const double *h = fix_history->contact_values(i, jj);
      if (h) ft = {h[0], h[1], h[2]};
      break;
    }

  fforce = fn / r;
  svector[0] = fn;
  svector[1] = ft.x;
  svector[2] = ft.y;
  svector[3] = ft.z;
  svector[4] = dn;
  return hertz ? ExaDEM::hertz_elastic_energy(p, reff, dn, ft) : ExaDEM::elastic_energy(p, dn, ft);
}

/* ----------------------------------------------------------------------
   the contact network for compute exadem/contacts: id_i id_j, overlap, normal
   force, tangential force on i (3), contact point (3), normal from j to i (3).
   The forces are those of the last step (the positions have not moved since),
   from the history as a setup replays them; a pair that separated during the
   last step is listed while its dashpot settlement acts.
------------------------------------------------------------------------- */

int PairExaDEMSphere::contacts(int groupbit, double **rows) const
{
  if (!list || !fix_history) return 0;
  return contacts_from(list->inum, list->ilist, list->numneigh, list->firstneigh, groupbit, rows);
}

int PairExaDEMSphere::contacts_from(int inum, const int *ilist, const int *numneigh,
                                    int *const *firstneigh, int groupbit, double **rows) const
{
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask, *type = atom->type;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  int count = 0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    const int *jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!(mask[j] & groupbit)) continue;
      // with newton off a pair with a ghost is listed on both ranks: keep one
      if (!force->newton_pair && j >= nlocal && tag[j] < tag[i]) continue;
      const ContactParams &p = params(type[i], type[j]);
      const Vec3 del = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double r = std::sqrt(dot(del, del));
      const double dn = radius[i] + radius[j] - r;
      const double *h = fix_history->contact_values(i, jj);
      const bool kept = h != nullptr;
      // in reach, or just apart with the dashpot's settlement still to apply
      const double fdamp = kept ? ExaDEM::load_record(h).fdamp : 0.0;
      if (!(r > 0.0) || !(dn > ExaDEM::interaction_overlap(p) || fdamp != 0.0)) continue;
      if (rows) {
        const Vec3 n = (1.0 / r) * del;
        const Vec3 point = Vec3{x[i][0], x[i][1], x[i][2]} - (radius[i] - 0.5 * dn) * n;
        double *row = rows[count];
        row[0] = tag[i];
        row[1] = tag[j];
        row[2] = dn;
        row[3] = ExaDEM::static_normal_force(p, dn) + fdamp;
        for (int k = 0; k < 3; k++) row[4 + k] = (kept && dn > 0.0) ? h[k] : 0.0;
        row[7] = point.x;
        row[8] = point.y;
        row[9] = point.z;
        row[10] = n.x;
        row[11] = n.y;
        row[12] = n.z;
      }
      count++;
    }
  }
  return count;
}

/* ----------------------------------------------------------------------
   a contact's history seen from the other atom: the spring force and the
   rolling moment reverse, the relative normal velocity and the normal dashpot
   force do not
------------------------------------------------------------------------- */

void PairExaDEMSphere::transfer_history(double *source, double *target EXADEM_TRANSFER_HISTORY_TYPES)
{
  for (int k = 0; k < nhistory; k++) target[k] = ExaDEM::sphere_history_mirror_sign(k) * source[k];
}

