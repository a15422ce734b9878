// probes.csv: time, then NAME.p, NAME.ux, NAME.uy for each probe of the case, the
// values kernel-interpolated (interpolation.hpp). Empty cells where no fluid is near.
#pragma once

#include "wcmps/case.hpp"
#include "wcmps/interpolation.hpp"

#include <filesystem>
#include <fstream>
#include <vector>

namespace wcmps {

class ProbeWriter {
 public:
  ProbeWriter(const std::filesystem::path& file, const std::vector<Probe>& probes);
  void write(double time, const Particles& ps, const NeighbourGrid& grid, double re);
  void flush();

 private:
  std::filesystem::path file_;
  std::vector<Probe> probes_;
  std::ofstream out_;
};

}  // namespace wcmps
