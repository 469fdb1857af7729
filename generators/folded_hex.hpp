// One hexahedron folded inside with all eight corners positive: what Verdict's corner rule
// passes and whole-cell validity rejects (issue "validity over the whole cell"). A seeded
// search over hexes near the unit cube; the finder samples the Jacobian in floating point.
#pragma once
#include <cstdint>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen {

/// The first hex, from `seed`, whose nodes are the unit cube's moved by uniform noise in
/// [-0.5, 0.5] on a 1/1000 grid, whose corner Jacobians all exceed 1e-3 and whose Jacobian,
/// sampled on a 13^3 grid of the reference cube, falls below -1e-3 somewhere.
/// Throws std::runtime_error if 10^6 trials find none (none has needed more than a few
/// thousand).
[[nodiscard]] MeshArrays folded_hex(std::uint64_t seed);

}  // namespace nhmd::gen
