// The solver's neighbour lists are kept over steps (Verlet lists, Solver::updateNeighbours):
// after every step each list must still hold every particle closer than r_e at the
// particles' new positions, against a brute-force search, or a sum of the step left a
// pair out. The near part of a list (the density's r_e) and the whole list (the
// Laplacian's) are checked apart. The dam break with the generalized preset: a falling,
// splashing front (the fastest motion of the scenes) and equal radii; with the default
// scheme: unequal radii, two parts. The channel: particles returned to storage, which
// lists kept from before still name (parked out of reach), and particles taken from it,
// after which the next step must build new lists.
#include "test_support.hpp"
#include "wcmps/case/scene_builder.hpp"
#include "wcmps/solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace wcmps;

namespace {

bool hasList(Kind k) {
  return k == Kind::Fluid || k == Kind::Wall || k == Kind::InflowFixed || k == Kind::InflowBuffer || k == Kind::Dummy;
}

// Every pair within `radius` at the current positions is in one of the two sorted
// ranges; returns the pairs checked (the caller checks HasFailure()).
std::size_t expectPairsHeld(const Solver& solver, std::size_t i, double radius, NeighbourList::Range first,
                            NeighbourList::Range second, const char* part) {
  const Particles& ps = solver.particles();
  const std::size_t count = solver.neighbourList().count();
  std::size_t pairs = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const double dx = ps.x[j] - ps.x[i], dy = ps.y[j] - ps.y[i];
    if (j == i || dx * dx + dy * dy >= radius * radius || ps.kind[j] == Kind::Storage) continue;
    if (!solver.neighbourList().solidPairs() && isSolid(ps.kind[i]) && isSolid(ps.kind[j])) continue;  // left out by design
    ++pairs;
    const auto key = static_cast<std::uint32_t>(j);
    EXPECT_TRUE(std::binary_search(first.begin(), first.end(), key) || std::binary_search(second.begin(), second.end(), key))
        << "step " << solver.steps() << ": particle " << ps.id[j] << " within " << radius << " m of " << ps.id[i]
        << " is not in the " << part << " of its list (skin " << solver.listSkin() << " m, " << solver.listBuilds()
        << " builds)";
    if (testing::Test::HasFailure()) return pairs;
  }
  return pairs;
}

struct Checked {
  long checks = 0;
  std::size_t pairs = 0;
};

// Steps `c` to its end, checking both parts of the lists every `every` steps.
enum class Reuse { Expected, Any };
Checked runChecking(const CaseConfig& c, long every, Reuse reuse = Reuse::Expected) {
  Solver solver(c, buildParticles(c));
  const double reDensity = c.reDensityMetres(), reLaplacian = c.reLaplacianMetres();
  Checked done;
  while (solver.time() < c.endTime) {
    EXPECT_FALSE(solver.step().has_value());
    EXPECT_LE(solver.listSkin(), c.spacing);  // the room the cells leave beyond r_e
    if (solver.steps() % every != 0) continue;
    const Particles& ps = solver.particles();
    const NeighbourList& list = solver.neighbourList();
    for (std::size_t i = 0; i < list.count(); ++i) {
      if (!hasList(ps.kind[i]) || (ps.kind[i] == Kind::Dummy && list.of(i).size() == 0)) continue;
      const auto near = list.nearOf(i);
      const NeighbourList::Range far{near.end(), list.of(i).end()};
      // Each part in increasing index order, as the sweeps' sums take them.
      EXPECT_TRUE(std::is_sorted(near.begin(), near.end()));
      EXPECT_TRUE(std::is_sorted(far.begin(), far.end()));
      done.pairs += expectPairsHeld(solver, i, reDensity, near, {}, "near part");
      if (reLaplacian > reDensity) done.pairs += expectPairsHeld(solver, i, reLaplacian, near, far, "whole list");
      if (testing::Test::HasFailure()) return done;
    }
    ++done.checks;
  }
  EXPECT_EQ(solver.listMarginMisses(), 0);
  // Kept over steps where no particle comes in: the point of the skin.
  if (reuse == Reuse::Expected) {
    EXPECT_LT(solver.listBuilds() * 3, solver.steps()) << solver.listBuilds() << " builds in " << solver.steps() << " steps";
  }
  return done;
}

}  // namespace

TEST(ListMargin, ListsHoldEveryPairWithinTheRadiusAfterTheStep) {
  const CaseConfig c = loadCase(test::sourcePath("mpsCases/damBreak.toml"),
                                {"particles.spacing=0.04", "mps.scheme=\"generalized\"", "time.end_time=0.45"});
  const Checked done = runChecking(c, 60);
  EXPECT_GT(done.checks, 10);
  EXPECT_GT(done.pairs, 100000u);  // the check means something
}

TEST(ListMargin, NearAndWholeListsHoldTheirRadiiWithUnequalRadii) {
  const CaseConfig c = loadCase(test::sourcePath("mpsCases/damBreak.toml"),
                                {"particles.spacing=0.04", "mps.scheme=\"summation\"", "time.end_time=0.45"});
  ASSERT_GT(c.reLaplacianMetres(), c.reDensityMetres());
  const Checked done = runChecking(c, 40);
  EXPECT_GT(done.checks, 10);
  EXPECT_GT(done.pairs, 100000u);
}

TEST(ListMargin, ListsKeptAcrossParticlesReturnedToStorageHoldEveryPair) {
  const CaseConfig c = loadCase(test::sourcePath("mpsCases/channel.toml"), {"particles.spacing=0.02", "time.end_time=1.5"});
  const Checked done = runChecking(c, 25, Reuse::Any);  // the inlet takes particles most steps
  EXPECT_GT(done.checks, 10);
  EXPECT_GT(done.pairs, 100000u);
}

// A step that takes a particle from storage leaves lists that do not know it: the next
// step must sort and build.
TEST(ListMargin, AStepAfterParticlesAreTakenFromStorageBuildsNewLists) {
  const CaseConfig c = loadCase(test::sourcePath("mpsCases/channel.toml"), {"particles.spacing=0.02", "time.end_time=1.5"});
  Solver solver(c, buildParticles(c));
  long takes = 0;
  while (solver.time() < c.endTime) {
    const long before = solver.boundaries().pool().taken();
    ASSERT_FALSE(solver.step().has_value());
    if (solver.boundaries().pool().taken() == before) continue;
    ++takes;
    const long builds = solver.listBuilds();
    ASSERT_FALSE(solver.step().has_value());
    EXPECT_EQ(solver.listBuilds(), builds + 1) << "step " << solver.steps() << " kept the lists after a particle was taken";
  }
  EXPECT_GT(takes, 10);
  EXPECT_EQ(solver.listMarginMisses(), 0);
}
