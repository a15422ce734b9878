// The solver's neighbour lists take only the margin a step's motion can use (Solver::
// pairMargin): after every step each list must still hold every particle closer than
// r_e at the particles' new positions, against a brute-force search, or a sum of the
// step left a pair out. The dam break with the generalized preset: a falling, splashing
// front (the fastest motion of the scenes) and equal radii, where the margin sets the list.
#include "test_support.hpp"
#include "wcmps/case/scene_builder.hpp"
#include "wcmps/solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace wcmps;

namespace {
bool hasList(Kind k) {
  return k == Kind::Fluid || k == Kind::Wall || k == Kind::InflowFixed || k == Kind::InflowBuffer || k == Kind::Dummy;
}
}  // namespace

TEST(ListMargin, ListsHoldEveryPairWithinTheRadiusAfterTheStep) {
  const CaseConfig c = loadCase(test::sourcePath("mpsCases/damBreak.toml"),
                                {"particles.spacing=0.04", "mps.scheme=\"generalized\"", "time.end_time=0.45"});
  Solver solver(c, buildParticles(c));
  const double re = c.reDensityMetres(), re2 = re * re;
  long checks = 0;
  std::size_t pairs = 0;
  while (solver.time() < c.endTime) {
    ASSERT_FALSE(solver.step().has_value());
    // The margin is what the motion needs, not the cell's whole dl.
    EXPECT_LT(solver.listRadius(), re + 0.5 * c.spacing);
    if (solver.steps() % 60 != 0) continue;
    const Particles& ps = solver.particles();
    const NeighbourList& list = solver.neighbourList();
    for (std::size_t i = 0; i < list.count(); ++i) {
      if (!hasList(ps.kind[i])) continue;
      const auto range = list.of(i);
      for (std::size_t j = 0; j < list.count(); ++j) {
        const double dx = ps.x[j] - ps.x[i], dy = ps.y[j] - ps.y[i];
        if (j == i || dx * dx + dy * dy >= re2 || ps.kind[j] == Kind::Storage) continue;
        ++pairs;
        ASSERT_TRUE(std::binary_search(range.begin(), range.end(), static_cast<std::uint32_t>(j)))
            << "step " << solver.steps() << ": particle " << ps.id[j] << " within r_e of " << ps.id[i]
            << " is not in its list (radius " << solver.listRadius() << " m)";
      }
    }
    ++checks;
  }
  EXPECT_EQ(solver.listMarginMisses(), 0);
  EXPECT_GT(checks, 10);
  EXPECT_GT(pairs, 100000u);  // the check means something
}
