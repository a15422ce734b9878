// Shared helpers of the solver tests: case files from mpsCases/, a minimal case, the driver
// binary, scratch directories, reading a file back.
#pragma once

#include "wcmps/case/case_loader.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace wcmps::test {

// A case with only what the loader requires: a 1 m x 0.5 m tank, 0.5 m x 0.2 m of water.
inline const std::string kMinimalCase = R"(
[particles]
spacing = 0.02
[eos]
u_max = 1.0
[time]
end_time = 0.1
[[walls]]
points = [[0.0, 0.5], [0.0, 0.0], [1.0, 0.0], [1.0, 0.5]]
[[fluid]]
min = [0.0, 0.0]
max = [0.5, 0.2]
)";

inline std::string sourcePath(const std::string& relative) { return std::string(WCMPS_SOURCE_DIR) + "/" + relative; }

// A file's whole content, byte for byte ("" if it cannot be read).
inline std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::path(WCMPS_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir.parent_path());
  return dir;
}

struct CommandResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr together
};

// Runs the wcmps driver with the given arguments (already shell-quoted where needed).
inline CommandResult runDriver(const std::string& arguments) {
  const std::string command = std::string(WCMPS_EXE) + " " + arguments + " 2>&1";
  CommandResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) r.output += buffer.data();
  const int status = pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace wcmps::test
