// A dam-break-like transient: a block of water 0 < x < 0.3 + t, 0 < y < 0.3 - 0.4 t.
// Gauge depth and front position per output time; VOF written more often than
// MPS, and interpolated onto the MPS times.
#include "synthetic.hpp"
#include "tool_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>

TEST(Transient, FrontAndGaugeDepthOverTime) {
  const auto dir = synth::freshDir("dam");
  synth::Scene s;
  s.surface = [](double, double t) { return 0.30 - 0.4 * t; };
  s.front = [](double t) { return 0.3 + t; };
  s.u = s.v = [](double, double, double) { return 0.0; };
  synth::writeMpsRun(dir / "run", s, {0.1, 0.2, 0.3});
  synth::writeFoamCase(dir / "case", s, {0.1, 0.15, 0.2, 0.25, 0.3});
  synth::writeCsv(dir / "front_ref.csv", "t,x", {{0.0, 0.3}, {0.5, 0.8}});
  synth::writeCsv(dir / "depth_ref.csv", "t,h", {{0.0, 0.3}, {0.5, 0.1}});
  synth::writeText(dir / "dam.toml", R"(scene = "dam"
[window]
start = 0.1
end = 0.3
[[gauge]]
name = "H1"
x = 0.1
y = [0.0, 0.5]
[[gauge.reference]]
file = "depth_ref.csv"
[[front]]
name = "surge"
start = [0.0, 0.01]
end = [1.0, 0.01]
points = 501
[[front.reference]]
file = "front_ref.csv"
)");
  const auto r = synth::runTool("--lines '" + (dir / "dam.toml").string() + "' --mps '" + (dir / "run").string() +
                                    "' --vof '" + (dir / "case").string() + "' --out '" + (dir / "out").string() +
                                    "' --no-plots",
                                dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const double d = s.spacing;
  const auto front = synth::readResultCsv(dir / "out" / "lines" / "surge_position.csv");
  const auto depth = synth::readResultCsv(dir / "out" / "lines" / "H1_depth.csv");
  ASSERT_EQ(front.at("coordinate"), (std::vector<double>{0.1, 0.2, 0.3}));  // the MPS times
  double wf[2] = {0, 0}, wd[2] = {0, 0};
  for (std::size_t i = 0; i < 3; ++i) {
    const double t = front.at("coordinate")[i];
    for (int m = 0; m < 2; ++m) {
      const char* col = m == 0 ? "mps" : "vof";
      wf[m] = std::max(wf[m], std::abs(front.at(col)[i] - (0.3 + t)));
      wd[m] = std::max(wd[m], std::abs(depth.at(col)[i] - (0.30 - 0.4 * t)));
    }
    EXPECT_NEAR(front.at("reference")[i], 0.3 + t, 1e-12);
  }
  std::cout << "[ measured ] front: max error MPS " << wf[0] << " m, VOF " << wf[1] << " m; gauge depth: MPS "
            << wd[0] << " m, VOF " << wd[1] << " m\n";
  EXPECT_LT(wf[0], 0.5 * d);
  EXPECT_LT(wf[1], 0.5 * d);
  EXPECT_LT(wd[0], 0.5 * d);
  EXPECT_LT(wd[1], 0.5 * d);
  const auto m = synth::readJson(dir / "out" / "metrics.json");
  EXPECT_EQ(synth::resultEntry(m, "surge", "position").get<int>("metrics.mps_vs_reference.n"), 3);
  EXPECT_EQ(synth::resultEntry(m, "H1", "depth").get<int>("metrics.mps_vs_vof.n"), 3);
  EXPECT_EQ(m.get_child("vof.times").size(), 5u);
}
