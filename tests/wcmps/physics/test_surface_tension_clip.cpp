// Tension kept only away from the free surface (physics/surface_tension_clip.hpp).
#include "wcmps/physics/pressure_term.hpp"
#include "wcmps/physics/surface_tension_clip.hpp"

#include "particle_block.hpp"

#include <gtest/gtest.h>

using namespace wcmps;

TEST(SurfaceTensionClip, TensionIsClippedOnlyNearTheSurface) {
  test::Scene s = test::makeScene(12, 12, 0.0, false);
  EquationOfState eos;
  eos.c0 = 10.0;
  eos.clampNegative = false;
  numberDensityAndPressure(s.ps, s.list, s.k, eos, PressureSettings{.beta = 0.97});
  for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.p[i] = -100.0;  // every particle in tension
  clipTensionNearSurface(s.ps, s.list, s.k);
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    bool near = s.ps.surface[i] != 0;
    s.list.forEachWithin(s.ps, i, s.k.reDensity * s.k.reDensity,
                         [&](std::size_t j, double, double, double) { near = near || s.ps.surface[j] != 0; });
    EXPECT_EQ(s.ps.p[i], near ? 0.0 : -100.0) << "particle " << i;
  }
  int kept = 0;
  for (double p : s.ps.p) kept += p < 0.0;
  EXPECT_GT(kept, 20);  // the interior keeps its tension
}
