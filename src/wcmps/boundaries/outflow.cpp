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
  // Depth variant: next to the outlet wall (within two spacings of it) a particle
  // that rises above the prescribed depth's top row (rows on bed + (k - shift) dl, N dl deep)
  // leaves. Emptying whole columns instead sucks the water into the hole and jets it
  // up the wall.
  const double zone = spec_.x - 2.0 * spacing_, ceiling = spec_.bed + spec_.depth + (0.5 - spec_.rowShift) * spacing_;
  for (std::size_t i = 0; i < activeCount; ++i) {
    if (ps.kind[i] == Kind::Fluid && ps.x[i] > zone && ps.y[i] > ceiling) {
      pool.release(ps, i);
      ++left;
    }
  }
  return left;
}

}  // namespace wcmps
