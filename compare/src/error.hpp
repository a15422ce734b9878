// Bad input (a missing run, a malformed lines file, a field absent from the data)
// is reported as "file: reason" and ends the program with exit code 2; anything
// else that throws is a bug in this tool (exit 1). Keeping the two apart lets a
// script tell "fix your inputs" from "fix the tool".
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace mpsvof {

class InputError : public std::runtime_error {
 public:
  InputError(const std::filesystem::path& file, const std::string& reason)
      : std::runtime_error(file.string() + ": " + reason) {}
};

}  // namespace mpsvof
