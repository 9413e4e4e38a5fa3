/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: a ParaView time series (FILE.pvd) of the dumps' snapshot files

   The snapshots of a series already there (a run continued from a restart
   file) are kept, those of later steps replaced; the series is rewritten
   (through a temporary file) after each snapshot, so that it stays valid if
   the run stops. Rank 0 only.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_VTK_SERIES_H
#define LMP_EXADEM_VTK_SERIES_H

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace ExaDEM {

class VtkSeries {
 public:
  // path: FILE.pvd; its snapshots are FILE_STEP.vtp beside it
  explicit VtkSeries(const std::string &path) : series(path), stem(path.substr(0, path.size() - 4))
  {
    std::ifstream in(series);
    for (std::string line; std::getline(in, line);) {
      const size_t at = line.find("<DataSet");
      const size_t us = line.rfind('_');
      if (at == std::string::npos || line.find("file=\"") == std::string::npos ||
          us == std::string::npos)
        continue;
      entries.push_back(line.substr(at));
      steps.push_back(std::atoll(line.c_str() + us + 1));
    }
  }

  std::string snapshot_path(long long step) const { return stem + "_" + std::to_string(step) + ".vtp"; }

  // Snapshot path (snapshot_path(step), written) added at the given time; false if
  // the series could not be written.
  bool add(long long step, double time, const std::string &path)
  {
    while (!steps.empty() && steps.back() >= step) {
      entries.pop_back();
      steps.pop_back();
    }
    const size_t slash = path.rfind('/');
    char line[64];
    snprintf(line, sizeof line, "%.17g", time);
    entries.push_back(std::string("<DataSet timestep=\"") + line + "\" part=\"0\" file=\"" +
                      (slash == std::string::npos ? path : path.substr(slash + 1)) + "\"/>");
    steps.push_back(step);
    const std::string tmp = series + ".tmp";
    FILE *fp = fopen(tmp.c_str(), "w");
    if (!fp) return false;
    fprintf(fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n");
    for (const std::string &e : entries) fprintf(fp, "  %s\n", e.c_str());
    fprintf(fp, "</Collection>\n</VTKFile>\n");
    if (fclose(fp) != 0) return false;
    return rename(tmp.c_str(), series.c_str()) == 0;
  }

 private:
  std::string series, stem;
  std::vector<std::string> entries;    // <DataSet .../> lines
  std::vector<long long> steps;
};

}    // namespace ExaDEM

#endif
