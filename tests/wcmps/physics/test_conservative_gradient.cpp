// The conservative pressure gradient (physics/pressure_term.hpp, `pressure_gradient =
// "conservative"`): exact for a linear pressure on the full lattice like eq. (9), and,
// unlike the symmetric MPS form, it conserves the energy of an inviscid particle block
// (kinetic energy plus the potential whose derivative is the pressure of eq. (20)).
// The corrective matrix (`gradient_correction`): the difference form exact for a linear
// pressure on a jittered block to its edges.
#include "wcmps/kernel.hpp"
#include "wcmps/lattice_constants.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/physics/eos.hpp"
#include "wcmps/physics/pressure_term.hpp"

#include "particle_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace wcmps;
using test::kDl;

TEST(ConservativeGradient, SlopeMomentIsTheLatticeSumOfMinusWPrimeR) {
  const double re = 2.1 * kDl;
  double sum = 0.0;
  for (int a = -3; a <= 3; ++a)
    for (int b = -3; b <= 3; ++b) {
      const double r = kDl * std::hypot(a, b);
      if ((a == 0 && b == 0) || r >= re) continue;
      const double h = 1e-7 * re;  // -W'(r) by a central difference of eq. (13)
      sum += -(kernelWeight(r + h, re) - kernelWeight(r - h, re)) / (2.0 * h) * r;
    }
  EXPECT_NEAR(latticeConstants(kDl, re).slope, sum, 1e-6 * sum);
}

TEST(ConservativeGradient, LinearPressureIsExactOnTheFullLattice) {
  test::Scene s = test::makeScene(16, 12, 0.0, false);
  const double rho0 = 1000.0, gx = 3.0e4, gy = -9810.0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.p[i] = 2000.0 + gx * s.ps.x[i] + gy * s.ps.y[i];
  pressureAcceleration(s.ps, s.list, s.k, rho0, PressureSettings{.form = PressureGradientForm::Conservative}, s.scratch);
  int checked = 0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    const double x = s.ps.x[i] / kDl, y = s.ps.y[i] / kDl;
    if (x < 3 || x > 12 || y < 3 || y > 8) continue;  // full kernel
    EXPECT_NEAR(s.scratch.px[i], -gx / rho0, 1e-9 * gx / rho0) << "particle " << i;
    EXPECT_NEAR(s.scratch.py[i], -gy / rho0, 1e-9 * std::abs(gy) / rho0) << "particle " << i;
    ++checked;
  }
  EXPECT_EQ(checked, 10 * 6);
}

namespace {
// Kinetic energy plus the potential sum_i (C / rho0) integral_n0^n_i p dn (C = d / slope)
// per unit mass of a free block after `steps` leapfrog steps from a jittered lattice with
// random velocities, as a fraction of the start's total energy; no gravity, no walls.
double energyDrift(PressureGradientForm form, int steps, double courant) {
  test::Scene s = test::makeScene(14, 14, 0.15, false);
  EquationOfState eos;
  eos.c0 = 10.0;
  const double rho0 = eos.rho0, n0 = s.k.density.n0, dt = courant * kDl / eos.c0;
  std::mt19937 rng(3);
  std::normal_distribution<double> speed(0.0, 0.3);
  for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.u[i] = speed(rng), s.ps.v[i] = speed(rng);
  const double cell = s.k.reLaplacian + kDl;
  auto forces = [&] {
    s.grid.update(s.ps);
    s.list.build(s.ps, s.grid, cell);
    s.scratch.resize(s.ps.size());
    numberDensityAndPressure(s.ps, s.list, s.k, eos, PressureSettings{.beta = 0.97});
    pressureAcceleration(s.ps, s.list, s.k, rho0, PressureSettings{.form = form}, s.scratch);
  };
  const double scale = kDimensions / s.k.density.slope / rho0, k = eos.stiffness(), g = eos.gamma;
  auto energy = [&] {
    double e = 0.0;
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      e += 0.5 * (s.ps.u[i] * s.ps.u[i] + s.ps.v[i] * s.ps.v[i]);
      const double r = s.ps.n[i] / n0;
      if (r > 1.0) e += scale * k * n0 * ((std::pow(r, g + 1.0) - 1.0) / (g + 1.0) - (r - 1.0));
    }
    return e;
  };
  forces();
  const double start = energy();
  for (int step = 0; step < steps; ++step) {
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      s.ps.u[i] += 0.5 * dt * s.scratch.px[i], s.ps.v[i] += 0.5 * dt * s.scratch.py[i];
      s.ps.x[i] += dt * s.ps.u[i], s.ps.y[i] += dt * s.ps.v[i];
    }
    forces();
    for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.u[i] += 0.5 * dt * s.scratch.px[i], s.ps.v[i] += 0.5 * dt * s.scratch.py[i];
  }
  return (energy() - start) / start;
}
}  // namespace

TEST(ConservativeGradient, ConservesTheEnergyOfAnInviscidBlock) {
  const double conservative = energyDrift(PressureGradientForm::Conservative, 400, 0.1);
  const double halfStep = energyDrift(PressureGradientForm::Conservative, 800, 0.05);
  const double symmetric = energyDrift(PressureGradientForm::Symmetric, 400, 0.1);
  const double symmetricHalf = energyDrift(PressureGradientForm::Symmetric, 800, 0.05);
  std::printf("energy change over 0.4 c0/dl: conservative %+.2e (%+.2e at dt/2), symmetric %+.2e (%+.2e at dt/2)\n",
              conservative, halfStep, symmetric, symmetricHalf);
  // Conservative: what changes is the leapfrog's second-order error (measured -1.3e-3, then
  // -3.2e-4 at dt/2). Symmetric: +22 % at either step, so it is the force, not the step.
  EXPECT_LT(std::abs(conservative), 3e-3);
  EXPECT_LT(std::abs(halfStep), 0.35 * std::abs(conservative));
  EXPECT_GT(std::abs(symmetric), 0.05);
  EXPECT_GT(std::abs(symmetricHalf), 0.8 * std::abs(symmetric));
}

TEST(CorrectedGradient, LinearPressureIsExactOnAJitteredBlockToItsEdges) {
  // The corrective matrix makes the difference form exact for a linear field on any
  // arrangement: a jittered lattice, the block's cut kernel at every edge and corner (a
  // free surface), and beside a wall (wall particles carry the same linear pressure).
  for (const bool withWall : {false, true}) {
    {
      const auto form = PressureGradientForm::Difference;
      test::Scene s = test::makeScene(12, 9, 0.2, withWall, 0.5 * kDl);
      const double rho0 = 1000.0, gx = 3.0e4, gy = -9810.0;
      for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.p[i] = 2000.0 + gx * s.ps.x[i] + gy * s.ps.y[i];
      pressureAcceleration(s.ps, s.list, s.k, rho0, PressureSettings{.form = form, .corrected = true}, s.scratch);
      int checked = 0;
      for (std::size_t i = 0; i < s.ps.size(); ++i) {
        if (!s.ps.isFluid(i)) continue;
        EXPECT_NEAR(s.scratch.px[i], -gx / rho0, 1e-9 * gx / rho0) << "particle " << i << " at " << s.ps.x[i] << ", " << s.ps.y[i];
        EXPECT_NEAR(s.scratch.py[i], -gy / rho0, 1e-9 * std::abs(gy) / rho0) << "particle " << i;
        ++checked;
      }
      EXPECT_EQ(checked, 12 * 9);
    }
  }
}

TEST(CorrectedGradient, PlainFormIsNotExactThere) {
  // The same block without the correction: at the block's edges the cut kernel reads the
  // gradient wrong by tens of per cent, which is what the correction removes.
  test::Scene s = test::makeScene(12, 9, 0.2, false);
  const double rho0 = 1000.0, gx = 3.0e4;
  for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.p[i] = 2000.0 + gx * s.ps.x[i];
  pressureAcceleration(s.ps, s.list, s.k, rho0, PressureSettings{.form = PressureGradientForm::Difference}, s.scratch);
  double worst = 0.0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) worst = std::max(worst, std::abs(s.scratch.px[i] * rho0 / gx + 1.0));
  EXPECT_GT(worst, 0.2);
}
