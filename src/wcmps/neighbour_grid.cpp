#include "wcmps/neighbour_grid.hpp"

#include <algorithm>
#include <stdexcept>

namespace wcmps {

NeighbourGrid::NeighbourGrid(const Box& domain, double cellSize)
    : domain_(domain), cellSize_(cellSize), inverseCell_(1.0 / cellSize) {
  if (!(cellSize > 0.0)) throw std::invalid_argument("cell size must be positive");
  const Vec2 extent = domain.max - domain.min;
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cellSize)));
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cellSize)));
  if (static_cast<double>(nx_) * ny_ > 2.0e8) throw std::invalid_argument("neighbour grid too large");
  cellStart_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
}

void NeighbourGrid::update(Particles& ps) {
  const std::size_t count = ps.size();
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  const auto storageCell = static_cast<std::uint32_t>(cells);  // one bucket past the grid
  // The sort's work arrays live only while it runs: the solver sorts once every several
  // steps (when it rebuilds its neighbour lists), and memory is per particle.
  std::vector<std::uint32_t> cellOf(count), counts(cells + 1, 0), order(count);
  const auto n = static_cast<long>(count);
#pragma omp parallel for schedule(static)
  for (long il = 0; il < n; ++il) {
    const auto i = static_cast<std::size_t>(il);
    cellOf[i] = ps.kind[i] == Kind::Storage ? storageCell
                                             : static_cast<std::uint32_t>(cellY(ps.y[i]) * nx_ + cellX(ps.x[i]));
  }
  for (std::size_t i = 0; i < count; ++i) ++counts[cellOf[i]];
  // Exclusive prefix sum -> first slot of each cell; stable scatter keeps order.
  std::uint32_t running = 0;
  for (std::size_t c = 0; c <= cells; ++c) {
    const std::uint32_t k = counts[c];
    counts[c] = running;
    if (c < cells) cellStart_[c] = running;
    running += k;
  }
  cellStart_[cells] = counts[cells];
  activeCount_ = counts[cells];
  for (std::size_t i = 0; i < count; ++i) order[counts[cellOf[i]]++] = static_cast<std::uint32_t>(i);
  ps.permute(order);
}

}  // namespace wcmps
