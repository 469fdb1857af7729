// The checker other implementations link (nhmd::reference) and `nhmd check` runs: all oracles
// on an output mesh (validity, conformity, overlap; insertion too when target and tool are
// given), with a one-line-per-oracle summary, a JSON report and a violations mesh.
#pragma once
#include <nlohmann/json.hpp>
#include <cstdint>
#include <functional>
#include <string_view>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh_arrays.hpp"
#include "reference/heartbeat.hpp"
#include "reference/validity.hpp"
#include "reference/verdict.hpp"

namespace nhmd::ref {

inline constexpr int check_schema_version = 3;  // 2: tallies apart from measures, truncation, inputs; 3: warnings, hint

/// Offenders the text shows per oracle unless told otherwise (the JSON has every kept one).
inline constexpr std::size_t default_text_offenders = 5;
/// "every offender" for CheckOptions::max_offenders and text_offenders.
inline constexpr std::size_t all_offenders = SIZE_MAX;

struct CheckOptions {
  ValidityRule rule = ValidityRule::whole_cell;
  std::size_t max_offenders = default_max_offenders;    // kept per oracle (JSON, violations mesh)
  std::size_t text_offenders = default_text_offenders;  // shown per oracle by summary_text
  bool timings = false;  // CheckReport::timings
  /// Nodes at most this far apart are duplicates (check_conformity's tolerance): the larger of
  /// `tolerance` (absolute) and `tolerance_rel` times the diagonal of the mesh's bounding box.
  /// Both 0 (the default): exact, equal coordinates only (README "Tolerance").
  double tolerance = 0;
  double tolerance_rel = 0;
  /// Called with an oracle's name before it runs (nhmd check's progress on stderr); may be empty.
  std::function<void(std::string_view)> progress;
  /// The oracles' heartbeat inside their long loops (heartbeat.hpp: oracle, stage, done, total);
  /// may be empty. Neither changes the report.
  HeartbeatSink heartbeat;
};

/// A checked file as the JSON report names it: its role ("output", "target", "tool"), the path
/// as given, and its size.
struct CheckInput {
  std::string role, path;
  std::size_t nodes = 0;
  std::map<std::string, std::size_t> cells;  // per cell type present ("hexahedron": 8000)
};
/// The input's size from the mesh read from `path`.
[[nodiscard]] CheckInput describe_input(std::string role, std::string path, const MeshArrays& mesh);

/// The version of nhmd that made a report (the project's version, CMakeLists.txt).
[[nodiscard]] std::string nhmd_version();

struct CheckReport {
  std::vector<Verdict> verdicts;   // validity, conformity, overlap[, insertion]
  std::map<std::string, double> seconds;  // time per oracle
  std::string numbering;  // which numbering the names and *_ids use (MeshArrays::numbering_line)
  std::string id_format;  // the checked file's format ("Gmsh MSH", "VTK", ...; empty: not read from a file)
  std::size_t max_offenders = default_max_offenders;    // as checked (CheckOptions)
  std::size_t text_offenders = default_text_offenders;
  std::vector<CheckInput> inputs;  // set by the caller that read them (nhmd check); may be empty
  bool timings = false;  // to_json writes each oracle's "seconds" (two runs then differ)
  [[nodiscard]] bool passed() const {
    for (const Verdict& v : verdicts)
      if (!v.passed()) return false;
    return true;
  }
};

/// Validity (whole-cell by default, see validity.hpp), conformity and overlap of one mesh.
/// The distance within which nodes of `mesh` are duplicates under `options` (0: exact).
[[nodiscard]] double tolerance_of(const MeshArrays& mesh, const CheckOptions& options);
[[nodiscard]] CheckReport check_mesh(const MeshArrays& mesh, const CheckOptions& options);
[[nodiscard]] CheckReport check_mesh(const MeshArrays& mesh, ValidityRule rule = ValidityRule::whole_cell);
/// The same plus the insertion oracle for output = insert(target, tool).
[[nodiscard]] CheckReport check_insertion_output(const MeshArrays& output, const MeshArrays& target,
                                                 const MeshArrays& tool, const CheckOptions& options);
[[nodiscard]] CheckReport check_insertion_output(const MeshArrays& output, const MeshArrays& target,
                                                 const MeshArrays& tool,
                                                 ValidityRule rule = ValidityRule::whole_cell);

/// One line per oracle: PASS/FAIL, violations by kind, and its measures (min quality per type),
/// then its first r.text_offenders offenders and, where it found more, "... and N more
/// (--max-offenders all to see them)", then as many warnings ("  warning: node 7 is used by no
/// cell (isolated)") and "... and N more warning(s) ...".
[[nodiscard]] std::string summary_text(const CheckReport& r);
/// {"schema": "nhmd-check", "schema_version", "nhmd_version", "verdict" ("pass"/"fail"), "passed",
///  "inputs": [{"role", "path", "nodes", "cells": {type: n}}], "max_offenders", "oracles": [{"oracle", "passed",
///  "violations", "counts" (violations by kind), "tallies" (integer
///  counts: faces, edges, pairs, cells), "measures" (reals: qualities, volumes), "notes", "seconds" (only with
///  r.timings), "truncated", "offenders_total", "offenders": [{"kind", "cells",
///  "nodes", "face", "points", "detail", "hint" (a likely cause or ""), "cell_ids", "cell_names", "node_ids",
///  "face_ids"}],
///  "warnings_total", "warnings": [offenders that do not fail the oracle: isolated nodes]}],
///  "ids": {"format", "numbering"}}; offenders are the first r.max_offenders of each oracle,
///  "truncated" says whether it found more, "offenders_total" how many (its violations). cells, nodes
///  and face are 0-based positions; the *_ids are the file's numbers of the same entities (Gmsh
///  tags, MEDIT's 1-based indices, VTK's ids; the positions for a mesh not read from a file).
[[nodiscard]] nlohmann::json to_json(const CheckReport& r);
}  // namespace nhmd::ref

#include "reference/violations.hpp"  // violations_mesh: the offenders as a mesh for ParaView and meshio

