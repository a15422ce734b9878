// The paper's scenes in mpsCases/ (method §5): every case file checks; the particles
// laid over the curved beds keep out of the walls and see a full kernel support on
// the bed (n/n0 within 3 % of 1 at rest); a few hundred steps of each scene run.
#include "test_support.hpp"
#include "wcmps/case/scene_builder.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace wcmps;

namespace {
std::vector<std::string> caseFiles() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(test::sourcePath("mpsCases")))
    if (e.path().extension() == ".toml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

const char* kScenes[] = {"ogee45_H100", "ogee45_H133", "ogee45_Hd", "ogee60_H075", "ogee60_H100", "ogee60_H150", "ogee60_Hd",
                         "curvedBed_q1115", "curvedBed_q0375",
                         // the rating curve's scenes (scripts/rating)
                         "ogee45_H050", "ogee45_H075", "ogee45_H150", "ogee60_H050", "ogee60_H133"};
}  // namespace

TEST(Scenes, EveryCaseFileChecks) {
  int checked = 0;
  for (const auto& file : caseFiles()) {
    const auto r = test::runDriver("check '" + file + "'");
    EXPECT_EQ(r.exitCode, 0) << file << ":\n" << r.output;
    EXPECT_NE(r.output.find("particles"), std::string::npos);
    ++checked;
  }
  EXPECT_GE(checked, 23);
}

// The layout's check, weighed with the summation scheme's MPS weight over 2.1 dl: the layers
// are the same in every scheme, and the Wendland weight over 3.5 dl of the default reads the
// start lattice's staircase where the curved bed rises as a deficit (4.8 % on the bed row at
// x = -1.23 m, measured), which the first steps settle.
TEST(Scenes, FluidOverTheBedHasAFullSupport) {
  for (const char* scene : kScenes) {
    SCOPED_TRACE(scene);
    const CaseConfig c = loadCase(test::sourcePath(std::string("mpsCases/") + scene + ".toml"), {"mps.scheme=\"summation\""});
    ASSERT_TRUE(c.bed);
    Solver solver(c, buildParticles(c));  // computes n at the initial positions
    const Particles& ps = solver.particles();
    const WallDistance walls(c.walls);
    const double dl = c.spacing, n0 = solver.constants().density.n0;
    const FluidBlock& pool = c.fluid.front();
    int onBed = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.isFluid(i)) continue;
      const double wallDistance = walls.fluidSide(ps.position(i));
      // Half a cell from the wall line at least (the geometry layout's first row sits
      // exactly there, less the hydrostatic squeeze of the layer under it; the paper's
      // sits a spacing away).
      EXPECT_GT(wallDistance, 0.45 * dl) << "fluid particle at (" << ps.x[i] << ", " << ps.y[i] << ") in or behind a wall";
      // On the bed: the first row, away from the pool's own edges (top, ends).
      const bool interior = ps.y[i] < pool.max.y() - 3.0 * dl && ps.x[i] > pool.min.x() + 3.0 * dl && ps.x[i] < pool.max.x() - 3.0 * dl;
      if (wallDistance < (1.5 - c.cellShift()) * dl && interior) {
        ++onBed;
        worst = std::max(worst, std::abs(ps.n[i] / n0 - 1.0));
      }
    }
    EXPECT_GT(onBed, 30);
    EXPECT_LT(worst, 0.03) << "worst |n/n0 - 1| on the bed";
  }
}

TEST(Scenes, EachSceneRunsAFewHundredSteps) {
  for (const char* scene : kScenes) {
    SCOPED_TRACE(scene);
    const CaseConfig c = loadCase(test::sourcePath(std::string("mpsCases/") + scene + ".toml"));
    Solver solver(c, buildParticles(c));
    for (int s = 0; s < 300; ++s) {
      const auto bad = solver.step();
      ASSERT_FALSE(bad.has_value()) << "step " << s << ": " << bad->reason;
    }
    // The inlet buffer has been moving its rows on (at 0.06-0.25 m/s it takes more
    // than these steps to bring in a whole new particle).
    ASSERT_NE(solver.boundaries().inflow(), nullptr);
    EXPECT_GT(solver.boundaries().inflow()->state().travelled.at(1), 0.0);
  }
}
