#include "wcmps/io/run_summary.hpp"

#include "wcmps/io/atomic_file.hpp"

#include <toml++/toml.h>

#include <fstream>

namespace wcmps {

namespace fs = std::filesystem;

namespace {
const char* statusName(RunStatus s) {
  switch (s) {
    case RunStatus::Ok: return "ok";
    case RunStatus::Unstable: return "unstable";
    case RunStatus::StorageExhausted: return "storage_exhausted";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "unknown";
}

}  // namespace

void writeRunSummary(const fs::path& dir, const CaseConfig& c, const Solver& solver, const RunResult& r, double cpu,
                     int threads) {
  const Particles& ps = solver.particles();
  toml::table counts;
  for (Kind k : {Kind::Fluid, Kind::Wall, Kind::Dummy, Kind::InflowBuffer, Kind::InflowFixed, Kind::Storage})
    counts.insert(kindName(k), static_cast<std::int64_t>(ps.count(k)));
  counts.insert("total", static_cast<std::int64_t>(ps.size()));
  toml::table phases;
  for (std::size_t i = 0; i < kPhaseNames.size(); ++i) phases.insert(kPhaseNames[i], solver.phaseSeconds(static_cast<Phase>(i)));
  const double fluidSteps = static_cast<double>(ps.count(Kind::Fluid)) * static_cast<double>(r.steps);
  toml::table summary{
      {"case", c.name},
      {"case_file", fs::absolute(c.file).string()},
      {"status", statusName(r.status)},
      {"particles", counts},
      {"spacing", c.spacing},
      {"steps", static_cast<std::int64_t>(r.steps)},
      {"end_time", r.endTime},
      {"wall_s", r.wallSeconds},
      {"cpu_s", cpu},
      {"threads", threads},
      {"particle_steps_per_s", r.particleStepsPerSecond},
      {"fluid_particle_steps_per_s", r.wallSeconds > 0.0 ? fluidSteps / r.wallSeconds : 0.0},
      {"max_density_error", solver.runMaxDensityError()},
      {"final_density_error", solver.maxDensityError()},
      {"c0", c.eos.c0},
      {"dt_last", solver.dt()},
      {"dt_bound_last", std::string(boundName(solver.dtBound()))},
      {"phase_seconds", phases},
      {"neighbour_list_builds", static_cast<std::int64_t>(solver.listBuilds())},
      {"neighbour_list_misses", static_cast<std::int64_t>(solver.listMarginMisses())},
  };
  const OpenBoundaries& open = solver.boundaries();
  if (open.active()) {
    const double t1 = r.endTime, t0 = 0.75 * r.endTime;  // the last quarter of the run
    summary.insert("inflow_particles", static_cast<std::int64_t>(open.inflowParticles()));
    summary.insert("outflow_particles", static_cast<std::int64_t>(open.outflowParticles()));
    summary.insert("q_in", open.dischargeIn(t0, t1));
    summary.insert("q_out", open.dischargeOut(t0, t1));
    summary.insert("storage_min", static_cast<std::int64_t>(open.storageMin()));
    if (const Inflow* in = open.inflow()) summary.insert("inlet_depth", in->depth());
  }
  if (r.threadUse.chosen) {
    const ThreadUse& t = r.threadUse;
    summary.insert("thread_choice", toml::table{{"last", t.last},
                                                {"probes", static_cast<std::int64_t>(t.probes)},
                                                {"steps_on_one", static_cast<std::int64_t>(t.stepsOnOne)},
                                                {"last_ratio", t.lastRatio},
                                                {"checks", static_cast<std::int64_t>(t.checks)},
                                                {"idle_cores", t.idleCores}});
  }
  if (!r.failure.empty()) summary.insert("failure", r.failure);
  if (r.instability) {
    const Instability& bad = *r.instability;
    summary.insert("instability", toml::table{{"step", static_cast<std::int64_t>(bad.step)},
                                              {"time", bad.time},
                                              {"particle", static_cast<std::int64_t>(bad.particle)},
                                              {"x", bad.position.x()},
                                              {"y", bad.position.y()},
                                              {"reason", bad.reason},
                                              {"last_good_time", solver.lastGoodTime()}});
  }
  writeAtomically(dir / "summary.json", [&](const fs::path& temporary) {
    std::ofstream out(temporary);
    out << toml::json_formatter{summary} << '\n';
    out.flush();
    if (!out) throw OutputError((dir / "summary.json").string() + ": cannot write (disk full?)");
  });
}

}  // namespace wcmps
