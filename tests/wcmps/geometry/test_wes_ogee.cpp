// The WES ogee bed (method §5, Geometry): exact joints, continuity, the method page's numbers.
#include "ogee_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace wcmps::geometry {
namespace {

using J = WesOgee::Joint;

struct Case {
  const char* name;
  WesOgeeSpec params;
  double specTangentX;  // method §5, in H_d, rounded as printed there
  double specTangentY;  // downward, in H_d
};

class WesOgeeTest : public ::testing::TestWithParam<Case> {
 protected:
  WesOgee ogee{GetParam().params};
  double hd = GetParam().params.designHead;
  double hp = GetParam().params.weirHeight;
  double m = std::tan(GetParam().params.chuteAngleDeg * std::acos(-1.0) / 180.0);
};

TEST_P(WesOgeeTest, SmoothJointsHaveContinuousPositionAndSlope) {
  for (std::size_t j : {J::kFaceTop, J::kR3R2, J::kR2R1, J::kApex, J::kTangent}) {
    const BedPiece& before = *ogee.pieces()[j - 1];
    const BedPiece& after = *ogee.pieces()[j];
    EXPECT_LT((before.end() - after.start()).norm(), 1e-9 * hd) << "joint " << j;
    const Vec2 t0 = before.tangent(before.length());
    const Vec2 t1 = after.tangent(0.0);
    EXPECT_LT((t0 - t1).norm(), 1e-9) << "joint " << j << ": " << t0.transpose() << " vs " << t1.transpose();
    if (j != J::kFaceTop) {  // dy/dx is infinite at the face top; the tangents cover it
      const double x = after.start().x();
      EXPECT_NEAR(before.slope(x), after.slope(x), 1e-9) << "joint " << j;
    }
  }
}

TEST_P(WesOgeeTest, FaceFootAndToeAreGenuineCorners) {
  const Vec2 floorDir = ogee.pieces()[J::kFaceFoot - 1]->tangent(0.0);
  const Vec2 faceDir = ogee.pieces()[J::kFaceFoot]->tangent(0.0);
  EXPECT_NEAR(floorDir.x(), 1.0, 1e-15);
  EXPECT_NEAR(faceDir.y(), 1.0, 1e-15);
  const Vec2 chuteDir = ogee.pieces()[J::kToe - 1]->tangent(0.0);
  const Vec2 apronDir = ogee.pieces()[J::kToe]->tangent(0.0);
  EXPECT_NEAR(std::atan2(-chuteDir.y(), chuteDir.x()) * 180.0 / std::acos(-1.0), GetParam().params.chuteAngleDeg, 1e-12);
  EXPECT_NEAR(apronDir.x(), 1.0, 1e-15);
}

TEST_P(WesOgeeTest, ApexIsTheHighestPointAndLevel) {
  const Vec2 apex = ogee.joint(J::kApex);
  EXPECT_NEAR(apex.x(), 0.0, 1e-15);
  EXPECT_NEAR(apex.y(), 0.0, 1e-15);
  EXPECT_NEAR(ogee.bedHeight(0.0), 0.0, 1e-15);
  EXPECT_NEAR(ogee.bedSlope(0.0), 0.0, 1e-15);
  for (double x = ogee.xMin(); x <= ogee.xMax(); x += 0.01 * hd) EXPECT_LE(ogee.bedHeight(x), 1e-15) << x;
}

TEST_P(WesOgeeTest, TangentPointSolvesTheSlopeEquation) {
  const Vec2 t = ogee.joint(J::kTangent);
  // 0.925 (x/H_d)^0.85 = m, solved independently of the implementation's arrangement.
  const double xt = hd * std::exp(std::log(m / 0.925) / 0.85);
  EXPECT_NEAR(t.x(), xt, 1e-14);
  EXPECT_NEAR(t.y(), -0.5 * hd * std::pow(xt / hd, 1.85), 1e-14);
  EXPECT_NEAR(ogee.pieces()[J::kTangent - 1]->slope(t.x()), -m, 1e-12);
  // The method page's rounded values: x to 3 decimals; y to 2 decimals at 60 degrees, and to
  // 3 at 45 degrees where the exact 0.59246 is printed as 0.593 (rounded up once more).
  EXPECT_NEAR(t.x() / hd, GetParam().specTangentX, 5e-4);
  EXPECT_NEAR(-t.y() / hd, GetParam().specTangentY, GetParam().params.chuteAngleDeg == 45.0 ? 1e-3 : 5e-3);
}

TEST_P(WesOgeeTest, ToeAndFloorsAreWhereTheFormulasPutThem) {
  const Vec2 t = ogee.joint(J::kTangent);
  const Vec2 toe = ogee.joint(J::kToe);
  EXPECT_NEAR(toe.x(), t.x() + (hp + t.y()) / m, 1e-14);
  EXPECT_NEAR(toe.y(), -hp, 1e-15);
  EXPECT_DOUBLE_EQ(ogee.xMin(), -GetParam().params.upstreamLength);
  EXPECT_DOUBLE_EQ(ogee.xMax(), GetParam().params.downstreamLength);
  EXPECT_DOUBLE_EQ(ogee.bedHeight(ogee.xMin()), -hp);
  EXPECT_DOUBLE_EQ(ogee.bedHeight(0.5 * (toe.x() + ogee.xMax())), -hp);
  EXPECT_DOUBLE_EQ(ogee.bedHeight(ogee.xMax()), -hp);
  // Halfway down the chute.
  const double xc = 0.5 * (t.x() + toe.x());
  EXPECT_NEAR(ogee.bedHeight(xc), 0.5 * (t.y() - hp), 1e-14);
  EXPECT_NEAR(ogee.bedSlope(xc), -m, 1e-12);
  // On the power curve.
  EXPECT_NEAR(ogee.bedHeight(0.5 * hd), -0.5 * hd * std::pow(0.5, 1.85), 1e-15);
  EXPECT_NEAR(ogee.bedSlope(0.5 * hd), -0.925 * std::pow(0.5, 0.85), 1e-14);
}

TEST_P(WesOgeeTest, ThreeRadiusCrestMatchesTheHandDerivation) {
  // method-page breakpoints.
  EXPECT_NEAR(ogee.joint(J::kR2R1).x(), -0.175 * hd, 1e-15);
  EXPECT_NEAR(ogee.joint(J::kR3R2).x(), -0.276 * hd, 1e-15);
  // Face top: x exactly -0.2818 H_d, y = -0.1359946 H_d, the method page's 0.136 rounded.
  const Vec2 top = ogee.joint(J::kFaceTop);
  EXPECT_NEAR(top.x(), -0.2818 * hd, 1e-14);
  const double c2y = -0.5 + 0.6 * std::sqrt(0.25 - 0.175 * 0.175);
  const double c3y = c2y + 0.8 * std::sqrt(0.04 - 0.171 * 0.171);
  EXPECT_NEAR(top.y(), c3y * hd, 1e-14);
  EXPECT_NEAR(top.y() / hd, -0.1359946, 1e-7);
  EXPECT_NEAR(top.y() / hd, -0.136, 1e-5);
  // One point inside each circle: R1 centred (0, -0.5), R2 centred (-0.105, c2y),
  // R3 centred (-0.2418, c3y), all in H_d.
  const auto circle = [](double cx, double cy, double r, double x) { return cy + std::sqrt(r * r - (x - cx) * (x - cx)); };
  EXPECT_NEAR(ogee.bedHeight(-0.1 * hd), hd * circle(0.0, -0.5, 0.5, -0.1), 1e-15);
  EXPECT_NEAR(ogee.bedHeight(-0.2 * hd), hd * circle(-0.105, c2y, 0.2, -0.2), 1e-15);
  EXPECT_NEAR(ogee.bedHeight(-0.28 * hd), hd * circle(-0.2418, c3y, 0.04, -0.28), 1e-15);
  // Upstream of the face the floor; at the face station its top.
  EXPECT_DOUBLE_EQ(ogee.bedHeight(-0.29 * hd), -hp);
  EXPECT_NEAR(ogee.bedHeight(top.x()), top.y(), 1e-9 * hd);
  EXPECT_GT(ogee.bedSlope(top.x()), 1e3);  // vertical tangent
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

INSTANTIATE_TEST_SUITE_P(SpecTable1, WesOgeeTest,
                         ::testing::Values(Case{"chute45", test::ogee45(), 1.096, 0.593},
                                           Case{"chute60", test::ogee60(), 2.092, 1.96}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(WesOgee, RejectsPartsThatDoNotFit) {
  auto p = test::ogee45();
  p.weirHeight = 0.02;  // above the 45 degree tangent point (0.0296 m below the apex)
  EXPECT_THROW(WesOgee{p}, std::invalid_argument);
  p = test::ogee45();
  p.downstreamLength = 0.09;  // upstream of the toe at 0.100 m
  EXPECT_THROW(WesOgee{p}, std::invalid_argument);
  p = test::ogee45();
  p.upstreamLength = 0.01;  // downstream of the face at -0.0141 m
  EXPECT_THROW(WesOgee{p}, std::invalid_argument);
  p = test::ogee45();
  p.chuteAngleDeg = 90.0;
  EXPECT_THROW(WesOgee{p}, std::invalid_argument);
  p = test::ogee45();
  p.upstreamHeight = 0.006;  // above the face top, 0.136 H_d = 0.0068 m below the apex
  EXPECT_THROW(WesOgee{p}, std::invalid_argument);
}

// A lean approach: the upstream floor at P < H_p moves only the floor and the face foot;
// the crest, the chute and the apron are those of the full weir.
TEST(WesOgee, ShallowApproachMovesOnlyTheUpstreamFloor) {
  const WesOgee full(test::ogee60());
  auto p = test::ogee60();
  p.upstreamHeight = 0.1;
  const WesOgee lean(p);
  EXPECT_DOUBLE_EQ(lean.upstreamHeight(), 0.1);
  EXPECT_DOUBLE_EQ(full.upstreamHeight(), p.weirHeight);
  EXPECT_NEAR(lean.joint(J::kFloorStart).y(), -0.1, 1e-15);
  EXPECT_NEAR(lean.joint(J::kFaceFoot).y(), -0.1, 1e-15);
  EXPECT_NEAR(lean.joint(J::kFaceFoot).x(), full.joint(J::kFaceFoot).x(), 1e-15);
  for (std::size_t j : {J::kFaceTop, J::kR3R2, J::kR2R1, J::kApex, J::kTangent, J::kToe, J::kApronEnd})
    EXPECT_LT((lean.joint(j) - full.joint(j)).norm(), 1e-15) << "joint " << j;
  for (double x : {-0.01, 0.0, 0.05, 0.2, 0.5}) EXPECT_DOUBLE_EQ(lean.bedHeight(x), full.bedHeight(x)) << x;
  EXPECT_NEAR(lean.bedHeight(-0.3), -0.1, 1e-15);
  // the VOF layout follows: its floor vertices are the moved joints
  const BlockLayout layout = lean.blockLayout(0.15, 0.005, 0.001, {});
  EXPECT_NEAR(layout.vertices[0].y(), -0.1, 1e-15);
  EXPECT_NEAR(layout.vertices[1].y(), -0.1, 1e-15);
}

TEST(WesOgee, BedHeightOutsideTheBedThrows) {
  const WesOgee ogee(test::ogee45());
  EXPECT_THROW((void)ogee.bedHeight(-0.3), std::out_of_range);
  EXPECT_THROW((void)ogee.bedSlope(0.26), std::out_of_range);
}

}  // namespace
}  // namespace wcmps::geometry
