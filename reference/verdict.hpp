// What an oracle returns: pass/fail, violation counts by kind, measurements, and the first
// offenders with their evidence (cell ids, node ids, face nodes, coordinates).
#pragma once
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "mesh/index.hpp"

namespace nhmd::ref {

/// Offenders an oracle keeps as evidence unless told otherwise (every violation is counted).
inline constexpr std::size_t default_max_offenders = 100;

struct Offender {
  std::string kind;                          // e.g. "negative_corner", "hanging_node"
  std::vector<index_t> cells;                // cell ids of the checked mesh (file order)
  std::vector<index_t> nodes;                // node ids
  std::vector<index_t> face;                 // nodes of an offending face, if any
  std::vector<std::array<double, 3>> points; // coordinates: of the nodes, or witness points
  std::string detail;                        // names cells and nodes by the file's numbers (mesh/file_ids.hpp)
  std::string hint;                          // a likely cause, where one is known (a cell valid in the mirrored node order); may be empty
  // The file's numbers of cells, nodes and face (the positions where the mesh was not read
  // from a file), and the cells' names as the text prints them ("element 502 (position 1)");
  // filled by check.cpp from the checked mesh's file ids: plain data, no check.
  std::vector<std::int64_t> cell_ids, node_ids, face_ids;
  std::vector<std::string> cell_names;
};

struct Verdict {
  std::string oracle;                        // validity, conformity, overlap, insertion, inside
  std::size_t violations = 0;
  std::map<std::string, std::size_t> counts; // violations by kind
  std::map<std::string, std::size_t> tallies;  // informative counts (faces, edges, pairs, cells): integers
  std::map<std::string, double> measures;    // informative measurements (min quality, volumes): reals
  std::vector<Offender> offenders;           // the first max_offenders violations
  std::vector<std::string> notes;            // what was skipped and why
  /// Findings that do not fail the oracle (isolated nodes): counted, the first max_offenders kept.
  std::vector<Offender> warnings;
  std::size_t warnings_total = 0;
  std::size_t max_offenders = default_max_offenders;  // SIZE_MAX: every one

  [[nodiscard]] bool passed() const { return violations == 0; }
  /// Records one violation (counted always, kept as evidence while fewer than max_offenders).
  void add(Offender o) {
    ++violations;
    ++counts[o.kind];
    if (offenders.size() < max_offenders) offenders.push_back(std::move(o));
  }
  /// Records one warning (counted always, kept while fewer than max_offenders); passed() is unchanged.
  void warn(Offender o) {
    ++warnings_total;
    if (warnings.size() < max_offenders) warnings.push_back(std::move(o));
  }
};

}  // namespace nhmd::ref
