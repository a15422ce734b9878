#include "wcmps/case/scene_builder.hpp"

#include "wcmps/boundaries/open_boundaries.hpp"

#include <cmath>
#include <limits>
#include <unordered_map>

namespace wcmps {

namespace {

constexpr double kMinWallGap = 0.75;   // fluid keeps this many spacings from a wall
constexpr double kMinSpacing = 0.6;    // boundary particles closer than this merge

geometry::Polyline asPolyline(const WallSpec& w) { return geometry::Polyline{w.points}; }

// A hash of occupied cells, to keep generated particles apart without an O(N^2) scan.
class OccupancyGrid {
 public:
  explicit OccupancyGrid(double cell) : cell_(cell) {}
  void insert(const Vec2& p) { cells_[key(p)].push_back(p); }
  [[nodiscard]] bool near(const Vec2& p, double radius) const {
    const long cx = coord(p.x()), cy = coord(p.y());
    for (long a = cx - 1; a <= cx + 1; ++a)
      for (long b = cy - 1; b <= cy + 1; ++b) {
        const auto it = cells_.find(pack(a, b));
        if (it == cells_.end()) continue;
        for (const Vec2& q : it->second)
          if ((q - p).squaredNorm() < radius * radius) return true;
      }
    return false;
  }

 private:
  [[nodiscard]] long coord(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  [[nodiscard]] static long long pack(long a, long b) { return (static_cast<long long>(a) << 32) ^ (b & 0xffffffffLL); }
  [[nodiscard]] long long key(const Vec2& p) const { return pack(coord(p.x()), coord(p.y())); }
  double cell_;
  std::unordered_map<long long, std::vector<Vec2>> cells_;
};

OccupancyGrid occupancyOf(const Particles& ps, double spacing) {
  OccupancyGrid grid(spacing);
  for (std::size_t i = 0; i < ps.size(); ++i) grid.insert(ps.position(i));
  return grid;
}

}  // namespace

void addWallParticles(Particles& ps, const WallSpec& wall, double spacing, int dummyLayers,
                      const WallDistance& allWalls, double shift, int subdivision) {
  const geometry::Polyline line = asPolyline(wall);
  const double toSolid = wall.fluidOnLeft ? -1.0 : 1.0;  // offset sign towards the solid
  OccupancyGrid taken = occupancyOf(ps, spacing);
  for (int layer = 0; layer <= dummyLayers; ++layer) {
    // Layer k lies (k + shift) dl behind the line, sampled at the same phase, so that
    // along a straight wall that starts on a lattice node each particle sits at the
    // centre of its solid cell (shift 1/2) or on the node (shift 0).
    const double depth = (layer + shift) * spacing;
    const geometry::Polyline offsetLine = line.offset(toSolid * depth);
    // subdivision > 1: that many particles per spacing along the layer, each weighing
    // 1/subdivision in the sums (OperatorConstants::solidWeight).
    const double along = spacing / subdivision;
    for (const Vec2& q : offsetLine.resample(along, shift)) {
      // Folded offsets (behind convex corners) come closer to the wall than the layer depth.
      if (line.distance(q) < depth - 0.4 * spacing) continue;
      // Behind another wall's fluid side would put solid inside the fluid.
      if (allWalls.fluidSide(q) > 0.4 * spacing) continue;
      if (taken.near(q, kMinSpacing * along)) continue;
      taken.insert(q);
      ps.add(layer == 0 ? Kind::Wall : Kind::Dummy, q);
      // Every layer's normal: the wall law reads the wall particles', the normal-only wall
      // force of the generalized walls every solid particle's (physics/pressure_term.hpp).
      const Vec2 normal = line.leftNormalAt(q) * (wall.fluidOnLeft ? 1.0 : -1.0);
      ps.nx.back() = static_cast<float>(normal.x());
      ps.ny.back() = static_cast<float>(normal.y());
    }
  }
}

namespace {
// The depth a fluid column of lattice depth d is squeezed to by the hydrostatic
// pressure: the EOS (20) gives p = rho g d where the spacing is compressed by
// f(d) = (1 + a d)^(-1/gamma), a = rho g / k, so d' = integral_0^d f =
// ((1 + a d)^(1 - 1/gamma) - 1) / (a (1 - 1/gamma)).
struct HydrostaticCompression {
  double a, e;
  HydrostaticCompression(const CaseConfig& c)
      : a(c.density * std::abs(c.gravity.y()) / c.eos.stiffness()), e(1.0 - 1.0 / c.eos.gamma) {}
  [[nodiscard]] double depth(double d) const { return (std::pow(1.0 + a * d, e) - 1.0) / (a * e); }
  // A particle at height y over a bed at `bed` under a surface at `surface` moves
  // down with the compressed layers beneath it.
  [[nodiscard]] double height(double y, double bed, double surface) const {
    return bed + depth(surface - bed) - depth(surface - y);
  }
};

bool insideBlock(const FluidBlock& b, const Vec2& q) {
  const double tol = 1e-9;
  return q.x() >= b.min.x() - tol && q.x() <= b.max.x() + tol && q.y() >= b.min.y() - tol && q.y() <= b.max.y() + tol;
}
}  // namespace

void addFluidBlock(Particles& ps, const FluidBlock& block, const CaseConfig& c, const WallDistance& walls) {
  const double dl = c.spacing, shift = c.cellShift();
  OccupancyGrid taken = occupancyOf(ps, dl);
  const std::size_t first = ps.size();
  auto place = [&](const Vec2& q) {
    taken.insert(q);
    ps.add(Kind::Fluid, q, block.velocity);
  };
  // Over a bed that is not on the lattice (clip_to_walls), the first rows follow the
  // walls: offset curves at (k - shift) dl resampled at dl, so a fluid particle on a
  // curved bed sees the same neighbourhood as on a flat one. The lattice fills the rest.
  const int fittedLayers = block.clipToWalls ? 2 : 0;
  for (int layer = 1; layer <= fittedLayers; ++layer)
    for (const auto& w : c.walls) {
      const double depth = (layer - shift) * dl;
      const geometry::Polyline line = asPolyline(w).offset((w.fluidOnLeft ? 1.0 : -1.0) * depth);
      for (const Vec2& q : line.resample(dl, shift)) {
        if (!insideBlock(block, q)) continue;
        if (walls.fluidSide(q) < depth - 0.25 * dl) continue;  // folded offset or another wall
        if (taken.near(q, kMinWallGap * dl)) continue;
        place(q);
      }
    }
  // The lattice: nodes (shift 0) or cell centres (shift 1/2) of the case's lattice
  // inside the block (a block whose sides lie on lattice nodes is filled with exactly
  // its cells; otherwise each side is rounded to the nearest cell boundary), far enough
  // from every wall: a spacing less the gap kMinWallGap keeps past the fitted rows, or
  // the half cell alone.
  const double minDistance = fittedLayers > 0 ? (fittedLayers - shift + kMinWallGap) * dl
                             : shift > 0.0    ? (shift - 1e-6) * dl
                                              : kMinWallGap * dl;
  const Vec2 origin = c.latticeOrigin + Vec2::Constant(shift * dl);
  const Vec2 lo = block.min, hi = block.max;
  // Nodes on a side are taken; a cell centre exactly on a side is not (a side on a
  // half node, such as an inlet at x = -2.02 m with dl = 0.04 m, would otherwise put a
  // fluid particle half a spacing from the buffer's first column).
  const double tie = shift > 0.0 ? -1e-9 : 1e-9;
  const auto firstIndex = [&](double v, double o) { return static_cast<long>(std::ceil((v - o) / dl - tie)); };
  const auto lastIndex = [&](double v, double o) { return static_cast<long>(std::floor((v - o) / dl + tie)); };
  const long i0 = firstIndex(lo.x(), origin.x()), i1 = lastIndex(hi.x(), origin.x());
  const long j0 = firstIndex(lo.y(), origin.y()), j1 = lastIndex(hi.y(), origin.y());
  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i) {
      const Vec2 q = origin + dl * Vec2(static_cast<double>(i), static_cast<double>(j));
      if (walls.fluidSide(q) < minDistance) continue;
      if (taken.near(q, kMinWallGap * dl)) continue;
      place(q);
    }
  if (!block.hydrostatic) return;
  // Hydrostatic start: squeeze each column towards its bed (the block's floor, or
  // the scene's bed under it), the surface half a spacing above the top row.
  const HydrostaticCompression squeeze(c);
  const double surface = origin.y() + (static_cast<double>(j1) + 0.5) * dl;
  for (std::size_t i = first; i < ps.size(); ++i) {
    double bed = block.min.y();
    if (c.bed && ps.x[i] >= c.bed->xMin() && ps.x[i] <= c.bed->xMax()) bed = std::max(bed, c.bed->bedHeight(ps.x[i]));
    // The hydrostatic pressure itself, which a continuity-carried pressure starts from
    // (`[mps] density = "continuity"`; the number density model reads it off n instead).
    ps.p[i] = c.density * std::abs(c.gravity.y()) * std::max(surface - ps.y[i], 0.0);
    const double squeezed = squeeze.height(ps.y[i], std::min(bed, ps.y[i]), surface);
    // Beside a convex corner over a deep pool (the 60 deg ogee's face top, 0.43 m of water
    // under it) the column's squeeze, up to 0.2 dl, moves a fitted row straight down into
    // the corner's half cell (measured 0.39 dl from the wall line). In the geometry layout
    // such a particle keeps its place; the paper's layout, a spacing off, is left as it was.
    if (shift > 0.0) {
      const Vec2 here = ps.position(i), there(ps.x[i], squeezed);
      const double after = walls.fluidSide(there);
      if (after < (shift - 0.05) * dl && after < walls.fluidSide(here)) continue;
    }
    ps.y[i] = squeezed;
  }
}

Particles buildParticles(const CaseConfig& c) {
  Particles ps;
  const WallDistance walls(c.walls);
  if (!c.integratedWalls)
    for (const auto& w : c.walls) addWallParticles(ps, w, c.spacing, c.dummyLayers, walls, c.cellShift(), c.wallSubdivision);
  for (const auto& b : c.fluid) addFluidBlock(ps, b, c, walls);
  OpenBoundaries(c).addInitialParticles(ps);
  return ps;
}

}  // namespace wcmps
