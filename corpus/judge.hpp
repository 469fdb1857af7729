// Judging a corpus case: its input meshes (reference oracles when built, the tests' own mesh
// checks) and what the real `nhmd insert` did against the row's expect: the error exit code
// and no output, or exit 0 and every listed property of its output. Each check prints one
// PASS/FAIL/SKIP/NOTE line. Volume balances are decided exactly by reference/volume.hpp; the
// per-row gate of volume targets (judged or pending) is checked against gate.hpp, and the
// boundary cells of a volume target's file by boundary_cells.hpp.
#pragma once
#include <filesystem>
#include <functional>
#include <string>

#include "manifest.hpp"
#include "mesh/mesh_arrays.hpp"
#include "run.hpp"

namespace nhmd::corpus {

struct Failures {
  int count = 0;
  /// Prints PASS or FAIL with `what` (and `detail` if any); counts the failures.
  void check(bool ok, const std::string& what, const std::string& detail = "");
};

/// The mesh checks of an input (role "target" or "tool"): the reference oracles when built,
/// and the tests' own validity and conformity checks.
void judge_mesh(Failures& fail, const std::string& role, const MeshArrays& m);

/// Whether the tool is closed: the boundary of its 3D cells, or its 2D cells as a shell.
[[nodiscard]] bool is_closed(const MeshArrays& m);

/// Whether box `in` lies inside box `out` (closed).
[[nodiscard]] bool box_inside(const std::array<double, 3>& in_lo, const std::array<double, 3>& in_hi,
                              const std::array<double, 3>& out_lo, const std::array<double, 3>& out_hi);

struct CaseInputs {
  const MeshArrays* target = nullptr;
  const MeshArrays* tool = nullptr;
};

/// Checks row.expect on `run` (nhmd insert on the case's files). `again` runs the same
/// insertion once more with --threads 2, for the "deterministic" property.
void judge_insertion(Failures& fail, const CaseRow& row, const CaseInputs& in, const InsertRun& run,
                     const std::function<InsertRun()>& again);

/// A `check` row: a mesh that `nhmd check` must judge as the row says, with no insertion. The
/// expect field is "check invalid=KIND [corners-pass]": the real `nhmd check FILE` exits 1 and
/// names KIND, the reference oracle counts KIND, and src's whole_cell_validity finds an invalid
/// cell; with corners-pass, `nhmd check --validity corners FILE` exits 0 (Verdict's corner rule
/// accepts the mesh) and every cell's corners are positive by src's corner_validity.
void judge_check_row(Failures& fail, const CaseRow& row, const std::string& nhmd_bin, const std::string& file,
                     const MeshArrays& m, const std::filesystem::path& scratch);

}  // namespace nhmd::corpus
