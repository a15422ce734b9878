// The wall particles' pressure (physics/wall_pressure.hpp): the extrapolated wall
// pressure against rho g h under still water, the fitted one against a pressure field
// whose gradient differs from the hydrostatic one.
#include "wcmps/kernel.hpp"
#include "wcmps/neighbour_list.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/physics/pressure_term.hpp"
#include "wcmps/physics/wall_pressure.hpp"
#include "particle_block.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace wcmps;

namespace {
using test::kDl;
using test::makeScene;
using test::Scene;
}  // namespace

TEST(WallPressure, ExtrapolatedWallPressureIsHydrostaticUnderStillWater) {
  // Still water of depth H over the wall line y = 0: p_f = rho g (H - y_f) exactly,
  // so the wall particle dl/2 below the line must carry rho g (H + dl/2).
  Scene s = makeScene(16, 10, 0.0, true, 0.5 * kDl);
  const double rho0 = 1000.0, g = 9.81, surface = 10 * kDl;
  for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.p[i] = s.ps.isFluid(i) ? rho0 * g * (surface - s.ps.y[i]) : -1.0;
  extrapolateWallPressure(s.ps, s.list, s.k, rho0, Vec2(0.0, -g), true, WallExtension::Hydrostatic);
  int walls = 0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    if (s.ps.kind[i] == Kind::Dummy) {
      EXPECT_EQ(s.ps.p[i], -1.0) << "dummies are left alone";
    }
    if (s.ps.kind[i] != Kind::Wall) continue;
    const bool covered = s.ps.x[i] > 2.0 * kDl && s.ps.x[i] < 13.0 * kDl;
    if (covered) {
      EXPECT_NEAR(s.ps.p[i], rho0 * g * (surface + 0.5 * kDl), 1e-9);
    }
    if (s.ps.x[i] < -2.5 * kDl) {
      EXPECT_EQ(s.ps.p[i], 0.0) << "no fluid neighbour: no pressure";
    }
    ++walls;
  }
  EXPECT_GT(walls, 16);
}

TEST(WallPressure, FittedWallPressureReadsTheFluidsGradient) {
  // The preset's radius (3.5 dl) over three dummy layers, every layer's list built.
  Scene s = makeScene(16, 10, 0.0, true, 0.5 * kDl);
  s.k.reDensity = 3.5 * kDl;
  s.list.build(s.ps, s.grid, s.grid.cellSize(), true);
  const double rho0 = 1000.0, g = 9.81, surface = 10 * kDl;
  // The solid particles within r_e of the fluid (the deepest layer, 4 dl below the first
  // row, has no fluid neighbour), away from the block's ends.
  const auto covered = [&](std::size_t i) {
    return (s.ps.kind[i] == Kind::Wall || s.ps.kind[i] == Kind::Dummy) && s.ps.y[i] > -3.0 * kDl &&
           s.ps.x[i] > 4.0 * kDl && s.ps.x[i] < 11.0 * kDl;
  };
  // Still water: the fit and its hydrostatic prior agree, so every layer is exact.
  for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.p[i] = s.ps.isFluid(i) ? rho0 * g * (surface - s.ps.y[i]) : -1.0;
  extrapolateWallPressure(s.ps, s.list, s.k, rho0, Vec2(0.0, -g), false, WallExtension::Fit);
  int layers = 0;
  for (std::size_t i = 0; i < s.ps.size(); ++i)
    if (covered(i)) {
      EXPECT_NEAR(s.ps.p[i], rho0 * g * (surface - s.ps.y[i]), 1e-9 * rho0 * g * surface) << "y = " << s.ps.y[i];
      ++layers;
    }
  EXPECT_EQ(layers, 3 * 6);
  // A pressure falling three times faster towards the wall than the hydrostatic one, with
  // a gradient along it (the crest's centripetal drop): the wall layer reads it from the
  // fluid, which the hydrostatic extension cannot.
  const auto field = [&](double x, double y) { return rho0 * g * (surface + 0.5 * x - 3.0 * y); };
  double fitError = 0.0, hydrostaticError = 0.0;
  for (const WallExtension e : {WallExtension::Fit, WallExtension::Hydrostatic}) {
    for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.p[i] = s.ps.isFluid(i) ? field(s.ps.x[i], s.ps.y[i]) : -1.0;
    extrapolateWallPressure(s.ps, s.list, s.k, rho0, Vec2(0.0, -g), false, e);
    double& error = e == WallExtension::Fit ? fitError : hydrostaticError;
    for (std::size_t i = 0; i < s.ps.size(); ++i)
      if (covered(i) && s.ps.kind[i] == Kind::Wall) error = std::max(error, std::abs(s.ps.p[i] - field(s.ps.x[i], s.ps.y[i])));
  }
  // What remains is the hold towards rho0 g (l^2 against the rows' spread across the wall).
  EXPECT_LT(fitError, hydrostaticError / 3.0) << "hydrostatic extension's error " << hydrostaticError;
}
