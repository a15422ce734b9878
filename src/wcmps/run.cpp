#include "wcmps/run.hpp"

#include "wcmps/io/atomic_file.hpp"
#include "wcmps/io/checkpoint.hpp"
#include "wcmps/io/probe_writer.hpp"
#include "wcmps/io/vtk_output.hpp"
#include "wcmps/scene_builder.hpp"

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <toml++/toml.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace wcmps {

namespace fs = std::filesystem;

namespace {
std::atomic<bool> stopRequested{false};

double cpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

const char* statusName(RunStatus s) {
  switch (s) {
    case RunStatus::Ok: return "ok";
    case RunStatus::Unstable: return "unstable";
    case RunStatus::StorageExhausted: return "storage_exhausted";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "unknown";
}

std::size_t activeParticles(const Particles& ps) { return ps.size() - ps.count(Kind::Storage); }

void writeSummary(const fs::path& dir, const CaseConfig& c, const Solver& solver, const RunResult& r, double cpu,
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

class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)) {}
  void update(const Solver& s, double endTime, double wall) {
    if (!enabled_ || wall - last_ < 0.5) return;
    last_ = wall;
    const double rate = static_cast<double>(s.steps()) / wall;
    const double eta = s.time() > 0.0 ? wall * (endTime - s.time()) / s.time() : 0.0;
    std::fprintf(stderr, "\r  t = %.4f / %.4f s  dt = %.3e  %.0f steps/s  ETA %.0f s   ", s.time(), endTime, s.dt(), rate, eta);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  double last_ = -1.0;
};

}  // namespace

void requestStop() noexcept { stopRequested.store(true); }

ExitCode exitCode(RunStatus s) noexcept {
  switch (s) {
    case RunStatus::Ok: return ExitCode::Ok;
    case RunStatus::Unstable: return ExitCode::Unstable;
    case RunStatus::StorageExhausted: return ExitCode::BadInput;  // too small a storage.particles
    case RunStatus::Interrupted: return ExitCode::Interrupted;
  }
  return ExitCode::InternalError;
}

std::string describeResolvedCase(const CaseConfig& c, const Particles& ps) {
  const OperatorConstants k = operatorConstants(c);
  const TimeStep dt = chooseTimeStep(c.timeControl, c.spacing, c.eos.c0, FlowMaxima{ps.largestFluidSpeed(), c.viscosity, 0.0});
  std::ostringstream out;
  out.precision(6);
  out << "case            " << c.name << " (" << c.file.string() << ")\n";
  out << "particles       " << ps.size() << " total:";
  for (Kind kind : {Kind::Fluid, Kind::Wall, Kind::Dummy, Kind::InflowBuffer, Kind::InflowFixed, Kind::Storage})
    if (kind <= Kind::Dummy || ps.count(kind) > 0) out << ' ' << kindName(kind) << ' ' << ps.count(kind);
  out << "\nspacing dl      " << c.spacing << " m\n";
  out << "r_e             " << c.reDensity << " dl = " << k.reDensity << " m (number density, gradient); "
      << c.reLaplacian << " dl = " << k.reLaplacian << " m (Laplacian)\n";
  out << "n0              " << k.density.n0 << " (r_e density), " << k.laplacian.n0 << " (r_e Laplacian)\n";
  out << "lambda          " << k.laplacian.lambda << " m^2 = " << k.laplacian.lambda / (c.spacing * c.spacing) << " dl^2\n";
  out << "dummy layers    " << c.dummyLayers << "\n";
  out << "beta            " << c.pressure.beta << "\n";
  out << "c0              " << c.eos.c0 << " m/s";
  if (c.uMax) out << " (u_max " << *c.uMax << " m/s x ratio " << c.soundSpeedRatio.value_or(10.0) << ")";
  out << "\nEOS stiffness   " << c.eos.stiffness() << " Pa (gamma " << c.eos.gamma << ")\n";
  out << "dt              " << dt.dt << " s, set by the " << boundName(dt.bound) << " bound (Courant "
      << c.timeControl.courant << " on "
      << (c.timeControl.courantSpeed == CourantSpeed::Sound ? "c0" : "c0 + |u|max") << ")\n";
  out << "turbulence      " << (c.sps ? "Smagorinsky SPS, C_s = " + std::to_string(c.smagorinsky) : std::string("none")) << "\n";
  if (c.inlet.type != InletType::None)
    out << "inlet           " << (c.inlet.type == InletType::Buffer ? "buffer zone" : "fixed particles") << " at x = " << c.inlet.x
        << ", " << c.inlet.layers << " layers, "
        << (c.inlet.mode == InletMode::Discharge ? "discharge q = " + std::to_string(c.inlet.discharge) + " m^2/s, depth free"
                                                  : "depth " + std::to_string(c.inlet.depth) + " m, velocity " + std::to_string(c.inlet.velocity) + " m/s")
        << "\n";
  if (c.outlet.type != OutletType::None)
    out << "outlet          " << (c.outlet.type == OutletType::Free ? "free outflow past x = " : "depth-controlled wall at x = ") << c.outlet.x
        << "\n";
  out << "end time        " << c.endTime << " s, output every " << c.outputInterval << " s, probes every "
      << c.probeInterval << " s\n";
  return out.str();
}

RunResult runCase(const CaseConfig& c, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = omp_get_max_threads();
  RunResult result;
  result.outDir = !options.outDir.empty() ? options.outDir : !options.restartFrom.empty() ? options.restartFrom : fs::path("runs") / c.name;

  // A restart reads its checkpoint before anything is written.
  std::optional<Checkpoint> restart;
  const std::uint64_t hash = caseHash(c);
  if (!options.restartFrom.empty()) {
    auto [file, checkpoint] = newestCheckpoint(options.restartFrom);
    if (checkpoint.caseHash != hash)
      throw CheckpointError(file.string() + ": the checkpoint belongs to another case (or another version of this one): refused");
    restart = std::move(checkpoint);
  }
  std::error_code ec;
  fs::create_directories(result.outDir, ec);
  if (ec || !fs::is_directory(result.outDir)) throw OutputError(result.outDir.string() + ": cannot create the output directory: " + ec.message());
  if (access(result.outDir.c_str(), W_OK) != 0) throw OutputError(result.outDir.string() + ": the output directory is not writable");

  const double checkpointEvery = options.checkpointInterval.value_or(c.checkpointInterval);
  Solver solver(c, buildParticles(c));
  ParticleSeriesWriter series(result.outDir);
  OutputSchedule schedule{c.outputInterval, c.probeInterval, checkpointEvery, {}};
  if (restart) {
    solver.restoreState(std::move(restart->solver));
    schedule = restart->schedule;
    series.resume(schedule.series);
  }
  ProbeWriter probes(result.outDir / "probes.csv", c.probes, c.gauges, c.spacing, restart ? solver.time() : -1.0);
  Progress progress(options.progress);
  const double cpuStart = cpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  auto checkpoint = [&] {
    schedule.series = series.entries();
    writeCheckpoint(result.outDir, Checkpoint{hash, solver.saveState(), schedule});
    pruneCheckpoints(result.outDir, 2);
  };

  if (!restart) {
    series.write(solver.particles(), 0.0);
    probes.write(0.0, solver.particles(), solver.grid(), solver.constants().reDensity);
  }
  const double eps = 1e-12 * c.endTime;
  while (solver.time() < c.endTime - eps) {
    if (stopRequested.load()) {
      result.status = RunStatus::Interrupted;
      break;
    }
    try {
      if (auto bad = solver.step()) {
        result.status = RunStatus::Unstable;
        result.instability = bad;
        break;
      }
    } catch (const StorageExhausted& e) {
      // The pool's size is input: the message points at the key (or its table) that set it.
      result.status = RunStatus::StorageExhausted;
      result.failure = c.storageSource + std::to_string(c.storageParticles) + " particles are too few: at step " +
                       std::to_string(solver.steps() + 1) + " " + e.what();
      break;
    }
    if (solver.time() >= schedule.nextProbe - eps) {
      probes.write(solver.time(), solver.particles(), solver.grid(), solver.constants().reDensity);
      while (schedule.nextProbe <= solver.time() + eps) schedule.nextProbe += c.probeInterval;
    }
    if (solver.time() >= schedule.nextOutput - eps || solver.time() >= c.endTime - eps) {
      series.write(solver.particles(), solver.time());
      probes.flush();
      while (schedule.nextOutput <= solver.time() + eps) schedule.nextOutput += c.outputInterval;
    }
    if (checkpointEvery > 0.0 && solver.time() >= schedule.nextCheckpoint - eps && solver.time() < c.endTime - eps) {
      while (schedule.nextCheckpoint <= solver.time() + eps) schedule.nextCheckpoint += checkpointEvery;
      probes.flush();
      checkpoint();
    }
    progress.update(solver, c.endTime, wall());
  }
  progress.finish();
  result.wallSeconds = wall();
  result.steps = solver.steps();
  result.endTime = solver.time();
  probes.flush();
  if (result.status == RunStatus::Unstable) {
    writeParticlesVtp(result.outDir / "last_good_state.vtp", solver.lastGoodState(), solver.lastGoodTime());
  } else if (result.status == RunStatus::Interrupted || result.status == RunStatus::StorageExhausted) {
    series.write(solver.particles(), solver.time());
  }
  // The state at the end (or at the interruption) is a checkpoint too, so a run can
  // be extended with --restart and a longer --end-time.
  if (result.status == RunStatus::Interrupted || (result.status == RunStatus::Ok && checkpointEvery > 0.0)) checkpoint();
  result.particleStepsPerSecond =
      result.wallSeconds > 0.0 ? static_cast<double>(activeParticles(solver.particles())) * result.steps / result.wallSeconds : 0.0;
  writeSummary(result.outDir, c, solver, result, cpuSeconds() - cpuStart, threads);
  return result;
}

}  // namespace wcmps
