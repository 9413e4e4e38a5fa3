/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: command exadem/orient
------------------------------------------------------------------------- */

#include "exadem_orient_command.h"

#include "atom_vec_polyhedron.h"
#include "exadem_checks.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "random_park.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

void ExaDEMOrientCommand::command(int narg, char **arg)
{
  if (!domain->box_exist) error->all(FLERR, "exadem/orient: no atoms yet (define the box first)");
  auto *avec = polyhedron_atoms(atom);
  if (!avec) error->all(FLERR, "exadem/orient: requires atom_style polyhedron, not {}", atom->atom_style);
  if (narg < 2) error->all(FLERR, "exadem/orient: expected GROUP (random SEED | quat W X Y Z)");
  const int igroup = group->find(arg[0]);
  if (igroup < 0) error->all(FLERR, "exadem/orient: no group '{}'", arg[0]);
  const int groupbit = group->bitmask[igroup];
  double **quat = avec->quat;

  if (strcmp(arg[1], "random") == 0) {
    if (narg != 3) error->all(FLERR, "exadem/orient: 'random' expects a seed");
    const int seed = (int) ExaDEM::whole_number(lmp, "exadem/orient", "random SEED", arg[2]);
    if (seed <= 0) error->all(FLERR, "exadem/orient: the seed must be > 0, got {}", arg[2]);
    // uniform on the rotations (Shoemake 1992), the same for an atom whatever
    // the number of ranks: the generator is reset from the seed and the position
    RanPark random(lmp, seed);
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(atom->mask[i] & groupbit)) continue;
      random.reset(seed, atom->x[i]);
      const double u1 = random.uniform(), u2 = random.uniform(), u3 = random.uniform();
      ExaDEM::uniform_rotation(u1, u2, u3, quat[i]);
    }
  } else if (strcmp(arg[1], "quat") == 0) {
    if (narg != 6) error->all(FLERR, "exadem/orient: 'quat' expects W X Y Z");
    double q[4], big = 0.0;
    for (int k = 0; k < 4; k++) {
      q[k] = ExaDEM::finite_number(lmp, "exadem/orient", "quat", arg[2 + k]);
      big = std::max(big, std::fabs(q[k]));
    }
    if (!(big > 0.0)) error->all(FLERR, "exadem/orient: the quaternion is zero");
    // (divided by the largest component first: the squares can neither overflow nor underflow)
    for (double &c : q) c /= big;
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & groupbit)
        for (int k = 0; k < 4; k++) quat[i][k] = q[k] / len;
  } else {
    error->all(FLERR, "exadem/orient: unknown keyword '{}'; expected random or quat", arg[1]);
  }
}
