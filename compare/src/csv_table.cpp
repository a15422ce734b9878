#include "csv_table.hpp"

#include "error.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace mpsvof {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

bool parseNumber(const std::string& s, double& out) {
  if (s.empty()) return false;
  const char* first = s.data();
  if (*first == '+') ++first;  // from_chars refuses a leading '+', CSV writers emit it
  const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

}  // namespace

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  std::string have;
  for (const auto& h : header) have += (have.empty() ? "" : ", ") + h;
  throw InputError(file, "no column '" + name + "' (columns: " + have + ")");
}

CsvTable readCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, std::filesystem::exists(file) ? "cannot be read" : "file not found");
  CsvTable table;
  table.file = file;
  std::string raw;
  int lineNo = 0;
  while (std::getline(in, raw)) {
    ++lineNo;
    const std::string line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const auto cells = split(line);
    std::vector<double> values(cells.size());
    bool numeric = true;
    for (std::size_t i = 0; i < cells.size(); ++i) numeric = numeric && parseNumber(cells[i], values[i]);
    if (table.header.empty() && table.rows.empty() && !numeric) {
      table.header = cells;  // the first non-comment row names the columns
      continue;
    }
    if (table.header.empty())
      for (std::size_t i = 0; i < cells.size(); ++i) table.header.push_back("col" + std::to_string(i + 1));
    if (cells.size() != table.header.size())
      throw InputError(file, "line " + std::to_string(lineNo) + ": " + std::to_string(cells.size()) +
                                 " values, the header has " + std::to_string(table.header.size()));
    if (!numeric) throw InputError(file, "line " + std::to_string(lineNo) + ": not a row of numbers: '" + line + "'");
    table.rows.push_back(std::move(values));
  }
  if (table.rows.empty()) throw InputError(file, "no data rows");
  return table;
}

}  // namespace mpsvof
