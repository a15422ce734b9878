// The [bed] and [mesh] tables of a case: a scene's bed curve (method §5: the WES ogee
// crest or the curved-bed hump) from its parameters, shared by the MPS wall
// generator (the bed becomes the first wall) and the blockMesh writer.
#pragma once

#include "wcmps/case/case.hpp"
#include "wcmps/case/toml_reader.hpp"
#include "wcmps/geometry/block_mesh_dict.hpp"

namespace wcmps {

// Reads [bed] (if present) into c.bed and adds the bed as a wall polyline.
void readBed(TableReader table, CaseConfig& c);
// Reads [mesh] (if present); needs a [bed].
void readMesh(TableReader table, CaseConfig& c);
// The blockMesh spec of a [mesh] on `bed`: its cell size and thickness, or with
// cellSizeOverride > 0 (`wcmps geometry --cell-size`) that size for both; the coarsening
// scaled with the cell size.
[[nodiscard]] geometry::BlockMeshSpec meshSpecOf(const geometry::BedCurve& bed, const MeshSpec& mesh, double cellSizeOverride);

}  // namespace wcmps
