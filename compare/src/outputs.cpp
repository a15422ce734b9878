#include "outputs.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace mpsvof {

namespace fs = std::filesystem;

void writeFileAtomically(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  const fs::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  fs::rename(tmp, path);
}

std::string csvFileName(const LineResult& r) { return "lines/" + r.line + "_" + r.quantity + ".csv"; }

namespace {

std::string cell(const std::vector<double>& v, std::size_t i) {
  if (i >= v.size() || !std::isfinite(v[i])) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v[i]);
  return buf;
}

toml::table metricsTable(const Metrics& m) {
  toml::table t;
  t.insert("n", static_cast<int64_t>(m.n));
  if (m.rmse) t.insert("rmse", *m.rmse);
  if (m.nrmse) t.insert("nrmse", *m.nrmse);
  if (m.r2) t.insert("r2", *m.r2);
  if (m.maxAbsError) t.insert("max_abs_error", *m.maxAbsError);
  if (m.bias) t.insert("bias", *m.bias);
  return t;
}

toml::array numbers(const std::vector<double>& v) {
  toml::array a;
  for (double x : v) a.push_back(x);
  return a;
}

}  // namespace

std::string resultCsv(const LineResult& r) {
  std::ostringstream os;
  os << "# " << r.line << " (" << r.kind << "): " << r.label << " [" << r.unit << "] against " << r.coordinate
     << " [" << r.coordinateUnit << "]; an empty cell has no value\n";
  os << "coordinate,x,y,mps,vof,reference\n";
  for (std::size_t i = 0; i < r.coord.size(); ++i)
    os << cell(r.coord, i) << ',' << cell(r.x, i) << ',' << cell(r.y, i) << ',' << cell(r.method[kMps], i) << ','
       << cell(r.method[kVof], i) << ',' << cell(r.reference, i) << '\n';
  return os.str();
}

std::string metricsJson(const RunSummary& run, const std::vector<LineResult>& results) {
  toml::table root;
  root.insert("scene", run.scene);
  root.insert("lines_file", run.linesFile.string());
  root.insert("window", toml::table{{"start", run.start}, {"end", run.end}});
  if (run.mps.present) {
    toml::table mps{{"run", run.mps.source}, {"times", numbers(run.mps.times)},
                    {"kernel_radius_over_spacing", run.reOverSpacing}, {"n0", run.n0}};
    if (run.spacing) {
      mps.insert("spacing", *run.spacing);
      mps.insert("kernel_radius", *run.spacing * run.reOverSpacing);
    }
    mps.insert("spacing_source", run.spacingSource);
    root.insert("mps", std::move(mps));
  }
  if (run.vof.present) root.insert("vof", toml::table{{"case", run.vof.source}, {"times", numbers(run.vof.times)}});

  toml::array list;
  for (const auto& r : results) {
    toml::table e{{"line", r.line},   {"kind", r.kind},
                  {"quantity", r.quantity}, {"label", r.label},
                  {"unit", r.unit},   {"coordinate", r.coordinate},
                  {"coordinate_unit", r.coordinateUnit}, {"csv", csvFileName(r)}};
    toml::table m;
    const bool mps = !r.method[kMps].empty(), vof = !r.method[kVof].empty(), ref = !r.reference.empty();
    // With no experiment, VOF is the yardstick for MPS (the paired study of method §6).
    if (mps && vof) m.insert("mps_vs_vof", metricsTable(computeMetrics(r.method[kMps], r.method[kVof])));
    if (mps && ref) m.insert("mps_vs_reference", metricsTable(computeMetrics(r.method[kMps], r.reference)));
    if (vof && ref) m.insert("vof_vs_reference", metricsTable(computeMetrics(r.method[kVof], r.reference)));
    e.insert("metrics", std::move(m));
    if (ref) e.insert("reference", toml::table{{"label", r.referenceLabel}, {"file", r.referenceFile}});
    list.push_back(std::move(e));
  }
  root.insert("results", std::move(list));
  std::ostringstream os;
  os << toml::json_formatter{root} << '\n';
  return os.str();
}

void writeOutputs(const fs::path& out, const RunSummary& run, const std::vector<LineResult>& results) {
  for (const auto& r : results) writeFileAtomically(out / csvFileName(r), resultCsv(r));
  // metrics.json last: its presence says the CSVs it lists are complete.
  writeFileAtomically(out / "metrics.json", metricsJson(run, results));
}

}  // namespace mpsvof
