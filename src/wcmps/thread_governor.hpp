// The thread count of a run that was not given one (`wcmps run` without --threads): the
// run times itself and steps on the faster of all cores and one thread.
// Why: every sweep ends at a barrier, so a step on two threads takes as long as its slower
// thread; with another process on the second core that thread is descheduled for whole
// time slices and a run on two threads is slower than on one (bench/README: 0.61 x with one
// busy process beside it, 0.10 x under heavier load). The results do not depend on the
// count (every parallel loop writes per particle; the reductions are max and min), so the
// run may switch at any step.
// Every `period` steps (and first after `warmup` steps) it probes: `window` steps on all
// the threads, `window` on one, and keeps the count whose median step was shorter until
// the next probe.
#pragma once

#include <omp.h>

#include <vector>

namespace wcmps {

class ThreadGovernor {
 public:
  // most: the count to run with when the machine is free (OpenMP's default, or --threads);
  // choose false (--threads given): always most.
  ThreadGovernor(int most, bool choose, long warmup = 10, long window = 15, long period = 1500);

  // The thread count for the next step.
  [[nodiscard]] int threads() const noexcept { return current_; }
  // After each step: its wall seconds. Advances the probe; may change threads().
  void record(double seconds);
  // One step of the run's loop: step() on threads(), timed and recorded; returns step()'s
  // result. A step that throws is not recorded.
  template <class Step>
  auto timed(Step&& step) {
    if (current_ != omp_get_max_threads()) omp_set_num_threads(current_);
    const double start = omp_get_wtime();
    auto result = step();
    record(omp_get_wtime() - start);
    return result;
  }

  // Whether it chooses at all (false: pinned by --threads, or one core).
  [[nodiscard]] bool chooses() const noexcept { return choose_; }
  [[nodiscard]] long probes() const noexcept { return probes_; }
  [[nodiscard]] long stepsOnOne() const noexcept { return stepsOnOne_; }
  // The last probe's median step on all threads over that on one (> 1: one was faster).
  [[nodiscard]] double lastRatio() const noexcept { return lastRatio_; }

 private:
  enum class Phase { Steady, OnMost, OnOne };
  void start(Phase p);

  int most_, current_;
  bool choose_;
  long warmup_, window_, period_;
  Phase phase_ = Phase::Steady;
  long stepsInPhase_ = 0, stepsSinceProbe_ = 0, probes_ = 0, stepsOnOne_ = 0;
  std::vector<double> onMost_, onOne_;
  double lastRatio_ = 0.0;
};

}  // namespace wcmps
