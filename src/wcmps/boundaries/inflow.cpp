#include "wcmps/boundaries/inflow.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps {

std::unique_ptr<Inflow> Inflow::make(const InletSpec& spec, double spacing, double density, double gravity) {
  if (spec.type == InletType::Buffer) return std::make_unique<BufferInflow>(spec, spacing, density, gravity);
  return std::make_unique<FixedInflow>(spec, spacing, density, gravity);
}

Inflow::Inflow(const InletSpec& spec, double spacing, double density, double gravity)
    : spec_(spec), spacing_(spacing), density_(density), gravity_(gravity), depth_(spec.depth),
      ramp_(spec.rampTime > 0.0 ? 0.0 : 1.0) {
  rows_ = std::max(1, static_cast<int>(std::floor(spec.depth / spacing + 1e-9)));
  maxRows_ = spec.mode == InletMode::Discharge ? 3 * rows_ + 2 : rows_;
  travelled_.assign(static_cast<std::size_t>(maxRows_) + 1, 0.0);
}

double Inflow::rowVelocity(int row) const {
  const double rows = rows_;
  const double discharge = spec_.mode == InletMode::Discharge ? spec_.discharge : spec_.velocity * rows * spacing_;
  if (spec_.profile == InletProfile::Uniform) return ramp_ * discharge / (rows * spacing_);
  // Power law u_k = A (k/N)^(1/m), scaled so that sum_k u_k dl = q.
  double sum = 0.0;
  for (int k = 1; k <= rows_; ++k) sum += std::pow(k / rows, 1.0 / spec_.powerExponent);
  return ramp_ * discharge / (sum * spacing_) * std::pow(row / rows, 1.0 / spec_.powerExponent);
}

int Inflow::rowOf(double y) const noexcept {
  return static_cast<int>(std::lround((y - spec_.bed) / spacing_ + spec_.rowShift));
}

long Inflow::apply(Particles& ps, StoragePool& pool, double dt, double time) {
  ramp_ = spec_.rampTime > 0.0 ? std::min(1.0, time / spec_.rampTime) : 1.0;
  long entered = advance(ps, pool, dt);
  // The row clock, eq. (24): a new particle each time a row's newest has travelled dl.
  const double insertX = insertionEdge() + spec_.rowShift * spacing_;  // the first column's centre
  for (int k = 1; k <= maxRows_; ++k) {
    double& s = travelled_[static_cast<std::size_t>(k)];
    if (k > rows_) {
      s = 0.0;
      continue;
    }
    const double u = rowVelocity(k);
    s += u * dt;
    while (s >= spacing_) {
      if (holdBack(k, s)) {
        ++heldBack_;
        break;
      }
      s -= spacing_;
      entered += insert(ps, pool, k, Vec2(insertX + s, rowY(k)), Vec2(u, 0.0));
    }
  }
  return entered;
}

// --- buffer ---------------------------------------------------------------------------

double BufferInflow::bufferPressure(int row) const noexcept {
  // The top row is the free surface (p = 0), as eq. (22) makes it for the fluid;
  // below it p = rho g (surface - y) with the surface half a spacing above the top row.
  if (row >= rows_) return 0.0;
  return density_ * gravity_ * (rows_ + 0.5 - row) * spacing_;
}

void BufferInflow::addInitialParticles(Particles& ps) const {
  for (int k = 1; k <= rows_; ++k) {
    const Vec2 velocity(rowVelocity(k), 0.0);
    for (int j = 1; j <= spec_.layers; ++j) {
      ps.add(Kind::InflowBuffer, Vec2(spec_.x - (j - spec_.rowShift) * spacing_, rowY(k)), velocity);
      ps.p.back() = bufferPressure(k);
    }
  }
}

void BufferInflow::updateDepth(const Particles& ps, double dt) {
  const double top = ps.topFluidY(spec_.x + spec_.depthGaugeOffset, spacing_);
  if (!std::isfinite(top)) return;  // nothing there yet
  // The surface is half a spacing above the top particle; its row k has its top at
  // bed + (k + 1/2 - rowShift) dl.
  const double measured = std::max(spacing_, top - spec_.bed + spec_.rowShift * spacing_);
  depth_ += std::min(1.0, dt / spec_.depthRelaxation) * (measured - depth_);
  rows_ = std::clamp(static_cast<int>(std::lround(depth_ / spacing_)), 1, maxRows_);
}

long BufferInflow::advance(Particles& ps, StoragePool& pool, double dt) {
  if (spec_.mode == InletMode::Discharge) updateDepth(ps, dt);
  const double edge = insertionEdge();
  long entered = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] == Kind::Fluid && ps.x[i] < spec_.x - 0.5 * spacing_ &&
        (ps.x[i] < edge || ps.y[i] < rowY(rows_) + 0.5 * spacing_)) {
      // Water that flows back into the buffer's rows, or out past its outer edge,
      // leaves through the inlet (negative inflow): the buffer alone is inflow there,
      // and a new buffer particle must never land on a fluid one.
      pool.release(ps, i);
      --entered;
      continue;
    }
    if (ps.kind[i] != Kind::InflowBuffer) continue;
    const int row = rowOf(ps.y[i]);
    if (row > rows_) {  // the level fell: the row above it is no longer inflow
      pool.release(ps, i);
      continue;
    }
    ps.u[i] = rowVelocity(row);
    ps.v[i] = 0.0;
    ps.x[i] += dt * ps.u[i];
    ps.p[i] = bufferPressure(row);
    if (ps.x[i] >= spec_.x) {
      ps.kind[i] = Kind::Fluid;  // left the buffer's inner edge
      ++entered;
    }
  }
  return entered;
}

long BufferInflow::insert(Particles& ps, StoragePool& pool, int row, const Vec2& position, const Vec2& velocity) {
  const std::size_t i = pool.take(ps, Kind::InflowBuffer, position, velocity);
  ps.p[i] = bufferPressure(row);
  return 0;  // fluid only once it crosses x_in
}

// --- fixed ----------------------------------------------------------------------------

void FixedInflow::addInitialParticles(Particles& ps) const {
  for (int k = 1; k <= rows_; ++k) {
    const Vec2 velocity(rowVelocity(k), 0.0);
    for (int j = 1; j <= spec_.layers; ++j)
      ps.add(Kind::InflowFixed, Vec2(spec_.x - (j - spec_.rowShift) * spacing_, rowY(k)), velocity);
  }
}

void FixedInflow::measureRowGaps(const Particles& ps) {
  // Distance from each row's insertion point (x_in, y_k) to the nearest fluid
  // particle of any row: a neighbour drifting in from the row above counts too.
  rowGap_.assign(travelled_.size(), INFINITY);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != Kind::Fluid) continue;
    const double dx = ps.x[i] - (spec_.x + spec_.rowShift * spacing_);
    if (dx < -2.0 * spacing_ || dx > 2.0 * spacing_) continue;
    const int row = rowOf(ps.y[i]);
    for (int k = std::max(1, row - 2); k <= std::min(maxRows_, row + 2); ++k) {
      double& g = rowGap_[static_cast<std::size_t>(k)];
      g = std::min(g, std::hypot(dx, ps.y[i] - rowY(k)));
    }
  }
}

long FixedInflow::advance(Particles& ps, StoragePool& /*pool*/, double /*dt*/) {
  measureRowGaps(ps);
  return 0;
}

bool FixedInflow::holdBack(int row, double s) const noexcept {
  // A particle due on the clock (24) is held back while the fluid is still closer than
  // min_gap to the insertion point: placed on top of it, the stiff EOS (gamma = 7) would
  // blow the inlet apart. The delay is carried in s, so the inflow catches up once the
  // gap opens.
  return rowGap_[static_cast<std::size_t>(row)] < spec_.minGap * spacing_ + (s - spacing_);
}

long FixedInflow::insert(Particles& ps, StoragePool& pool, int row, const Vec2& position, const Vec2& velocity) {
  rowGap_[static_cast<std::size_t>(row)] = 0.0;
  pool.take(ps, Kind::Fluid, position, velocity);
  return 1;
}

}  // namespace wcmps
