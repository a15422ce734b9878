#include "wcmps/geometry/block_layout.hpp"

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
  return std::max(1, static_cast<int>(std::lround(mean / cellSize)));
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
    const auto chords = std::max<long>(8, static_cast<long>(std::ceil(radius * std::abs(turn) / maxSegment)));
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
