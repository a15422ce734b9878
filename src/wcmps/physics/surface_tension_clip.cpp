#include "wcmps/physics/surface_tension_clip.hpp"

namespace wcmps {

void clipTensionNearSurface(Particles& ps, const NeighbourList& list, const OperatorConstants& k) {
  const auto count = static_cast<long>(list.count());
  const double re2 = k.reDensity * k.reDensity;
  std::vector<double>& p = ps.p;
  // Flags are read, pressures only lowered to zero: one pass, no race on what is read.
#pragma omp parallel for schedule(static)
  for (long il = 0; il < count; ++il) {
    const auto i = static_cast<std::size_t>(il);
    if (!(p[i] < 0.0)) continue;
    bool near = ps.surface[i] != 0 && ps.kind[i] != Kind::Wall;
    if (!near) {
      list.forEachWithin(ps, i, re2, [&](std::size_t j, double, double, double) {
        if (ps.surface[j] && (ps.kind[j] == Kind::Fluid || ps.kind[j] == Kind::InflowBuffer)) near = true;
      });
    }
    if (near) p[i] = 0.0;
  }
}

}  // namespace wcmps
