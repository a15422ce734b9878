// Cell-linked list for the neighbour search. Cells are at least as wide as the
// largest search radius, so every neighbour of a particle lies in the 3x3 block of
// cells around it. update() counting-sorts the particles by cell (stable, so the
// order and every sum over it is reproducible), which also keeps neighbours close
// in memory.
#pragma once

#include "wcmps/particles.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace wcmps {

struct Box {
  Vec2 min{0.0, 0.0};
  Vec2 max{0.0, 0.0};
  [[nodiscard]] bool contains(double x, double y) const noexcept {
    return x >= min.x() && x <= max.x() && y >= min.y() && y <= max.y();
  }
};

class NeighbourGrid {
 public:
  NeighbourGrid() = default;
  NeighbourGrid(const Box& domain, double cellSize);

  // Sorts `particles` by cell and rebuilds the cell ranges. Storage particles are
  // sorted to the end and belong to no cell. Particles outside the domain are
  // clamped into the border cells (the solver reports them as unstable).
  void update(Particles& particles);

  [[nodiscard]] double cellSize() const noexcept { return cellSize_; }
  [[nodiscard]] const Box& domain() const noexcept { return domain_; }
  // Bytes held by the cell arrays (capacity).
  [[nodiscard]] std::size_t bytes() const noexcept {
    return cellStart_.capacity() * sizeof(std::uint32_t);
  }
  // Number of particles placed in cells (all but storage).
  [[nodiscard]] std::size_t activeCount() const noexcept { return activeCount_; }

  // The index ranges of the 3x3 block of cells around (px, py): one per row of
  // cells (three cells of a row are contiguous in the sorted order). Returns the
  // number of rows (fewer at the domain border).
  struct IndexRange {
    std::uint32_t begin = 0, end = 0;
  };
  int blockRows(double px, double py, IndexRange (&rows)[3]) const noexcept {
    const int cx = cellX(px), cy = cellY(py);
    int count = 0;
    for (int jy = std::max(cy - 1, 0); jy <= std::min(cy + 1, ny_ - 1); ++jy) {
      const int row = jy * nx_;
      const int c0 = row + std::max(cx - 1, 0), c1 = row + std::min(cx + 1, nx_ - 1);
      rows[count++] = {cellStart_[static_cast<std::size_t>(c0)], cellStart_[static_cast<std::size_t>(c1) + 1]};
    }
    return count;
  }

  // Calls f(j, dx, dy, r2) for every particle j != i within radius of (px, py),
  // where (dx, dy) = x_j - (px, py). radius must not exceed the cell size.
  template <class F>
  void forEachNeighbour(const Particles& ps, std::size_t i, double px, double py, double radius, F&& f) const {
    const double r2max = radius * radius;
    const double* xs = ps.x.data();
    const double* ys = ps.y.data();
    IndexRange rows[3];
    const int nrows = blockRows(px, py, rows);
    for (int r = 0; r < nrows; ++r)
      for (std::uint32_t j = rows[r].begin; j < rows[r].end; ++j) {
        const double dx = xs[j] - px, dy = ys[j] - py;
        const double r2 = dx * dx + dy * dy;
        if (r2 < r2max && j != i) f(static_cast<std::size_t>(j), dx, dy, r2);
      }
  }

  // The same for a point that is not a particle (probes, interpolation).
  template <class F>
  void forEachNear(const Particles& ps, double px, double py, double radius, F&& f) const {
    forEachNeighbour(ps, static_cast<std::size_t>(-1), px, py, radius, std::forward<F>(f));
  }

 private:
  [[nodiscard]] int cellX(double x) const noexcept {
    const int c = static_cast<int>(std::floor((x - domain_.min.x()) * inverseCell_));
    return c < 0 ? 0 : (c >= nx_ ? nx_ - 1 : c);
  }
  [[nodiscard]] int cellY(double y) const noexcept {
    const int c = static_cast<int>(std::floor((y - domain_.min.y()) * inverseCell_));
    return c < 0 ? 0 : (c >= ny_ ? ny_ - 1 : c);
  }

  Box domain_{};
  double cellSize_ = 1.0;
  double inverseCell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::size_t activeCount_ = 0;
  std::vector<std::uint32_t> cellStart_;  // nx*ny + 1 offsets into the sorted arrays
};

}  // namespace wcmps
