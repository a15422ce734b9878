#include "wcmps/scene_builder.hpp"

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

double fluidSideDistance(const std::vector<WallSpec>& walls, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  double chosen = best;
  for (const auto& w : walls) {
    const double d = asPolyline(w).signedDistance(p) * (w.fluidOnLeft ? 1.0 : -1.0);
    if (std::abs(d) < best) {
      best = std::abs(d);
      chosen = d;
    }
  }
  return chosen;
}

void addWallParticles(Particles& ps, const WallSpec& wall, double spacing, int dummyLayers,
                      const std::vector<WallSpec>& allWalls) {
  const geometry::Polyline line = asPolyline(wall);
  const double toSolid = wall.fluidOnLeft ? -1.0 : 1.0;  // offset sign towards the solid
  OccupancyGrid taken = occupancyOf(ps, spacing);
  for (int layer = 0; layer <= dummyLayers; ++layer) {
    const double depth = layer * spacing;
    const geometry::Polyline offsetLine = line.offset(toSolid * depth);
    for (const Vec2& q : offsetLine.resample(spacing)) {
      // Folded offsets (behind convex corners) come closer to the wall than the layer depth.
      if (layer > 0 && line.distance(q) < depth - 0.4 * spacing) continue;
      // Behind another wall's fluid side would put solid inside the fluid.
      if (layer > 0 && fluidSideDistance(allWalls, q) > 0.4 * spacing) continue;
      if (taken.near(q, kMinSpacing * spacing)) continue;
      taken.insert(q);
      ps.add(layer == 0 ? Kind::Wall : Kind::Dummy, q);
      if (layer == 0) {
        const Vec2 normal = line.leftNormalAt(q) * (wall.fluidOnLeft ? 1.0 : -1.0);
        ps.nx.back() = static_cast<float>(normal.x());
        ps.ny.back() = static_cast<float>(normal.y());
      }
    }
  }
}

void addFluidBlock(Particles& ps, const FluidBlock& block, const CaseConfig& c) {
  const double dl = c.spacing;
  const OccupancyGrid taken = occupancyOf(ps, dl);
  const auto first = [&](double lo, double origin) { return static_cast<long>(std::ceil((lo - origin) / dl - 1e-9)); };
  const auto last = [&](double hi, double origin) { return static_cast<long>(std::floor((hi - origin) / dl + 1e-9)); };
  const long i0 = first(block.min.x(), c.latticeOrigin.x()), i1 = last(block.max.x(), c.latticeOrigin.x());
  const long j0 = first(block.min.y(), c.latticeOrigin.y()), j1 = last(block.max.y(), c.latticeOrigin.y());
  // Hydrostatic start: the EOS (20) gives p = rho g d where the particles sit
  // compressed by f(d) = (1 + a d)^(-1/gamma), a = rho g / k; a depth d of the
  // lattice maps to d' = integral_0^d f = ((1 + a d)^(1 - 1/gamma) - 1) / (a (1 - 1/gamma)).
  const double surface = c.latticeOrigin.y() + (static_cast<double>(j1) + 0.5) * dl;
  const double a = c.density * std::abs(c.gravity.y()) / c.eos.stiffness(), e = 1.0 - 1.0 / c.eos.gamma;
  const auto compressedDepth = [&](double d) { return (std::pow(1.0 + a * d, e) - 1.0) / (a * e); };
  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i) {
      Vec2 q = c.latticeOrigin + dl * Vec2(static_cast<double>(i), static_cast<double>(j));
      if (fluidSideDistance(c.walls, q) < kMinWallGap * dl) continue;
      if (taken.near(q, kMinWallGap * dl)) continue;
      if (block.hydrostatic) q.y() = surface - compressedDepth(surface - q.y());
      ps.add(Kind::Fluid, q, block.velocity);
    }
}

Particles buildParticles(const CaseConfig& c) {
  Particles ps;
  for (const auto& w : c.walls) addWallParticles(ps, w, c.spacing, c.dummyLayers, c.walls);
  for (const auto& b : c.fluid) addFluidBlock(ps, b, c);
  OpenBoundaries(c).addInitialParticles(ps);
  return ps;
}

}  // namespace wcmps
