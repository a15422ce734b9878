#include "wcmps/physics/viscous_term.hpp"

#include "wcmps/kernel.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/physics/sps.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps {

double computeEffectiveViscosity(const Particles& ps, const NeighbourGrid& grid, const OperatorConstants& k,
                                 const ViscositySettings& s, Scratch& scratch) {
  const auto count = static_cast<long>(grid.activeCount());
  double nuMax = s.molecular;
  const double scale = kDimensions / k.density.n0;
#pragma omp parallel for schedule(static) reduction(max : nuMax)
  for (long i = 0; i < count; ++i) {
    if (!ps.isFluid(static_cast<std::size_t>(i))) continue;
    double nu = s.molecular;
    if (s.sps) {
      const auto ii = static_cast<std::size_t>(i);
      const double ui = ps.u[ii], vi = ps.v[ii];
      VelocityGradient g;
      grid.forEachNeighbour(ps, ii, ps.x[ii], ps.y[ii], k.reDensity, [&](std::size_t j, double dx, double dy, double r2) {
        if (ps.kind[j] == Kind::Storage) return;
        const double f = kernelWeight(std::sqrt(r2), k.reDensity) / r2;
        const double du = ps.u[j] - ui, dv = ps.v[j] - vi;
        g.dudx += du * dx * f;
        g.dudy += du * dy * f;
        g.dvdx += dv * dx * f;
        g.dvdy += dv * dy * f;
      });
      g.dudx *= scale, g.dudy *= scale, g.dvdx *= scale, g.dvdy *= scale;
      nu += smagorinskyViscosity(g, s.smagorinsky, k.spacing);
    }
    scratch.nuEff[static_cast<std::size_t>(i)] = nu;
    nuMax = std::max(nuMax, nu);
  }
  return nuMax;
}

void viscousAcceleration(const Particles& ps, const NeighbourGrid& grid, const OperatorConstants& k, Scratch& scratch) {
  const auto count = static_cast<long>(grid.activeCount());
  const double scale = 2.0 * kDimensions / (k.laplacian.lambda * k.laplacian.n0);
  const double re = k.reLaplacian;
#pragma omp parallel for schedule(static)
  for (long il = 0; il < count; ++il) {
    const auto i = static_cast<std::size_t>(il);
    if (!ps.isFluid(i)) continue;
    const double ui = ps.u[i], vi = ps.v[i], nui = scratch.nuEff[i];
    double sx = 0.0, sy = 0.0;
    grid.forEachNeighbour(ps, i, ps.x[i], ps.y[i], re, [&](std::size_t j, double, double, double r2) {
      const Kind kj = ps.kind[j];
      if (kj == Kind::Storage) return;
      const double nuij = kj == Kind::Fluid ? 0.5 * (nui + scratch.nuEff[j]) : nui;
      const double w = nuij * kernelWeight(std::sqrt(r2), re);
      sx += (ps.u[j] - ui) * w;
      sy += (ps.v[j] - vi) * w;
    });
    scratch.ax[i] = scale * sx;
    scratch.ay[i] = scale * sy;
  }
}

}  // namespace wcmps
