// Neighbour lists from the cell-linked list, kept over several time steps (Verlet
// lists) and used by every sweep of a step (SPS gradient, viscous term, number density,
// pressure gradient). The solver builds them at radii r_e plus a skin and rebuilds them
// only once a particle has moved far enough that a pair closer than r_e could be missing
// (Solver::updateNeighbours): the sweeps filter the list by distance at the particles'
// current positions, so they sum exactly the pairs within r_e, as a cell search would.
//
// Each list holds first the j within the near radius (r_e of the number density plus the
// skin), then those out to the far radius (the Laplacian's r_e plus the skin), each part in
// increasing index order: a sweep over the shorter radius reads only the first part
// (forEachWithin picks it). With equal radii the far part is empty. The lists are
// symmetric (j in i's list exactly when i is in j's, for two particles that both have one),
// so a sweep whose pair terms are symmetric can visit each pair once, from its lower index
// (pair_sweep.hpp): each part records where its j above i begin.
//
// The lists lie end to end in one buffer, so that a particle costs its entries, a 4-byte
// offset and three 2-byte counts. A build writes each thread's block of lists into a region
// of the buffer as large as that block's lists were at the last build and a little more,
// then closes the regions up; the first build, and one whose lists outgrew their regions,
// counts the lists first and writes them where the counts put them.
//
// Only particles that run a sweep get a list: fluid, wall, fixed-inlet and buffer
// particles (the last three need n and p), and dummy particles when they carry a pressure
// (withDummies: generalized walls, physics/wall_pressure.hpp); other dummy particles have
// empty lists; storage particles are not in the grid at all. Where the walls' own number
// density is not needed (their pressure comes from the fluid: solidPairs false), a wall or
// dummy particle's list holds only the other kinds, and no sweep visits a pair of two solid
// particles.
#pragma once

#include "wcmps/neighbour_grid.hpp"
#include "wcmps/particles.hpp"

#include <cstdint>
#include <vector>

namespace wcmps {

class NeighbourList {
 public:
  struct Range {
    const std::uint32_t* first = nullptr;
    const std::uint32_t* last = nullptr;
    [[nodiscard]] const std::uint32_t* begin() const noexcept { return first; }
    [[nodiscard]] const std::uint32_t* end() const noexcept { return last; }
    [[nodiscard]] std::size_t size() const noexcept { return static_cast<std::size_t>(last - first); }
  };

  // Lists of every j within farRadius + farSkin of i, those within nearRadius + nearSkin
  // first (nearRadius <= farRadius; both reaches at most the grid's cell size). They hold
  // every pair within nearRadius (farRadius) until two particles have closed in by more
  // than nearSkin (farSkin).
  void build(const Particles& ps, const NeighbourGrid& grid, double nearRadius, double nearSkin, double farRadius,
             double farSkin, bool withDummies = false, bool solidPairs = true);
  // One part: every j within radius (sweeps at the positions of the build).
  void build(const Particles& ps, const NeighbourGrid& grid, double radius, bool withDummies = false) {
    build(ps, grid, radius, 0.0, radius, 0.0, withDummies);
  }

  [[nodiscard]] Range of(std::size_t i) const noexcept { return {at(start_[i]), at(start_[i + 1])}; }
  [[nodiscard]] Range nearOf(std::size_t i) const noexcept { return {at(start_[i]), at(start_[i]) + nearSize_[i]}; }
  // The j > i of each part (of the near part alone where radius2 is within the near radius),
  // and the j < i: a pair sweep's halves.
  [[nodiscard]] Range nearAbove(std::size_t i) const noexcept {
    return {at(start_[i]) + nearBelow_[i], at(start_[i]) + nearSize_[i]};
  }
  [[nodiscard]] Range farAbove(std::size_t i) const noexcept {
    return {at(start_[i]) + nearSize_[i] + farBelow_[i], at(start_[i + 1])};
  }
  [[nodiscard]] Range nearBelow(std::size_t i) const noexcept { return {at(start_[i]), at(start_[i]) + nearBelow_[i]}; }
  [[nodiscard]] Range farBelow(std::size_t i) const noexcept {
    return {at(start_[i]) + nearSize_[i], at(start_[i]) + nearSize_[i] + farBelow_[i]};
  }
  [[nodiscard]] std::size_t sizeOf(std::size_t i) const noexcept { return start_[i + 1] - start_[i]; }
  [[nodiscard]] bool withinNear(double radius2) const noexcept { return radius2 <= near2_; }
  // The largest j - i of any list: a pair sweep's blocks of consecutive i at least this
  // long, every other one at a time, never write the same j from two threads.
  [[nodiscard]] std::size_t bandwidth() const noexcept { return bandwidth_; }
  // Whether every particle in some list has a list of its own (dummies without a pressure
  // have none: a pair sweep then also visits those below i).
  [[nodiscard]] bool complete() const noexcept { return complete_; }
  // Whether pairs of two wall or dummy particles are in the lists (the build's solidPairs).
  [[nodiscard]] bool solidPairs() const noexcept { return solidPairs_; }
  // Calls f(j, dx, dy, r2) for every j of i's list closer than sqrt(radius2) at the
  // particles' current positions, (dx, dy) = x_j - x_i: the grid's forEachNeighbour
  // over the list (its near part where radius2 is within the near radius).
  template <class F>
  void forEachWithin(const Particles& ps, std::size_t i, double radius2, F&& f) const {
    const double xi = ps.x[i], yi = ps.y[i];
    for (const std::uint32_t j : radius2 <= near2_ ? nearOf(i) : of(i)) {
      const double dx = ps.x[j] - xi, dy = ps.y[j] - yi, r2 = dx * dx + dy * dy;
      if (r2 < radius2) f(static_cast<std::size_t>(j), dx, dy, r2);
    }
  }
  [[nodiscard]] std::size_t count() const noexcept { return start_.size() - 1; }
  // Entries in all lists (pairs counted from both sides).
  [[nodiscard]] std::size_t entries() const noexcept { return start_.back(); }
  // A part of one list holds at most 65,535 entries, thousands of times what a particle
  // has in water: only particles collapsed onto each other fill it. The first particle
  // whose list the last build cut short, or kNoOverflow (the solver stops the run there).
  static constexpr std::size_t kNoOverflow = static_cast<std::size_t>(-1);
  static constexpr std::size_t kMostInPart = 65535;
  [[nodiscard]] std::size_t overflow() const noexcept { return overflow_; }
  // Bytes held by the lists (capacity, not size).
  [[nodiscard]] std::size_t bytes() const noexcept;

 private:
  struct Reach {
    double near2 = 0.0, far2 = 0.0;  // squared reaches of the two parts
    bool withDummies = false;
    bool solidPairs = true;
  };
  // Room for a few more lists than the last build's at the end of each thread's region.
  static constexpr std::size_t kRegionMargin = 4096;
  [[nodiscard]] bool buildInRegions(const Particles& ps, const NeighbourGrid& grid, const Reach& reach);
  void buildCounted(const Particles& ps, const NeighbourGrid& grid, const Reach& reach);
  struct Gatherer;  // one particle's list, gathered (neighbour_list.cpp)
  void place(std::size_t i, const Gatherer& gathered, std::uint32_t* out, std::size_t& bandwidth);
  void reserve(std::size_t needed);
  [[nodiscard]] const std::uint32_t* at(std::uint32_t offset) const noexcept { return entries_.data() + offset; }

  // Every list in one buffer, list i at [start_[i], start_[i + 1]): a particle costs four
  // bytes of offset and three two-byte counts beside its entries.
  std::vector<std::uint32_t> entries_;
  std::vector<std::uint32_t> start_{0};
  std::vector<std::uint16_t> nearSize_;               // of list i, the first nearSize_[i] are the near part
  std::vector<std::uint16_t> nearBelow_, farBelow_;  // the j < i at the start of each part
  std::size_t bandwidth_ = 0;
  bool complete_ = true;
  bool solidPairs_ = true;
  std::size_t overflow_ = kNoOverflow;
  std::vector<std::size_t> regionUsed_;  // entries each thread's block of lists held at the last build
  double near2_ = 0.0;  // nearRadius^2: a sweep within it reads the near part
};

}  // namespace wcmps
