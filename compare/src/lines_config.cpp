#include "lines_config.hpp"

#include "csv_table.hpp"
#include "error.hpp"
#include "toml_view.hpp"

#include <cctype>
#include <set>

namespace mpsvof {

const char* coordinateName(Coordinate c) noexcept {
  switch (c) {
    case Coordinate::X: return "x";
    case Coordinate::Y: return "y";
    case Coordinate::S: return "s";
  }
  return "?";
}

namespace {

namespace fs = std::filesystem;

fs::path relativeTo(const fs::path& linesFile, const std::string& p) {
  const fs::path path(p);
  return path.is_absolute() ? path : linesFile.parent_path() / path;
}

Coordinate coordinate(TomlView& t, const std::vector<std::string>& allowed, Coordinate fallback) {
  const auto s = t.string("coordinate", allowed);
  if (!s) return fallback;
  return *s == "x" ? Coordinate::X : *s == "y" ? Coordinate::Y : Coordinate::S;
}

std::string lineName(TomlView& t) {
  const auto n = t.string("name");
  if (!n || n->empty()) t.fail("name", "missing (required): it names the line in the outputs");
  for (char c : *n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      t.fail("name", "use letters, digits, '_' and '-' only (it becomes a file name)");
  return *n;
}

// [[<line>.reference]]: a CSV of (coordinate, value) pairs and how to map it onto
// the scene's axes. Loaded here so that a bad reference fails before any sampling.
std::vector<ReferenceSpec> references(TomlView& line, const fs::path& linesFile,
                                      const std::vector<std::string>& quantities) {
  std::vector<ReferenceSpec> out;
  for (auto& r : line.tableArray("reference")) {
    ReferenceSpec spec;
    const auto file = r.string("file");
    if (!file) r.fail("file", "missing (required): the reference CSV");
    spec.file = relativeTo(linesFile, *file);
    const auto q = r.string("quantity", quantities);
    if (!q && quantities.size() > 1) r.fail("quantity", "missing (required): this line has several quantities");
    spec.quantity = q.value_or(quantities.front());
    if (const auto cols = r.stringPair("columns")) {
      spec.coordColumn = cols->first;
      spec.valueColumn = cols->second;
    }
    spec.label = r.string("label").value_or("");
    const double scale = r.number("scale", 1.0);
    spec.coordScale = r.number("coord_scale", scale);
    spec.valueScale = r.number("value_scale", scale);
    spec.coordOffset = r.number("coord_offset", 0.0);
    spec.valueOffset = r.number("value_offset", 0.0);
    r.finish();
    (void)ReferenceCurve(spec);  // read now: a broken reference is an input error up front
    out.push_back(std::move(spec));
  }
  return out;
}

ProfileLine profile(TomlView& t, const fs::path& file) {
  ProfileLine p;
  p.name = lineName(t);
  p.start = t.point("start");
  p.end = t.point("end");
  if (distance(p.start, p.end) <= 0.0) t.fail("end", "must differ from start");
  p.points = t.count("points", p.points, 2);
  p.coordinate = coordinate(t, {"x", "y", "s"}, Coordinate::Y);
  p.references = references(t, file, {"u", "v", "speed", "speed_norm"});
  t.finish();
  return p;
}

std::vector<Point2> bedFromCsv(const fs::path& csv) {
  const CsvTable table = readCsv(csv);
  const bool named = table.header.size() >= 2 && table.header[0] != "col1";
  const std::size_t xi = named ? table.column("x") : 0;
  const std::size_t yi = named ? table.column("y") : 1;
  if (table.header.size() < 2) throw InputError(csv, "a bed needs two columns, x and y");
  std::vector<Point2> bed;
  for (const auto& row : table.rows) bed.push_back({row[xi], row[yi]});
  if (bed.size() < 2) throw InputError(csv, "a bed needs at least two points");
  return bed;
}

BedPressureLine bedPressure(TomlView& t, const fs::path& file) {
  BedPressureLine b;
  b.name = lineName(t);
  const bool hasCsv = t.has("csv"), hasPoints = t.has("points");
  if (hasCsv == hasPoints) t.fail(hasCsv ? "points" : "csv", "give the bed either as csv = \"file\" or as points");
  if (hasCsv) {
    b.bedSource = relativeTo(file, *t.string("csv"));
    b.bed = bedFromCsv(b.bedSource);
  } else {
    b.bedSource = file;
    b.bed = t.pointList("points", 2);
  }
  b.offsetSpacings = t.number("offset", b.offsetSpacings);
  if (b.offsetSpacings < 0.0) t.fail("offset", "must be >= 0 (in spacings, into the fluid)");
  b.fluidOnLeft = t.string("side", {"left", "right"}).value_or("left") == "left";
  if (t.has("x_range")) b.xRange = t.range("x_range");
  b.coordinate = coordinate(t, {"x", "s"}, Coordinate::X);
  b.includeWall = t.boolean("include_wall").value_or(true);
  b.references = references(t, file, {"p"});
  t.finish();
  return b;
}

SurfaceLine surface(TomlView& t, const fs::path& file) {
  SurfaceLine s;
  s.name = lineName(t);
  std::tie(s.x0, s.x1) = t.range("x");
  std::tie(s.yBottom, s.yTop) = t.range("y");
  s.stations = t.count("stations", s.stations, 2);
  s.references = references(t, file, {"elevation"});
  t.finish();
  return s;
}

GaugeLine gauge(TomlView& t, const fs::path& file) {
  GaugeLine g;
  g.name = lineName(t);
  g.x = t.requiredNumber("x");
  std::tie(g.yBottom, g.yTop) = t.range("y");
  g.bed = t.number("bed", g.yBottom);
  g.references = references(t, file, {"depth"});
  t.finish();
  return g;
}

FrontLine front(TomlView& t, const fs::path& file) {
  FrontLine f;
  f.name = lineName(t);
  f.start = t.point("start");
  f.end = t.point("end");
  if (distance(f.start, f.end) <= 0.0) t.fail("end", "must differ from start");
  f.points = t.count("points", f.points, 2);
  f.coordinate = coordinate(t, {"x", "y", "s"}, Coordinate::X);
  f.references = references(t, file, {"position"});
  t.finish();
  return f;
}

}  // namespace

LinesConfig readLinesConfig(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw InputError(file, "lines file not found");
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(file, std::to_string(e.source().begin.line) + ":" + std::to_string(e.source().begin.column) +
                               ": " + std::string(e.description()));
  }
  LinesConfig cfg;
  cfg.file = file;
  TomlView top(root, file, "");
  cfg.scene = top.string("scene").value_or(file.stem().string());
  cfg.spacing = top.number("spacing");
  if (cfg.spacing && *cfg.spacing <= 0.0) top.fail("spacing", "must be > 0 [m]");
  cfg.kernelRadius = top.number("kernel_radius", cfg.kernelRadius);
  if (cfg.kernelRadius <= 1.0) top.fail("kernel_radius", "must exceed 1 (it is r_e / spacing)");
  cfg.searchStep = top.number("search_step");
  if (cfg.searchStep && *cfg.searchStep <= 0.0) top.fail("search_step", "must be > 0 [m]");
  TomlView window = top.table("window");
  cfg.windowStart = window.number("start");
  cfg.windowEnd = window.number("end");
  window.finish();
  for (auto& t : top.tableArray("profile")) cfg.profiles.push_back(profile(t, file));
  for (auto& t : top.tableArray("bed_pressure")) cfg.bedPressures.push_back(bedPressure(t, file));
  for (auto& t : top.tableArray("surface")) cfg.surfaces.push_back(surface(t, file));
  for (auto& t : top.tableArray("gauge")) cfg.gauges.push_back(gauge(t, file));
  for (auto& t : top.tableArray("front")) cfg.fronts.push_back(front(t, file));
  top.finish();
  // Line names become file names: two lines of one name would overwrite each other.
  std::set<std::string> names;
  auto unique = [&](const std::string& n) {
    if (!names.insert(n).second) throw InputError(file, "two lines are named '" + n + "'; names must be unique");
  };
  for (const auto& l : cfg.profiles) unique(l.name);
  for (const auto& l : cfg.bedPressures) unique(l.name);
  for (const auto& l : cfg.surfaces) unique(l.name);
  for (const auto& l : cfg.gauges) unique(l.name);
  for (const auto& l : cfg.fronts) unique(l.name);
  if (cfg.empty()) throw InputError(file, "defines no lines ([[profile]], [[bed_pressure]], [[surface]], [[gauge]], [[front]])");
  return cfg;
}

}  // namespace mpsvof
