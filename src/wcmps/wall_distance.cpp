// Boost 1.74 Geometry includes a header that Boost itself marks deprecated (a
// pragma message on every build); not ours to fix.
#define BOOST_ALLOW_DEPRECATED_HEADERS
#include "wcmps/wall_distance.hpp"

#include "wcmps/geometry/polyline.hpp"

#include <boost/geometry/algorithms/comparable_distance.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/geometry/strategies/strategies.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <utility>

namespace wcmps {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

struct WallDistance::Index {
  using Point = bg::model::point<double, 2, bg::cs::cartesian>;
  using Segment = bg::model::segment<Point>;
  struct Ref {
    std::uint32_t wall, segment;  // segment i joins points[i - 1] and points[i]
  };
  using Value = std::pair<Segment, Ref>;
  bgi::rtree<Value, bgi::rstar<16>> tree;
};

namespace {
// Within a wall a later segment wins only if nearer by more than this
// (geometry::Polyline::signedDistance scans its segments the same way).
constexpr double kSegmentTie = 1e-14;
// Candidates closer to the nearest distance than this are resolved by the case's order.
constexpr double kCandidateBand = 1e-9;
}  // namespace

WallDistance::WallDistance(const std::vector<WallSpec>& walls) : walls_(walls), index_(std::make_unique<Index>()) {
  std::vector<Index::Value> values;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const auto& pts = walls_[w].points;
    for (std::size_t i = 1; i < pts.size(); ++i)
      values.push_back({Index::Segment(Index::Point(pts[i - 1].x(), pts[i - 1].y()), Index::Point(pts[i].x(), pts[i].y())),
                        Index::Ref{static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(i)}});
  }
  index_->tree = bgi::rtree<Index::Value, bgi::rstar<16>>(values.begin(), values.end());  // packed build
}

WallDistance::~WallDistance() = default;
WallDistance::WallDistance(WallDistance&&) noexcept = default;
WallDistance& WallDistance::operator=(WallDistance&&) noexcept = default;

namespace {
struct Candidate {
  std::uint32_t wall, segment;
  double signedDistance;  // positive on the wall's fluid side
};

// The nearest of the candidates as the plain scan over the walls picks it: walls in file
// order, each wall's segments from its first point, a later segment only if nearer by
// more than kSegmentTie within a wall, a later wall only if nearer at all.
double inCaseOrder(Candidate* first, Candidate* last) {
  std::sort(first, last, [](const Candidate& x, const Candidate& y) {
    return x.wall != y.wall ? x.wall < y.wall : x.segment < y.segment;
  });
  double best = std::numeric_limits<double>::infinity(), chosen = best;
  for (Candidate* c = first; c != last;) {
    double wallBest = std::numeric_limits<double>::infinity(), wallChosen = wallBest;
    const std::uint32_t wall = c->wall;
    for (; c != last && c->wall == wall; ++c)
      if (std::abs(c->signedDistance) < wallBest - kSegmentTie) {
        wallBest = std::abs(c->signedDistance);
        wallChosen = c->signedDistance;
      }
    if (wallBest < best) {
      best = wallBest;
      chosen = wallChosen;
    }
  }
  return chosen;
}

// Whether the candidates hold every segment that could tie with the nearest: all there
// are (fewer than asked), or the farthest of them clearly farther than the nearest.
bool holdsEveryTie(const Candidate* first, const Candidate* last, std::size_t asked) {
  double closest = std::numeric_limits<double>::infinity(), farthest = 0.0;
  for (const Candidate* c = first; c != last; ++c) {
    closest = std::min(closest, std::abs(c->signedDistance));
    farthest = std::max(farthest, std::abs(c->signedDistance));
  }
  return static_cast<std::size_t>(last - first) < asked || farthest > closest + kCandidateBand;
}
}  // namespace

double WallDistance::fluidSide(const Vec2& p) const {
  const Index::Point at(p.x(), p.y());
  const auto candidate = [&](const Index::Value& v) {
    const WallSpec& wall = walls_[v.second.wall];
    const double d = geometry::signedDistanceToSegment(wall.points, v.second.segment, p);
    return Candidate{v.second.wall, v.second.segment, wall.fluidOnLeft ? d : -d};
  };
  // The three nearest segments, on the stack (this runs for every fluid particle each
  // step): enough for the nearest point on a vertex two segments share, the usual tie.
  constexpr std::size_t kFew = 3;
  Index::Value few[kFew];
  const std::size_t found = index_->tree.query(bgi::nearest(at, static_cast<unsigned>(kFew)), few);
  if (found == 0) return std::numeric_limits<double>::infinity();  // no wall with a segment
  Candidate near[kFew];
  for (std::size_t i = 0; i < found; ++i) near[i] = candidate(few[i]);
  if (holdsEveryTie(near, near + found, kFew)) return inCaseOrder(near, near + found);
  // More segments as near (walls meeting at a point): ask for more until the farthest is
  // clearly farther.
  std::vector<Candidate> many;
  for (std::size_t k = 2 * kFew;; k *= 2) {
    std::vector<Index::Value> values;
    index_->tree.query(bgi::nearest(at, static_cast<unsigned>(k)), std::back_inserter(values));
    many.clear();
    for (const auto& v : values) many.push_back(candidate(v));
    if (holdsEveryTie(many.data(), many.data() + many.size(), k)) break;
  }
  return inCaseOrder(many.data(), many.data() + many.size());
}

}  // namespace wcmps
