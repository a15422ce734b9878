// The last good state is kept as a frame: it must write the file the state itself writes.
#include "test_support.hpp"
#include "wcmps/io/vtk_output.hpp"
#include "wcmps/particle_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

using namespace wcmps;

namespace {

std::string contents(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(ParticleFrame, LeavesStorageOutAndHoldsTheFieldsAsTheFileDoes) {
  Particles ps;
  ps.add(Kind::Storage, Vec2(9.0, 9.0));
  ps.add(Kind::Fluid, Vec2(0.1, 0.2), Vec2(1.0 / 3.0, -0.5));
  ps.add(Kind::Wall, Vec2(0.0, 0.0));
  ps.p[1] = 1234.567891234;
  ps.n[1] = 5.0 / 7.0;
  ps.id[1] = 17;
  ps.surface[1] = 1;
  ParticleFrame frame;
  frame.assign(ps);
  ASSERT_EQ(frame.size(), 2u);
  EXPECT_EQ(frame.x[0], 0.1) << "positions in double";
  EXPECT_EQ(frame.u[0], static_cast<float>(1.0 / 3.0));
  EXPECT_EQ(frame.p[0], static_cast<float>(1234.567891234));
  EXPECT_EQ(frame.n[0], static_cast<float>(5.0 / 7.0));
  EXPECT_EQ(frame.id[0], 17u);
  EXPECT_EQ(frame.surface[0], 1);
  EXPECT_EQ(frame.kind[1], Kind::Wall);
  // Assigned again from fewer particles: the frame holds those alone.
  ps.kind[2] = Kind::Storage;
  frame.assign(ps);
  EXPECT_EQ(frame.size(), 1u);
}

TEST(ParticleFrame, WritesTheFileItsStateWrites) {
  Particles ps;
  for (int i = 0; i < 50; ++i) {
    const double t = 0.37 * i;
    ps.add(i % 7 == 3 ? Kind::Storage : static_cast<Kind>(i % 4), Vec2(0.01 * i + 1e-9 * t, std::sin(t)),
           Vec2(std::cos(t) / 3.0, t / 7.0));
    ps.p.back() = 1000.0 * std::sin(1.7 * t);
    ps.n.back() = 27.0 + std::cos(t) / 11.0;
    ps.surface.back() = static_cast<std::uint8_t>(i % 2);
  }
  const auto dir = test::scratchDir("particle-frame");
  std::filesystem::create_directories(dir);
  writeParticlesVtp(dir / "state.vtp", ps, 0.5);
  ParticleFrame frame;
  frame.assign(ps);
  writeParticlesVtp(dir / "frame.vtp", frame, 0.5);
  const std::string a = contents(dir / "state.vtp"), b = contents(dir / "frame.vtp");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b) << "the frame's file differs from the state's";
}
