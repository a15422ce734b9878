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

double WallDistance::fluidSide(const Vec2& p) const {
  const Index::Point at(p.x(), p.y());
  struct Candidate {
    Index::Ref ref;
    double signedDistance;
  };
  const auto candidate = [&](const Index::Value& v) {
    const WallSpec& wall = walls_[v.second.wall];
    const double d = geometry::signedDistanceToSegment(wall.points, v.second.segment, p);
    return Candidate{v.second, wall.fluidOnLeft ? d : -d};
  };
  // The k nearest segments, k doubled until the farthest of them is clearly farther than
  // the nearest: every segment that could tie is then among them (almost always k = 2).
  std::vector<Candidate> near;
  for (unsigned k = 2;; k *= 2) {
    std::vector<Index::Value> found;
    index_->tree.query(bgi::nearest(at, k), std::back_inserter(found));
    if (found.empty()) return std::numeric_limits<double>::infinity();  // no wall with a segment
    near.clear();
    for (const auto& v : found) near.push_back(candidate(v));
    double closest = std::numeric_limits<double>::infinity(), farthest = 0.0;
    for (const auto& c : near) {
      closest = std::min(closest, std::abs(c.signedDistance));
      farthest = std::max(farthest, std::abs(c.signedDistance));
    }
    if (found.size() < k || farthest > closest + kCandidateBand) break;
  }
  // The case's order: walls in file order, segments from each wall's first point.
  std::sort(near.begin(), near.end(), [](const Candidate& a, const Candidate& b) {
    return a.ref.wall != b.ref.wall ? a.ref.wall < b.ref.wall : a.ref.segment < b.ref.segment;
  });
  double best = std::numeric_limits<double>::infinity(), chosen = best;
  for (std::size_t i = 0; i < near.size();) {
    // This wall's nearest segment, as its polyline scan picks it.
    double wallBest = std::numeric_limits<double>::infinity(), wallChosen = wallBest;
    const std::uint32_t wall = near[i].ref.wall;
    for (; i < near.size() && near[i].ref.wall == wall; ++i)
      if (std::abs(near[i].signedDistance) < wallBest - kSegmentTie) {
        wallBest = std::abs(near[i].signedDistance);
        wallChosen = near[i].signedDistance;
      }
    if (wallBest < best) {
      best = wallBest;
      chosen = wallChosen;
    }
  }
  return chosen;
}

}  // namespace wcmps
