// The solver's fused sweeps against the plain operators of operators.hpp, their
// reference: the pressure acceleration (physics/pressure_term.hpp) against
// -(1/rho0) <grad p> (9), the viscous acceleration (physics/viscous_term.hpp) against
// nu <lap u> (11), on a jittered lattice in open water and next to a wall with dummy
// layers; the wall-law branch against the log law (23) itself; the extrapolated wall
// pressure (physics/wall_pressure.hpp) against rho g h under still water.
#include "wcmps/kernel.hpp"
#include "wcmps/lattice_constants.hpp"
#include "wcmps/neighbour_list.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/physics/pressure_term.hpp"
#include "wcmps/physics/viscous_term.hpp"
#include "wcmps/physics/wall_law.hpp"
#include "wcmps/physics/wall_pressure.hpp"
#include "particle_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace wcmps;

namespace {
using test::kDl;
using test::makeScene;
using test::Scene;

double relativeDifference(const Vec2& a, const Vec2& b) { return (a - b).norm() / std::max(1e-300, b.norm()); }
}  // namespace

TEST(Sweeps, PressureAccelerationIsTheGradientOperator) {
  for (const bool withWall : {false, true}) {
    Scene s = makeScene(16, 12, 0.2, withWall);
    const double rho0 = 1000.0;
    for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.p[i] = s.ps.kind[i] == Kind::Dummy ? 0.0 : 500.0 + 3.0e4 * s.ps.x[i] - 9810.0 * s.ps.y[i] + 1.0e5 * s.ps.x[i] * s.ps.y[i];
    pressureAcceleration(s.ps, s.list, s.k, rho0, PressureSettings{.form = PressureGradientForm::Difference}, s.scratch);
    int checked = 0;
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      if (!s.ps.isFluid(i)) continue;
      // Dummy particles carry no pressure: the reference leaves them out too.
      const Vec2 g = gradient(s.ps, s.grid, i, s.ps.p.data(), s.k.reDensity, s.k.density.n0, Neighbours::NoDummy);
      EXPECT_LT(relativeDifference(Vec2(s.scratch.px[i], s.scratch.py[i]), -g / rho0), 1e-12) << "particle " << i;
      ++checked;
    }
    EXPECT_EQ(checked, 16 * 12);
  }
}

TEST(Sweeps, SymmetricAndMinimumFormsDifferFromTheGradientByTheirReference) {
  // sum (p_j - pRef) e_ij = sum (p_j - p_i) e_ij + (p_i - pRef) sum e_ij, with
  // pRef = -p_i (symmetric) or min(p_i, min_j p_j) (minimum); (d/n0) sum e_ij is the
  // gradient operator applied to a field that is 1 at every neighbour and 0 at i.
  Scene s = makeScene(14, 10, 0.25, true);
  const double rho0 = 1000.0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.p[i] = s.ps.kind[i] == Kind::Dummy ? 0.0 : 2000.0 - 9810.0 * s.ps.y[i] + 50.0 * std::sin(300.0 * s.ps.x[i]);
  for (const auto form : {PressureGradientForm::Symmetric, PressureGradientForm::Minimum}) {
    pressureAcceleration(s.ps, s.list, s.k, rho0, PressureSettings{.form = form}, s.scratch);
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      if (!s.ps.isFluid(i)) continue;
      double pMin = s.ps.p[i];
      std::vector<double> indicator(s.ps.size(), 1.0);
      indicator[i] = 0.0;
      s.grid.forEachNeighbour(s.ps, i, s.ps.x[i], s.ps.y[i], s.k.reDensity, [&](std::size_t j, double, double, double) {
        if (s.ps.kind[j] != Kind::Dummy) pMin = std::min(pMin, s.ps.p[j]);
      });
      const double pRef = form == PressureGradientForm::Symmetric ? -s.ps.p[i] : pMin;
      const Vec2 sumE = gradient(s.ps, s.grid, i, indicator.data(), s.k.reDensity, s.k.density.n0, Neighbours::NoDummy);
      const Vec2 g = gradient(s.ps, s.grid, i, s.ps.p.data(), s.k.reDensity, s.k.density.n0, Neighbours::NoDummy);
      const Vec2 expected = -(g + (s.ps.p[i] - pRef) * sumE) / rho0;
      EXPECT_LT(relativeDifference(Vec2(s.scratch.px[i], s.scratch.py[i]), expected), 1e-10) << "particle " << i;
    }
  }
}

TEST(Sweeps, ViscousAccelerationIsNuTimesTheLaplacian) {
  for (const bool withWall : {false, true}) {
    Scene s = makeScene(16, 12, 0.2, withWall);
    const ViscositySettings visc{1.0e-3, false, 0.18, {}, 0.0};
    for (std::size_t i = 0; i < s.ps.size(); ++i)
      if (s.ps.isFluid(i)) {
        s.ps.u[i] = 0.3 + 4.0 * s.ps.y[i] * s.ps.y[i] + s.ps.x[i];
        s.ps.v[i] = -0.2 * s.ps.x[i] * s.ps.y[i];
      }  // walls and dummies keep u = 0: no slip
    computeEffectiveViscosity(s.ps, s.list, s.k, visc, s.scratch);
    viscousAcceleration(s.ps, s.list, s.k, visc, s.scratch);
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      if (!s.ps.isFluid(i)) continue;
      EXPECT_DOUBLE_EQ(s.scratch.nuEff[i], visc.molecular);
      const double lu = laplacian(s.ps, s.grid, i, s.ps.u.data(), s.k.reLaplacian, s.k.laplacian.n0, s.k.laplacian.lambda);
      const double lv = laplacian(s.ps, s.grid, i, s.ps.v.data(), s.k.reLaplacian, s.k.laplacian.n0, s.k.laplacian.lambda);
      EXPECT_LT(relativeDifference(Vec2(s.scratch.ax[i], s.scratch.ay[i]), visc.molecular * Vec2(lu, lv)), 1e-12);
    }
  }
}

TEST(Sweeps, WallLawBranchAppliesTheLogLawShearToTheFirstRow) {
  // Both layouts: wall particles on the wall line (depth 0) or dl/2 behind it.
  for (const double depth : {0.0, 0.5 * kDl}) {
    Scene s = makeScene(16, 8, 0.0, true, depth);
    ViscositySettings law{1.0e-6, false, 0.18, WallLawSettings{true, 0.41, 5.2}, depth};
    ViscositySettings plain = law;
    plain.wallLaw = WallLawSettings{};  // off
    for (std::size_t i = 0; i < s.ps.size(); ++i)
      if (s.ps.isFluid(i)) s.ps.u[i] = 0.5 + 2.0 * s.ps.y[i];
    computeEffectiveViscosity(s.ps, s.list, s.k, law, s.scratch);
    viscousAcceleration(s.ps, s.list, s.k, plain, s.scratch);
    const std::vector<double> plainAx = s.scratch.ax;
    viscousAcceleration(s.ps, s.list, s.k, law, s.scratch);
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
      // Fluid neighbours' Laplacian part, plus the wall shear -u_tau^2 / dl along x.
      double fluidPart = 0.0;
      s.grid.forEachNeighbour(s.ps, i, s.ps.x[i], s.ps.y[i], s.k.reLaplacian, [&](std::size_t j, double, double, double r2) {
        if (s.ps.isFluid(j)) fluidPart += law.molecular * (s.ps.u[j] - u) * kernelWeight(std::sqrt(r2), s.k.reLaplacian);
      });
      EXPECT_NEAR(s.scratch.ax[i], scale * fluidPart - uTau * uTau / kDl, 1e-9 * uTau * uTau / kDl);
      EXPECT_NEAR(s.scratch.ay[i], 0.0, 1e-12);
    }
    EXPECT_EQ(firstRow, 16);
  }
}

TEST(Sweeps, ExtrapolatedWallPressureIsHydrostaticUnderStillWater) {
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

TEST(Sweeps, FittedWallPressureReadsTheFluidsGradient) {
  // The preset's radius (3.5 dl) over three dummy layers, every layer's list built.
  Scene s = makeScene(16, 10, 0.0, true, 0.5 * kDl);
  s.k.reDensity = 3.5 * kDl;
  s.list.build(s.ps, s.grid, s.grid.cellSize(), 128, true);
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

TEST(Sweeps, NormalOnlyWallForceHasNoTangentialPart) {
  // One fluid particle over a flat wall, at tangential offsets between two wall
  // particles, with the fluid's pressure gradient switched off (only the particle and
  // the wall): the pairwise wall force has a tangential part that changes sign with
  // the offset (a washboard that brakes a sliding row), the normal-only one none, and
  // the two agree on the normal part.
  for (const double offset : {0.1, 0.25, 0.4}) {
    Particles ps;
    ps.add(Kind::Fluid, Vec2(offset * kDl, 0.5 * kDl));
    for (int layer = 0; layer <= 3; ++layer)
      for (int i = -5; i <= 5; ++i) {
        ps.add(layer == 0 ? Kind::Wall : Kind::Dummy, Vec2(i * kDl, -(layer + 0.5) * kDl));
        if (layer == 0) ps.nx.back() = 0.0f, ps.ny.back() = 1.0f;
      }
    OperatorConstants k;
    k.spacing = kDl;
    k.reDensity = 2.1 * kDl;
    k.reLaplacian = 3.1 * kDl;
    k.density = latticeConstants(kDl, k.reDensity);
    k.laplacian = latticeConstants(kDl, k.reLaplacian);
    NeighbourGrid grid(Box{Vec2(-0.1, -0.1), Vec2(0.1, 0.1)}, k.reLaplacian + kDl);
    grid.update(ps);
    NeighbourList list;
    list.build(ps, grid, k.reLaplacian + kDl, 64);
    Scratch scratch;
    scratch.resize(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = 1000.0;
    std::size_t fluid = 0;
    while (!ps.isFluid(fluid)) ++fluid;
    pressureAcceleration(ps, list, k, 1000.0, PressureSettings{.form = PressureGradientForm::Symmetric}, scratch);
    const Vec2 pairwise(scratch.px[fluid], scratch.py[fluid]);
    pressureAcceleration(ps, list, k, 1000.0, PressureSettings{.form = PressureGradientForm::Symmetric, .wallNormalOnly = true}, scratch);
    const Vec2 normal(scratch.px[fluid], scratch.py[fluid]);
    EXPECT_GT(std::abs(pairwise.x()), 1e-3 * pairwise.y()) << "offset " << offset;
    EXPECT_EQ(normal.x(), 0.0) << "offset " << offset;
    EXPECT_NEAR(normal.y(), pairwise.y(), 1e-12 * pairwise.y()) << "offset " << offset;
    EXPECT_GT(normal.y(), 0.0);  // pushed off the wall
  }
}

TEST(Sweeps, SubdividedWallFillsTheKernelAsTheLatticeDoes) {
  // A fluid particle dl/2 above a flat wall line, wall layers at (k + 1/2) dl below it:
  // with 2 or 4 wall particles per spacing, each weighing 1/subdivision, the wall's
  // share of n is the one-per-spacing wall's averaged over where the particle sits
  // along it (within 1 %), and it no longer swings with that position.
  auto wallShare = [](int subdivision, double offset) {
    Particles ps;
    ps.add(Kind::Fluid, Vec2(offset * kDl, 0.5 * kDl));
    for (int layer = 0; layer <= 3; ++layer)
      for (int i = -6 * subdivision; i <= 6 * subdivision; ++i)
        ps.add(layer == 0 ? Kind::Wall : Kind::Dummy, Vec2((i + 0.5) * kDl / subdivision, -(layer + 0.5) * kDl));
    OperatorConstants k;
    k.spacing = kDl;
    k.reDensity = 2.1 * kDl;
    k.density = latticeConstants(kDl, k.reDensity);
    k.solidWeight = 1.0 / subdivision;
    double n = 0.0;
    for (std::size_t j = 1; j < ps.size(); ++j)
      n += kernelWeight((ps.position(j) - ps.position(0)).norm(), k.reDensity) * k.weightOf(ps.kind[j]);
    return n / k.density.n0;
  };
  double mean1 = 0.0, min1 = 1e9, max1 = -1e9;
  for (int m = 0; m < 20; ++m) {
    const double s = wallShare(1, m / 20.0);
    mean1 += s / 20.0, min1 = std::min(min1, s), max1 = std::max(max1, s);
  }
  for (const int subdivision : {2, 4}) {
    double min = 1e9, max = -1e9;
    for (int m = 0; m < 20; ++m) {
      const double s = wallShare(subdivision, m / 20.0);
      EXPECT_NEAR(s / mean1, 1.0, 0.01) << "subdivision " << subdivision << " offset " << m / 20.0;
      min = std::min(min, s), max = std::max(max, s);
    }
    EXPECT_LT(max - min, 0.5 * (max1 - min1)) << "subdivision " << subdivision;
  }
}
