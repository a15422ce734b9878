#include "crossing.hpp"

#include <stdexcept>

namespace mpsvof {

namespace {
double interpolate(double a, double fa, double b, double fb, double level) {
  const double d = fb - fa;
  return d == 0.0 ? b : a + (level - fa) / d * (b - a);
}
}  // namespace

ColumnCrossing topmostCrossing(std::span<const double> heights, std::span<const double> fraction, double level) {
  if (heights.size() != fraction.size()) throw std::logic_error("topmostCrossing: size mismatch");
  ColumnCrossing c;
  for (std::size_t i = 0; i < heights.size(); ++i) {
    if (fraction[i] < level) continue;
    if (i == 0) {
      c.state = ColumnCrossing::State::Submerged;
      return c;
    }
    c.state = ColumnCrossing::State::Surface;
    c.height = interpolate(heights[i - 1], fraction[i - 1], heights[i], fraction[i], level);
    return c;
  }
  return c;  // dry
}

bool lastCrossing(std::span<const double> s, std::span<const double> fraction, double& at, double level) {
  if (s.size() != fraction.size()) throw std::logic_error("lastCrossing: size mismatch");
  for (std::size_t k = s.size(); k-- > 0;) {
    if (fraction[k] < level) continue;
    if (k + 1 == s.size()) return false;  // water at the end of the line: the front is beyond it
    at = interpolate(s[k + 1], fraction[k + 1], s[k], fraction[k], level);
    return true;
  }
  return false;  // no water on the line
}

}  // namespace mpsvof
