// Structured box generators: the simplest targets, and the building block of the others.
// hex_box, tet_box (5- or 6-tet split per hex), prism_box and hybrid_box share one node grid,
// optionally jittered (interior nodes only, seeded) within bounds that keep every cell valid.
#pragma once
#include <array>
#include <cstdint>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen {

struct BoxSpec {
  std::array<double, 3> lo{0, 0, 0};
  std::array<double, 3> hi{1, 1, 1};
  std::array<int, 3> cells{4, 4, 4};  // cells per axis, each >= 1
  /// Interior nodes move by up to jitter * cell size per axis, in [0, max_box_jitter].
  double jitter = 0.0;
  std::uint64_t seed = 0;              // used only when jitter > 0 (and by hybrid_box)
};

/// Largest jitter for which every cell of every box kind stays valid: with node moves of at
/// most 0.1 h per axis each edge matrix stays within 0.6 (Frobenius) of the unjittered one,
/// below its smallest singular value (0.618 for the worst prism corner, 1 for hex/tet corners).
inline constexpr double max_box_jitter = 0.1;

/// Largest jitter of hybrid_box. Valid is not enough there: a pyramid of a centre split has
/// its apex at the hex's centre, and its centroid stands only h/10 above its base, so a warped
/// base can put the centroid behind one of its triangles (the cell is then not star-shaped
/// from its centroid, the input check refuses it, and the overlap oracle finds it crossing the
/// pyramid on the other side of that quad). To first order the height is h (1/10 - 11/10 J),
/// zero at J = 1/11; a search over the jitter box's corners with the second-order terms
/// (scripts/pyramid-jitter-bound.py) finds it first negative near J = 0.066. 0.05 keeps a
/// third of the height (0.031 h). Found by the volume campaign: hybrid seed 1092 at J = 0.1.
inline constexpr double max_hybrid_jitter = 0.05;

/// Node (i,j,k) of the grid, index i + (nx+1)*(j + (ny+1)*k); exact at lo and hi.
[[nodiscard]] std::vector<std::array<double, 3>> box_grid_points(const BoxSpec& spec);

/// Structured hexahedral grid of spec.cells[0]*[1]*[2] positive hexes. Node (i,j,k) has index
/// i + (nx+1)*(j + (ny+1)*k). Deterministic (jitter from spec.seed).
[[nodiscard]] MeshArrays hex_box(const BoxSpec& spec);

/// The same grid, each hex split into `split` = 5 or 6 positive tets. The 6-split (Kuhn) cuts
/// every face along its min-to-max-corner diagonal; the 5-split mirrors by the parity of
/// i+j+k so neighbouring faces get the same diagonal. Conforming either way.
[[nodiscard]] MeshArrays tet_box(const BoxSpec& spec, int split);

/// The same grid, each hex split into two prisms along the (0,0)-(1,1) diagonal of its xy
/// face, prisms standing along z. Conforming: all columns use the same diagonal.
[[nodiscard]] MeshArrays prism_box(const BoxSpec& spec);

/// A conforming hybrid of all four 3D types, needs cells[0] >= 3: the first third in x is
/// hexes, the second prism columns (full height), the last third a seeded mix of hexes and
/// cells split from their centre into pyramids and tets (pyramids wherever such a cell meets
/// a quad face of a hex or prism). The per-face choice pyramid/tets is seeded. Throws
/// std::invalid_argument if spec.jitter exceeds max_hybrid_jitter.
[[nodiscard]] MeshArrays hybrid_box(const BoxSpec& spec);

}  // namespace nhmd::gen
