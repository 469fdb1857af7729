// MeshArrays: the plain form of a mesh that files, generators and the oracles exchange.
// Cells are kept in file order with the internal (Gmsh) node order of cell_type.hpp; the NHMD
// structure (nhmd.hpp) is built from it and keeps the map back to this order.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "mesh/cell_type.hpp"
#include "mesh/file_ids.hpp"
#include "mesh/index.hpp"

namespace nhmd {

/// A named numeric array over the points or the cells of a mesh: `components` values per
/// entity, entity after entity (values[e * components + k]). Readers fill it from MSH
/// $NodeData/$ElementData and VTK/VTU point and cell data; writers that can hold it write it.
struct DataArray {
  int components = 1;
  std::vector<double> values;
};

struct MeshArrays {
  std::vector<std::array<double, 3>> points;
  std::vector<CellType> cell_types;
  /// offsets.size() == cell_types.size() + 1; cell c has nodes connectivity[offsets[c] .. offsets[c+1]).
  std::vector<index_t> offsets{0};
  std::vector<index_t> connectivity;
  /// Integer cell data by name (e.g. "gmsh:physical", "gmsh:geometrical", "medit:ref", "origin").
  std::map<std::string, std::vector<std::int64_t>> cell_data;
  /// Real-valued (or multi-component) data by name: one tuple per point, one per cell. Integer
  /// single-component cell arrays (tags, references, origin) live in cell_data instead.
  std::map<std::string, DataArray> point_data;
  std::map<std::string, DataArray> cell_fields;
  /// Names of physical groups (MSH $PhysicalNames): (dimension, tag) -> name.
  std::map<std::pair<int, std::int64_t>, std::string> physical_names;
  /// The file's own numbering of the nodes and cells (mesh/file_ids.hpp), set by the readers;
  /// empty for meshes that were made, not read. Only for messages: nothing decides by it.
  FileIds file_ids;

  [[nodiscard]] std::size_t num_points() const { return points.size(); }
  [[nodiscard]] std::size_t num_cells() const { return cell_types.size(); }
  [[nodiscard]] std::span<const index_t> cell(std::size_t c) const {
    return {connectivity.data() + offsets[c], connectivity.data() + offsets[c + 1]};
  }
  /// Appends one cell; nodes.size() must equal num_nodes(type).
  void add_cell(CellType type, std::span<const index_t> nodes);
  void add_cell(CellType type, std::initializer_list<index_t> nodes) {
    add_cell(type, std::span<const index_t>(nodes.begin(), nodes.size()));
  }
  /// Names as messages print them (file_ids.hpp): "element 502 (position 1)", "cell 1" (VTK),
  /// "cell at position 1" (no file numbering); typed: "tetra element 502 (position 1)",
  /// "tetra at position 1"; nodes: "node 1003 (position 2)", "point 3", "node at position 3".
  [[nodiscard]] std::string cell_name(std::size_t c) const {
    return entity_name(file_ids.cells, num_cells(), c, "cell");
  }
  [[nodiscard]] std::string typed_cell_name(std::size_t c) const;
  [[nodiscard]] std::string node_name(std::size_t v) const {
    return entity_name(file_ids.nodes, num_points(), v, "node");
  }
  /// "1003 1004 1005 (positions 2 3 4)"; the bare numbers where they are the positions.
  [[nodiscard]] std::string node_list(std::span<const index_t> nodes) const {
    return nhmd::node_list(file_ids.nodes, num_points(), nodes);
  }
  [[nodiscard]] std::string node_list(std::initializer_list<index_t> nodes) const {
    return node_list(std::span<const index_t>(nodes.begin(), nodes.size()));
  }
  /// The file's number of a cell or node (its position where the mesh has no file numbering).
  [[nodiscard]] std::int64_t cell_file_id(std::size_t c) const { return entity_id(file_ids.cells, num_cells(), c); }
  [[nodiscard]] std::int64_t node_file_id(std::size_t v) const { return entity_id(file_ids.nodes, num_points(), v); }
  /// The line that says which numbering the names use ("ids: cells are Gmsh element tags, ...").
  [[nodiscard]] std::string numbering_line() const {
    return describe_numbering(file_ids, num_points(), num_cells());
  }
  /// Highest topological dimension of any cell (0 for a mesh without cells).
  [[nodiscard]] int dimension() const;
  /// Number of cells of each type, in the paper's order.
  [[nodiscard]] std::array<std::size_t, 7> count_by_type() const;
};

/// Throws InputError (prefixed by `source`) unless offsets, types, node indices and cell data
/// sizes are consistent and every coordinate is finite.
void validate_arrays(const MeshArrays& m, const std::string& source);

}  // namespace nhmd
