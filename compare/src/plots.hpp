// PNG plots are matplotlib's job: plot_compare.py reads <out>/metrics.json and
// the CSVs it lists. Run as a child process (no shell, so no quoting trouble).
#pragma once

#include <filesystem>
#include <string>

namespace mpsvof {

// Returns the script's exit status (127 when the interpreter cannot be started).
int runPlotScript(const std::filesystem::path& python, const std::filesystem::path& script,
                  const std::filesystem::path& out);

}  // namespace mpsvof
