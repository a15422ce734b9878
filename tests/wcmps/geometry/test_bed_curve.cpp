// Bed polylines (method §5, Geometry) as the MPS wall generator and the blockMesh writer
// take them: upstream to downstream, fluid on the left, every joint a vertex.
#include "ogee_cases.hpp"
#include "wcmps/geometry/hump.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace wcmps::geometry {
namespace {

struct Scene {
  const char* name;
  std::shared_ptr<const BedCurve> bed;
  double maxSegment;
};

void PrintTo(const Scene& s, std::ostream* os) { *os << s.name; }

class BedPolylineTest : public ::testing::TestWithParam<Scene> {
 protected:
  const BedCurve& bed = *GetParam().bed;
  double seg = GetParam().maxSegment;
  Polyline line = bed.bedPolyline(seg);
};

TEST_P(BedPolylineTest, RunsFromInletToOutletThroughEveryJoint) {
  ASSERT_GE(line.points.size(), 2U);
  std::size_t next = 0;
  for (const Vec2& p : line.points)
    if (next < bed.jointCount() && p == bed.joint(next)) ++next;
  EXPECT_EQ(next, bed.jointCount()) << "joint " << next << " is not a vertex, in order";
  EXPECT_EQ(line.points.front(), bed.joint(0));
  EXPECT_EQ(line.points.back(), bed.joint(bed.jointCount() - 1));
}

TEST_P(BedPolylineTest, SegmentsAreShortAndGoDownstream) {
  for (std::size_t i = 1; i < line.points.size(); ++i) {
    const Vec2 d = line.points[i] - line.points[i - 1];
    EXPECT_LE(d.norm(), seg * (1.0 + 1e-9)) << i;
    EXPECT_GT(d.norm(), 0.0) << i;
    EXPECT_GE(d.x(), 0.0) << i;  // the beds are graphs of x, up to a vertical face
  }
}

TEST_P(BedPolylineTest, VerticesLieOnTheBed) {
  for (const Vec2& p : line.points) {
    const double top = bed.bedHeight(p.x());
    EXPECT_LE(p.y(), top + 1e-12) << p.transpose();
    // Below the top only on a vertical face, which rises from the floor.
    if (p.y() < top - 1e-12) {
      EXPECT_GE(p.y(), bed.joint(0).y() - 1e-12) << p.transpose();
    }
  }
}

TEST_P(BedPolylineTest, FluidIsOnTheLeft) {
  const double d = 2.0 * seg;
  for (int k = 1; k < 40; ++k) {
    const double x = bed.xMin() + (bed.xMax() - bed.xMin()) * k / 40.0;
    const Vec2 above(x, bed.bedHeight(x) + d);
    EXPECT_GT(line.signedDistance(above), 0.0) << "x = " << x;
    EXPECT_LE(line.signedDistance(above), d + 1e-12) << "x = " << x;
    EXPECT_LT(line.signedDistance(Vec2(x, bed.bedHeight(x) - d)), 0.0) << "x = " << x;
  }
  // The dummy layers: an offset to the right lies inside the solid.
  const Polyline dummy = line.offset(-d);
  for (std::size_t i = 0; i < dummy.points.size(); i += 7) EXPECT_LT(line.signedDistance(dummy.points[i]), 0.0) << i;
}

TEST_P(BedPolylineTest, JointRangesGiveTheSamePoints) {
  std::size_t offset = 0;
  for (std::size_t j = 0; j + 1 < bed.jointCount(); ++j) {
    const Polyline part = bed.bedPolyline(seg, j, j + 1);
    ASSERT_LE(offset + part.points.size(), line.points.size());
    for (std::size_t i = 0; i < part.points.size(); ++i) EXPECT_EQ(part.points[i], line.points[offset + i]) << j << ' ' << i;
    offset += part.points.size() - 1;
  }
  EXPECT_EQ(offset + 1, line.points.size());
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, BedPolylineTest,
    ::testing::Values(Scene{"ogee45", std::make_shared<WesOgee>(test::ogee45()), 0.001},
                      Scene{"ogee60", std::make_shared<WesOgee>(test::ogee60()), 0.0025},
                      Scene{"hump", std::make_shared<Hump>(), 0.005},
                      Scene{"ogee45coarse", std::make_shared<WesOgee>(test::ogee45()), 0.005}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace wcmps::geometry
