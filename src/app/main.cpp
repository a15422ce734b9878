// The `wcmps` driver: run, check (and, with the scenes, geometry) a case file.
// Exit codes: wcmps/exit_code.hpp (a storage pool found too small during the run is
// bad input too, its output so far kept).
#include "wcmps/case/case_loader.hpp"
#include "wcmps/case/resolved_case.hpp"
#include "wcmps/case/scene_bed.hpp"
#include "wcmps/case/scene_builder.hpp"
#include "wcmps/geometry/block_mesh_dict.hpp"
#include "wcmps/io/atomic_file.hpp"
#include "wcmps/io/checkpoint.hpp"
#include "wcmps/run.hpp"
#include "wcmps/solver.hpp"
#include "wcmps/thread_governor.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <array>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace po = boost::program_options;

namespace {

constexpr int kBadInput = wcmps::code(wcmps::ExitCode::BadInput);

const char* kUsage =
    "usage: wcmps <command> [options]\n"
    "\n"
    "commands:\n"
    "  run CASE.toml     run a case (wcmps run --help for options)\n"
    "  check CASE.toml   validate a case and print the resolved run\n"
    "  bench CASE.toml   time a number of steps without output (particle-steps/s, phases)\n"
    "  geometry CASE.toml --blockmesh | --csv\n"
    "                    print the scene's system/blockMeshDict, or its bed curve as x,y CSV\n"
    "\n"
    "Case files are documented key by key in mpsCases/README.md.\n";

void onSignal(int) { wcmps::requestStop(); }

struct CaseArguments {
  std::string file;
  std::vector<std::string> overrides;
};

po::options_description caseOptions(CaseArguments& a) {
  po::options_description o("case options");
  o.add_options()("set", po::value(&a.overrides)->composing(),
                  "override a case key, KEY=VALUE with VALUE in TOML syntax (e.g. --set particles.spacing=0.01); repeatable");
  return o;
}

// Parses the options after the command; returns false after printing help.
bool parse(const std::vector<std::string>& args, po::options_description& visible, CaseArguments& a,
           const char* command) {
  po::options_description all;
  all.add(visible).add_options()("case", po::value(&a.file));
  all.add_options()("help,h", "show this help");
  po::positional_options_description positional;
  positional.add("case", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << "usage: wcmps " << command << " CASE.toml [options]\n\n" << visible << "  -h [ --help ]          show this help\n";
    return false;
  }
  if (a.file.empty()) throw po::error(std::string("wcmps ") + command + ": missing the case file (CASE.toml)");
  return true;
}

int commandCheck(const std::vector<std::string>& args) {
  CaseArguments a;
  po::options_description visible = caseOptions(a);
  visible.add_options()("json", "print the resolved case as one JSON object");
  const bool json = std::find(args.begin(), args.end(), "--json") != args.end();
  if (!parse(args, visible, a, "check")) return 0;
  const wcmps::CaseConfig config = wcmps::loadCase(a.file, a.overrides);
  const wcmps::Particles ps = wcmps::buildParticles(config);
  std::cout << (json ? wcmps::describeResolvedCaseJson(config, ps) : wcmps::describeResolvedCase(config, ps));
  return 0;
}

int commandRun(const std::vector<std::string>& args) {
  CaseArguments a;
  std::string outDir;
  int threads = 0;
  double endTime = 0.0;
  double checkpointInterval = -1.0;
  std::string restartDir;
  po::options_description visible = caseOptions(a);
  visible.add_options()("out", po::value(&outDir), "output directory (default runs/<case name>, or the --restart directory)")(
      "restart", po::value(&restartDir), "continue from the newest complete checkpoint in DIR")(
      "checkpoint-interval", po::value(&checkpointInterval), "simulated seconds between checkpoints (overrides time.checkpoint_interval)")(
      "threads", po::value(&threads), "OpenMP threads (default: all cores)")(
      "end-time", po::value(&endTime), "override time.end_time (s)");
  if (!parse(args, visible, a, "run")) return 0;
  if (threads < 0) throw po::error("--threads must be positive");
  if (endTime != 0.0) a.overrides.push_back("time.end_time=" + std::to_string(endTime));
  const wcmps::CaseConfig config = wcmps::loadCase(a.file, a.overrides);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::signal(SIGXFSZ, SIG_IGN);  // past a file-size limit a write fails (EFBIG) and is reported
  wcmps::RunOptions options{outDir, threads, true, restartDir, std::nullopt};
  if (checkpointInterval >= 0.0) options.checkpointInterval = checkpointInterval;
  const wcmps::RunResult r = wcmps::runCase(config, options);
  if (r.instability) {
    const auto& bad = *r.instability;
    std::cerr << "wcmps: run unstable at step " << bad.step << ", t = " << bad.time << " s: particle " << bad.particle
              << " at (" << bad.position.x() << ", " << bad.position.y() << "): " << bad.reason
              << "\nwcmps: last good state written to " << (r.outDir / "last_good_state.vtp").string() << '\n';
  }
  if (!r.failure.empty()) std::cerr << "wcmps: run stopped at t = " << r.endTime << " s: " << r.failure << '\n';
  std::cout << "wcmps: " << config.name << ": " << r.steps << " steps to t = " << r.endTime << " s in " << r.wallSeconds
            << " s (" << r.particleStepsPerSecond << " particle-steps/s); output in " << r.outDir.string() << '\n';
  return wcmps::code(wcmps::exitCode(r.status));
}

// The scene's bed for the other consumers: the blockMeshDict of the VOF case, or the
// bed curve as CSV (the same points the MPS wall particles are laid on).
int commandGeometry(const std::vector<std::string>& args) {
  CaseArguments a;
  double cellSize = 0.0;
  po::options_description visible = caseOptions(a);
  visible.add_options()("blockmesh", "print system/blockMeshDict for interFoam (one cell thick, patches inlet, outlet, bed, atmosphere, frontAndBack)")(
      "csv", "print the bed curve as x,y (m)")("cell-size", po::value(&cellSize), "override mesh.cell_size (m)");
  std::vector<std::string> flags;
  for (const auto& arg : args) flags.push_back(arg);
  const bool blockMesh = std::find(flags.begin(), flags.end(), "--blockmesh") != flags.end();
  const bool csv = std::find(flags.begin(), flags.end(), "--csv") != flags.end();
  if (!parse(args, visible, a, "geometry")) return 0;
  if (blockMesh == csv) throw po::error("wcmps geometry: give exactly one of --blockmesh and --csv");
  const wcmps::CaseConfig config = wcmps::loadCase(a.file, a.overrides);
  if (!config.bed) throw wcmps::CaseError(a.file + ": key 'bed': the case has no [bed] to describe");
  if (csv) {
    const auto line = config.bed->bedPolyline(0.25 * config.spacing);
    std::printf("x,y\n");
    for (const auto& p : line.points) std::printf("%.9f,%.9f\n", p.x(), p.y());
    return 0;
  }
  if (!config.mesh) throw wcmps::CaseError(a.file + ": key 'mesh': --blockmesh needs a [mesh] table (cell_size, top)");
  if (cellSize < 0.0) throw po::error("--cell-size must be positive");
  wcmps::geometry::writeBlockMeshDict(
      std::cout, wcmps::meshSpecOf(*config.bed, *config.mesh, cellSize));
  return 0;
}

// Steps the case without writing anything and prints one line of figures.
int commandBench(const std::vector<std::string>& args) {
  CaseArguments a;
  long steps = 200;
  int threads = 0;
  po::options_description visible = caseOptions(a);
  visible.add_options()("steps", po::value(&steps), "time steps to measure (default 200)")(
      "threads", po::value(&threads), "OpenMP threads (default: all cores)");
  if (!parse(args, visible, a, "bench")) return 0;
  if (steps <= 0 || threads < 0) throw po::error("--steps and --threads must be positive");
  const wcmps::CaseConfig config = wcmps::loadCase(a.file, a.overrides);
  if (threads > 0) omp_set_num_threads(threads);
  // Without --threads, as a run without it: the count chosen as it goes.
  const int most = omp_get_max_threads();
  wcmps::ThreadGovernor governor(most, threads == 0);
  wcmps::Solver solver(config, wcmps::buildParticles(config));
  for (int warm = 0; warm < 5; ++warm) solver.step();  // first touches, caches
  std::array<double, static_cast<std::size_t>(wcmps::Phase::Count)> before{};
  for (std::size_t p = 0; p < before.size(); ++p) before[p] = solver.phaseSeconds(static_cast<wcmps::Phase>(p));
  double listEntries = 0.0;  // summed over the measured steps
  const long buildsBefore = solver.listBuilds();
  const double start = omp_get_wtime();
  for (long s = 0; s < steps; ++s) {
    if (auto bad = governor.timed([&] { return solver.step(); })) {
      std::cerr << "wcmps bench: unstable at step " << bad->step << ": " << bad->reason << '\n';
      return wcmps::code(wcmps::ExitCode::Unstable);
    }
    listEntries += static_cast<double>(solver.neighbourList().entries());
  }
  const double wall = omp_get_wtime() - start;
  // Each list is swept four times a step (SPS gradient, viscous term, number
  // density, pressure gradient); the SPS sweep only with turbulence on.
  const double sweeps = config.sps ? 4.0 : 3.0;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double peakBytes = static_cast<double>(usage.ru_maxrss) * 1024.0;
  const auto& ps = solver.particles();
  const std::size_t particles = ps.size() - ps.count(wcmps::Kind::Storage);
  std::cout << "particles=" << particles << " fluid=" << ps.count(wcmps::Kind::Fluid) << " threads=" << most
            << " steps=" << steps << " wall_s=" << wall
            << " particle_steps_per_s=" << static_cast<double>(particles) * steps / wall
            << " fluid_particle_steps_per_s=" << static_cast<double>(ps.count(wcmps::Kind::Fluid)) * steps / wall
            << " neighbours_per_particle=" << listEntries / steps / static_cast<double>(particles)
            << " steps_per_list_build=" << static_cast<double>(steps) / static_cast<double>(std::max(1L, solver.listBuilds() - buildsBefore))
            << " neighbour_visits_per_s=" << sweeps * listEntries / wall
            << " bytes_per_particle=" << static_cast<double>(solver.bytes()) / static_cast<double>(ps.size())
            << " peak_rss_bytes_per_particle=" << peakBytes / static_cast<double>(ps.size());
  if (governor.chooses())
    std::cout << " chosen_threads_last=" << omp_get_max_threads() << " steps_on_one=" << governor.stepsOnOne()
              << " idle_cores=" << governor.lastIdleCores();
  for (std::size_t p = 0; p < before.size(); ++p)
    std::cout << ' ' << wcmps::kPhaseNames[p] << "_s=" << solver.phaseSeconds(static_cast<wcmps::Phase>(p)) - before[p];
  std::cout << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return kBadInput;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "--help" || command == "-h" || command == "help") {
      std::cout << kUsage;
      return 0;
    }
    if (command == "run") return commandRun(args);
    if (command == "check") return commandCheck(args);
    if (command == "bench") return commandBench(args);
    if (command == "geometry") return commandGeometry(args);
    std::cerr << "wcmps: unknown command '" << command << "'\n" << kUsage;
    return kBadInput;
  } catch (const wcmps::CaseError& e) {
    std::cerr << "wcmps: " << e.what() << '\n';
    return kBadInput;
  } catch (const po::error& e) {
    std::cerr << "wcmps: " << e.what() << '\n';
    return kBadInput;
  } catch (const wcmps::CheckpointError& e) {
    std::cerr << "wcmps: " << e.what() << '\n';
    return kBadInput;
  } catch (const wcmps::OutputError& e) {
    std::cerr << "wcmps: output failed: " << e.what() << '\n';
    return wcmps::code(wcmps::ExitCode::OutputFailure);
  } catch (const std::exception& e) {
    std::cerr << "wcmps: internal error: " << e.what() << '\n';
    return wcmps::code(wcmps::ExitCode::InternalError);
  }
}
