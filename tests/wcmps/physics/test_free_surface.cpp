// Free-surface detection (physics/free_surface.hpp, eq. (22) with the optional
// neighbour-asymmetry test of pressure_term.cpp).
#include "wcmps/physics/pressure_term.hpp"

#include "particle_block.hpp"

#include <gtest/gtest.h>

using namespace wcmps;
using test::kDl;

TEST(FreeSurface, AsymmetryTestKeepsADeficientRowByTheWallInTheWater) {
  // A fluid block over a wall whose wall particles lie a little farther off than the
  // lattice (0.7 dl behind the line instead of 0.5): the bottom row's n drops below
  // beta n0, so eq. (22) alone flags it; its neighbours still surround it, so the
  // asymmetry test does not. The top row is flagged by both.
  test::Scene s = test::makeScene(16, 8, 0.0, true, 0.7 * kDl);
  EquationOfState eos;
  eos.c0 = 10.0;
  for (const double asymmetry : {0.0, 0.2}) {
    numberDensityAndPressure(s.ps, s.list, s.k, eos, PressureSettings{.beta = 0.97, .surfaceAsymmetry = asymmetry});
    int bottom = 0, bottomFlagged = 0, top = 0, topFlagged = 0;
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      if (!s.ps.isFluid(i)) continue;
      const double x = s.ps.x[i] / kDl, y = s.ps.y[i] / kDl;
      if (x < 3 || x > 12) continue;
      if (y < 1) {
        ++bottom;
        bottomFlagged += s.ps.surface[i];
        EXPECT_LT(s.ps.n[i], 0.97 * s.k.density.n0);
      }
      if (y > 7) {
        ++top;
        topFlagged += s.ps.surface[i];
      }
    }
    EXPECT_EQ(topFlagged, top);
    EXPECT_EQ(bottomFlagged, asymmetry > 0.0 ? 0 : bottom) << "asymmetry " << asymmetry;
  }
}
