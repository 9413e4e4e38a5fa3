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
  pool.set_width(dnum);
}

const double *FixExaDEMContactHistory::contact_values(int i, int jj) const
{
  const int flag = firstflag[i][jj];
  return flag ? pool.values(flag - 1) : nullptr;
}

/* ----------------------------------------------------------------------
   the pool into the per-atom partner lists, before atoms move between ranks
   (and at the end of a run): each slot goes to both atoms' lists, the second
   copy as the pair style transfers it. With newton on the lists of
   ghosts are summed into their owners by reverse communication; with newton
   off a pair with a ghost is in the neighbor lists of both ranks.
------------------------------------------------------------------------- */

void FixExaDEMContactHistory::pre_exchange()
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

  ipage_atom->reset();
  dpage_atom->reset();
  for (int i = 0; i < nkept; i++) npartner[i] = 0;
  each_contact([&](int i, int j, int) {
    npartner[i]++;
    if (j < nkept) npartner[j]++;
  });
  if (newton_pair) {
    commflag = COMM_NPARTNER;
    ExaDEM::reverse_comm_fix(comm, this);
  }
  for (int i = 0; i < nkept; i++) {
    partner[i] = ipage_atom->get(npartner[i]);
    valuepartner[i] = dpage_atom->get(dnum * npartner[i]);
    if (!partner[i] || !valuepartner[i])
      ExaDEM::error_one(lmp, FLERR, "Neighbor history overflow, boost neigh_modify one");
    npartner[i] = 0;
  }
  each_contact([&](int i, int j, int slot) {
    const double *values = slot_values(slot);
    int m = npartner[i]++;
    partner[i][m] = tag[j];
    std::memcpy(&valuepartner[i][dnum * m], values, dnumbytes);
    if (j >= nkept) return;
    m = npartner[j]++;
    partner[j][m] = tag[i];
    double *mirrored = &valuepartner[j][dnum * m];
    if (pair->nondefault_history_transfer)
      ExaDEM::transfer_history(pair, const_cast<double *>(values), mirrored, atom->type[i],
                               atom->type[j]);
    else
      for (int k = 0; k < dnum; k++) mirrored[k] = -values[k];
  });
  if (newton_pair) {
    commflag = COMM_PERPARTNER;
    ExaDEM::reverse_comm_fix_variable(comm, this);
  }

  maxpartner = 0;
  for (int i = 0; i < nlocal_neigh; i++) maxpartner = MAX(maxpartner, npartner[i]);
  maxexchange = (dnum + 1) * maxpartner + 1;
  update_exchange_size();
  // atoms added since the lists were built (by fixes' pre_exchange) have none
  for (int i = nlocal_neigh; i < atom->nlocal; i++) npartner[i] = 0;
}

/* ----------------------------------------------------------------------
   a new neighbor list: a slot for each partner entry of a listed pair, chained
   per pair, the pool filled in list order (the force loop then reads it in
   order)
------------------------------------------------------------------------- */

void FixExaDEMContactHistory::post_neighbor()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  nlocal_neigh = nlocal;
  nall_neigh = nall;
  if (maxatom < nall) {
    memory->sfree(firstflag);
    memory->sfree(firstvalue);
    maxatom = nall;
    firstflag = (int **) memory->smalloc(maxatom * sizeof(int *), "exadem/history:firstflag");
    firstvalue = (double **) memory->smalloc(maxatom * sizeof(double *), "exadem/history:firstvalue");
  }

  pool.clear();

  const tagint *tag = atom->tag;
  NeighList *list = pair->list;
  size_t npairs = 0;
  for (int ii = 0; ii < list->inum; ii++) npairs += list->numneigh[list->ilist[ii]];
  // (room to spare, so that the arrays follow the pair count without doubling)
  if (pair_flags.capacity() < npairs) pair_flags.reserve(npairs + npairs / 8);
  pair_flags.resize(npairs);
  size_t offset = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    int *flags = firstflag[i] = pair_flags.data() + offset;
    offset += jnum;
    firstvalue[i] = nullptr;    // (values are in the pool)
    const tagint *partners = partner[i];
    const int np = npartner[i];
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
      if (!maybe || np == 0) continue;
      const tagint jtag = tag[j];
      int last = -1;
      for (int m = 0; m < np; m++)
        if (partners[m] == jtag) {
          const int slot = open_slot();
          std::memcpy(slot_values(slot), &valuepartner[i][dnum * m], dnumbytes);
          if (last < 0)
            flags[jj] = slot + 1;
          else
            pool.link(last) = slot;
          last = slot;
        }
    }
  }
}

/* ---------------------------------------------------------------------- */

double FixExaDEMContactHistory::memory_usage()
{
  // (FixNeighHistory's count includes its per-neighbor value pages, unused here)
  double bytes = (double) atom->nmax * (sizeof(int) + sizeof(tagint *) + sizeof(double *));
  bytes += (double) maxatom * (sizeof(int *) + sizeof(double *));
  bytes += ipage_atom[0].size() + dpage_atom[0].size();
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
  if (update->whichflag != 0) pre_exchange();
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
