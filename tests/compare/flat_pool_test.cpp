// A flat still pool through the whole tool: both methods put the surface at the
// pool level, MPS within half a spacing, VOF within half a cell.
#include "synthetic.hpp"
#include "tool_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>

TEST(FlatPool, SurfaceAtThePoolLevelForBothMethods) {
  const auto dir = synth::freshDir("pool");
  synth::Scene s;
  s.ly = 0.6;
  s.ny = 30;  // cells of 0.02 m
  // Level 0.31: half way up a VOF cell. The lattice fills y < 0.31 with rows at
  // (j + 1/2) Δl, i.e. 15 rows, whose own level is 15 Δl = 0.30.
  s.surface = [](double, double) { return 0.31; };
  s.u = s.v = [](double, double, double) { return 0.0; };
  synth::writeMpsRun(dir / "run", s, {1.0});
  synth::writeFoamCase(dir / "case", s, {1.0});
  synth::writeText(dir / "pool.toml", "scene = \"pool\"\n[[surface]]\nname = \"level\"\nx = [0.05, 0.95]\n"
                                      "stations = 46\ny = [0.1, 0.55]\n");
  const auto r = synth::runTool("--lines '" + (dir / "pool.toml").string() + "' --mps '" + (dir / "run").string() +
                                    "' --vof '" + (dir / "case").string() + "' --out '" + (dir / "out").string() +
                                    "' --time 1 --no-plots",
                                dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto c = synth::readResultCsv(dir / "out" / "lines" / "level_elevation.csv");
  double worstMps = 0.0, worstVof = 0.0;
  for (std::size_t i = 0; i < c.at("coordinate").size(); ++i) {
    ASSERT_TRUE(std::isfinite(c.at("mps")[i]) && std::isfinite(c.at("vof")[i])) << i;
    worstMps = std::max(worstMps, std::abs(c.at("mps")[i] - 0.30));
    worstVof = std::max(worstVof, std::abs(c.at("vof")[i] - 0.31));
  }
  std::cout << "[ measured ] flat pool: max |level error| MPS " << worstMps / s.spacing << " spacings, VOF "
            << worstVof / (s.ly / s.ny) << " cells\n";
  EXPECT_LT(worstMps, 0.5 * s.spacing);
  EXPECT_LT(worstVof, 0.5 * s.ly / s.ny);
}
