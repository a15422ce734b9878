#include "wcmps/geometry/bed_piece.hpp"

#include "wcmps/geometry/whole_count.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace wcmps::geometry {

double BedPiece::xLow() const { return std::min(start().x(), end().x()); }
double BedPiece::xHigh() const { return std::max(start().x(), end().x()); }

std::vector<Vec2> BedPiece::sample(double maxSegment) const {
  if (!(maxSegment > 0.0)) throw std::invalid_argument("BedPiece::sample: maxSegment must be > 0");
  const double total = length();
  // The small tolerance keeps a length that is a whole multiple of maxSegment from
  // gaining a needless extra segment through rounding.
  const auto n = std::max<long>(1, wholeCount(std::ceil(total / maxSegment - 1e-9), "BedPiece::sample"));
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(n) + 1);
  for (long k = 0; k < n; ++k) out.push_back(point(total * static_cast<double>(k) / static_cast<double>(n)));
  out.push_back(end());  // exactly the formula's end point, not a rounded s
  return out;
}

// ---------------------------------------------------------------------------------------

LinePiece::LinePiece(const Vec2& from, const Vec2& to) : from_(from), to_(to) {
  if ((to - from).norm() == 0.0) throw std::invalid_argument("LinePiece: zero length");
}

double LinePiece::length() const { return (to_ - from_).norm(); }

Vec2 LinePiece::point(double s) const {
  const double u = std::clamp(s / length(), 0.0, 1.0);
  return u >= 1.0 ? to_ : from_ + u * (to_ - from_);
}

Vec2 LinePiece::tangent(double /*s*/) const { return (to_ - from_).normalized(); }

double LinePiece::y(double x) const {
  const double dx = to_.x() - from_.x();
  if (dx == 0.0) return std::max(from_.y(), to_.y());
  return from_.y() + (x - from_.x()) / dx * (to_.y() - from_.y());
}

double LinePiece::slope(double /*x*/) const {
  const double dx = to_.x() - from_.x();
  const double dy = to_.y() - from_.y();
  if (dx == 0.0) return dy > 0.0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  return dy / dx;
}

// ---------------------------------------------------------------------------------------

ArcPiece::ArcPiece(const Vec2& centre, double radius, double fromAngle, double toAngle)
    : centre_(centre), radius_(radius), from_(fromAngle), to_(toAngle) {
  if (!(radius > 0.0) || fromAngle == toAngle) throw std::invalid_argument("ArcPiece: empty arc");
  const double pi = std::acos(-1.0);
  if (std::min(fromAngle, toAngle) < 0.0 || std::max(fromAngle, toAngle) > pi)
    throw std::invalid_argument("ArcPiece: only arcs on the upper half circle are graphs of x");
}

double ArcPiece::length() const { return radius_ * std::abs(to_ - from_); }

double ArcPiece::angleAt(double s) const {
  const double u = std::clamp(s / length(), 0.0, 1.0);
  return u >= 1.0 ? to_ : from_ + u * (to_ - from_);
}

Vec2 ArcPiece::point(double s) const {
  const double a = angleAt(s);
  return centre_ + radius_ * Vec2(std::cos(a), std::sin(a));
}

Vec2 ArcPiece::tangent(double s) const {
  const double a = angleAt(s);
  const double turn = to_ > from_ ? 1.0 : -1.0;  // counter-clockwise or clockwise travel
  return turn * Vec2(-std::sin(a), std::cos(a));
}

double ArcPiece::y(double x) const {
  const double dx = x - centre_.x();
  return centre_.y() + std::sqrt(std::max(radius_ * radius_ - dx * dx, 0.0));
}

double ArcPiece::slope(double x) const {
  const double dx = x - centre_.x();
  return -dx / std::sqrt(std::max(radius_ * radius_ - dx * dx, 0.0));  // +-inf at the ends of the diameter
}

// ---------------------------------------------------------------------------------------

namespace {
constexpr int kTableIntervals = 1024;
// Five-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 5> kGaussNodes{-0.9061798459386640, -0.5384693101056831, 0.0,
                                            0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGaussWeights{0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                              0.4786286704993665, 0.2369268850561891};
}  // namespace

GraphPiece::GraphPiece(Function f, Function dfdx, double x0, double x1)
    : f_(std::move(f)), dfdx_(std::move(dfdx)), x0_(x0), x1_(x1) {
  if (!(x1 > x0)) throw std::invalid_argument("GraphPiece: need x0 < x1");
  tableS_.resize(kTableIntervals + 1, 0.0);
  const double h = (x1_ - x0_) / kTableIntervals;
  for (int i = 0; i < kTableIntervals; ++i)
    tableS_[static_cast<std::size_t>(i) + 1] = tableS_[static_cast<std::size_t>(i)] + arcLength(x0_ + i * h, x0_ + (i + 1) * h);
}

double GraphPiece::arcLength(double xa, double xb) const {
  const double mid = 0.5 * (xa + xb);
  const double half = 0.5 * (xb - xa);
  double sum = 0.0;
  for (std::size_t k = 0; k < kGaussNodes.size(); ++k) {
    const double d = dfdx_(mid + half * kGaussNodes[k]);
    sum += kGaussWeights[k] * std::sqrt(1.0 + d * d);
  }
  return half * sum;
}

double GraphPiece::length() const { return tableS_.back(); }

double GraphPiece::xAt(double s) const {
  if (s <= 0.0) return x0_;
  if (s >= length()) return x1_;
  const auto it = std::upper_bound(tableS_.begin(), tableS_.end(), s);
  const auto i = static_cast<std::size_t>(std::distance(tableS_.begin(), it)) - 1;
  const double h = (x1_ - x0_) / kTableIntervals;
  const double xa = x0_ + static_cast<double>(i) * h;
  const double xb = xa + h;
  // Newton on s(x) = s inside one table interval, where s(x) is smooth and monotone.
  double x = xa + h * (s - tableS_[i]) / (tableS_[i + 1] - tableS_[i]);
  for (int iter = 0; iter < 20; ++iter) {
    const double d = dfdx_(x);
    const double step = (tableS_[i] + arcLength(xa, x) - s) / std::sqrt(1.0 + d * d);
    x = std::clamp(x - step, xa, xb);
    if (std::abs(step) <= 1e-15 * (std::abs(x) + h)) break;
  }
  return x;
}

Vec2 GraphPiece::point(double s) const {
  const double x = xAt(s);
  return {x, f_(x)};
}

Vec2 GraphPiece::tangent(double s) const { return Vec2(1.0, dfdx_(xAt(s))).normalized(); }

}  // namespace wcmps::geometry
