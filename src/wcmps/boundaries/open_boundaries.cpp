#include "wcmps/boundaries/open_boundaries.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps {

OpenBoundaries::OpenBoundaries(const InletSpec& inlet, const OutletSpec& outlet, double spacing, double density,
                               double gravity, long storageParticles)
    : spacing_(spacing), storageParticles_(storageParticles) {
  if (inlet.type != InletType::None) inflow_ = Inflow::make(inlet, spacing, density, gravity);
  if (outlet.type != OutletType::None) outflow_.emplace(outlet, spacing);
  history_.push_back({0.0, 0, 0});
}

void OpenBoundaries::addInitialParticles(Particles& ps) const {
  if (inflow_) inflow_->addInitialParticles(ps);
  StoragePool::fill(ps, storageParticles_);
}

bool OpenBoundaries::apply(Particles& ps, std::size_t activeCount, double dt, double time) {
  if (!active()) return false;
  const long before = pool_.taken();
  pool_.beginStep(ps, activeCount);
  if (outflow_) outflowTotal_ += outflow_->apply(ps, activeCount, pool_);
  if (inflow_) inflowTotal_ += inflow_->apply(ps, pool_, dt, time);
  history_.push_back({time, inflowTotal_, outflowTotal_});
  if (history_.size() % 64 == 0) pool_.verify(ps);
  return pool_.taken() != before;
}

double OpenBoundaries::rate(double t0, double t1, bool in) const {
  if (!(t1 > t0) || history_.size() < 2) return 0.0;
  auto at = [&](double t) {
    const auto it = std::lower_bound(history_.begin(), history_.end(), t, [](const Sample& s, double v) { return s.time < v; });
    const Sample& s = it == history_.end() ? history_.back() : *it;
    return std::pair{s.time, in ? s.in : s.out};
  };
  const auto [ta, ca] = at(t0);
  const auto [tb, cb] = at(t1);
  if (!(tb > ta)) return 0.0;
  return static_cast<double>(cb - ca) * spacing_ * spacing_ / (tb - ta);
}

OpenBoundaries::State OpenBoundaries::state() const {
  State s;
  if (inflow_) s.inflow = inflow_->state();
  s.available = pool_.available();
  s.fewest = pool_.fewest();
  s.inflowTotal = inflowTotal_;
  s.outflowTotal = outflowTotal_;
  s.history = history_;
  return s;
}

void OpenBoundaries::restore(const State& s) {
  if (inflow_) inflow_->restore(s.inflow);
  pool_.restore(s.available, s.fewest);
  inflowTotal_ = s.inflowTotal;
  outflowTotal_ = s.outflowTotal;
  history_ = s.history;
}

double OpenBoundaries::dischargeIn(double t0, double t1) const { return rate(t0, t1, true); }
double OpenBoundaries::dischargeOut(double t0, double t1) const { return rate(t0, t1, false); }

}  // namespace wcmps
