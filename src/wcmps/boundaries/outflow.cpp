#include "wcmps/boundaries/outflow.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps {

WallSpec outletWall(const OutletSpec& spec, double top) {
  // Walking up the wall, the fluid (upstream, smaller x) is on the left.
  return WallSpec{"outlet", {Vec2(spec.x, spec.bed), Vec2(spec.x, top)}, true};
}

Outflow::Outflow(const OutletSpec& spec, double spacing) : spec_(spec), spacing_(spacing) {}

long Outflow::apply(Particles& ps, std::size_t activeCount, StoragePool& pool) {
  long left = 0;
  if (spec_.type == OutletType::Free) {
    for (std::size_t i = 0; i < activeCount; ++i) {
      if (ps.kind[i] == Kind::Fluid && (ps.x[i] > spec_.x || ps.y[i] < spec_.sinkY)) {
        pool.release(ps, i);
        ++left;
      }
    }
    return left;
  }
  // Depth variant: the level in a zone of three columns before the outlet wall.
  const double zone = spec_.x - 3.0 * spacing_, column = spec_.x - 1.25 * spacing_;
  double top = -INFINITY;
  for (std::size_t i = 0; i < activeCount; ++i)
    if (ps.kind[i] == Kind::Fluid && ps.x[i] > zone) top = std::max(top, ps.y[i]);
  if (!(top - spec_.bed > spec_.depth)) return 0;
  for (std::size_t i = 0; i < activeCount; ++i) {
    if (ps.kind[i] == Kind::Fluid && ps.x[i] > column) {
      pool.release(ps, i);
      ++left;
    }
  }
  return left;
}

}  // namespace wcmps
