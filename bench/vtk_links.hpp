// VTK's side of the benchmark: the grid's connectivity in a 32-bit vtkCellArray and
// vtkStaticCellLinksTemplate<int> built over it (threaded through vtkSMPTools, or serial).
// VTK types stay behind this interface so that only vtk_links.cpp includes VTK headers, and
// it is plain C++17: VTK 9.1's vtkSMPTools.h is not valid C++20 (template-id constructors), so
// vtk_links.cpp is compiled as C++17 (bench/CMakeLists.txt) and cannot see nhmd's headers.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace nhmd::bench {

class VtkLinks {
 public:
  using Ids = std::vector<std::int32_t>;
  using Edges = std::vector<std::array<std::int32_t, 2>>;
  /// Moves the cell offsets (num_cells + 1) and connectivity into a vtkCellArray with 32-bit
  /// storage (what MeshArrays holds, as VTK's signed 32-bit ids).
  VtkLinks(std::size_t num_points, const Ids& offsets, const Ids& connectivity);
  /// The same for a mesh of several types: `vtk_types` holds each cell's VTK type id (10 tetra,
  /// 12 hexahedron, 13 wedge, 14 pyramid), the connectivity is in VTK's node order.
  VtkLinks(std::size_t num_points, const Ids& offsets, const Ids& connectivity, std::vector<std::uint8_t> vtk_types);
  ~VtkLinks();
  VtkLinks(const VtkLinks&) = delete;
  VtkLinks& operator=(const VtkLinks&) = delete;

  /// Builds the links (ThreadedBuildLinks, VTK's default for an unstructured grid, or
  /// SerialBuildLinks). Call clear() before rebuilding: VTK's builders do not free old links.
  void build(bool threaded);
  void clear();

  /// Bytes of the links (Links + Offsets arrays) and of the cell array (connectivity + offsets).
  [[nodiscard]] std::size_t links_bytes() const;
  [[nodiscard]] std::size_t cell_array_bytes() const;

  /// The links' two arrays (nullptr before build()): Links (nnz + 1 ids, the cells of node n
  /// from Offsets[n]) and Offsets (num_points + 1), for the huge-page counters.
  [[nodiscard]] const std::int32_t* links_array() const;
  [[nodiscard]] const std::int32_t* offsets_array() const;
  [[nodiscard]] std::size_t num_links() const;   // nnz + 1
  [[nodiscard]] std::size_t num_offsets() const; // num_points + 1

  /// Sum of the cell ids around each node: raw links (GetCells(ptId) / GetNcells(ptId)).
  [[nodiscard]] std::uint64_t node_query_batch(const Ids& nodes) const;
  /// Sum over edges of the ids of the cells holding both nodes: GetCells(2, pts, vtkIdList).
  [[nodiscard]] std::uint64_t edge_query_batch(const Edges& edges) const;
  /// Edge -> (cell, local edge): GetCells(2, pts, vtkIdList*), then in each cell the local edge
  /// whose nodes are the pair (the cell's edge table, vtkHexahedron::GetEdgeArray etc., over
  /// the raw 32-bit connectivity). Sum of cell ids + local edges.
  [[nodiscard]] std::uint64_t edge_local_batch(const Edges& edges) const;
  /// Face -> cells across: (cell, VTK local face) pairs; the face's points from the cell's
  /// connectivity and the type's face table, GetCells(npts, pts, vtkIdList*), the cell itself
  /// dropped (what vtkUnstructuredGrid::GetCellNeighbors answers). Sum of the cell ids.
  [[nodiscard]] std::uint64_t face_query_batch(const Edges& cell_faces) const;
  /// Node -> nodes, the sort-based baseline on VTK's links (VTK has no such query): the cells
  /// of the node, in each the node's local index and the type's one-ring table
  /// (GetPointToOneRingPointsArray), all into a vector, std::sort + std::unique. Sum of the ids.
  [[nodiscard]] std::uint64_t node_nodes_batch(const Ids& nodes) const;
  /// VTK's local face of `cell` whose points are `nodes` (any order), or -1.
  [[nodiscard]] int vtk_face_of(std::int32_t cell, const std::vector<std::int32_t>& nodes) const;
  /// One query each, ascending (for the agreement check against NHMD).
  [[nodiscard]] std::vector<std::int64_t> node_cells(std::int32_t node) const;
  [[nodiscard]] std::vector<std::int64_t> edge_cells(std::int32_t a, std::int32_t b) const;
  /// (cell, the local edge's two node ids, sorted) per occurrence, ascending.
  [[nodiscard]] std::vector<std::array<std::int64_t, 3>> edge_locals(std::int32_t a, std::int32_t b) const;
  [[nodiscard]] std::vector<std::int64_t> face_cells(std::int32_t cell, std::int32_t face) const;
  [[nodiscard]] std::vector<std::int64_t> node_nodes(std::int32_t node) const;

  /// "TBB, 2 threads" etc.: what vtkSMPTools runs the threaded build on.
  [[nodiscard]] static std::string smp_backend();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nhmd::bench
