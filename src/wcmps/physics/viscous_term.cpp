#include "wcmps/physics/viscous_term.hpp"

#include "wcmps/kernel.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/physics/sps.hpp"
#include "wcmps/sweep_options.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps {

double computeEffectiveViscosity(const Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                                 const ViscositySettings& s, Scratch& scratch, const std::vector<SolidShare>* solid) {
  const auto count = static_cast<long>(list.count());
  double nuMax = s.molecular;
  const double scale = kDimensions / k.density.n0, inverseRe = 1.0 / k.reDensity, re2 = k.reDensity * k.reDensity;
  withKernel(k.shape, [&](auto kernel) { withOption(k.solidWeight != 1.0, [&](auto weighted) {
    using Weight = decltype(kernel);
    double largest = s.molecular;
#pragma omp parallel for schedule(static) reduction(max : largest)
    for (long i = 0; i < count; ++i) {
      if (!ps.isFluid(static_cast<std::size_t>(i))) continue;
      double nu = s.molecular;
      if (s.sps) {
        const auto ii = static_cast<std::size_t>(i);
        const double ui = ps.u[ii], vi = ps.v[ii];
        VelocityGradient g;
        // init-captures for clang (sweep_options.hpp)
        list.forEachWithin(ps, ii, re2, [&, inverseRe = inverseRe](std::size_t j, double dx, double dy, double r2) {
          double f = Weight::inside(r2, inverseRe) / r2;
          if constexpr (weighted) f *= k.weightOf(ps.kind[j]);
          const double du = ps.u[j] - ui, dv = ps.v[j] - vi;
          g.dudx += du * dx * f;
          g.dudy += du * dy * f;
          g.dvdx += dv * dx * f;
          g.dvdy += dv * dy * f;
        });
        if (solid) {
          const SolidShare& w = (*solid)[ii];
          g.dudx -= ui * w.gx, g.dudy -= ui * w.gy, g.dvdx -= vi * w.gx, g.dvdy -= vi * w.gy;
        }
        g.dudx *= scale, g.dudy *= scale, g.dvdx *= scale, g.dvdy *= scale;
        nu += smagorinskyViscosity(g, s.smagorinsky, k.spacing);
      }
      scratch.nuEff[static_cast<std::size_t>(i)] = nu;
      largest = std::max(largest, nu);
    }
    nuMax = largest;
  }); });
  return nuMax;
}

void viscousAcceleration(const Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                         const ViscositySettings& s, double dt, Scratch& scratch, const std::vector<SolidShare>* solid) {
  const auto count = static_cast<long>(list.count());
  const double scale = 2.0 * kDimensions / (k.laplacian.lambda * k.laplacian.n0);
  const double re = k.reLaplacian, re2 = re * re, inverseRe = 1.0 / re, dl = k.spacing;
  const bool wallLaw = s.wallLaw.enabled();
  withKernel(k.shape, [&](auto kernel) {
  using Weight = decltype(kernel);
#pragma omp parallel for schedule(static)
  for (long il = 0; il < count; ++il) {
    const auto i = static_cast<std::size_t>(il);
    if (!ps.isFluid(i)) continue;
    const double ui = ps.u[i], vi = ps.v[i], nui = scratch.nuEff[i];
    double fx = 0.0, fy = 0.0;  // fluid and inflow neighbours
    double wx = 0.0, wy = 0.0;  // wall and dummy neighbours (no slip)
    std::size_t nearestWall = ps.size();
    double nearestR2 = 2.25 * dl * dl;  // (1.5 dl)^2
    // init-captures for clang (sweep_options.hpp)
    list.forEachWithin(ps, i, re2, [&, inverseRe = inverseRe](std::size_t j, double, double, double r2) {
      const Kind kj = ps.kind[j];
      const bool solid = kj == Kind::Wall || kj == Kind::Dummy;
      const double nuij = kj == Kind::Fluid ? 0.5 * (nui + scratch.nuEff[j]) : nui;
      const double w = nuij * Weight::inside(r2, inverseRe);
      (solid ? wx : fx) += (ps.u[j] - ui) * w;
      (solid ? wy : fy) += (ps.v[j] - vi) * w;
      if (kj == Kind::Wall && r2 < nearestR2) {
        nearestR2 = r2;
        nearestWall = j;
      }
    });
    wx *= k.solidWeight;  // each wall or dummy particle weighs 1 / wall_subdivision
    wy *= k.solidWeight;
    // The wall's normal and the particle's distance from the wall line, and from where the
    // first wall particles stand (that much deeper): the nearest wall particle's, or the solid's.
    bool nearWall = nearestWall < ps.size();
    double nx = 0.0, ny = 0.0, y = 0.0, fromParticle = 0.0;
    if (solid) {
      const SolidShare& w = (*solid)[i];
      wx -= ui * nui * w.nLaplacian;
      wy -= vi * nui * w.nLaplacian;
      nearWall = w.nearWall();
      nx = w.nx, ny = w.ny, y = w.distance;
      fromParticle = y + s.wallDepth;
    } else if (nearWall) {
      nx = ps.nx[nearestWall], ny = ps.ny[nearestWall];
      fromParticle = (ps.x[i] - ps.x[nearestWall]) * nx + (ps.y[i] - ps.y[nearestWall]) * ny;
      y = fromParticle - s.wallDepth;  // from the wall line
    }
    double ax = scale * (fx + wx), ay = scale * (fy + wy);
    if (wallLaw && nearWall) {
      if (y > 0.0 && fromParticle < 1.5 * dl) {
        const double tx = -ny, ty = nx;
        const double ut = ui * tx + vi * ty;
        const double speed = std::abs(ut);
        const double uTau = s.wallLaw.frictionVelocity(speed, y, s.molecular);
        // -gamma u_t over the step with gamma held (viscous_term.hpp).
        const double gamma = speed > 0.0 ? uTau * uTau / (speed * dl) : 0.0;
        const double shear = dt > 0.0 ? ut * std::expm1(-gamma * dt) / dt : -gamma * ut;
        ax = scale * fx + shear * tx;
        ay = scale * fy + shear * ty;
      }
    }
    scratch.ax[i] = ax;
    scratch.ay[i] = ay;
  }
  });
}

}  // namespace wcmps
