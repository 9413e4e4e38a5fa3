/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: what the exadem pair styles share (pair_exadem.h)
------------------------------------------------------------------------- */

#include "pair_exadem.h"

#include "exadem_checks.h"
#include "exadem_lammps_compat.h"
#include "exadem_coeffs.h"
#include "exadem_hertz_law.h"
#include "exadem_contact_record.h"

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
#include <cstddef>
#include <cstring>

using namespace LAMMPS_NS;
using ExaDEM::ContactParams;

/* ---------------------------------------------------------------------- */

PairExaDEM::PairExaDEM(LAMMPS *lmp) : Pair(lmp)
{
  single_enable = 0;
  with_cohesion = with_rolling = with_hertz = with_other_laws = false;
  max_cohesion_distance = 0.0;
  nhistory = 0;
  restart_nhistory = 0;
  label = "pair exadem";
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
  // the process ran before (the first exadem pair style of this LAMMPS gets no suffix).
  history_id = "EXADEM_SPHERE_HISTORY";
  for (int k = 1; modify->find_fix(history_id) >= 0 || modify->find_fix(history_id + "_DUMMY") >= 0; k++)
    history_id = "EXADEM_SPHERE_HISTORY" + std::to_string(k);
  fix_dummy = dynamic_cast<FixDummy *>(modify->add_fix(history_id + "_DUMMY all DUMMY"));
}

PairExaDEM::~PairExaDEM()
{
  if (copymode) return;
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

void PairExaDEM::allocate()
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


/* ----------------------------------------------------------------------
   pair_coeff I J kn K kt K mu M (damp Z | restitution E | gamman G)
              [cohesion FC DNCUT] [rolling KR MUR]
   pair_coeff I J hertz E EI [EJ] nu NUI [NUJ] mu M (damp Z | restitution E) ...
------------------------------------------------------------------------- */

void PairExaDEM::coeff(int narg, char **arg)
{
  if (narg < 2) error->all(FLERR, "pair_coeff for {}: expected I J and keywords", force->pair_style);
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

void PairExaDEM::init_style()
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

  with_cohesion = with_rolling = with_hertz = with_other_laws = false;
  max_cohesion_distance = 0.0;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      const ContactParams &p = params(i, j);
      if (p.fc > 0.0) {
        with_cohesion = true;
        max_cohesion_distance = MAX(max_cohesion_distance, p.dncut);
      }
      if (p.kr > 0.0) with_rolling = true;
      if (p.law == ExaDEM::LAW_HERTZ) with_hertz = true;
      if (p.law != ExaDEM::LAW_HOOKE) with_other_laws = true;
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
  ExaDEM::request_granular_list(neighbor, this, instance_me, !with_cohesion);

  dt = update->dt;

  if (fix_history == nullptr) {
    auto cmd = fmt::format("{} all {} {}", history_id, history_style(), nhistory);
    fix_history = dynamic_cast<FixExaDEMContactHistory *>(modify->replace_fix(history_id + "_DUMMY", cmd, 1));
    fix_history->pair = this;
    fix_dummy = nullptr;
  }
  fix_history->flat_pairs = loops_over_flat_pairs();

  const Fix *freeze = ExaDEM::first_fix_by_style(modify, "^freeze");
  freeze_group_bit = freeze ? freeze->groupbit : 0;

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
  hertz_warned = false;
}

/* ----------------------------------------------------------------------
   The cohesion range DNCUT is a gap, added to every neighbor cutoff: one that
   spans the box lists every pair with every other (memory and time without
   bound), one beyond a particle diameter multiplies the neighbor lists by
   (1 + DNCUT/d)^3.
------------------------------------------------------------------------- */

void PairExaDEM::check_cohesion_range()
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

void PairExaDEM::report_collision_time()
{
  const int ntypes = atom->ntypes;
  // per type: the lightest mass, the smallest moment of inertia (2/5 m r^2) and the
  // smallest radius; the fastest atom
  std::vector<double> local(3 * (ntypes + 1) + 1, INFINITY), least(3 * (ntypes + 1) + 1, INFINITY);
  double &slowest = local.back();    // (- the largest speed: reduced by MPI_MIN with the rest)
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    const double m = atom->rmass[i], r = atom->radius[i];
    local[3 * t] = MIN(local[3 * t], m);
    local[3 * t + 1] = MIN(local[3 * t + 1], 0.4 * m * r * r);
    local[3 * t + 2] = MIN(local[3 * t + 2], r);
    const double *v = atom->v[i];
    slowest = MIN(slowest, -std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
  }
  MPI_Allreduce(local.data(), least.data(), (int) local.size(), MPI_DOUBLE, MPI_MIN, world);
  // Hertz-Mindlin's collision time depends on the impact velocity: the one asked, or
  // twice the fastest atom's speed (two atoms meeting head on)
  const double fastest = std::isfinite(least.back()) ? -least.back() : 0.0;
  const double impact = impact_velocity > 0.0 ? impact_velocity : 2.0 * fastest;
  bool hertz_unreported = false;

  // the collision time, and with rolling resistance the half period of the rolling
  // spring, pi sqrt(I_eff / kr): the timestep must resolve both
  double tc = INFINITY, troll = INFINITY, stable = INFINITY;
  int ti = 0, tj = 0, ri = 0, rj = 0;
  double tface = INFINITY, stable_face = INFINITY;    // (polyhedra: faces lying flat)
  int fi = 0, fj = 0, fk = 0, si = 0, sj = 0, sk = 0;
  auto reduced = [](double a, double b) { return a * b / (a + b); };
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      if (!std::isfinite(least[3 * i]) || !std::isfinite(least[3 * j])) continue;
      const double meff = reduced(least[3 * i], least[3 * j]);
      const ContactParams p = params(i, j);
      double t;
      if (p.law == ExaDEM::LAW_HERTZ) {
        if (!(impact > 0.0)) {
          hertz_unreported = true;
          continue;
        }
        const double reff = reduced(least[3 * i + 2], least[3 * j + 2]);
        t = ExaDEM::hertz_collision_time(p, reff, meff, impact);
        stable = MIN(stable, ExaDEM::hertz_stable_timestep(
                                 p, reff, meff, ExaDEM::hertz_max_overlap(p, reff, meff, impact)));
      } else {
        t = ExaDEM::collision_time(p, meff);
        // At or beyond critical damping the contact never ends; the undamped
        // period still sets the integration limit.
        if (!std::isfinite(t)) t = M_PI * std::sqrt(meff / p.kn);
        stable = MIN(stable, ExaDEM::stable_timestep(p, meff));
        // a face lying flat on a face: its k contacts act as one k times as stiff
        const int k = contacts_at_once(i, j);
        if (k > 1) {
          const ContactParams pk = ExaDEM::parallel_contacts(p, k);
          double tk = ExaDEM::collision_time(pk, meff);
          if (!std::isfinite(tk)) tk = M_PI * std::sqrt(meff / pk.kn);
          if (tk < tface) {
            tface = tk;
            fi = i;
            fj = j;
            fk = k;
          }
          // (the bodies rock on the face's corners too)
          const ContactParams rocking = ExaDEM::stiffest_mode(
              pk, p.kn * flat_face_factor(i, j, least[3 * i], least[3 * j], p.kt / p.kn));
          const double limit = ExaDEM::stable_timestep(rocking, meff);
          if (limit < stable_face) {
            stable_face = limit;
            si = i;
            sj = j;
            sk = k;
          }
        }
      }
      if (t < tc) {
        tc = t;
        ti = i;
        tj = j;
      }
      if (p.kr > 0.0) {
        const double tr = M_PI * std::sqrt(reduced(least[3 * i + 1], least[3 * j + 1]) / p.kr);
        if (tr < troll) {
          troll = tr;
          ri = i;
          rj = j;
        }
      }
    }
  if (hertz_unreported && comm->me == 0)
    utils::logmesg(lmp, "{}: the Hertz-Mindlin contacts' collision time depends on the impact "
                   "velocity, and the atoms are at rest: pair_style ... impact_velocity V reports "
                   "it for V\n", label);
  if (std::isfinite(tc)) {
    const bool hertz = params(ti, tj).law == ExaDEM::LAW_HERTZ;
    ExaDEM::report_time_scale(lmp, label, "shortest collision time", "t_c",
                              hertz ? fmt::format(" (types {} {}, Hertz-Mindlin at impact velocity "
                                                  "{:.6g}{})", ti, tj, impact,
                                                  impact_velocity > 0.0 ? "" : ", twice the fastest atom's speed")
                                    : fmt::format(" (types {} {})", ti, tj),
                              tc, "contacts are poorly resolved");
  }
  if (std::isfinite(tface))
    ExaDEM::report_time_scale(lmp, label, "shortest collision time of a face lying flat", "t_c",
                              fmt::format(" (types {} {}, {} contacts at once)", fi, fj, fk),
                              tface, "flat landings are poorly resolved");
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
  if (std::isfinite(stable_face))
    ExaDEM::warn_unstable_face(lmp, label, fmt::format("a face lying flat on a face (types {} {}, "
                               "{} contacts at once, rocking on them)", si, sj, sk), stable_face);
}


/* ---------------------------------------------------------------------- */

double PairExaDEM::init_one(int i, int j)
{
  // Sum of the largest radii, except frozen-frozen pairs, which never interact.
  double cut = maxrad_dynamic[i] + maxrad_dynamic[j];
  cut = MAX(cut, maxrad_frozen[i] + maxrad_dynamic[j]);
  cut = MAX(cut, maxrad_dynamic[i] + maxrad_frozen[j]);
  return cut - ExaDEM::interaction_overlap(params(i, j));
}


/* ----------------------------------------------------------------------
   data files (write_data, pair ii or ij): coefficients in pair_coeff syntax
------------------------------------------------------------------------- */

// One coefficient set in pair_coeff syntax (after the types).
static void write_keywords(FILE *fp, const ContactParams &p)
{
  if (p.law == ExaDEM::LAW_HERTZ) {
    // one material with the pair's E* and G*: G*/E* = (1 - nu) / (2 (2 - nu))
    const double r = p.gstar / p.estar;
    const double nu = (1.0 - 4.0 * r) / (1.0 - 2.0 * r);
    fprintf(fp, " hertz E %.17g nu %.17g mu %.17g", 2.0 * p.estar * (1.0 - nu * nu), nu, p.mu);
    if (!p.tangential_displacement) fprintf(fp, " tangential incremental");
  } else {
    fprintf(fp, " kn %.17g kt %.17g mu %.17g", p.kn, p.kt, p.mu);
  }
  if (p.gamman > 0.0)
    fprintf(fp, " gamman %.17g", p.gamman);
  else
    fprintf(fp, " damp %.17g", p.damp_ratio);
  if (p.fc > 0.0) fprintf(fp, " cohesion %.17g %.17g", p.fc, p.dncut);
  if (p.kr > 0.0) fprintf(fp, " rolling %.17g %.17g", p.kr, p.mur);
  if (p.damping_per_pair) fprintf(fp, " damping per_pair");
  fprintf(fp, "\n");
}

// write_data's default 'pair ii': the sets of like types (a data file read back needs
// the unlike pairs' pair_coeff too: there is no mixing)
void PairExaDEM::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    fprintf(fp, "%d", i);
    write_keywords(fp, params(i, i));
  }
}

void PairExaDEM::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fprintf(fp, "%d %d", i, j);
      write_keywords(fp, params(i, j));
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
static constexpr int LINEAR_RECORD = 9 * sizeof(double) + 8;    // before Hertz-Mindlin
static_assert(offsetof(ContactParams, estar) == LINEAR_RECORD, "the Hertz-Mindlin members follow "
              "the linear law's record");

void PairExaDEM::write_restart(FILE *fp)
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

void PairExaDEM::read_restart(FILE *fp)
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
  // records of the layouts before 'damping' (9 values) and before Hertz-Mindlin (and the
  // damping flag) read into the front of the present one
  const int record = head[2];
  if (head[1] != ntypes ||
      (record != (int) sizeof(ContactParams) && record != OLD_RECORD && record != LINEAR_RECORD))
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

void PairExaDEM::reset_dt()
{
  dt = update->dt;
}

double PairExaDEM::memory_usage()
{
  return (double) coeffs.size() * sizeof(ContactParams) + Pair::memory_usage();
}

