// One source for each default: the settings structs hold them, the loader reads them
// back, and mpsCases/README.md's key tables must print the same values. This reads the
// README's rows (| `key` | type | default | meaning |) and holds them to what the loader
// gives a case that leaves the keys out.
#include "test_support.hpp"
#include "wcmps/geometry/hump.hpp"
#include "wcmps/geometry/wes_ogee.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace wcmps;
using wcmps::test::kMinimalCase;

namespace {

// The default column of every key row under each `[table]` heading of the README's
// "Keys" section ("top" for the top level). A row of several keys ("| `a`, `b` | ...")
// gives each key its own part of a comma-separated default, or the whole default when
// the parts do not match the keys; a key in two rows keeps the later row's.
std::map<std::string, std::string> readmeDefaults() {
  std::ifstream in(test::sourcePath("mpsCases/README.md"));
  std::map<std::string, std::string> out;
  const std::regex heading(R"(^`\[+(\w+)\]+`)"), row(R"(^\| ((?:`\w+`(?:, )?)+) \| .*? \| (.*?) \| [^|]*)"),
      name(R"(`(\w+)`)");
  std::string line, table;
  std::smatch m;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) table.clear();
    if (line == "Top level") table = "top";
    if (std::regex_search(line, m, heading)) table = m[1];
    // the type column may hold "\|" (alternatives): split on unescaped bars only
    std::string cells = std::regex_replace(line, std::regex(R"(\\\|)"), "/");
    if (table.empty() || !std::regex_search(cells, m, row)) continue;
    const std::string keys = m[1], cell = m[2];
    std::vector<std::string> names, parts;
    for (std::sregex_iterator k(keys.begin(), keys.end(), name), end; k != end; ++k) names.push_back((*k)[1]);
    for (std::size_t from = 0;;) {
      const auto comma = cell.find(", ", from);
      parts.push_back(cell.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
      if (comma == std::string::npos) break;
      from = comma + 2;
    }
    for (std::size_t i = 0; i < names.size(); ++i) out[table + "." + names[i]] = parts.size() == names.size() ? parts[i] : cell;
  }
  return out;
}

double leadingNumber(const std::string& cell) {
  std::istringstream s(cell);
  double v = 0.0;
  s >> v;
  EXPECT_FALSE(s.fail()) << "no number at the start of '" << cell << "'";
  return v;
}

// "0.5 (paper: 0.2)" -> 0.2; a cell without a paper value is the same for both schemes.
double paperNumber(const std::string& cell) {
  const auto at = cell.find("paper: ");
  return at == std::string::npos ? leadingNumber(cell) : leadingNumber(cell.substr(at + 7));
}

// "3.5 (summation and paper: 2.1)" -> "2.1"; the cell itself without such a part.
std::string summationValue(const std::string& cell) {
  const std::string tag = "(summation and paper: ";
  const auto at = cell.find(tag);
  if (at == std::string::npos) return cell;
  return cell.substr(at + tag.size(), cell.find(')', at) - at - tag.size());
}

}  // namespace

TEST(CaseDefaults, TheReadmePrintsTheLoadersDefaults) {
  const auto readme = readmeDefaults();
  for (const char* key : {"time.courant", "time.courant_speed", "time.viscous_factor", "time.acceleration_factor", "time.max_dt",
                          "turbulence.kappa", "turbulence.c_plus"})
    ASSERT_TRUE(readme.count(key)) << key << " has no row in mpsCases/README.md";
  for (const bool paper : {false, true}) {
    const CaseConfig c = loadCase(test::sourcePath("mpsCases/hydrostatic.toml"),
                                  paper ? std::vector<std::string>{"mps.scheme=\"paper\""} : std::vector<std::string>{});
    auto number = [&](const std::string& key) { return paper ? paperNumber(readme.at(key)) : leadingNumber(readme.at(key)); };
    SCOPED_TRACE(paper ? "scheme paper" : "the default scheme");
    EXPECT_DOUBLE_EQ(c.timeControl.courant, number("time.courant"));
    EXPECT_DOUBLE_EQ(c.timeControl.viscousFactor, number("time.viscous_factor"));
    EXPECT_DOUBLE_EQ(c.timeControl.accelerationFactor, number("time.acceleration_factor"));
    EXPECT_DOUBLE_EQ(c.timeControl.maxDt, number("time.max_dt"));
    EXPECT_DOUBLE_EQ(c.wallLaw.kappa, number("turbulence.kappa"));
    EXPECT_DOUBLE_EQ(c.wallLaw.cPlus, number("turbulence.c_plus"));
    const std::string speed = readme.at("time.courant_speed");
    const bool readmeSaysSound = paper ? speed.find("paper: \"sound\"") != std::string::npos : speed.rfind("\"sound\"", 0) == 0;
    EXPECT_EQ(c.timeControl.courantSpeed == CourantSpeed::Sound, readmeSaysSound) << speed;
  }
}

// The summation and paper presets' values: every "(summation and paper: X)" of the [mps]
// table is what the loader sets with `scheme = "summation"` and with `scheme = "paper"`.
TEST(CaseDefaults, TheReadmePrintsTheSummationPresetsValues) {
  const auto readme = readmeDefaults();
  for (const char* scheme : {"summation", "paper"}) {
    SCOPED_TRACE(scheme);
    const CaseConfig c = loadCaseText(kMinimalCase + "[mps]\nscheme = \"" + scheme + "\"\n", "minimal.toml");
    const std::map<std::string, double> numbers = {
        {"mps.re_number_density", c.reDensity},   {"mps.re_laplacian", c.reLaplacian},
        {"mps.tension_floor", c.tensionFloorFraction}, {"mps.volume_relaxation", c.volumeRelaxation},
        {"mps.tensile_correction", c.pressure.tensileCorrection},
    };
    for (const auto& [key, value] : numbers) {
      ASSERT_TRUE(readme.count(key)) << key << " has no row in mpsCases/README.md";
      const std::string& cell = readme.at(key);
      ASSERT_NE(summationValue(cell), cell) << key << ": README gives no summation value: " << cell;
      EXPECT_DOUBLE_EQ(value, leadingNumber(summationValue(cell))) << key;
    }
    const std::map<std::string, std::pair<bool, std::string>> choices = {
        {"mps.kernel", {c.kernel == KernelShape::Mps, "\"mps\""}},
        {"mps.negative_pressure", {c.tension == Tension::Zero, "\"zero\""}},
        {"mps.density", {c.densityModel == DensityModel::Summation, "\"summation\""}},
        {"mps.particle_volume", {!c.compressedVolumes, "\"nominal\""}},
        {"mps.wall_pressure", {c.wallPressure == WallPressure::Eos, "\"eos\""}},
    };
    for (const auto& [key, expected] : choices) {
      ASSERT_TRUE(readme.count(key)) << key << " has no row in mpsCases/README.md";
      EXPECT_TRUE(expected.first) << key << ": the preset's value is not " << expected.second;
      EXPECT_EQ(summationValue(readme.at(key)), expected.second) << key << ": README says " << readme.at(key);
    }
  }
}

// The [physics], [turbulence], [mps] and [eos] keys a case leaves out: a case with only
// what the loader requires.
TEST(CaseDefaults, TheReadmePrintsTheDefaultsOfEveryNumberAndChoice) {
  const auto readme = readmeDefaults();
  const CaseConfig c = loadCaseText(kMinimalCase, "minimal.toml");
  const std::map<std::string, double> numbers = {
      {"physics.density", c.density},
      {"physics.viscosity", c.viscosity},
      {"turbulence.smagorinsky_constant", c.smagorinsky},
      {"mps.re_number_density", c.reDensity},
      {"mps.re_laplacian", c.reLaplacian},
      {"mps.beta", c.pressure.beta},
      {"mps.tension_floor", c.tensionFloorFraction},
      {"mps.surface_asymmetry", c.pressure.surfaceAsymmetry},
      {"mps.density_diffusion", c.densityDiffusion},
      {"mps.volume_relaxation", c.volumeRelaxation},
      {"mps.shifting_coefficient", c.shiftingCoefficient},
      {"mps.tensile_correction", c.pressure.tensileCorrection},
      {"mps.wall_subdivision", static_cast<double>(c.wallSubdivision)},
      {"eos.ratio", c.eos.c0 / *c.uMax},
      {"eos.gamma", c.eos.gamma},
  };
  for (const auto& [key, value] : numbers) {
    ASSERT_TRUE(readme.count(key)) << key << " has no row in mpsCases/README.md";
    EXPECT_DOUBLE_EQ(value, leadingNumber(readme.at(key))) << key;
  }
  const std::map<std::string, std::pair<bool, std::string>> choices = {
      {"turbulence.model", {c.sps, "\"sps\""}},
      {"turbulence.wall_law", {!c.wallLaw.enabled, "false"}},
      {"mps.density", {c.densityModel == DensityModel::Continuity, "\"continuity\""}},
      {"mps.shifting", {!c.shifting, "\"none\""}},
      {"mps.density_diffusion_reach", {!c.diffusionInterior, "\"all\""}},
      {"mps.divergence_correction", {!c.divergenceCorrection, "false"}},
      {"mps.particle_volume", {c.compressedVolumes, "\"compressed\""}},
      {"mps.wall_pressure", {c.wallPressure == WallPressure::Fitted, "\"fitted\""}},
      {"mps.wall_force", {!c.pressure.wallNormalOnly, "\"pairwise\""}},
      {"mps.negative_pressure", {c.tension == Tension::Keep, "\"keep\""}},
      {"mps.kernel", {c.kernel == KernelShape::Wendland, "\"wendland\""}},
      {"mps.scheme", {c.scheme == Scheme::Generalized, "\"generalized\""}},
      {"mps.wall_layout", {c.wallLayout == WallLayout::Geometry, "\"geometry\""}},
      {"mps.walls", {!c.integratedWalls, "\"particles\""}},
      {"mps.wall_mirror", {c.pressure.mirror == WallMirror::Kinematic, "\"kinematic\""}},
      {"mps.pressure_gradient", {c.pressure.form == PressureGradientForm::Conservative, "\"conservative\""}},
      {"mps.gradient_correction", {!c.pressure.corrected, "false"}},
      {"mps.shifting_velocity_correction", {c.shiftingVelocityCorrection, "true"}},
  };
  for (const auto& [key, expected] : choices) {
    ASSERT_TRUE(readme.count(key)) << key << " has no row in mpsCases/README.md";
    EXPECT_TRUE(expected.first) << key << ": the loader's default is not " << expected.second;
    EXPECT_EQ(readme.at(key).rfind(expected.second, 0), 0u) << key << ": README says " << readme.at(key);
  }
}

// The scene's tables: the top level, [particles], [physics]'s gravity, [time]'s
// intervals, [[walls]], [[fluid]], [inlet], [outlet], [storage], [averaging] and [domain]
// on the minimal tank and on a channel made of it, leaving out every key with a default;
// [bed] and [mesh] on the case files that leave theirs out. Defaults that follow from
// other keys are held to the README's words and to the loader's value.
TEST(CaseDefaults, TheReadmePrintsTheDefaultsOfTheSceneTables) {
  const auto readme = readmeDefaults();
  auto says = [&](const std::string& key, const std::string& text) {
    ASSERT_TRUE(readme.count(key)) << key << " has no row in mpsCases/README.md";
    EXPECT_EQ(readme.at(key), text) << key;
  };
  auto number = [&](const std::string& key) {
    EXPECT_TRUE(readme.count(key)) << key << " has no row in mpsCases/README.md";
    return readme.count(key) ? leadingNumber(readme.at(key)) : std::nan("");
  };
  const std::string openEnds = R"(
[inlet]
type = "buffer"
x = 0.1
bed = 0.0
depth = 0.1
velocity = 0.5
[outlet]
type = "free"
x = 0.9
)";

  {
    SCOPED_TRACE("closed tank");
    const CaseConfig c = loadCaseText(kMinimalCase + "[averaging]\nstart = 0.05\n", "minimal.toml");
    says("top.name", "file stem");
    EXPECT_EQ(c.name, "minimal");
    says("particles.lattice_origin", "[0, 0]");
    EXPECT_EQ(c.latticeOrigin, Vec2(0.0, 0.0));
    says("physics.gravity", "[0, -9.81]");
    EXPECT_EQ(c.gravity, Vec2(0.0, -9.81));
    says("time.output_interval", "end_time/20");
    EXPECT_DOUBLE_EQ(c.outputInterval, c.endTime / 20.0);
    says("time.probe_interval", "output_interval/10");
    EXPECT_DOUBLE_EQ(c.probeInterval, c.outputInterval / 10.0);
    says("walls.name", "\"wall\"");
    EXPECT_EQ(c.walls.at(0).name, "wall");
    says("walls.fluid_side", "\"left\"");
    EXPECT_TRUE(c.walls.at(0).fluidOnLeft);
    says("fluid.velocity", "[0, 0]");
    EXPECT_EQ(c.fluid.at(0).velocity, Vec2(0.0, 0.0));
    says("fluid.clip_to_walls", "false");
    EXPECT_FALSE(c.fluid.at(0).clipToWalls);
    says("fluid.hydrostatic", "false");
    EXPECT_FALSE(c.fluid.at(0).hydrostatic);
    says("inlet.type", "\"none\"");
    EXPECT_EQ(c.inlet.type, InletType::None);
    says("outlet.type", "\"none\"");
    EXPECT_EQ(c.outlet.type, OutletType::None);
    says("storage.particles", "max(2000, half the fluid) with open boundaries");
    EXPECT_EQ(c.storageParticles, 0);  // no open boundary
    says("averaging.start", "—");
    says("averaging.end", "end_time");
    ASSERT_TRUE(c.averagingWindow);
    EXPECT_DOUBLE_EQ(c.averagingWindow->second, c.endTime);
    says("mps.dummy_layers", "ceil(max r_e/Δl) − 1");
    EXPECT_EQ(c.dummyLayers, static_cast<int>(std::ceil(std::max(c.reDensity, c.reLaplacian))) - 1);
    // the walls' extent [0, 1] x [0, 0.5], the dummy layers and two spacings around it,
    // half its height above
    says("domain.min", "walls' extent + dummy layers");
    says("domain.max", "+ half the height above");
    const double margin = (c.dummyLayers + 2) * c.spacing;
    EXPECT_NEAR((c.domain.min - Vec2(-margin, -margin)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((c.domain.max - Vec2(1.0 + margin, 0.5 + std::max(margin, 0.25))).norm(), 0.0, 1e-12);
  }
  for (const bool paper : {false, true}) {
    SCOPED_TRACE(paper ? "channel, scheme paper" : "channel");
    const CaseConfig c = loadCaseText(kMinimalCase + openEnds, "channel.toml",
                                      paper ? std::vector<std::string>{"mps.scheme=\"paper\""} : std::vector<std::string>{});
    says("inlet.mode", "\"depth\"");
    EXPECT_EQ(c.inlet.mode, InletMode::DepthVelocity);
    says("inlet.profile", "\"uniform\"");
    EXPECT_EQ(c.inlet.profile, InletProfile::Uniform);
    EXPECT_DOUBLE_EQ(c.inlet.powerExponent, number("inlet.power_exponent"));
    says("inlet.layers", "ceil(re_laplacian)");
    EXPECT_EQ(c.inlet.layers, static_cast<int>(std::ceil(c.reLaplacian)));
    says("inlet.depth_gauge_offset", "5 Δl");
    EXPECT_DOUBLE_EQ(c.inlet.depthGaugeOffset, 5.0 * c.spacing);
    EXPECT_DOUBLE_EQ(c.inlet.depthRelaxation, number("inlet.depth_relaxation"));
    EXPECT_DOUBLE_EQ(c.inlet.minGap, number("inlet.min_gap"));
    ASSERT_TRUE(readme.count("inlet.ramp_time"));
    EXPECT_DOUBLE_EQ(c.inlet.rampTime, paper ? paperNumber(readme.at("inlet.ramp_time")) : number("inlet.ramp_time"));
    says("outlet.sink_y", "−∞");
    EXPECT_EQ(c.outlet.sinkY, -std::numeric_limits<double>::infinity());
    // 0.5 m x 0.2 m of water at 0.02 m: 250 particles, half of them under the floor of 2000
    EXPECT_EQ(c.storageParticles, 2000);
  }
  {
    SCOPED_TRACE("curvedBed_q1115.toml: [bed] type = \"hump\" and a [mesh] with cell_size and top only");
    const CaseConfig c = loadCase(test::sourcePath("mpsCases/curvedBed_q1115.toml"));
    const auto* hump = dynamic_cast<const geometry::Hump*>(c.bed.get());
    ASSERT_NE(hump, nullptr);
    // upstream_length and downstream_length: the hump's row, the later one of the two
    EXPECT_DOUBLE_EQ(hump->params().height, number("bed.height"));
    EXPECT_DOUBLE_EQ(hump->params().sigmaUpstream, number("bed.sigma_upstream"));
    EXPECT_DOUBLE_EQ(hump->params().sigmaDownstream, number("bed.sigma_downstream"));
    EXPECT_DOUBLE_EQ(hump->params().upstreamLength, number("bed.upstream_length"));
    EXPECT_DOUBLE_EQ(hump->params().downstreamLength, number("bed.downstream_length"));
    ASSERT_TRUE(c.mesh);
    says("mesh.thickness", "cell_size");
    EXPECT_DOUBLE_EQ(c.mesh->thickness, c.mesh->cellSize);
    EXPECT_DOUBLE_EQ(c.mesh->farCellFactor, number("mesh.far_cell_factor"));
    says("mesh.fine_from", "the inlet");
    EXPECT_EQ(c.mesh->fineFrom, -std::numeric_limits<double>::infinity());
  }
  {
    SCOPED_TRACE("ogee45_H100.toml: [bed] type = \"wes_ogee\" without upstream_height");
    const CaseConfig c = loadCase(test::sourcePath("mpsCases/ogee45_H100.toml"));
    const auto* ogee = dynamic_cast<const geometry::WesOgee*>(c.bed.get());
    ASSERT_NE(ogee, nullptr);
    says("bed.upstream_height", "`weir_height`");
    EXPECT_DOUBLE_EQ(ogee->params().upstreamHeight, ogee->params().weirHeight);
  }
}
