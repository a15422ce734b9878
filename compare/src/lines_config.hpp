// The lines file, compare/lines/<scene>.toml: where each quantity is sampled and
// what it is scored against. Parsed strictly (an unknown key is an error, so a
// typo never silently falls back to a default); every path in it is relative to
// the file. The key-by-key format is in compare/README.md.
#pragma once

#include "geometry.hpp"
#include "reference.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mpsvof {

// What a point's position along a line is reported as.
enum class Coordinate { X, Y, S };  // S: distance along the line from its first point
[[nodiscard]] const char* coordinateName(Coordinate c) noexcept;

// Vertical (or any straight) line: u, v, |u| and |u|/max|u| (paper Fig. 11).
struct ProfileLine {
  std::string name;
  Point2 start, end;
  std::size_t points = 50;
  Coordinate coordinate = Coordinate::Y;
  std::vector<ReferenceSpec> references;  // each names its quantity: u, v, speed, speed_norm
};

// Pressure along the bed, sampled `offset` spacings into the fluid along the normal.
struct BedPressureLine {
  std::string name;
  std::vector<Point2> bed;                 // from `csv` or `points`, in walking order
  std::filesystem::path bedSource;         // the CSV, or the lines file for inline points
  double offsetSpacings = 0.5;
  bool fluidOnLeft = true;                 // fluid lies left of the walking direction
  std::optional<std::pair<double, double>> xRange;
  Coordinate coordinate = Coordinate::X;   // X or S (arc length along the bed)
  bool includeWall = true;                 // MPS: wall particles carry pressure (method §4)
  std::vector<ReferenceSpec> references;
};

// Free-surface elevation at stations x0..x1, searched down each vertical from yTop.
struct SurfaceLine {
  std::string name;
  double x0 = 0.0, x1 = 0.0;
  std::size_t stations = 50;
  double yBottom = 0.0, yTop = 0.0;
  std::vector<ReferenceSpec> references;
};

// Transient: water depth over time at one station (dam-break gauges).
struct GaugeLine {
  std::string name;
  double x = 0.0;
  double yBottom = 0.0, yTop = 0.0;
  double bed = 0.0;  // depth = surface elevation - bed
  std::vector<ReferenceSpec> references;  // coordinate column = time
};

// Transient: position of the farthest water along a line (surge front) over time.
struct FrontLine {
  std::string name;
  Point2 start, end;
  std::size_t points = 200;
  Coordinate coordinate = Coordinate::X;
  std::vector<ReferenceSpec> references;  // coordinate column = time
};

struct LinesConfig {
  std::filesystem::path file;
  std::string scene;
  std::optional<double> spacing;         // Δl [m]
  double kernelRadius = 2.1;             // r_e / Δl (method §2, number-density radius)
  std::optional<double> searchStep;      // [m] vertical step of the surface search
  std::optional<double> windowStart, windowEnd;
  std::vector<ProfileLine> profiles;
  std::vector<BedPressureLine> bedPressures;
  std::vector<SurfaceLine> surfaces;
  std::vector<GaugeLine> gauges;
  std::vector<FrontLine> fronts;

  [[nodiscard]] bool needsVelocity() const noexcept { return !profiles.empty(); }
  [[nodiscard]] bool needsPressure() const noexcept { return !bedPressures.empty(); }
  [[nodiscard]] bool empty() const noexcept {
    return profiles.empty() && bedPressures.empty() && surfaces.empty() && gauges.empty() && fronts.empty();
  }
};

// Throws InputError "file:line:column: key: reason" for anything malformed.
[[nodiscard]] LinesConfig readLinesConfig(const std::filesystem::path& file);

}  // namespace mpsvof
