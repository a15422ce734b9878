#include "wcmps/physics/pressure_evolution.hpp"

#include "wcmps/kernel.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/sweep_options.hpp"

namespace wcmps {

void evolvePressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                    const PressureEvolutionSettings& s, double dt, const std::vector<double>& pOld) {
  const auto count = static_cast<long>(list.count());
  const double n0 = k.density.n0, re = k.reDensity, re2 = re * re, inverseRe = 1.0 / re;
  const double divergenceScale = kDimensions / (s.slopeDivergence ? k.density.slope : n0);
  const double laplacianScale = 2.0 * kDimensions / (k.density.lambda * n0);
  const double rho0 = s.eos.rho0, c0 = s.eos.c0;
  const double compressibility = rho0 * c0 * c0;
  const double diffusivity = s.diffusion * 0.5 * re * c0;
  const double gx = s.gravity.x(), gy = s.gravity.y();
  withOptions([&](auto slope, auto weighted) {
#pragma omp parallel for schedule(static)
    for (long il = 0; il < count; ++il) {
      const auto i = static_cast<std::size_t>(il);
      if (!ps.isFluid(i)) continue;
      const double ui = ps.u[i], vi = ps.v[i], pi = pOld[i];
      double divergence = 0.0, laplacian = 0.0;
      // init-captures for clang (sweep_options.hpp)
      list.forEachWithin(ps, i, re2, [&, &k = k, inverseRe = inverseRe, rho0 = rho0, gx = gx, gy = gy](std::size_t j, double dx, double dy, double r2) {
        const Kind kj = ps.kind[j];
        if (kj == Kind::Storage) return;
        double w = kernelWeightInside(r2, inverseRe);
        double e;  // the divergence's pair weight
        if constexpr (slope) {
          e = kernelSlopeOverDistance(r2, inverseRe);
        } else {
          e = w / r2;
        }
        const bool solid = kj == Kind::Wall || kj == Kind::Dummy;
        if constexpr (weighted) {
          w *= k.weightOf(kj);
          e *= k.weightOf(kj);
        }
        const double du = solid ? -ui : ps.u[j] - ui, dv = solid ? -vi : ps.v[j] - vi;
        divergence += (du * dx + dv * dy) * e;
        if (!solid) laplacian += (pOld[j] - pi - rho0 * (gx * dx + gy * dy)) * w;
      });
      ps.p[i] = s.eos.limitTension(
          pi + dt * (-compressibility * divergenceScale * divergence + diffusivity * laplacianScale * laplacian));
    }
  }, s.slopeDivergence, k.solidWeight != 1.0);
}

}  // namespace wcmps
