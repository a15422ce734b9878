#include "wcmps/physics/pressure_term.hpp"

#include "wcmps/kernel.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/physics/free_surface.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps {

double numberDensityAndPressure(Particles& ps, const NeighbourGrid& grid, const OperatorConstants& k,
                                const EquationOfState& eos, double beta) {
  const auto count = static_cast<long>(grid.activeCount());
  const double n0 = k.density.n0, re = k.reDensity;
  double maxError = 0.0;
#pragma omp parallel for schedule(static) reduction(max : maxError)
  for (long il = 0; il < count; ++il) {
    const auto i = static_cast<std::size_t>(il);
    const Kind ki = ps.kind[i];
    if (ki != Kind::Fluid && ki != Kind::Wall && ki != Kind::InflowFixed) continue;  // the buffer's p is prescribed
    double n = 0.0;
    grid.forEachNeighbour(ps, i, ps.x[i], ps.y[i], re, [&](std::size_t j, double, double, double r2) {
      if (ps.kind[j] != Kind::Storage) n += kernelWeight(std::sqrt(r2), re);
    });
    ps.n[i] = n;
    const bool surface = isFreeSurface(n, n0, beta);
    ps.surface[i] = surface ? 1 : 0;
    ps.p[i] = surface ? 0.0 : eos.pressure(n, n0);
    if (ki == Kind::Fluid && !surface) maxError = std::max(maxError, std::abs(n / n0 - 1.0));
  }
  return maxError;
}

void pressureAcceleration(const Particles& ps, const NeighbourGrid& grid, const OperatorConstants& k, double rho0,
                          PressureGradientForm form, Scratch& scratch) {
  const auto count = static_cast<long>(grid.activeCount());
  const double re = k.reDensity;
  const double scale = -kDimensions / (k.density.n0 * rho0);

#pragma omp parallel for schedule(static)
  for (long il = 0; il < count; ++il) {
    const auto i = static_cast<std::size_t>(il);
    if (!ps.isFluid(i)) continue;
    double pMin = ps.p[i];
    double s1x = 0.0, s1y = 0.0, s0x = 0.0, s0y = 0.0;
    grid.forEachNeighbour(ps, i, ps.x[i], ps.y[i], re, [&](std::size_t j, double dx, double dy, double r2) {
      const Kind kj = ps.kind[j];
      if (kj == Kind::Dummy || kj == Kind::Storage) return;
      const double e = kernelWeight(std::sqrt(r2), re) / r2;
      const double pj = ps.p[j];
      s1x += pj * dx * e;
      s1y += pj * dy * e;
      s0x += dx * e;
      s0y += dy * e;
      pMin = std::min(pMin, pj);
    });
    // sum (p_j - pRef) e_ij: pRef = p^ (min), p_i (difference) or -p_i (symmetric).
    const double pRef = form == PressureGradientForm::Minimum      ? pMin
                        : form == PressureGradientForm::Difference ? ps.p[i]
                                                                   : -ps.p[i];
    scratch.px[i] = scale * (s1x - pRef * s0x);
    scratch.py[i] = scale * (s1y - pRef * s0y);
  }
}

}  // namespace wcmps
