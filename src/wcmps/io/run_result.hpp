// What a run ended with (runCase() in run.hpp): here, below run.hpp, so that
// summary.json's writer (io/run_summary.hpp) takes it without the run loop.
#pragma once

#include "wcmps/solver.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace wcmps {

enum class RunStatus { Ok, Unstable, StorageExhausted, Interrupted };

// How a run used its threads: pinned by --threads, or chosen while it ran
// (thread_governor.hpp).
struct ThreadUse {
  bool chosen = false;     // no --threads: the governor chose
  int last = 0;            // the count of the last step
  long probes = 0;         // how often it timed all threads against one
  long stepsOnOne = 0;     // steps it ran on one thread
  double lastRatio = 0.0;  // the last probe's median step, all threads over one
  long checks = 0;         // how often it looked: probes, and the checks that found no free core
  double idleCores = -1.0; // the machine's idle cores beside the run at the last check (< 0: unknown)
};

struct RunResult {
  RunStatus status = RunStatus::Ok;
  std::filesystem::path outDir;
  long steps = 0;
  double endTime = 0.0;
  double wallSeconds = 0.0;
  double particleStepsPerSecond = 0.0;
  std::optional<Instability> instability;
  std::string failure;  // StorageExhausted: the message
  ThreadUse threadUse;
};

}  // namespace wcmps
