// Transient water depth at a station (dam-break gauges): the same top-down
// surface search as the surface lines, once per output time, minus the bed
// elevation. A dry column is depth 0 (the wave has not arrived), a column with
// water at its top has no depth to report.
#include "crossing.hpp"
#include "line_task.hpp"
#include "task_support.hpp"

namespace mpsvof {

namespace {

class GaugeTask final : public LineTask {
 public:
  GaugeTask(const GaugeLine& line, const TaskContext& ctx)
      : line_(line), ctx_(ctx), heights_(columnHeights(line.yBottom, line.yTop, ctx.searchStep)) {
    for (double h : heights_) pts_.push_back({line.x, h});
  }

  const std::vector<Point2>& points() const override { return pts_; }
  SampleRequest request() const override { return {}; }

  void add(MethodIndex m, const Method& method, double time, const PointFields& f) override {
    bool any = false;
    for (char in : f.inside) any = any || in;
    if (!any) outsideDomain(ctx_, line_.name, pts_.front(), method);
    const auto c = topmostCrossing(heights_, f.fraction, kWater);
    const double depth = c.state == ColumnCrossing::State::Surface ? c.height - line_.bed
                         : c.state == ColumnCrossing::State::Dry   ? 0.0
                                                                   : kNaN;
    series_[m].emplace_back(time, depth);
    used_[m] = true;
  }

  std::vector<LineResult> finish(const std::vector<double>& times) const override {
    LineResult r = newResult(line_.name, "gauge", "depth", "water depth", "m", "t", "s");
    r.coord = times;
    r.x.assign(times.size(), line_.x);
    r.y.assign(times.size(), kNaN);
    for (int m = 0; m < 2; ++m)
      if (used_[m]) r.method[m] = alignSeries(series_[m], times);
    attachReference(r, line_.references);
    return {r};
  }

 private:
  GaugeLine line_;
  TaskContext ctx_;
  std::vector<double> heights_;
  std::vector<Point2> pts_;
  Series series_[2];
  bool used_[2] = {false, false};
};

}  // namespace

std::unique_ptr<LineTask> makeGaugeTask(const GaugeLine& line, const TaskContext& ctx) {
  return std::make_unique<GaugeTask>(line, ctx);
}

}  // namespace mpsvof
