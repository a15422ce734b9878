#include "wcmps/io/probe_writer.hpp"

#include "wcmps/io/atomic_file.hpp"

#include <algorithm>
#include <string>
#include <cmath>
#include <limits>
#include <sstream>

namespace wcmps {

namespace {
constexpr int kDigits = 10;  // significant digits of every value in probes.csv

// A time as the file prints it.
std::string printedTime(double time) {
  std::ostringstream s;
  s.precision(kDigits);
  s << time;
  return s.str();
}
}  // namespace

double surfaceElevation(const Particles& ps, double x, double spacing) {
  const double top = ps.topFluidY(x, spacing);
  return std::isfinite(top) ? top + 0.5 * spacing : std::numeric_limits<double>::quiet_NaN();
}

ProbeWriter::ProbeWriter(const std::filesystem::path& file, const std::vector<Probe>& probes,
                         const std::vector<Gauge>& gauges, double spacing, double resumeAfter)
    : file_(file), probes_(probes), gauges_(gauges), spacing_(spacing) {
  std::string header = "time";
  for (const auto& p : probes_) header += "," + p.name + ".p," + p.name + ".ux," + p.name + ".uy";
  for (const auto& g : gauges_) header += "," + g.name + ".eta";
  std::vector<std::string> kept;
  if (resumeAfter >= 0.0) {
    // A restart keeps what was sampled up to its checkpoint; later rows are redone. The
    // rows' times are printed rounded (kDigits), so they are held to the checkpoint's
    // time rounded the same way: a row of the checkpoint's own step reads as that, the next
    // row is a whole step later.
    const double cut = std::stod(printedTime(resumeAfter));
    std::ifstream old(file);
    std::string line;
    if (std::getline(old, line) && line == header)
      while (std::getline(old, line))
        if (!line.empty() && std::stod(line.substr(0, line.find(','))) <= cut) kept.push_back(line);
  }
  out_.open(file, std::ios::trunc);
  if (!out_) throw OutputError(file.string() + ": cannot create the probe file");
  out_.precision(kDigits);
  out_ << header << '\n';
  for (const auto& line : kept) out_ << line << '\n';
}

void ProbeWriter::write(double time, const Particles& ps, const NeighbourGrid& grid, double re) {
  out_ << time;
  for (const auto& probe : probes_) {
    const PointSample s = interpolateAt(ps, grid, probe.position, re);
    for (double value : {s.p, s.u, s.v}) {
      out_ << ',';
      if (std::isfinite(value)) out_ << value;
    }
  }
  for (const auto& gauge : gauges_) {
    const double eta = surfaceElevation(ps, gauge.x, spacing_);
    out_ << ',';
    if (std::isfinite(eta)) out_ << eta;
  }
  out_ << '\n';
  if (!out_) throw OutputError(file_.string() + ": cannot write probe values (disk full?)");
}

void ProbeWriter::flush() {
  out_.flush();
  if (!out_) throw OutputError(file_.string() + ": cannot write probe values (disk full?)");
}

}  // namespace wcmps
