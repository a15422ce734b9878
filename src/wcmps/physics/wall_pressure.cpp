#include "wcmps/physics/wall_pressure.hpp"

#include "wcmps/kernel.hpp"

#include <algorithm>

namespace wcmps {

namespace {

// l / dl of the fit's hold on its gradient (wall_pressure.hpp): the fluid's own gradient
// wins across the wall once its rows spread more than a quarter spacing, i.e. from two rows.
constexpr double kFitSpread = 0.25;

// The weighted moments of the fluid neighbours around one solid particle.
struct FitMoments {
  double w = 0.0, wx = 0.0, wy = 0.0, wxx = 0.0, wxy = 0.0, wyy = 0.0;
  double wp = 0.0, wpx = 0.0, wpy = 0.0;
  void add(double weight, double dx, double dy, double p) {
    w += weight;
    wx += weight * dx;
    wy += weight * dy;
    wxx += weight * dx * dx;
    wxy += weight * dx * dy;
    wyy += weight * dy * dy;
    wp += weight * p;
    wpx += weight * p * dx;
    wpy += weight * p * dy;
  }
  // p0 of the regularized fit (wall_pressure.hpp), from the centred moments.
  [[nodiscard]] double value(double l2, double hx, double hy) const {
    const double mx = wx / w, my = wy / w, pm = wp / w;
    const double cxx = wxx / w - mx * mx + l2, cxy = wxy / w - mx * my, cyy = wyy / w - my * my + l2;
    const double qx = wpx / w - mx * pm + l2 * hx, qy = wpy / w - my * pm + l2 * hy;
    const double det = cxx * cyy - cxy * cxy;  // >= l2^2 > 0: the centred moment is non-negative
    const double gx = (cyy * qx - cxy * qy) / det, gy = (cxx * qy - cxy * qx) / det;
    return pm - (gx * mx + gy * my);
  }
};

}  // namespace

void extrapolateWallPressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k, double rho0,
                             const Vec2& gravity, bool clampNegative, WallExtension extension) {
  const auto count = static_cast<long>(list.count());
  const double re = k.reDensity, re2 = re * re, inverseRe = 1.0 / re;
  const double gx = gravity.x(), gy = gravity.y();
  const double l2 = kFitSpread * kFitSpread * k.spacing * k.spacing;
  const bool everyLayer = carriesEveryLayer(extension);
  withKernel(k.shape, [&](auto kernel) {
    using Weight = decltype(kernel);
#pragma omp parallel for schedule(static)
    for (long il = 0; il < count; ++il) {
      const auto i = static_cast<std::size_t>(il);
      const Kind ki = ps.kind[i];
      if (ki != Kind::Wall && !(everyLayer && ki == Kind::Dummy)) continue;
      double p = 0.0;
      // init-captures for clang (sweep_options.hpp)
      if (extension == WallExtension::Fit) {
        FitMoments m;
        list.forEachWithin(ps, i, re2, [&, inverseRe = inverseRe](std::size_t j, double dx, double dy, double r2) {
          if (ps.kind[j] == Kind::Fluid) m.add(Weight::inside(r2, inverseRe), dx, dy, ps.p[j]);
        });
        if (m.w > 0.0) p = m.value(l2, rho0 * gx, rho0 * gy);
      } else {
        const bool fromAcceleration = extension == WallExtension::Acceleration;
        double weighted = 0.0, weights = 0.0;
        list.forEachWithin(ps, i, re2, [&, inverseRe = inverseRe, rho0 = rho0, gx = gx, gy = gy](std::size_t j, double dx, double dy, double r2) {
          if (ps.kind[j] != Kind::Fluid) return;
          const double w = Weight::inside(r2, inverseRe);
          // (dx, dy) = r_f - r_w, so g.(r_w - r_f) = -(g . (dx, dy)).
          weighted += (fromAcceleration ? ps.p[j] + rho0 * (ps.apx[j] * dx + ps.apy[j] * dy)
                                        : ps.p[j] - rho0 * (gx * dx + gy * dy)) * w;
          weights += w;
        });
        if (weights > 0.0) p = weighted / weights;
      }
      ps.p[i] = clampNegative ? std::max(p, 0.0) : p;
    }
  });
}

}  // namespace wcmps
