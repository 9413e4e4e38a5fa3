/* ----------------------------------------------------------------------
   PKG-EXADEM: pair_style exadem/sphere
------------------------------------------------------------------------- */

#include "pair_exadem_sphere.h"

#include "exadem_checks.h"
#include "exadem_coeffs.h"
#include "exadem_sphere_batch.h"
#include "exadem_sphere_pair.h"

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
#include <utility>

using namespace LAMMPS_NS;
using ExaDEM::ContactParams;
using ExaDEM::Vec3;

// History of a contact: see exadem_sphere_pair.h.
static constexpr int HISTORY_BASE = ExaDEM::SPHERE_HISTORY;
static constexpr int HISTORY_ROLLING = ExaDEM::SPHERE_HISTORY_ROLLING;

/* ---------------------------------------------------------------------- */

PairExaDEMSphere::PairExaDEMSphere(LAMMPS *lmp) : Pair(lmp)
{
  single_enable = 1;
  single_extra = 5;
  with_cohesion = with_rolling = false;
  max_cohesion_distance = 0.0;
  nhistory = HISTORY_BASE;
  restart_nhistory = 0;
  label = "pair exadem/sphere";
  svector = new double[single_extra];
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  restartinfo = 1;
  writedata = 1;
  // Keep the contact flag of every neighbor pair across rebuilds, not only of pairs
  // overlapping at the rebuild: a contact that just ended still owes its dashpot
  // settlement (separation_force) at the next step.
  beyond_contact = 1;
  nondefault_history_transfer = 1;
  ntypes_alloc = 0;
  dt = 0.0;
  freeze_group_bit = 0;
  fix_history = nullptr;

  // The history fix replaces this placeholder at the first init, keeping its
  // place in the fix list (a fix defined later must see the history updated).
  // An ID that a restart file written by the same input matches, whatever else
  // the process ran before (the first exadem/sphere of this LAMMPS gets no suffix).
  history_id = "EXADEM_SPHERE_HISTORY";
  for (int k = 1; modify->find_fix(history_id) >= 0 || modify->find_fix(history_id + "_DUMMY") >= 0; k++)
    history_id = "EXADEM_SPHERE_HISTORY" + std::to_string(k);
  fix_dummy = dynamic_cast<FixDummy *>(modify->add_fix(history_id + "_DUMMY all DUMMY"));
}

/* ---------------------------------------------------------------------- */

PairExaDEMSphere::~PairExaDEMSphere()
{
  if (copymode) return;
  delete[] svector;
  if (!fix_history)
    modify->delete_fix(history_id + "_DUMMY");
  else
    modify->delete_fix(history_id);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

/* ---------------------------------------------------------------------- */

void PairExaDEMSphere::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (list->inum == 0) return;    // (an empty rank may have no per-atom arrays)

  // A scene pays only for the parts of the law its coefficients use.
  if (with_cohesion) {
    if (with_rolling)
      eval<true, true>();
    else
      eval<true, false>();
  } else {
    if (with_rolling)
      eval<false, true>();
    else
      eval<false, false>();
  }
}

template <bool COHESION, bool ROLLING> void PairExaDEMSphere::eval()
{
  // The setup force evaluation must not advance the springs.
  const bool update_history = !update->setupflag;

  // Per-atom arrays are contiguous blocks: index them flat (one load less per access).
  const double *_noalias const x = atom->x[0];
  const double *_noalias const v = atom->v[0];
  const double *_noalias const omega = atom->omega[0];
  double *_noalias const f = atom->f[0];
  double *_noalias const torque = atom->torque[0];
  const double *_noalias const radius = atom->radius;
  const double *_noalias const rmass = atom->rmass;
  const int *_noalias const type = atom->type;
  const int *_noalias const mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int freeze_bit = freeze_group_bit;
  const int stride = ntypes_alloc + 1;
  const ContactParams *coeff_table = coeffs.data();
  const double dtstep = dt;
  const double reach = max_cohesion_distance;
  constexpr int NHIST = ROLLING ? HISTORY_ROLLING : HISTORY_BASE;    // == nhistory

  // the listed pairs, flat (FixExaDEMContactHistory::flat_pairs); flag[q]: 0, or
  // 1 + the pair's slot in the history fix's pool
  FixExaDEMContactHistory *store = fix_history;
  const int *ilist = list->ilist;
  const unsigned char *step = store->pair_step.data();
  const std::vector<FixExaDEMContactHistory::PairRun> &runs = store->pair_runs;
  if (store->pair_step.size() != store->pair_flags.size())
    ExaDEM::error_one(lmp, FLERR, "{}: the history fix holds no flat pair list", label);
  int *_noalias const flag = store->pair_flags.data();
  double *slots = store->slot_values(0);
  // the history a pair without a slot starts from (a slot is opened if it begins)
  double fresh[ExaDEM::SPHERE_HISTORY_ROLLING] = {};

  // Pairs are screened a chunk ahead of those worked on (CHUNK candidates at
  // least, from blocks of SCREEN pairs), and the candidates' data, scattered in
  // memory, are fetched meanwhile.
  constexpr int CHUNK = 32, SCREEN = 128;
  const int chunk_capacity = CHUNK + SCREEN;
  if ((int) candidates.size() < 2 * chunk_capacity) candidates.resize(2 * chunk_capacity);
  if ((int) screened.size() < 2 * SCREEN) screened.resize(2 * SCREEN);
  Candidate *chunk = candidates.data();
  Candidate *chunk_next = chunk + chunk_capacity;
  int *found = screened.data(), *found_i = found + SCREEN;

  // where screening is: run r, pair p, the atom of the last pair screened ilist[ii]
  size_t r = 0;
  int p = runs.empty() ? 0 : runs[0].first, ii = runs.empty() ? 0 : runs[0].ii;
  auto screen_chunk = [&](Candidate *buf) {
    int n = 0;
    while (r < runs.size() && n < CHUNK) {
      const FixExaDEMContactHistory::PairRun &run = runs[r];
      const int count = MIN(SCREEN, run.end - p);
      const int *jlist = run.jlist + (p - run.first);
      const unsigned char *steps = step + p;    // (to the next pair's atom i in ilist)
      auto atom_i = [&](int k) { return ilist[ii += steps[k]]; };
      const int nfound = ExaDEM::screen_sphere_pairs<COHESION>(count, atom_i, jlist, flag + p, x,
                                                               radius, reach, found, found_i);
      for (int k = 0; k < nfound; k++) {
        const int q = p + found[k];
        const int j = jlist[found[k]];
        __builtin_prefetch(&v[3 * j]);
        __builtin_prefetch(&omega[3 * j]);
        if (flag[q]) __builtin_prefetch(&slots[NHIST * (flag[q] - 1)], 1);
        buf[n++] = {found_i[k], q, j};
      }
      p += count;
      if (p == run.end && ++r < runs.size()) {
        p = runs[r].first;
        ii = runs[r].ii;
      }
    }
    return n;
  };

  // the pairs in contact, evaluated a batch at a time (exadem_sphere_batch.h), and
  // where their results go: atoms, flag entry, slot in the pool (-1: none yet)
  ExaDEM::SphereContactBatch<NHIST> batch;
  const ExaDEM::SphereAtoms atoms = {x, v, omega, radius, rmass, mask, freeze_bit, coeff_table};
  constexpr int B = ExaDEM::SPHERE_BATCH;
  int batch_slot[B];
  int *batch_flag[B];
  // a pair's force on i and torque on i, added to i's; and its force on j (the
  // opposite) and torque on j, energy and virial
  auto add_to_i = [&](int i, Vec3 force, Vec3 ti) {
    f[3 * i] += force.x;
    f[3 * i + 1] += force.y;
    f[3 * i + 2] += force.z;
    torque[3 * i] += ti.x;
    torque[3 * i + 1] += ti.y;
    torque[3 * i + 2] += ti.z;
  };
  auto apply_to_j = [&](int i, int j, Vec3 force, Vec3 tj, double evdwl, Vec3 del) {
    if (newton_pair || j < nlocal) {
      f[3 * j] -= force.x;
      f[3 * j + 1] -= force.y;
      f[3 * j + 2] -= force.z;
      torque[3 * j] += tj.x;
      torque[3 * j + 1] += tj.y;
      torque[3 * j + 2] += tj.z;
    }
    if (evflag)
      ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, force.x, force.y, force.z, del.x, del.y,
                   del.z);
  };

  auto flush = [&]() {
    if (eflag_either)
      batch.template evaluate<ROLLING, true>(dtstep, atoms);
    else
      batch.template evaluate<ROLLING, false>(dtstep, atoms);
    // The batch is in list order: the pairs of one atom i follow each other, and
    // their sums go to i once (not through memory, one pair after the other).
    int i_run = batch.n ? batch.atom_i[0] : -1;
    Vec3 f_run = {0.0, 0.0, 0.0}, t_run = {0.0, 0.0, 0.0};
    // (the atoms j, whose forces are updated in place, fetched a few pairs ahead)
    constexpr int AHEAD = 8;
    for (int k = 0; k < MIN(AHEAD, batch.n); k++) {
      __builtin_prefetch(&f[3 * batch.atom_j[k]], 1);
      __builtin_prefetch(&torque[3 * batch.atom_j[k]], 1);
    }
    for (int k = 0; k < batch.n; k++) {
      if (k + AHEAD < batch.n) {
        __builtin_prefetch(&f[3 * batch.atom_j[k + AHEAD]], 1);
        __builtin_prefetch(&torque[3 * batch.atom_j[k + AHEAD]], 1);
      }
      int s = batch_slot[k];
      if (s < 0) {    // a contact began: its history into a slot of its own
        s = store->open_slot();
        *batch_flag[k] = s + 1;
      }
      slots = store->slot_values(0);
      for (int m = 0; m < NHIST; m++) slots[NHIST * s + m] = batch.hist[m][k];
      const int i = batch.atom_i[k];
      if (i != i_run) {
        add_to_i(i_run, f_run, t_run);
        i_run = i;
        f_run = t_run = {0.0, 0.0, 0.0};
      }
      const Vec3 force = batch.force_of(k);
      f_run = f_run + force;
      t_run = t_run + batch.torque_i_of(k);
      apply_to_j(i, batch.atom_j[k], force, batch.torque_j_of(k), eflag_either ? batch.evdwl[k] : 0.0,
                 batch.del_of(k));
    }
    if (batch.n) add_to_i(i_run, f_run, t_run);
    batch.n = 0;
  };

  int ncand = screen_chunk(chunk);
  while (ncand > 0) {
    const int ncand_next = screen_chunk(chunk_next);

    for (int k = 0; k < ncand; k++) {
      const int i = chunk[k].i, q = chunk[k].q, j = chunk[k].j;
      const double radi = radius[i], radj = radius[j];
      const Vec3 del = Vec3{x[3 * i], x[3 * i + 1], x[3 * i + 2]} -
          Vec3{x[3 * j], x[3 * j + 1], x[3 * j + 2]};
      const int prow = type[i] * stride;
      const int typej = type[j];
      const double rsq = dot(del, del);
      const double radsum = radi + radj;
      const int slot = flag[q] - 1;

      if (update_history && rsq < radsum * radsum && rsq > 0.0) {
        const int b = batch.add(i, j, prow + typej, slot >= 0,
                                slot >= 0 ? slots + NHIST * slot : nullptr);
        batch_flag[b] = &flag[q];
        batch_slot[b] = slot;
        if (batch.full()) flush();
        continue;
      }

      // apart (a contact that just ended, or within the cohesion distance), or a setup
      const Vec3 dv = Vec3{v[3 * i], v[3 * i + 1], v[3 * i + 2]} -
          Vec3{v[3 * j], v[3 * j + 1], v[3 * j + 2]};
      const Vec3 wi = {omega[3 * i], omega[3 * i + 1], omega[3 * i + 2]};
      const Vec3 wj = {omega[3 * j], omega[3 * j + 1], omega[3 * j + 2]};
      const double meff = ExaDEM::effective_mass(rmass[i], rmass[j], mask[i] & freeze_bit,
                                                 mask[j] & freeze_bit);
      ExaDEM::SpherePairForce out;
      int touching = slot >= 0;
      double *hist = touching ? slots + NHIST * slot : fresh;
      const int outcome = ExaDEM::sphere_pair<COHESION, ROLLING>(
          coeff_table[prow + typej], del, radi, radj, dv, wi, wj, meff, dtstep,
          update_history, eflag_either, touching, hist, out);
      if (touching != (slot >= 0)) {
        if (touching) {    // a contact began: its history into a slot of its own
          const int s = store->open_slot();
          slots = store->slot_values(0);
          for (int m = 0; m < NHIST; m++) {
            slots[NHIST * s + m] = fresh[m];
            fresh[m] = 0.0;
          }
          flag[q] = s + 1;
        } else {
          store->close_slot(slot);
          flag[q] = 0;
        }
      }
      if (outcome == ExaDEM::PAIR_APART) continue;
      if (outcome == ExaDEM::PAIR_BAD_DISTANCE)
        ExaDEM::error_one(lmp, FLERR, "{}: atoms {} and {} at the same or a NaN position", label,
                          atom->tag[i], atom->tag[j]);
      add_to_i(i, out.force, out.torque_i);
      apply_to_j(i, j, out.force, out.torque_j, out.evdwl, del);
    }

    std::swap(chunk, chunk_next);
    ncand = ncand_next;
  }
  flush();
}

/* ---------------------------------------------------------------------- */

void PairExaDEMSphere::allocate()
{
  allocated = 1;
  ntypes_alloc = atom->ntypes;
  const int n = ntypes_alloc + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  // Every I,J must be given explicitly (there is no mixing); init_style() checks
  // coeff_given and names a missing pair, so LAMMPS's generic check is satisfied here.
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 1;
  coeffs.assign(n * n, ContactParams());
  coeff_given.assign(n * n, 0);
  maxrad_dynamic.assign(n, 0.0);
  maxrad_frozen.assign(n, 0.0);
}

/* ---------------------------------------------------------------------- */

void PairExaDEMSphere::settings(int narg, char **arg)
{
  stability_warn = false;
  for (int iarg = 0; iarg < narg;) {
    const int used = ExaDEM::parse_stability_keyword(lmp, "pair_style exadem/sphere", narg, arg,
                                                     iarg, stability_warn);
    if (!used)
      error->all(FLERR, "pair_style exadem/sphere: unknown argument '{}'; expected stability "
                 "check|warn", arg[iarg]);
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
  if (atom->style_match("polyhedron"))
    error->all(FLERR, "pair exadem/sphere: for atom_style polyhedron use pair_style exadem/polyhedron");
  ExaDEM::require_sphere_atoms(lmp, "pair exadem/sphere");
}

/* ----------------------------------------------------------------------
   pair_coeff I J kn K kt K mu M (damp Z | restitution E | gamman G)
              [cohesion FC DNCUT] [rolling KR MUR]
------------------------------------------------------------------------- */

void PairExaDEMSphere::coeff(int narg, char **arg)
{
  if (narg < 2) error->all(FLERR, "pair_coeff for exadem/sphere: expected I J and keywords");
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const std::string where = fmt::format("pair_coeff {} {}", arg[0], arg[1]);
  const ContactParams p = ExaDEM::parse_contact_keywords(lmp, where, narg - 2, arg + 2);

  int count = 0;
  const int n = ntypes_alloc + 1;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      coeffs[i * n + j] = coeffs[j * n + i] = p;
      coeff_given[i * n + j] = coeff_given[j * n + i] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "{}: no type pair in range", where);
}

/* ---------------------------------------------------------------------- */

void PairExaDEMSphere::init_style()
{
  check_atom_style();
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "{} requires ghost velocities: use comm_modify vel yes", label);
  // With newton on, the history of pairs with ghosts goes back to the ghosts' owners
  // by a variable-size reverse communication, which comm_style tiled lacks here.
  if (comm->style == 1 && force->newton_pair)
    error->all(FLERR, "{}: comm_style tiled needs newton off (LAMMPS's tiled communication "
               "cannot send the contact history of pairs with ghosts back to their owners)", label);

  const int ntypes = atom->ntypes;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++)
      if (!coeff_given[i * (ntypes_alloc + 1) + j])
        error->all(FLERR, "{}: missing pair_coeff for atom types {} {}", label, i, j);

  with_cohesion = with_rolling = false;
  max_cohesion_distance = 0.0;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      const ContactParams &p = params(i, j);
      if (p.fc > 0.0) {
        with_cohesion = true;
        max_cohesion_distance = MAX(max_cohesion_distance, p.dncut);
      }
      if (p.kr > 0.0) with_rolling = true;
    }
  const int nhist = history_size();
  if (fix_history && nhistory != nhist)    // (nhistory: the size the history fix has)
    error->all(FLERR, "{}: the contact history changed size after the first run (rolling resistance"
               " turned on or off, or max_contacts changed)", label);
  if (restart_nhistory && restart_nhistory != nhist && restart_nhistory != older_history_size())
    error->all(FLERR, "{}: the restart file's contact history has {} values per pair, these "
               "coefficients need {} (rolling on/off, max_contacts)", label, restart_nhistory, nhist);
  nhistory = nhist;

  // Neighbor pairs are listed within the sum of their radii plus the skin; a
  // cohesive pair interacts further out, so with cohesion the list is built on the
  // type-pair cutoff instead (largest radii plus dncut, see init_one) plus the skin.
  int irequest = neighbor->request(this, instance_me);
  neighbor->requests[irequest]->size = with_cohesion ? 0 : 1;
  neighbor->requests[irequest]->history = 1;

  dt = update->dt;

  if (fix_history == nullptr) {
    auto cmd = fmt::format("{} all {} {}", history_id, history_style(), nhistory);
    fix_history = dynamic_cast<FixExaDEMContactHistory *>(modify->replace_fix(history_id + "_DUMMY", cmd, 1));
    fix_history->pair = this;
    fix_dummy = nullptr;
  }
  fix_history->flat_pairs = loops_over_flat_pairs();

  int ifreeze = modify->find_fix_by_style("^freeze");
  freeze_group_bit = (ifreeze < 0) ? 0 : modify->fix[ifreeze]->groupbit;

  // Largest radius per type, for the neighbor cutoff: atoms present now and
  // those the insertion fixes (fix pour, fix deposit, fix exadem/insert) will make.
  std::vector<double> dyn(ntypes + 1, 0.0), frz(ntypes + 1, 0.0);
  for (int k = 0; k < modify->nfix; k++) {
    Fix *feed = modify->fix[k];
    if (!utils::strmatch(feed->style, "^pour") && !utils::strmatch(feed->style, "^deposit") &&
        !utils::strmatch(feed->style, "^exadem/insert"))
      continue;
    for (int t = 1; t <= ntypes; t++) {
      int itype = t;    // (extract() may change it: pour sets it to 0)
      const double *inserted = (const double *) feed->extract("radius", itype);
      if (inserted) dyn[t] = std::max(dyn[t], *inserted);
    }
  }
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int *type = atom->type;
  tagint bad = 0;    // an atom of radius or mass not finite and > 0 (a data file's negative diameter)
  for (int i = 0; i < atom->nlocal; i++) {
    double &r = (mask[i] & freeze_group_bit) ? frz[type[i]] : dyn[type[i]];
    r = MAX(r, radius[i]);
    if (!(radius[i] > 0.0 && rmass[i] > 0.0) || !std::isfinite(radius[i] + rmass[i]))
      bad = std::max(bad, atom->tag[i]);
  }
  tagint bad_all = 0;
  MPI_Allreduce(&bad, &bad_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (bad_all)
    error->all(FLERR, "{}: atom {} has a radius or a mass that is not a finite number > 0 (its "
               "diameter and density, or the data file's)", label, bad_all);
  MPI_Allreduce(&dyn[1], &maxrad_dynamic[1], ntypes, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&frz[1], &maxrad_frozen[1], ntypes, MPI_DOUBLE, MPI_MAX, world);
  if (with_cohesion) check_cohesion_range();

  report_collision_time();
}

/* ----------------------------------------------------------------------
   The cohesion range DNCUT is a gap, added to every neighbor cutoff: one that
   spans the box lists every pair with every other (memory and time without
   bound), one beyond a particle diameter multiplies the neighbor lists by
   (1 + DNCUT/d)^3.
------------------------------------------------------------------------- */

void PairExaDEMSphere::check_cohesion_range()
{
  const int ntypes = atom->ntypes;
  const double box = MAX(domain->xprd, MAX(domain->yprd, domain->zprd));
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      const ContactParams &p = params(i, j);
      if (!(p.fc > 0.0)) continue;
      if (p.dncut > box)
        error->all(FLERR, "{}: pair_coeff {} {}: cohesion distance DNCUT {} is larger than the box "
                   "({}): every pair would be a neighbor; DNCUT is the gap at which attraction "
                   "ends, usually a fraction of a diameter", label, i, j, p.dncut, box);
      const double diameter = 2.0 * MAX(MAX(maxrad_dynamic[i], maxrad_frozen[i]),
                                        MAX(maxrad_dynamic[j], maxrad_frozen[j]));
      if (comm->me == 0 && diameter > 0.0 && p.dncut > diameter)
        error->warning(FLERR, "{}: pair_coeff {} {}: cohesion distance DNCUT {} exceeds the "
                       "largest diameter {}: the neighbor lists grow by (1 + DNCUT/d)^3", label,
                       i, j, p.dncut, diameter);
    }
}

/* ----------------------------------------------------------------------
   Shortest collision time over the type pairs present, for the lightest
   atoms of each type; warn when the timestep resolves it poorly.
------------------------------------------------------------------------- */

void PairExaDEMSphere::report_collision_time()
{
  const int ntypes = atom->ntypes;
  // per type: the lightest mass and the smallest moment of inertia (2/5 m r^2)
  std::vector<double> local(2 * (ntypes + 1), INFINITY), least(2 * (ntypes + 1), INFINITY);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    const double m = atom->rmass[i], r = atom->radius[i];
    local[2 * t] = MIN(local[2 * t], m);
    local[2 * t + 1] = MIN(local[2 * t + 1], 0.4 * m * r * r);
  }
  MPI_Allreduce(local.data(), least.data(), 2 * (ntypes + 1), MPI_DOUBLE, MPI_MIN, world);

  // the collision time, and with rolling resistance the half period of the rolling
  // spring, pi sqrt(I_eff / kr): the timestep must resolve both
  double tc = INFINITY, troll = INFINITY, stable = INFINITY;
  int ti = 0, tj = 0, ri = 0, rj = 0;
  auto reduced = [](double a, double b) { return a * b / (a + b); };
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      if (!std::isfinite(least[2 * i]) || !std::isfinite(least[2 * j])) continue;
      const double meff = reduced(least[2 * i], least[2 * j]);
      const ContactParams p = params(i, j);
      double t = ExaDEM::collision_time(p, meff);
      // At or beyond critical damping the contact never ends; the undamped
      // period still sets the integration limit.
      if (!std::isfinite(t)) t = M_PI * std::sqrt(meff / p.kn);
      stable = MIN(stable, ExaDEM::stable_timestep(p, meff));
      if (t < tc) {
        tc = t;
        ti = i;
        tj = j;
      }
      if (p.kr > 0.0) {
        const double tr = M_PI * std::sqrt(reduced(least[2 * i + 1], least[2 * j + 1]) / p.kr);
        if (tr < troll) {
          troll = tr;
          ri = i;
          rj = j;
        }
      }
    }
  if (std::isfinite(tc))
    ExaDEM::report_time_scale(lmp, label, "shortest collision time", "t_c",
                              fmt::format(" (types {} {})", ti, tj), tc,
                              "contacts are poorly resolved");
  if (std::isfinite(troll))
    ExaDEM::report_time_scale(lmp, label, "shortest rolling-spring half period", "t_r",
                              fmt::format(" (types {} {})", ri, rj), troll,
                              "lower kr or the timestep");
  // the rolling spring, of angular frequency pi / t_r, is stable for dt < 2 t_r / pi
  if (std::isfinite(stable) && 2.0 * troll / M_PI < stable) {
    ExaDEM::check_stable_timestep(lmp, label, fmt::format("the rolling springs (types {} {})", ri, rj),
                                  2.0 * troll / M_PI, stability_warn);
  } else if (std::isfinite(stable)) {
    ExaDEM::check_stable_timestep(lmp, label, "the contacts (normal and tangential springs, dashpot)",
                                  stable, stability_warn);
  }
}

/* ---------------------------------------------------------------------- */

double PairExaDEMSphere::init_one(int i, int j)
{
  // Sum of the largest radii, except frozen-frozen pairs, which never interact.
  double cut = maxrad_dynamic[i] + maxrad_dynamic[j];
  cut = MAX(cut, maxrad_frozen[i] + maxrad_dynamic[j]);
  cut = MAX(cut, maxrad_dynamic[i] + maxrad_frozen[j]);
  return cut - ExaDEM::interaction_overlap(params(i, j));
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
  const double fn = dn > 0.0 ? ExaDEM::normal_force(p, dn, dot(dv, n), meff)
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
  return ExaDEM::elastic_energy(p, dn, ft);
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
   data files (write_data ... pair ij): coefficients in pair_coeff syntax
------------------------------------------------------------------------- */

void PairExaDEMSphere::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      const ContactParams &p = params(i, j);
      fprintf(fp, "%d %d kn %.17g kt %.17g mu %.17g", i, j, p.kn, p.kt, p.mu);
      if (p.gamman > 0.0)
        fprintf(fp, " gamman %.17g", p.gamman);
      else
        fprintf(fp, " damp %.17g", p.damp_ratio);
      if (p.fc > 0.0) fprintf(fp, " cohesion %.17g %.17g", p.fc, p.dncut);
      if (p.kr > 0.0) fprintf(fp, " rolling %.17g %.17g", p.kr, p.mur);
      if (p.damping_per_pair) fprintf(fp, " damping per_pair");
      fprintf(fp, "\n");
    }
}

/* ----------------------------------------------------------------------
   restart: the coefficient table (history lives in fix neigh/history), after
   a layout tag, the type count, the record size and the history size, all
   checked on reading. Files written before the tag existed start with the
   history size and are still read.
------------------------------------------------------------------------- */

static constexpr int COEFF_TABLE_TAG = 0x45584443;    // "CDXE"
static constexpr int MOST_HISTORY = 4096;
static constexpr int OLD_RECORD = 9 * sizeof(double);

void PairExaDEMSphere::write_restart(FILE *fp)
{
  const int ntypes = atom->ntypes;
  const int head[4] = {COEFF_TABLE_TAG, ntypes, (int) sizeof(ContactParams), nhistory};
  fwrite(head, sizeof(int), 4, fp);
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      const int k = i * (ntypes_alloc + 1) + j;
      fwrite(&coeff_given[k], sizeof(int), 1, fp);
      fwrite(&coeffs[k], sizeof(ContactParams), 1, fp);
    }
}

void PairExaDEMSphere::read_restart(FILE *fp)
{
  allocate();
  const int ntypes = atom->ntypes;
  int head[4] = {0, ntypes, OLD_RECORD, 0};
  if (comm->me == 0) {
    utils::sfread(FLERR, &head[0], sizeof(int), 1, fp, nullptr, error);
    if (head[0] == COEFF_TABLE_TAG)
      utils::sfread(FLERR, &head[1], sizeof(int), 3, fp, nullptr, error);
    else
      head[3] = head[0];    // the layout before the tag: the history size first
  }
  MPI_Bcast(head, 4, MPI_INT, 0, world);
  // records of the layout before 'damping' (9 values) read into the front of the present one
  const int record = head[2];
  if (head[1] != ntypes || (record != (int) sizeof(ContactParams) && record != OLD_RECORD))
    error->all(FLERR, "{}: the restart file's coefficient table is for {} atom types of {}-byte "
               "records, not {} of {}: the file is damaged or not written by this package",
               label, head[1], head[2], ntypes, sizeof(ContactParams));
  restart_nhistory = head[3];
  if (restart_nhistory < 0 || restart_nhistory > MOST_HISTORY)
    error->all(FLERR, "{}: the restart file's contact history size {} is not in [0, {}]: the file "
               "is damaged", label, restart_nhistory, MOST_HISTORY);
  const int n = ntypes_alloc + 1;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      int given = 0;
      ContactParams p;
      if (comm->me == 0) {
        utils::sfread(FLERR, &given, sizeof(int), 1, fp, nullptr, error);
        utils::sfread(FLERR, &p, record, 1, fp, nullptr, error);
      }
      MPI_Bcast(&given, 1, MPI_INT, 0, world);
      MPI_Bcast(&p, sizeof(ContactParams), MPI_BYTE, 0, world);
      if (given != 0 && given != 1)
        error->all(FLERR, "{}: the restart file's coefficients of types {} {} are damaged (flag {})",
                   label, i, j, given);
      const std::string problem = given ? ExaDEM::contact_params_problem(p) : "";
      if (!problem.empty())
        error->all(FLERR, "{}: the restart file's coefficients of types {} {} are damaged: {}",
                   label, i, j, problem);
      coeff_given[i * n + j] = coeff_given[j * n + i] = given;
      coeffs[i * n + j] = coeffs[j * n + i] = p;
    }
}

/* ---------------------------------------------------------------------- */

void PairExaDEMSphere::reset_dt()
{
  dt = update->dt;
}

double PairExaDEMSphere::memory_usage()
{
  return (double) coeffs.size() * sizeof(ContactParams) + Pair::memory_usage();
}

/* ----------------------------------------------------------------------
   a contact's history seen from the other atom: the spring force and the
   rolling moment reverse, the relative normal velocity and the normal dashpot
   force do not
------------------------------------------------------------------------- */

void PairExaDEMSphere::transfer_history(double *source, double *target)
{
  ExaDEM::mirror_record(source, target);
  for (int k = ExaDEM::RECORD_VALUES; k < nhistory; k++) target[k] = -source[k];    // rolling moment
}

double PairExaDEMSphere::atom2cut(int i)
{
  return 2.0 * atom->radius[i];
}

double PairExaDEMSphere::radii2cut(double r1, double r2)
{
  return r1 + r2;
}
