#include "wcmps/geometry/wes_ogee.hpp"

#include <cmath>
#include <stdexcept>

namespace wcmps::geometry {

namespace {
// USACE three-radius upstream crest, in units of H_d (method §5).
constexpr double kR1 = 0.50, kR2 = 0.20, kR3 = 0.04;
constexpr double kEndR1 = -0.175, kEndR2 = -0.276;
// Downstream quadrant y_down / H_d = kPowerCoeff (x / H_d)^kPowerExp.
constexpr double kPowerCoeff = 0.5, kPowerExp = 1.85;

double polarAngle(const Vec2& v) { return std::atan2(v.y(), v.x()); }

// The upper point of the circle (centre, radius) at abscissa x.
Vec2 upperPointAt(const Vec2& centre, double radius, double x) {
  const double dx = x - centre.x();
  return {x, centre.y() + std::sqrt(radius * radius - dx * dx)};
}
}  // namespace

Vec2 WesOgee::tangentPoint(double designHead, double chuteSlope) {
  const double xt = std::pow(chuteSlope / (kPowerCoeff * kPowerExp), 1.0 / (kPowerExp - 1.0));
  return designHead * Vec2(xt, -kPowerCoeff * std::pow(xt, kPowerExp));
}

WesOgee::WesOgee(const WesOgeeSpec& params) : params_(params) {
  const double hd = params.designHead;
  const double hp = params.weirHeight;
  const double pi = std::acos(-1.0);
  if (!(hd > 0.0)) throw std::invalid_argument("WesOgee: design head must be > 0");
  if (!(params.chuteAngleDeg > 0.0 && params.chuteAngleDeg < 90.0))
    throw std::invalid_argument("WesOgee: chute angle must be between 0 and 90 degrees");
  chuteSlope_ = std::tan(params.chuteAngleDeg * pi / 180.0);

  // Crest circles, each tangent to the next: a smaller circle's centre lies on the larger
  // one's radius through the joint, (R_big - R_small) from the big centre.
  const Vec2 c1(0.0, -kR1 * hd);
  const Vec2 p1 = upperPointAt(c1, kR1 * hd, kEndR1 * hd);
  const Vec2 c2 = c1 + (kR1 - kR2) / kR1 * (p1 - c1);
  const Vec2 p2 = upperPointAt(c2, kR2 * hd, kEndR2 * hd);
  const Vec2 c3 = c2 + (kR2 - kR3) / kR2 * (p2 - c2);
  const Vec2 faceTop(c3.x() - kR3 * hd, c3.y());  // where R3's tangent is vertical

  const Vec2 t = tangentPoint(hd, chuteSlope_);
  if (!(hp > -t.y())) throw std::invalid_argument("WesOgee: weir height must exceed the depth of the tangent point");
  if (!(params.upstreamLength > -faceTop.x()))
    throw std::invalid_argument("WesOgee: upstream length must reach beyond the upstream face");
  const double pu = upstreamHeight();
  if (!(pu > -faceTop.y()))
    throw std::invalid_argument("WesOgee: upstream height must reach below the top of the upstream face");
  const Vec2 toe(t.x() + (hp + t.y()) / chuteSlope_, -hp);
  if (!(params.downstreamLength > toe.x())) throw std::invalid_argument("WesOgee: downstream length must reach beyond the toe");

  std::vector<std::unique_ptr<BedPiece>> pieces;
  pieces.push_back(std::make_unique<LinePiece>(Vec2(-params.upstreamLength, -pu), Vec2(faceTop.x(), -pu)));
  pieces.push_back(std::make_unique<LinePiece>(Vec2(faceTop.x(), -pu), faceTop));
  pieces.push_back(std::make_unique<ArcPiece>(c3, kR3 * hd, pi, polarAngle(p2 - c3)));
  pieces.push_back(std::make_unique<ArcPiece>(c2, kR2 * hd, polarAngle(p2 - c2), polarAngle(p1 - c2)));
  pieces.push_back(std::make_unique<ArcPiece>(c1, kR1 * hd, polarAngle(p1 - c1), 0.5 * pi));
  pieces.push_back(std::make_unique<GraphPiece>(
      [hd](double x) { return -kPowerCoeff * hd * std::pow(x / hd, kPowerExp); },
      [hd](double x) { return -kPowerCoeff * kPowerExp * std::pow(x / hd, kPowerExp - 1.0); }, 0.0, t.x()));
  pieces.push_back(std::make_unique<LinePiece>(t, toe));
  pieces.push_back(std::make_unique<LinePiece>(toe, Vec2(params.downstreamLength, -hp)));
  setPieces(std::move(pieces));
}

}  // namespace wcmps::geometry
