// The thread count of a run that was not given one (`wcmps run` without --threads): the
// run watches the machine and times itself, and steps on the faster of all cores and one
// thread.
// Why: every sweep ends at a barrier, so a step on two threads takes as long as its slower
// thread; with another process on the second core that thread is descheduled for whole
// time slices and a run on two threads is slower than on one (bench/README: 0.56 x with one
// busy process beside it, 0.10 x under heavier load). The results do not depend on the
// count (every parallel loop writes per particle or in fixed blocks; the reductions are max
// and min), so the run may switch at any step.
// It starts on one thread, and first then and every `period` steps after it checks:
// `window` steps on one thread (at least kIdleWindowSeconds long), over which it reads how
// idle the machine's other cores were; where less than half a core was free it stays on
// one without trying more (trying costs: those steps run at the slow count), else it runs
// `window` steps on all threads and keeps the count whose median step was shorter until the
// next check.
#pragma once

#include <omp.h>

#include <functional>
#include <vector>

namespace wcmps {

// The clocks the governor reads: wall seconds, and the seconds all the machine's CPUs
// together have been idle (negative where that cannot be read: then only timing decides).
struct GovernorClocks {
  std::function<double()> wall;
  std::function<double()> idle;
};
// omp_get_wtime, and idle + iowait of /proc/stat's cpu line.
[[nodiscard]] GovernorClocks systemClocks();

class ThreadGovernor {
 public:
  // The shortest stretch over which the idle time is read (/proc/stat counts in 10 ms ticks).
  static constexpr double kIdleWindowSeconds = 0.1;
  // Less idle than this, in cores, beside the run on one thread: no core to gain.
  static constexpr double kFreeCore = 0.5;

  // most: the count to run with when the machine is free (OpenMP's default, or --threads);
  // choose false (--threads given): always most.
  ThreadGovernor(int most, bool choose, long window = 15, long period = 1500, GovernorClocks clocks = systemClocks());

  // The thread count for the next step.
  [[nodiscard]] int threads() const noexcept { return current_; }
  // After each step: its wall seconds. Advances the check; may change threads().
  void record(double seconds);
  // One step of the run's loop: step() on threads(), timed and recorded; returns step()'s
  // result. A step that throws is not recorded.
  template <class Step>
  auto timed(Step&& step) {
    if (current_ != omp_get_max_threads()) omp_set_num_threads(current_);
    // The window on one thread opens with its first step, not before (a run's set-up, or a
    // benchmark's warm-up on all threads, would count as the machine's).
    if (phase_ == Phase::OnOne && stepsInPhase_ == 0) openWindow();
    const double start = omp_get_wtime();
    auto result = step();
    record(omp_get_wtime() - start);
    return result;
  }

  // Whether it chooses at all (false: pinned by --threads, or one core).
  [[nodiscard]] bool chooses() const noexcept { return choose_; }
  // Checks made, and of them the probes: those that timed all threads against one (the
  // others found no free core).
  [[nodiscard]] long checks() const noexcept { return checks_; }
  [[nodiscard]] long probes() const noexcept { return probes_; }
  [[nodiscard]] long stepsOnOne() const noexcept { return stepsOnOne_; }
  // The last probe's median step on all threads over that on one (> 1: one was faster).
  [[nodiscard]] double lastRatio() const noexcept { return lastRatio_; }
  // The idle cores beside the run at the last check (negative: not known).
  [[nodiscard]] double lastIdleCores() const noexcept { return lastIdleCores_; }

 private:
  enum class Phase { Steady, OnOne, OnMost };
  void start(Phase p);
  void openWindow();
  void settle(int threads);

  int most_, current_;
  bool choose_;
  long window_, period_;
  GovernorClocks clocks_;
  Phase phase_ = Phase::Steady;
  long stepsInPhase_ = 0, checks_ = 0, probes_ = 0, stepsOnOne_ = 0;
  double phaseWall_ = 0.0, phaseIdle_ = 0.0;  // the clocks when the window on one began
  std::vector<double> onMost_, onOne_;
  double lastRatio_ = 0.0, lastIdleCores_ = -1.0;
};

}  // namespace wcmps
