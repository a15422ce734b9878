// Block layouts of the scenes (method §5): a conforming, closed, near-square multi-block
// topology whose bed sides are the bed polyline itself.
#include "mesh_cases.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace wcmps::geometry {
namespace {

using test::MeshCase;

class BlockLayoutTest : public ::testing::TestWithParam<MeshCase> {
 protected:
  BlockMeshSpec spec = GetParam().spec();
  BlockLayout layout = blockLayoutOf(spec);

  // The side from a to b as drawn: its curved edge if it has one, else the straight line.
  [[nodiscard]] Polyline sidePath(int a, int b) const {
    Polyline path;
    path.points.push_back(layout.vertices[static_cast<std::size_t>(a)]);
    for (const auto& e : layout.edges) {
      if (e.from == a && e.to == b) path.points.insert(path.points.end(), e.interior.begin(), e.interior.end());
      if (e.from == b && e.to == a) path.points.insert(path.points.end(), e.interior.rbegin(), e.interior.rend());
    }
    path.points.push_back(layout.vertices[static_cast<std::size_t>(b)]);
    return path;
  }
};

TEST_P(BlockLayoutTest, InternalSidesConformAndTheBoundaryIsClosedByThePatches) {
  std::map<std::pair<int, int>, std::vector<int>> counts;  // undirected side -> cell counts
  std::map<std::pair<int, int>, int> directed;             // side as the block walks it
  for (const auto& b : layout.blocks)
    for (int s = 0; s < 4; ++s) {
      const int a = b.corners[static_cast<std::size_t>(s)];
      const int c = b.corners[static_cast<std::size_t>((s + 1) % 4)];
      counts[{std::min(a, c), std::max(a, c)}].push_back(s % 2 == 0 ? b.nx : b.ny);
      ++directed[{a, c}];
    }
  std::map<std::pair<int, int>, int> inPatches;
  for (const auto& p : layout.patches)
    for (const auto& s : p.sides) ++inPatches[{s.from, s.to}];
  for (const auto& [side, n] : counts) {
    ASSERT_LE(n.size(), 2U) << side.first << "-" << side.second;
    if (n.size() == 2) {
      EXPECT_EQ(n[0], n[1]) << "internal side " << side.first << "-" << side.second;
      EXPECT_EQ(inPatches.count({side.first, side.second}) + inPatches.count({side.second, side.first}), 0U);
    } else {
      const auto walked = directed.count({side.first, side.second}) ? side : std::make_pair(side.second, side.first);
      EXPECT_EQ(inPatches[walked], 1) << "boundary side " << walked.first << "-" << walked.second;
    }
  }
  for (const auto& [side, n] : inPatches) EXPECT_EQ(directed.count(side), 1U) << side.first << "-" << side.second;
}

TEST_P(BlockLayoutTest, BlocksAreCounterClockwiseAndNearSquare) {
  for (std::size_t i = 0; i < layout.blocks.size(); ++i) {
    const auto& b = layout.blocks[i];
    double area = 0.0;
    for (int s = 0; s < 4; ++s) {
      const Vec2& p = layout.vertices[static_cast<std::size_t>(b.corners[static_cast<std::size_t>(s)])];
      const Vec2& q = layout.vertices[static_cast<std::size_t>(b.corners[static_cast<std::size_t>((s + 1) % 4)])];
      area += p.x() * q.y() - q.x() * p.y();
    }
    EXPECT_GT(area, 0.0) << "block " << i;
    const auto side = [&](int s) {
      return sidePath(b.corners[static_cast<std::size_t>(s)], b.corners[static_cast<std::size_t>((s + 1) % 4)]).length();
    };
    const double dx = 0.5 * (side(0) + side(2)) / b.nx;
    const double dy = 0.5 * (side(1) + side(3)) / b.ny;
    EXPECT_GT(dx / dy, 0.5) << "block " << i;
    EXPECT_LT(dx / dy, 2.0) << "block " << i;
    EXPECT_GT(std::min(dx, dy), 0.5 * spec.cellSize) << "block " << i;
    const double largest = b.x.uniform() && b.y.uniform() ? spec.cellSize : spec.coarsening.farCellSize;
    EXPECT_LT(std::max(dx, dy), 2.0 * largest) << "block " << i;
  }
}

TEST_P(BlockLayoutTest, BedSidesAreTheBedPolyline) {
  const Polyline bed = spec.bed.bedPolyline(0.25 * spec.cellSize);
  const auto patch = std::find_if(layout.patches.begin(), layout.patches.end(), [](const auto& p) { return p.name == "bed"; });
  ASSERT_NE(patch, layout.patches.end());
  EXPECT_EQ(patch->type, "wall");
  // Walking the bed sides in order visits bed polyline vertices only, in order, start to end.
  std::size_t at = 0;
  EXPECT_EQ(layout.vertices[static_cast<std::size_t>(patch->sides.front().from)], bed.points.front());
  for (const auto& s : patch->sides) {
    const Polyline path = sidePath(s.from, s.to);
    ASSERT_EQ(path.points.front(), bed.points[at]);
    for (std::size_t i = 1; i < path.points.size(); ++i) {
      // bed.points[at] is path.points[i - 1]; a straight side may skip the polyline's
      // intermediate points, but only those on the line itself.
      for (++at; at < bed.points.size() && bed.points[at] != path.points[i]; ++at) {
        const Vec2 u = (path.points[i] - path.points[i - 1]).normalized();
        const Vec2 r = bed.points[at] - path.points[i - 1];
        EXPECT_LT(std::abs(u.x() * r.y() - u.y() * r.x()), 1e-12) << "bed vertex " << at << " off a straight side";
      }
      ASSERT_LT(at, bed.points.size()) << "side " << s.from << "-" << s.to << " leaves the bed";
    }
  }
  EXPECT_EQ(at + 1, bed.points.size());
}

// The cell sizes blockMesh makes of a graded side: per section round(cell fraction x cells)
// cells in a geometric progression from first to last = expansion, filling its length.
std::vector<double> cellSizes(double length, const GradedSide& side) {
  if (side.grading.uniform()) return std::vector<double>(static_cast<std::size_t>(side.cells), length / side.cells);
  std::vector<double> sizes;
  for (const auto& s : side.grading.sections) {
    const long n = std::lround(s.cellFraction * side.cells);
    const double r = n > 1 ? std::pow(s.expansion, 1.0 / static_cast<double>(n - 1)) : 1.0;
    double sum = 0.0;
    for (long k = 0; k < n; ++k) sum += std::pow(r, static_cast<double>(k));
    for (long k = 0; k < n; ++k) sizes.push_back(s.lengthFraction * length / sum * std::pow(r, static_cast<double>(k)));
  }
  return sizes;
}

TEST(GradedSide, UniformWhenTheFarCellIsNoLarger) {
  const GradedSide side = gradedSide(0.1, 0.005, 0.005, true);
  EXPECT_EQ(side.cells, 20);
  EXPECT_TRUE(side.grading.uniform());
}

// From 4 to 120 cells long: the fine end's cell is the cell size, no two neighbours differ
// by more than kCellGrowth, no cell exceeds one growth step past the far size, and the
// sections' cells are whole and fill the side.
TEST(GradedSide, GrowsFromTheFineEndByAtMostTheGrowthUpToTheFarCell) {
  const double fine = 0.005;
  const double far = 0.015;
  for (const bool fineAtStart : {true, false})
    for (double length = 4 * fine; length < 120 * fine; length += 0.37 * fine) {
      const GradedSide side = gradedSide(length, fine, far, fineAtStart);
      double cellSum = 0.0;
      for (const auto& s : side.grading.sections) {
        EXPECT_NEAR(s.cellFraction * side.cells, std::round(s.cellFraction * side.cells), 1e-9) << length;
        cellSum += s.cellFraction;
      }
      if (!side.grading.uniform()) {
        EXPECT_NEAR(cellSum, 1.0, 1e-12) << length;
      }
      std::vector<double> sizes = cellSizes(length, side);
      ASSERT_EQ(sizes.size(), static_cast<std::size_t>(side.cells)) << length;
      if (!fineAtStart) std::reverse(sizes.begin(), sizes.end());
      EXPECT_NEAR(std::accumulate(sizes.begin(), sizes.end(), 0.0), length, 1e-12) << length;
      EXPECT_NEAR(sizes.front(), fine, 1e-9) << length;
      for (std::size_t i = 1; i < sizes.size(); ++i) {
        EXPECT_LE(sizes[i] / sizes[i - 1], kCellGrowth + 1e-9) << length << " cell " << i;
        EXPECT_GE(sizes[i] / sizes[i - 1], 1.0 - 1e-9) << length << " cell " << i;
      }
      EXPECT_LE(sizes.back(), kCellGrowth * far) << length;
      if (length > 40 * fine) {
        EXPECT_GT(sizes.back(), far / kCellGrowth) << length;
      }
    }
}

TEST(GradedSide, JoinedSidesKeepTheirCellsAndLengths) {
  const GradedSide coarse = gradedSide(0.25, 0.005, 0.015, false);
  const GradedSide fine{60, {}};
  const GradedSide both = joined({{0.25, coarse}, {0.3, fine}});
  EXPECT_EQ(both.cells, coarse.cells + 60);
  const std::vector<double> sizes = cellSizes(0.55, both);
  const std::vector<double> first = cellSizes(0.25, coarse);
  ASSERT_EQ(sizes.size(), first.size() + 60);
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_NEAR(sizes[i], first[i], 1e-12) << i;
  for (std::size_t i = first.size(); i < sizes.size(); ++i) EXPECT_NEAR(sizes[i], 0.005, 1e-12) << i;
}

// The lean ogee's coarsening changes only the pool block's rows and the two upstream
// blocks' columns: the crest, chute and air blocks are those of the uniform layout.
TEST(WesOgeeLayout, CoarseningTouchesOnlyThePoolAndTheApproach) {
  const WesOgee lean(test::ogee60Lean());
  const BlockLayout uniform = lean.blockLayout(0.15, 0.005, 0.00125, {});
  const BlockLayout coarse = lean.blockLayout(0.15, 0.005, 0.00125, Coarsening{0.015, -0.35});
  ASSERT_EQ(uniform.blocks.size(), coarse.blocks.size());
  EXPECT_EQ(uniform.vertices, coarse.vertices);
  EXPECT_LT(coarse.blocks[0].ny, uniform.blocks[0].ny);
  EXPECT_LT(coarse.blocks[0].nx, uniform.blocks[0].nx);
  EXPECT_FALSE(coarse.blocks[0].y.uniform());
  EXPECT_TRUE(coarse.blocks[1].y.uniform());
  ASSERT_EQ(coarse.blocks[0].x.sections.size(), coarse.blocks[1].x.sections.size());  // one shared side
  for (std::size_t i = 0; i < coarse.blocks[0].x.sections.size(); ++i)
    EXPECT_EQ(coarse.blocks[0].x.sections[i].lengthFraction, coarse.blocks[1].x.sections[i].lengthFraction);
  for (std::size_t b = 2; b < coarse.blocks.size(); ++b) {
    EXPECT_EQ(coarse.blocks[b].nx, uniform.blocks[b].nx) << b;
    EXPECT_EQ(coarse.blocks[b].ny, uniform.blocks[b].ny) << b;
    EXPECT_TRUE(coarse.blocks[b].x.uniform() && coarse.blocks[b].y.uniform()) << b;
  }
  EXPECT_LT(coarse.cellCount(), 0.85 * uniform.cellCount());
  // The approach keeps the cell size from fineFromX on.
  const auto& x = coarse.blocks[0].x.sections;
  EXPECT_EQ(x.back().expansion, 1.0);
  const auto& v = coarse.vertices;
  const double length = ((v[1] - v[0]).x() + (v[2] - v[3]).x() + (v[5] - v[4]).x()) / 3.0;  // the upstream sides' mean
  EXPECT_NEAR(x.back().lengthFraction * length, length - (-0.35 - lean.xMin()), 1e-12);  // from x = -0.35 on
  EXPECT_NEAR(x.back().lengthFraction * length / (x.back().cellFraction * coarse.blocks[0].nx), 0.005, 0.005 * 0.02);
  // The hump has no such layout.
  EXPECT_THROW((void)Hump().blockLayout(0.8, 0.03, 0.0075, Coarsening{0.09, -1.0}), std::invalid_argument);
  // Nor an approach fine from downstream of the face.
  EXPECT_THROW((void)lean.blockLayout(0.15, 0.005, 0.00125, Coarsening{0.015, -0.01}), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Scenes, BlockLayoutTest, ::testing::ValuesIn(test::meshCases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace wcmps::geometry
