// Typed, validated reading of a TOML table: every read names the key, every
// failure names the file, the key, the line and the column (exit code 2 in the
// driver). Keys a reader never asked for are rejected by finish(), so a typo in
// a case file is an error, not a silent default.
#pragma once

#include "wcmps/particles.hpp"

#include <toml++/toml.h>

#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace wcmps {

class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "file:line:column: key: reason"
[[nodiscard]] std::string locate(const std::string& file, const toml::source_region& where, std::string_view key,
                                 std::string_view reason);

class TableReader {
 public:
  TableReader(const toml::table& table, std::string file, std::string prefix);

  [[nodiscard]] bool has(std::string_view key) const;

  // A finite number; `fallback` makes it optional.
  double number(std::string_view key, std::optional<double> fallback = std::nullopt);
  double positive(std::string_view key, std::optional<double> fallback = std::nullopt);
  // lo < value < hi
  double openInterval(std::string_view key, double lo, double hi, std::optional<double> fallback = std::nullopt);
  std::optional<double> optionalPositive(std::string_view key);
  long integer(std::string_view key, long lo, long hi, std::optional<long> fallback = std::nullopt);
  bool boolean(std::string_view key, std::optional<bool> fallback = std::nullopt);
  std::string string(std::string_view key, std::optional<std::string> fallback = std::nullopt,
                     const std::vector<std::string>& allowed = {});
  Vec2 vec2(std::string_view key, std::optional<Vec2> fallback = std::nullopt);
  std::vector<Vec2> vec2List(std::string_view key, std::size_t minCount);

  // Sub-tables and arrays of tables; absent ones give an empty table / list.
  [[nodiscard]] TableReader table(std::string_view key);
  [[nodiscard]] std::vector<TableReader> tableArray(std::string_view key);

  // Throws for any key that was not read.
  void finish() const;

  [[noreturn]] void fail(std::string_view key, std::string_view reason) const;
  // "file:line:column: key 'prefix.key': " of a key, or of its table when the key is
  // absent (its default applies): for errors found after loading.
  [[nodiscard]] std::string locationOf(std::string_view key) const;
  [[nodiscard]] std::string qualified(std::string_view key) const;
  [[nodiscard]] const std::string& file() const noexcept { return file_; }

 private:
  const toml::node* find(std::string_view key);
  // Where a key is written, or its table when it is absent.
  [[nodiscard]] const toml::source_region& sourceOf(std::string_view key) const;

  const toml::table* table_;
  std::string file_;
  std::string prefix_;
  std::set<std::string, std::less<>> used_;
};

// Parses a file (or, with `text`, a string) into a table; parse errors become CaseError.
[[nodiscard]] toml::table parseToml(const std::string& file);
// Applies "a.b.c=value" (value in TOML syntax) to a table, creating tables on the way.
void applyOverride(toml::table& root, const std::string& assignment);

}  // namespace wcmps
