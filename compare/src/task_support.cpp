#include "task_support.hpp"

#include "error.hpp"

#include <algorithm>
#include <sstream>

namespace mpsvof {

std::vector<double> alignSeries(const Series& series, const std::vector<double>& times) {
  std::vector<double> out(times.size(), kNaN);
  if (series.empty()) return out;
  const double tol = 1e-9 * std::max(1.0, std::abs(series.back().first));
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    if (t < series.front().first - tol || t > series.back().first + tol) continue;
    auto hi = std::lower_bound(series.begin(), series.end(), t - tol,
                               [](const auto& a, double v) { return a.first < v; });
    if (hi == series.end()) hi = std::prev(series.end());
    if (std::abs(hi->first - t) <= tol || hi == series.begin()) {
      out[k] = hi->second;
      continue;
    }
    const auto lo = std::prev(hi);
    const double w = (t - lo->first) / (hi->first - lo->first);
    out[k] = lo->second + w * (hi->second - lo->second);  // NaN at either end stays NaN
  }
  return out;
}

void outsideDomain(const TaskContext& ctx, const std::string& line, const Point2& p, const Method& m) {
  std::ostringstream msg;
  msg << "line '" << line << "': point (" << p.x << ", " << p.y << ") lies outside the " << m.label()
      << " domain of " << m.source();
  throw InputError(ctx.linesFile, msg.str());
}

void requireAllInside(const TaskContext& ctx, const std::string& line, const std::vector<Point2>& pts,
                      const PointFields& f, const Method& m) {
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!f.inside[i]) outsideDomain(ctx, line, pts[i], m);
}

void requireSomeInside(const TaskContext& ctx, const std::string& line, const std::vector<Point2>& pts,
                       const PointFields& f, const Method& m) {
  for (char in : f.inside)
    if (in) return;
  outsideDomain(ctx, line, pts.front(), m);
}

void TransientSeries::fill(LineResult& r, const std::vector<double>& times, double x) const {
  r.coord = times;
  r.x.assign(times.size(), x);
  r.y.assign(times.size(), kNaN);
  for (int m = 0; m < 2; ++m)
    if (used_[m]) r.method[m] = alignSeries(series_[m], times);
}

LineResult newResult(const std::string& line, const char* kind, const char* quantity, const std::string& label,
                     const char* unit, const char* coordinate, const char* coordinateUnit) {
  return LineResult{.line = line,
                    .kind = kind,
                    .quantity = quantity,
                    .label = label,
                    .unit = unit,
                    .coordinate = coordinate,
                    .coordinateUnit = coordinateUnit};
}

void attachReference(LineResult& r, const std::vector<ReferenceSpec>& refs) {
  for (const auto& spec : refs) {
    if (spec.quantity != r.quantity) continue;
    const ReferenceCurve curve(spec);
    r.reference.resize(r.coord.size());
    for (std::size_t i = 0; i < r.coord.size(); ++i) r.reference[i] = curve.at(r.coord[i]).value_or(kNaN);
    r.referenceLabel = curve.label();
    r.referenceFile = spec.file.string();
    return;
  }
}

std::vector<double> columnHeights(double yBottom, double yTop, double step) {
  const double span = yTop - yBottom;
  const auto intervals = step > 0.0 ? static_cast<std::size_t>(std::ceil(span / step - 1e-9)) : std::size_t{400};
  const std::size_t n = std::max<std::size_t>(intervals, 1) + 1;
  std::vector<double> h(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = yTop - span * static_cast<double>(i) / static_cast<double>(n - 1);
  return h;
}

double coordinateOf(Coordinate c, const Point2& p, double s) {
  switch (c) {
    case Coordinate::X: return p.x;
    case Coordinate::Y: return p.y;
    case Coordinate::S: return s;
  }
  return s;
}

}  // namespace mpsvof
