#include "wcmps/run.hpp"

#include "wcmps/case/scene_builder.hpp"
#include "wcmps/io/atomic_file.hpp"  // OutputError
#include "wcmps/io/checkpoint.hpp"
#include "wcmps/io/probe_writer.hpp"
#include "wcmps/io/progress_line.hpp"
#include "wcmps/io/run_summary.hpp"
#include "wcmps/io/vtk_output.hpp"
#include "wcmps/thread_governor.hpp"

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>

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

std::size_t activeParticles(const Particles& ps) { return ps.size() - ps.count(Kind::Storage); }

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

RunResult runCase(const CaseConfig& c, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = omp_get_max_threads();
  // Without --threads the run chooses between all cores and one as it goes.
  ThreadGovernor governor(threads, options.threads <= 0);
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
  ProgressLine progress(options.progress);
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
      if (auto bad = governor.timed([&] { return solver.step(); })) {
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
  result.threadUse = ThreadUse{governor.chooses(), omp_get_max_threads(), governor.probes(), governor.stepsOnOne(),
                               governor.lastRatio(), governor.checks(), governor.lastIdleCores()};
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
  writeRunSummary(result.outDir, c, solver, result, cpuSeconds() - cpuStart, threads);
  return result;
}

}  // namespace wcmps
