// Velocity profile on a straight line (the crest station): time means of u, v
// and |u| at points in water, and |u| / max|u| of the mean profile, which is how
// the paper's Fig. 11 shows it (each method normalised by its own maximum).
#include "line_task.hpp"
#include "task_support.hpp"

#include <algorithm>
#include <array>

namespace mpsvof {

namespace {

class ProfileTask final : public LineTask {
 public:
  ProfileTask(const ProfileLine& line, const TaskContext& ctx)
      : line_(line), ctx_(ctx), pts_(evenlySpaced(line.start, line.end, line.points)) {}

  const std::vector<Point2>& points() const override { return pts_; }
  SampleRequest request() const override { return {.velocity = true}; }

  void add(MethodIndex m, const Method& method, double, const PointFields& f) override {
    requireAllInside(ctx_, line_.name, pts_, f, method);
    auto& acc = acc_[m];
    if (!acc[0].used()) acc.fill(TimeMean(pts_.size()));
    for (std::size_t i = 0; i < pts_.size(); ++i) {
      if (f.fraction[i] < kWater || !std::isfinite(f.u[i])) continue;
      acc[0].add(i, f.u[i]);
      acc[1].add(i, f.v[i]);
      acc[2].add(i, std::hypot(f.u[i], f.v[i]));
    }
    for (auto& a : acc) a.endTime();
  }

  std::vector<LineResult> finish(const std::vector<double>&) const override {
    static const char* const quantity[] = {"u", "v", "speed", "speed_norm"};
    static const char* const label[] = {"u", "v", "|u|", "|u| / max|u|"};
    std::vector<LineResult> out(4);
    for (std::size_t q = 0; q < 4; ++q) {
      LineResult& r = out[q];
      r = newResult(line_.name, "profile", quantity[q], label[q], q == 3 ? "-" : "m/s",
                    coordinateName(line_.coordinate), "m");
      for (const auto& p : pts_) {
        r.coord.push_back(coordinateOf(line_.coordinate, p, distance(line_.start, p)));
        r.x.push_back(p.x);
        r.y.push_back(p.y);
      }
      for (int m = 0; m < 2; ++m) {
        if (!acc_[m][0].used()) continue;
        r.method[m] = acc_[m][q == 3 ? 2 : q].means();
        if (q == 3) normalise(r.method[m]);
      }
      attachReference(r, line_.references);
    }
    return out;
  }

 private:
  static void normalise(std::vector<double>& v) {
    double peak = 0.0;
    for (double x : v)
      if (std::isfinite(x)) peak = std::max(peak, x);
    for (double& x : v) x = peak > 0.0 ? x / peak : kNaN;
  }

  ProfileLine line_;
  TaskContext ctx_;
  std::vector<Point2> pts_;
  std::array<TimeMean, 3> acc_[2];  // per method: u, v, |u|
};

}  // namespace

std::unique_ptr<LineTask> makeProfileTask(const ProfileLine& line, const TaskContext& ctx) {
  return std::make_unique<ProfileTask>(line, ctx);
}

}  // namespace mpsvof
