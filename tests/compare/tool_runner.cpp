#include "tool_runner.hpp"

#include <boost/property_tree/json_parser.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

namespace synth {

namespace {
std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

ToolResult runTool(const std::string& args, const std::filesystem::path& workDir) {
  const auto out = workDir / "tool.stdout", err = workDir / "tool.stderr";
  const std::string cmd = std::string(MPSVOF_EXE) + " " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  ToolResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

Columns readResultCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("no file " + file.string());
  std::string line;
  std::vector<std::string> names;
  Columns cols;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (names.empty()) {
      names = cells;
      continue;
    }
    for (std::size_t i = 0; i < names.size(); ++i)
      cols[names[i]].push_back(i < cells.size() && !cells[i].empty() ? std::stod(cells[i])
                                                                      : std::numeric_limits<double>::quiet_NaN());
  }
  return cols;
}

boost::property_tree::ptree readJson(const std::filesystem::path& file) {
  boost::property_tree::ptree tree;
  boost::property_tree::read_json(file.string(), tree);
  return tree;
}

boost::property_tree::ptree resultEntry(const boost::property_tree::ptree& metrics, const std::string& line,
                                        const std::string& quantity) {
  for (const auto& [key, entry] : metrics.get_child("results"))
    if (entry.get<std::string>("line") == line && entry.get<std::string>("quantity") == quantity) return entry;
  throw std::runtime_error("no result " + line + "/" + quantity);
}

}  // namespace synth
