// The insertion pipeline (paper section 3): the tool's closed surface, the removal of
// undesired target cells (detect), the connection (line and surface targets: connect_lines,
// connect_surface; volume targets, paper 3.3: the offset S', the extraction S'' and the
// two-step front, insert_volume.cpp), the self-check, and the output mesh with cell data
// "origin" (insert/origin.hpp). Volume targets: the tool must lie inside the target, away from
// its boundary (part 2); a tool that meets the target's boundary is reported (part 3).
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
  /// Volume targets: move the terminal nodes onto S' (the paper's extraction). Off: S'' is the
  /// terminal faces where they are (a wider gap; for comparison and diagnosis).
  bool extract = true;
  /// Volume targets: S' moves each node of S this share of d_m (the shortest edge at the node;
  /// the paper's 0.5, offset.hpp). Larger: a thicker gap (more target cells removed), for
  /// diagnosis and comparison.
  double offset_fraction = 0.5;
  unsigned threads = 1;  // for the inside classification and the input check; the output does not depend on it
  /// Skip the input check (check/input_check.hpp) for inputs checked already.
  bool trust_inputs = false;
  /// The paper's recipe alone, for comparison (`nhmd insert --paper-only`): strip apexes at the
  /// closest tool node, fans along the plain shortest tool path, lines to the closest tool node,
  /// no repair and no room rounds (room_rounds is ignored). What it turns off is what
  /// surface_repairs.cpp and connect_lines.cpp's next-closest fallback do; detection and the
  /// self-check are the same (a result that fails the self-check is reported, not written).
  bool paper_only = false;
  /// Volume targets, beyond the paper (front.hpp, remedy_merge): the S'' faces on both sides of
  /// an edge without valid side faces, or a face no cell fills and its neighbours, filled as
  /// one pocket. Off with paper_only whatever it says; off here only to compare.
  bool merge_pockets = true;
  /// Volume targets, beyond the paper (insert_volume.cpp, "move back"): where the hole cannot
  /// grow around a pocket the front cannot fill, its nodes move away from the tool, into their
  /// kept cells. Off with paper_only; off here only to compare.
  bool move_back = true;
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
  // Volume targets (paper 3.3): the offset S', the extraction S'', the front.
  bool volume_target = false;
  std::size_t offset_halved_nodes = 0, offset_halvings = 0, offset_sharp_repairs = 0, offset_kernel_moves = 0;
  std::size_t moved_nodes = 0, moves_full = 0, moves_shortened = 0, moves_dropped = 0;
  std::size_t side_triangles = 0, side_quads = 0;
  std::size_t pockets_primitive = 0, pockets_star = 0, pockets_s3 = 0, added_points = 0;
  /// Remedies of the front (beyond the paper; none with paper_only): another interior point,
  /// a split pocket, a side face off the plain shortest path. Room rounds count in room_rounds.
  std::size_t remedy_point = 0, remedy_split = 0, remedy_side = 0;
  /// Pockets of the front made of several S'' faces (remedy_merge, front.hpp).
  std::size_t remedy_merge = 0;
  /// Rounds of the pipeline's "move less" remedy (stuck nodes move half as far onto S').
  std::size_t remedy_move_less = 0;
  /// Rounds of its "move back" remedy (where the hole cannot grow: stuck nodes move away from
  /// the tool, into their kept cells).
  std::size_t remedy_move_back = 0;
  /// Runs of the pipeline again with S' twice and four times as far (the "thicker gap" remedy,
  /// insert_volume.cpp; none with paper_only).
  std::size_t remedy_offset = 0;
  /// The scaled Jacobian (geo::corner_scaled_jacobian: Verdict's, at the corners, as `nhmd
  /// check` reports it) of the filler cells of each type: min and mean (cells: how many; 0 =
  /// none of that type). The guard refuses cells below geo::flat_cell_floor (1e-6).
  struct Quality {
    std::size_t cells = 0;
    double min = 0, mean = 0;
  };
  std::array<Quality, 7> filler_quality{};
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
  /// Where the insertion failed (empty on success): the boundary faces of the pockets the
  /// volume front could not fill and the offending cells of the self-check, as 2D cells with
  /// cell data "pocket" (an index per failure); for `nhmd insert --violations`.
  MeshArrays violations;
};

/// Inserts `tool` into `target`. Throws InputError (naming the file, the cells and what is
/// wrong) if an input fails the input check (unless options.trust_inputs) or the tool has no
/// closed, consistently oriented surface. A failed self-check
/// is not an exception: it is in report.failures (and the mesh is then not a result).
/// Output cells: the tool's cells in order (origin tool), the kept target cells in order
/// (origin target_kept), then the filler cells (origin filler). Cell data other than
/// "origin" present in either input is carried over (0 where a cell has none).
/// Deterministic: the same inputs give the same arrays.
[[nodiscard]] InsertResult insert_mesh(const MeshArrays& target, const MeshArrays& tool, const InsertOptions& options,
                                       const std::string& target_name = "target",
                                       const std::string& tool_name = "tool");

}  // namespace nhmd::insert
