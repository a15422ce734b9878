// The curved-bed scene (method §5, Geometry, "Curved bed"): a smooth asymmetric hump
// z_b(x) = H exp(-(x/sigma)^2 / 2), sigma = 0.45 m upstream of the crest (x < 0) and
// 0.24 m downstream, H = 0.30 m, over x in [-L_u, L_d] = [-2.10, 1.50] m; x downstream,
// y upward, crest at (0, H). It is the project's stand-in for the 1983 bed, whose formula
// is not public, and must be labelled so wherever results are shown.
//
// The floor is "y = 0 far away": the Gaussian tails are not cut off, so the ends lie a
// little above 0 (5.6e-6 m at the inlet, 9.9e-10 m at the outlet with the method page values),
// which keeps the bed smooth everywhere instead of adding a slope break at a cut.
//
// Joints: [0] inlet end, [1] crest (position and slope continuous; the curvature changes
// with sigma), [2] outlet end.
#pragma once

#include "wcmps/geometry/bed_curve.hpp"

namespace wcmps::geometry {

struct HumpSpec {
  double height = 0.30;            // H = H_p (m)
  double sigmaUpstream = 0.45;     // m, for x < 0
  double sigmaDownstream = 0.24;   // m, for x > 0
  double upstreamLength = 2.10;    // L_u (m), from the crest to the inlet
  double downstreamLength = 1.50;  // L_d (m), from the crest to the outlet
};

class Hump final : public BedCurve {
 public:
  enum Joint : std::size_t { kInlet, kCrest, kOutlet };

  explicit Hump(const HumpSpec& params = {});

  [[nodiscard]] const HumpSpec& params() const { return params_; }

  // One block: the bed (a polyLine through the crest) at the bottom, vertical inlet and
  // outlet, flat top. The column is shorter over the crest than over the reaches, so
  // the one vertical count is chosen for the mean column height; with yTop = 0.8 m the
  // cells are about 0.7 (over the crest, where the flow is thinnest) to 1.1 (over the
  // reaches) times as tall as wide.
  [[nodiscard]] BlockLayout blockLayout(double yTop, double cellSize, double maxSegment, const Coarsening& coarsening) const override;

 private:
  HumpSpec params_;
};

}  // namespace wcmps::geometry
