// Points in the x-y plane of the 2D scenes, and the one line shape every sampler
// uses: n evenly spaced points from a to b, ends included.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace mpsvof {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

[[nodiscard]] inline double distance(const Point2& a, const Point2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

[[nodiscard]] inline std::vector<Point2> evenlySpaced(const Point2& a, const Point2& b, std::size_t n) {
  std::vector<Point2> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = n == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(n - 1);
    out[i] = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
  }
  return out;
}

}  // namespace mpsvof
