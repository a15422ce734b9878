#include "wcmps/case/scene_bed.hpp"

#include "wcmps/case/case_loader.hpp"
#include "wcmps/geometry/block_mesh_dict.hpp"
#include "wcmps/geometry/hump.hpp"
#include "wcmps/geometry/wes_ogee.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace wcmps {

void readBed(TableReader t, CaseConfig& c) {
  if (!t.has("type")) {
    t.finish();
    return;
  }
  const std::string type = t.string("type", std::nullopt, {"wes_ogee", "hump"});
  try {
    if (type == "wes_ogee") {
      geometry::WesOgeeSpec p{};
      p.designHead = t.positive("design_head");
      p.weirHeight = t.positive("weir_height");
      p.upstreamHeight = t.positive("upstream_height", p.weirHeight);
      p.chuteAngleDeg = t.openInterval("chute_angle", 0.0, 90.0);
      p.upstreamLength = t.positive("upstream_length");
      p.downstreamLength = t.positive("downstream_length");
      t.finish();
      c.bed = std::make_shared<geometry::WesOgee>(p);
    } else {
      geometry::HumpSpec p;
      p.height = t.positive("height", p.height);
      p.sigmaUpstream = t.positive("sigma_upstream", p.sigmaUpstream);
      p.sigmaDownstream = t.positive("sigma_downstream", p.sigmaDownstream);
      p.upstreamLength = t.positive("upstream_length", p.upstreamLength);
      p.downstreamLength = t.positive("downstream_length", p.downstreamLength);
      t.finish();
      c.bed = std::make_shared<geometry::Hump>(p);
    }
  } catch (const std::invalid_argument& e) {
    t.fail("type", std::string("the bed's parts do not fit: ") + e.what());
  }
  double length = 0.0;
  for (const auto& piece : c.bed->pieces()) length += piece->length();
  if (!(length / c.spacing <= kMaxParticles)) {
    std::ostringstream why;
    why << "the bed is " << length / c.spacing << " particle spacings long (particles.spacing " << c.spacing
        << "), more than the " << kMaxParticles << " particles a case may ask for; refused before sampling it";
    t.fail("type", why.str());
  }
  // The wall follows the bed polyline, sampled finely enough that resampling it at
  // the particle spacing stays on the curve.
  c.walls.insert(c.walls.begin(), WallSpec{"bed", c.bed->bedPolyline(0.25 * c.spacing).points, true});
}

geometry::BlockMeshSpec meshSpecOf(const geometry::BedCurve& bed, const MeshSpec& mesh, double cellSizeOverride) {
  const bool own = !(cellSizeOverride > 0.0);
  const double cellSize = own ? mesh.cellSize : cellSizeOverride;
  geometry::BlockMeshSpec spec{bed, mesh.top, cellSize, own ? mesh.thickness : cellSize};
  spec.coarsening = {mesh.farCellFactor * cellSize, mesh.fineFrom};
  return spec;
}

void readMesh(TableReader t, CaseConfig& c) {
  if (!t.has("cell_size")) {
    t.finish();
    return;
  }
  if (!c.bed) t.fail("cell_size", "a [mesh] needs a [bed] to mesh");
  MeshSpec m;
  m.cellSize = t.positive("cell_size");
  m.top = t.number("top");
  if (!(m.top > c.bed->bedHeight(0.0) + m.cellSize)) t.fail("top", "the top of the mesh must lie above the crest");
  {
    // The loader's limit on cells, applied to the mesh's box.
    double bottom = m.top;
    for (std::size_t j = 0; j < c.bed->jointCount(); ++j) bottom = std::min(bottom, c.bed->joint(j).y());
    const double cells = (c.bed->xMax() - c.bed->xMin()) * (m.top - bottom) / (m.cellSize * m.cellSize);
    if (!(cells <= kMaxCells)) {
      std::ostringstream why;
      why << "the mesh would hold about " << cells << " cells (limit " << kMaxCells << ")";
      t.fail("cell_size", why.str());
    }
  }
  m.thickness = t.positive("thickness", m.cellSize);
  m.farCellFactor = t.number("far_cell_factor", m.farCellFactor);
  if (!(m.farCellFactor >= 1.0)) t.fail("far_cell_factor", "the largest cell must be at least the cell size (1: uniform)");
  m.fineFrom = t.number("fine_from", m.fineFrom);
  if (t.has("fine_from") && !(m.farCellFactor > 1.0)) t.fail("fine_from", "needs far_cell_factor > 1");
  t.finish();
  if (m.farCellFactor > 1.0) {
    // The layout is the judge of what it can coarsen (the bed type, where the fine approach starts).
    try {
      (void)geometry::blockLayoutOf(meshSpecOf(*c.bed, m, 0.0));
    } catch (const std::invalid_argument& e) {
      t.fail("far_cell_factor", std::string("this mesh cannot be coarsened so: ") + e.what());
    }
  }
  c.mesh = m;
}

}  // namespace wcmps
