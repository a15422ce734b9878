// The OpenFOAM (v1912) system/blockMeshDict of a scene (method §5, Geometry; the VOF side of
// the paired study): the bed's block layout extruded one cell thick in z, with patches
// inlet (x = xMin, patch), outlet (x = xMax, patch), bed (wall), atmosphere (top, patch)
// and frontAndBack (empty), so that interFoam runs the same 2D scene as the MPS solver.
// Curved sides are polyLine edges through the same points as BedCurve::bedPolyline.
//
// The output depends on the spec only (fixed-point numbers with 9 decimals, printed
// without the stream's formatting state), so a committed blockMeshDict can be compared
// byte for byte with what the writer produces now.
#pragma once

#include "wcmps/geometry/bed_curve.hpp"
#include "wcmps/geometry/block_layout.hpp"

#include <iosfwd>

namespace wcmps::geometry {

struct BlockMeshSpec {
  const BedCurve& bed;       // x range of the mesh: [bed.xMin(), bed.xMax()]
  double yTop;               // top of the domain (the atmosphere patch), m
  double cellSize;           // target cell size, dx = dy, m
  double thickness;          // extent in z of the one cell layer, m
  double edgeSegment = 0.0;  // longest chord of curved edges; <= 0: cellSize / 4
  Coarsening coarsening{};   // none: cells of cellSize everywhere
};

// The layout the writer prints (the bed's layout for the spec's sizes).
[[nodiscard]] BlockLayout blockLayoutOf(const BlockMeshSpec& spec);

void writeBlockMeshDict(std::ostream& out, const BlockMeshSpec& spec);
void writeBlockMeshDict(std::ostream& out, const BlockLayout& layout, double thickness);

}  // namespace wcmps::geometry
