#include "wcmps/interpolation.hpp"

#include "wcmps/kernel.hpp"

#include <cmath>
#include <limits>

namespace wcmps {

PointSample interpolateAt(const Particles& ps, const NeighbourGrid& grid, const Vec2& point, double re) {
  double wp = 0.0, sp = 0.0, wf = 0.0, su = 0.0, sv = 0.0;
  grid.forEachNear(ps, point.x(), point.y(), re, [&](std::size_t j, double, double, double r2) {
    const Kind k = ps.kind[j];
    if (k == Kind::Dummy || k == Kind::Storage) return;
    const double w = kernelWeight(std::sqrt(r2), re);
    wp += w;
    sp += w * ps.p[j];
    if (k == Kind::Wall || k == Kind::InflowFixed) return;
    wf += w;
    su += w * ps.u[j];
    sv += w * ps.v[j];
  });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PointSample s;
  s.p = wp > 0.0 ? sp / wp : nan;
  s.u = wf > 0.0 ? su / wf : nan;
  s.v = wf > 0.0 ? sv / wf : nan;
  s.fluidWeight = wf;
  return s;
}

}  // namespace wcmps
