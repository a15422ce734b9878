#include "wcmps/geometry/block_layout.hpp"

#include "wcmps/geometry/whole_count.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace wcmps::geometry {

long BlockLayout::cellCount() const {
  return std::accumulate(blocks.begin(), blocks.end(), 0L,
                         [](long sum, const Block& b) { return sum + static_cast<long>(b.nx) * b.ny; });
}

int cellsAlong(std::initializer_list<double> sideLengths, double cellSize) {
  if (!(cellSize > 0.0) || sideLengths.size() == 0) throw std::invalid_argument("cellsAlong: need sides and a cell size > 0");
  const double mean = std::accumulate(sideLengths.begin(), sideLengths.end(), 0.0) / static_cast<double>(sideLengths.size());
  return std::max(1, static_cast<int>(wholeCount(std::round(mean / cellSize), "cellsAlong")));
}

namespace {
// Length of n cells from `fine` growing by r per cell.
double grownLength(double fine, double r, int n) {
  return r == 1.0 ? n * fine : fine * (std::pow(r, n) - 1.0) / (r - 1.0);
}
// The r in [1, hi] at which f(r) = target, f increasing (bisection, to rounding).
template <class F>
double solveRatio(F f, double target, double hi) {
  double lo = 1.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

GradedSide gradedSide(double length, double fine, double far, bool fineAtStart) {
  if (!(length > 0.0) || !(fine > 0.0)) throw std::invalid_argument("gradedSide: need a length and a cell size > 0");
  if (!(far > fine * (1.0 + 1e-9))) return {cellsAlong({length}, fine), {}};
  const double g = kCellGrowth;
  const auto orient = [&](Grading grading) {
    if (!fineAtStart) {
      std::reverse(grading.sections.begin(), grading.sections.end());
      for (auto& s : grading.sections) s.expansion = 1.0 / s.expansion;
    }
    return grading;
  };
  // m0 cells growing by g from `fine` reach `far` with the next one.
  const int m0 = std::max(1, static_cast<int>(wholeCount(std::ceil(std::log(far / fine) / std::log(g) - 1e-9), "grading")));
  const double rest = length - grownLength(fine, g, m0);
  if (rest < 1.5 * far) {
    // Too short to reach `far` and stay there: one growing section, the fewest cells that
    // fit at a growth of at most g.
    int n = 1;
    while (grownLength(fine, g, n) < length) ++n;
    if (n * fine >= length) return {cellsAlong({length}, fine), {}};  // hardly longer than n cells
    const double r = solveRatio([&](double x) { return grownLength(fine, x, n); }, length, g);
    return {n, orient({{{1.0, 1.0, std::pow(r, n - 1)}}})};
  }
  // m cells growing by r, then `uniform` cells of the next size fine r^m: the first cell is
  // `fine`, no neighbour differs by more than r <= g, and the far cells are about `far`.
  const int uniform = static_cast<int>(wholeCount(std::round(rest / far), "grading"));
  for (int m = m0;; ++m) {
    const auto total = [&](double x) { return grownLength(fine, x, m) + uniform * fine * std::pow(x, m); };
    if (total(g) < length) continue;
    const double r = solveRatio(total, length, g);
    const double grown = grownLength(fine, r, m);
    const int n = m + uniform;
    return {n, orient({{{grown / length, static_cast<double>(m) / n, std::pow(r, m - 1)},
                        {1.0 - grown / length, static_cast<double>(uniform) / n, 1.0}}})};
  }
}

GradedSide joined(std::initializer_list<std::pair<double, GradedSide>> parts) {
  double length = 0.0;
  int cells = 0;
  for (const auto& [l, side] : parts) {
    length += l;
    cells += side.cells;
  }
  GradedSide out{cells, {}};
  for (const auto& [l, side] : parts) {
    if (side.grading.uniform()) {
      out.grading.sections.push_back({l / length, static_cast<double>(side.cells) / cells, 1.0});
      continue;
    }
    for (const auto& s : side.grading.sections)
      out.grading.sections.push_back({s.lengthFraction * l / length, s.cellFraction * side.cells / cells, s.expansion});
  }
  return out;
}

Polyline bentDivider(const Vec2& from, double heading, double radius, double yTop, double maxSegment) {
  const double halfPi = 0.5 * std::acos(-1.0);
  const double turn = halfPi - heading;  // > 0: bends left (counter-clockwise)
  if (!(maxSegment > 0.0) || !(radius >= 0.0) || heading <= 0.0 || heading >= 2.0 * halfPi)
    throw std::invalid_argument("bentDivider: heading must point upward, radius >= 0, maxSegment > 0");
  Polyline line;
  line.points.push_back(from);
  if (turn != 0.0 && radius > 0.0) {
    const double side = turn > 0.0 ? 1.0 : -1.0;
    const Vec2 centre = from + side * radius * Vec2(-std::sin(heading), std::cos(heading));
    const auto chords = std::max<long>(8, wholeCount(std::ceil(radius * std::abs(turn) / maxSegment), "bentDivider"));
    for (long k = 1; k <= chords; ++k) {
      const double psi = heading + turn * static_cast<double>(k) / static_cast<double>(chords);
      line.points.push_back(centre + side * radius * Vec2(std::sin(psi), -std::cos(psi)));
    }
  }
  if (!(line.points.back().y() < yTop)) throw std::invalid_argument("bentDivider: the bend reaches above yTop");
  line.points.emplace_back(line.points.back().x(), yTop);
  return line;
}

}  // namespace wcmps::geometry
