// What both methods offer the line samplers: the output times inside the window,
// and at each of them the fields at arbitrary points of the x-y plane. The line
// logic (averaging, surface search, fronts) is written once against this and
// cannot treat MPS and VOF differently by accident.
#pragma once

#include "geometry.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace mpsvof {

struct SampleRequest {
  bool velocity = false;
  bool pressure = false;
  bool pressureWithWall = false;  // MPS: let wall particles' pressure into the sum
};

struct PointFields {
  std::vector<double> fraction;  // water volume fraction (VOF alpha.water, MPS kernel fraction)
  std::vector<double> u, v, p;   // NaN where not requested, or no water within reach
  std::vector<char> inside;      // 1 where the point lies in the method's domain
};

class Method {
 public:
  virtual ~Method() = default;
  [[nodiscard]] virtual std::string label() const = 0;   // "MPS", "VOF"
  [[nodiscard]] virtual std::string source() const = 0;  // the run or case, for messages
  [[nodiscard]] virtual const std::vector<double>& times() const = 0;  // in the window, ascending
  virtual void load(std::size_t timeIndex) = 0;
  [[nodiscard]] virtual PointFields sample(const std::vector<Point2>& points, const SampleRequest& what) const = 0;
};

// Output times t with start <= t <= end, allowing for times printed with few digits.
[[nodiscard]] inline bool inWindow(double t, double start, double end) {
  const double tol = 1e-6 * std::max({1.0, std::abs(start), std::abs(end)});
  return t >= start - tol && t <= end + tol;
}

}  // namespace mpsvof
