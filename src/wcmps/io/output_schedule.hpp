// When a run writes next: particle frames, probe rows and checkpoints, and the frames
// written so far (the .pvd series). Part of a checkpoint, so a restarted run writes
// the same files at the same times as an uninterrupted one.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace wcmps {

struct OutputSchedule {
  double nextOutput = 0.0, nextProbe = 0.0, nextCheckpoint = 0.0;
  std::vector<std::pair<double, std::string>> series;  // the .pvd entries so far
};

}  // namespace wcmps
