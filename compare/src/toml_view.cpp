#include "toml_view.hpp"

#include "error.hpp"

#include <cmath>

namespace mpsvof {

namespace {
const toml::table& emptyTable() {
  static const toml::table empty;
  return empty;
}
}  // namespace

TomlView::TomlView(const toml::table& table, std::filesystem::path file, std::string prefix)
    : table_(&table), file_(std::move(file)), prefix_(std::move(prefix)) {}

bool TomlView::has(std::string_view key) const { return table_->contains(key); }

std::string TomlView::qualified(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

void TomlView::fail(std::string_view key, const std::string& reason) const {
  const toml::node* node = table_->get(key);
  const auto& where = node ? node->source() : table_->source();
  std::string loc;
  if (where.begin.line > 0) loc = std::to_string(where.begin.line) + ":" + std::to_string(where.begin.column) + ": ";
  throw InputError(file_, loc + qualified(key) + ": " + reason);
}

const toml::node* TomlView::find(std::string_view key) {
  used_.insert(std::string(key));
  return table_->get(key);
}

std::optional<double> TomlView::number(std::string_view key) {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  if (!n->is_number()) fail(key, "expected a number");
  const double v = n->value<double>().value();
  if (!std::isfinite(v)) fail(key, "must be finite");
  return v;
}

double TomlView::number(std::string_view key, double fallback) { return number(key).value_or(fallback); }

double TomlView::requiredNumber(std::string_view key) {
  const auto v = number(key);
  if (!v) fail(key, "missing (required)");
  return *v;
}

std::size_t TomlView::count(std::string_view key, std::size_t fallback, std::size_t minimum) {
  const toml::node* n = find(key);
  if (!n) return fallback;
  const auto v = n->value_exact<int64_t>();
  if (!v) fail(key, "expected an integer");
  if (*v < static_cast<int64_t>(minimum)) fail(key, "must be at least " + std::to_string(minimum));
  return static_cast<std::size_t>(*v);
}

std::optional<bool> TomlView::boolean(std::string_view key) {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  const auto v = n->value_exact<bool>();
  if (!v) fail(key, "expected true or false");
  return v;
}

std::optional<std::string> TomlView::string(std::string_view key, const std::vector<std::string>& allowed) {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  const auto v = n->value_exact<std::string>();
  if (!v) fail(key, "expected a string");
  if (!allowed.empty()) {
    std::string list;
    for (const auto& a : allowed) {
      if (a == *v) return v;
      list += (list.empty() ? "" : ", ") + a;
    }
    fail(key, "'" + *v + "' is not one of: " + list);
  }
  return v;
}

std::optional<std::pair<std::string, std::string>> TomlView::stringPair(std::string_view key) {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  const toml::array* arr = n->as_array();
  if (!arr || arr->size() != 2 || !arr->get(0)->is_string() || !arr->get(1)->is_string())
    fail(key, "expected two strings: [\"first\", \"second\"]");
  return std::pair{*arr->get(0)->value<std::string>(), *arr->get(1)->value<std::string>()};
}

namespace {
std::optional<std::vector<double>> numbers(const toml::node& n) {
  const toml::array* arr = n.as_array();
  if (!arr) return std::nullopt;
  std::vector<double> out;
  for (const auto& el : *arr) {
    if (!el.is_number()) return std::nullopt;
    out.push_back(el.value<double>().value());
    if (!std::isfinite(out.back())) return std::nullopt;
  }
  return out;
}
}  // namespace

Point2 TomlView::point(std::string_view key) {
  const toml::node* n = find(key);
  if (!n) fail(key, "missing (required): [x, y]");
  const auto v = numbers(*n);
  if (!v || v->size() != 2) fail(key, "expected [x, y] (two numbers)");
  return {(*v)[0], (*v)[1]};
}

std::pair<double, double> TomlView::range(std::string_view key) {
  const toml::node* n = find(key);
  if (!n) fail(key, "missing (required): [low, high]");
  const auto v = numbers(*n);
  if (!v || v->size() != 2) fail(key, "expected [low, high] (two numbers)");
  if (!((*v)[0] < (*v)[1])) fail(key, "low must be below high");
  return {(*v)[0], (*v)[1]};
}

std::vector<Point2> TomlView::pointList(std::string_view key, std::size_t minimum) {
  const toml::node* n = find(key);
  if (!n || !n->is_array()) fail(key, "expected [[x, y], ...]");
  std::vector<Point2> out;
  for (const auto& el : *n->as_array()) {
    const auto v = numbers(el);
    if (!v || v->size() != 2) fail(key, "every entry must be [x, y]");
    out.push_back({(*v)[0], (*v)[1]});
  }
  if (out.size() < minimum) fail(key, "needs at least " + std::to_string(minimum) + " points");
  return out;
}

TomlView TomlView::table(std::string_view key) {
  const toml::node* n = find(key);
  if (!n) return TomlView(emptyTable(), file_, qualified(key));
  if (!n->is_table()) fail(key, "expected a table");
  return TomlView(*n->as_table(), file_, qualified(key));
}

std::vector<TomlView> TomlView::tableArray(std::string_view key) {
  const toml::node* n = find(key);
  std::vector<TomlView> out;
  if (!n) return out;
  const toml::array* arr = n->as_array();
  if (!arr || !arr->is_array_of_tables()) fail(key, "expected an array of tables: [[" + qualified(key) + "]]");
  for (std::size_t i = 0; i < arr->size(); ++i)
    out.emplace_back(*arr->get(i)->as_table(), file_, qualified(key) + "[" + std::to_string(i) + "]");
  return out;
}

void TomlView::finish() const {
  for (const auto& [key, node] : *table_)
    if (!used_.contains(key.str())) fail(key.str(), "unknown key");
}

}  // namespace mpsvof
