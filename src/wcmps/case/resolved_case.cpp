#include "wcmps/case/resolved_case.hpp"

#include "wcmps/operator_constants.hpp"
#include "wcmps/time_step.hpp"

#include <toml++/toml.h>

#include <sstream>

namespace wcmps {

namespace {
constexpr Kind kKinds[] = {Kind::Fluid, Kind::Wall, Kind::Dummy, Kind::InflowBuffer, Kind::InflowFixed, Kind::Storage};

// What the scheme's pressure, walls and kernel resolved to, in one line.
std::string schemeSummary(const CaseConfig& c) {
  std::string out = nameOf(kSchemeNames, c.scheme);
  out += c.densityModel == DensityModel::Continuity ? ": pressure evolved (continuity)" : ": pressure from n (EOS)";
  out += c.kernel == KernelShape::Wendland ? ", Wendland weight" : ", MPS weight";
  if (!c.integratedWalls) {
    const auto extension = wallExtensionOf(c.wallPressure);
    out += extension ? ", wall particles with the fluid's extrapolated pressure" : ", wall particles with their EOS pressure";
  }
  return out;
}

// The first step's, from the particles as laid out (the run adapts it from there).
TimeStep firstTimeStep(const CaseConfig& c, const Particles& ps) {
  return chooseTimeStep(c.timeControl, c.spacing, c.eos.c0, FlowMaxima{ps.largestFluidSpeed(), c.viscosity, 0.0});
}
}  // namespace

std::string describeResolvedCaseJson(const CaseConfig& c, const Particles& ps) {
  const OperatorConstants k = operatorConstants(c);
  const TimeStep dt = firstTimeStep(c, ps);
  toml::table counts;
  for (Kind kind : kKinds) counts.insert(kindName(kind), static_cast<std::int64_t>(ps.count(kind)));
  counts.insert("total", static_cast<std::int64_t>(ps.size()));
  toml::table out{
      {"case", c.name},
      {"case_file", c.file.string()},
      {"scheme", std::string(nameOf(kSchemeNames, c.scheme))},
      {"particles", counts},
      {"spacing", c.spacing},
      {"re_density", k.reDensity},
      {"re_laplacian", k.reLaplacian},
      {"n0_density", k.density.n0},
      {"n0_laplacian", k.laplacian.n0},
      {"lambda", k.laplacian.lambda},
      {"dummy_layers", static_cast<std::int64_t>(c.dummyLayers)},
      {"beta", c.pressure.beta},
      {"c0", c.eos.c0},
      {"eos_stiffness", c.eos.stiffness()},
      {"gamma", c.eos.gamma},
      {"dt", dt.dt},
      {"dt_bound", std::string(boundName(dt.bound))},
      {"courant", c.timeControl.courant},
      {"courant_speed", std::string(c.timeControl.courantSpeed == CourantSpeed::Sound ? "c0" : "c0+|u|max")},
      {"turbulence", std::string(c.sps ? "sps" : "none")},
      {"end_time", c.endTime},
      {"output_interval", c.outputInterval},
      {"probe_interval", c.probeInterval},
  };
  if (c.uMax) {
    out.insert("u_max", *c.uMax);
    out.insert("sound_speed_ratio", c.soundSpeedRatio.value_or(CaseConfig::kDefaultSoundSpeedRatio));
  }
  if (c.sps) out.insert("smagorinsky", c.smagorinsky);
  if (c.inlet.type != InletType::None) {
    toml::table inlet{{"type", std::string(c.inlet.type == InletType::Buffer ? "buffer" : "fixed")},
                      {"x", c.inlet.x},
                      {"layers", static_cast<std::int64_t>(c.inlet.layers)}};
    if (c.inlet.mode == InletMode::Discharge) {
      inlet.insert("mode", "discharge");
      inlet.insert("discharge", c.inlet.discharge);
    } else {
      inlet.insert("mode", "depth");
      inlet.insert("depth", c.inlet.depth);
      inlet.insert("velocity", c.inlet.velocity);
    }
    out.insert("inlet", inlet);
  }
  if (c.outlet.type != OutletType::None)
    out.insert("outlet", toml::table{{"type", std::string(c.outlet.type == OutletType::Free ? "free" : "depth")}, {"x", c.outlet.x}});
  std::ostringstream text;
  text << toml::json_formatter{out} << '\n';
  return text.str();
}

std::string describeResolvedCase(const CaseConfig& c, const Particles& ps) {
  const OperatorConstants k = operatorConstants(c);
  const TimeStep dt = firstTimeStep(c, ps);
  std::ostringstream out;
  out.precision(6);
  out << "case            " << c.name << " (" << c.file.string() << ")\n";
  out << "particles       " << ps.size() << " total:";
  for (Kind kind : kKinds)
    if (kind <= Kind::Dummy || ps.count(kind) > 0) out << ' ' << kindName(kind) << ' ' << ps.count(kind);
  out << "\nscheme          " << schemeSummary(c);
  out << "\nspacing dl      " << c.spacing << " m\n";
  out << "r_e             " << c.reDensity << " dl = " << k.reDensity << " m (number density, gradient); "
      << c.reLaplacian << " dl = " << k.reLaplacian << " m (Laplacian)\n";
  out << "n0              " << k.density.n0 << " (r_e density), " << k.laplacian.n0 << " (r_e Laplacian)\n";
  out << "lambda          " << k.laplacian.lambda << " m^2 = " << k.laplacian.lambda / (c.spacing * c.spacing) << " dl^2\n";
  if (c.integratedWalls)
    out << "walls           integrated over the solid (no wall particles), " << nameOf(kWallMirrorNames, c.pressure.mirror)
        << " mirror\n";
  else out << "dummy layers    " << c.dummyLayers << "\n";
  out << "beta            " << c.pressure.beta << "\n";
  out << "c0              " << c.eos.c0 << " m/s";
  if (c.uMax) out << " (u_max " << *c.uMax << " m/s x ratio " << c.soundSpeedRatio.value_or(CaseConfig::kDefaultSoundSpeedRatio) << ")";
  out << "\nEOS stiffness   " << c.eos.stiffness() << " Pa (gamma " << c.eos.gamma << ")\n";
  out << "dt              " << dt.dt << " s, set by the " << boundName(dt.bound) << " bound (Courant "
      << c.timeControl.courant << " on "
      << (c.timeControl.courantSpeed == CourantSpeed::Sound ? "c0" : "c0 + |u|max") << ")\n";
  out << "turbulence      " << (c.sps ? "Smagorinsky SPS, C_s = " + std::to_string(c.smagorinsky) : std::string("none")) << "\n";
  if (c.inlet.type != InletType::None)
    out << "inlet           " << (c.inlet.type == InletType::Buffer ? "buffer zone" : "fixed particles") << " at x = " << c.inlet.x
        << ", " << c.inlet.layers << " layers, "
        << (c.inlet.mode == InletMode::Discharge ? "discharge q = " + std::to_string(c.inlet.discharge) + " m^2/s, depth free"
                                                  : "depth " + std::to_string(c.inlet.depth) + " m, velocity " + std::to_string(c.inlet.velocity) + " m/s")
        << "\n";
  if (c.outlet.type != OutletType::None)
    out << "outlet          " << (c.outlet.type == OutletType::Free ? "free outflow past x = " : "depth-controlled wall at x = ") << c.outlet.x
        << "\n";
  out << "end time        " << c.endTime << " s, output every " << c.outputInterval << " s, probes every "
      << c.probeInterval << " s\n";
  return out.str();
}

}  // namespace wcmps
