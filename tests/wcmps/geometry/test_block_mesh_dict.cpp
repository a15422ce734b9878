// The blockMeshDict text (method §5): patches, counts, byte-for-byte reproducibility.
#include "mesh_cases.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iomanip>
#include <regex>
#include <sstream>

namespace wcmps::geometry {
namespace {

using test::MeshCase;

std::string dictOf(const BlockMeshSpec& spec) {
  std::ostringstream out;
  writeBlockMeshDict(out, spec);
  return out.str();
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

class BlockMeshDictTest : public ::testing::TestWithParam<MeshCase> {
 protected:
  BlockMeshSpec spec = GetParam().spec();
  BlockLayout layout = blockLayoutOf(spec);
  std::string text = dictOf(spec);
};

TEST_P(BlockMeshDictTest, HasTheFivePatchesWithTheirTypes) {
  for (const auto& [name, type] : {std::pair{"inlet", "patch"}, std::pair{"outlet", "patch"}, std::pair{"bed", "wall"},
                                   std::pair{"atmosphere", "patch"}, std::pair{"frontAndBack", "empty"}}) {
    const std::regex entry("\n    " + std::string(name) + "\n    \\{\n        type " + type + ";\n");
    EXPECT_TRUE(std::regex_search(text, entry)) << name;
  }
  EXPECT_NE(text.find("object      blockMeshDict;"), std::string::npos);
  EXPECT_NE(text.find("\nscale 1;\n"), std::string::npos);  // v1912's convertToMeters
}

TEST_P(BlockMeshDictTest, CountsMatchTheLayout) {
  EXPECT_EQ(occurrences(text, "hex ("), layout.blocks.size());
  EXPECT_EQ(occurrences(text, ") simpleGrading ("), layout.blocks.size());
  const auto uniform = std::count_if(layout.blocks.begin(), layout.blocks.end(),
                                     [](const auto& blk) { return blk.x.uniform() && blk.y.uniform(); });
  EXPECT_EQ(occurrences(text, "simpleGrading (1 1 1)"), static_cast<std::size_t>(uniform));
  EXPECT_EQ(occurrences(text, "polyLine "), 2 * layout.edges.size());  // back and front
  const auto n = layout.vertices.size();
  EXPECT_NE(text.find(" // " + std::to_string(2 * n - 1) + "\n"), std::string::npos);
  EXPECT_EQ(text.find(" // " + std::to_string(2 * n) + "\n"), std::string::npos);
  // frontAndBack: two faces per block; the other patches one face per side.
  std::size_t sides = 0;
  for (const auto& p : layout.patches) sides += p.sides.size();
  EXPECT_EQ(occurrences(text, "            ("), sides + 2 * layout.blocks.size());
}

// A graded direction is printed as blockMesh's multi-section grading, x then y, z uniform.
TEST(BlockMeshDict, PrintsMultiSectionGrading) {
  BlockLayout layout;
  layout.vertices = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  layout.blocks = {{{0, 1, 2, 3}, 10, 4, {{{0.25, 0.5, 1.0}, {0.75, 0.5, 3.0}}}, {}}};
  std::ostringstream out;
  writeBlockMeshDict(out, layout, 0.1);
  EXPECT_NE(out.str().find("(10 4 1) simpleGrading (((0.250000000 0.500000000 1.000000000)"
                           "(0.750000000 0.500000000 3.000000000)) 1 1)\n"),
            std::string::npos)
      << out.str();
}

TEST_P(BlockMeshDictTest, IsByteForByteReproducible) {
  EXPECT_EQ(dictOf(spec), text);
  // The stream's own number formatting must not leak into the file.
  std::ostringstream odd;
  odd << std::scientific << std::setprecision(2) << std::showpos;
  writeBlockMeshDict(odd, spec);
  EXPECT_EQ(odd.str(), text);
}

INSTANTIATE_TEST_SUITE_P(Scenes, BlockMeshDictTest, ::testing::ValuesIn(test::meshCases()),
                         [](const auto& info) { return info.param.name; });

TEST(BlockMeshDict, Ogee45VerticesAreThePrintedBedPoints) {
  const auto cases = test::meshCases();
  const std::string text = dictOf(cases[0].spec());
  // Inlet floor corner, face foot, and the same at the front (z = cell size).
  EXPECT_NE(text.find("    (-0.250000000 -0.075000000 0.000000000) // 0\n"), std::string::npos);
  EXPECT_NE(text.find("    (-0.014090000 -0.075000000 0.000000000) // 1\n"), std::string::npos);
  EXPECT_NE(text.find("    (-0.250000000 -0.075000000 0.005000000) // 12\n"), std::string::npos);
  EXPECT_EQ(text.find("-0.000000000"), std::string::npos);
}

TEST(BlockMeshDict, RejectsATopBelowTheCrest) {
  const Hump hump;
  std::ostringstream out;
  EXPECT_THROW(writeBlockMeshDict(out, BlockMeshSpec{hump, 0.25, 0.03, 0.03}), std::invalid_argument);
  const WesOgee ogee(test::ogee45());
  EXPECT_THROW(writeBlockMeshDict(out, BlockMeshSpec{ogee, -0.01, 0.005, 0.005}), std::invalid_argument);
  EXPECT_THROW(writeBlockMeshDict(out, BlockMeshSpec{ogee, 0.15, 0.005, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace wcmps::geometry
