// The WES standard ogee crest with its approach floor, chute and apron (method §5,
// Geometry; USACE Hydraulic Design Criteria 111-2/3). Apex at (0, 0), x downstream,
// y UPWARD: the method page's downstream quadrant y/H_d = 0.5 (x/H_d)^1.85 (y downward) is
// here y = -0.5 H_d (x/H_d)^1.85.
//
// From upstream to downstream (joint indices in brackets):
//   [0] (-L_u, -P)    upstream floor, horizontal (P = H_p unless the approach is shallower)
//   [1] (x_f, -P)     foot of the vertical upstream face, x_f = -0.2818 H_d: a genuine
//                     90 degree corner
//   [2] (x_f, y_f)    top of the face, where the R3 = 0.04 H_d arc leaves it tangentially
//   [3]               R3 -> R2 = 0.20 H_d at x = -0.276 H_d
//   [4]               R2 -> R1 = 0.50 H_d at x = -0.175 H_d
//   [5] (0, 0)        apex: R1 is tangent to the horizontal here; the power curve starts
//   [6] (x_t, y_t)    tangent point: the power curve's slope equals the chute's
//   [7] (x_toe, -H_p) toe of the straight chute: a genuine slope break (no fillet)
//   [8] (L_d, -H_p)   end of the horizontal apron
//
// The three circles are derived, not tabulated: R1's centre is (0, -R1) and each smaller
// circle's centre lies on the common normal at the joint, so position and slope are
// continuous at every crest joint. With the method page's x breakpoints the R3 circle's
// leftmost point falls at x = -0.105 - 0.8 * 0.171 - 0.04 = -0.2818 H_d exactly, as
// the method page says; its height is y_f = -0.1359946 H_d, which the method page rounds to 0.136 H_d (a
// difference of 5.4e-6 H_d).
//
// L_u and L_d are both measured from the crest apex ("lengths upstream and downstream of
// the crest", method §5), so the bed spans x in [-L_u, L_d] and the apron runs from the toe
// to x = L_d; L_d must lie downstream of the toe.
#pragma once

#include "wcmps/geometry/bed_curve.hpp"

namespace wcmps::geometry {

struct WesOgeeSpec {
  double designHead;        // H_d (m)
  double weirHeight;        // H_p (m): crest apex above the apron (and the upstream floor)
  double chuteAngleDeg;     // chute angle below the horizontal: 45 (slope 1:1) or 60 (1.73:1)
  double upstreamLength;    // L_u (m), from the apex to the inlet
  double downstreamLength;  // L_d (m), from the apex to the outlet
  // P (m): crest apex above the upstream floor; 0 = H_p. A lean scene's approach may be
  // shallower than the chute's drop (README "Lean scenes": P/H_d above 1.33, where the WES
  // coefficient stops depending on P, and the approach's velocity head at most 1 % of H_d).
  double upstreamHeight = 0.0;
};

class WesOgee final : public BedCurve {
 public:
  enum Joint : std::size_t { kFloorStart, kFaceFoot, kFaceTop, kR3R2, kR2R1, kApex, kTangent, kToe, kApronEnd };

  // Throws std::invalid_argument when the parts do not fit: the chute must reach below
  // the tangent point (H_p > -y_t), the upstream floor below the top of the vertical face
  // (P > 0.136 H_d), the floor must start upstream of the face and the apron end downstream
  // of the toe.
  explicit WesOgee(const WesOgeeSpec& params);

  [[nodiscard]] const WesOgeeSpec& params() const { return params_; }
  [[nodiscard]] double chuteSlope() const { return chuteSlope_; }  // tan(chute angle), > 0
  // P: the crest apex above the upstream floor (H_p unless set shallower).
  [[nodiscard]] double upstreamHeight() const {
    return params_.upstreamHeight > 0.0 ? params_.upstreamHeight : params_.weirHeight;
  }

  // The exact tangent point: 0.925 (x_t/H_d)^0.85 = tan(angle), so
  // x_t = H_d (tan(angle) / 0.925)^(1/0.85), y_t = -0.5 H_d (x_t/H_d)^1.85.
  [[nodiscard]] static Vec2 tangentPoint(double designHead, double chuteSlope);

  // Layout: five blocks. Below the R3/R2 joint (K) an upstream block whose right side is
  // the face and the R3 arc; above it an upstream block and the crest block, divided by a
  // side that leaves K on the bisector of the fluid angle there (about 60 degrees for all
  // three blocks meeting at K) and bends to vertical. The crest block runs over the
  // crest and the power curve to the tangent point T; from T a second bent divider goes
  // up, and a horizontal side at y_t to the outlet splits the downstream region into an
  // upper block and a lower one whose left side is the chute and bottom the apron, so
  // that the tall weir (H_p up to 7.5 H_d) does not stretch the cells of the upper layer.
  [[nodiscard]] BlockLayout blockLayout(double yTop, double cellSize, double maxSegment, const Coarsening& coarsening) const override;

 private:
  WesOgeeSpec params_;
  double chuteSlope_;
};

}  // namespace wcmps::geometry
