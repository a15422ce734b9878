// The smooth pieces a bed curve is made of (method §5, Geometry): straight lines, circular
// arcs (the WES three-radius crest) and graphs y = f(x) (the WES power curve, the hump).
// Each piece is parametrised by arc length s from its start, so that sampling it at a
// maximum segment length is the same operation whatever the piece is, and its start and
// end points come from its own formula: a joint between two pieces is continuous only if
// the formulas agree, which is what the continuity tests check.
#pragma once

#include "wcmps/geometry/polyline.hpp"

#include <functional>
#include <vector>

namespace wcmps::geometry {

class BedPiece {
 public:
  virtual ~BedPiece() = default;

  [[nodiscard]] virtual double length() const = 0;
  // The point at arc length s in [0, length()] from the start.
  [[nodiscard]] virtual Vec2 point(double s) const = 0;
  // Unit tangent at arc length s, in the direction of travel (upstream to downstream).
  [[nodiscard]] virtual Vec2 tangent(double s) const = 0;

  // The piece as a graph over x, for x between its end abscissas. A vertical line is no
  // graph: there y is its upper end and the slope is +-infinity (rising/falling).
  [[nodiscard]] virtual double y(double x) const = 0;
  [[nodiscard]] virtual double slope(double x) const = 0;

  [[nodiscard]] Vec2 start() const { return point(0.0); }
  [[nodiscard]] Vec2 end() const { return point(length()); }
  [[nodiscard]] double xLow() const;
  [[nodiscard]] double xHigh() const;

  // Points at equal arc length, no chord longer than maxSegment, both ends included.
  [[nodiscard]] std::vector<Vec2> sample(double maxSegment) const;
};

class LinePiece final : public BedPiece {
 public:
  LinePiece(const Vec2& from, const Vec2& to);
  [[nodiscard]] double length() const override;
  [[nodiscard]] Vec2 point(double s) const override;
  [[nodiscard]] Vec2 tangent(double s) const override;
  [[nodiscard]] double y(double x) const override;
  [[nodiscard]] double slope(double x) const override;

 private:
  Vec2 from_, to_;
};

// A circular arc on the upper half of its circle (centre below the bed, as on a convex
// crest), from polar angle `fromAngle` to `toAngle` (radians, both in [0, pi]).
class ArcPiece final : public BedPiece {
 public:
  ArcPiece(const Vec2& centre, double radius, double fromAngle, double toAngle);
  [[nodiscard]] double length() const override;
  [[nodiscard]] Vec2 point(double s) const override;
  [[nodiscard]] Vec2 tangent(double s) const override;
  [[nodiscard]] double y(double x) const override;
  [[nodiscard]] double slope(double x) const override;

 private:
  [[nodiscard]] double angleAt(double s) const;
  Vec2 centre_;
  double radius_, from_, to_;
};

// y = f(x) for x from x0 to x1 (x0 < x1), with its exact derivative. The arc length is
// integrated numerically (Gauss-Legendre on a fixed table) only to place samples; every
// point returned lies exactly on the curve.
class GraphPiece final : public BedPiece {
 public:
  using Function = std::function<double(double)>;
  GraphPiece(Function f, Function dfdx, double x0, double x1);
  [[nodiscard]] double length() const override;
  [[nodiscard]] Vec2 point(double s) const override;
  [[nodiscard]] Vec2 tangent(double s) const override;
  [[nodiscard]] double y(double x) const override { return f_(x); }
  [[nodiscard]] double slope(double x) const override { return dfdx_(x); }

 private:
  [[nodiscard]] double arcLength(double xa, double xb) const;
  [[nodiscard]] double xAt(double s) const;
  Function f_, dfdx_;
  double x0_, x1_;
  std::vector<double> tableS_;  // arc length at x0 + i (x1 - x0) / n
};

}  // namespace wcmps::geometry
