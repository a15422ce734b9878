#include "wcmps/case/toml_reader.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace wcmps {

namespace {
constexpr std::size_t kMaxString = 256;  // names and choices, never a blob
}  // namespace

std::string locate(const std::string& file, const toml::source_region& where, std::string_view key,
                   std::string_view reason) {
  std::ostringstream out;
  out << file << ':' << (where.begin.line ? where.begin.line : 1) << ':'
      << (where.begin.column ? where.begin.column : 1) << ": ";
  if (!key.empty()) out << "key '" << key << "': ";
  out << reason;
  return out.str();
}

TableReader::TableReader(const toml::table& table, std::string file, std::string prefix)
    : table_(&table), file_(std::move(file)), prefix_(std::move(prefix)) {}

std::string TableReader::qualified(std::string_view key) const {
  if (key.empty()) return prefix_;  // the table itself
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

const toml::source_region& TableReader::sourceOf(std::string_view key) const {
  const toml::node* node = key.empty() ? nullptr : table_->get(key);
  return node ? node->source() : table_->source();
}

void TableReader::fail(std::string_view key, std::string_view reason) const {
  throw CaseError(locate(file_, sourceOf(key), qualified(key), reason));
}

std::string TableReader::locationOf(std::string_view key) const {
  return locate(file_, sourceOf(key), qualified(key), "");
}

bool TableReader::has(std::string_view key) const { return table_->contains(key); }

const toml::node* TableReader::find(std::string_view key) {
  used_.emplace(key);
  return table_->get(key);
}

double TableReader::number(std::string_view key, std::optional<double> fallback) {
  const toml::node* node = find(key);
  if (!node) {
    if (!fallback) fail(key, "required key is missing");
    return *fallback;
  }
  if (!node->is_number()) {
    std::ostringstream why;
    why << "expected a number, got " << node->type();
    fail(key, why.str());
  }
  const double value = node->value<double>().value();
  if (!std::isfinite(value)) fail(key, "must be a finite number");
  return value;
}

double TableReader::positive(std::string_view key, std::optional<double> fallback) {
  const double value = number(key, fallback);
  if (!(value > 0.0)) {
    std::ostringstream why;
    why << "must be positive (got " << value << ")";
    fail(key, why.str());
  }
  return value;
}

double TableReader::openInterval(std::string_view key, double lo, double hi, std::optional<double> fallback) {
  const double value = number(key, fallback);
  if (!(value > lo && value < hi)) {
    std::ostringstream why;
    why << "must lie in (" << lo << ", " << hi << ") (got " << value << ")";
    fail(key, why.str());
  }
  return value;
}

std::optional<double> TableReader::optionalPositive(std::string_view key) {
  if (!has(key)) {
    used_.emplace(key);
    return std::nullopt;
  }
  return positive(key);
}

long TableReader::integer(std::string_view key, long lo, long hi, std::optional<long> fallback) {
  const toml::node* node = find(key);
  if (!node) {
    if (!fallback) fail(key, "required key is missing");
    return *fallback;
  }
  if (!node->is_integer()) fail(key, "expected an integer");
  const long value = static_cast<long>(node->value<std::int64_t>().value());
  if (value < lo || value > hi) {
    std::ostringstream why;
    why << "must lie in [" << lo << ", " << hi << "] (got " << value << ")";
    fail(key, why.str());
  }
  return value;
}

bool TableReader::boolean(std::string_view key, std::optional<bool> fallback) {
  const toml::node* node = find(key);
  if (!node) {
    if (!fallback) fail(key, "required key is missing");
    return *fallback;
  }
  if (!node->is_boolean()) fail(key, "expected true or false");
  return node->value<bool>().value();
}

std::string TableReader::string(std::string_view key, std::optional<std::string> fallback,
                                const std::vector<std::string>& allowed) {
  const toml::node* node = find(key);
  if (!node) {
    if (!fallback) fail(key, "required key is missing");
    return *fallback;
  }
  if (!node->is_string()) fail(key, "expected a string");
  std::string value = node->value<std::string>().value();
  if (value.size() > kMaxString) fail(key, "string too long (at most 256 characters)");
  if (!allowed.empty()) {
    bool ok = false;
    std::string list;
    for (const auto& a : allowed) {
      ok = ok || a == value;
      list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
    }
    if (!ok) fail(key, "must be one of " + list + " (got \"" + value + "\")");
  }
  return value;
}

namespace {
std::optional<Vec2> asVec2(const toml::node& node) {
  const toml::array* a = node.as_array();
  if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number()) return std::nullopt;
  const Vec2 v((*a)[0].value<double>().value(), (*a)[1].value<double>().value());
  if (!std::isfinite(v.x()) || !std::isfinite(v.y())) return std::nullopt;
  return v;
}
}  // namespace

Vec2 TableReader::vec2(std::string_view key, std::optional<Vec2> fallback) {
  const toml::node* node = find(key);
  if (!node) {
    if (!fallback) fail(key, "required key is missing");
    return *fallback;
  }
  const auto v = asVec2(*node);
  if (!v) fail(key, "expected a pair of finite numbers [x, y]");
  return *v;
}

std::vector<Vec2> TableReader::vec2List(std::string_view key, std::size_t minCount) {
  const toml::node* node = find(key);
  if (!node) fail(key, "required key is missing");
  const toml::array* a = node->as_array();
  if (!a) fail(key, "expected an array of points [[x, y], ...]");
  std::vector<Vec2> out;
  for (const toml::node& item : *a) {
    const auto v = asVec2(item);
    if (!v) throw CaseError(locate(file_, item.source(), qualified(key), "expected a point [x, y] of finite numbers"));
    out.push_back(*v);
  }
  if (out.size() < minCount) fail(key, "needs at least " + std::to_string(minCount) + " points");
  return out;
}

TableReader TableReader::table(std::string_view key) {
  static const toml::table kEmpty;
  const toml::node* node = find(key);
  if (!node) return TableReader(kEmpty, file_, qualified(key));
  if (!node->is_table()) fail(key, "expected a table");
  return TableReader(*node->as_table(), file_, qualified(key));
}

std::vector<TableReader> TableReader::tableArray(std::string_view key) {
  std::vector<TableReader> out;
  const toml::node* node = find(key);
  if (!node) return out;
  if (!node->is_array_of_tables()) fail(key, "expected an array of tables ([[" + qualified(key) + "]])");
  std::size_t index = 0;
  for (const toml::node& item : *node->as_array()) {
    out.emplace_back(*item.as_table(), file_, qualified(key) + "[" + std::to_string(index++) + "]");
  }
  return out;
}

void TableReader::finish() const {
  for (auto&& [key, node] : *table_) {
    if (!used_.contains(key.str())) {
      throw CaseError(locate(file_, key.source().begin.line ? key.source() : node.source(), qualified(key.str()),
                             "unknown key (see mpsCases/README.md)"));
    }
  }
}

toml::table parseToml(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw CaseError(file + ": cannot read the case file (missing or not a file)");
  try {
    return toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    throw CaseError(locate(file, e.source(), "", std::string("not valid TOML: ") + std::string(e.description())));
  }
}

void applyOverride(toml::table& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw CaseError("--set " + assignment + ": expected key=value (value in TOML syntax, e.g. time.end_time=0.5)");
  // Spaces around the key are allowed, as in a case file (time.end_time = 3).
  std::string path = assignment.substr(0, eq);
  path.erase(0, path.find_first_not_of(" \t"));
  path.erase(path.find_last_not_of(" \t") + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + assignment.substr(eq + 1), std::string_view("--set"));
  } catch (const toml::parse_error& e) {
    throw CaseError("--set " + assignment + ": key '" + path + "': value is not valid TOML: " + std::string(e.description()));
  }
  // Walk the dotted path; a number picks an element of an array of tables
  // (fluid.0.velocity), a missing name makes a table.
  toml::table* here = &root;
  std::size_t start = 0;
  const auto bad = [&](const std::string& why) { return CaseError("--set " + assignment + ": key '" + path + "': " + why); };
  while (true) {
    const auto dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw bad("empty key component");
    if (dot == std::string::npos) {
      here->insert_or_assign(part, *parsed.get("value"));
      return;
    }
    toml::node* next = here->get(part);
    if (!next) next = &here->insert_or_assign(part, toml::table{}).first->second;
    start = dot + 1;
    if (toml::array* array = next->as_array()) {
      const auto indexEnd = path.find('.', start);
      const std::string index = path.substr(start, indexEnd == std::string::npos ? std::string::npos : indexEnd - start);
      if (index.empty() || index.find_first_not_of("0123456789") != std::string::npos || indexEnd == std::string::npos)
        throw bad("'" + part + "' is an array: give an element and a key, e.g. " + part + ".0.key");
      const std::size_t k = std::stoul(index);
      if (k >= array->size() || !(*array)[k].is_table()) throw bad("'" + part + "' has no table number " + index);
      next = &(*array)[k];
      start = indexEnd + 1;
    }
    if (!next->is_table()) throw bad("'" + part + "' is not a table");
    here = next->as_table();
  }
}

}  // namespace wcmps
