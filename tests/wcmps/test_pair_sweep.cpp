// The pair sweep (pair_sweep.hpp) against brute force on random particles with dummies that
// have no list of their own: every pair within the radius visited exactly once, the sums
// it scatters equal to the per-particle sums within round-off and bit for bit the same on
// one and two threads, and the block order free of two threads adding to one particle at once.
#include "wcmps/neighbour_grid.hpp"
#include "wcmps/neighbour_list.hpp"
#include "wcmps/pair_sweep.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

using namespace wcmps;

namespace {

struct Scene {
  Particles ps;
  NeighbourGrid grid;
  NeighbourList list;
};

// Fluid over a random cloud, a band of dummies along the floor; lists at radius + skin.
Scene randomScene(bool dummiesHaveLists, double radius, double skin) {
  Scene s;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(0.0, 1.0), uy(0.05, 0.6), ud(0.0, 0.05);
  for (int i = 0; i < 4000; ++i) s.ps.add(Kind::Fluid, Vec2(ux(rng), uy(rng)));
  for (int i = 0; i < 600; ++i) s.ps.add(Kind::Dummy, Vec2(ux(rng), ud(rng)));
  for (int i = 0; i < 200; ++i) s.ps.add(Kind::Wall, Vec2(ux(rng), 0.05));
  s.grid = NeighbourGrid(Box{Vec2(0.0, 0.0), Vec2(1.0, 0.6)}, radius + skin);
  s.grid.update(s.ps);
  s.list.build(s.ps, s.grid, radius, skin, radius, skin, dummiesHaveLists);
  return s;
}

bool hasList(Kind k, bool dummies) { return k != Kind::Dummy || dummies; }

}  // namespace

TEST(PairSweep, VisitsEveryPairWithinTheRadiusOnce) {
  for (const bool dummies : {false, true}) {
    const double radius = 0.03;
    Scene s = randomScene(dummies, radius, 0.006);
    EXPECT_EQ(s.list.complete(), dummies);
    std::map<std::pair<std::size_t, std::size_t>, int> visits;
    for (std::size_t i = 0; i < s.list.count(); ++i)
      forEachPairFrom(s.ps, s.list, i, radius * radius, [&](std::size_t j, double dx, double dy, double r2) {
        EXPECT_DOUBLE_EQ(dx, s.ps.x[j] - s.ps.x[i]);
        EXPECT_DOUBLE_EQ(dy, s.ps.y[j] - s.ps.y[i]);
        EXPECT_DOUBLE_EQ(r2, dx * dx + dy * dy);
        ++visits[{std::min(i, j), std::max(i, j)}];
      });
    std::size_t expected = 0;
    for (std::size_t i = 0; i < s.ps.size(); ++i)
      for (std::size_t j = i + 1; j < s.ps.size(); ++j) {
        // a pair of which neither has a list is in no list
        if (!hasList(s.ps.kind[i], dummies) && !hasList(s.ps.kind[j], dummies)) continue;
        const double dx = s.ps.x[j] - s.ps.x[i], dy = s.ps.y[j] - s.ps.y[i];
        if (dx * dx + dy * dy >= radius * radius) continue;
        ++expected;
        const auto it = visits.find({i, j});
        ASSERT_NE(it, visits.end()) << "pair " << i << ", " << j << " not visited";
        EXPECT_EQ(it->second, 1) << "pair " << i << ", " << j;
      }
    EXPECT_EQ(visits.size(), expected);
    EXPECT_GT(expected, 20000u);  // about 10 neighbours each
  }
}

TEST(PairSweep, ScatteredSumsEqualPerParticleSumsOnOneAndTwoThreads) {
  const double radius = 0.03, radius2 = radius * radius;
  Scene s = randomScene(true, radius, 0.006);
  const std::size_t n = s.list.count();
  ASSERT_LE(4 * s.list.bandwidth(), n);  // four blocks at least: the parallel order runs
  // A symmetric term (r^2 itself) and an antisymmetric one (dx), gathered per particle.
  std::vector<double> gatheredSym(n, 0.0), gatheredAnti(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    s.list.forEachWithin(s.ps, i, radius2, [&](std::size_t, double dx, double, double r2) {
      gatheredSym[i] += r2;
      gatheredAnti[i] += dx;
    });
  const int before = omp_get_max_threads();
  std::vector<double> oneThreadSym, oneThreadAnti;
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    std::vector<double> sym(n, 0.0), anti(n, 0.0);
    std::vector<std::atomic<int>> writing(n);
    std::atomic<int> collisions{0};
    forEachInPairOrder(s.list, [&](std::size_t i) {
      forEachPairFrom(s.ps, s.list, i, radius2, [&](std::size_t j, double dx, double, double r2) {
        // No other thread adds to i or j now.
        if (writing[i].fetch_add(1) != 0 || writing[j].fetch_add(1) != 0) ++collisions;
        sym[i] += r2;
        sym[j] += r2;
        anti[i] += dx;
        anti[j] -= dx;
        writing[i].fetch_sub(1);
        writing[j].fetch_sub(1);
      });
    });
    EXPECT_EQ(collisions.load(), 0) << threads << " threads";
    if (threads == 1) {
      oneThreadSym = sym;
      oneThreadAnti = anti;
    } else {
      EXPECT_TRUE(sym == oneThreadSym && anti == oneThreadAnti) << "the sums depend on the thread count";
    }
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(sym[i], gatheredSym[i], 1e-14) << "particle " << i << ", " << threads << " threads";
      EXPECT_NEAR(anti[i], gatheredAnti[i], 1e-14) << "particle " << i << ", " << threads << " threads";
    }
  }
  omp_set_num_threads(before);
}

TEST(PairSweep, ListPartsSplitAtTheParticle) {
  Scene s = randomScene(true, 0.02, 0.004);
  std::size_t widest = 0;
  for (std::size_t i = 0; i < s.list.count(); ++i) {
    for (const std::uint32_t j : s.list.nearBelow(i)) EXPECT_LT(j, i);
    for (const std::uint32_t j : s.list.farBelow(i)) EXPECT_LT(j, i);
    for (const std::uint32_t j : s.list.nearAbove(i)) {
      EXPECT_GT(j, i);
      widest = std::max<std::size_t>(widest, j - i);
    }
    for (const std::uint32_t j : s.list.farAbove(i)) EXPECT_GT(j, i);
    EXPECT_EQ(s.list.nearBelow(i).size() + s.list.nearAbove(i).size(), s.list.nearOf(i).size());
  }
  EXPECT_EQ(s.list.bandwidth(), widest);
}
