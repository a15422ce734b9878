// Running the built mpsvof-compare from a test and reading back what it wrote.
#pragma once

#include <boost/property_tree/ptree.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace synth {

struct ToolResult {
  int exitCode = -1;
  std::string out, err;
};

// Runs MPSVOF_EXE with `args` (already quoted where needed).
[[nodiscard]] ToolResult runTool(const std::string& args, const std::filesystem::path& workDir);

// A result CSV: column name -> values, NaN for empty cells.
using Columns = std::map<std::string, std::vector<double>>;
[[nodiscard]] Columns readResultCsv(const std::filesystem::path& file);

// metrics.json through Boost.PropertyTree (numbers come back as strings: use get<double>).
[[nodiscard]] boost::property_tree::ptree readJson(const std::filesystem::path& file);

// The entry of metrics.json "results" for line/quantity; throws if absent.
[[nodiscard]] boost::property_tree::ptree resultEntry(const boost::property_tree::ptree& metrics,
                                                      const std::string& line, const std::string& quantity);

}  // namespace synth
