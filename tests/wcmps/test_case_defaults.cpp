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
