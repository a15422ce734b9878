// The whole comparison, input to outputs: read the lines file, open whichever
// methods were given, sample every line at every output time in the window,
// write CSVs and metrics. Everything that can fail on bad input fails before the
// first file is written.
#pragma once

#include <filesystem>
#include <optional>

namespace mpsvof {

struct ComparisonOptions {
  std::filesystem::path lines;
  std::optional<std::filesystem::path> mps;  // run folder or particles.pvd
  std::optional<std::filesystem::path> vof;  // interFoam case folder
  std::filesystem::path out;
  std::optional<double> start, end;          // override the lines file's [window]
  std::optional<double> spacing;             // Δl [m]
  std::optional<double> kernelRadius;        // r_e / Δl
};

struct ComparisonReport {
  std::size_t results = 0;
  std::size_t mpsTimes = 0, vofTimes = 0;
  std::optional<double> spacing;
};

// Throws InputError for bad input.
ComparisonReport runComparison(const ComparisonOptions& options);

}  // namespace mpsvof
