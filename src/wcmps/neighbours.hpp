// Cell-linked list for the neighbour search. update() counting-sorts the particles
// by cell, row by row (stable, so the order and every sum over it is reproducible),
// which keeps neighbours close in memory and makes the cells of one row one
// contiguous index range. A query for the particles within radius r of a point
// visits, row by row, the cells the circle can reach (the row's chord of the
// circle), each row's cells one contiguous range.
//
// Between sorts the particles move. setSlack(s) records that no particle is more
// than s from where it was sorted; queries then widen their cell ranges by s, so
// they still find every neighbour (the distance test itself uses the exact
// positions). The solver re-sorts when the slack grows too large or the particle
// set changed (open boundaries).
//
// Neighbour lists (half lists). buildLists() stores each pair of particles closer
// than a radius R once, in the list of the one with the lower index, so that a
// sweep evaluates each pair once and adds its terms to both particles (symmetric
// evaluation; every term of the MPS sums is symmetric or antisymmetric in the
// pair). A list built at radius R still holds every pair within r after the
// particles moved by up to d, as long as r + 2 d <= R: the lists built at r^t with
// R = r_e,lap (>= r_e + dl) serve the number density and pressure gradient at the
// predicted positions r* too. listsServe(r) says whether they do now (the
// displacement is the growth of the slack since the lists were built).
#pragma once

#include "wcmps/particles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace wcmps {

// sqrt without the errno side effect of std::sqrt (the build does not pass
// -fno-math-errno): a call that may write errno makes the compiler keep the
// accumulators of a sweep in memory. For arguments >= 0 (squared distances).
[[nodiscard]] inline double sqrtPure(double x) noexcept {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_sqrt_sd(_mm_setzero_pd(), _mm_set_sd(x)));
#else
  return std::sqrt(x);
#endif
}

// v where a < b, else 0, without a branch (a compare-and-mask): for the distance
// test of the sweeps, a coin toss for the branch predictor.
[[nodiscard]] inline double whereLess(double a, double b, double v) noexcept {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_and_pd(_mm_cmplt_sd(_mm_set_sd(a), _mm_set_sd(b)), _mm_set_sd(v)));
#else
  return a < b ? v : 0.0;
#endif
}

struct Box {
  Vec2 min{0.0, 0.0};
  Vec2 max{0.0, 0.0};
  [[nodiscard]] bool contains(double x, double y) const noexcept {
    return x >= min.x() && x <= max.x() && y >= min.y() && y <= max.y();
  }
};

// The neighbour lists of one step (see above), CSR: particle i's partners j > i
// are index[offset[i] .. offset[i] + count[i]), the first inner[i] of them within
// innerRadius of i when the lists were built, the rest beyond; each group in
// increasing j. A pair is stored when at least one of the two takes sums (its kind
// is in the build's mask); storage particles take part in no pair.
struct NeighbourLists {
  std::vector<std::uint32_t> offset;
  std::vector<std::uint16_t> count, inner;
  std::vector<std::uint32_t> index;
  double radius = 0.0, innerRadius = 0.0;
  double slackAtBuild = 0.0;   // the grid's slack when the lists were built
  std::size_t maxDelta = 0;    // largest j - i of a pair
  bool built = false;
  bool pressurePairs = false;  // narrowed to the pressure gradient's pairs (no dummy, a fluid one)
  // Build bookkeeping: each thread fills its own region of `index`.
  std::size_t regionSize = 0;
  std::vector<std::vector<std::uint32_t>> outer;  // per thread: the entries beyond innerRadius
  std::vector<std::size_t> needed;                // per thread: entries it had to store
  [[nodiscard]] std::size_t bytes() const noexcept;
};

class NeighbourGrid {
 public:
  NeighbourGrid() = default;
  NeighbourGrid(const Box& domain, double cellSize);

  // Sorts `particles` by cell and rebuilds the cell ranges; resets the slack to 0.
  // Storage particles are sorted to the end and belong to no cell. Particles outside
  // the domain are clamped into the border cells (the solver reports them as
  // unstable). Allocates only when the particle count grows; invalidates the lists.
  void update(Particles& particles);

  [[nodiscard]] double cellSize() const noexcept { return cellSize_; }
  [[nodiscard]] const Box& domain() const noexcept { return domain_; }
  // Number of particles placed in cells (all but storage).
  [[nodiscard]] std::size_t activeCount() const noexcept { return activeCount_; }
  // Largest distance any particle has moved since update() (the caller's bound).
  void setSlack(double slack) noexcept { slack_ = slack; }
  [[nodiscard]] double slack() const noexcept { return slack_; }
  // Bytes held by the grid (cell offsets, neighbour lists).
  [[nodiscard]] std::size_t bytes() const noexcept;

  // Builds the half lists (see above) at the current positions: every pair closer
  // than radius, those closer than innerRadius first, of which at least one has its
  // kind in `kinds` (a kindBit() mask). In parallel (OpenMP); allocates only when
  // the lists grow. The lists are a cache of the grid, hence const.
  void buildLists(const Particles& ps, double radius, double innerRadius, unsigned kinds) const;
  // Whether the lists hold every pair within r now.
  [[nodiscard]] bool listsServe(double r) const noexcept {
    return lists_.built && !lists_.pressurePairs && r + 2.0 * (slack_ - lists_.slackAtBuild) <= lists_.radius;
  }
  // Whether their inner parts hold every pair within r now.
  [[nodiscard]] bool innerListsServe(double r) const noexcept {
    return listsServe(r) && r + 2.0 * (slack_ - lists_.slackAtBuild) <= lists_.innerRadius;
  }
  // Whether they hold the pressure gradient's pairs within r (narrowed at the
  // current positions, or general lists that serve r).
  [[nodiscard]] bool pressureListsServe(double r) const noexcept {
    if (lists_.built && lists_.pressurePairs) return slack_ == lists_.slackAtBuild && r <= lists_.radius;
    return listsServe(r);
  }
  // The lists; the number-density sweep narrows them in place to the pressure
  // gradient's pairs (listsNarrowedToPressurePairs), so a const grid hands them out
  // for writing too.
  [[nodiscard]] NeighbourLists& lists() const noexcept { return lists_; }
  void listsNarrowedToPressurePairs(double r) const noexcept {
    lists_.radius = r;
    lists_.innerRadius = r;
    lists_.slackAtBuild = slack_;
    lists_.pressurePairs = true;
  }

  // Calls f(begin, end) for contiguous ranges of sorted indices that together hold
  // every particle within radius of (px, py), and others near it: the caller tests
  // the distance. The ranges come in a fixed order (rows bottom to top).
  // Rows that hold no index above minIndex are skipped (half-list builds).
  template <class F>
  void forEachRange(double px, double py, double radius, F&& f, std::uint32_t minIndex = 0) const {
    // Widened by the slack and by a hair for the rounding of the cell bounds.
    const double r = (radius + slack_) * (1.0 + 1e-9) + 1e-12 * cellSize_;
    const double r2 = r * r;
    const int cy0 = cellY(py - r), cy1 = cellY(py + r);
    const int cxLo = cellX(px - r), cxHi = cellX(px + r);
    const double y0 = domain_.min.y();
    for (int cy = cy0; cy <= cy1; ++cy) {
      const std::size_t row = static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_);
      if (cellStart_[row + static_cast<std::size_t>(nx_)] <= minIndex) continue;
      int c0 = cxLo, c1 = cxHi;
      // Trim the row to the circle's chord; the border rows also hold the particles
      // clamped into them from outside, so they keep the full width.
      if (cy > 0 && cy < ny_ - 1) {
        const double lo = y0 + cy * cellSize_, hi = lo + cellSize_;
        const double dy = py < lo ? lo - py : (py > hi ? py - hi : 0.0);
        const double half = sqrtPure(std::max(0.0, r2 - dy * dy));
        c0 = cellX(px - half);
        c1 = cellX(px + half);
      }
      const std::uint32_t begin = cellStart_[row + static_cast<std::size_t>(c0)];
      const std::uint32_t end = cellStart_[row + static_cast<std::size_t>(c1) + 1];
      if (begin < end) f(begin, end);
    }
  }

  // Calls f(j, dx, dy, r2) for every particle j != i within radius of (px, py),
  // where (dx, dy) = x_j - (px, py), in a fixed order.
  template <class F>
  void forEachNeighbour(const Particles& ps, std::size_t i, double px, double py, double radius, F&& f) const {
    const double r2max = radius * radius;
    const double* xs = ps.x.data();
    const double* ys = ps.y.data();
    forEachRange(px, py, radius, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t j = begin; j < end; ++j) {
        const double dx = xs[j] - px, dy = ys[j] - py;
        const double r2 = dx * dx + dy * dy;
        if (r2 < r2max && j != i) f(static_cast<std::size_t>(j), dx, dy, r2);
      }
    });
  }

  // The same for a point that is not a particle (probes, interpolation).
  template <class F>
  void forEachNear(const Particles& ps, double px, double py, double radius, F&& f) const {
    forEachNeighbour(ps, static_cast<std::size_t>(-1), px, py, radius, std::forward<F>(f));
  }

 private:
  // Truncation is floor for t >= 0; below 0 (and NaN) the border cell.
  [[nodiscard]] int cellX(double x) const noexcept {
    const double t = (x - domain_.min.x()) * inverseCell_;
    return !(t >= 0.0) ? 0 : (t >= nx_ ? nx_ - 1 : static_cast<int>(t));
  }
  [[nodiscard]] int cellY(double y) const noexcept {
    const double t = (y - domain_.min.y()) * inverseCell_;
    return !(t >= 0.0) ? 0 : (t >= ny_ ? ny_ - 1 : static_cast<int>(t));
  }

  template <bool CheckStorage>
  void buildListsWith(const Particles& ps, double radius, double innerRadius, unsigned kinds) const;

  Box domain_{};
  double cellSize_ = 1.0;
  double inverseCell_ = 1.0;
  double slack_ = 0.0;
  int nx_ = 1, ny_ = 1;
  std::size_t activeCount_ = 0;
  std::vector<std::uint32_t> cellStart_{0, 0};  // nx*ny + 1 offsets into the sorted arrays
  // The neighbour lists; their index buffer also serves the sort as its work space
  // (permutation, cell of each particle, gather buffer), the lists being rebuilt
  // after a sort anyway.
  mutable NeighbourLists lists_;
};

// Bit of a Kind in the `kinds` mask of buildLists.
[[nodiscard]] constexpr unsigned kindBit(Kind k) noexcept { return 1u << static_cast<unsigned>(k); }

}  // namespace wcmps
