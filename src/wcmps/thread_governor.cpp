#include "wcmps/thread_governor.hpp"

#include <algorithm>
#include <fstream>
#include <string>

#include <unistd.h>

namespace wcmps {

namespace {
double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double idleSeconds() {
  std::ifstream stat("/proc/stat");
  std::string cpu;
  double user = 0, nice = 0, system = 0, idle = 0, iowait = 0;
  if (!(stat >> cpu >> user >> nice >> system >> idle >> iowait) || cpu != "cpu") return -1.0;
  const long ticks = sysconf(_SC_CLK_TCK);
  return ticks > 0 ? (idle + iowait) / static_cast<double>(ticks) : -1.0;
}
}  // namespace

GovernorClocks systemClocks() { return {[] { return omp_get_wtime(); }, idleSeconds}; }

ThreadGovernor::ThreadGovernor(int most, bool choose, long window, long period, GovernorClocks clocks)
    : most_(std::max(1, most)),
      current_(most_),
      choose_(choose && most_ > 1),
      window_(std::max(1L, window)),
      period_(period),
      clocks_(std::move(clocks)) {
  if (choose_) start(Phase::OnOne);
}

void ThreadGovernor::start(Phase p) {
  phase_ = p;
  stepsInPhase_ = 0;
  if (p == Phase::OnOne) {
    current_ = 1;
    onOne_.clear();
    onMost_.clear();
    openWindow();
  }
  if (p == Phase::OnMost) current_ = most_;
}

void ThreadGovernor::openWindow() {
  phaseWall_ = clocks_.wall();
  phaseIdle_ = clocks_.idle();
}

void ThreadGovernor::settle(int threads) {
  current_ = threads;
  phase_ = Phase::Steady;
  stepsInPhase_ = 0;
}

void ThreadGovernor::record(double seconds) {
  if (!choose_) return;  // pinned, or one core: nothing to choose
  if (current_ == 1) ++stepsOnOne_;
  ++stepsInPhase_;
  switch (phase_) {
    case Phase::Steady:
      if (stepsInPhase_ >= period_) start(Phase::OnOne);
      break;
    case Phase::OnOne: {
      onOne_.push_back(seconds);
      const double elapsed = clocks_.wall() - phaseWall_;
      if (stepsInPhase_ < window_ || elapsed < kIdleWindowSeconds) break;
      ++checks_;
      const double idle = clocks_.idle();
      lastIdleCores_ = idle >= 0.0 && phaseIdle_ >= 0.0 && elapsed > 0.0 ? (idle - phaseIdle_) / elapsed : -1.0;
      if (lastIdleCores_ >= 0.0 && lastIdleCores_ < kFreeCore)
        settle(1);  // the other cores are busy: more threads would wait for them
      else
        start(Phase::OnMost);
      break;
    }
    case Phase::OnMost:
      onMost_.push_back(seconds);
      if (stepsInPhase_ >= window_) {
        ++probes_;
        lastRatio_ = median(onMost_) / median(onOne_);
        settle(lastRatio_ > 1.0 ? 1 : most_);
      }
      break;
  }
}

}  // namespace wcmps
