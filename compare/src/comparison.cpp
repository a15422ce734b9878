#include "comparison.hpp"

#include "error.hpp"
#include "lines_config.hpp"
#include "mps_run.hpp"
#include "outputs.hpp"
#include "vof_case.hpp"

#include <memory>

namespace mpsvof {

namespace {

std::vector<std::unique_ptr<LineTask>> makeTasks(const LinesConfig& cfg, const TaskContext& ctx) {
  std::vector<std::unique_ptr<LineTask>> tasks;
  for (const auto& l : cfg.profiles) tasks.push_back(makeProfileTask(l, ctx));
  for (const auto& l : cfg.bedPressures) tasks.push_back(makeBedPressureTask(l, ctx));
  for (const auto& l : cfg.surfaces) tasks.push_back(makeSurfaceTask(l, ctx));
  for (const auto& l : cfg.gauges) tasks.push_back(makeGaugeTask(l, ctx));
  for (const auto& l : cfg.fronts) tasks.push_back(makeFrontTask(l, ctx));
  return tasks;
}

// Each output time is loaded once and every line sampled from it.
void sampleAll(MethodIndex m, Method& method, std::vector<std::unique_ptr<LineTask>>& tasks) {
  for (std::size_t i = 0; i < method.times().size(); ++i) {
    method.load(i);
    for (auto& task : tasks) task->add(m, method, method.times()[i], method.sample(task->points(), task->request()));
  }
}

}  // namespace

ComparisonReport runComparison(const ComparisonOptions& o) {
  const LinesConfig cfg = readLinesConfig(o.lines);
  if (!o.mps && !o.vof) throw InputError(o.lines, "nothing to compare: give --mps RUN and/or --vof CASE");
  const auto start = o.start ? o.start : cfg.windowStart;
  const auto end = o.end ? o.end : cfg.windowEnd;
  if (!start || !end)
    throw InputError(cfg.file, "no time window: give --start and --end (or --time), or [window] start/end");
  if (*start > *end) throw InputError(cfg.file, "the time window starts after it ends");
  const double re = o.kernelRadius.value_or(cfg.kernelRadius);
  if (!(re > 1.0)) throw InputError(cfg.file, "kernel radius must exceed 1 spacing");

  RunSummary summary;
  summary.scene = cfg.scene;
  summary.linesFile = cfg.file;
  summary.start = *start;
  summary.end = *end;
  summary.reOverSpacing = re;

  std::optional<double> spacing = o.spacing ? o.spacing : cfg.spacing;
  summary.spacingSource = o.spacing ? "command line" : cfg.spacing ? "lines file" : "";
  std::unique_ptr<MpsRun> mps;
  std::unique_ptr<VofCase> vof;
  if (o.mps) {
    mps = std::make_unique<MpsRun>(*o.mps, *start, *end, cfg.needsVelocity(), cfg.needsPressure(), spacing, re);
    if (!spacing) summary.spacingSource = "median nearest-neighbour distance of water particles";
    spacing = mps->spacing();
    summary.n0 = mps->n0();
  }
  if (o.vof) vof = std::make_unique<VofCase>(*o.vof, *start, *end, cfg.needsVelocity(), cfg.needsPressure());
  summary.spacing = spacing;

  TaskContext ctx;
  ctx.linesFile = cfg.file;
  ctx.spacing = spacing.value_or(0.0);
  // A spacing/8 step resolves the kernel fraction's rise through 0.5 (about one
  // spacing wide) with linear interpolation to well under 0.01 Δl.
  ctx.searchStep = cfg.searchStep ? *cfg.searchStep : spacing ? *spacing / 8.0 : 0.0;
  auto tasks = makeTasks(cfg, ctx);

  if (mps) sampleAll(kMps, *mps, tasks);
  if (vof) sampleAll(kVof, *vof, tasks);

  const std::vector<double>& seriesTimes = mps ? mps->times() : vof->times();
  std::vector<LineResult> results;
  for (const auto& t : tasks)
    for (auto& r : t->finish(seriesTimes)) results.push_back(std::move(r));

  if (mps) summary.mps = {true, mps->source(), mps->times()};
  if (vof) summary.vof = {true, vof->source(), vof->times()};
  writeOutputs(o.out, summary, results);

  ComparisonReport report;
  report.results = results.size();
  report.mpsTimes = mps ? mps->times().size() : 0;
  report.vofTimes = vof ? vof->times().size() : 0;
  report.spacing = spacing;
  return report;
}

}  // namespace mpsvof
