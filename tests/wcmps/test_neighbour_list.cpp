// The neighbour lists (neighbour_list.hpp) against brute force: each list's near part holds
// exactly the j within the near reach, its far part those beyond it out to the far reach,
// each in increasing index order; dummies without a list of their own are in others'. A
// build that reuses the last build's regions (the usual one) gives the same lists as a
// first build, also after the particles have crowded together past what the regions hold
// and after the thread count changed; a list past its limit is cut and names its particle.
#include "wcmps/neighbour_grid.hpp"
#include "wcmps/neighbour_list.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <random>
#include <utility>
#include <vector>

using namespace wcmps;

namespace {

constexpr double kNear = 0.021, kNearSkin = 0.004, kFar = 0.031, kFarSkin = 0.002;

struct Cloud {
  Particles ps;
  NeighbourGrid grid;
};

// Fluid in a random cloud over a band of dummies and a row of wall particles.
Cloud randomCloud(unsigned seed) {
  Cloud c;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, 1.0), uy(0.05, 0.6), ud(0.0, 0.05);
  for (int i = 0; i < 3000; ++i) c.ps.add(Kind::Fluid, Vec2(ux(rng), uy(rng)));
  for (int i = 0; i < 500; ++i) c.ps.add(Kind::Dummy, Vec2(ux(rng), ud(rng)));
  for (int i = 0; i < 200; ++i) c.ps.add(Kind::Wall, Vec2(ux(rng), 0.05));
  c.grid = NeighbourGrid(Box{Vec2(0.0, 0.0), Vec2(1.0, 0.6)}, kFar + kFarSkin);
  c.grid.update(c.ps);
  return c;
}

void build(NeighbourList& list, const Cloud& c, bool withDummies, bool solidPairs = true) {
  list.build(c.ps, c.grid, kNear, kNearSkin, kFar, kFarSkin, withDummies, solidPairs);
}

// Moves every particle towards (0.5, 0.3) by `factor` of its distance: more neighbours each.
void crowd(Cloud& c, double factor) {
  for (std::size_t i = 0; i < c.ps.size(); ++i) {
    c.ps.x[i] = 0.5 + (c.ps.x[i] - 0.5) * (1.0 - factor);
    c.ps.y[i] = 0.3 + (c.ps.y[i] - 0.3) * (1.0 - factor);
  }
  c.grid.update(c.ps);
}

void expectSameLists(const NeighbourList& a, const NeighbourList& b, const char* what) {
  ASSERT_EQ(a.count(), b.count()) << what;
  EXPECT_EQ(a.entries(), b.entries()) << what;
  EXPECT_EQ(a.bandwidth(), b.bandwidth()) << what;
  for (std::size_t i = 0; i < a.count(); ++i) {
    const std::vector<std::uint32_t> near(a.nearOf(i).begin(), a.nearOf(i).end()), all(a.of(i).begin(), a.of(i).end());
    ASSERT_EQ(near, std::vector<std::uint32_t>(b.nearOf(i).begin(), b.nearOf(i).end())) << what << ": particle " << i;
    ASSERT_EQ(all, std::vector<std::uint32_t>(b.of(i).begin(), b.of(i).end())) << what << ": particle " << i;
    ASSERT_EQ(a.nearBelow(i).size(), b.nearBelow(i).size()) << what << ": particle " << i;
    ASSERT_EQ(a.farBelow(i).size(), b.farBelow(i).size()) << what << ": particle " << i;
  }
}

}  // namespace

TEST(NeighbourList, PartsHoldExactlyThePairsWithinEachReach) {
  // (solidPairs false: no pair of two wall or dummy particles, the generalized walls' lists)
  for (const auto& [withDummies, solidPairs] : {std::pair{false, true}, {true, true}, {true, false}}) {
    SCOPED_TRACE(testing::Message() << "withDummies " << withDummies << ", solidPairs " << solidPairs);
    const Cloud c = randomCloud(3);
    NeighbourList list;
    build(list, c, withDummies, solidPairs);
    const double near2 = (kNear + kNearSkin) * (kNear + kNearSkin), far2 = (kFar + kFarSkin) * (kFar + kFarSkin);
    std::size_t entries = 0, widest = 0;
    ASSERT_EQ(list.count(), c.ps.size());
    for (std::size_t i = 0; i < c.ps.size(); ++i) {
      std::vector<std::uint32_t> near, far;
      if (c.ps.kind[i] != Kind::Dummy || withDummies)
        for (std::size_t j = 0; j < c.ps.size(); ++j) {
          const double dx = c.ps.x[j] - c.ps.x[i], dy = c.ps.y[j] - c.ps.y[i], r2 = dx * dx + dy * dy;
          if (j == i || r2 >= far2 || (!solidPairs && isSolid(c.ps.kind[i]) && isSolid(c.ps.kind[j]))) continue;
          (r2 < near2 ? near : far).push_back(static_cast<std::uint32_t>(j));
          if (j > i) widest = std::max(widest, j - i);
        }
      ASSERT_EQ(std::vector<std::uint32_t>(list.nearOf(i).begin(), list.nearOf(i).end()), near) << "particle " << i;
      std::vector<std::uint32_t> all = near;
      all.insert(all.end(), far.begin(), far.end());
      ASSERT_EQ(std::vector<std::uint32_t>(list.of(i).begin(), list.of(i).end()), all) << "particle " << i;
      const auto below = [&](const std::vector<std::uint32_t>& part) {
        return static_cast<std::size_t>(std::count_if(part.begin(), part.end(), [&](std::uint32_t j) { return j < i; }));
      };
      EXPECT_EQ(list.nearBelow(i).size(), below(near)) << "particle " << i;
      EXPECT_EQ(list.farBelow(i).size(), below(far)) << "particle " << i;
      EXPECT_EQ(list.sizeOf(i), all.size());
      entries += all.size();
    }
    EXPECT_EQ(list.entries(), entries);
    EXPECT_EQ(list.bandwidth(), widest);
    EXPECT_EQ(list.complete(), withDummies);
    // The buffer holds the lists and at most a few per cent more (the benchmark's memory).
    EXPECT_LE(list.bytes(), (entries + entries / 32) * 4 + c.ps.size() * (4 + 3 * 2) + 4096);
  }
}

TEST(NeighbourList, ReusedRegionsGiveTheListsOfAFirstBuild) {
  const int before = omp_get_max_threads();
  for (const int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    Cloud c = randomCloud(5);
    NeighbourList kept;
    build(kept, c, true, false);
    // Small moves (the lists' usual rebuild), then a crowding that outgrows every region,
    // then a spreading out: each build of the kept lists against a first build.
    for (const double factor : {0.002, 0.2, -0.1}) {
      crowd(c, factor);
      build(kept, c, true, false);
      NeighbourList fresh;
      build(fresh, c, true, false);
      expectSameLists(kept, fresh, "after a move");
      EXPECT_EQ(kept.overflow(), NeighbourList::kNoOverflow);
    }
  }
  // A build on fewer threads than the last one (a run that dropped to one thread).
  omp_set_num_threads(2);
  Cloud c = randomCloud(7);
  NeighbourList kept;
  build(kept, c, false);
  omp_set_num_threads(1);
  crowd(c, 0.01);
  build(kept, c, false);
  NeighbourList fresh;
  build(fresh, c, false);
  expectSameLists(kept, fresh, "on one thread after two");
  omp_set_num_threads(before);
}

TEST(NeighbourList, AListPastItsLimitIsCutAndNamesItsParticle) {
  // One fluid particle amid more dummies than a list's part may hold (the dummies have no
  // lists of their own, so only the one list is gathered).
  Cloud c;
  c.ps.add(Kind::Fluid, Vec2(0.5, 0.3));
  const std::size_t crowd = NeighbourList::kMostInPart + 10;
  for (std::size_t k = 0; k < crowd; ++k)
    c.ps.add(Kind::Dummy, Vec2(0.5 + 1e-8 * static_cast<double>(k % 100), 0.3 + 1e-8 * static_cast<double>(k / 100)));
  c.ps.add(Kind::Fluid, Vec2(0.1, 0.1));  // far from the crowd: an ordinary list
  c.grid = NeighbourGrid(Box{Vec2(0.0, 0.0), Vec2(1.0, 0.6)}, kFar + kFarSkin);
  c.grid.update(c.ps);
  NeighbourList list;
  build(list, c, false);
  const std::size_t i = list.overflow();
  ASSERT_NE(i, NeighbourList::kNoOverflow);
  EXPECT_EQ(c.ps.kind[i], Kind::Fluid);
  EXPECT_NEAR(c.ps.x[i], 0.5, 1e-12);
  EXPECT_EQ(list.nearOf(i).size(), NeighbourList::kMostInPart);
  // The next build of the same state cuts it again (it does not pass the regions' way).
  build(list, c, false);
  EXPECT_EQ(list.overflow(), i);
}
