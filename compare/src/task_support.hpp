// Pieces the line tasks share: time means over the window, time-series
// alignment, the domain check, references attached to a finished curve.
#pragma once

#include "line_task.hpp"
#include "reference.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace mpsvof {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kWater = 0.5;  // fraction at and above which a point counts as water

// Time mean per point over the output times at which the point had a value
// (was in water). A point that was dry in more than half the times gets none:
// its mean would rest on a minority of the window.
class TimeMean {
 public:
  explicit TimeMean(std::size_t n = 0) : sum_(n, 0.0), count_(n, 0) {}
  void add(std::size_t i, double v) {
    sum_[i] += v;
    ++count_[i];
  }
  void endTime() { ++times_; }
  [[nodiscard]] bool used() const noexcept { return times_ > 0; }
  [[nodiscard]] double mean(std::size_t i) const {
    return count_[i] > 0 && 2 * count_[i] >= times_ ? sum_[i] / static_cast<double>(count_[i]) : kNaN;
  }
  [[nodiscard]] std::vector<double> means() const {
    std::vector<double> out(sum_.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = mean(i);
    return out;
  }

 private:
  std::vector<double> sum_;
  std::vector<std::size_t> count_;
  std::size_t times_ = 0;
};

using Series = std::vector<std::pair<double, double>>;  // (time, value), time ascending

// Linear in time onto `times`; NaN outside the series' own time span.
[[nodiscard]] std::vector<double> alignSeries(const Series& series, const std::vector<double>& times);

// Throws InputError naming the lines file, the line, the point and the method.
[[noreturn]] void outsideDomain(const TaskContext& ctx, const std::string& line, const Point2& p, const Method& m);

// Every point must be inside (profile, bed lines).
void requireAllInside(const TaskContext& ctx, const std::string& line, const std::vector<Point2>& pts,
                      const PointFields& f, const Method& m);

// Some point must be inside (transient lines: the front and the gauge sample a line or a
// column that water may leave; outside the domain altogether is an input error).
void requireSomeInside(const TaskContext& ctx, const std::string& line, const std::vector<Point2>& pts,
                       const PointFields& f, const Method& m);

// What a transient line keeps: one value per output time per method, aligned onto the
// series' time axis when the curve is finished.
class TransientSeries {
 public:
  void add(MethodIndex m, double time, double value) {
    series_[m].emplace_back(time, value);
    used_[m] = true;
  }
  // Rows at `times`, x fixed (NaN: none), y NaN, each method present aligned onto them.
  void fill(LineResult& r, const std::vector<double>& times, double x) const;

 private:
  Series series_[2];
  bool used_[2] = {false, false};
};

// A curve with its names filled in and no rows yet. (Built by construction, not
// assignment: GCC 12 warns falsely (-Wrestrict) on assigning short literals.)
[[nodiscard]] LineResult newResult(const std::string& line, const char* kind, const char* quantity,
                                   const std::string& label, const char* unit, const char* coordinate,
                                   const char* coordinateUnit);

// Fills r.reference from the reference given for r.quantity, if any.
void attachReference(LineResult& r, const std::vector<ReferenceSpec>& refs);

// Heights from yTop down to yBottom, ends included, at most `step` apart (or 400
// intervals when step is 0): a vertical column for the surface search.
[[nodiscard]] std::vector<double> columnHeights(double yBottom, double yTop, double step);

[[nodiscard]] double coordinateOf(Coordinate c, const Point2& p, double s);

}  // namespace mpsvof
