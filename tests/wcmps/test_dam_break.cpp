// Coarse dam break (mpsCases/damBreak.toml at dl = 0.04 m): until the surge reaches
// the far wall, the front (the largest x of any fluid particle) grows monotonically
// and never outruns the dry-bed Ritter front x = L + 2 sqrt(g H) t.
#include "test_support.hpp"
#include "wcmps/case/scene_builder.hpp"
#include "wcmps/solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace wcmps;

namespace {
// The front: the largest x of any fluid particle, plus the half cell it stands for in
// the geometry layout (its column's edge), so that the column starts at x = L.
double front(const Particles& ps, const CaseConfig& c) {
  double x = -1e9;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.isFluid(i)) x = std::max(x, ps.x[i]);
  return x + c.cellShift() * c.spacing;
}
}  // namespace

TEST(DamBreak, FrontMonotoneAndBehindRitter) {
  const CaseConfig c = loadCase(test::sourcePath("mpsCases/damBreak.toml"), {"particles.spacing=0.04", "time.end_time=0.6"});
  Solver solver(c, buildParticles(c));
  const double L = 1.0, H = 2.0, g = 9.81;
  double previous = front(solver.particles(), c);
  EXPECT_NEAR(previous, L, 1e-9);
  int checks = 0;
  while (solver.time() < c.endTime) {
    ASSERT_FALSE(solver.step().has_value());
    const double x = front(solver.particles(), c);
    if (x > 4.0 - 2.0 * c.spacing) break;  // the surge has reached the far wall
    EXPECT_GE(x, previous) << "front moved back at t = " << solver.time();
    EXPECT_LT(x, L + 2.0 * std::sqrt(g * H) * solver.time()) << "front outran Ritter at t = " << solver.time();
    previous = x;
    ++checks;
  }
  // The surge must have gone somewhere: at 0.6 s it is past x = 3 m (Martin & Moyce: Z* ~ 3.2 at T* = 2.66).
  EXPECT_GT(previous, 3.0);
  EXPECT_GT(checks, 1000);
}
