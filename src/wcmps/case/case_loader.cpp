#include "wcmps/case/case_loader.hpp"

#include "wcmps/boundaries/outflow.hpp"
#include "wcmps/case/scene_bed.hpp"
#include "wcmps/case/scene_builder.hpp"
#include "wcmps/wall_distance.hpp"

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

// The defaults of the keys below are CaseConfig's own (case.hpp), read back here: the
// summation scheme's; a preset (readMps) chooses others.
const CaseConfig kDefaults{};

// A key whose value is one of `names` (pairs of a name and its value, in the order the
// error message lists them); absent, the name of `fallback`.
template <class E, class Names>
E choiceIn(TableReader& t, std::string_view key, E fallback, const Names& names) {
  std::vector<std::string> allowed;
  std::string fallbackName;
  for (const auto& [name, value] : names) {
    allowed.emplace_back(name);
    if (value == fallback) fallbackName = name;
  }
  const std::string got = t.string(key, fallbackName, allowed);
  for (const auto& [name, value] : names)
    if (got == name) return value;
  return fallback;  // not reached: string() accepts only the allowed names
}

template <class E>
E choice(TableReader& t, std::string_view key, E fallback, std::initializer_list<std::pair<const char*, E>> names) {
  return choiceIn(t, key, fallback, names);
}

template <class E, std::size_t N>
E choice(TableReader& t, std::string_view key, E fallback, const ChoiceNames<E, N>& names) {
  return choiceIn(t, key, fallback, names);
}

void readPhysics(TableReader t, CaseConfig& c) {
  c.density = t.positive("density", kDefaults.density);
  c.viscosity = t.positive("viscosity", kDefaults.viscosity);
  c.gravity = t.vec2("gravity", kDefaults.gravity);
  t.finish();
}

void readTurbulence(TableReader t, CaseConfig& c) {
  c.sps = choice(t, "model", kDefaults.sps, {{"sps", true}, {"none", false}});
  c.smagorinsky = t.positive("smagorinsky_constant", kDefaults.smagorinsky);
  c.wallLaw.enabled = t.boolean("wall_law", kDefaults.wallLaw.enabled);
  c.wallLaw.kappa = t.positive("kappa", kDefaults.wallLaw.kappa);
  c.wallLaw.cPlus = t.positive("c_plus", kDefaults.wallLaw.cPlus);
  t.finish();
}

// The generalized-wall preset (case.hpp, Scheme::Generalized): the keys it sets.
constexpr double kGeneralizedRadius = 3.5;          // r_e / dl of both radii
constexpr double kGeneralizedTensionFloor = 0.1;    // x rho0 U^2
constexpr double kGeneralizedVolumeRelaxation = 5.0;  // diffusion times
constexpr double kGeneralizedTensileCorrection = 0.2;  // epsilon of the artificial pressure

void readMps(TableReader t, CaseConfig& c) {
  // The scheme is a preset: it chooses the defaults of the keys below, each of which
  // may still be set on its own.
  if (t.has("scheme") && t.string("scheme") == "default")
    t.fail("scheme", std::string("\"default\" is now called \"") + nameOf(kSchemeNames, Scheme::Summation) +
                         "\" (the default scheme is \"" + nameOf(kSchemeNames, kDefaultScheme) + "\")");
  c.scheme = choice(t, "scheme", kDefaultScheme, kSchemeNames);
  const bool generalized = c.scheme == Scheme::Generalized;
  c.kernel = choice(t, "kernel", generalized ? KernelShape::Wendland : kDefaults.kernel,
                    {{"mps", KernelShape::Mps}, {"wendland", KernelShape::Wendland}});
  c.reDensity = t.number("re_number_density", generalized ? kGeneralizedRadius : kDefaults.reDensity);
  c.reLaplacian = t.number("re_laplacian", generalized ? kGeneralizedRadius : kDefaults.reLaplacian);
  for (auto [key, value] : {std::pair{"re_number_density", c.reDensity}, std::pair{"re_laplacian", c.reLaplacian}}) {
    if (!(value > 1.0)) t.fail(key, "r_e is in particle spacings and must exceed 1 (r_e > dl)");
    if (value > 10.0) t.fail(key, "r_e above 10 spacings is not a sensible MPS radius");
  }
  c.pressure.beta = t.openInterval("beta", 0.0, 1.0, kDefaults.pressure.beta);
  // The paper's preset: its wall particles on the bed line and the symmetric gradient.
  const bool paper = c.scheme == Scheme::Paper;
  c.wallLayout = choice(t, "wall_layout", paper ? WallLayout::BedLine : kDefaults.wallLayout,
                        {{"geometry", WallLayout::Geometry}, {"bed_line", WallLayout::BedLine}});
  c.integratedWalls = choice(t, "walls", kDefaults.integratedWalls, {{"particles", false}, {"integrated", true}});
  c.pressure.mirror = choice(t, "wall_mirror", kDefaults.pressure.mirror, kWallMirrorNames);
  c.pressure.mirrorGravityX = c.gravity.x(), c.pressure.mirrorGravityY = c.gravity.y();
  c.wallPressure = choice(t, "wall_pressure", generalized ? WallPressure::Fitted : kDefaults.wallPressure,
                          {{"eos", WallPressure::Eos}, {"extrapolated", WallPressure::Extrapolated},
                           {"generalized", WallPressure::Generalized}, {"fitted", WallPressure::Fitted}});
  const auto extension = wallExtensionOf(c.wallPressure);
  c.pressure.dummyPressure = extension && carriesEveryLayer(*extension);
  c.pressure.form = choice(t, "pressure_gradient", paper ? PressureGradientForm::Symmetric : kDefaults.pressure.form,
                          {{"symmetric", PressureGradientForm::Symmetric},
                           {"min", PressureGradientForm::Minimum},
                           {"difference", PressureGradientForm::Difference},
                           {"conservative", PressureGradientForm::Conservative}});
  c.pressure.corrected = t.boolean("gradient_correction", kDefaults.pressure.corrected);
  c.pressure.tensileCorrection =
      t.number("tensile_correction", generalized ? kGeneralizedTensileCorrection : kDefaults.pressure.tensileCorrection);
  if (c.pressure.tensileCorrection < 0.0) t.fail("tensile_correction", "must be >= 0 (0: off)");
  c.tension = choice(t, "negative_pressure", generalized ? Tension::Keep : kDefaults.tension,
                     {{"zero", Tension::Zero}, {"keep", Tension::Keep}, {"interior", Tension::Interior}});
  c.eos.clampNegative = c.tension == Tension::Zero;
  c.tensionFloorFraction = t.number("tension_floor", generalized ? kGeneralizedTensionFloor : kDefaults.tensionFloorFraction);
  if (c.tensionFloorFraction < 0.0) t.fail("tension_floor", "must be >= 0 (0: no limit)");
  c.wallSubdivision = static_cast<int>(t.integer("wall_subdivision", 1, 8, kDefaults.wallSubdivision));
  // A wall particle's own n counts its layer neighbours at dl/subdivision, which the
  // kernel weighs far above a lattice neighbour: its EOS pressure would be tens of kPa.
  if (c.wallSubdivision > 1 && c.wallPressure == WallPressure::Eos)
    t.fail("wall_subdivision", "needs wall_pressure = \"extrapolated\" (an EOS wall pressure reads the denser wall as compressed)");
  c.pressure.surfaceAsymmetry = t.number("surface_asymmetry", kDefaults.pressure.surfaceAsymmetry);
  if (c.pressure.surfaceAsymmetry < 0.0) t.fail("surface_asymmetry", "must be >= 0 (0: eq. (22) alone)");
  c.pressure.wallNormalOnly = choice(t, "wall_force", kDefaults.pressure.wallNormalOnly, {{"pairwise", false}, {"normal", true}});
  c.densityModel = choice(t, "density", generalized ? DensityModel::Continuity : kDefaults.densityModel,
                          {{"summation", DensityModel::Summation}, {"continuity", DensityModel::Continuity}});
  c.densityDiffusion = t.number("density_diffusion", kDefaults.densityDiffusion);
  if (c.densityDiffusion < 0.0) t.fail("density_diffusion", "must be >= 0 (0: no pressure diffusion)");
  c.diffusionInterior = choice(t, "density_diffusion_reach", kDefaults.diffusionInterior,
                               {{"all", false}, {"interior", true}});
  c.divergenceCorrection = t.boolean("divergence_correction", kDefaults.divergenceCorrection);
  c.pressure.anisotropyCorrected = c.divergenceCorrection;
  c.compressedVolumes =
      choice(t, "particle_volume", generalized || kDefaults.compressedVolumes, {{"nominal", false}, {"compressed", true}});
  c.volumeRelaxation = t.number("volume_relaxation", generalized ? kGeneralizedVolumeRelaxation : kDefaults.volumeRelaxation);
  if (c.volumeRelaxation < 0.0) t.fail("volume_relaxation", "must be >= 0 (0: off; else the relaxation time in diffusion times)");
  // An EOS wall reads its own number density, which a continuity-carried fluid pressure
  // does not share: a wall particle beside the free surface would pull the water in.
  if (c.densityModel == DensityModel::Continuity && c.wallPressure == WallPressure::Eos && !c.integratedWalls)
    t.fail("density", "\"continuity\" needs wall_pressure = \"extrapolated\", \"generalized\" or \"fitted\" (an EOS wall pressure reads its own number density)");
  if (c.divergenceCorrection && c.pressure.corrected)
    t.fail("divergence_correction", "cannot be combined with gradient_correction (both correct the pressure term with a matrix)");
  if (c.divergenceCorrection && (c.densityModel != DensityModel::Continuity || c.pressure.form != PressureGradientForm::Conservative))
    t.fail("divergence_correction", "needs density = \"continuity\" and pressure_gradient = \"conservative\" (the corrected divergence and its adjoint pressure term)");
  c.shifting = choice(t, "shifting", kDefaults.shifting, {{"none", false}, {"fickian", true}});
  c.shiftingCoefficient = t.positive("shifting_coefficient", kDefaults.shiftingCoefficient);
  c.shiftingVelocityCorrection = t.boolean("shifting_velocity_correction", kDefaults.shiftingVelocityCorrection);
  // The integrated walls' table holds the conservative gradient's pair weight (-W'/r), and
  // shifting reads the dummy particles for the walls' share of its concentration gradient.
  if (c.integratedWalls && c.pressure.form != PressureGradientForm::Conservative)
    t.fail("walls", "\"integrated\" needs pressure_gradient = \"conservative\" (the solid's share is tabulated for its pair weight)");
  if (c.integratedWalls && c.shifting) t.fail("walls", "\"integrated\" does not take shifting = \"fickian\" (shifting reads the walls from their particles)");
  const double reMax = std::max(c.reDensity, c.reLaplacian);
  const long needed = static_cast<long>(std::ceil(reMax - 1e-9)) - 1;
  c.dummyLayers = static_cast<int>(t.integer("dummy_layers", 0, 10, needed));
  t.finish();
}

void readEos(TableReader t, CaseConfig& c) {
  c.eos.rho0 = c.density;
  c.eos.gamma = t.positive("gamma", kDefaults.eos.gamma);
  const auto c0 = t.optionalPositive("c0");
  c.uMax = t.optionalPositive("u_max");
  c.soundSpeedRatio = t.optionalPositive("ratio");
  if (c0 && c.uMax) t.fail("c0", "give either c0 or u_max (with ratio), not both");
  if (c0) {
    c.eos.c0 = *c0;
  } else if (c.uMax) {
    c.eos.c0 = *c.uMax * c.soundSpeedRatio.value_or(CaseConfig::kDefaultSoundSpeedRatio);
  } else {
    t.fail("", "give the speed of sound: eos.c0, or eos.u_max (the largest flow speed) and eos.ratio (default 10)");
  }
  c.pressure.volumeCompressibility = c.compressedVolumes ? 1.0 / (c.eos.rho0 * c.eos.c0 * c.eos.c0) : 0.0;
  t.finish();
}

void readTime(TableReader t, CaseConfig& c) {
  c.endTime = t.positive("end_time");
  const TimeStepSettings defaults = c.scheme == Scheme::Paper ? TimeStepSettings::paper() : TimeStepSettings{};
  c.timeControl.courant = t.positive("courant", defaults.courant);
  if (c.timeControl.courant > 10.0) t.fail("courant", "a Courant number above 10 is not a time step");
  c.timeControl.courantSpeed = choice(t, "courant_speed", defaults.courantSpeed,
                                      {{"sound", CourantSpeed::Sound}, {"sound_plus_flow", CourantSpeed::SoundPlusFlow}});
  c.timeControl.viscousFactor = t.positive("viscous_factor", defaults.viscousFactor);
  c.timeControl.accelerationFactor = t.positive("acceleration_factor", defaults.accelerationFactor);
  c.timeControl.maxDt = t.positive("max_dt", defaults.maxDt);
  c.outputInterval = t.positive("output_interval", c.endTime / 20.0);
  c.probeInterval = t.positive("probe_interval", c.outputInterval / 10.0);
  c.checkpointInterval = t.number("checkpoint_interval", kDefaults.checkpointInterval);
  if (c.checkpointInterval < 0.0) t.fail("checkpoint_interval", "must be positive (or 0: no checkpoints)");
  t.finish();
}

void readWalls(std::vector<TableReader> tables, CaseConfig& c) {
  for (auto& t : tables) {
    WallSpec w;
    w.name = t.string("name", "wall");
    w.points = t.vec2List("points", 2);
    w.fluidOnLeft = choice(t, "fluid_side", w.fluidOnLeft, {{"left", true}, {"right", false}});
    for (std::size_t i = 1; i < w.points.size(); ++i)
      if ((w.points[i] - w.points[i - 1]).norm() < 1e-12) t.fail("points", "two consecutive points coincide");
    t.finish();
    c.walls.push_back(std::move(w));
  }
}

void readFluid(std::vector<TableReader> tables, CaseConfig& c, const Box& walls) {
  const WallDistance wallDistance(c.walls);
  for (auto& t : tables) {
    FluidBlock b;
    b.min = t.vec2("min");
    b.max = t.vec2("max");
    b.velocity = t.vec2("velocity", b.velocity);
    b.clipToWalls = t.boolean("clip_to_walls", b.clipToWalls);
    b.hydrostatic = t.boolean("hydrostatic", b.hydrostatic);
    if (!(b.max.x() > b.min.x() && b.max.y() > b.min.y())) t.fail("max", "the fluid block must have max > min in x and y");
    // Fluid outside the walls: any part of the block on the solid side of a wall
    // (sampled on a 21 x 21 grid), or beyond the walls' horizontal extent.
    const double tol = 1e-9 + 0.5 * c.spacing;
    if (b.min.x() < walls.min.x() - tol || b.max.x() > walls.max.x() + tol)
      t.fail("min", "fluid outside the walls: the block reaches beyond the walls' extent in x");
    for (int a = 0; a <= 20 && !b.clipToWalls; ++a)
      for (int k = 0; k <= 20; ++k) {
        const Vec2 q = b.min + (b.max - b.min).cwiseProduct(Vec2(a / 20.0, k / 20.0));
        if (wallDistance.fluidSide(q) < -tol)
          t.fail("min", "fluid outside the walls: part of the block lies behind a wall (the solid side)");
      }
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

void readInlet(TableReader t, CaseConfig& c) {
  const InletSpec& d = kDefaults.inlet;
  InletSpec& in = c.inlet;
  in.type = choice(t, "type", d.type, {{"none", InletType::None}, {"buffer", InletType::Buffer}, {"fixed", InletType::Fixed}});
  if (in.type == InletType::None) {
    t.finish();
    return;
  }
  in.x = t.number("x");
  in.bed = t.number("bed");
  in.mode = choice(t, "mode", d.mode, {{"depth", InletMode::DepthVelocity}, {"discharge", InletMode::Discharge}});
  in.depth = t.positive("depth");
  if (in.depth < c.spacing) t.fail("depth", "the inlet depth must be at least one particle spacing");
  if (in.mode == InletMode::DepthVelocity) {
    in.velocity = t.positive("velocity");
    in.discharge = in.velocity * in.depth;
  } else {
    in.discharge = t.positive("discharge");
    in.velocity = in.discharge / in.depth;
    if (in.type == InletType::Fixed) t.fail("mode", "the fixed-particle inlet takes a depth and a velocity (mode = \"depth\")");
  }
  in.profile = choice(t, "profile", d.profile, {{"uniform", InletProfile::Uniform}, {"power", InletProfile::Power}});
  in.powerExponent = t.positive("power_exponent", d.powerExponent);
  in.layers = static_cast<int>(t.integer("layers", 1, 20, static_cast<long>(std::ceil(c.reLaplacian - 1e-9))));
  in.depthGaugeOffset = t.positive("depth_gauge_offset", 5.0 * c.spacing);
  in.depthRelaxation = t.positive("depth_relaxation", d.depthRelaxation);
  in.minGap = t.number("min_gap", d.minGap);
  // The paper's scheme starts at full speed.
  in.rampTime = t.number("ramp_time", c.scheme == Scheme::Paper ? 0.0 : d.rampTime);
  if (!(in.rampTime >= 0.0)) t.fail("ramp_time", "must be >= 0 (s)");
  if (in.minGap < 0.0 || in.minGap > 1.0) t.fail("min_gap", "the free room a new particle needs is between 0 and 1 spacing");
  t.finish();
}

void readOutlet(TableReader t, CaseConfig& c) {
  const OutletSpec& d = kDefaults.outlet;
  OutletSpec& out = c.outlet;
  out.type = choice(t, "type", d.type, {{"none", OutletType::None}, {"free", OutletType::Free}, {"depth", OutletType::Depth}});
  if (out.type == OutletType::None) {
    t.finish();
    return;
  }
  out.x = t.number("x");
  if (c.inlet.type != InletType::None && !(out.x > c.inlet.x + 2.0 * c.spacing))
    t.fail("x", "the outlet must lie downstream of the inlet (outlet.x > inlet.x)");
  if (out.type == OutletType::Free) {
    out.sinkY = t.number("sink_y", d.sinkY);
  } else {
    out.bed = t.number("bed");
    out.depth = t.positive("depth");
  }
  t.finish();
}

void readGauges(std::vector<TableReader> tables, CaseConfig& c) {
  for (auto& t : tables) {
    Gauge g;
    g.name = t.string("name");
    if (g.name.empty() || g.name.find_first_of(",\" \t\n") != std::string::npos)
      t.fail("name", "gauge names are non-empty and hold no commas, quotes or spaces (they name CSV columns)");
    g.x = t.number("x");
    if (g.x < c.domain.min.x() || g.x > c.domain.max.x()) t.fail("x", "gauge outside the domain");
    t.finish();
    c.gauges.push_back(g);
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
  return count + static_cast<double>(c.storageParticles);
}

}  // namespace

namespace {
CaseConfig loadCaseTable(toml::table root, const std::string& file, const std::vector<std::string>& overrides);
}  // namespace

CaseConfig loadCase(const std::string& file, const std::vector<std::string>& overrides) {
  return loadCaseTable(parseToml(file), file, overrides);
}

CaseConfig loadCaseText(std::string_view text, const std::string& name, const std::vector<std::string>& overrides) {
  try {
    return loadCaseTable(toml::parse(text, name), name, overrides);
  } catch (const toml::parse_error& e) {
    throw CaseError(locate(name, e.source(), "", std::string("not valid TOML: ") + std::string(e.description())));
  }
}

namespace {
// [storage]: the pool the inlet draws from and the outlet returns to; by default half the
// initial fluid, at least 2,000, where the case has an open boundary.
void readStorage(TableReader storage, CaseConfig& c) {
  double fluidEstimate = 0.0;
  for (const auto& b : c.fluid) fluidEstimate += (b.max - b.min).prod() / (c.spacing * c.spacing);
  const bool open = c.inlet.type != InletType::None || c.outlet.type != OutletType::None;
  // Held to the particle limit before the cast: a fluid block far larger than its spacing
  // (refused later, by the particle count) must not overflow a long here.
  const double half = std::min(0.5 * fluidEstimate, static_cast<double>(kMaxParticles));
  const long fallback = open ? std::max(2000L, static_cast<long>(half)) : 0L;
  c.storageParticles = storage.integer("particles", 0, static_cast<long>(kMaxParticles), fallback);
  c.storageSource = storage.locationOf("particles");
  if (c.inlet.type != InletType::None && c.storageParticles == 0)
    storage.fail("particles", "an inlet needs a storage pool to draw particles from");
  storage.finish();
}

// [domain]: by default the walls' extent (wallBox) and the open boundaries' zones with
// their dummy layers, plus room to splash upward; leaving it is an instability.
void readDomain(TableReader domain, CaseConfig& c, const Box& wallBox) {
  const double margin = (c.dummyLayers + 2) * c.spacing;
  Box room = wallBox;
  if (c.inlet.type != InletType::None) {
    room.min.x() = std::min(room.min.x(), c.inlet.x - (c.inlet.layers + 1) * c.spacing);
    room.max.y() = std::max(room.max.y(), c.inlet.bed + 2.0 * c.inlet.depth);
  }
  if (c.outlet.type != OutletType::None) {
    room.max.x() = std::max(room.max.x(), c.outlet.x + c.spacing);
    if (std::isfinite(c.outlet.sinkY)) room.min.y() = std::min(room.min.y(), c.outlet.sinkY - c.spacing);
  }
  c.domain.min = domain.vec2("min", room.min - Vec2::Constant(margin));
  c.domain.max = domain.vec2("max", Vec2(room.max.x() + margin, room.max.y() + std::max(margin, 0.5 * (room.max.y() - room.min.y()))));
  if (!(c.domain.max.x() > c.domain.min.x() && c.domain.max.y() > c.domain.min.y())) domain.fail("max", "must exceed domain.min");
  domain.finish();
}

// [averaging]: the window the study scores; a run shortened from the command line keeps
// what is left of it.
void readAveraging(TableReader averaging, CaseConfig& c) {
  if (averaging.has("start") || averaging.has("end")) {
    const double start = averaging.number("start"), end = averaging.number("end", c.endTime);
    if (!(start >= 0.0 && end > start)) averaging.fail("start", "the averaging window needs 0 <= start < end");
    if (start < c.endTime) c.averagingWindow = std::pair{start, std::min(end, c.endTime)};
  }
  averaging.finish();
}

CaseConfig loadCaseTable(toml::table root, const std::string& file, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) applyOverride(root, o);

  CaseConfig c;
  c.file = file;
  {
    // What a checkpoint must match: the case as resolved, less what a restart may change.
    toml::table canonical = root;
    if (toml::table* time = canonical["time"].as_table()) {
      time->erase("end_time");
      time->erase("checkpoint_interval");
    }
    std::ostringstream text;
    text << canonical;
    c.canonical = text.str();
  }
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
  const double U = c.flowSpeedScale();
  c.eos.tensionFloor = c.tensionFloorFraction * c.density * U * U;
  readTime(top.table("time"), c);
  readWalls(top.tableArray("walls"), c);
  readBed(top.table("bed"), c);
  readMesh(top.table("mesh"), c);
  if (c.walls.empty()) top.fail("walls", "at least one [[walls]] polyline (or a [bed]) is required");
  Box wallBox = boundingBox(c.walls);
  readFluid(top.tableArray("fluid"), c, wallBox);
  if (c.fluid.empty()) top.fail("fluid", "at least one [[fluid]] block is required");
  readInlet(top.table("inlet"), c);
  readOutlet(top.table("outlet"), c);
  c.inlet.rowShift = c.outlet.rowShift = c.cellShift();
  // The outlet wall stands three outlet depths high, whatever the other walls do.
  if (c.outlet.type == OutletType::Depth) {
    c.walls.push_back(outletWall(c.outlet, c.outlet.bed + 3.0 * c.outlet.depth));
    wallBox = boundingBox(c.walls);
  }
  readStorage(top.table("storage"), c);
  readDomain(top.table("domain"), c, wallBox);
  readProbes(top.tableArray("probes"), c);
  readGauges(top.tableArray("gauges"), c);
  readAveraging(top.table("averaging"), c);
  top.finish();

  const double cells = (c.domain.max - c.domain.min).prod() / std::pow(c.spacing * std::max(c.reDensity + 1.0, c.reLaplacian), 2);
  const double particles = estimatedParticles(c);
  if (particles > kMaxParticles || cells > kMaxCells) {
    std::ostringstream why;
    const Vec2 extent = c.domain.max - c.domain.min;
    if (particles > kMaxParticles)
      why << "the case asks for about " << particles << " particles (limit " << kMaxParticles << ")";
    else  // the domain grows with the walls, the open boundaries' zones and an inlet's depth
      why << "the domain, " << extent.x() << " m by " << extent.y() << " m, holds about " << cells
          << " neighbour cells at this spacing (limit " << kMaxCells << ")";
    why << "; refused before allocating";
    throw CaseError(locate(file, root["particles"].node() ? root["particles"]["spacing"].node()->source()
                                                          : root.source(),
                           "particles.spacing", why.str()));
  }
  if (c.outputInterval > c.endTime) c.outputInterval = c.endTime;
  return c;
}
}  // namespace

}  // namespace wcmps
