// summary.json (io/run_summary.hpp) written for a solver that has not stepped: the
// status, the particle counts by kind, the run's figures as given, the open boundaries'
// fields only with open boundaries, an instability's where and when, and a clear error
// where the folder cannot take the file.
#include "test_support.hpp"
#include "wcmps/case/case_loader.hpp"
#include "wcmps/case/scene_builder.hpp"
#include "wcmps/io/atomic_file.hpp"
#include "wcmps/io/run_summary.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

using namespace wcmps;

namespace {

// `"key" : value` as toml++'s JSON writer prints it.
std::string field(const std::string& key, const std::string& value) { return "\"" + key + "\" : " + value; }

}  // namespace

TEST(RunSummary, CarriesTheRunsFiguresAndItsCounts) {
  const CaseConfig config = loadCaseText(test::kMinimalCase, "summary_tank.toml");
  const Solver solver(config, buildParticles(config));
  RunResult result;
  result.steps = 120;
  result.endTime = 0.05;
  result.wallSeconds = 2.0;
  result.particleStepsPerSecond = 1234.5;
  const auto dir = test::scratchDir("run-summary-ok");
  std::filesystem::create_directories(dir);
  writeRunSummary(dir, config, solver, result, 1.5, 2);
  const std::string text = test::readFile(dir / "summary.json");
  const Particles& ps = solver.particles();
  for (const std::string& expected :
       {field("status", "\"ok\""), field("case", "\"summary_tank\""), field("steps", "120"), field("threads", "2"),
        field("cpu_s", "1.5"), field("wall_s", "2.0"), field("particle_steps_per_s", "1234.5"),
        field("fluid", std::to_string(ps.count(Kind::Fluid))), field("wall", std::to_string(ps.count(Kind::Wall))),
        field("total", std::to_string(ps.size())), field("c0", "10.0")})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << " not in\n" << text;
  // fluid particle-steps over the wall time
  const double fluidRate = static_cast<double>(ps.count(Kind::Fluid)) * 120.0 / 2.0;
  std::ostringstream rate;
  rate << fluidRate;
  EXPECT_NE(text.find(field("fluid_particle_steps_per_s", rate.str())), std::string::npos) << text;
  // a closed tank: no open boundaries' fields, no instability; threads pinned: no choice
  for (const char* absent : {"q_in", "inflow_particles", "storage_min", "instability", "failure", "thread_choice"})
    EXPECT_EQ(text.find(absent), std::string::npos) << absent << " in\n" << text;
}

TEST(RunSummary, SaysHowTheThreadCountWasChosen) {
  const CaseConfig config = loadCaseText(test::kMinimalCase, "summary_tank.toml");
  const Solver solver(config, buildParticles(config));
  RunResult result;
  result.threadUse = ThreadUse{true, 1, 3, 45, 1.5, 5, 0.25};
  const auto dir = test::scratchDir("run-summary-threads");
  std::filesystem::create_directories(dir);
  writeRunSummary(dir, config, solver, result, 0.1, 2);
  const std::string text = test::readFile(dir / "summary.json");
  for (const std::string& expected : {std::string("\"thread_choice\" : {"), field("last", "1"), field("probes", "3"),
                                      field("steps_on_one", "45"), field("last_ratio", "1.5"), field("checks", "5"),
                                      field("idle_cores", "0.25"), field("threads", "2")})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << " not in\n" << text;
}

TEST(RunSummary, NamesWhereAnUnstableRunFailed) {
  const CaseConfig config = loadCaseText(test::kMinimalCase, "summary_tank.toml");
  const Solver solver(config, buildParticles(config));
  RunResult result;
  result.status = RunStatus::Unstable;
  result.steps = 7;
  result.endTime = 0.01;
  result.instability = Instability{8, 0.0125, 42, Vec2(0.25, 0.125), "speed exceeds c0"};
  const auto dir = test::scratchDir("run-summary-unstable");
  std::filesystem::create_directories(dir);
  writeRunSummary(dir, config, solver, result, 0.1, 1);
  const std::string text = test::readFile(dir / "summary.json");
  for (const std::string& expected : {field("status", "\"unstable\""), field("step", "8"), field("time", "0.0125"),
                                      field("particle", "42"), field("x", "0.25"), field("y", "0.125"),
                                      field("reason", "\"speed exceeds c0\"")})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << " not in\n" << text;
}

TEST(RunSummary, AFolderThatIsNotThereIsAClearError) {
  const CaseConfig config = loadCaseText(test::kMinimalCase, "summary_tank.toml");
  const Solver solver(config, buildParticles(config));
  const auto dir = test::scratchDir("run-summary-missing") / "not" / "there";
  EXPECT_THROW(writeRunSummary(dir, config, solver, RunResult{}, 0.0, 1), OutputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json"));
}
