#include "wcmps/solid_share.hpp"

#include "wcmps/wall_distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace wcmps {

namespace {

constexpr int kQuadrature = 8;   // quadrature cells and table nodes per dl
constexpr int kTile = 16;        // table cells per tile side (a tile spans 2 dl)
constexpr int kTileNodes = kTile + 1;
constexpr double kCorrectionStep = 1.0 / 32.0;  // dl, the flat correction's table
// A quadrature cell whose centre lies within kCutReach cells of the wall line may be cut by
// it: split kCutSplit x kCutSplit (a cell's half diagonal is 0.71 of its side).
constexpr double kCutReach = 0.75;
constexpr int kCutSplit = 4;

constexpr std::array kFields{&SolidShare::n,   &SolidShare::mx,  &SolidShare::my,  &SolidShare::sx,         &SolidShare::sy,
                             &SolidShare::mxx, &SolidShare::mxy, &SolidShare::myy, &SolidShare::gx,         &SolidShare::gy,
                             &SolidShare::nLaplacian, &SolidShare::distance, &SolidShare::nx, &SolidShare::ny,
                             &SolidShare::curvature};

// The sums in double while they are accumulated.
struct Sums {
  double n = 0, mx = 0, my = 0, sx = 0, sy = 0, mxx = 0, mxy = 0, myy = 0, gx = 0, gy = 0, nL = 0;
};

// The radii every sum is taken within, and the least r^2 a pair weight is taken at (a solid
// point on the particle itself: bounded).
struct Reach {
  double reD2, inverseReD, reL2, inverseReL, floor2;
};

// One solid point of weight w (its area over dl^2) at r = x_solid - x_particle.
template <class Weight>
void accumulate(Sums& s, double rx, double ry, double w, const Reach& k) {
  const double r2 = rx * rx + ry * ry;
  if (r2 < k.reD2) {
    const double rr = std::max(r2, k.floor2);
    const double W = Weight::inside(r2, k.inverseReD) * w, e = Weight::slopeOverDistance(rr, k.inverseReD) * w, g = W / rr;
    s.n += W;
    s.mx += W * rx, s.my += W * ry;
    s.sx += e * rx, s.sy += e * ry;
    s.mxx += e * rx * rx, s.mxy += e * rx * ry, s.myy += e * ry * ry;
    s.gx += g * rx, s.gy += g * ry;
  }
  if (r2 < k.reL2) s.nL += Weight::inside(r2, k.inverseReL) * w;
}

SolidShare toShare(const Sums& s, double distance, double nx, double ny, double curvature = 0.0) {
  SolidShare out;
  out.n = static_cast<float>(s.n);
  out.mx = static_cast<float>(s.mx), out.my = static_cast<float>(s.my);
  out.sx = static_cast<float>(s.sx), out.sy = static_cast<float>(s.sy);
  out.mxx = static_cast<float>(s.mxx), out.mxy = static_cast<float>(s.mxy), out.myy = static_cast<float>(s.myy);
  out.gx = static_cast<float>(s.gx), out.gy = static_cast<float>(s.gy);
  out.nLaplacian = static_cast<float>(s.nL);
  out.distance = static_cast<float>(distance);
  out.nx = static_cast<float>(nx), out.ny = static_cast<float>(ny);
  out.curvature = static_cast<float>(curvature);
  return out;
}

// The flat wall's lattice sums less its integral at one distance, in the wall's frame
// (normal n, tangent t): the parts a flat wall leaves non-zero.
struct FlatCorrection {
  double n = 0, mn = 0, sn = 0, mnn = 0, mtt = 0, gn = 0, nL = 0;
};

}  // namespace

struct SolidShareTable::Impl {
  SolidShareSettings settings;
  WallDistance walls;
  double dl, reMax, h;
  Reach reach;
  double x0 = 0, y0 = 0;
  long nodesX = 0, nodesY = 0, tilesX = 0, tilesY = 0;
  std::vector<std::int32_t> tileIndex;  // -1: no wall within reach
  std::vector<SolidShare> tiles;        // kTileNodes^2 nodes per active tile, row by row
  double correctionMin = 0;             // d of the correction table's first entry, m
  std::vector<FlatCorrection> correction;

  Impl(const std::vector<WallSpec>& w, const SolidShareSettings& s)
      : settings(s),
        walls(w),
        dl(s.spacing),
        reMax(std::max(s.reDensity, s.reLaplacian)),
        h(s.spacing / kQuadrature),
        reach{s.reDensity * s.reDensity, 1.0 / s.reDensity, s.reLaplacian * s.reLaplacian, 1.0 / s.reLaplacian, 0.25 * h * h} {}

  template <class Body>
  void withWeight(Body&& body) const {
    withKernel(settings.shape, std::forward<Body>(body));
  }

  [[nodiscard]] Vec2 normalAt(double x, double y, double step) const {
    const double gx = walls.fluidSide({x + step, y}) - walls.fluidSide({x - step, y});
    const double gy = walls.fluidSide({x, y + step}) - walls.fluidSide({x, y - step});
    const double g = std::hypot(gx, gy);
    return g > 0.0 ? Vec2(gx / g, gy / g) : Vec2(0.0, 1.0);
  }

  // div n = the Laplacian of the distance to the walls, over a stencil of dl/2 (d: the
  // distance at the point itself, already at hand).
  [[nodiscard]] double curvatureAt(double x, double y, double d) const {
    const double step = 0.5 * dl;
    const double sum = walls.fluidSide({x + step, y}) + walls.fluidSide({x - step, y}) + walls.fluidSide({x, y + step}) +
                       walls.fluidSide({x, y - step});
    return (sum - 4.0 * d) / (step * step);
  }

  // Sums over a set of weighted points around a particle at the origin.
  template <class Points>
  [[nodiscard]] Sums sumOver(const Points& points) const {
    Sums s;
    withWeight([&](auto kernel) {
      using Weight = decltype(kernel);
      for (const auto& [rx, ry, w] : points) accumulate<Weight>(s, rx, ry, w, reach);
    });
    return s;
  }

  // A flat wall along x, the fluid above, the particle at (0, d): the dummy lattice's
  // sums (rows (k + shift) dl below the line, columns on the particle's) and the integral
  // over the half plane (the same quadrature as the table's, cells bounded by the line).
  [[nodiscard]] Sums flatLatticeSums(double d) const {
    std::vector<std::array<double, 3>> points;
    const long columns = static_cast<long>(std::ceil(reMax / dl)) + 1;
    for (long k = 0; (k + settings.layerShift) * dl < reMax + std::abs(d) + dl; ++k)
      for (long i = -columns; i <= columns; ++i)
        points.push_back({static_cast<double>(i) * dl, -(static_cast<double>(k) + settings.layerShift) * dl - d, 1.0});
    return sumOver(points);
  }
  [[nodiscard]] Sums flatIntegral(double d) const {
    std::vector<std::array<double, 3>> points;
    const long across = static_cast<long>(std::ceil(reMax / h)) + 1;
    const double w = h * h / (dl * dl);
    for (long k = 0; (static_cast<double>(k) + 0.5) * h < reMax + std::abs(d) + h; ++k)
      for (long i = -across; i < across; ++i)
        points.push_back({(static_cast<double>(i) + 0.5) * h, -(static_cast<double>(k) + 0.5) * h - d, w});
    return sumOver(points);
  }

  void buildCorrection() {
    correctionMin = -1.5 * dl;
    const double step = kCorrectionStep * dl;
    const long count = static_cast<long>(std::ceil((reMax + 1.5 * dl - correctionMin) / step)) + 1;
    correction.resize(static_cast<std::size_t>(count));
#pragma omp parallel for schedule(dynamic)
    for (long k = 0; k < count; ++k) {
      const double d = correctionMin + static_cast<double>(k) * step;
      const Sums a = flatLatticeSums(d), b = flatIntegral(d);
      correction[static_cast<std::size_t>(k)] = {a.n - b.n, a.my - b.my, a.sy - b.sy, a.myy - b.myy, a.mxx - b.mxx, a.gy - b.gy, a.nL - b.nL};
    }
  }

  [[nodiscard]] FlatCorrection correctionAt(double d) const {
    const double u = (d - correctionMin) / (kCorrectionStep * dl);
    if (u < 0.0 || u >= static_cast<double>(correction.size() - 1)) return {};
    const auto i = static_cast<std::size_t>(u);
    const double a = u - static_cast<double>(i);
    const FlatCorrection &p = correction[i], &q = correction[i + 1];
    auto mix = [a](double x, double y) { return x + a * (y - x); };
    return {mix(p.n, q.n), mix(p.mn, q.mn), mix(p.sn, q.sn), mix(p.mnn, q.mnn), mix(p.mtt, q.mtt), mix(p.gn, q.gn), mix(p.nL, q.nL)};
  }

  // The integral's sums plus the flat wall's lattice correction in the frame of the
  // nearest wall (distance d, normal n into the fluid).
  void addCorrection(Sums& s, double d, const Vec2& n) const {
    const FlatCorrection c = correctionAt(d);
    const double nx = n.x(), ny = n.y(), tx = ny, ty = -nx;
    s.n += c.n;
    s.mx += c.mn * nx, s.my += c.mn * ny;
    s.sx += c.sn * nx, s.sy += c.sn * ny;
    s.mxx += c.mnn * nx * nx + c.mtt * tx * tx;
    s.mxy += c.mnn * nx * ny + c.mtt * tx * ty;
    s.myy += c.mnn * ny * ny + c.mtt * ty * ty;
    s.gx += c.gn * nx, s.gy += c.gn * ny;
    s.nL += c.nL;
  }

  // The solid's quadrature points of a cell of side `cell` centred at (x, y), weighed by
  // their area over dl^2: the whole cell, none of it, or, where the wall line crosses it,
  // kCutSplit^2 sub-cells each weighed by the part behind a straight line through it. A cell
  // deeper than `deepest` behind the line is left out.
  template <class Add>
  void solidPoints(double x, double y, double cell, Add&& add, double deepest = -std::numeric_limits<double>::infinity()) const {
    const double fs = walls.fluidSide({x, y}), area = cell * cell / (dl * dl);
    if (fs < deepest) return;
    if (fs <= -kCutReach * cell) return add(x, y, area);
    if (fs >= kCutReach * cell) return;
    const double sub = cell / kCutSplit;
    for (int j = 0; j < kCutSplit; ++j)
      for (int i = 0; i < kCutSplit; ++i) {
        const double px = x + (i + 0.5) * sub - 0.5 * cell, py = y + (j + 0.5) * sub - 0.5 * cell;
        const double f = std::clamp(0.5 - walls.fluidSide({px, py}) / sub, 0.0, 1.0);
        if (f > 0.0) add(px, py, f * area / (kCutSplit * kCutSplit));
      }
  }

  [[nodiscard]] SolidShare direct(double x, double y, int subdivision) const {
    const double cell = dl / subdivision;
    const long cells = static_cast<long>(std::ceil(reMax / cell)) + 1;
    std::vector<std::array<double, 3>> points;
    // Cells on a grid through the point's own corner, so that its result does not
    // depend on the table's grid.
    for (long j = -cells; j < cells; ++j)
      for (long i = -cells; i < cells; ++i) {
        const double rx = (static_cast<double>(i) + 0.5) * cell, ry = (static_cast<double>(j) + 0.5) * cell;
        if (rx * rx + ry * ry >= reMax * reMax) continue;
        solidPoints(x + rx, y + ry, cell, [&](double px, double py, double w) { points.push_back({px - x, py - y, w}); });
      }
    Sums s = sumOver(points);
    const double d = walls.fluidSide({x, y});
    const Vec2 n = normalAt(x, y, 0.5 * h);
    addCorrection(s, d, n);
    return toShare(s, d, n.x(), n.y(), curvatureAt(x, y, d));
  }

  void build(const std::vector<WallSpec>& wallSpecs) {
    buildCorrection();
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const WallSpec& w : wallSpecs)
      for (const Vec2& p : w.points) {
        xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x());
        ymin = std::min(ymin, p.y()), ymax = std::max(ymax, p.y());
      }
    if (xmin > xmax) return;  // no walls: every share is zero
    const double margin = reMax + 3.0 * dl, tileSide = kTile * h;
    x0 = xmin - margin, y0 = ymin - margin;
    tilesX = static_cast<long>(std::ceil((xmax + margin - x0) / tileSide));
    tilesY = static_cast<long>(std::ceil((ymax + margin - y0) / tileSide));
    nodesX = tilesX * kTile + 1, nodesY = tilesY * kTile + 1;
    // A tile is kept when a wall comes within reach of it: its centre nearer the wall line
    // than the reach, a spacing, and its half diagonal.
    const double keep = reMax + dl + std::sqrt(0.5) * tileSide;
    tileIndex.assign(static_cast<std::size_t>(tilesX * tilesY), -1);
    std::int32_t active = 0;
    for (long ty = 0; ty < tilesY; ++ty)
      for (long tx = 0; tx < tilesX; ++tx) {
        const double cx = x0 + (static_cast<double>(tx) + 0.5) * tileSide, cy = y0 + (static_cast<double>(ty) + 0.5) * tileSide;
        if (std::abs(walls.fluidSide({cx, cy})) < keep) tileIndex[static_cast<std::size_t>(ty * tilesX + tx)] = active++;
      }
    // The quadrature: the table's own cells, centre to centre, each weighed by its solid part.
    struct Point {
      double x, y, w;
    };
    const long cellsX = nodesX - 1, cellsY = nodesY - 1;
    const double bucket = reMax;
    const long bucketsX = static_cast<long>(std::ceil(cellsX * h / bucket)) + 1, bucketsY = static_cast<long>(std::ceil(cellsY * h / bucket)) + 1;
    std::vector<std::vector<Point>> buckets(static_cast<std::size_t>(bucketsX * bucketsY));
    const double deepest = -(reMax + 2.0 * dl);
    std::vector<std::vector<Point>> perTile(static_cast<std::size_t>(active));
#pragma omp parallel for schedule(dynamic)
    for (long t = 0; t < tilesX * tilesY; ++t) {
      const std::int32_t index = tileIndex[static_cast<std::size_t>(t)];
      if (index < 0) continue;
      const long tx = t % tilesX, ty = t / tilesX;
      std::vector<Point>& mine = perTile[static_cast<std::size_t>(index)];
      for (long j = 0; j < kTile; ++j)
        for (long i = 0; i < kTile; ++i) {
          const double x = x0 + (static_cast<double>(tx * kTile + i) + 0.5) * h, y = y0 + (static_cast<double>(ty * kTile + j) + 0.5) * h;
          solidPoints(x, y, h, [&](double px, double py, double w) { mine.push_back({px, py, w}); }, deepest);
        }
    }
    for (const auto& mine : perTile)
      for (const Point& p : mine) {
        const long bx = static_cast<long>((p.x - x0) / bucket), by = static_cast<long>((p.y - y0) / bucket);
        buckets[static_cast<std::size_t>(by * bucketsX + bx)].push_back(p);
      }
    // The nodes: every node of a kept tile, the integral and the flat correction.
    tiles.assign(static_cast<std::size_t>(active) * kTileNodes * kTileNodes, SolidShare{});
    const double farthest = reMax + 2.0 * dl;
    withWeight([&](auto kernel) {
      using Weight = decltype(kernel);
#pragma omp parallel for schedule(dynamic)
      for (long t = 0; t < tilesX * tilesY; ++t) {
        const std::int32_t index = tileIndex[static_cast<std::size_t>(t)];
        if (index < 0) continue;
        const long tx = t % tilesX, ty = t / tilesX;
        SolidShare* out = &tiles[static_cast<std::size_t>(index) * kTileNodes * kTileNodes];
        for (long j = 0; j < kTileNodes; ++j)
          for (long i = 0; i < kTileNodes; ++i) {
            const double x = x0 + static_cast<double>(tx * kTile + i) * h, y = y0 + static_cast<double>(ty * kTile + j) * h;
            const double d = walls.fluidSide({x, y});
            const Vec2 n = normalAt(x, y, 0.5 * h);
            Sums s;
            double curvature = 0.0;
            if (d > deepest && d < farthest) {
              const long bx = static_cast<long>((x - x0) / bucket), by = static_cast<long>((y - y0) / bucket);
              for (long b = std::max(0L, by - 1); b <= std::min(bucketsY - 1, by + 1); ++b)
                for (long a = std::max(0L, bx - 1); a <= std::min(bucketsX - 1, bx + 1); ++a)
                  for (const Point& p : buckets[static_cast<std::size_t>(b * bucketsX + a)])
                    accumulate<Weight>(s, p.x - x, p.y - y, p.w, reach);
              addCorrection(s, d, n);
              curvature = curvatureAt(x, y, d);
            }
            out[j * kTileNodes + i] = toShare(s, d, n.x(), n.y(), curvature);
          }
      }
    });
  }

  [[nodiscard]] SolidShare at(double x, double y) const noexcept {
    const double u = (x - x0) / h, v = (y - y0) / h;
    if (!(u >= 0.0 && v >= 0.0 && u < static_cast<double>(nodesX - 1) && v < static_cast<double>(nodesY - 1))) return {};
    const long cu = static_cast<long>(u), cv = static_cast<long>(v);
    const long tx = cu / kTile, ty = cv / kTile;
    const std::int32_t index = tileIndex[static_cast<std::size_t>(ty * tilesX + tx)];
    if (index < 0) return {};
    const long i = cu - tx * kTile, j = cv - ty * kTile;
    const float a = static_cast<float>(u - static_cast<double>(cu)), b = static_cast<float>(v - static_cast<double>(cv));
    const SolidShare* node = &tiles[static_cast<std::size_t>(index) * kTileNodes * kTileNodes + static_cast<std::size_t>(j * kTileNodes + i)];
    const SolidShare &p00 = node[0], &p10 = node[1], &p01 = node[kTileNodes], &p11 = node[kTileNodes + 1];
    const float w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
    SolidShare s;
    for (auto field : kFields) s.*field = w00 * p00.*field + w10 * p10.*field + w01 * p01.*field + w11 * p11.*field;
    const float norm = std::hypot(s.nx, s.ny);
    if (norm > 0.0f) s.nx /= norm, s.ny /= norm;
    return s;
  }
};

SolidShareTable::SolidShareTable(const std::vector<WallSpec>& walls, const SolidShareSettings& settings)
    : impl_(std::make_unique<Impl>(walls, settings)) {
  impl_->build(walls);
}
SolidShareTable::~SolidShareTable() = default;
SolidShareTable::SolidShareTable(SolidShareTable&&) noexcept = default;
SolidShareTable& SolidShareTable::operator=(SolidShareTable&&) noexcept = default;

SolidShare SolidShareTable::at(double x, double y) const noexcept { return impl_->at(x, y); }
SolidShare SolidShareTable::direct(double x, double y, int subdivision) const { return impl_->direct(x, y, subdivision); }
SolidShare SolidShareTable::flatLattice(double d) const { return toShare(impl_->flatLatticeSums(d), d, 0.0, 1.0); }
std::size_t SolidShareTable::bytes() const noexcept {
  return impl_->tiles.capacity() * sizeof(SolidShare) + impl_->tileIndex.capacity() * sizeof(std::int32_t) +
         impl_->correction.capacity() * sizeof(FlatCorrection);
}

}  // namespace wcmps
