#include "wcmps/io/probe_writer.hpp"

#include "wcmps/io/atomic_file.hpp"

#include <cmath>

namespace wcmps {

ProbeWriter::ProbeWriter(const std::filesystem::path& file, const std::vector<Probe>& probes)
    : file_(file), probes_(probes), out_(file) {
  if (!out_) throw OutputError(file.string() + ": cannot create the probe file");
  out_.precision(10);
  out_ << "time";
  for (const auto& p : probes_) out_ << ',' << p.name << ".p," << p.name << ".ux," << p.name << ".uy";
  out_ << '\n';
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
  out_ << '\n';
  if (!out_) throw OutputError(file_.string() + ": cannot write probe values (disk full?)");
}

void ProbeWriter::flush() {
  out_.flush();
  if (!out_) throw OutputError(file_.string() + ": cannot write probe values (disk full?)");
}

}  // namespace wcmps
