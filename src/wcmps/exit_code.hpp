// The driver's exit codes, in one place: app/main.cpp returns them, run.cpp maps a
// run's status to them, and study/mps_run.py's MPS_RC names them (tests/study/test_units
// reads this file and holds that table to it). README, "The driver", explains each.
#pragma once

namespace wcmps {

enum class ExitCode : int {
  Ok = 0,
  InternalError = 1,
  BadInput = 2,       // file, key and line named, nothing written; or the storage pool ran out
  Unstable = 3,       // step, time and particle named, the last good state kept
  OutputFailure = 4,  // a write failed
  Interrupted = 130,  // SIGINT/SIGTERM: the current state written
};

[[nodiscard]] constexpr int code(ExitCode e) noexcept { return static_cast<int>(e); }

}  // namespace wcmps
