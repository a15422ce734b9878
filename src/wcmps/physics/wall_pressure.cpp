#include "wcmps/physics/wall_pressure.hpp"

#include "wcmps/kernel.hpp"
#include "wcmps/sweep_options.hpp"

#include <algorithm>

namespace wcmps {

void extrapolateWallPressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k, double rho0,
                             const Vec2& gravity, bool clampNegative, bool withDummies) {
  const auto count = static_cast<long>(list.count());
  const double re = k.reDensity, re2 = re * re, inverseRe = 1.0 / re;
  const double gx = gravity.x(), gy = gravity.y();
  withKernel(k.shape, [&](auto kernel) { withOption(withDummies, [&](auto generalized) {
    using Weight = decltype(kernel);
#pragma omp parallel for schedule(static)
    for (long il = 0; il < count; ++il) {
      const auto i = static_cast<std::size_t>(il);
      const Kind ki = ps.kind[i];
      if (ki != Kind::Wall && !(withDummies && ki == Kind::Dummy)) continue;
      double weighted = 0.0, weights = 0.0;
      // init-captures for clang (sweep_options.hpp)
      list.forEachWithin(ps, i, re2, [&, inverseRe = inverseRe, rho0 = rho0, gx = gx, gy = gy](std::size_t j, double dx, double dy, double r2) {
        if (ps.kind[j] != Kind::Fluid) return;
        const double w = Weight::inside(r2, inverseRe);
        // (dx, dy) = r_f - r_w, so g.(r_w - r_f) = -(g . (dx, dy)).
        if constexpr (generalized) {
          weighted += (ps.p[j] + rho0 * (ps.apx[j] * dx + ps.apy[j] * dy)) * w;
        } else {
          weighted += (ps.p[j] - rho0 * (gx * dx + gy * dy)) * w;
        }
        weights += w;
      });
      const double p = weights > 0.0 ? weighted / weights : 0.0;
      ps.p[i] = clampNegative ? std::max(p, 0.0) : p;
    }
  }); });
}

}  // namespace wcmps
