// Files appear whole or not at all: written under a temporary name in the same
// directory, flushed to disk, then renamed over the target.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

namespace wcmps {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Calls write(temporaryPath), fsyncs the file, renames it to `target`. On any
// failure the temporary is removed and OutputError names the target.
void writeAtomically(const std::filesystem::path& target, const std::function<void(const std::filesystem::path&)>& write);

}  // namespace wcmps
