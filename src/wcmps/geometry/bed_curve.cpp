#include "wcmps/geometry/bed_curve.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace wcmps::geometry {

Vec2 BedCurve::joint(std::size_t i) const {
  if (i >= jointCount() || pieces_.empty()) throw std::out_of_range("BedCurve::joint: no joint " + std::to_string(i));
  return i < pieces_.size() ? pieces_[i]->start() : pieces_.back()->end();
}

void BedCurve::setPieces(std::vector<std::unique_ptr<BedPiece>> pieces) {
  if (pieces.empty()) throw std::invalid_argument("BedCurve: no pieces");
  double extent = 0.0;
  for (const auto& p : pieces) extent = std::max({extent, p->start().cwiseAbs().maxCoeff(), p->end().cwiseAbs().maxCoeff()});
  for (std::size_t i = 1; i < pieces.size(); ++i)
    if ((pieces[i]->start() - pieces[i - 1]->end()).norm() > 1e-12 * extent)
      throw std::logic_error("BedCurve: pieces " + std::to_string(i - 1) + " and " + std::to_string(i) + " do not meet");
  pieces_ = std::move(pieces);
}

double BedCurve::bedHeight(double x) const {
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& p : pieces_)
    if (p->xLow() <= x && x <= p->xHigh()) best = std::max(best, p->y(x));
  if (best == -std::numeric_limits<double>::infinity())
    throw std::out_of_range("BedCurve::bedHeight: x = " + std::to_string(x) + " is outside the bed");
  return best;
}

double BedCurve::bedSlope(double x) const {
  for (auto it = pieces_.rbegin(); it != pieces_.rend(); ++it)
    if ((*it)->xLow() <= x && x <= (*it)->xHigh()) return (*it)->slope(x);
  throw std::out_of_range("BedCurve::bedSlope: x = " + std::to_string(x) + " is outside the bed");
}

Polyline BedCurve::bedPolyline(double maxSegment) const { return bedPolyline(maxSegment, 0, pieces_.size()); }

Polyline BedCurve::bedPolyline(double maxSegment, std::size_t fromJoint, std::size_t toJoint) const {
  if (!(fromJoint < toJoint && toJoint < jointCount())) throw std::out_of_range("BedCurve::bedPolyline: bad joint range");
  Polyline line;
  for (std::size_t i = fromJoint; i < toJoint; ++i) {
    const std::vector<Vec2> samples = pieces_[i]->sample(maxSegment);
    // A joint is the next piece's start: drop this piece's own copy of its end point.
    line.points.insert(line.points.end(), samples.begin(), samples.end() - 1);
  }
  line.points.push_back(joint(toJoint));
  return line;
}

}  // namespace wcmps::geometry
