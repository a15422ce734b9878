// Checkpoint and restart: a run killed with SIGKILL at an arbitrary moment and
// restarted ends bit for bit where the uninterrupted run ends; SIGTERM stops
// cleanly with a checkpoint; a checkpoint of another case, or a damaged one, is
// refused with a clear message.
#include "test_support.hpp"
#include "wcmps/io/checkpoint.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <random>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>

namespace fs = std::filesystem;
using namespace wcmps::test;

extern char** environ;

namespace {
const std::string kCase = sourcePath("mpsCases/channel.toml");
const std::string kArgs = " --threads 2 --end-time 0.2 --checkpoint-interval 0.04";


bool hasCheckpoint(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".bin") return true;
  return false;
}

// Starts the driver, waits until it has written a checkpoint, lets it run a
// little longer, then sends `signal`. Returns the exit status.
int runAndSignal(const fs::path& out, int signal, int extraMilliseconds) {
  std::vector<std::string> args{WCMPS_EXE, "run", kCase, "--out", out.string(), "--threads", "2", "--end-time", "0.2",
                                "--checkpoint-interval", "0.04"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  if (posix_spawn(&pid, WCMPS_EXE, &actions, nullptr, argv.data(), environ) != 0) return -1;
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  while (!hasCheckpoint(out)) {
    if (waitpid(pid, &status, WNOHANG) == pid) return status;  // finished first
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(extraMilliseconds));
  kill(pid, signal);
  waitpid(pid, &status, 0);
  return status;
}
}  // namespace

TEST(Checkpoint, KilledAndRestartedRunEndsBitForBitLikeTheUninterruptedOne) {
  const fs::path whole = scratchDir("checkpoint-whole");
  fs::path killed;
  ASSERT_EQ(runDriver("run '" + kCase + "' --out '" + whole.string() + "'" + kArgs).exitCode, 0);
  std::mt19937 rng(std::random_device{}());
  // A random moment after the first checkpoint; on a machine fast enough to finish the
  // run first, again sooner (the last try kills at the first checkpoint itself).
  int delay = std::uniform_int_distribution<int>(0, 1000)(rng), status = 0;
  for (int attempt = 0; attempt < 3; ++attempt, delay /= 8) {
    killed = scratchDir("checkpoint-killed");
    status = runAndSignal(killed, SIGKILL, attempt == 2 ? 0 : delay);
    if (WIFSIGNALED(status)) break;
  }
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed, even at its first checkpoint";
  const auto r = runDriver("run '" + kCase + "' --restart '" + killed.string() + "'" + kArgs);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // The end of the run, named by its step (the step count follows the adaptive dt): the
  // checkpoint a restart of each would take.
  const fs::path name = wcmps::newestCheckpoint(whole).first.filename();
  ASSERT_EQ(wcmps::newestCheckpoint(killed).first.filename(), name);
  EXPECT_TRUE(readFile(whole / name) == readFile(killed / name)) << "killed after " << delay << " ms: final states differ";
  // The outputs line up as well: the same series and probe rows.
  EXPECT_EQ(readFile(whole / "particles.pvd"), readFile(killed / "particles.pvd"));
  EXPECT_EQ(readFile(whole / "probes.csv"), readFile(killed / "probes.csv"));
}

TEST(Checkpoint, SigtermStopsCleanlyWithACheckpoint) {
  const fs::path out = scratchDir("checkpoint-term");
  const int status = runAndSignal(out, SIGTERM, 200);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_NE(readFile(out / "summary.json").find("\"status\" : \"interrupted\""), std::string::npos);
  EXPECT_TRUE(hasCheckpoint(out));
}

TEST(Checkpoint, ForeignOrDamagedCheckpointsAreRefused) {
  const fs::path out = scratchDir("checkpoint-foreign");
  ASSERT_EQ(runDriver("run '" + kCase + "' --out '" + out.string() + "' --threads 2 --end-time 0.01 --checkpoint-interval 0.005").exitCode, 0);
  // Another case (a different spacing is a different case).
  auto r = runDriver("run '" + kCase + "' --restart '" + out.string() + "' --set particles.spacing=0.0125");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("another case"), std::string::npos) << r.output;
  // Truncate every checkpoint: nothing complete is left to restart from.
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().extension() == ".bin") fs::resize_file(e.path(), fs::file_size(e.path()) / 2);
  r = runDriver("run '" + kCase + "' --restart '" + out.string() + "' --end-time 0.02");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("no complete checkpoint"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
}
