#include "wcmps/thread_governor.hpp"

#include <algorithm>

namespace wcmps {

namespace {
double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}
}  // namespace

ThreadGovernor::ThreadGovernor(int most, bool choose, long warmup, long window, long period)
    : most_(std::max(1, most)),
      current_(most_),
      choose_(choose && most_ > 1),
      warmup_(warmup),
      window_(std::max(1L, window)),
      period_(period) {}

void ThreadGovernor::start(Phase p) {
  phase_ = p;
  stepsInPhase_ = 0;
  if (p == Phase::OnMost) current_ = most_;
  if (p == Phase::OnOne) current_ = 1;
}

void ThreadGovernor::record(double seconds) {
  if (!choose_) return;  // pinned, or one core: nothing to choose
  if (current_ == 1) ++stepsOnOne_;
  ++stepsInPhase_;
  switch (phase_) {
    case Phase::Steady:
      ++stepsSinceProbe_;
      if (stepsSinceProbe_ >= (probes_ == 0 ? warmup_ : period_)) {
        onMost_.clear();
        onOne_.clear();
        start(Phase::OnMost);
      }
      break;
    case Phase::OnMost:
      onMost_.push_back(seconds);
      if (stepsInPhase_ >= window_) start(Phase::OnOne);
      break;
    case Phase::OnOne:
      onOne_.push_back(seconds);
      if (stepsInPhase_ >= window_) {
        ++probes_;
        lastRatio_ = median(onMost_) / median(onOne_);
        phase_ = Phase::Steady;
        stepsSinceProbe_ = 0;
        current_ = lastRatio_ > 1.0 ? 1 : most_;
      }
      break;
  }
}

}  // namespace wcmps
