// Signed distance from a point to the nearest wall, positive on the fluid side:
// the solver's through-the-wall check for every fluid particle. The walls'
// segments sit in a Boost.Geometry R-tree, so a query costs a few segment tests
// instead of one per segment of every wall (an ogee bed has thousands; the plain
// scan was 44 % of a spillway run's time).
#pragma once

#include "wcmps/case/case.hpp"

#include <memory>
#include <vector>

namespace wcmps {

class WallDistance {
 public:
  explicit WallDistance(const std::vector<WallSpec>& walls);
  ~WallDistance();
  WallDistance(WallDistance&&) noexcept;
  WallDistance& operator=(WallDistance&&) noexcept;

  // Same value as fluidSideDistance(walls, p) (scene_builder.hpp), up to which of
  // two equally near walls is taken. Thread-safe.
  [[nodiscard]] double fluidSide(const Vec2& p) const;

 private:
  struct Index;
  std::vector<WallSpec> walls_;
  std::unique_ptr<Index> index_;
};

}  // namespace wcmps
