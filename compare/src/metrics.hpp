// Agreement of a model curve with a reference curve sampled at the same points.
// Points where either value is absent (NaN) are skipped, so n says how many
// points the numbers rest on.
//   rmse          sqrt(mean((m - r)^2))
//   nrmse         rmse / (max r - min r)            absent if the reference range is 0
//   r2            1 - sum (m - r)^2 / sum (r - mean r)^2   (coefficient of determination
//                 of the model as a predictor of the reference; absent if r is constant)
//   max_abs_error max |m - r|
//   bias          mean(m - r)
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace mpsvof {

struct Metrics {
  std::size_t n = 0;
  std::optional<double> rmse, nrmse, r2, maxAbsError, bias;
};

[[nodiscard]] Metrics computeMetrics(const std::vector<double>& model, const std::vector<double>& reference);

}  // namespace mpsvof
