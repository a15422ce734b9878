#include "scenes.hpp"

#include <cmath>
#include <numbers>

namespace synth {

double smoothSurface(double x) { return 0.5 + 0.1 * std::sin(std::numbers::pi * x); }

Scene smoothScene() {
  Scene s;
  s.surface = [](double x, double) { return smoothSurface(x); };
  s.u = [](double, double y, double t) { return 0.5 + y + 0.2 * (t - 0.2); };
  s.v = [](double x, double, double) { return 0.2 * x - 0.1; };
  return s;
}

Prepared prepareSmooth(const std::string& name, MpsOptions mpsOptions, FoamOptions vofOptions) {
  Prepared p;
  p.dir = freshDir(name);
  p.mps = p.dir / "run";
  p.vof = p.dir / "case";
  p.lines = p.dir / "synthetic.toml";
  p.out = p.dir / "out";
  const Scene s = smoothScene();
  writeMpsRun(p.mps, s, {0.1, 0.2, 0.3}, mpsOptions);
  writeFoamCase(p.vof, s, {0.1, 0.2, 0.3}, vofOptions);

  // The bed as `wcmps geometry --csv` prints it, and references: u offset by
  // +0.05 m/s, the exact pressure at the sampled points, the exact surface in
  // normalised form (x' = (x - 0.1) / 0.5, y' = (f - 0.2) / 0.5).
  std::vector<std::pair<double, double>> bed, uRef, pRef, fRef;
  for (int i = 0; i <= 36; ++i) bed.emplace_back(0.05 + 0.025 * i, 0.0);
  for (int i = 0; i <= 70; ++i) uRef.emplace_back(0.01 * i, 0.5 + 0.01 * i + 0.05);
  for (const auto& [x, y] : bed) pRef.emplace_back(x, s.rho * s.g * (smoothSurface(x) - 0.01));
  for (int i = 0; i <= 80; ++i) {
    const double x = 0.1 + 0.01 * i;
    fRef.emplace_back((x - 0.1) / 0.5, (smoothSurface(x) - 0.2) / 0.5);
  }
  writeCsv(p.dir / "bed.csv", "x,y", bed);
  writeCsv(p.dir / "u_ref.csv", "y,u", uRef);
  writeCsv(p.dir / "p_ref.csv", "x,p", pRef);
  writeCsv(p.dir / "surface_ref.csv", "x_over_L,y_over_L", fRef);
  writeText(p.lines, R"toml(# Synthetic scene of the compare tests.
scene = "synthetic"

[window]          # includes time 0: the VOF initial condition must be skipped
start = 0.0
end = 0.3

[[profile]]
name = "station"
start = [0.307, 0.01]
end = [0.307, 0.7]
points = 67
[[profile.reference]]
file = "u_ref.csv"
quantity = "u"
columns = ["y", "u"]
label = "u + 0.05"

[[bed_pressure]]
name = "bed"
csv = "bed.csv"
offset = 0.5
[[bed_pressure.reference]]
file = "p_ref.csv"
label = "hydrostatic"

[[surface]]
name = "surface"
x = [0.1, 0.9]
stations = 33
y = [0.3, 0.8]
[[surface.reference]]
file = "surface_ref.csv"
columns = ["x_over_L", "y_over_L"]
scale = 0.5
coord_offset = 0.1
value_offset = 0.2
label = "f(x)"
)toml");
  return p;
}

std::string args(const Prepared& p, bool mps, bool vof) {
  std::string a = "--lines '" + p.lines.string() + "' --out '" + p.out.string() + "'";
  if (mps) a += " --mps '" + p.mps.string() + "'";
  if (vof) a += " --vof '" + p.vof.string() + "'";
  return a;
}

}  // namespace synth
