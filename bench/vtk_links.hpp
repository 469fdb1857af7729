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
  /// One query each, ascending (for the agreement check against NHMD).
  [[nodiscard]] std::vector<std::int64_t> node_cells(std::int32_t node) const;
  [[nodiscard]] std::vector<std::int64_t> edge_cells(std::int32_t a, std::int32_t b) const;

  /// "TBB, 2 threads" etc.: what vtkSMPTools runs the threaded build on.
  [[nodiscard]] static std::string smp_backend();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nhmd::bench
