// Free-surface elevation along the channel: at each station a vertical column is
// searched from the top down for the first point where the water fraction
// reaches 0.5 (VOF alpha.water, MPS kernel fraction), and the elevation is
// averaged over the window.
#include "crossing.hpp"
#include "line_task.hpp"
#include "task_support.hpp"

namespace mpsvof {

namespace {

class SurfaceTask final : public LineTask {
 public:
  SurfaceTask(const SurfaceLine& line, const TaskContext& ctx)
      : line_(line), ctx_(ctx), heights_(columnHeights(line.yBottom, line.yTop, ctx.searchStep)) {
    for (std::size_t k = 0; k < line.stations; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(line.stations - 1);
      stations_.push_back(line.x0 + t * (line.x1 - line.x0));
      for (double h : heights_) pts_.push_back({stations_.back(), h});
    }
  }

  const std::vector<Point2>& points() const override { return pts_; }
  SampleRequest request() const override { return {}; }

  void add(MethodIndex m, const Method& method, double, const PointFields& f) override {
    if (!acc_[m].used()) acc_[m] = TimeMean(stations_.size());
    const std::size_t n = heights_.size();
    for (std::size_t k = 0; k < stations_.size(); ++k) {
      // A column may run through the solid below the bed or above the domain;
      // only a column entirely outside is an error.
      bool any = false;
      for (std::size_t i = 0; i < n; ++i) any = any || f.inside[k * n + i];
      if (!any) outsideDomain(ctx_, line_.name, pts_[k * n], method);
      const auto c = topmostCrossing(heights_, std::span(f.fraction).subspan(k * n, n), kWater);
      if (c.state == ColumnCrossing::State::Surface) acc_[m].add(k, c.height);
    }
    acc_[m].endTime();
  }

  std::vector<LineResult> finish(const std::vector<double>&) const override {
    LineResult r = newResult(line_.name, "surface", "elevation", "free-surface elevation", "m", "x", "m");
    r.coord = stations_;
    r.x = stations_;
    r.y.assign(stations_.size(), kNaN);
    for (int m = 0; m < 2; ++m)
      if (acc_[m].used()) r.method[m] = acc_[m].means();
    attachReference(r, line_.references);
    return {r};
  }

 private:
  SurfaceLine line_;
  TaskContext ctx_;
  std::vector<double> heights_;   // one column, top down
  std::vector<double> stations_;
  std::vector<Point2> pts_;       // all columns, station after station
  TimeMean acc_[2];
};

}  // namespace

std::unique_ptr<LineTask> makeSurfaceTask(const SurfaceLine& line, const TaskContext& ctx) {
  return std::make_unique<SurfaceTask>(line, ctx);
}

}  // namespace mpsvof
