// A 2D polyline: the common currency between the bed curves (method §5), the MPS wall
// generator (method §4, solid walls) and the blockMesh writer.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace wcmps::geometry {

using Vec2 = Eigen::Vector2d;

struct Polyline {
  std::vector<Vec2> points;

  [[nodiscard]] double length() const;
  // Points at arc lengths (k + phase) x spacing from the start (phase in [0, 1)),
  // the last included when it falls (within 1e-9 relative) on the end.
  [[nodiscard]] std::vector<Vec2> resample(double spacing, double phase = 0.0) const;
  // The polyline moved by `distance` along its left normal (negative: right),
  // with mitred joins so that outer corners are filled; the miter is capped at
  // 4 x distance for very sharp turns.
  [[nodiscard]] Polyline offset(double distance) const;
  // Unsigned distance from p to the polyline.
  [[nodiscard]] double distance(const Vec2& p) const;
  // Signed distance: positive on the left of the direction of travel.
  [[nodiscard]] double signedDistance(const Vec2& p) const;
  // The unit left normal of the segment nearest to p (bisected at a shared vertex).
  [[nodiscard]] Vec2 leftNormalAt(const Vec2& p) const;
};

// Signed distance from p to segment i (points[i-1] .. points[i], i >= 1) of a
// polyline, with the normal bisected at a shared vertex exactly as
// Polyline::signedDistance does for its nearest segment.
[[nodiscard]] double signedDistanceToSegment(const std::vector<Vec2>& points, std::size_t i, const Vec2& p);

}  // namespace wcmps::geometry
