// The storage pool of particle recycling (Shibata & Koshizuka 2004; method §4): a
// fixed set of particles of kind Storage with no physical values. Outflow returns
// particles to it, inflow takes them from it, so the arrays never grow and inflow
// and outflow counts need not match.
//
// The neighbour grid sorts storage particles to the end of the arrays whenever it
// sorts, and the solver sorts at the start of every step after one that took a
// particle (taken()), so the free slots of a step are [activeCount, size). A returned
// particle stays where it is until the next sort, parked far outside every domain:
// neighbour lists kept from before (Solver::updateNeighbours) still name it, and it
// must lie beyond every radius.
#pragma once

#include "wcmps/particles.hpp"

#include <stdexcept>

namespace wcmps {

class StorageExhausted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StoragePool {
 public:
  // Adds `count` storage particles to the set.
  static void fill(Particles& ps, long count);

  // Called after the sort: the free slots are the tail of the arrays.
  void beginStep(const Particles& ps, std::size_t activeCount);
  // A storage slot turned into `kind` at `position`; throws StorageExhausted.
  std::size_t take(Particles& ps, Kind kind, const Vec2& position, const Vec2& velocity);
  // Returns particle i to the pool: no physical values any more.
  void release(Particles& ps, std::size_t i);

  [[nodiscard]] long available() const noexcept { return available_; }
  // Particles taken so far (the neighbour lists are rebuilt after any).
  [[nodiscard]] long taken() const noexcept { return taken_; }
  // Where a returned particle waits for the next sort.
  static constexpr double kParked = 1.0e30;
  [[nodiscard]] long fewest() const noexcept { return fewest_; }
  void restore(long available, long fewest) noexcept {
    available_ = available;
    fewest_ = fewest;
  }
  // Throws std::logic_error when the count kept here differs from the particles'.
  void verify(const Particles& ps) const;

 private:
  std::size_t next_ = 0;  // next free slot, counting down from the end
  std::size_t firstFree_ = 0;
  long available_ = -1;
  long fewest_ = -1;
  long taken_ = 0;
};

}  // namespace wcmps
