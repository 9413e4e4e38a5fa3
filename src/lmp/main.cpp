/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The lmp executable of this build: LAMMPS's driver, with every error made
   visible when the output goes to files (a batch queue).

   LAMMPS (with exceptions) ends a run stopped on one rank by MPI_Abort,
   which drops what the screen and log buffers hold, and a rank other than 0
   has neither: the message of an error found by one rank reached no file.
   Here the buffers are flushed first, and ranks without a screen write the
   message to stderr. Other exceptions (an allocation that failed) are
   reported the same way instead of ending in std::terminate.
------------------------------------------------------------------------- */

#include "accelerator_kokkos.h"
#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "lmppython.h"

#include "exadem_checks.h"

#include <cstdio>
#include <exception>
#include <mpi.h>
#include <string>

using namespace LAMMPS_NS;

static LAMMPS *instance = nullptr;

// Writes what the buffers hold, then the message on stderr where no screen shows
// it (error->one wrote it to the screen and log of this rank, if it has them).
static void report(const std::string &message, bool logged)
{
  FILE *screen = instance ? instance->screen : nullptr;
  if (screen) fflush(screen);
  if (instance && instance->logfile) {
    if (!logged) fputs(message.c_str(), instance->logfile);
    fflush(instance->logfile);
  }
  if ((!logged || !screen) && !ExaDEM::error_one_on_stderr()) fputs(message.c_str(), stderr);
  fflush(stdout);
  fflush(stderr);
}

[[noreturn]] static void abort_run()
{
  KokkosLMP::finalize();
  Python::finalize();
  MPI_Abort(MPI_COMM_WORLD, 1);
  exit(1);
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  try {
    instance = new LAMMPS(argc, argv, MPI_COMM_WORLD);
    instance->input->file();
    delete instance;
    instance = nullptr;
  } catch (LAMMPSAbortException &ae) {
    report(ae.what(), true);
    abort_run();
  } catch (LAMMPSException &) {
    // error->all: rank 0 has written the message to its screen and log. Flushed
    // before the barrier: past it, a rank that exits first with status 1 makes
    // mpirun end the others, which would drop what their buffers still hold.
    report("", true);
    KokkosLMP::finalize();
    Python::finalize();
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Finalize();
    exit(1);
  } catch (std::bad_alloc &) {
    report(fmt::format("ERROR on proc {}: out of memory (an allocation failed)\n", me), false);
    abort_run();
  } catch (std::exception &e) {
    report(fmt::format("ERROR on proc {}: {}\n", me, e.what()), false);
    abort_run();
  }
  KokkosLMP::finalize();
  Python::finalize();
  MPI_Finalize();
  return 0;
}
