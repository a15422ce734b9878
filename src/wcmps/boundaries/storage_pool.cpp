#include "wcmps/boundaries/storage_pool.hpp"

#include <string>

namespace wcmps {

void StoragePool::fill(Particles& ps, long count) {
  for (long i = 0; i < count; ++i) ps.add(Kind::Storage, Vec2::Zero());
}

void StoragePool::beginStep(const Particles& ps, std::size_t activeCount) {
  firstFree_ = activeCount;
  next_ = ps.size();
  if (available_ < 0) {
    available_ = static_cast<long>(ps.size() - activeCount);
    fewest_ = available_;
  }
}

std::size_t StoragePool::take(Particles& ps, Kind kind, const Vec2& position, const Vec2& velocity) {
  while (next_ > firstFree_ && ps.kind[next_ - 1] != Kind::Storage) --next_;
  if (next_ == firstFree_) {
    throw StorageExhausted("the storage pool is exhausted: no particle left to bring in through the inlet (raise storage.particles)");
  }
  const std::size_t i = --next_;
  ps.kind[i] = kind;
  ps.x[i] = position.x();
  ps.y[i] = position.y();
  ps.u[i] = velocity.x();
  ps.v[i] = velocity.y();
  ps.p[i] = 0.0;
  ps.n[i] = 0.0;
  ps.surface[i] = 0;
  ps.apx[i] = 0.0f;  // no pressure acceleration of its own until its first step as fluid
  ps.apy[i] = 0.0f;
  --available_;
  ++taken_;
  fewest_ = std::min(fewest_, available_);
  return i;
}

void StoragePool::release(Particles& ps, std::size_t i) {
  ps.kind[i] = Kind::Storage;
  ps.x[i] = ps.y[i] = kParked;
  ps.u[i] = ps.v[i] = ps.p[i] = ps.n[i] = 0.0;
  ps.surface[i] = 0;
  ++available_;
}

void StoragePool::verify(const Particles& ps) const {
  const auto counted = static_cast<long>(ps.count(Kind::Storage));
  if (available_ >= 0 && counted != available_)
    throw std::logic_error("particle recycling lost count: " + std::to_string(counted) + " storage particles, " +
                           std::to_string(available_) + " expected");
}

}  // namespace wcmps
