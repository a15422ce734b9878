// One line of the lines file at work: the points it samples at every output time
// of every method, what it keeps from each sample, and the curves it hands back.
// Averaged lines (profile, bed pressure, surface) take the time mean over the
// window; transient lines (gauge, front) keep one value per output time.
#pragma once

#include "lines_config.hpp"
#include "method.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace mpsvof {

enum MethodIndex : int { kMps = 0, kVof = 1 };

// One curve of the outputs: a CSV file, a plot, a set of metrics.
struct LineResult {
  std::string line{}, kind{}, quantity{};        // e.g. "crest", "profile", "speed_norm"
  std::string label{}, unit{};                   // "|u| / max|u|", "-"
  std::string coordinate{}, coordinateUnit{};    // "y", "m"
  std::vector<double> coord{}, x{}, y{};         // one entry per row; x, y NaN where not a fixed point
  std::vector<double> method[2]{};               // MPS, VOF; empty when the method is absent
  std::vector<double> reference{};               // empty when there is none
  std::string referenceLabel{}, referenceFile{};
};

class LineTask {
 public:
  virtual ~LineTask() = default;
  [[nodiscard]] virtual const std::vector<Point2>& points() const = 0;
  [[nodiscard]] virtual SampleRequest request() const = 0;
  // Takes one output time of one method; throws InputError when the line leaves
  // that method's domain.
  virtual void add(MethodIndex m, const Method& method, double time, const PointFields& f) = 0;
  // `seriesTimes` is the time axis of transient lines (the MPS output times if MPS
  // is present, else the VOF ones).
  [[nodiscard]] virtual std::vector<LineResult> finish(const std::vector<double>& seriesTimes) const = 0;
};

struct TaskContext {
  std::filesystem::path linesFile;
  double spacing = 0.0;     // Δl [m]; 0 when unknown (VOF only, none given)
  double searchStep = 0.0;  // [m]; 0 = choose per line
};

[[nodiscard]] std::unique_ptr<LineTask> makeProfileTask(const ProfileLine& line, const TaskContext& ctx);
[[nodiscard]] std::unique_ptr<LineTask> makeBedPressureTask(const BedPressureLine& line, const TaskContext& ctx);
[[nodiscard]] std::unique_ptr<LineTask> makeSurfaceTask(const SurfaceLine& line, const TaskContext& ctx);
[[nodiscard]] std::unique_ptr<LineTask> makeGaugeTask(const GaugeLine& line, const TaskContext& ctx);
[[nodiscard]] std::unique_ptr<LineTask> makeFrontTask(const FrontLine& line, const TaskContext& ctx);

}  // namespace mpsvof
