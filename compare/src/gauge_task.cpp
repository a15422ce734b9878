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
    requireSomeInside(ctx_, line_.name, pts_, f, method);
    const auto c = topmostCrossing(heights_, f.fraction, kWater);
    const double depth = c.state == ColumnCrossing::State::Surface ? c.height - line_.bed
                         : c.state == ColumnCrossing::State::Dry   ? 0.0
                                                                   : kNaN;
    series_.add(m, time, depth);
  }

  std::vector<LineResult> finish(const std::vector<double>& times) const override {
    LineResult r = newResult(line_.name, "gauge", "depth", "water depth", "m", "t", "s");
    series_.fill(r, times, line_.x);
    attachReference(r, line_.references);
    return {r};
  }

 private:
  GaugeLine line_;
  TaskContext ctx_;
  std::vector<double> heights_;
  std::vector<Point2> pts_;
  TransientSeries series_;
};

}  // namespace

std::unique_ptr<LineTask> makeGaugeTask(const GaugeLine& line, const TaskContext& ctx) {
  return std::make_unique<GaugeTask>(line, ctx);
}

}  // namespace mpsvof
