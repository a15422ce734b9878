// The progress line of `wcmps run --progress` on stderr: simulated time, dt, steps per
// second and the time left, redrawn at most twice a second; nothing when stderr is not a
// terminal.
#pragma once

#include "wcmps/solver.hpp"

namespace wcmps {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);
  void update(const Solver& s, double endTime, double wall);
  void finish();

 private:
  bool enabled_;
  double last_ = -1.0;
};

}  // namespace wcmps
