// Block layouts of the scenes (method §5): a conforming, closed, near-square multi-block
// topology whose bed sides are the bed polyline itself.
#include "mesh_cases.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <utility>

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
    EXPECT_LT(std::max(dx, dy), 2.0 * spec.cellSize) << "block " << i;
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

INSTANTIATE_TEST_SUITE_P(Scenes, BlockLayoutTest, ::testing::ValuesIn(test::meshCases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace wcmps::geometry
