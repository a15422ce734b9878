// The viscous sweep (physics/viscous_term.hpp) against nu <lap u> (11) of operators.hpp
// on a jittered lattice next to a wall with dummy layers, and its wall-law branch against
// the log law (23) itself (physics/wall_law.hpp).
#include "wcmps/kernel.hpp"
#include "wcmps/neighbour_list.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/physics/viscous_term.hpp"
#include "wcmps/physics/wall_law.hpp"
#include "particle_block.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace wcmps;

namespace {
using test::kDl;
using test::makeScene;
using test::relativeDifference;
using test::Scene;
constexpr double kDt = 1e-4;  // s
}  // namespace

TEST(ViscousTerm, ViscousAccelerationIsNuTimesTheLaplacian) {
  for (const bool withWall : {false, true}) {
    Scene s = makeScene(16, 12, 0.2, withWall);
    const ViscositySettings visc{1.0e-3, false, 0.18, {}, 0.0};
    for (std::size_t i = 0; i < s.ps.size(); ++i)
      if (s.ps.isFluid(i)) {
        s.ps.u[i] = 0.3 + 4.0 * s.ps.y[i] * s.ps.y[i] + s.ps.x[i];
        s.ps.v[i] = -0.2 * s.ps.x[i] * s.ps.y[i];
      }  // walls and dummies keep u = 0: no slip
    computeEffectiveViscosity(s.ps, s.list, s.k, visc, s.scratch);
    viscousAcceleration(s.ps, s.list, s.k, visc, kDt, s.scratch);
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      if (!s.ps.isFluid(i)) continue;
      EXPECT_DOUBLE_EQ(s.scratch.nuEff[i], visc.molecular);
      const double lu = laplacian(s.ps, s.grid, i, s.ps.u.data(), s.k.reLaplacian, s.k.laplacian.n0, s.k.laplacian.lambda);
      const double lv = laplacian(s.ps, s.grid, i, s.ps.v.data(), s.k.reLaplacian, s.k.laplacian.n0, s.k.laplacian.lambda);
      EXPECT_LT(relativeDifference(Vec2(s.scratch.ax[i], s.scratch.ay[i]), visc.molecular * Vec2(lu, lv)), 1e-12);
    }
  }
}

TEST(ViscousTerm, WallLawBranchAppliesTheLogLawShearToTheFirstRow) {
  // Both layouts: wall particles on the wall line (depth 0) or dl/2 behind it.
  for (const double depth : {0.0, 0.5 * kDl}) {
    Scene s = makeScene(16, 8, 0.0, true, depth);
    ViscositySettings law{1.0e-6, false, 0.18, WallLawSettings{true, 0.41, 5.2}, depth};
    ViscositySettings plain = law;
    plain.wallLaw = WallLawSettings{};  // off
    for (std::size_t i = 0; i < s.ps.size(); ++i)
      if (s.ps.isFluid(i)) s.ps.u[i] = 0.5 + 2.0 * s.ps.y[i];
    computeEffectiveViscosity(s.ps, s.list, s.k, law, s.scratch);
    viscousAcceleration(s.ps, s.list, s.k, plain, kDt, s.scratch);
    const std::vector<double> plainAx = s.scratch.ax;
    viscousAcceleration(s.ps, s.list, s.k, law, kDt, s.scratch);
    const double scale = 2.0 * kDimensions / (s.k.laplacian.lambda * s.k.laplacian.n0);
    int firstRow = 0;
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      if (!s.ps.isFluid(i)) continue;
      const double yLine = s.ps.y[i];  // the wall line is y = 0 in both layouts
      if (s.ps.y[i] + depth > 1.5 * kDl) {
        EXPECT_DOUBLE_EQ(s.scratch.ax[i], plainAx[i]) << "rows above the first keep the Laplacian";
        continue;
      }
      ++firstRow;
      EXPECT_NEAR(yLine, depth > 0.0 ? 0.5 * kDl : kDl, 1e-12);
      // The law itself: u / u_tau = ln(y u_tau / nu) / kappa + C+, solved here by bisection.
      const double u = s.ps.u[i];
      double lo = 1e-6, hi = u;
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (u / mid - std::log(yLine * mid / 1.0e-6) / 0.41 - 5.2 > 0.0 ? lo : hi) = mid;
      }
      const double uTau = 0.5 * (lo + hi);
      EXPECT_NEAR(law.wallLaw.frictionVelocity(u, yLine, 1.0e-6), uTau, 1e-9 * uTau);
      // Fluid neighbours' Laplacian part, plus the wall shear -u_tau^2 / dl along x, taken
      // over the step as the drag it is: u e^{-gamma dt}, gamma = u_tau^2 / (u dl).
      double fluidPart = 0.0;
      s.grid.forEachNeighbour(s.ps, i, s.ps.x[i], s.ps.y[i], s.k.reLaplacian, [&](std::size_t j, double, double, double r2) {
        if (s.ps.isFluid(j)) fluidPart += law.molecular * (s.ps.u[j] - u) * kernelWeight(std::sqrt(r2), s.k.reLaplacian);
      });
      const double gamma = uTau * uTau / (u * kDl);
      const double shear = -u * (1.0 - std::exp(-gamma * kDt)) / kDt;
      EXPECT_NEAR(s.scratch.ax[i], scale * fluidPart + shear, 1e-9 * uTau * uTau / kDl);
      EXPECT_NEAR(shear, -uTau * uTau / kDl, 1e-3 * uTau * uTau / kDl) << "the first row: gamma dt is small";
      EXPECT_NEAR(s.scratch.ay[i], 0.0, 1e-12);
    }
    EXPECT_EQ(firstRow, 16);
  }
}

// A particle that has come to the wall line (y = 1e-10 m; one on the 60 degree ogee's apron
// came to 2e-9 m at 3.8 m/s): the sublayer's drag nu / (y dl) times the step is 10 or more,
// and the shear stops the particle's slip within the step instead of turning it back (the
// explicit shear would send it back at (gamma dt - 1) times its speed).
TEST(ViscousTerm, WallLawShearNeverTurnsAParticleBack) {
  const double depth = 0.5 * kDl;
  Scene s = makeScene(16, 8, 0.0, true, depth);
  const ViscositySettings law{1.0e-6, false, 0.18, WallLawSettings{true, 0.41, 5.2}, depth};
  std::size_t near = s.ps.size();
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    if (!s.ps.isFluid(i)) continue;
    s.ps.u[i] = 3.8;
    if (near == s.ps.size() && s.ps.y[i] < kDl && std::abs(s.ps.x[i] - 8 * kDl) < 0.1 * kDl) near = i;
  }
  ASSERT_LT(near, s.ps.size());
  s.ps.y[near] = 1e-10;  // on the wall line, the wall particles half a spacing below
  s.grid.update(s.ps);
  s.list.build(s.ps, s.grid, s.k.reLaplacian + kDl);
  computeEffectiveViscosity(s.ps, s.list, s.k, law, s.scratch);
  for (const double dt : {1e-5, 7.6e-5, 1e-3}) {
    viscousAcceleration(s.ps, s.list, s.k, law, dt, s.scratch);
    std::size_t i = 0;
    while (!(s.ps.isFluid(i) && s.ps.y[i] == 1e-10)) ++i;  // the list build sorted the particles
    const double uAfter = s.ps.u[i] + dt * s.scratch.ax[i];
    EXPECT_GE(uAfter, 0.0) << "dt " << dt << ": turned back";
    EXPECT_LT(uAfter, 0.01 * s.ps.u[i]) << "dt " << dt << ": the sublayer's drag stops the slip";
  }
}
