#include "plots.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <vector>

extern char** environ;

namespace mpsvof {

int runPlotScript(const std::filesystem::path& python, const std::filesystem::path& script,
                  const std::filesystem::path& out) {
  std::string a0 = python.string(), a1 = script.string(), a2 = out.string();
  std::vector<char*> argv = {a0.data(), a1.data(), a2.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, a0.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return 127;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace mpsvof
