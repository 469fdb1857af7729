// The insertion pipeline (paper section 3) for line and surface targets: the tool's closed
// surface, the removal of undesired target cells (detect), the connection (connect_lines,
// connect_surface), the self-check, and the output mesh with cell data "origin"
// (insert/origin.hpp). Volume targets come with part 2 and are refused (UsageError).
#pragma once
#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::insert {

struct InsertOptions {
  int extra_layers = 0;  // layers of target cells removed beyond those touching the tool
  /// How many times the hole may grow by one local layer around the terminal nodes where the
  /// surface connection found no valid filler (0: the paper's connection only, failures reported).
  int room_rounds = 32;
  unsigned threads = 1;  // for the inside classification and the input check; the output does not depend on it
  /// Skip the input check (check/input_check.hpp) for inputs checked already.
  bool trust_inputs = false;
  /// The paper's recipe alone, for comparison (`nhmd insert --paper-only`): strip apexes at the
  /// closest tool node, fans along the plain shortest tool path, lines to the closest tool node,
  /// no repair and no room rounds (room_rounds is ignored). What it turns off is what
  /// surface_repairs.cpp and connect_lines.cpp's next-closest fallback do; detection and the
  /// self-check are the same (a result that fails the self-check is reported, not written).
  bool paper_only = false;
  /// Called at the start of each phase with its name (for progress output); may be empty.
  std::function<void(std::string_view)> progress;
};

struct PhaseTime {
  std::string phase;
  double seconds = 0;
};

struct InsertReport {
  std::array<std::size_t, 7> target_cells{}, tool_cells{};  // inputs, per type (paper order)
  std::array<std::size_t, 7> removed{}, modified{}, added{};  // target cells, filler cells
  std::size_t removed_node_inside = 0, removed_touching = 0, removed_extra = 0;
  std::size_t removed_room = 0, room_rounds = 0;  // cells removed to give the connection room, rounds
  std::size_t target_nodes_inside = 0, target_nodes_boundary = 0;
  std::size_t terminal_nodes = 0, terminal_edges = 0, terminal_faces = 0, non_manifold_nodes = 0;
  std::size_t strip_triangles = 0, path_triangles = 0, apex_not_closest = 0, groups_split = 0, lines_not_to_closest = 0;
  std::size_t output_nodes = 0, output_cells = 0;
  /// NHMD builds of the target by this insertion (the insertion context builds it once), and
  /// every NHMD built while it ran after the input check, of any mesh (Nhmd::builds(): the
  /// count is exact when no other thread builds one at the same time).
  std::size_t target_nhmd_builds = 0, nhmd_builds = 0;
  std::vector<PhaseTime> timings;
  /// Evidence of every violated guarantee; non-empty means the insertion failed and `mesh`
  /// must not be written.
  std::vector<std::string> failures;
  [[nodiscard]] bool ok() const { return failures.empty(); }
};

struct InsertResult {
  /// Output: the tool's nodes first (same ids), then the target nodes the output cells use, in
  /// target order (isolated and removed target nodes are dropped).
  MeshArrays mesh;
  InsertReport report;
};

/// Inserts `tool` into `target`. Throws InputError (naming the file, the cells and what is
/// wrong) if an input fails the input check (unless options.trust_inputs) or the tool has no
/// closed, consistently oriented surface, UsageError for a volume target. A failed self-check
/// is not an exception: it is in report.failures (and the mesh is then not a result).
/// Output cells: the tool's cells in order (origin tool), the kept target cells in order
/// (origin target_kept), then the filler cells (origin filler). Cell data other than
/// "origin" present in either input is carried over (0 where a cell has none).
/// Deterministic: the same inputs give the same arrays.
[[nodiscard]] InsertResult insert_mesh(const MeshArrays& target, const MeshArrays& tool, const InsertOptions& options,
                                       const std::string& target_name = "target",
                                       const std::string& tool_name = "tool");

}  // namespace nhmd::insert
