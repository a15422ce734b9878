// summary.json of a run (README "Output"): status, particle counts, steps, wall and CPU
// seconds, the solver's phase times and density errors, the open boundaries' discharges
// and, for an unstable run, where it failed. Written atomically at the end of a run.
#pragma once

#include "wcmps/case/case.hpp"
#include "wcmps/io/run_result.hpp"
#include "wcmps/solver.hpp"

#include <filesystem>

namespace wcmps {

void writeRunSummary(const std::filesystem::path& dir, const CaseConfig& config, const Solver& solver,
                     const RunResult& result, double cpuSeconds, int threads);

}  // namespace wcmps
