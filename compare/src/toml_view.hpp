// Strict, typed reads from one TOML table of the lines file. Each read names the
// key; each failure names file, line, column and key; finish() rejects keys that
// nothing read (typos). The solver has a similar reader, but compare/ must build
// without linking the solver library, so it keeps its own small one.
#pragma once

#include "geometry.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace mpsvof {

class TomlView {
 public:
  TomlView(const toml::table& table, std::filesystem::path file, std::string prefix);

  [[nodiscard]] bool has(std::string_view key) const;
  std::optional<double> number(std::string_view key);
  double number(std::string_view key, double fallback);
  double requiredNumber(std::string_view key);
  std::size_t count(std::string_view key, std::size_t fallback, std::size_t minimum);
  std::optional<bool> boolean(std::string_view key);
  std::optional<std::string> string(std::string_view key, const std::vector<std::string>& allowed = {});
  std::optional<std::pair<std::string, std::string>> stringPair(std::string_view key);  // ["a", "b"]
  Point2 point(std::string_view key);                              // [x, y]
  std::pair<double, double> range(std::string_view key);           // [lo, hi], lo < hi
  std::vector<Point2> pointList(std::string_view key, std::size_t minimum);  // [[x, y], ...]
  [[nodiscard]] TomlView table(std::string_view key);              // absent: empty table
  [[nodiscard]] std::vector<TomlView> tableArray(std::string_view key);

  void finish() const;
  [[noreturn]] void fail(std::string_view key, const std::string& reason) const;
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }
  [[nodiscard]] const std::string& prefix() const noexcept { return prefix_; }

 private:
  const toml::node* find(std::string_view key);
  [[nodiscard]] std::string qualified(std::string_view key) const;

  const toml::table* table_;
  std::filesystem::path file_;
  std::string prefix_;
  std::set<std::string, std::less<>> used_;
};

}  // namespace mpsvof
