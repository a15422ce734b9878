// Writing the results: <out>/lines/<line>_<quantity>.csv, one row per point, and
// <out>/metrics.json (toml++'s json_formatter: a JSON library that writes numbers
// as numbers). Every file goes to a temporary name first and is renamed into
// place, so an interrupted run never leaves a half-written file behind.
#pragma once

#include "line_task.hpp"
#include "metrics.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mpsvof {

struct MethodSummary {
  bool present = false;
  std::string source;
  std::vector<double> times;
};

struct RunSummary {
  std::string scene;
  std::filesystem::path linesFile;
  double start = 0.0, end = 0.0;
  MethodSummary mps, vof;
  std::optional<double> spacing;
  std::string spacingSource;
  double reOverSpacing = 0.0;
  double n0 = 0.0;
};

// Writes `text` to `path` through a temporary file in the same folder.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

[[nodiscard]] std::string csvFileName(const LineResult& r);  // "lines/<line>_<quantity>.csv"
[[nodiscard]] std::string resultCsv(const LineResult& r);
[[nodiscard]] std::string metricsJson(const RunSummary& run, const std::vector<LineResult>& results);

// All of the above into `out`.
void writeOutputs(const std::filesystem::path& out, const RunSummary& run, const std::vector<LineResult>& results);

}  // namespace mpsvof
