// What a run ended with (runCase() in run.hpp): here, below run.hpp, so that
// summary.json's writer (io/run_summary.hpp) takes it without the run loop.
#pragma once

#include "wcmps/solver.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace wcmps {

enum class RunStatus { Ok, Unstable, StorageExhausted, Interrupted };

struct RunResult {
  RunStatus status = RunStatus::Ok;
  std::filesystem::path outDir;
  long steps = 0;
  double endTime = 0.0;
  double wallSeconds = 0.0;
  double particleStepsPerSecond = 0.0;
  std::optional<Instability> instability;
  std::string failure;  // StorageExhausted: the message
};

}  // namespace wcmps
