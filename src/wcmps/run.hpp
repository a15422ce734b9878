// A whole run of a case: particles laid out, the solver stepped to the end time,
// output every interval, probes, summary.json (io/run_summary.hpp), and the run's status, which the driver
// reports as an exit code (exit_code.hpp).
#pragma once

#include "wcmps/case/case.hpp"
#include "wcmps/exit_code.hpp"
#include "wcmps/io/run_result.hpp"
#include "wcmps/solver.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace wcmps {

struct RunOptions {
  std::filesystem::path outDir;  // empty: runs/<case name>
  int threads = 0;               // 0: OpenMP default
  bool progress = false;         // a progress line on stderr
  std::filesystem::path restartFrom;  // continue from the newest checkpoint here
  std::optional<double> checkpointInterval;  // overrides time.checkpoint_interval
};

[[nodiscard]] ExitCode exitCode(RunStatus s) noexcept;

RunResult runCase(const CaseConfig& config, const RunOptions& options);

// Set by SIGINT/SIGTERM; the run loop stops at the end of the step in progress.
void requestStop() noexcept;

}  // namespace wcmps
