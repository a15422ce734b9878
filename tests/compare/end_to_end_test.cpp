// The tool on the smooth synthetic scene: each method recovers the analytic
// fields on the lines within a stated tolerance, the window mean is taken over
// the right times, references are mapped and scored, plots are drawn.
#include "scenes.hpp"
#include "tool_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace fs = std::filesystem;
using synth::readResultCsv;

namespace {

constexpr double kD = 0.02;  // MPS spacing = VOF cell size
constexpr double kRhoG = 1000.0 * 9.81;

struct Worst {
  double mps = 0.0, vof = 0.0;
  std::size_t nMps = 0, nVof = 0;
};

// Largest |value - exact| over the rows where `use` holds and the value exists.
template <class Exact, class Use>
Worst worst(const synth::Columns& c, Exact exact, Use use) {
  Worst w;
  for (std::size_t i = 0; i < c.at("coordinate").size(); ++i) {
    if (!use(i)) continue;
    const double e = exact(i);
    if (std::isfinite(c.at("mps")[i])) w.mps = std::max(w.mps, std::abs(c.at("mps")[i] - e)), ++w.nMps;
    if (std::isfinite(c.at("vof")[i])) w.vof = std::max(w.vof, std::abs(c.at("vof")[i] - e)), ++w.nVof;
  }
  return w;
}

void report(const char* what, const Worst& w, const char* unit) {
  std::cout << "[ measured ] " << what << ": max error MPS " << w.mps << ", VOF " << w.vof << " " << unit << " (n = "
            << w.nMps << ", " << w.nVof << ")\n";
}

class SmoothScene : public ::testing::Test {
 protected:
  void run(bool plots) {
    p = synth::prepareSmooth("smooth");
    const auto r = synth::runTool(synth::args(p) + (plots ? "" : " --no-plots"), p.dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  synth::Prepared p;
};

}  // namespace

TEST_F(SmoothScene, VelocityProfileIsRecoveredInTheWater) {
  run(false);
  const double f = synth::smoothSurface(0.307);  // the station sits off the lattice columns
  const auto u = readResultCsv(p.out / "lines" / "station_u.csv");
  const auto v = readResultCsv(p.out / "lines" / "station_v.csv");
  const auto& y = u.at("y");
  // Below the surface by more than a spacing the kernel support is full above and
  // below (or at the bed, mirrored by the wall rows' absence: one-sided).
  const auto deep = [&](std::size_t i) { return y[i] > 2 * kD && y[i] < f - 2 * kD; };
  const auto wu = worst(u, [&](std::size_t i) { return 0.5 + y[i]; }, deep);
  const auto wv = worst(v, [&](std::size_t) { return 0.2 * 0.307 - 0.1; }, deep);
  report("u in the water", wu, "m/s");
  report("v in the water", wv, "m/s");
  EXPECT_GT(wu.nMps, 20u);
  EXPECT_EQ(wu.nMps, wu.nVof);
  // Tolerances: MPS 0.05 Δl x du/dy (Shepard centroid offset); VOF 1e-6 m/s (linear
  // interpolation of a linear field). A window mean over the wrong times would be
  // off by 0.02 m/s, far outside both.
  EXPECT_LT(wu.mps, 0.05 * kD * 1.0);
  EXPECT_LT(wu.vof, 1e-6);
  EXPECT_LT(wv.mps, 1e-3);
  EXPECT_LT(wv.vof, 1e-6);

  // Near the bed and the surface the MPS support is one-sided: within half a
  // spacing of gradient; above the surface (by more than a spacing) no value at all.
  const auto wall = worst(u, [&](std::size_t i) { return 0.5 + y[i]; }, [&](std::size_t i) { return y[i] < f; });
  report("u over the whole wet profile", wall, "m/s");
  EXPECT_LT(wall.mps, 0.5 * kD * 1.0);
  EXPECT_LT(wall.vof, 0.5 * kD * 1.0);
  for (std::size_t i = 0; i < y.size(); ++i)
    if (y[i] > f + kD) {
      EXPECT_TRUE(std::isnan(u.at("mps")[i])) << y[i];
      EXPECT_TRUE(std::isnan(u.at("vof")[i])) << y[i];
    }

  // |u|/max|u| peaks at 1 for each method.
  const auto n = readResultCsv(p.out / "lines" / "station_speed_norm.csv");
  double peakM = 0.0, peakV = 0.0;
  for (std::size_t i = 0; i < n.at("mps").size(); ++i) {
    if (std::isfinite(n.at("mps")[i])) peakM = std::max(peakM, n.at("mps")[i]);
    if (std::isfinite(n.at("vof")[i])) peakV = std::max(peakV, n.at("vof")[i]);
  }
  EXPECT_DOUBLE_EQ(peakM, 1.0);
  EXPECT_DOUBLE_EQ(peakV, 1.0);
}

TEST_F(SmoothScene, BedPressureHalfASpacingAboveTheBed) {
  run(false);
  const auto c = readResultCsv(p.out / "lines" / "bed_p.csv");
  const auto& x = c.at("coordinate");
  for (double y : c.at("y")) EXPECT_NEAR(y, 0.5 * kD, 1e-12);  // offset along the normal of a flat bed
  const auto w = worst(c, [&](std::size_t i) { return kRhoG * (synth::smoothSurface(x[i]) - 0.5 * kD); },
                       [](std::size_t) { return true; });
  report("bed pressure", w, "Pa");
  EXPECT_EQ(w.nMps, x.size());
  EXPECT_EQ(w.nVof, x.size());
  // MPS: the wall row carries the hydrostatic pressure too, so the kernel sum is
  // nearly balanced about the point: within 0.05 Δl of hydrostatic gradient
  // (10 Pa here). VOF: exact on the bed face, linear in each cell; the surface's
  // curvature across a cell costs ρ g |f''| h² / 8 ~ 0.5 Pa: within 2 Pa.
  EXPECT_LT(w.mps, 0.05 * kD * kRhoG);
  EXPECT_LT(w.vof, 2.0);
}

TEST_F(SmoothScene, FreeSurfaceWithinHalfASpacing) {
  run(false);
  const auto c = readResultCsv(p.out / "lines" / "surface_elevation.csv");
  const auto& x = c.at("coordinate");
  const auto w = worst(c, [&](std::size_t i) { return synth::smoothSurface(x[i]); }, [](std::size_t) { return true; });
  report("free surface", w, "m");
  EXPECT_EQ(w.nMps, 33u);
  EXPECT_EQ(w.nVof, 33u);
  EXPECT_LT(w.mps, 0.5 * kD);
  EXPECT_LT(w.vof, 0.5 * kD);
}

TEST_F(SmoothScene, MetricsAgainstReferencesAndEachOther) {
  run(false);
  const auto m = synth::readJson(p.out / "metrics.json");
  // Time 0 (junk fields) skipped although the window starts at 0.
  std::vector<double> vofTimes;
  for (const auto& [k, t] : m.get_child("vof.times")) vofTimes.push_back(t.get_value<double>());
  EXPECT_EQ(vofTimes, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_NEAR(m.get<double>("mps.spacing"), kD, 1e-12);  // inferred from the lattice
  EXPECT_EQ(m.get<std::string>("mps.spacing_source"), "median nearest-neighbour distance of water particles");

  // The surface reference is normalised (scale 0.5, offsets): mapped back it is f.
  const auto fs = synth::resultEntry(m, "surface", "elevation");
  EXPECT_EQ(fs.get<int>("metrics.vof_vs_reference.n"), 33);
  EXPECT_LT(fs.get<double>("metrics.vof_vs_reference.rmse"), 0.5 * kD);
  EXPECT_LT(fs.get<double>("metrics.mps_vs_reference.rmse"), 0.5 * kD);
  EXPECT_GT(fs.get<double>("metrics.vof_vs_reference.r2"), 0.95);
  EXPECT_EQ(fs.get<int>("metrics.mps_vs_vof.n"), 33);

  // u against a reference offset by +0.05: RMSE and bias come out near -0.05 / 0.05.
  const auto u = synth::resultEntry(m, "station", "u");
  const int n = u.get<int>("metrics.vof_vs_reference.n");
  EXPECT_GT(n, 25);
  EXPECT_NEAR(u.get<double>("metrics.vof_vs_reference.rmse"), 0.05, 0.5 * kD);
  EXPECT_NEAR(u.get<double>("metrics.vof_vs_reference.bias"), -0.05, 0.5 * kD);
  EXPECT_EQ(u.get<std::string>("reference.label"), "u + 0.05");
  // v has no reference: only MPS against VOF.
  const auto v = synth::resultEntry(m, "station", "v");
  EXPECT_FALSE(v.get_child_optional("metrics.mps_vs_reference"));
  EXPECT_TRUE(v.get_child_optional("metrics.mps_vs_vof"));
  std::cout << "[ measured ] surface RMSE vs reference: MPS " << fs.get<double>("metrics.mps_vs_reference.rmse")
            << " m, VOF " << fs.get<double>("metrics.vof_vs_reference.rmse") << " m; u RMSE vs (u + 0.05): VOF "
            << u.get<double>("metrics.vof_vs_reference.rmse") << " m/s\n";
}

TEST_F(SmoothScene, PlotsAreDrawn) {
  run(true);
  for (const char* name : {"station_u_profile.png", "station_u_scatter.png", "station_speed_norm_profile.png",
                           "station_v_scatter.png", "bed_p_profile.png", "bed_p_scatter.png",
                           "surface_elevation_profile.png", "surface_elevation_scatter.png"}) {
    const fs::path png = p.out / "plots" / name;
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_GT(fs::file_size(png), 5000u) << png;
    std::ifstream in(png, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << png;
  }
  for (const auto& e : fs::directory_iterator(p.out / "plots"))
    EXPECT_EQ(e.path().extension(), ".png") << "left-over temporary " << e.path();
}

TEST_F(SmoothScene, EitherMethodAlone) {
  p = synth::prepareSmooth("alone");
  auto r = synth::runTool(synth::args(p, true, false) + " --no-plots", p.dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto c = readResultCsv(p.out / "lines" / "surface_elevation.csv");
  for (double v : c.at("vof")) EXPECT_TRUE(std::isnan(v));
  auto m = synth::readJson(p.out / "metrics.json");
  auto e = synth::resultEntry(m, "surface", "elevation");
  EXPECT_TRUE(e.get_child_optional("metrics.mps_vs_reference"));
  EXPECT_FALSE(e.get_child_optional("metrics.mps_vs_vof"));
  EXPECT_FALSE(m.get_child_optional("vof"));

  // VOF alone: the bed offset needs the spacing, which then has to be given.
  fs::remove_all(p.out);
  r = synth::runTool(synth::args(p, false, true) + " --no-plots", p.dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("spacing"), std::string::npos) << r.err;
  r = synth::runTool(synth::args(p, false, true) + " --no-plots --spacing 0.02", p.dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  c = readResultCsv(p.out / "lines" / "bed_p.csv");
  for (double v : c.at("mps")) EXPECT_TRUE(std::isnan(v));
  for (double v : c.at("vof")) EXPECT_TRUE(std::isfinite(v));
  m = synth::readJson(p.out / "metrics.json");
  EXPECT_TRUE(synth::resultEntry(m, "bed", "p").get_child_optional("metrics.vof_vs_reference"));
}

TEST_F(SmoothScene, OneInstantUsesOneOutputOfEach) {
  p = synth::prepareSmooth("instant");
  const auto r = synth::runTool(synth::args(p) + " --no-plots --time 0.3", p.dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto m = synth::readJson(p.out / "metrics.json");
  EXPECT_EQ(m.get_child("mps.times").size(), 1u);
  EXPECT_EQ(m.get_child("vof.times").size(), 1u);
  // At t = 0.3 alone, u = 0.5 + y + 0.02.
  const auto u = readResultCsv(p.out / "lines" / "station_u.csv");
  const auto& y = u.at("y");
  for (std::size_t i = 0; i < y.size(); ++i)
    if (y[i] > 0.1 && y[i] < 0.5) {
      EXPECT_NEAR(u.at("vof")[i], 0.52 + y[i], 1e-6);
    }
}
