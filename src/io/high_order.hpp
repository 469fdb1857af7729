// Second-order cells read as linear ones (issue 18, `--linear`): NHMD holds the seven linear
// cell types only, so a tri6, quad8/9, tet10, hex20/27, wedge15/18, pyramid13/14 (or line3) is
// refused unless the caller asks for its corners. With ReadOptions::linear the MSH, VTK and VTU
// readers keep each such cell as the linear cell of its corner nodes (Gmsh and VTK both list
// the corners first, in the linear type's order) and record its other nodes (mid-edge, face and
// volume nodes) here; finish() then drops every recorded node that no kept cell uses as a
// corner, renumbers the cells, and keeps the points' data and file numbering of the kept nodes.
// Nodes that no cell of the file uses at all are not touched (they stay, as without --linear).
// Beyond the paper: switched off by default (without --linear such files are an InputError).
#pragma once
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "mesh/index.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd::io {

/// How a reader treats what nhmd cannot hold as it is.
struct ReadOptions {
  bool linear = false;  // second-order cells: keep their corners (true) or refuse the file (false)
  /// The format (a known extension without its dot: "msh", "vtk", ...) of a path that has no
  /// known extension, and of "-" (stdin); "" = by extension only (mesh_io.hpp, read_mesh).
  std::string format{};
};

/// What a reader changed on the way in, for the caller to say (the CLI prints it on stderr).
struct ReadReport {
  std::size_t linearized_cells = 0;  // second-order cells kept as their linear corner cell
  std::size_t dropped_nodes = 0;     // their mid/face/volume nodes that no kept cell uses
};

/// The option message every refusal of a second-order cell ends with.
inline constexpr const char* linear_option_hint =
    "nhmd holds the seven linear cell types; read with --linear to keep its corner nodes and drop the others";

class Linearizer {
 public:
  explicit Linearizer(const ReadOptions& options) : linear_(options.linear) {}
  [[nodiscard]] bool enabled() const { return linear_; }
  /// One second-order cell kept as its corners: `others` are its remaining nodes.
  void add(std::span<const index_t> others);
  /// Drops the recorded nodes that no cell of `m` uses, renumbers `m` (connectivity, points,
  /// point_data, file_ids.nodes) and returns the counts.
  ReadReport finish(MeshArrays& m) const;

 private:
  bool linear_ = false;
  std::size_t cells_ = 0;
  std::vector<index_t> others_;
};

}  // namespace nhmd::io
