// The output mesh of an insertion (paper 3, last step), for every target dimension: the tool's
// cells in order (origin tool), the kept target cells in order (origin target_kept, or
// target_modified when the extraction moved one of their nodes), then the filler cells in the
// order made (origin filler). Nodes: the tool's first (same ids), then the target nodes the
// output cells use, in target order, at ctx.target_points (the moved positions for volume
// targets), then the added points the fillers use, in order. Cell data other than "origin"
// present in either input is carried over (0 where a cell has none).
#pragma once
#include <span>
#include <vector>

#include "insert/context.hpp"
#include "insert/front.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd::insert {

/// `modified`: the kept target cells whose nodes moved, ascending (empty for line and surface
/// targets). Fillers: nodes in nhmd's order for their type.
[[nodiscard]] MeshArrays assemble_output(const InsertionContext& ctx, std::span<const FillerCell> fillers,
                                         std::span<const TargetCell> modified);

}  // namespace nhmd::insert
