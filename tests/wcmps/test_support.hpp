// Shared helpers of the solver tests: case files from mpsCases/, the driver binary,
// scratch directories.
#pragma once

#include "wcmps/case/case_loader.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace wcmps::test {

inline std::string sourcePath(const std::string& relative) { return std::string(WCMPS_SOURCE_DIR) + "/" + relative; }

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
