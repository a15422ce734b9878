// Transient surge front (dam break): along a line just above the bed, the
// farthest point where the water fraction falls through 0.5, once per output
// time. No water on the line, or water at its far end, gives no value.
#include "crossing.hpp"
#include "line_task.hpp"
#include "task_support.hpp"

namespace mpsvof {

namespace {

class FrontTask final : public LineTask {
 public:
  FrontTask(const FrontLine& line, const TaskContext& ctx)
      : line_(line), ctx_(ctx), pts_(evenlySpaced(line.start, line.end, line.points)) {
    for (const auto& p : pts_) s_.push_back(distance(line.start, p));
  }

  const std::vector<Point2>& points() const override { return pts_; }
  SampleRequest request() const override { return {}; }

  void add(MethodIndex m, const Method& method, double time, const PointFields& f) override {
    requireSomeInside(ctx_, line_.name, pts_, f, method);
    double s = 0.0;
    double value = kNaN;
    if (lastCrossing(s_, f.fraction, s, kWater)) {
      const double len = s_.back();
      const Point2 p{line_.start.x + s / len * (line_.end.x - line_.start.x),
                     line_.start.y + s / len * (line_.end.y - line_.start.y)};
      value = coordinateOf(line_.coordinate, p, s);
    }
    series_.add(m, time, value);
  }

  std::vector<LineResult> finish(const std::vector<double>& times) const override {
    LineResult r = newResult(line_.name, "front", "position",
                             std::string("front position ") + coordinateName(line_.coordinate), "m", "t", "s");
    series_.fill(r, times, kNaN);
    attachReference(r, line_.references);
    return {r};
  }

 private:
  FrontLine line_;
  TaskContext ctx_;
  std::vector<Point2> pts_;
  std::vector<double> s_;
  TransientSeries series_;
};

}  // namespace

std::unique_ptr<LineTask> makeFrontTask(const FrontLine& line, const TaskContext& ctx) {
  return std::make_unique<FrontTask>(line, ctx);
}

}  // namespace mpsvof
