#include "wcmps/geometry/polyline.hpp"

#include "wcmps/geometry/whole_count.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wcmps::geometry {

namespace {
Vec2 leftNormal(const Vec2& a, const Vec2& b) {
  const Vec2 t = (b - a).normalized();
  return {-t.y(), t.x()};
}

// Closest point on segment ab to p, as the parameter in [0, 1].
double segmentParameter(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return 0.0;
  return std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
}
}  // namespace

double Polyline::length() const {
  double s = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) s += (points[i] - points[i - 1]).norm();
  return s;
}

std::vector<Vec2> Polyline::resample(double spacing, double phase) const {
  std::vector<Vec2> out;
  if (points.empty() || spacing <= 0.0) return out;
  const double total = length();
  const auto count = wholeCount(std::max(-1.0, std::floor((total / spacing - phase) * (1.0 + 1e-9) + 1e-9)), "Polyline::resample");
  if (count < 0) return out;
  out.reserve(static_cast<std::size_t>(count) + 1);
  std::size_t seg = 1;
  double segStart = 0.0;  // arc length at points[seg - 1]
  for (long k = 0; k <= count; ++k) {
    const double s = std::min((static_cast<double>(k) + phase) * spacing, total);
    while (seg + 1 < points.size() && segStart + (points[seg] - points[seg - 1]).norm() < s) {
      segStart += (points[seg] - points[seg - 1]).norm();
      ++seg;
    }
    if (points.size() == 1) {
      out.push_back(points[0]);
      break;
    }
    const Vec2& a = points[seg - 1];
    const Vec2& b = points[seg];
    const double len = (b - a).norm();
    const double u = len > 0.0 ? std::clamp((s - segStart) / len, 0.0, 1.0) : 0.0;
    out.push_back(a + u * (b - a));
  }
  return out;
}

Polyline Polyline::offset(double distance) const {
  Polyline out;
  const std::size_t n = points.size();
  if (n < 2) return *this;
  out.points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 normal;
    if (i == 0) {
      normal = leftNormal(points[0], points[1]);
    } else if (i + 1 == n) {
      normal = leftNormal(points[n - 2], points[n - 1]);
    } else {
      const Vec2 n0 = leftNormal(points[i - 1], points[i]);
      const Vec2 n1 = leftNormal(points[i], points[i + 1]);
      const Vec2 bisector = (n0 + n1).normalized();
      const double cosHalf = std::max(bisector.dot(n0), 0.25);  // miter limit 4
      normal = bisector / cosHalf;
    }
    out.points.push_back(points[i] + distance * normal);
  }
  return out;
}

double Polyline::distance(const Vec2& p) const { return std::abs(signedDistance(p)); }

namespace {
struct Nearest {
  double distance;
  Vec2 point;
  Vec2 normal;  // left normal, bisected at a shared vertex
};

// The left normal of segment i at parameter u; at a shared vertex the side comes
// from the angle-bisecting normal, which is what makes the sign right on both
// sides of a corner.
Vec2 normalAt(const std::vector<Vec2>& points, std::size_t i, double u) {
  const Vec2& a = points[i - 1];
  const Vec2& b = points[i];
  Vec2 normal = leftNormal(a, b);
  if (u >= 1.0 && i + 1 < points.size()) normal = (normal + leftNormal(b, points[i + 1])).normalized();
  if (u <= 0.0 && i > 1) normal = (normal + leftNormal(points[i - 2], a)).normalized();
  return normal;
}

// The point of segment i (points[i-1] .. points[i]) nearest to p, without the normal.
struct Projection {
  double u, distance;
  Vec2 point;
};
Projection project(const std::vector<Vec2>& points, std::size_t i, const Vec2& p) {
  const Vec2& a = points[i - 1];
  const Vec2& b = points[i];
  const double u = segmentParameter(a, b, p);
  const Vec2 q = a + u * (b - a);
  return {u, (p - q).norm(), q};
}

Nearest onSegment(const std::vector<Vec2>& points, std::size_t i, const Vec2& p) {
  const Projection q = project(points, i, p);
  return {q.distance, q.point, normalAt(points, i, q.u)};
}

Nearest nearest(const std::vector<Vec2>& points, const Vec2& p) {
  Nearest best{std::numeric_limits<double>::infinity(), Vec2::Zero(), Vec2(0.0, 1.0)};
  std::size_t bestSegment = 0;
  double bestU = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Projection q = project(points, i, p);
    if (q.distance < best.distance - 1e-14) {
      best.distance = q.distance;
      best.point = q.point;
      bestSegment = i;
      bestU = q.u;
    }
  }
  if (bestSegment > 0) best.normal = normalAt(points, bestSegment, bestU);
  return best;
}
}  // namespace

double signedDistanceToSegment(const std::vector<Vec2>& points, std::size_t i, const Vec2& p) {
  const Nearest n = onSegment(points, i, p);
  return (p - n.point).dot(n.normal) >= 0.0 ? n.distance : -n.distance;
}

double Polyline::signedDistance(const Vec2& p) const {
  if (points.size() < 2) return points.empty() ? std::numeric_limits<double>::infinity()
                                              : (p - points[0]).norm();
  const Nearest n = nearest(points, p);
  return (p - n.point).dot(n.normal) >= 0.0 ? n.distance : -n.distance;
}

Vec2 Polyline::leftNormalAt(const Vec2& p) const {
  if (points.size() < 2) return Vec2(0.0, 1.0);
  return nearest(points, p).normal;
}

}  // namespace wcmps::geometry
