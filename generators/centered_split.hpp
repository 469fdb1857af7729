// Turning a conforming hex mesh into a conforming hybrid one: each hex is kept, cut into two
// prisms, or split from an added centre node into one pyramid or two tets per face. The
// tets of a face use the diagonal through its smallest node id, so both sides agree.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <span>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen {

enum class CellKind : std::uint8_t {
  hexahedron,  // kept as it is
  prism_pair,  // two prisms along the local 0-2 diagonal of faces (0,1,2,3) and (4,5,6,7);
               // across those two faces the neighbour must also be a prism_pair (or nothing)
  centered,    // centre node + a pyramid or two tets per face
};

/// `hexes` holds only hexahedra; kinds[c] says what hex c becomes. A face of a centered cell
/// becomes a pyramid when the neighbour across it keeps that face a quad (hexahedron, or a
/// prism_pair's side face); against another centered cell or on the boundary,
/// free_face_is_quad(sorted node ids of the face) decides (true -> pyramid, false -> 2 tets).
/// Throws std::invalid_argument if a prism_pair's triangle face meets a non-prism_pair cell.
[[nodiscard]] MeshArrays split_hexes(const MeshArrays& hexes, std::span<const CellKind> kinds,
                                     const std::function<bool(const std::array<index_t, 4>&)>& free_face_is_quad);

}  // namespace nhmd::gen
