#include "wcmps/physics/pressure_evolution.hpp"

#include "wcmps/kernel.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/sweep_options.hpp"

namespace wcmps {

namespace {
// The divergence's pair weight: the conservative gradient's adjoint -W'/r, or the MPS W / r^2.
template <class Weight, class Slope>
double divergenceWeight(Slope, double r2, double inverseRe) noexcept {
  if constexpr (Slope::value) {
    return Weight::slopeOverDistance(r2, inverseRe);
  } else {
    return Weight::inside(r2, inverseRe) / r2;
  }
}
}  // namespace

void evolvePressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                    const PressureEvolutionSettings& s, double dt, const std::vector<double>& pOld,
                    const std::vector<SolidShare>* solid) {
  const auto count = static_cast<long>(list.count());
  const double n0 = k.density.n0, re = k.reDensity, re2 = re * re, inverseRe = 1.0 / re;
  const double divergenceScale = kDimensions / (s.slopeDivergence ? k.density.slope : n0);
  const double laplacianScale = 2.0 * kDimensions / (k.density.lambda * n0);
  const double rho0 = s.eos.rho0, c0 = s.eos.c0;
  const double bulkModulus = rho0 * c0 * c0;  // K = rho0 c0^2
  const double diffusivity = s.diffusion * 0.5 * re * c0;
  const double gx = s.gravity.x(), gy = s.gravity.y();
  const double sprayDensity = s.sprayFraction * n0;
  const bool relax = s.volumeRelaxation > 0.0;
  // The pressure the divergence term alone would give a particle whose n moved from n0 to n:
  // its rate is -rho0 c0^2 (scale) sum e_ij u_ij.r_ij = rho0 c0^2 (scale) dn/dt.
  const double volumePressure = bulkModulus * divergenceScale;
  // The relaxation time in units of the diffusion's time over the kernel, r_e^2 / nu_p.
  const double inverseRelaxation = relax && diffusivity > 0.0 ? diffusivity / (s.volumeRelaxation * re * re) : 0.0;
  withKernel(k.shape, [&](auto kernel) { withOptions([&](auto slope, auto weighted) {
    using Weight = decltype(kernel);
#pragma omp parallel for schedule(static)
    for (long il = 0; il < count; ++il) {
      const auto i = static_cast<std::size_t>(il);
      if (!ps.isFluid(i)) continue;
      const double ui = ps.u[i], vi = ps.v[i], pi = pOld[i];
      double divergence = 0.0, laplacian = 0.0;
      bool nearSurface = ps.surface[i] != 0;
      // diffusionInterior: no diffusion in a pair with a free-surface particle (pressure_evolution.hpp).
      const bool diffuses = !(s.diffusionInterior && ps.surface[i] != 0);
      // init-captures for clang (sweep_options.hpp)
      list.forEachWithin(ps, i, re2, [&, &k = k, inverseRe = inverseRe, rho0 = rho0, gx = gx, gy = gy, diffuses = diffuses](std::size_t j, double dx, double dy, double r2) {
        const Kind kj = ps.kind[j];
        if (kj == Kind::Storage) return;
        double w = Weight::inside(r2, inverseRe);
        double e = divergenceWeight<Weight>(slope, r2, inverseRe);
        const bool solid = kj == Kind::Wall || kj == Kind::Dummy;
        if constexpr (weighted) {
          w *= k.weightOf(kj);
          e *= k.weightOf(kj);
        }
        const double du = solid ? -ui : ps.u[j] - ui, dv = solid ? -vi : ps.v[j] - vi;
        divergence += (du * dx + dv * dy) * e;
        if (kj == Kind::Fluid) {
          const bool surfaceNeighbour = ps.surface[j] != 0;
          if (diffuses && !(s.diffusionInterior && surfaceNeighbour)) laplacian += (pOld[j] - pi - rho0 * (gx * dx + gy * dy)) * w;
          nearSurface = nearSurface || surfaceNeighbour;
        }
      });
      if (solid) divergence -= ui * (*solid)[i].sx + vi * (*solid)[i].sy;
      double rate = -bulkModulus * divergenceScale * divergence + diffusivity * laplacianScale * laplacian;
      if (relax && !nearSurface) rate += (volumePressure * (ps.n[i] - n0) - pi) * inverseRelaxation;
      // Spray (settings.sprayFraction, pressure_evolution.hpp): the atmosphere's pressure.
      ps.p[i] = ps.n[i] < sprayDensity ? 0.0 : s.eos.limitTension(pi + dt * rate);
    }
  }, s.slopeDivergence, k.solidWeight != 1.0); });
}

void addCorrectionDivergence(Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                             const PressureEvolutionSettings& s, double dt, Scratch& scratch,
                             const std::vector<SolidShare>* solid) {
  const std::vector<double>& ax = scratch.px;
  const std::vector<double>& ay = scratch.py;
  const auto count = static_cast<long>(list.count());
  const double re = k.reDensity, re2 = re * re, inverseRe = 1.0 / re;
  const double divergenceScale = kDimensions / (s.slopeDivergence ? k.density.slope : k.density.n0);
  const double factor = -s.eos.rho0 * s.eos.c0 * s.eos.c0 * dt * dt * divergenceScale;
  // The new pressures go to a copy: a sweep reads its neighbours' old values.
  std::vector<double>& added = scratch.pAdded;
  added.assign(ps.size(), 0.0);
  withKernel(k.shape, [&](auto kernel) { withOptions([&](auto slope, auto weighted) {
    using Weight = decltype(kernel);
#pragma omp parallel for schedule(static)
    for (long il = 0; il < count; ++il) {
      const auto i = static_cast<std::size_t>(il);
      if (!ps.isFluid(i)) continue;
      const double axi = ax[i], ayi = ay[i];
      double divergence = 0.0;
      // init-captures for clang (sweep_options.hpp)
      list.forEachWithin(ps, i, re2, [&, &k = k, inverseRe = inverseRe](std::size_t j, double dx, double dy, double r2) {
        const Kind kj = ps.kind[j];
        if (kj == Kind::Storage) return;
        double e = divergenceWeight<Weight>(slope, r2, inverseRe);
        if constexpr (weighted) e *= k.weightOf(kj);
        const bool moved = kj == Kind::Fluid;
        const double du = moved ? ax[j] - axi : -axi, dv = moved ? ay[j] - ayi : -ayi;
        divergence += (du * dx + dv * dy) * e;
      });
      if (solid) divergence -= axi * (*solid)[i].sx + ayi * (*solid)[i].sy;
      added[i] = factor * divergence;
    }
  }, s.slopeDivergence, k.solidWeight != 1.0); });
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.isFluid(i)) ps.p[i] = s.eos.limitTension(ps.p[i] + added[i]);
}

}  // namespace wcmps
