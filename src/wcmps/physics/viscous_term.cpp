#include "wcmps/physics/viscous_term.hpp"

#include "wcmps/kernel.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/pair_sweep.hpp"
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
  // The velocity gradient's pair term (u_j - u_i) r_ij^T is the same seen from j: each pair
  // once (pair_sweep.hpp), to each side that is fluid.
  PairSums& sums = scratch.pairs;
  if (s.sps) sums.clear(static_cast<std::size_t>(count));
  std::vector<PairSum>& gradients = sums.sum;  // a, b, c, d: du/dx, du/dy, dv/dx, dv/dy
  withKernel(k.shape, [&](auto kernel) { withOption(k.solidWeight != 1.0, [&](auto weighted) {
    using Weight = decltype(kernel);
    if (s.sps)
      forEachInPairOrder(list, [&, inverseRe = inverseRe, re2 = re2](std::size_t i) {
        const Kind ki = ps.kind[i];
        const bool fluidI = ki == Kind::Fluid;
        const double ui = ps.u[i], vi = ps.v[i];
        VelocityGradient g;
        forEachPairFrom(ps, list, i, re2, [&](std::size_t j, double dx, double dy, double r2) {
          const Kind kj = ps.kind[j];
          const bool fluidJ = kj == Kind::Fluid;
          if (!fluidI && !fluidJ) return;
          const double f = Weight::inside(r2, inverseRe) / r2;
          const double du = ps.u[j] - ui, dv = ps.v[j] - vi;
          if (fluidI) {
            const double fi = weighted ? f * k.weightOf(kj) : f;
            g.dudx += du * dx * fi;
            g.dudy += du * dy * fi;
            g.dvdx += dv * dx * fi;
            g.dvdy += dv * dy * fi;
          }
          if (fluidJ) {
            const double fj = weighted ? f * k.weightOf(ki) : f;
            PairSum& gj = gradients[j];
            gj.a += du * dx * fj;
            gj.b += du * dy * fj;
            gj.c += dv * dx * fj;
            gj.d += dv * dy * fj;
          }
        });
        if (!fluidI) return;
        PairSum& gi = gradients[i];
        gi.a += g.dudx;
        gi.b += g.dudy;
        gi.c += g.dvdx;
        gi.d += g.dvdy;
      });
    double largest = s.molecular;
#pragma omp parallel for schedule(static) reduction(max : largest)
    for (long i = 0; i < count; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      if (!ps.isFluid(ii)) continue;
      double nu = s.molecular;
      if (s.sps) {
        const double ui = ps.u[ii], vi = ps.v[ii];
        const PairSum& sum = gradients[ii];
        VelocityGradient g{.dudx = sum.a, .dudy = sum.b, .dvdx = sum.c, .dvdy = sum.d};
        if (solid) {
          const SolidShare& w = (*solid)[ii];
          g.dudx -= ui * w.gx, g.dudy -= ui * w.gy, g.dvdx -= vi * w.gx, g.dvdy -= vi * w.gy;
        }
        g.dudx *= scale, g.dudy *= scale, g.dvdx *= scale, g.dvdy *= scale;
        nu += smagorinskyViscosity(g, s.smagorinsky, k.spacing);
      }
      scratch.nuEff[ii] = nu;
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
  // The Laplacian's pair term nu_ij (u_j - u_i) W_ij is the opposite seen from j: each pair
  // once (pair_sweep.hpp), to each side that is fluid, with each one's nearest wall particle.
  PairSums& sums = scratch.pairs;
  const double nearWallR2 = 2.25 * dl * dl;  // (1.5 dl)^2
  // a, b: fluid and inflow neighbours; c, d: wall and dummy neighbours (no slip)
  sums.clear(static_cast<std::size_t>(count));
  std::vector<PairSum>& laplacians = sums.sum;
  std::vector<std::uint32_t>& nearestWalls = sums.index;
  std::vector<double>& nearestR2s = scratch.ax;  // the ax, ay written at the end
  fillOnAllThreads(nearestWalls, static_cast<std::size_t>(count), static_cast<std::uint32_t>(ps.size()));
  fillOnAllThreads(nearestR2s, static_cast<std::size_t>(count), nearWallR2);
  withKernel(k.shape, [&](auto kernel) {
  using Weight = decltype(kernel);
  forEachInPairOrder(list, [&, inverseRe = inverseRe, re2 = re2](std::size_t i) {
    const Kind ki = ps.kind[i];
    const bool fluidI = ki == Kind::Fluid, solidI = isSolid(ki);
    const double ui = ps.u[i], vi = ps.v[i], nui = scratch.nuEff[i];
    double fx = 0.0, fy = 0.0, wx = 0.0, wy = 0.0;
    std::size_t nearestWall = ps.size();
    double nearestR2 = nearWallR2;
    forEachPairFrom(ps, list, i, re2, [&](std::size_t j, double, double, double r2) {
      const Kind kj = ps.kind[j];
      const bool fluidJ = kj == Kind::Fluid;
      if (!fluidI && !fluidJ) return;
      const double W = Weight::inside(r2, inverseRe);
      const double du = ps.u[j] - ui, dv = ps.v[j] - vi;
      if (fluidI) {
        const bool solid = isSolid(kj);
        const double nuij = fluidJ ? 0.5 * (nui + scratch.nuEff[j]) : nui;
        const double w = nuij * W;
        (solid ? wx : fx) += du * w;
        (solid ? wy : fy) += dv * w;
        if (kj == Kind::Wall && r2 < nearestR2) {
          nearestR2 = r2;
          nearestWall = j;
        }
      }
      if (fluidJ) {
        const double nuj = scratch.nuEff[j];
        const double w = (fluidI ? 0.5 * (nui + nuj) : nuj) * W;
        PairSum& lj = laplacians[j];
        (solidI ? lj.c : lj.a) -= du * w;
        (solidI ? lj.d : lj.b) -= dv * w;
        // the first of equally near ones in index order, as from j's own list
        if (ki == Kind::Wall && r2 < nearestR2s[j]) {
          nearestR2s[j] = r2;
          nearestWalls[j] = static_cast<std::uint32_t>(i);
        }
      }
    });
    if (!fluidI) return;
    PairSum& li = laplacians[i];
    li.a += fx;
    li.b += fy;
    li.c += wx;
    li.d += wy;
    if (nearestR2 < nearestR2s[i]) {
      nearestR2s[i] = nearestR2;
      nearestWalls[i] = static_cast<std::uint32_t>(nearestWall);
    }
  });
#pragma omp parallel for schedule(static)
  for (long il = 0; il < count; ++il) {
    const auto i = static_cast<std::size_t>(il);
    if (!ps.isFluid(i)) continue;
    const double ui = ps.u[i], vi = ps.v[i], nui = scratch.nuEff[i];
    const double fx = laplacians[i].a, fy = laplacians[i].b;
    double wx = laplacians[i].c, wy = laplacians[i].d;
    const std::size_t nearestWall = nearestWalls[i];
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
