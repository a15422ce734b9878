// The block layout of the WES ogee scene (method §5); see WesOgee::blockLayout.
//
//   G2 ---------- Ktop ----------- Ttop --------------------- Etop     y = yTop
//   |     B1      /       B2        \            B3             |
//   G1 --------- K  (crest) . . . .  T ------------------------ EL     y = y_t
//   |     B0     |                    \           B4            |
//   F0 --------- F1 (face foot)        W (toe) ---------------- E      y = -H_p
//
// K is the R3/R2 joint, just above the face top: the face and the tiny R3 arc stay in
// B0's right side, and the fluid angle at K (180 degrees, split as about 59/61/61) is
// far better shared than at the face top itself, where the bed is vertical and B2 would
// get a zero angle.
//
// Coarsening (the lean scenes): B0's cells grow from the cell size at K's level towards the
// floor, and B0's and B1's from x = fineFromX towards the inlet: the pool and the approach
// upstream of the head gauge move at a few per cent of the crest's speed. B1's air is not
// coarsened: its rows run on through B2 and B3 (one count across the dividers), where the
// nappe needs them.
#include "wcmps/geometry/wes_ogee.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wcmps::geometry {

namespace {
std::vector<Vec2> interiorOf(const Polyline& line) { return {line.points.begin() + 1, line.points.end() - 1}; }
double headingOf(const Vec2& v) { return std::atan2(v.y(), v.x()); }
}  // namespace

BlockLayout WesOgee::blockLayout(double yTop, double cellSize, double maxSegment, const Coarsening& coarsening) const {
  if (!(yTop > 0.0)) throw std::invalid_argument("WesOgee::blockLayout: the top must be above the crest apex (y = 0)");
  const double pi = std::acos(-1.0);
  const Vec2 k = joint(kR3R2);
  const Vec2 t = joint(kTangent);

  // Dividers on the bisector of the fluid angle above the horizontal block side: at K
  // between the bed heading and -x, at T between +x and the reversed bed heading.
  const double headingK = 0.5 * (headingOf(pieces()[kR3R2]->tangent(0.0)) + pi);
  const double headingT = 0.5 * (headingOf(-pieces()[kTangent]->tangent(0.0)));
  const Polyline dividerK = bentDivider(k, headingK, 0.5 * (yTop - k.y()), yTop, maxSegment);
  const Polyline dividerT = bentDivider(t, headingT, 0.5 * (yTop - t.y()), yTop, maxSegment);
  const Vec2 kTop = dividerK.points.back();
  const Vec2 tTop = dividerT.points.back();
  if (!(kTop.x() > xMin() && tTop.x() < xMax()))
    throw std::invalid_argument("WesOgee::blockLayout: the domain is too short for its height");

  const Polyline faceSide = bedPolyline(maxSegment, kFaceFoot, kR3R2);
  const Polyline crestSide = bedPolyline(maxSegment, kR3R2, kTangent);

  BlockLayout layout;
  layout.vertices = {joint(kFloorStart), joint(kFaceFoot), k,  {xMin(), k.y()}, {xMin(), yTop}, kTop,
                     t,                  tTop,             joint(kToe), joint(kApronEnd), {xMax(), t.y()}, {xMax(), yTop}};
  const auto& v = layout.vertices;
  // The upstream blocks' x sides (B0's two, B1's top) and B0's y sides (the inlet, the face):
  // one count, and one grading, for each pair of blocks.
  const double approachLength = ((v[1].x() - v[0].x()) + (v[2].x() - v[3].x()) + (v[5].x() - v[4].x())) / 3.0;
  const double poolDepth = ((v[3].y() - v[0].y()) + faceSide.length()) / 2.0;
  const double far = coarsening.none(cellSize) ? cellSize : coarsening.farCellSize;  // == cellSize: uniform
  const GradedSide low = gradedSide(poolDepth, cellSize, far, /*fineAtStart=*/false);
  GradedSide up = gradedSide(approachLength, cellSize, cellSize, /*fineAtStart=*/true);
  if (far > cellSize && coarsening.fineFromX > xMin()) {
    if (!(coarsening.fineFromX < std::min({v[1].x(), v[2].x(), v[5].x()}) - cellSize))
      throw std::invalid_argument("WesOgee::blockLayout: the fine approach must start upstream of the face");
    const double coarse = coarsening.fineFromX - xMin();
    up = joined({{coarse, gradedSide(coarse, cellSize, far, /*fineAtStart=*/false)},
                 {approachLength - coarse, gradedSide(approachLength - coarse, cellSize, cellSize, true)}});
  }
  const int nxUp = up.cells;
  const int nyLow = low.cells;
  const int nyTop = cellsAlong({yTop - k.y(), dividerK.length(), dividerT.length(), yTop - t.y()}, cellSize);
  const int nxCrest = cellsAlong({crestSide.length(), tTop.x() - kTop.x()}, cellSize);
  const int nxDown = cellsAlong({xMax() - t.x(), xMax() - tTop.x(), xMax() - v[8].x()}, cellSize);
  const int nyChute = cellsAlong({(t - v[8]).norm(), t.y() - v[9].y()}, cellSize);

  layout.blocks = {{{0, 1, 2, 3}, nxUp, nyLow, up.grading, low.grading},
                   {{3, 2, 5, 4}, nxUp, nyTop, up.grading, {}},
                   {{2, 6, 7, 5}, nxCrest, nyTop},
                   {{6, 10, 11, 7}, nxDown, nyTop},
                   {{8, 9, 10, 6}, nxDown, nyChute}};
  layout.edges = {{1, 2, interiorOf(faceSide)},
                  {2, 6, interiorOf(crestSide)},
                  {2, 5, interiorOf(dividerK)},
                  {6, 7, interiorOf(dividerT)}};
  layout.patches = {{"inlet", "patch", {{4, 3}, {3, 0}}},
                    {"outlet", "patch", {{9, 10}, {10, 11}}},
                    {"bed", "wall", {{0, 1}, {1, 2}, {2, 6}, {6, 8}, {8, 9}}},
                    {"atmosphere", "patch", {{5, 4}, {7, 5}, {11, 7}}}};
  return layout;
}

}  // namespace wcmps::geometry
