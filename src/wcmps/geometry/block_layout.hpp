// A 2D multi-block layout of a scene's fluid domain (method §5, Geometry; the VOF side of
// the paired study): quadrilateral blocks over the bed, their curved edges and the named
// boundary sides. Each bed type builds its own layout (BedCurve::blockLayout); the
// blockMesh writer only extrudes it one cell in z and prints it, so the topology lives
// with the geometry it is fitted to and the writer stays a plain formatter.
#pragma once

#include "wcmps/geometry/polyline.hpp"

#include <array>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace wcmps::geometry {

// Cell sizes along one direction of a block (blockMesh's multi-section grading): sections
// from the block's local origin side, each a fraction of the side's length and of its cells
// and the ratio of its last cell to its first. No sections: uniform cells.
struct Grading {
  struct Section {
    double lengthFraction;
    double cellFraction;
    double expansion;
  };
  std::vector<Section> sections;

  [[nodiscard]] bool uniform() const { return sections.empty(); }
};

// A side's cell count and grading.
struct GradedSide {
  int cells;
  Grading grading;
};

// Neighbouring cells differ by at most 20 %, the usual limit for a smooth FV mesh.
inline constexpr double kCellGrowth = 1.2;

// The cells of a side of `length` that are `fine` at one end and grow by at most
// kCellGrowth per cell towards the other, up to about `far`, then stay there (the first
// cell exactly `fine`; a side too short to reach `far` grows all along). fineAtStart: the
// fine end is the side's start (its local origin). far <= fine: uniform cells, the count
// cellsAlong gives.
[[nodiscard]] GradedSide gradedSide(double length, double fine, double far, bool fineAtStart);

// Where a layout may use cells larger than its cell size: in the water and air that no
// scored line reads (the lean scenes' VOF meshes).
struct Coarsening {
  double farCellSize = 0.0;  // m, the largest cell; not above the cell size: uniform cells
  // Upstream of this x the approach's cells grow towards the inlet.
  double fineFromX = -std::numeric_limits<double>::infinity();

  [[nodiscard]] bool none(double cellSize) const { return !(farCellSize > cellSize); }
};

// Sides of given lengths and gradings laid end to end as one side: its cells and grading.
[[nodiscard]] GradedSide joined(std::initializer_list<std::pair<double, GradedSide>> parts);

struct BlockLayout {
  // Corners counter-clockwise seen from +z, starting at the block's local origin, so that
  // corners[0] -> corners[1] is the block's local x direction; nx cells along it and ny
  // along corners[1] -> corners[2]. Opposite sides share a count and a grading, and so
  // must the two blocks on either side of an internal side.
  struct Block {
    std::array<int, 4> corners;
    int nx;
    int ny;
    Grading x{};
    Grading y{};
  };
  // A curved side between two vertices: the polyline strictly between them.
  struct Edge {
    int from;
    int to;
    std::vector<Vec2> interior;
  };
  // A block side from vertex `from` to vertex `to`, traversed with the domain on the left
  // (the counter-clockwise order of the block's corners), which is what fixes an outward
  // normal when it is extruded.
  struct Side {
    int from;
    int to;
  };
  struct Patch {
    std::string name;
    std::string type;  // patch, wall (OpenFOAM patch types)
    std::vector<Side> sides;
  };

  std::vector<Vec2> vertices;
  std::vector<Block> blocks;
  std::vector<Edge> edges;
  std::vector<Patch> patches;

  [[nodiscard]] long cellCount() const;
};

// Cells along a chain of opposite block sides: the mean side length over the cell size,
// rounded, at least one, so that cells are as near square as one shared count allows.
[[nodiscard]] int cellsAlong(std::initializer_list<double> sideLengths, double cellSize);

// An internal block side leaving bed point `from` at `heading` (radians from +x) and
// bending on a circular arc of radius `radius` until vertical, then going straight up to
// y = yTop. Starting along the bisector of the fluid angle at the bed keeps the corner
// cells of both neighbouring blocks well shaped, and ending vertical keeps the blocks
// above from fanning out. Returned from `from` to the top point, both included, the arc
// sampled with no chord longer than maxSegment (and at least 8 chords).
[[nodiscard]] Polyline bentDivider(const Vec2& from, double heading, double radius, double yTop, double maxSegment);

}  // namespace wcmps::geometry
