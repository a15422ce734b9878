// Outflow by particle recycling (boundaries/outflow.hpp): the free outlet returns the
// fluid past its plane or below its sink to storage; the depth outlet returns what rises
// above the prescribed depth's top row next to its wall; other kinds are never taken.
#include "wcmps/boundaries/outflow.hpp"

#include <gtest/gtest.h>

using namespace wcmps;

namespace {
constexpr double kDl = 0.01;

// Fluid at the given positions, one wall particle past the plane, then the storage.
Particles particlesAt(std::initializer_list<Vec2> fluid) {
  Particles ps;
  for (const Vec2& r : fluid) ps.add(Kind::Fluid, r, Vec2(1.0, 0.0));
  ps.add(Kind::Wall, Vec2(2.0, 0.0));
  StoragePool::fill(ps, 4);
  return ps;
}
}  // namespace

TEST(Outflow, FreeOutletTakesWhatCrossedThePlaneOrFellBelowTheSink) {
  Particles ps = particlesAt({Vec2(0.9, 0.1), Vec2(1.01, 0.1), Vec2(0.5, -0.6), Vec2(0.5, -0.4)});
  const std::size_t active = ps.size() - 4;
  StoragePool pool;
  pool.beginStep(ps, active);
  Outflow out(OutletSpec{.type = OutletType::Free, .x = 1.0, .sinkY = -0.5}, kDl);
  EXPECT_EQ(out.apply(ps, active, pool), 2);
  EXPECT_EQ(ps.kind[0], Kind::Fluid);
  EXPECT_EQ(ps.kind[1], Kind::Storage);  // past x = 1
  EXPECT_EQ(ps.kind[2], Kind::Storage);  // below the sink
  EXPECT_EQ(ps.kind[3], Kind::Fluid);
  EXPECT_EQ(ps.kind[4], Kind::Wall);     // a wall past the plane stays
  EXPECT_EQ(pool.available(), 6);
  EXPECT_NO_THROW(pool.verify(ps));
}

TEST(Outflow, DepthOutletTakesWhatRisesAboveTheDepthNextToItsWall) {
  // bed y = 0, depth 0.05: rows at (k + 1/2) dl, the top row's centre 0.045; a particle
  // leaves above 0.055 (half a spacing over the depth), within two spacings of the wall at x = 1.
  Particles ps = particlesAt({Vec2(0.985, 0.045), Vec2(0.985, 0.056), Vec2(0.95, 0.08), Vec2(0.99, 0.07)});
  const std::size_t active = ps.size() - 4;
  StoragePool pool;
  pool.beginStep(ps, active);
  Outflow out(OutletSpec{.type = OutletType::Depth, .x = 1.0, .bed = 0.0, .depth = 0.05}, kDl);
  EXPECT_EQ(out.apply(ps, active, pool), 2);
  EXPECT_EQ(ps.kind[0], Kind::Fluid);    // the top row itself
  EXPECT_EQ(ps.kind[1], Kind::Storage);  // above it, in the zone
  EXPECT_EQ(ps.kind[2], Kind::Fluid);    // above it, but 5 dl from the wall
  EXPECT_EQ(ps.kind[3], Kind::Storage);
}
