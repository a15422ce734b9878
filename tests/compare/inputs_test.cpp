// Reading the small text inputs: CSV, reference curves, lines files.
#include "csv_table.hpp"
#include "error.hpp"
#include "lines_config.hpp"
#include "reference.hpp"
#include "synthetic.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;
using mpsvof::InputError;

namespace {
// Runs `f`, expects an InputError whose message contains every one of `parts`.
template <class F>
void expectInputError(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    for (const auto& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(Csv, CommentsHeaderAndRowsLikeTheWesReference) {
  const auto dir = synth::freshDir("csv");
  synth::writeText(dir / "r.csv", "# comment\n# another\nx_over_Hd,y_over_Hd\n-1.0,0.933\n0.0,0.755\n+1.0,0.145\n");
  const auto t = mpsvof::readCsv(dir / "r.csv");
  ASSERT_EQ(t.header.size(), 2u);
  EXPECT_EQ(t.header[1], "y_over_Hd");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_DOUBLE_EQ(t.rows[2][0], 1.0);
}

TEST(Csv, RaggedRowAndMissingFileNameTheFile) {
  const auto dir = synth::freshDir("csv");
  synth::writeText(dir / "bad.csv", "x,y\n1,2\n3\n");
  expectInputError([&] { (void)mpsvof::readCsv(dir / "bad.csv"); }, {"bad.csv", "line 3"});
  expectInputError([&] { (void)mpsvof::readCsv(dir / "none.csv"); }, {"none.csv", "not found"});
}

// The USACE upper nappe the ogee lines files score against, kept in the repository.
const fs::path kWesNappe = fs::path(MPSVOF_SOURCE_DIR) / "compare" / "lines" / "refs" / "wes_upper_nappe_Hd1.csv";

TEST(Reference, TheWesNappeIsInTheRepositoryWithItsHeader) {
  ASSERT_TRUE(fs::exists(kWesNappe)) << kWesNappe;
  const auto t = mpsvof::readCsv(kWesNappe);  // the comment header is skipped
  ASSERT_EQ(t.header.size(), 2u);
  EXPECT_EQ(t.header[0], "x_over_Hd");
  EXPECT_EQ(t.header[1], "y_over_Hd");
  ASSERT_EQ(t.rows.size(), 15u);
  EXPECT_DOUBLE_EQ(t.rows.front()[0], -1.0);
  EXPECT_DOUBLE_EQ(t.rows[5][0], 0.0);  // the apex station
  EXPECT_DOUBLE_EQ(t.rows[5][1], 0.755);
  EXPECT_DOUBLE_EQ(t.rows.back()[0], 1.8);
  EXPECT_DOUBLE_EQ(t.rows.back()[1], -0.857);
}

TEST(Reference, ScaleAndOffsetMapTheNormalisedNappeOntoTheScene) {
  const fs::path file = kWesNappe;
  mpsvof::ReferenceSpec spec;
  spec.file = file;
  spec.coordColumn = "x_over_Hd";
  spec.valueColumn = "y_over_Hd";
  spec.coordScale = spec.valueScale = 0.05;  // H_d
  spec.coordOffset = 0.01;                   // apex x
  spec.valueOffset = 0.2;                    // apex y
  const mpsvof::ReferenceCurve curve(spec);
  EXPECT_NEAR(*curve.at(0.01), 0.2 + 0.05 * 0.755, 1e-12);  // the apex station
  EXPECT_NEAR(*curve.at(0.01 - 0.05), 0.2 + 0.05 * 0.933, 1e-12);
  EXPECT_FALSE(curve.at(0.01 - 0.05 * 1.01));  // upstream of the table: not compared
  EXPECT_FALSE(curve.at(0.01 + 0.05 * 1.81));
}

TEST(Reference, LinearBetweenRowsAndUnsortedInputIsSorted) {
  const auto dir = synth::freshDir("ref");
  synth::writeText(dir / "r.csv", "t,x\n2,20\n0,0\n1,10\n");
  mpsvof::ReferenceSpec spec;
  spec.file = dir / "r.csv";
  const mpsvof::ReferenceCurve curve(spec);
  EXPECT_NEAR(*curve.at(0.25), 2.5, 1e-12);
  EXPECT_NEAR(*curve.at(2.0), 20.0, 1e-12);
}

TEST(LinesConfig, ReadsEveryKindOfLine) {
  const auto dir = synth::freshDir("lines");
  synth::writeText(dir / "bed.csv", "x,y\n0,0\n0.5,0\n1,0\n");
  synth::writeText(dir / "ref.csv", "y,u\n0,1\n1,2\n");
  synth::writeText(dir / "scene.toml", R"(
scene = "demo"
spacing = 0.01
kernel_radius = 2.1
[window]
start = 1.0
end = 2.0
[[profile]]
name = "crest"
start = [0.0, 0.0]
end = [0.0, 0.1]
points = 11
[[profile.reference]]
file = "ref.csv"
quantity = "speed_norm"
columns = ["y", "u"]
scale = 2.0
[[bed_pressure]]
name = "bed"
csv = "bed.csv"
x_range = [0.1, 0.9]
[[surface]]
name = "fs"
x = [0.0, 1.0]
stations = 5
y = [0.0, 0.5]
[[gauge]]
name = "g1"
x = 0.3
y = [0.0, 0.5]
[[front]]
name = "surge"
start = [0.0, 0.005]
end = [1.0, 0.005]
)");
  const auto cfg = mpsvof::readLinesConfig(dir / "scene.toml");
  EXPECT_EQ(cfg.scene, "demo");
  EXPECT_DOUBLE_EQ(*cfg.spacing, 0.01);
  EXPECT_DOUBLE_EQ(*cfg.windowEnd, 2.0);
  ASSERT_EQ(cfg.profiles.size(), 1u);
  ASSERT_EQ(cfg.profiles[0].references.size(), 1u);
  EXPECT_EQ(cfg.profiles[0].references[0].quantity, "speed_norm");
  EXPECT_DOUBLE_EQ(cfg.profiles[0].references[0].coordScale, 2.0);
  EXPECT_EQ(cfg.profiles[0].references[0].file, dir / "ref.csv");
  ASSERT_EQ(cfg.bedPressures.size(), 1u);
  EXPECT_EQ(cfg.bedPressures[0].bed.size(), 3u);
  EXPECT_DOUBLE_EQ(cfg.bedPressures[0].offsetSpacings, 0.5);
  EXPECT_EQ(cfg.surfaces[0].stations, 5u);
  EXPECT_DOUBLE_EQ(cfg.gauges[0].bed, 0.0);
  EXPECT_EQ(cfg.fronts[0].points, 200u);
}

TEST(LinesConfig, TyposAndBadValuesNameFileLineAndKey) {
  const auto dir = synth::freshDir("lines");
  synth::writeText(dir / "typo.toml", "[[surface]]\nname = \"fs\"\nx = [0, 1]\ny = [0, 1]\nstation = 5\n");
  expectInputError([&] { (void)mpsvof::readLinesConfig(dir / "typo.toml"); },
                   {"typo.toml", "5:", "surface[0].station", "unknown key"});
  synth::writeText(dir / "range.toml", "[[surface]]\nname = \"fs\"\nx = [1, 0]\ny = [0, 1]\n");
  expectInputError([&] { (void)mpsvof::readLinesConfig(dir / "range.toml"); }, {"range.toml", "surface[0].x"});
  synth::writeText(dir / "noref.toml",
                   "[[surface]]\nname = \"fs\"\nx = [0, 1]\ny = [0, 1]\n[[surface.reference]]\nfile = \"nope.csv\"\n");
  expectInputError([&] { (void)mpsvof::readLinesConfig(dir / "noref.toml"); }, {"nope.csv", "not found"});
  synth::writeText(dir / "dup.toml", "[[surface]]\nname = \"a\"\nx = [0, 1]\ny = [0, 1]\n"
                                     "[[gauge]]\nname = \"a\"\nx = 0.5\ny = [0, 1]\n");
  expectInputError([&] { (void)mpsvof::readLinesConfig(dir / "dup.toml"); }, {"dup.toml", "'a'"});
  synth::writeText(dir / "syntax.toml", "scene = \n");
  expectInputError([&] { (void)mpsvof::readLinesConfig(dir / "syntax.toml"); }, {"syntax.toml", "1:"});
}

TEST(LinesConfig, EverySceneFileInCompareLinesParses) {
  // Every reference they name is in the repository (compare/lines/refs/): nothing to skip.
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(MPSVOF_SOURCE_DIR) / "compare" / "lines"))
    if (e.path().extension() == ".toml") {
      EXPECT_NO_THROW((void)mpsvof::readLinesConfig(e.path())) << e.path();
      ++n;
    }
  EXPECT_GE(n, 4u);
}

namespace {
// Makes `dir` the working directory for the scope, and restores the old one.
struct WorkingDirectory {
  explicit WorkingDirectory(const fs::path& dir) : old(fs::current_path()) { fs::current_path(dir); }
  ~WorkingDirectory() { fs::current_path(old); }
  WorkingDirectory(const WorkingDirectory&) = delete;
  WorkingDirectory& operator=(const WorkingDirectory&) = delete;
  fs::path old;
};
}  // namespace

TEST(LinesConfig, RelativeReferencePathsAreResolvedAgainstTheLinesFileNotTheWorkingDirectory) {
  const fs::path linesDir = fs::path(MPSVOF_SOURCE_DIR) / "compare" / "lines";
  const auto elsewhere = synth::freshDir("cwd");
  for (const char* scene : {"ogee45_H100.toml", "ogee60_H100.toml"}) {
    // From an unrelated working directory, the lines file named by its absolute path ...
    {
      const WorkingDirectory cwd(elsewhere);
      const auto cfg = mpsvof::readLinesConfig(linesDir / scene);
      ASSERT_EQ(cfg.surfaces.size(), 1u) << scene;
      ASSERT_EQ(cfg.surfaces[0].references.size(), 1u) << scene;
      EXPECT_TRUE(fs::equivalent(cfg.surfaces[0].references[0].file, kWesNappe)) << scene;
      ASSERT_EQ(cfg.bedPressures.size(), 1u) << scene;
      EXPECT_TRUE(fs::exists(cfg.bedPressures[0].bedSource)) << cfg.bedPressures[0].bedSource;
    }
    // ... and from the repository root and from compare/, by a relative path.
    for (const auto& [dir, rel] : {std::pair{fs::path(MPSVOF_SOURCE_DIR), fs::path("compare/lines") / scene},
                                   std::pair{fs::path(MPSVOF_SOURCE_DIR) / "compare", fs::path("lines") / scene}}) {
      const WorkingDirectory cwd(dir);
      const auto cfg = mpsvof::readLinesConfig(rel);
      ASSERT_EQ(cfg.surfaces.size(), 1u) << scene;
      EXPECT_TRUE(fs::equivalent(cfg.surfaces[0].references[0].file, kWesNappe)) << dir << " " << rel;
    }
  }
}
