/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix EXADEM/HISTORY
------------------------------------------------------------------------- */

#include "fix_exadem_contact_history.h"

#include "exadem_checks.h"
#include "exadem_lammps_compat.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "my_page.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_exadem.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

// the modes of FixNeighHistory's reverse communication (fix_neigh_history.cpp)
static constexpr int COMM_NPARTNER = 1, COMM_PERPARTNER = 2;

FixExaDEMContactHistory::FixExaDEMContactHistory(LAMMPS *lmp, int narg, char **arg) :
    FixNeighHistory(lmp, narg, arg)
{
  pool.set_width(dnum, false);    // (a contact's key is among its values)
}

const double *FixExaDEMContactHistory::contact_values(int i, int jj) const
{
  const int flag = firstflag[i][jj];
  return flag ? pool.values(flag - 1) : nullptr;
}

/* ----------------------------------------------------------------------
   before atoms move between ranks: the pool into the partner lists. During a
   run a neighbor list build follows, and post_neighbor() takes the lists
   back: the pair style's per-step buffers are given back meanwhile, and so is
   the pool when the lists hold the values. (Called by a minimizer, the pool
   stays.)
------------------------------------------------------------------------- */

void FixExaDEMContactHistory::pre_exchange()
{
  const bool rebuild_follows = update->whichflag == 1;
  const bool once = rebuild_follows && one_rank_mapped();
  auto *style = dynamic_cast<PairExaDEM *>(pair);
  if (rebuild_follows && style) style->release_step_buffers();
  store_partners(once);
  // (listed once, the lists name the pool's slots, which post_neighbor() chains
  // anew; at both atoms they hold the values, and the pool is filled again)
  if (rebuild_follows && !once) pool.give_back();
}

// The end of a run: the lists for the next run or a restart file. The pool stays: a
// run with 'pre no' goes on from it.
void FixExaDEMContactHistory::post_run()
{
  auto *style = dynamic_cast<PairExaDEM *>(pair);
  if (style) style->release_step_buffers();
  store_partners(one_rank_mapped());
}

// (no atom leaves for another rank, and the atom map finds a pair's other atom)
bool FixExaDEMContactHistory::one_rank_mapped() const
{
  return comm->nprocs == 1 && atom->map_style != Atom::MAP_NONE;
}

// Contact values seen from atom i's side as seen from j's.
void FixExaDEMContactHistory::mirror(const double *values, double *mirrored, int i, int j)
{
  if (pair->nondefault_history_transfer)
    ExaDEM::transfer_history(pair, const_cast<double *>(values), mirrored, atom->type[i],
                             atom->type[j]);
  else
    for (int k = 0; k < dnum; k++) mirrored[k] = -values[k];
}

/* ----------------------------------------------------------------------
   each slot of the pool into the partner list of its pair's atom i, and (not
   once) of atom j, the second copy as the pair style transfers it. Once, an
   entry is the partner's ID and the slot (partner_slots, beside partner_ids),
   the values staying in the pool. With newton on the lists of ghosts are
   summed into their owners by reverse communication; with newton off a pair
   with a ghost is in the neighbor lists of both ranks.
------------------------------------------------------------------------- */

void FixExaDEMContactHistory::store_partners(bool once)
{
  if (onesided) error->all(FLERR, "fix EXADEM/HISTORY: one-sided history is not supported");
  const int nkept = newton_pair ? nall_neigh : nlocal_neigh;    // atoms with partner lists
  const tagint *tag = atom->tag;
  const NeighList *list = pair->list;

  auto each_contact = [&](auto &&visit) {
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      const int *jlist = list->firstneigh[i];
      const int *flags = firstflag[i];
      for (int jj = 0; jj < list->numneigh[i]; jj++)
        for (int slot = flags[jj] - 1; slot >= 0; slot = pool.next(slot))
          visit(i, jlist[jj] & NEIGHMASK, slot);
    }
  };

  // (LAMMPS's pages: for atoms that arrive from other ranks)
  ipage_atom->reset();
  dpage_atom->reset();
  for (int i = 0; i < nkept; i++) npartner[i] = 0;
  each_contact([&](int i, int j, int) {
    npartner[i]++;
    if (!once && j < nkept) npartner[j]++;
  });
  if (newton_pair) {
    commflag = COMM_NPARTNER;
    ExaDEM::reverse_comm_fix(comm, this);
  }
  size_t entries = 0;
  for (int i = 0; i < nkept; i++) entries += npartner[i];
  partner_ids.resize(entries);
  partner_slots.resize(once ? entries : 0);
  partner_values.resize(once ? 0 : entries * dnum);
  entries = 0;
  for (int i = 0; i < nkept; i++) {
    partner[i] = partner_ids.data() + entries;
    valuepartner[i] = once ? nullptr : partner_values.data() + entries * dnum;
    entries += npartner[i];
    npartner[i] = 0;
  }
  each_contact([&](int i, int j, int slot) {
    const double *values = slot_values(slot);
    int m = npartner[i]++;
    partner[i][m] = tag[j];
    if (once) {
      entry_slot(i, m) = slot;
      return;
    }
    std::memcpy(&valuepartner[i][dnum * m], values, dnumbytes);
    if (j >= nkept) return;
    m = npartner[j]++;
    partner[j][m] = tag[i];
    mirror(values, &valuepartner[j][dnum * m], i, j);
  });
  if (newton_pair) {
    commflag = COMM_PERPARTNER;
    ExaDEM::reverse_comm_fix_variable(comm, this);
  }
  listed_once = once;
  note_longest_list(nlocal_neigh);
  // atoms added since the lists were built (by fixes' pre_exchange) have none
  for (int i = nlocal_neigh; i < atom->nlocal; i++) npartner[i] = 0;
}

// (the longest list of the first n atoms, for the exchange buffers)
void FixExaDEMContactHistory::note_longest_list(int n)
{
  maxpartner = 0;
  for (int i = 0; i < n; i++) maxpartner = MAX(maxpartner, npartner[i]);
  maxexchange = (dnum + 1) * maxpartner + 1;
  update_exchange_size();
}

/* ----------------------------------------------------------------------
   lists that hold each contact once (at the atom i of its pair) made to hold
   it at both atoms, as a restart file needs: the file may be read on several
   ranks, with the values (the pool's, which the lists named). One rank: every
   partner is local.
------------------------------------------------------------------------- */

void FixExaDEMContactHistory::list_at_both()
{
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  std::vector<int> count(npartner, npartner + nlocal);
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < npartner[i]; k++) {
      const int j = atom->map(partner[i][k]);
      if (j >= 0 && j < nlocal) count[j]++;
    }
  std::vector<tagint> ids;
  std::vector<double> values;
  std::vector<size_t> start(nlocal + 1, 0);
  for (int i = 0; i < nlocal; i++) start[i + 1] = start[i] + count[i];
  ids.resize(start[nlocal]);
  values.resize(start[nlocal] * dnum);
  // each atom's own entries first, then those of the atoms that list it
  std::vector<size_t> fill(start.begin(), start.end() - 1);
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < npartner[i]; k++, fill[i]++) {
      ids[fill[i]] = partner[i][k];
      std::memcpy(&values[dnum * fill[i]], slot_values(entry_slot(i, k)), dnumbytes);
    }
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < npartner[i]; k++) {
      const int j = atom->map(partner[i][k]);
      if (j < 0 || j >= nlocal) continue;
      ids[fill[j]] = tag[i];
      mirror(slot_values(entry_slot(i, k)), &values[dnum * fill[j]], i, j);
      fill[j]++;
    }
  partner_ids.swap(ids);
  partner_values.swap(values);
  std::vector<int>().swap(partner_slots);
  for (int i = 0; i < nlocal; i++) {
    partner[i] = partner_ids.data() + start[i];
    valuepartner[i] = partner_values.data() + dnum * start[i];
    npartner[i] = count[i];
  }
  listed_once = false;
  note_longest_list(nlocal);
}

// An atom leaving: its partners and their values (listed once, an atom leaves only
// when it is lost through a boundary, as there is one rank; its values are the pool's).
int FixExaDEMContactHistory::pack_exchange(int i, double *buf)
{
  if (!listed_once) return FixNeighHistory::pack_exchange(i, buf);
  std::vector<double> values((size_t) dnum * npartner[i]);
  for (int m = 0; m < npartner[i]; m++)
    std::memcpy(&values[(size_t) dnum * m], slot_values(entry_slot(i, m)), dnumbytes);
  valuepartner[i] = values.data();
  const int n = FixNeighHistory::pack_exchange(i, buf);
  valuepartner[i] = nullptr;
  return n;
}

// (read back into the pool: their memory given back. A neighbor list build with
// no copy out of the pool since the last one, as rerun and the replica methods make
// them, finds no lists, and the pool begins afresh.)
void FixExaDEMContactHistory::release_partners()
{
  std::vector<tagint>().swap(partner_ids);
  std::vector<int>().swap(partner_slots);
  std::vector<double>().swap(partner_values);
  ipage_atom->reset();
  dpage_atom->reset();
  for (int i = 0; i < atom->nlocal; i++) npartner[i] = 0;
  listed_once = false;
}

/* ----------------------------------------------------------------------
   a new neighbor list: the partner entries of each listed pair chained into
   its slots. Lists at both atoms: the pool filled afresh, in list order (the
   force loop then reads it in order). Lists made once: the slots they name,
   chained anew, then (a second pass) those of pairs listed the other way
   round than before, found at j and mirrored; a slot two pairs name (two
   images of one atom near another) is copied for the second. The slots of
   pairs no longer listed are freed.
------------------------------------------------------------------------- */

void FixExaDEMContactHistory::post_neighbor()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  nlocal_neigh = nlocal;
  nall_neigh = nall;
  // (no firstvalue: the values are in the pool)
  if (maxatom < nall) {
    memory->sfree(firstflag);
    maxatom = nall;
    firstflag = (int **) memory->smalloc(maxatom * sizeof(int *), "exadem/history:firstflag");
  }

  if (!listed_once) pool.clear();
  // (listed once: per slot, taken as it was, or mirrored)
  enum { FREE, TAKEN, MIRRORED };
  std::vector<char> use(listed_once ? pool.size() : 0, FREE);
  std::vector<double> mirrored(dnum);
  auto take = [&](int slot, char as) {
    use[slot] = as;
    return slot;
  };
  auto copy_of = [&](int slot, bool mirror_it, int from, int to) {
    const int copy = open_slot();    // (may move the pool)
    if (mirror_it)
      mirror(slot_values(slot), slot_values(copy), from, to);
    else
      std::memcpy(slot_values(copy), slot_values(slot), dnumbytes);
    if (copy < (int) use.size()) use[copy] = TAKEN;
    return copy;
  };

  const tagint *tag = atom->tag;
  NeighList *list = pair->list;
  size_t npairs = 0;
  for (int ii = 0; ii < list->inum; ii++) npairs += list->numneigh[list->ilist[ii]];
  // (room to spare, so that the arrays follow the pair count without doubling)
  if (pair_flags.capacity() < npairs) pair_flags.reserve(npairs + npairs / 8);
  pair_flags.resize(npairs);
  constexpr int LOOK_AT_J = -1;    // (a flag until the second pass)
  // pair (i, jj)'s slots in a chain, in the order of the entries
  auto chain_of = [&](int *flags, int jj) {
    return [this, flags, jj, last = -1](int slot) mutable {
      pool.link(slot) = -1;
      if (last < 0)
        flags[jj] = slot + 1;
      else
        pool.link(last) = slot;
      last = slot;
    };
  };
  size_t offset = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    int *flags = firstflag[i] = pair_flags.data() + offset;
    offset += jnum;
    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      // the neighbor build marks the pairs that may touch (sizes); the mark goes
      bool maybe = true;
      if (use_bit_flag) {
        maybe = ExaDEM::marked_touching(j) || pair->beyond_contact;
        j &= NEIGHMASK;
        jlist[jj] = j;
      }
      j &= NEIGHMASK;
      flags[jj] = 0;
      if (!maybe) continue;
      auto chain = chain_of(flags, jj);
      for (int m = 0; m < npartner[i]; m++) {
        if (partner[i][m] != tag[j]) continue;
        if (listed_once) {
          const int named = entry_slot(i, m);
          chain(use[named] == FREE ? take(named, TAKEN) : copy_of(named, false, i, i));
        } else {
          const int slot = open_slot();
          std::memcpy(slot_values(slot), &valuepartner[i][dnum * m], dnumbytes);
          chain(slot);
        }
      }
      if (listed_once && flags[jj] == 0) flags[jj] = LOOK_AT_J;
    }
  }
  // (listed once) the pairs without entries at i: those at j, seen from j
  for (int ii = 0; listed_once && ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    int *flags = firstflag[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      if (flags[jj] != LOOK_AT_J) continue;
      flags[jj] = 0;
      const int at_j = atom->map(tag[jlist[jj] & NEIGHMASK]);
      auto chain = chain_of(flags, jj);
      for (int m = 0; at_j >= 0 && m < npartner[at_j]; m++) {
        if (partner[at_j][m] != tag[i]) continue;
        const int named = entry_slot(at_j, m);
        if (use[named] == FREE) {
          mirror(slot_values(named), mirrored.data(), at_j, i);
          std::memcpy(slot_values(named), mirrored.data(), dnumbytes);
          chain(take(named, MIRRORED));
        } else {
          chain(copy_of(named, use[named] == TAKEN, at_j, i));
        }
      }
    }
  }
  if (listed_once) {
    // (the slots opened above are in use)
    use.resize(pool.size(), TAKEN);
    pool.free_all_but(use);
  }
  release_partners();
}

/* ---------------------------------------------------------------------- */

double FixExaDEMContactHistory::memory_usage()
{
  // (FixNeighHistory's count includes its per-neighbor value pages, unused here)
  double bytes = (double) atom->nmax * (sizeof(int) + sizeof(tagint *) + sizeof(double *));
  bytes += (double) maxatom * sizeof(int *);
  bytes += ipage_atom[0].size() + dpage_atom[0].size();
  bytes += (double) partner_ids.capacity() * sizeof(tagint) +
      (double) partner_slots.capacity() * sizeof(int) +
      (double) partner_values.capacity() * sizeof(double);
  bytes += (double) pair_flags.capacity() * sizeof(int);
  bytes += pool.memory_usage();
  return bytes;
}

void FixExaDEMContactHistory::update_exchange_size()
{
  const int room = (maxpartner / 8 + 1) * 8;
  maxexchange = MAX(maxexchange, (dnum + 1) * room + 1);
}

void FixExaDEMContactHistory::write_restart(FILE *fp)
{
  // Between runs post_run() has stored the history per atom already, and the
  // write_restart command has since reordered atoms and ghosts.
  if (update->whichflag != 0)
    store_for_restart();
  else if (listed_once)
    list_at_both();
  if (comm->me == 0) {
    int size = 0;
    fwrite(&size, sizeof(int), 1, fp);
  }
}

// Atom i's record: its length, the partner count, then per partner its ID and the
// contact's values.
int FixExaDEMContactHistory::pack_restart(int i, double *buf)
{
  int m = 1;
  buf[m++] = npartner[i];
  for (int k = 0; k < npartner[i]; k++) {
    buf[m++] = partner[i][k];
    std::memcpy(&buf[m], &valuepartner[i][dnum * k], dnumbytes);
    m += dnum;
  }
  buf[0] = m;
  return m;
}

// An atom's partners and their contacts, the values converted by the pair style when
// the file holds an older layout of its contacts (another number of values each).
void FixExaDEMContactHistory::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const double *buf = &extra[nlocal][m];
  const int size = static_cast<int>(buf[0]), n = static_cast<int>(buf[1]);
  const int width = n > 0 ? (size - 2) / n - 1 : dnum;
  const auto *style = dynamic_cast<const PairExaDEM *>(force->pair);
  const bool present = n >= 0 && width == dnum && size == 2 + n * (1 + dnum);
  if (!present &&
      (n < 0 || !style || width != style->older_history_size() || size != 2 + n * (1 + width)))
    ExaDEM::error_one(lmp, FLERR, "fix EXADEM/HISTORY: restart: the contact history of atom {} "
                      "({} values for {} contacts) does not match the {} values per contact of "
                      "the pair style: the file is damaged", atom->tag[nlocal], size, n, dnum);
  if (ipage_atom == nullptr) allocate_pages();
  npartner[nlocal] = n;
  maxpartner = MAX(maxpartner, n);
  partner[nlocal] = ipage_atom->get(n);
  valuepartner[nlocal] = dpage_atom->get(dnum * n);
  for (int k = 0; k < n; k++) {
    const double *contact = buf + 2 + k * (1 + width);
    partner[nlocal][k] = static_cast<tagint>(contact[0]);
    if (present)
      std::memcpy(&valuepartner[nlocal][dnum * k], contact + 1, dnumbytes);
    else
      style->convert_history(contact + 1, &valuepartner[nlocal][dnum * k]);
  }
}
