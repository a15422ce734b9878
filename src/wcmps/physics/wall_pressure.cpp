#include "wcmps/physics/wall_pressure.hpp"

#include "wcmps/kernel.hpp"

#include <algorithm>

namespace wcmps {

void extrapolateWallPressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k, double rho0,
                             const Vec2& gravity, bool clampNegative) {
  const auto count = static_cast<long>(list.count());
  const double re = k.reDensity, re2 = re * re, inverseRe = 1.0 / re;
  const double gx = gravity.x(), gy = gravity.y();
#pragma omp parallel for schedule(static)
  for (long il = 0; il < count; ++il) {
    const auto i = static_cast<std::size_t>(il);
    if (ps.kind[i] != Kind::Wall) continue;
    double weighted = 0.0, weights = 0.0;
    list.forEachWithin(ps, i, re2, [&](std::size_t j, double dx, double dy, double r2) {
      if (ps.kind[j] != Kind::Fluid) return;
      const double w = kernelWeightInside(r2, inverseRe);
      // (dx, dy) = r_f - r_w, so g.(r_w - r_f) = -(g . (dx, dy)).
      weighted += (ps.p[j] - rho0 * (gx * dx + gy * dy)) * w;
      weights += w;
    });
    const double p = weights > 0.0 ? weighted / weights : 0.0;
    ps.p[i] = clampNegative ? std::max(p, 0.0) : p;
  }
}

}  // namespace wcmps
