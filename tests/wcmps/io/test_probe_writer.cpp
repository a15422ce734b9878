// probes.csv on restart: the rows up to the checkpoint stay, later rows go, whatever the
// rounding of the printed times (the times an adaptive step gives are not round numbers).
#include "test_support.hpp"
#include "wcmps/io/probe_writer.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

using namespace wcmps;

TEST(ProbeWriter, RestartKeepsTheRowOfItsCheckpointsStepThoughItsTimeIsPrintedRounded) {
  const auto dir = test::scratchDir("probe-writer-resume");
  std::filesystem::create_directories(dir);
  const auto file = dir / "probes.csv";
  // The checkpoint's time, and the row of that step as the file prints it: 10 digits,
  // rounded up past the exact time (the case CI met: 0.08023072716 for 0.0802307271570...).
  const double checkpoint = 0.080230727157;
  {
    std::ofstream out(file);
    out << "time,g.eta\n0,0.1\n0.04004,0.1\n0.08023072716,0.1\n0.08514514259,0.1\n";
  }
  {
    const ProbeWriter resumed(file, {}, {Gauge{"g", 0.0}}, 0.01, checkpoint);
  }
  EXPECT_EQ(test::readFile(file), "time,g.eta\n0,0.1\n0.04004,0.1\n0.08023072716,0.1\n");
}
