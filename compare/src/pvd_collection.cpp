#include "pvd_collection.hpp"

#include "error.hpp"

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace mpsvof {

std::vector<PvdEntry> readPvd(const std::filesystem::path& pvd) {
  namespace pt = boost::property_tree;
  if (!std::filesystem::is_regular_file(pvd)) throw InputError(pvd, "particle collection not found");
  pt::ptree tree;
  try {
    pt::read_xml(pvd.string(), tree);
  } catch (const pt::xml_parser_error& e) {
    throw InputError(pvd, "not readable as XML: " + e.message() + " (line " + std::to_string(e.line()) + ")");
  }
  const auto type = tree.get_optional<std::string>("VTKFile.<xmlattr>.type");
  const auto collection = tree.get_child_optional("VTKFile.Collection");
  if (!type || *type != "Collection" || !collection)
    throw InputError(pvd, "not a ParaView collection (<VTKFile type=\"Collection\"><Collection>)");
  std::vector<PvdEntry> entries;
  for (const auto& [tag, node] : *collection) {
    if (tag != "DataSet") continue;
    const auto ts = node.get_optional<std::string>("<xmlattr>.timestep");
    const auto file = node.get_optional<std::string>("<xmlattr>.file");
    if (!ts || !file) throw InputError(pvd, "a <DataSet> lacks its timestep or file attribute");
    PvdEntry e;
    const auto [ptr, ec] = std::from_chars(ts->data(), ts->data() + ts->size(), e.time);
    if (ec != std::errc() || ptr != ts->data() + ts->size() || !std::isfinite(e.time))
      throw InputError(pvd, "timestep '" + *ts + "' is not a number");
    const std::filesystem::path f(*file);
    e.file = f.is_absolute() ? f : pvd.parent_path() / f;
    entries.push_back(std::move(e));
  }
  if (entries.empty()) throw InputError(pvd, "the collection lists no data sets");
  std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  return entries;
}

}  // namespace mpsvof
