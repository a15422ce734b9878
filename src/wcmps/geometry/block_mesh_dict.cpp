#include "wcmps/geometry/block_mesh_dict.hpp"

#include <cstdio>
#include <locale>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace wcmps::geometry {

namespace {
// Fixed-point with 9 decimals (nanometres), negative zero printed as zero: the text must
// not change with the platform's or the stream's number formatting.
std::string number(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9f", value);
  std::string text(buffer);
  if (text.find_first_not_of("-0.") == std::string::npos) text = "0.000000000";
  return text;
}

struct Point {
  const Vec2& p;
  double z;
};
std::ostream& operator<<(std::ostream& out, const Point& q) {
  return out << '(' << number(q.p.x()) << ' ' << number(q.p.y()) << ' ' << number(q.z) << ')';
}

const char* const kBanner =
    "/*--------------------------------*- C++ -*----------------------------------*\\\n"
    "  =========                 |\n"
    "  \\\\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox\n"
    "   \\\\    /   O peration     | Version:  v1912\n"
    "    \\\\  /    A nd           | Website:  www.openfoam.com\n"
    "     \\\\/     M anipulation  |\n"
    "\\*---------------------------------------------------------------------------*/\n"
    "FoamFile\n"
    "{\n"
    "    version     2.0;\n"
    "    format      ascii;\n"
    "    class       dictionary;\n"
    "    object      blockMeshDict;\n"
    "}\n"
    "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n"
    "// Written by wcmps::geometry::writeBlockMeshDict (method §5, Geometry): regenerate, do not edit.\n\n"
    "// Coordinates are in metres. ('scale' is v1912's name for convertToMeters, which it\n"
    "// still reads but warns about.)\n"
    "scale 1;\n\n";

// One direction of simpleGrading: 1 for uniform cells, else blockMesh's multi-section form
// ((length-fraction cell-fraction expansion) ...).
std::string gradingOf(const Grading& g) {
  if (g.uniform()) return "1";
  std::string text = "(";
  // append, not operator+: GCC 12 warns falsely (-Wrestrict) on "(" + std::string
  for (const auto& s : g.sections)
    text.append("(").append(number(s.lengthFraction)).append(" ").append(number(s.cellFraction)).append(" ")
        .append(number(s.expansion)).append(")");
  return text.append(")");
}

void writeFace(std::ostream& out, int a, int b, int c, int d) {
  out << "            (" << a << ' ' << b << ' ' << c << ' ' << d << ")\n";
}

void writePatchHeader(std::ostream& out, const std::string& name, const std::string& type) {
  out << "    " << name << "\n    {\n        type " << type << ";\n        faces\n        (\n";
}
}  // namespace

BlockLayout blockLayoutOf(const BlockMeshSpec& spec) {
  if (!(spec.cellSize > 0.0)) throw std::invalid_argument("BlockMeshSpec: cell size must be > 0");
  const double segment = spec.edgeSegment > 0.0 ? spec.edgeSegment : 0.25 * spec.cellSize;
  return spec.bed.blockLayout(spec.yTop, spec.cellSize, segment, spec.coarsening);
}

void writeBlockMeshDict(std::ostream& out, const BlockMeshSpec& spec) {
  writeBlockMeshDict(out, blockLayoutOf(spec), spec.thickness);
}

void writeBlockMeshDict(std::ostream& target, const BlockLayout& layout, double thickness) {
  if (!(thickness > 0.0)) throw std::invalid_argument("writeBlockMeshDict: thickness must be > 0");
  // Formatted in a fresh stream (default flags, classic locale), so that the caller's
  // stream state cannot change the text.
  std::ostringstream out;
  out.imbue(std::locale::classic());
  // Vertex i of the layout is i at z = 0 (the back) and i + n at z = thickness (the front).
  const int n = static_cast<int>(layout.vertices.size());
  out << kBanner << "vertices\n(\n";
  for (int layer = 0; layer < 2; ++layer)
    for (int i = 0; i < n; ++i)
      out << "    " << Point{layout.vertices[static_cast<std::size_t>(i)], layer * thickness} << " // " << i + layer * n << "\n";

  out << ");\n\nblocks\n(\n";
  for (const auto& b : layout.blocks) {
    const auto& c = b.corners;
    out << "    hex (" << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << c[3] << ' ' << c[0] + n << ' ' << c[1] + n << ' '
        << c[2] + n << ' ' << c[3] + n << ") (" << b.nx << ' ' << b.ny << " 1) simpleGrading (" << gradingOf(b.x) << ' '
        << gradingOf(b.y) << " 1)\n";
  }

  out << ");\n\nedges\n(\n";
  for (const auto& e : layout.edges)
    for (int layer = 0; layer < 2; ++layer) {
      out << "    polyLine " << e.from + layer * n << ' ' << e.to + layer * n << "\n    (\n";
      for (const auto& p : e.interior) out << "        " << Point{p, layer * thickness} << "\n";
      out << "    )\n";
    }

  out << ");\n\nboundary\n(\n";
  for (const auto& patch : layout.patches) {
    writePatchHeader(out, patch.name, patch.type);
    // Side a -> b has the domain on its left; (b, b', a', a) then has an outward normal.
    for (const auto& s : patch.sides) writeFace(out, s.to, s.to + n, s.from + n, s.from);
    out << "        );\n    }\n";
  }
  writePatchHeader(out, "frontAndBack", "empty");
  for (const auto& b : layout.blocks) {
    const auto& c = b.corners;
    writeFace(out, c[0], c[3], c[2], c[1]);
    writeFace(out, c[0] + n, c[1] + n, c[2] + n, c[3] + n);
  }
  out << "        );\n    }\n);\n\nmergePatchPairs\n(\n);\n\n"
      << "// ************************************************************************* //\n";
  target << out.str();
}

}  // namespace wcmps::geometry
