// The self-check of a surface connection (beyond the paper, which does not check its result):
// the filler triangles as a whole, after they are made. No filler is degenerate; every filler
// edge is shared by two faces (filler or kept target cells), or is a tool edge, or is the side
// edge from a terminal node on the target's own boundary to the tool; no filler meets a tool
// triangle (or, by the warped-quad rule, the other triangulation of a warped tool quad: the
// context's guard triangles, like the filler guard), a kept target cell (quads by the one split rule) or another filler beyond their
// shared nodes (exact). It repeats, for the whole set, what the filler guard checked one cell at
// a time, so a guard that missed something is caught here. Only the structures near each filler
// are visited (the context's trees).
#pragma once
#include <array>
#include <vector>

#include "insert/context.hpp"
#include "insert/evidence.hpp"
#include "insert/ids.hpp"

namespace nhmd::insert {

/// Adds one line of evidence per violation (and blames its target nodes).
void check_surface_connection(const InsertionContext& ctx, const std::vector<std::array<WorkNode, 3>>& fillers,
                              Evidence& ev);

}  // namespace nhmd::insert
