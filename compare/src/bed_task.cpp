// Bed pressure: the bed polyline moved `offset` spacings into the fluid along its
// normal (so that MPS samples sit among fluid particles, not on the wall row),
// time mean of p at each point.
#include "error.hpp"
#include "line_task.hpp"
#include "task_support.hpp"

namespace mpsvof {

namespace {

class BedPressureTask final : public LineTask {
 public:
  BedPressureTask(const BedPressureLine& line, const TaskContext& ctx) : line_(line), ctx_(ctx) {
    if (line.offsetSpacings > 0.0 && !(ctx.spacing > 0.0))
      throw InputError(ctx.linesFile, "line '" + line.name +
                                          "': the bed offset is in particle spacings, but the spacing is unknown "
                                          "(no MPS run to infer it from): give --spacing or spacing = ...");
    build();
  }

  const std::vector<Point2>& points() const override { return pts_; }
  SampleRequest request() const override { return {.pressure = true, .pressureWithWall = line_.includeWall}; }

  void add(MethodIndex m, const Method& method, double, const PointFields& f) override {
    requireAllInside(ctx_, line_.name, pts_, f, method);
    if (!acc_[m].used()) acc_[m] = TimeMean(pts_.size());
    for (std::size_t i = 0; i < pts_.size(); ++i)
      if (f.fraction[i] >= kWater && std::isfinite(f.p[i])) acc_[m].add(i, f.p[i]);
    acc_[m].endTime();
  }

  std::vector<LineResult> finish(const std::vector<double>&) const override {
    LineResult r = newResult(line_.name, "bed_pressure", "p", "p", "Pa", coordinateName(line_.coordinate), "m");
    r.coord = coord_;
    for (const auto& p : pts_) {
      r.x.push_back(p.x);
      r.y.push_back(p.y);
    }
    for (int m = 0; m < 2; ++m)
      if (acc_[m].used()) r.method[m] = acc_[m].means();
    attachReference(r, line_.references);
    return {r};
  }

 private:
  void build() {
    // Repeated points (segment joins in a generated polyline) have no tangent.
    std::vector<Point2> bed;
    for (const auto& p : line_.bed)
      if (bed.empty() || distance(bed.back(), p) > 1e-12) bed.push_back(p);
    if (bed.size() < 2) throw InputError(line_.bedSource, "line '" + line_.name + "': the bed needs two distinct points");
    const double offset = line_.offsetSpacings * ctx_.spacing;
    double s = 0.0;
    for (std::size_t i = 0; i < bed.size(); ++i) {
      if (i > 0) s += distance(bed[i - 1], bed[i]);
      if (line_.xRange && (bed[i].x < line_.xRange->first || bed[i].x > line_.xRange->second)) continue;
      // Vertex normal from the chord of the neighbours: smooth on a curved bed.
      const Point2& a = bed[i == 0 ? 0 : i - 1];
      const Point2& b = bed[i + 1 == bed.size() ? i : i + 1];
      const double len = distance(a, b);
      double nx = -(b.y - a.y) / len, ny = (b.x - a.x) / len;  // left of the walking direction
      if (!line_.fluidOnLeft) nx = -nx, ny = -ny;
      pts_.push_back({bed[i].x + offset * nx, bed[i].y + offset * ny});
      coord_.push_back(line_.coordinate == Coordinate::S ? s : bed[i].x);
    }
    if (pts_.empty()) throw InputError(ctx_.linesFile, "line '" + line_.name + "': no bed point inside x_range");
  }

  BedPressureLine line_;
  TaskContext ctx_;
  std::vector<Point2> pts_;
  std::vector<double> coord_;  // x or arc length of the bed point (not of the offset point)
  TimeMean acc_[2];
};

}  // namespace

std::unique_ptr<LineTask> makeBedPressureTask(const BedPressureLine& line, const TaskContext& ctx) {
  return std::make_unique<BedPressureTask>(line, ctx);
}

}  // namespace mpsvof
