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
  Index::Value nearest;
  if (index_->tree.query(bgi::nearest(Index::Point(p.x(), p.y()), 1), &nearest) == 0)
    return std::numeric_limits<double>::infinity();  // no wall with a segment
  const WallSpec& wall = walls_[nearest.second.wall];
  const double d = geometry::signedDistanceToSegment(wall.points, nearest.second.segment, p);
  return wall.fluidOnLeft ? d : -d;
}

}  // namespace wcmps
