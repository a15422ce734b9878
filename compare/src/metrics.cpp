#include "metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mpsvof {

Metrics computeMetrics(const std::vector<double>& model, const std::vector<double>& reference) {
  if (model.size() != reference.size()) throw std::logic_error("computeMetrics: curves of different length");
  std::vector<double> m, r;
  for (std::size_t i = 0; i < model.size(); ++i)
    if (std::isfinite(model[i]) && std::isfinite(reference[i])) {
      m.push_back(model[i]);
      r.push_back(reference[i]);
    }
  Metrics out;
  out.n = m.size();
  if (out.n == 0) return out;
  const double n = static_cast<double>(out.n);
  double sumSq = 0.0, sumErr = 0.0, maxAbs = 0.0, meanRef = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double e = m[i] - r[i];
    sumSq += e * e;
    sumErr += e;
    maxAbs = std::max(maxAbs, std::abs(e));
    meanRef += r[i] / n;
  }
  double ssTot = 0.0;
  for (double v : r) ssTot += (v - meanRef) * (v - meanRef);
  const auto [lo, hi] = std::minmax_element(r.begin(), r.end());
  out.rmse = std::sqrt(sumSq / n);
  out.maxAbsError = maxAbs;
  out.bias = sumErr / n;
  if (*hi > *lo) out.nrmse = *out.rmse / (*hi - *lo);
  // A constant reference has no variance to explain; R² would be 0/0.
  if (ssTot > 1e-300) out.r2 = 1.0 - sumSq / ssTot;
  return out;
}

}  // namespace mpsvof
