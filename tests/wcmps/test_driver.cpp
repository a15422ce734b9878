// The `wcmps` driver end to end: bad case files (exit 2, file/key/line named,
// nothing written), the output set of a short run, the instability exit (3).
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;
using wcmps::test::runDriver;
using wcmps::test::readFile;
using wcmps::test::scratchDir;
using wcmps::test::sourcePath;

namespace {

std::string expectation(const fs::path& file) {
  const std::string first = readFile(file).substr(0, readFile(file).find('\n'));
  const std::string tag = "# expect: ";
  return first.rfind(tag, 0) == 0 ? first.substr(tag.size()) : std::string();
}
}  // namespace

TEST(Driver, BadCaseFilesAreRejectedWithFileKeyAndLine) {
  const fs::path dir = sourcePath("tests/wcmps/bad_cases");
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    const std::string expected = expectation(entry.path());
    ASSERT_FALSE(expected.empty()) << entry.path() << " lacks its '# expect:' line";
    const fs::path out = scratchDir("bad-" + entry.path().stem().string());
    const auto r = runDriver("run '" + entry.path().string() + "' --out '" + out.string() + "'");
    EXPECT_EQ(r.exitCode, 2) << entry.path().filename() << ":\n" << r.output;
    // Matched against the message without the file's path, which holds the file's own
    // name (eos_not_table.toml would otherwise "say" eos whatever the message).
    std::string message = r.output;
    for (auto at = message.find(entry.path().string()); at != std::string::npos; at = message.find(entry.path().string()))
      message.erase(at, entry.path().string().size());
    EXPECT_NE(message.find(expected), std::string::npos) << entry.path().filename() << ": no '" << expected << "' in\n" << r.output;
    // file:line:column: ... (the missing-file case aside, every message is located)
    const std::regex located(std::regex_replace(entry.path().string(), std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") + R"(:\d+:\d+: )");
    EXPECT_TRUE(std::regex_search(r.output, located)) << entry.path().filename() << ": not located:\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << entry.path().filename() << ": something was written";
    ++checked;
  }
  EXPECT_GE(checked, 40);
}

TEST(Driver, MissingCaseFileAndBadOptions) {
  auto r = runDriver("run /nonexistent/case.toml");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("/nonexistent/case.toml"), std::string::npos);
  r = runDriver("run '" + sourcePath("mpsCases/hydrostatic.toml") + "' --set 'time.end_time=\"soon\"'");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("time.end_time"), std::string::npos) << r.output;
  r = runDriver("run '" + sourcePath("mpsCases/hydrostatic.toml") + "' --set 'time.end_tme=1'");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("time.end_tme"), std::string::npos) << r.output;
  r = runDriver("frobnicate");
  EXPECT_EQ(r.exitCode, 2);
  r = runDriver("run --threads 2");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(runDriver("--help").exitCode, 0);
  EXPECT_NE(runDriver("run --help").output.find("--end-time"), std::string::npos);
}

TEST(Driver, CheckPrintsTheResolvedRun) {
  const auto r = runDriver("check '" + sourcePath("mpsCases/damBreak.toml") + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* word : {"fluid 5000", "wall", "dummy", "scheme          generalized: pressure evolved", "spacing dl", "r_e",
                           "n0", "lambda", "c0", "courant bound"})
    EXPECT_NE(r.output.find(word), std::string::npos) << word << " missing in\n" << r.output;
  // --json: the same resolved values as one object
  const auto j = runDriver("check '" + sourcePath("mpsCases/damBreak.toml") + "' --json");
  ASSERT_EQ(j.exitCode, 0) << j.output;
  EXPECT_EQ(j.output.front(), '{') << j.output;
  for (const char* key : {"\"fluid\" : 5000", "\"spacing\" : 0.02", "\"courant\" : ", "\"beta\" : ", "\"c0\" : ",
                          "\"dt_bound\" : ", "\"re_density\" : ", "\"lambda\" : ", "\"scheme\" : \"generalized\""})
    EXPECT_NE(j.output.find(key), std::string::npos) << key << " missing in\n" << j.output;
}

TEST(Driver, ShortRunWritesTheOutputSet) {
  const fs::path out = scratchDir("short-run");
  const auto r = runDriver("run '" + sourcePath("mpsCases/hydrostatic.toml") + "' --out '" + out.string() +
                           "' --threads 2 --end-time 0.02 --set time.output_interval=0.01");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string pvd = readFile(out / "particles.pvd");
  EXPECT_NE(pvd.find("type=\"Collection\""), std::string::npos);
  for (const char* f : {"particles_000000.vtp", "particles_000001.vtp", "particles_000002.vtp"}) {
    EXPECT_NE(pvd.find(f), std::string::npos) << f;
    EXPECT_GT(fs::file_size(out / f), 1000u) << f;
  }
  const std::string vtp = readFile(out / "particles_000001.vtp");
  for (const char* array : {"\"velocity\"", "\"pressure\"", "\"number_density\"", "\"kind\"", "\"free_surface\""})
    EXPECT_NE(vtp.find(std::string("Name=") + array), std::string::npos) << array;
  const std::string probes = readFile(out / "probes.csv");
  EXPECT_EQ(probes.substr(0, probes.find('\n')),
            "time,quarter.p,quarter.ux,quarter.uy,half.p,half.ux,half.uy,three_quarter.p,three_quarter.ux,three_quarter.uy");
  const std::string summary = readFile(out / "summary.json");
  for (const char* key : {"\"case\"", "\"particles\"", "\"steps\"", "\"end_time\"", "\"wall_s\"", "\"cpu_s\"", "\"threads\"",
                          "\"particle_steps_per_s\"", "\"status\" : \"ok\"", "\"max_density_error\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key << " missing in\n" << summary;
  for (const auto& e : fs::directory_iterator(out)) EXPECT_NE(e.path().extension(), ".tmp") << e.path();
}

TEST(Driver, ARunChoosingItsThreadsEndsBitForBitLikeOneOnOneThread) {
  // The open-boundary ogee with the generalized preset: without --threads the run starts on
  // one thread and, where a core is free, probes all cores against one and may switch
  // (thread_governor.hpp); its frames are the one-thread run's, byte for byte.
  const std::string run = "run '" + sourcePath("mpsCases/ogee45_H100.toml") + "' --end-time 0.03 " +
                          "--set time.output_interval=0.015 --set 'mps.scheme=\"generalized\"' --out '";
  const fs::path one = scratchDir("threads-one"), chosen = scratchDir("threads-chosen");
  ASSERT_EQ(runDriver(run + one.string() + "' --threads 1").exitCode, 0);
  ASSERT_EQ(runDriver(run + chosen.string() + "'").exitCode, 0);
  for (const char* f : {"particles_000001.vtp", "particles_000002.vtp"})
    EXPECT_TRUE(readFile(one / f) == readFile(chosen / f)) << f << " differs";
  const std::string summary = readFile(chosen / "summary.json");
  if (summary.find("\"threads\" : 1,") == std::string::npos) {  // a machine with more than one core
    EXPECT_NE(summary.find("\"thread_choice\""), std::string::npos) << summary;
  }
}

TEST(Driver, InstabilityStopsWithExitThreeAndKeepsTheLastGoodState) {
  // Courant number 5 and a sound speed below the flow speed: the dam break must fail.
  const fs::path out = scratchDir("unstable");
  const auto r = runDriver("run '" + sourcePath("mpsCases/damBreak.toml") + "' --out '" + out.string() +
                           "' --set particles.spacing=0.05 --set time.courant=5.0 --set eos.ratio=0.5 --end-time 0.5");
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(unstable at step \d+, t = [0-9.e+-]+ s: particle \d+)"))) << r.output;
  EXPECT_TRUE(fs::exists(out / "last_good_state.vtp"));
  EXPECT_NE(readFile(out / "summary.json").find("\"status\" : \"unstable\""), std::string::npos);
}

TEST(Driver, UnwritableOutputAndFullDiskAreClearFailures) {
  // Not a directory (as root, permission bits stop nothing: a path through a file does).
  const fs::path blocker = scratchDir("unwritable");
  fs::create_directories(blocker.parent_path());
  { std::ofstream(blocker.string()) << "a file, not a directory"; }
  auto r = runDriver("run '" + sourcePath("mpsCases/hydrostatic.toml") + "' --out '" + (blocker / "out").string() + "' --end-time 0.01");
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_NE(r.output.find("output failed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((blocker / "out").string()), std::string::npos) << r.output;

  // A full disk, simulated by a 16 KiB file-size limit: the first particle file cannot be written.
  const fs::path out = scratchDir("disk-full");
  const std::string command = "bash -c \"ulimit -f 16; exec " + std::string(WCMPS_EXE) + " run '" +
                              sourcePath("mpsCases/damBreak.toml") + "' --out '" + out.string() + "' --end-time 0.01\" 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 4) << output;
  EXPECT_NE(output.find("output failed"), std::string::npos) << output;
  // Nothing half-written stays behind: no temporary, no truncated particle file.
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
    EXPECT_NE(e.path().extension(), ".vtp") << e.path() << " (" << fs::file_size(e.path()) << " bytes)";
  }
}
