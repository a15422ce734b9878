// Neighbour lists built once per time step from the cell-linked list and reused by
// every sweep of the step (SPS gradient, viscous term, number density, pressure
// gradient). The list of particle i holds every j within `radius` of i at the start
// of the step, in increasing index order (the order the cell traversal visits them),
// so a sweep that filters it by distance sums exactly the terms, in exactly the
// order, that a cell search would: results are unchanged, only the candidate
// scanning (9 cells, about 3x the neighbours) is done once instead of four times.
//
// The sweeps after the prediction run at the predicted positions r* and the corrected
// ones. The solver builds the lists with radius r_e plus twice the most a particle can
// move in the step (Solver::pairMargin, at most dl/2 each: the solver stops the run
// otherwise), so they still hold every pair closer than r_e there.
//
// Only particles that run a sweep get a list: fluid, wall, fixed-inlet and buffer
// particles (the last three need n and p), and dummy particles when they carry a pressure
// (withDummies: generalized walls, physics/wall_pressure.hpp); other dummy particles have
// empty lists; storage particles are not in the grid at all.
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

  // expectedPerParticle sizes the buffers on the first build (about pi (radius/dl)^2),
  // so that later steps do not allocate.
  void build(const Particles& ps, const NeighbourGrid& grid, double radius, std::size_t expectedPerParticle,
             bool withDummies = false);

  [[nodiscard]] Range of(std::size_t i) const noexcept { return {first_[i], first_[i] + size_[i]}; }
  // Calls f(j, dx, dy, r2) for every j of i's list closer than sqrt(radius2) at the
  // particles' current positions, (dx, dy) = x_j - x_i: the grid's forEachNeighbour
  // over the list.
  template <class F>
  void forEachWithin(const Particles& ps, std::size_t i, double radius2, F&& f) const {
    const double xi = ps.x[i], yi = ps.y[i];
    for (const std::uint32_t j : of(i)) {
      const double dx = ps.x[j] - xi, dy = ps.y[j] - yi, r2 = dx * dx + dy * dy;
      if (r2 < radius2) f(static_cast<std::size_t>(j), dx, dy, r2);
    }
  }
  [[nodiscard]] std::size_t count() const noexcept { return first_.size(); }
  // Entries in all lists (pairs counted from both sides).
  [[nodiscard]] std::size_t entries() const noexcept;
  // Bytes held by the lists (capacity, not size).
  [[nodiscard]] std::size_t bytes() const noexcept;

 private:
  std::vector<std::vector<std::uint32_t>> chunks_;  // one per thread, contiguous blocks of i
  std::vector<const std::uint32_t*> first_;
  std::vector<std::uint32_t> size_;
  std::vector<std::size_t> used_;  // entries filled in each chunk
};

}  // namespace wcmps
