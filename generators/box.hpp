// Structured box generators: the simplest targets, and the building block of the others.
#pragma once
#include <array>
#include <cstdint>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen {

struct BoxSpec {
  std::array<double, 3> lo{0, 0, 0};
  std::array<double, 3> hi{1, 1, 1};
  std::array<int, 3> cells{4, 4, 4};  // cells per axis, each >= 1
};

/// Structured hexahedral grid of spec.cells[0]*[1]*[2] positive hexes. Node (i,j,k) has index
/// i + (nx+1)*(j + (ny+1)*k). Deterministic; no randomness.
[[nodiscard]] MeshArrays hex_box(const BoxSpec& spec);

}  // namespace nhmd::gen
