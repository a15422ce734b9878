#include "reference.hpp"

#include "csv_table.hpp"
#include "error.hpp"

#include <algorithm>

namespace mpsvof {

ReferenceCurve::ReferenceCurve(const ReferenceSpec& spec) : spec_(spec) {
  const CsvTable table = readCsv(spec.file);
  if (table.header.size() < 2 && (spec.coordColumn.empty() || spec.valueColumn.empty()))
    throw InputError(spec.file, "a reference needs two columns (coordinate, value)");
  const std::size_t ci = spec.coordColumn.empty() ? 0 : table.column(spec.coordColumn);
  const std::size_t vi = spec.valueColumn.empty() ? 1 : table.column(spec.valueColumn);
  std::vector<std::pair<double, double>> pts;
  for (const auto& row : table.rows)
    pts.emplace_back(spec.coordScale * row[ci] + spec.coordOffset, spec.valueScale * row[vi] + spec.valueOffset);
  // A negative scale reverses the order; interpolation wants it ascending.
  std::stable_sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [c, v] : pts) {
    c_.push_back(c);
    v_.push_back(v);
  }
}

std::optional<double> ReferenceCurve::at(double coord) const {
  if (c_.empty() || coord < c_.front() || coord > c_.back()) return std::nullopt;
  if (c_.size() == 1) return v_.front();
  auto hi = std::upper_bound(c_.begin(), c_.end(), coord);
  if (hi == c_.end()) return v_.back();  // coord == last coordinate
  const auto j = static_cast<std::size_t>(hi - c_.begin());
  const std::size_t i = j - 1;
  const double span = c_[j] - c_[i];
  if (span <= 0.0) return v_[j];
  const double t = (coord - c_[i]) / span;
  return v_[i] + t * (v_[j] - v_[i]);
}

std::string ReferenceCurve::label() const {
  return spec_.label.empty() ? spec_.file.filename().string() : spec_.label;
}

}  // namespace mpsvof
