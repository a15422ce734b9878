// A bed curve (method §5, Geometry): the solid boundary under the flow, as a chain of
// smooth pieces from upstream to downstream. Coordinates: x downstream, y upward (the
// method page writes the WES crest with y downward; the curves convert), z out of the plane.
// Travelling along the bed from upstream to downstream the FLUID IS ON THE LEFT, so a
// point above the bed has a positive Polyline::signedDistance and an offset by a
// negative distance moves into the solid (where the MPS dummy layers go).
//
// Joint i is the start of piece i (joint pieces().size() is the end of the last one).
// Polylines sampled from the curve contain every joint exactly as a vertex, and a
// sub-range of joints gives exactly the same points as the whole curve does there, so the
// MPS wall particles and the blockMesh edges follow one and the same polyline.
#pragma once

#include "wcmps/geometry/bed_piece.hpp"
#include "wcmps/geometry/block_layout.hpp"
#include "wcmps/geometry/polyline.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace wcmps::geometry {

class BedCurve {
 public:
  virtual ~BedCurve() = default;
  BedCurve(const BedCurve&) = delete;
  BedCurve& operator=(const BedCurve&) = delete;
  BedCurve(BedCurve&&) = default;
  BedCurve& operator=(BedCurve&&) = default;

  [[nodiscard]] const std::vector<std::unique_ptr<BedPiece>>& pieces() const { return pieces_; }
  [[nodiscard]] std::size_t jointCount() const { return pieces_.size() + 1; }
  [[nodiscard]] Vec2 joint(std::size_t i) const;

  [[nodiscard]] double xMin() const { return joint(0).x(); }
  [[nodiscard]] double xMax() const { return joint(jointCount() - 1).x(); }

  // The bed elevation at station x, from the exact formulas: the highest bed point over x,
  // so at a vertical face it is the top of the face. Throws std::out_of_range outside
  // [xMin, xMax].
  [[nodiscard]] double bedHeight(double x) const;
  // dy/dx there, of the most downstream piece over x (the right-hand limit at a joint);
  // at the top of a vertical face, where the next piece leaves vertically, it is
  // +infinity or, after rounding, a very large number.
  [[nodiscard]] double bedSlope(double x) const;

  // The whole bed, upstream to downstream, no segment longer than maxSegment.
  [[nodiscard]] Polyline bedPolyline(double maxSegment) const;
  // The bed from joint `fromJoint` to joint `toJoint` (fromJoint < toJoint), the same
  // points as bedPolyline(maxSegment) has between those joints.
  [[nodiscard]] Polyline bedPolyline(double maxSegment, std::size_t fromJoint, std::size_t toJoint) const;

  // The fluid domain above the bed up to y = yTop, over [xMin, xMax], as blocks whose
  // cells are about cellSize square, except where `coarsening` lets them grow (a bed type
  // that cannot grade its layout throws std::invalid_argument); curved sides sampled with
  // maxSegment.
  [[nodiscard]] virtual BlockLayout blockLayout(double yTop, double cellSize, double maxSegment, const Coarsening& coarsening) const = 0;

 protected:
  BedCurve() = default;
  // Checks that consecutive pieces meet (to 1e-12 of the curve's extent).
  void setPieces(std::vector<std::unique_ptr<BedPiece>> pieces);

 private:
  std::vector<std::unique_ptr<BedPiece>> pieces_;
};

}  // namespace wcmps::geometry
