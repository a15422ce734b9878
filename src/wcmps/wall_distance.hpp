// Signed distance from a point to the nearest wall, positive on the fluid side: the
// one wall distance of the project (the scene builder's placement and the loader's
// "fluid behind a wall" check at set-up, the solver's through-the-wall check for every
// fluid particle each step). The walls' segments sit in a Boost.Geometry R-tree, so a
// query costs a few segment tests instead of one per segment of every wall (an ogee bed
// has thousands; the plain scan was 44 % of a spillway run's time).
#pragma once

#include "wcmps/wall_spec.hpp"

#include <memory>
#include <vector>

namespace wcmps {

class WallDistance {
 public:
  explicit WallDistance(const std::vector<WallSpec>& walls);
  ~WallDistance();
  WallDistance(WallDistance&&) noexcept;
  WallDistance& operator=(WallDistance&&) noexcept;

  // The nearest wall's signed distance. Where two walls (or two segments of one wall)
  // are equally near, the first in the case's order is taken: the walls in file order,
  // each wall's segments from its first point, a later one only if nearer by more than
  // 1e-14 m within a wall (geometry::Polyline::signedDistance's rule) or nearer at all
  // across walls. So the value never depends on the tree's layout. Thread-safe;
  // +infinity without walls.
  [[nodiscard]] double fluidSide(const Vec2& p) const;

 private:
  struct Index;
  std::vector<WallSpec> walls_;
  std::unique_ptr<Index> index_;
};

}  // namespace wcmps
