/* ----------------------------------------------------------------------
   PKG-EXADEM: fix EXADEM/HISTORY
------------------------------------------------------------------------- */

#include "fix_exadem_contact_history.h"

#include "comm.h"
#include "update.h"

using namespace LAMMPS_NS;

FixExaDEMContactHistory::FixExaDEMContactHistory(LAMMPS *lmp, int narg, char **arg) :
    FixNeighHistory(lmp, narg, arg)
{
}

void FixExaDEMContactHistory::pre_exchange()
{
  FixNeighHistory::pre_exchange();
  update_exchange_size();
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
