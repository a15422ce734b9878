// The storage pool of particle recycling (boundaries/storage_pool.hpp): slots taken from
// the tail, released ones counted back, the count checked against the particles, and a
// clear error when none is left.
#include "wcmps/boundaries/storage_pool.hpp"

#include <gtest/gtest.h>

using namespace wcmps;

TEST(StoragePool, TakesFromTheTailAndCountsWhatComesBack) {
  Particles ps;
  ps.add(Kind::Fluid, Vec2(0.1, 0.1), Vec2(1.0, 0.0));
  ps.add(Kind::Fluid, Vec2(0.2, 0.1), Vec2(1.0, 0.0));
  StoragePool::fill(ps, 3);
  StoragePool pool;
  pool.beginStep(ps, 2);  // the sort put the storage particles at the end
  EXPECT_EQ(pool.available(), 3);
  const std::size_t a = pool.take(ps, Kind::InflowBuffer, Vec2(-0.1, 0.05), Vec2(0.5, 0.0));
  const std::size_t b = pool.take(ps, Kind::Fluid, Vec2(-0.2, 0.05), Vec2(0.5, 0.0));
  EXPECT_EQ(a, 4u);
  EXPECT_EQ(b, 3u);
  EXPECT_EQ(ps.kind[a], Kind::InflowBuffer);
  EXPECT_EQ(ps.position(a), Vec2(-0.1, 0.05));
  EXPECT_EQ(ps.velocity(a), Vec2(0.5, 0.0));
  EXPECT_EQ(pool.available(), 1);
  EXPECT_EQ(pool.fewest(), 1);
  pool.release(ps, 0);
  EXPECT_EQ(ps.kind[0], Kind::Storage);
  EXPECT_EQ(ps.velocity(0), Vec2::Zero());
  EXPECT_EQ(pool.available(), 2);
  EXPECT_EQ(pool.fewest(), 1);  // the low-water mark stays
  EXPECT_NO_THROW(pool.verify(ps));
  ps.kind[1] = Kind::Storage;   // a particle lost outside the pool's books
  EXPECT_THROW(pool.verify(ps), std::logic_error);
}

TEST(StoragePool, AnEmptyPoolIsAClearError) {
  Particles ps;
  ps.add(Kind::Fluid, Vec2(0.1, 0.1));
  StoragePool::fill(ps, 1);
  StoragePool pool;
  pool.beginStep(ps, 1);
  (void)pool.take(ps, Kind::Fluid, Vec2(0.0, 0.0), Vec2::Zero());
  try {
    (void)pool.take(ps, Kind::Fluid, Vec2(0.0, 0.0), Vec2::Zero());
    FAIL() << "a second take from a pool of one did not throw";
  } catch (const StorageExhausted& e) {
    EXPECT_NE(std::string(e.what()).find("storage.particles"), std::string::npos) << e.what();
  }
}
