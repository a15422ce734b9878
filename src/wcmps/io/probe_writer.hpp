// probes.csv: time, then NAME.p, NAME.ux, NAME.uy for each probe of the case, the
// values kernel-interpolated (interpolation.hpp), then NAME.eta for each gauge (the
// free-surface elevation: the top fluid particle within dl of the station, plus
// dl/2). Empty cells where no fluid is near.
#pragma once

#include "wcmps/case/case.hpp"
#include "wcmps/interpolation.hpp"

#include <filesystem>
#include <fstream>
#include <vector>

namespace wcmps {

// Free-surface elevation at station x (NaN when dry): top fluid particle within dl, + dl/2.
[[nodiscard]] double surfaceElevation(const Particles& ps, double x, double spacing);

class ProbeWriter {
 public:
  // resumeAfter >= 0: keep the rows of an existing file up to that time and append.
  ProbeWriter(const std::filesystem::path& file, const std::vector<Probe>& probes, const std::vector<Gauge>& gauges,
              double spacing, double resumeAfter = -1.0);
  void write(double time, const Particles& ps, const NeighbourGrid& grid, double re);
  void flush();

 private:
  std::filesystem::path file_;
  std::vector<Probe> probes_;
  std::vector<Gauge> gauges_;
  double spacing_;
  std::ofstream out_;
};

}  // namespace wcmps
