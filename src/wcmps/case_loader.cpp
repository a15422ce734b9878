#include "wcmps/case_loader.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace wcmps {

namespace {

Box boundingBox(const std::vector<WallSpec>& walls) {
  Box box{Vec2::Constant(INFINITY), Vec2::Constant(-INFINITY)};
  for (const auto& w : walls)
    for (const auto& p : w.points) {
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    }
  return box;
}

void readParticles(TableReader t, CaseConfig& c) {
  c.spacing = t.positive("spacing");
  c.latticeOrigin = t.vec2("lattice_origin", Vec2::Zero());
  t.finish();
}

void readPhysics(TableReader t, CaseConfig& c) {
  c.density = t.positive("density", 1000.0);
  c.viscosity = t.positive("viscosity", 1.0e-6);
  c.gravity = t.vec2("gravity", Vec2(0.0, -9.81));
  t.finish();
}

void readTurbulence(TableReader t, CaseConfig& c) {
  c.sps = t.string("model", "sps", {"sps", "none"}) == "sps";
  c.smagorinsky = t.positive("smagorinsky_constant", 0.18);
  t.finish();
}

void readMps(TableReader t, CaseConfig& c) {
  c.reDensity = t.number("re_number_density", 2.1);
  c.reLaplacian = t.number("re_laplacian", 3.1);
  for (auto [key, value] : {std::pair{"re_number_density", c.reDensity}, std::pair{"re_laplacian", c.reLaplacian}}) {
    if (!(value > 1.0)) t.fail(key, "r_e is in particle spacings and must exceed 1 (r_e > dl)");
    if (value > 10.0) t.fail(key, "r_e above 10 spacings is not a sensible MPS radius");
  }
  c.beta = t.openInterval("beta", 0.0, 1.0, 0.97);
  const std::string form = t.string("pressure_gradient", "symmetric", {"symmetric", "min", "difference"});
  c.gradientForm = form == "min"        ? PressureGradientForm::Minimum
                   : form == "symmetric" ? PressureGradientForm::Symmetric
                                         : PressureGradientForm::Difference;
  c.eos.clampNegative = t.string("negative_pressure", "zero", {"zero", "keep"}) == "zero";
  const double reMax = std::max(c.reDensity, c.reLaplacian);
  const long needed = static_cast<long>(std::ceil(reMax - 1e-9)) - 1;
  c.dummyLayers = static_cast<int>(t.integer("dummy_layers", 0, 10, needed));
  t.finish();
}

void readEos(TableReader t, CaseConfig& c) {
  c.eos.rho0 = c.density;
  c.eos.gamma = t.positive("gamma", 7.0);
  const auto c0 = t.optionalPositive("c0");
  c.uMax = t.optionalPositive("u_max");
  c.soundSpeedRatio = t.optionalPositive("ratio");
  if (c0 && c.uMax) t.fail("c0", "give either c0 or u_max (with ratio), not both");
  if (c0) {
    c.eos.c0 = *c0;
  } else if (c.uMax) {
    c.eos.c0 = *c.uMax * c.soundSpeedRatio.value_or(10.0);
  } else {
    t.fail("", "give the speed of sound: eos.c0, or eos.u_max (the largest flow speed) and eos.ratio (default 10)");
  }
  t.finish();
}

void readTime(TableReader t, CaseConfig& c) {
  c.endTime = t.positive("end_time");
  c.timeControl.courant = t.positive("courant", 0.2);
  if (c.timeControl.courant > 10.0) t.fail("courant", "a Courant number above 10 is not a time step");
  c.timeControl.viscousFactor = t.positive("viscous_factor", 0.125);
  c.timeControl.accelerationFactor = t.positive("acceleration_factor", 0.25);
  c.timeControl.maxDt = t.positive("max_dt", 1.0e-3);
  c.outputInterval = t.positive("output_interval", c.endTime / 20.0);
  c.probeInterval = t.positive("probe_interval", c.outputInterval / 10.0);
  t.finish();
}

void readWalls(std::vector<TableReader> tables, CaseConfig& c) {
  for (auto& t : tables) {
    WallSpec w;
    w.name = t.string("name", "wall");
    w.points = t.vec2List("points", 2);
    w.fluidOnLeft = t.string("fluid_side", "left", {"left", "right"}) == "left";
    for (std::size_t i = 1; i < w.points.size(); ++i)
      if ((w.points[i] - w.points[i - 1]).norm() < 1e-12) t.fail("points", "two consecutive points coincide");
    t.finish();
    c.walls.push_back(std::move(w));
  }
}

void readFluid(std::vector<TableReader> tables, CaseConfig& c, const Box& walls) {
  for (auto& t : tables) {
    FluidBlock b;
    b.min = t.vec2("min");
    b.max = t.vec2("max");
    b.velocity = t.vec2("velocity", Vec2::Zero());
    if (!(b.max.x() > b.min.x() && b.max.y() > b.min.y())) t.fail("max", "the fluid block must have max > min in x and y");
    const double tol = 1e-9 + 0.5 * c.spacing;
    if (b.min.x() < walls.min.x() - tol || b.max.x() > walls.max.x() + tol || b.min.y() < walls.min.y() - tol ||
        b.max.y() > walls.max.y() + tol)
      t.fail("min", "fluid outside the walls: the block must lie within the walls' extent");
    t.finish();
    c.fluid.push_back(b);
  }
}

void readProbes(std::vector<TableReader> tables, CaseConfig& c) {
  for (auto& t : tables) {
    Probe p;
    p.name = t.string("name");
    if (p.name.empty() || p.name.find_first_of(",\" \t\n") != std::string::npos)
      t.fail("name", "probe names are non-empty and hold no commas, quotes or spaces (they name CSV columns)");
    p.position = t.vec2("position");
    if (!c.domain.contains(p.position.x(), p.position.y())) t.fail("position", "probe outside the domain");
    t.finish();
    c.probes.push_back(p);
  }
}

double estimatedParticles(const CaseConfig& c) {
  double count = 0.0;
  for (const auto& b : c.fluid) count += (b.max - b.min).prod() / (c.spacing * c.spacing);
  for (const auto& w : c.walls) {
    double length = 0.0;
    for (std::size_t i = 1; i < w.points.size(); ++i) length += (w.points[i] - w.points[i - 1]).norm();
    count += (length / c.spacing + 2.0) * (1.0 + c.dummyLayers);
  }
  return count;
}

}  // namespace

CaseConfig loadCase(const std::string& file, const std::vector<std::string>& overrides) {
  toml::table root = parseToml(file);
  for (const auto& o : overrides) applyOverride(root, o);

  CaseConfig c;
  c.file = file;
  TableReader top(root, file, "");
  c.name = top.string("name", std::filesystem::path(file).stem().string());
  if (c.name.empty() || c.name.find_first_of("/\\ \t\n") != std::string::npos || c.name == "." || c.name == "..")
    top.fail("name", "the case name becomes a directory name: no slashes or spaces");
  (void)top.string("description", "");

  readParticles(top.table("particles"), c);
  readPhysics(top.table("physics"), c);
  readTurbulence(top.table("turbulence"), c);
  readMps(top.table("mps"), c);
  readEos(top.table("eos"), c);
  readTime(top.table("time"), c);
  readWalls(top.tableArray("walls"), c);
  if (c.walls.empty()) top.fail("walls", "at least one [[walls]] polyline is required");
  const Box wallBox = boundingBox(c.walls);
  readFluid(top.tableArray("fluid"), c, wallBox);
  if (c.fluid.empty()) top.fail("fluid", "at least one [[fluid]] block is required");

  // The domain: the walls' extent with their dummy layers, plus room to splash
  // upward; leaving it is an instability.
  TableReader domain = top.table("domain");
  const double margin = (c.dummyLayers + 2) * c.spacing;
  c.domain.min = domain.vec2("min", wallBox.min - Vec2::Constant(margin));
  c.domain.max = domain.vec2("max", Vec2(wallBox.max.x() + margin, wallBox.max.y() + std::max(margin, 0.5 * (wallBox.max.y() - wallBox.min.y()))));
  if (!(c.domain.max.x() > c.domain.min.x() && c.domain.max.y() > c.domain.min.y())) domain.fail("max", "must exceed domain.min");
  domain.finish();
  readProbes(top.tableArray("probes"), c);
  top.finish();

  const double cells = (c.domain.max - c.domain.min).prod() / std::pow(c.spacing * std::max(c.reDensity + 1.0, c.reLaplacian), 2);
  const double particles = estimatedParticles(c);
  if (particles > kMaxParticles || cells > 2.0e8) {
    std::ostringstream why;
    why << "the case asks for about " << particles << " particles (limit " << kMaxParticles
        << "); refused before allocating";
    throw CaseError(locate(file, root["particles"].node() ? root["particles"]["spacing"].node()->source()
                                                          : root.source(),
                           "particles.spacing", why.str()));
  }
  if (c.outputInterval > c.endTime) c.outputInterval = c.endTime;
  return c;
}

}  // namespace wcmps
