// The continuity-carried pressure (physics/pressure_evolution.hpp): a uniform compression
// raises p by rho0 c0^2 |div u| dt in the interior, and still water under its hydrostatic
// pressure stays as it is (the diffusion leaves rho0 g h alone).
#include "wcmps/physics/pressure_evolution.hpp"

#include "particle_block.hpp"

#include <gtest/gtest.h>

using namespace wcmps;
using test::kDl;

namespace {
bool interior(const Particles& ps, std::size_t i, int n, int m) {
  const double x = ps.x[i] / kDl, y = ps.y[i] / kDl;
  return ps.isFluid(i) && x >= 3 && x <= n - 4 && y >= 3 && y <= m - 4;
}

// rho0 = 1000 kg/m^3, c0 = 20 m/s, tension kept, delta = 0.1.
PressureEvolutionSettings settings() {
  PressureEvolutionSettings s;
  s.eos.c0 = 20.0;
  s.eos.clampNegative = false;
  return s;
}
}  // namespace

TEST(PressureEvolution, UniformCompressionRaisesThePressureByRhoC2DivUDt) {
  test::Scene s = test::makeScene(16, 12, 0.0, false);
  const double a = 0.5, dt = 1e-4;  // u = -a (x, y): div u = -2a
  for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.u[i] = -a * s.ps.x[i], s.ps.v[i] = -a * s.ps.y[i];
  const std::vector<double> pOld(s.ps.size(), 0.0);
  evolvePressure(s.ps, s.list, s.k, settings(), dt, pOld);
  int checked = 0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    if (!interior(s.ps, i, 16, 12)) continue;
    EXPECT_NEAR(s.ps.p[i], 1000.0 * 400.0 * 2.0 * a * dt, 1e-9) << "particle " << i;
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

TEST(PressureEvolution, StillWaterKeepsItsHydrostaticPressure) {
  test::Scene s = test::makeScene(16, 12, 0.2, true, 0.5 * kDl);
  const double surface = 12 * kDl;
  std::vector<double> pOld(s.ps.size());
  for (std::size_t i = 0; i < s.ps.size(); ++i) pOld[i] = 1000.0 * 9.81 * (surface - s.ps.y[i]);
  evolvePressure(s.ps, s.list, s.k, settings(), 1e-3, pOld);
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    if (s.ps.isFluid(i)) {
      EXPECT_NEAR(s.ps.p[i], pOld[i], 1e-9 * pOld[i]) << "particle " << i;
    }
  }
}
