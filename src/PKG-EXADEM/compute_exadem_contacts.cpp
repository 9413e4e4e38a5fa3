/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: compute exadem/contacts
------------------------------------------------------------------------- */

#include "compute_exadem_contacts.h"

#include "pair_exadem_sphere.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeExaDEMContacts::ComputeExaDEMContacts(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), nmax(0)
{
  if (narg != 3)
    error->all(FLERR, "compute {} exadem/contacts takes no arguments, got '{}'", id, arg[3]);
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = PairExaDEMSphere::CONTACT_COLUMNS;
}

ComputeExaDEMContacts::~ComputeExaDEMContacts()
{
  memory->destroy(array_local);
}

void ComputeExaDEMContacts::init()
{
  pair = dynamic_cast<PairExaDEMSphere *>(force->pair_match("^exadem/sphere", 0, 0));
  if (!pair)
    error->all(FLERR, "compute {} exadem/contacts requires pair_style exadem/sphere", id);
}

void ComputeExaDEMContacts::compute_local()
{
  invoked_local = update->ntimestep;
  const int n = pair->contacts(groupbit, nullptr);
  if (n > nmax) {
    nmax = n;
    memory->destroy(array_local);
    memory->create(array_local, nmax, size_local_cols, "exadem/contacts:array_local");
  }
  size_local_rows = pair->contacts(groupbit, array_local);
}

double ComputeExaDEMContacts::memory_usage()
{
  return (double) nmax * size_local_cols * sizeof(double);
}
