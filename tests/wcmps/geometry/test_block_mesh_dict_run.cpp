// The written blockMeshDicts through OpenFOAM v1912 itself (method §5): blockMesh must build
// each scene's mesh and checkMesh must pass it ("Mesh OK."), with the layout's cell count.
#include "mesh_cases.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace wcmps::geometry {
namespace {

namespace fs = std::filesystem;
using test::MeshCase;

const char* const kControlDict =
    "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object controlDict;\n}\n"
    "application blockMesh;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime 1;\ndeltaT 1;\n"
    "writeControl timeStep;\nwriteInterval 1;\nwriteFormat ascii;\nwritePrecision 10;\n";

// checkMesh builds an fvMesh, which reads the scheme and solver dictionaries.
const char* const kFvSchemes =
    "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object fvSchemes;\n}\n"
    "ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\ndivSchemes { default none; }\n"
    "laplacianSchemes { default Gauss linear corrected; }\ninterpolationSchemes { default linear; }\n"
    "snGradSchemes { default corrected; }\n";
const char* const kFvSolution =
    "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object fvSolution;\n}\n";

// Runs an OpenFOAM utility on the case, its output into log; returns the exit status.
int runFoam(const std::string& utility, const fs::path& caseDir, const fs::path& log) {
  // Without WM_PROJECT_DIR the Debian build cannot find etc/controlDict.
  const std::string command = "WM_PROJECT_DIR=/usr/share/openfoam /usr/bin/" + utility + " -case '" + caseDir.string() +
                              "' > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class BlockMeshRunTest : public ::testing::TestWithParam<MeshCase> {};

TEST_P(BlockMeshRunTest, BlockMeshBuildsItAndCheckMeshPassesIt) {
  if (!fs::exists("/usr/bin/blockMesh") || !fs::exists("/usr/bin/checkMesh"))
    GTEST_SKIP() << "OpenFOAM (/usr/bin/blockMesh, /usr/bin/checkMesh) is not installed";
  const MeshCase& c = GetParam();
  const fs::path caseDir = fs::path(WCMPS_BINARY_DIR) / "tests" / "geometry" / "meshes" / c.name;
  fs::remove_all(caseDir);
  fs::create_directories(caseDir / "system");
  std::ofstream(caseDir / "system" / "controlDict") << kControlDict;
  std::ofstream(caseDir / "system" / "fvSchemes") << kFvSchemes;
  std::ofstream(caseDir / "system" / "fvSolution") << kFvSolution;
  const BlockLayout layout = blockLayoutOf(c.spec());
  {
    std::ofstream dict(caseDir / "system" / "blockMeshDict");
    writeBlockMeshDict(dict, c.spec());
  }

  ASSERT_EQ(runFoam("blockMesh", caseDir, caseDir / "log.blockMesh"), 0) << slurp(caseDir / "log.blockMesh");
  EXPECT_EQ(slurp(caseDir / "log.blockMesh").find("Warning"), std::string::npos) << slurp(caseDir / "log.blockMesh");
  ASSERT_EQ(runFoam("checkMesh", caseDir, caseDir / "log.checkMesh"), 0) << slurp(caseDir / "log.checkMesh");
  const std::string check = slurp(caseDir / "log.checkMesh");
  EXPECT_NE(check.find("Mesh OK."), std::string::npos) << check;

  std::smatch cells;
  ASSERT_TRUE(std::regex_search(check, cells, std::regex("\n +cells: +([0-9]+)\n"))) << check;
  EXPECT_EQ(std::stol(cells[1]), layout.cellCount());
  // The mesh fills the scene's domain: its volume is the area between the bed and the top
  // times the thickness, up to the cells' chords across the curved bed.
  Polyline boundary = c.bed->bedPolyline(1e-4);
  boundary.points.emplace_back(c.bed->xMax(), c.yTop);
  boundary.points.emplace_back(c.bed->xMin(), c.yTop);
  double area = 0.0;
  for (std::size_t i = 0; i < boundary.points.size(); ++i) {
    const Vec2& p = boundary.points[i];
    const Vec2& q = boundary.points[(i + 1) % boundary.points.size()];
    area += 0.5 * (p.x() * q.y() - q.x() * p.y());
  }
  std::smatch volume;
  ASSERT_TRUE(std::regex_search(check, volume, std::regex("Total volume = ([-0-9.e+]+)\\."))) << check;
  EXPECT_NEAR(std::stod(volume[1]), area * c.cellSize, 2e-4 * area * c.cellSize);
  // Well inside checkMesh's 70 degree limit, so interFoam needs no heroic corrections.
  std::smatch nonOrth;
  ASSERT_TRUE(std::regex_search(check, nonOrth, std::regex("non-orthogonality Max: ([0-9.e+]+)"))) << check;
  EXPECT_LT(std::stod(nonOrth[1]), 50.0);
  // Every patch made it into the mesh.
  for (const char* patch : {"inlet", "outlet", "bed", "atmosphere", "frontAndBack"})
    EXPECT_TRUE(std::regex_search(check, std::regex(std::string("\n +") + patch + " +[0-9]+ +[0-9]+ +ok"))) << patch;
}

INSTANTIATE_TEST_SUITE_P(Scenes, BlockMeshRunTest, ::testing::ValuesIn(test::meshCases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace wcmps::geometry
