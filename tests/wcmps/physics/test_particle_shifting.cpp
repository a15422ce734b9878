// Particle shifting (physics/particle_shifting.hpp): none on a perfect lattice, a
// jittered lattice made more uniform, no shift across the free surface, and the
// velocity and a carried (continuity) pressure moved with the particle exactly for linear fields.
#include "wcmps/physics/particle_shifting.hpp"
#include "wcmps/physics/pressure_term.hpp"

#include "particle_block.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace wcmps;
using test::kDl;

namespace {
// Spread of n/n0 over the particles at least 3 dl inside the block.
double interiorSpread(const test::Scene& s, int n, int m) {
  double sum = 0.0, sum2 = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    if (!s.ps.isFluid(i)) continue;
    const double x = s.ps.x[i] / kDl, y = s.ps.y[i] / kDl;
    if (x < 3 || x > n - 4 || y < 3 || y > m - 4) continue;
    const double r = s.ps.n[i] / s.k.density.n0;
    sum += r;
    sum2 += r * r;
    ++count;
  }
  const double mean = sum / count;
  return std::sqrt(std::max(0.0, sum2 / count - mean * mean));
}

// beta = 0.8: a jitter of 0.2 dl puts many interior particles below 0.97 n0, and a
// particle flagged surface shifts only along the surface.
void numberDensity(test::Scene& s) {
  EquationOfState eos;
  eos.c0 = 10.0;
  numberDensityAndPressure(s.ps, s.list, s.k, eos, PressureSettings{.beta = 0.8});
}

const ShiftingSettings kShifting{2.0, 1.0, true};
}  // namespace

TEST(ParticleShifting, LeavesAPerfectLatticeAlone) {
  test::Scene s = test::makeScene(12, 12, 0.0, false);
  numberDensity(s);
  const auto before = s.ps;
  shiftParticles(s.ps, s.list, s.k, kShifting, 1e-3, s.scratch);
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    const double x = before.x[i] / kDl, y = before.y[i] / kDl;
    if (x < 3 || x > 8 || y < 3 || y > 8) continue;  // the block's edges are a free surface
    EXPECT_NEAR(s.ps.x[i], before.x[i], 1e-15);
    EXPECT_NEAR(s.ps.y[i], before.y[i], 1e-15);
  }
}

TEST(ParticleShifting, MakesAJitteredLatticeMoreUniform) {
  test::Scene s = test::makeScene(20, 20, 0.2, false);
  numberDensity(s);
  const double before = interiorSpread(s, 20, 20);
  for (int step = 0; step < 100; ++step) {
    shiftParticles(s.ps, s.list, s.k, kShifting, 2e-3, s.scratch);
    numberDensity(s);
  }
  const double after = interiorSpread(s, 20, 20);
  EXPECT_GT(before, 0.01);
  // A jittered block relaxes to a uniform glass, not back to the lattice: its spread of
  // n/n0 settles at about 0.09 (from 0.126), however strong the shifting.
  EXPECT_LT(after, 0.8 * before) << "spread of n/n0 " << before << " -> " << after;
}

TEST(ParticleShifting, DoesNotMoveTheSurfaceOutwards) {
  // A perfect lattice with a flat top: the top rows' concentration gradient points
  // down, into the water; their shift must have no vertical part.
  test::Scene s = test::makeScene(16, 8, 0.0, true, 0.5 * kDl);
  numberDensity(s);
  const auto before = s.ps;
  shiftParticles(s.ps, s.list, s.k, kShifting, 2e-3, s.scratch);
  int surface = 0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    if (!s.ps.isFluid(i) || !before.surface[i]) continue;
    const double x = before.x[i] / kDl;
    if (x < 3 || x > 12) continue;  // away from the side faces
    EXPECT_NEAR(s.ps.y[i], before.y[i], 1e-12 * kDl) << "particle " << i;
    ++surface;
  }
  EXPECT_GT(surface, 8);
}

TEST(ParticleShifting, CarriesALinearVelocityFieldExactly) {
  test::Scene s = test::makeScene(16, 16, 0.2, false);
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    s.ps.u[i] = 0.5 + 3.0 * s.ps.x[i] - 2.0 * s.ps.y[i];
    s.ps.v[i] = -0.1 + 1.5 * s.ps.x[i] + 4.0 * s.ps.y[i];
  }
  numberDensity(s);
  shiftParticles(s.ps, s.list, s.k, kShifting, 2e-3, s.scratch);
  int moved = 0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    if (!s.ps.isFluid(i) || s.scratch.shiftX[i] == 0.0) continue;
    EXPECT_NEAR(s.ps.u[i], 0.5 + 3.0 * s.ps.x[i] - 2.0 * s.ps.y[i], 1e-12);
    EXPECT_NEAR(s.ps.v[i], -0.1 + 1.5 * s.ps.x[i] + 4.0 * s.ps.y[i], 1e-12);
    ++moved;
  }
  EXPECT_GT(moved, 100);
}

TEST(ParticleShifting, CarriesAnEvolvedPressureWithItsGradient) {
  // p = rho0 g (S - y) with the pressure acceleration of still water, a_p = -g: a carried
  // (continuity) pressure stays hydrostatic at the particle's new height; a pressure read
  // from n (pressureDensity 0) is left for the next step's equation of state to set.
  const double rho0 = 1000.0, g = 9.81, surface = 0.3;
  for (const double carried : {rho0, 0.0}) {
    test::Scene s = test::makeScene(16, 16, 0.2, false);
    numberDensity(s);
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      s.ps.p[i] = rho0 * g * (surface - s.ps.y[i]);
      s.ps.apx[i] = 0.0f;
      s.ps.apy[i] = static_cast<float>(g);  // -(1/rho0) grad p balances gravity
    }
    const std::vector<double> before = s.ps.p;
    ShiftingSettings settings = kShifting;
    settings.pressureDensity = carried;
    shiftParticles(s.ps, s.list, s.k, settings, 2e-3, s.scratch);
    int moved = 0;
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      if (!s.ps.isFluid(i) || s.scratch.shiftY[i] == 0.0) continue;
      if (carried > 0.0) {
        EXPECT_NEAR(s.ps.p[i], rho0 * g * (surface - s.ps.y[i]), 1e-5) << "particle " << i;
      } else {
        EXPECT_EQ(s.ps.p[i], before[i]);
      }
      ++moved;
    }
    EXPECT_GT(moved, 100);
  }
}
