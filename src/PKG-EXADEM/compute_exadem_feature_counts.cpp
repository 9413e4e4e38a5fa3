/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: compute exadem/feature/counts
------------------------------------------------------------------------- */

#include "compute_exadem_feature_counts.h"

#include "pair_exadem_polyhedron.h"

#include "error.h"
#include "force.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeExaDEMFeatureCounts::ComputeExaDEMFeatureCounts(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr)
{
  if (narg != 3)
    error->all(FLERR, "compute {} exadem/feature/counts takes no arguments, got '{}'", id, arg[3]);
  vector_flag = 1;
  size_vector = 6;
  extvector = -1;    // counts are extensive, the deepest overlap (a fraction) is not
  extlist = new int[6]{1, 1, 1, 1, 1, 0};
  vector = new double[6]();
}

ComputeExaDEMFeatureCounts::~ComputeExaDEMFeatureCounts()
{
  delete[] vector;
  delete[] extlist;
}

void ComputeExaDEMFeatureCounts::init()
{
  pair = dynamic_cast<PairExaDEMPolyhedron *>(force->pair_match("^exadem/polyhedron", 0, 0));
  if (!pair)
    error->all(FLERR, "compute {} exadem/feature/counts requires pair_style exadem/polyhedron", id);
}

void ComputeExaDEMFeatureCounts::compute_vector()
{
  invoked_vector = update->ntimestep;
  pair->feature_counts(vector);
}
