// Checkpoint files: a complete restart state (every particle array, the storage
// pool, the step counter and time, the step control, the open boundaries' books,
// the output schedule), tagged with the case's hash and the format version.
// Written atomically (temporary name, fsync, rename); the newest complete file in
// a directory is the one a restart takes.
#pragma once

#include "wcmps/io/output_schedule.hpp"
#include "wcmps/solver.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace wcmps {

// 2: the flow's largest speed joined the step state; 3: the particles' pressure acceleration
inline constexpr std::uint32_t kCheckpointVersion = 3;

struct Checkpoint {
  std::uint64_t caseHash = 0;
  SolverState solver;
  OutputSchedule schedule;
};

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// checkpoint_<steps>.bin in dir; returns the path.
std::filesystem::path writeCheckpoint(const std::filesystem::path& dir, const Checkpoint& c);
// Throws CheckpointError naming the file for a truncated, foreign or other-version file.
[[nodiscard]] Checkpoint readCheckpoint(const std::filesystem::path& file);
// The newest checkpoint in dir that reads back whole; CheckpointError if none.
[[nodiscard]] std::pair<std::filesystem::path, Checkpoint> newestCheckpoint(const std::filesystem::path& dir);
// Removes all but the newest `keep` checkpoints in dir.
void pruneCheckpoints(const std::filesystem::path& dir, std::size_t keep);

// The hash of a case that a checkpoint must match: the resolved case file with
// the keys a restart may change (end time, checkpoint interval) left out.
[[nodiscard]] std::uint64_t caseHash(const CaseConfig& config);

}  // namespace wcmps
