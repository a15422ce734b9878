// The cell-linked list against a brute-force search on random particles: the same
// neighbour sets, and a stable, reproducible sort.
#include "wcmps/neighbour_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace wcmps;

TEST(NeighbourGrid, MatchesBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.0, 1.0), uy(0.0, 0.6);
  Particles ps;
  for (int i = 0; i < 3000; ++i) ps.add(Kind::Fluid, Vec2(ux(rng), uy(rng)));
  const double radius = 0.031;
  NeighbourGrid grid(Box{Vec2(0.0, 0.0), Vec2(1.0, 0.6)}, radius);
  grid.update(ps);
  ASSERT_EQ(grid.activeCount(), ps.size());
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    std::set<std::uint32_t> fromGrid, brute;
    grid.forEachNeighbour(ps, i, ps.x[i], ps.y[i], radius, [&](std::size_t j, double dx, double dy, double r2) {
      EXPECT_DOUBLE_EQ(dx, ps.x[j] - ps.x[i]);
      EXPECT_DOUBLE_EQ(r2, dx * dx + dy * dy);
      fromGrid.insert(ps.id[j]);
    });
    for (std::size_t j = 0; j < ps.size(); ++j) {
      const double dx = ps.x[j] - ps.x[i], dy = ps.y[j] - ps.y[i];
      if (j != i && dx * dx + dy * dy < radius * radius) brute.insert(ps.id[j]);
    }
    EXPECT_EQ(fromGrid, brute) << "particle " << ps.id[i];
    pairs += brute.size();
  }
  EXPECT_GT(pairs, 10000u);  // the test means something: about 8 neighbours each
}

TEST(NeighbourGrid, SortIsByCellAndStable) {
  Particles ps;
  for (int i = 0; i < 50; ++i) ps.add(Kind::Fluid, Vec2((49 - i) * 0.02 + 0.005, 0.01));  // off the cell borders
  ps.add(Kind::Storage, Vec2(0.0, 0.0));
  NeighbourGrid grid(Box{Vec2(0.0, 0.0), Vec2(1.0, 0.1)}, 0.1);
  grid.update(ps);
  EXPECT_EQ(grid.activeCount(), 50u);
  EXPECT_EQ(ps.kind.back(), Kind::Storage);  // storage sorted past every cell
  for (std::size_t i = 1; i < 50; ++i) EXPECT_LE(std::floor(ps.x[i - 1] / 0.1), std::floor(ps.x[i] / 0.1));
  const auto before = ps.id;
  grid.update(ps);
  EXPECT_EQ(ps.id, before);  // sorting a sorted set changes nothing
}

TEST(NeighbourGrid, PointQueriesSeeAllNeighbours) {
  Particles ps;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) ps.add(Kind::Fluid, Vec2(i * 0.1, j * 0.1));
  NeighbourGrid grid(Box{Vec2(0.0, 0.0), Vec2(0.9, 0.9)}, 0.15);
  grid.update(ps);
  int count = 0;
  grid.forEachNear(ps, 0.45, 0.45, 0.15, [&](std::size_t, double, double, double) { ++count; });
  EXPECT_EQ(count, 4);  // the four lattice points at distance 0.0707
}
