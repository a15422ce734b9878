#include "wcmps/geometry/hump.hpp"

#include <cmath>
#include <stdexcept>

namespace wcmps::geometry {

namespace {
std::unique_ptr<BedPiece> gaussianFlank(double height, double sigma, double x0, double x1) {
  return std::make_unique<GraphPiece>(
      [height, sigma](double x) { return height * std::exp(-0.5 * (x / sigma) * (x / sigma)); },
      [height, sigma](double x) { return -height * x / (sigma * sigma) * std::exp(-0.5 * (x / sigma) * (x / sigma)); },
      x0, x1);
}
}  // namespace

Hump::Hump(const HumpSpec& params) : params_(params) {
  if (!(params.height > 0.0 && params.sigmaUpstream > 0.0 && params.sigmaDownstream > 0.0 &&
        params.upstreamLength > 0.0 && params.downstreamLength > 0.0))
    throw std::invalid_argument("Hump: height, widths and lengths must be > 0");
  std::vector<std::unique_ptr<BedPiece>> pieces;
  pieces.push_back(gaussianFlank(params.height, params.sigmaUpstream, -params.upstreamLength, 0.0));
  pieces.push_back(gaussianFlank(params.height, params.sigmaDownstream, 0.0, params.downstreamLength));
  setPieces(std::move(pieces));
}

BlockLayout Hump::blockLayout(double yTop, double cellSize, double maxSegment, const Coarsening& coarsening) const {
  // The curved beds' lines run the whole channel: no water there is unscored.
  if (!coarsening.none(cellSize)) throw std::invalid_argument("Hump::blockLayout: the hump's mesh is not coarsened");
  if (!(yTop > params_.height)) throw std::invalid_argument("Hump::blockLayout: the top must be above the crest");
  const Polyline bed = bedPolyline(maxSegment);
  // Mean bed level by the trapezoidal rule on the bed polyline.
  double area = 0.0;
  for (std::size_t i = 1; i < bed.points.size(); ++i)
    area += 0.5 * (bed.points[i].y() + bed.points[i - 1].y()) * (bed.points[i].x() - bed.points[i - 1].x());
  const double meanBed = area / (xMax() - xMin());

  BlockLayout layout;
  layout.vertices = {joint(kInlet), joint(kOutlet), {xMax(), yTop}, {xMin(), yTop}};
  layout.blocks = {{{0, 1, 2, 3}, cellsAlong({bed.length(), xMax() - xMin()}, cellSize), cellsAlong({yTop - meanBed}, cellSize)}};
  layout.edges = {{0, 1, {bed.points.begin() + 1, bed.points.end() - 1}}};
  layout.patches = {{"inlet", "patch", {{3, 0}}},
                    {"outlet", "patch", {{1, 2}}},
                    {"bed", "wall", {{0, 1}}},
                    {"atmosphere", "patch", {{2, 3}}}};
  return layout;
}

}  // namespace wcmps::geometry
