// Open boundaries (method §4): particle recycling conserves the particle count
// exactly; the steady channel (mpsCases/channel.toml) passes q through the buffer
// inlet and out over the free overfall; the original variants (channel_fixed.toml)
// measured beside it; running out of storage is a clear error.
#include "test_support.hpp"
#include "wcmps/case/scene_builder.hpp"
#include "wcmps/interpolation.hpp"
#include "wcmps/io/probe_writer.hpp"
#include "wcmps/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

using namespace wcmps;

namespace {
struct Series {
  std::vector<double> values;
  [[nodiscard]] double mean() const { return std::accumulate(values.begin(), values.end(), 0.0) / values.size(); }
  [[nodiscard]] double stddev() const {
    const double m = mean();
    double s = 0.0;
    for (double v : values) s += (v - m) * (v - m);
    return std::sqrt(s / values.size());
  }
};

struct ChannelResult {
  double q = 0.0, qIn = 0.0, qOut = 0.0;
  Series depth, p020, p050;  // over the last quarter
};

ChannelResult runChannel(const std::string& file, const std::vector<std::string>& overrides = {}) {
  const CaseConfig c = loadCase(test::sourcePath(file), overrides);
  Solver solver(c, buildParticles(c));
  ChannelResult r;
  r.q = c.inlet.discharge;
  const double window = 0.75 * c.endTime;
  double next = window;
  while (solver.time() < c.endTime) {
    const auto bad = solver.step();
    if (bad) {
      ADD_FAILURE() << file << " went unstable at t = " << bad->time << ": " << bad->reason;
      return r;
    }
    if (solver.time() >= next) {
      next += 0.005;
      const double re = solver.constants().reDensity;
      r.p020.values.push_back(interpolateAt(solver.particles(), solver.grid(), c.probes[0].position, re).p);
      r.p050.values.push_back(interpolateAt(solver.particles(), solver.grid(), c.probes[1].position, re).p);
      r.depth.values.push_back(surfaceElevation(solver.particles(), c.gauges[0].x, c.spacing) - 0.5 * c.spacing);
    }
  }
  r.qIn = solver.boundaries().dischargeIn(window, solver.time());
  r.qOut = solver.boundaries().dischargeOut(window, solver.time());
  return r;
}
}  // namespace

TEST(OpenBoundaries, RecyclingConservesTheParticleCountExactly) {
  const CaseConfig c = loadCase(test::sourcePath("mpsCases/channel.toml"), {"time.end_time=1.0"});
  Particles initial = buildParticles(c);
  const std::size_t total = initial.size(), fluid0 = initial.count(Kind::Fluid);
  Solver solver(c, std::move(initial));
  long checks = 0;
  while (solver.time() < c.endTime) {
    ASSERT_FALSE(solver.step().has_value());
    const Particles& ps = solver.particles();
    ASSERT_EQ(ps.size(), total);
    if (solver.steps() % 25 == 0) {
      const auto& open = solver.boundaries();
      ASSERT_EQ(static_cast<long>(ps.count(Kind::Storage)), open.pool().available());
      ASSERT_EQ(static_cast<long>(ps.count(Kind::Fluid)),
                static_cast<long>(fluid0) + open.inflowParticles() - open.outflowParticles());
      ++checks;
    }
  }
  EXPECT_GT(solver.boundaries().inflowParticles(), 400);   // about 500 per second come in
  EXPECT_GT(solver.boundaries().outflowParticles(), 300);  // and leave over the drop
  EXPECT_GT(checks, 100);
}

// The steady buffer channel, with the original variants measured beside it (the
// pressure noise of the paper's Figs. 9-10). With the summation scheme, whose channel holds
// the case's start depth (0.097 m at mid-channel over 6-16 s): the default (generalized)
// scheme's drains from it towards the critical depth of the overfall (0.063 m; 0.080 m over
// 6-8 s, 0.074-0.077 m over 10-16 s, measured), so that over the test's last quarter it
// still lets out 5 % more than comes in; the buffer carries q in either scheme.
TEST(OpenBoundaries, SteadyChannelAndTheOriginalVariants) {
  const ChannelResult buffer = runChannel("mpsCases/channel.toml", {"mps.scheme=\"summation\""});
  EXPECT_NEAR(buffer.qIn / buffer.q, 1.0, 0.02) << "q_in " << buffer.qIn;
  EXPECT_NEAR(buffer.qOut / buffer.q, 1.0, 0.02) << "q_out " << buffer.qOut;
  ASSERT_GT(buffer.depth.values.size(), 100u);
  EXPECT_LT(buffer.depth.stddev() / buffer.depth.mean(), 0.03)
      << "mid-channel depth " << buffer.depth.mean() << " +- " << buffer.depth.stddev();
  RecordProperty("buffer_q_in", std::to_string(buffer.qIn));
  RecordProperty("buffer_q_out", std::to_string(buffer.qOut));
  RecordProperty("buffer_depth_mean", std::to_string(buffer.depth.mean()));
  RecordProperty("buffer_p_std_020", std::to_string(buffer.p020.stddev()));
  RecordProperty("buffer_p_std_050", std::to_string(buffer.p050.stddev()));

  // The fixed-particle inlet only places a particle where there is room (min_gap);
  // placed on the clock alone it blows the inlet apart (mpsCases/README.md). Held back,
  // it cannot push the discharge through: the comparison of pressure noise is then
  // between a flowing and an almost still channel, and the finding is the inflow itself.
  const ChannelResult fixed = runChannel("mpsCases/channel_fixed.toml");
  RecordProperty("fixed_q_in", std::to_string(fixed.qIn));
  RecordProperty("fixed_p_std_020", std::to_string(fixed.p020.stddev()));
  RecordProperty("fixed_p_std_050", std::to_string(fixed.p050.stddev()));
  EXPECT_LT(fixed.qIn, 0.5 * fixed.q) << "the fixed inlet carried " << fixed.qIn << " of " << fixed.q << " m^2/s";
  std::printf("buffer: q_in %.5f q_out %.5f depth %.4f +- %.4f, p std %.1f / %.1f Pa\n", buffer.qIn, buffer.qOut,
              buffer.depth.mean(), buffer.depth.stddev(), buffer.p020.stddev(), buffer.p050.stddev());
  std::printf("fixed:  q_in %.5f q_out %.5f depth %.4f +- %.4f, p std %.1f / %.1f Pa\n", fixed.qIn, fixed.qOut,
              fixed.depth.mean(), fixed.depth.stddev(), fixed.p020.stddev(), fixed.p050.stddev());
}

TEST(OpenBoundaries, RunningOutOfStorageIsAClearError) {
  const auto out = test::scratchDir("storage-exhausted");
  const auto r = test::runDriver("run '" + test::sourcePath("mpsCases/channel.toml") + "' --out '" + out.string() +
                                 "' --set storage.particles=5 --end-time 0.5");
  EXPECT_EQ(r.exitCode, 2) << r.output;  // too small a pool is bad input, found during the run
  EXPECT_NE(r.output.find("storage pool is exhausted"), std::string::npos) << r.output;
  // The override has no line in the file: the message names the file, the [storage]
  // table's place and the key.
  EXPECT_NE(r.output.find("channel.toml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("key 'storage.particles': 5 particles are too few"), std::string::npos) << r.output;
}
