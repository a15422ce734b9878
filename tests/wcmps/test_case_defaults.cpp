// One source for each default: the settings structs hold them, the loader reads them
// back, and mpsCases/README.md's key tables must print the same values. This reads the
// README's rows (| `key` | type | default | meaning |) and holds them to what the loader
// gives a case that leaves the keys out.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

using namespace wcmps;

namespace {

// The default column of every key row under each `[table]` heading of the README.
std::map<std::string, std::string> readmeDefaults() {
  std::ifstream in(test::sourcePath("mpsCases/README.md"));
  std::map<std::string, std::string> out;
  const std::regex heading(R"(^`\[+(\w+)\]+`)"), row(R"(^\| `(\w+)` \| .*? \| (.*?) \| [^|]*)");
  std::string line, table;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, heading)) table = m[1];
    // the type column may hold "\|" (alternatives): split on unescaped bars only
    std::string cells = std::regex_replace(line, std::regex(R"(\\\|)"), "/");
    if (!table.empty() && std::regex_search(cells, m, row)) out[table + "." + m[1].str()] = m[2];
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
    SCOPED_TRACE(paper ? "scheme paper" : "scheme default");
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

// The [physics], [turbulence], [mps] and [eos] keys a case leaves out: a case with only
// what the loader requires.
TEST(CaseDefaults, TheReadmePrintsTheDefaultsOfEveryNumberAndChoice) {
  const auto readme = readmeDefaults();
  const CaseConfig c = loadCaseText(R"(
[particles]
spacing = 0.02
[eos]
u_max = 1.0
[time]
end_time = 0.1
[[walls]]
points = [[0.0, 0.5], [0.0, 0.0], [1.0, 0.0], [1.0, 0.5]]
[[fluid]]
min = [0.0, 0.0]
max = [0.5, 0.2]
)",
                                    "minimal.toml");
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
      {"mps.density", {c.densityModel == DensityModel::Summation, "\"summation\""}},
      {"mps.shifting", {!c.shifting, "\"none\""}},
      {"mps.wall_pressure", {c.wallPressure == WallPressure::Eos, "\"eos\""}},
      {"mps.wall_force", {!c.pressure.wallNormalOnly, "\"pairwise\""}},
      {"mps.negative_pressure", {c.tension == Tension::Zero, "\"zero\""}},
      {"mps.kernel", {c.kernel == KernelShape::Mps, "\"mps\""}},
  };
  for (const auto& [key, expected] : choices) {
    ASSERT_TRUE(readme.count(key)) << key << " has no row in mpsCases/README.md";
    EXPECT_TRUE(expected.first) << key << ": the loader's default is not " << expected.second;
    EXPECT_EQ(readme.at(key).rfind(expected.second, 0), 0u) << key << ": README says " << readme.at(key);
  }
}
