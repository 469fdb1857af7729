// The file's own numbering of a mesh's nodes and cells (issues 11 and 17), kept by the readers
// beside the arrays so that messages name an entity as the file does: Gmsh node and element
// tags, MEDIT's 1-based index within each keyword section, VTK's 0-based ids, OBJ's 1-based
// vertices. Plain data: src/check and the oracles of reference/ print it, neither decides
// anything by it.
//
// Compact: a numbering is a list of runs (entity p of a run starting at `start` is `first +
// p - start`): one run for VTK (0-based), for MSH tags 1..n or any offset, one per keyword
// section in MEDIT; a vector of ids only where the file's numbers are no few runs (sparse,
// unordered MSH tags, VTK cells after a dropped vertex cell in every other place, ...).
//
// Where it lives: in MeshArrays (`file_ids`), indexed by the position in MeshArrays order, so
// every path that keeps MeshArrays' order keeps it right, including NHMD, which sorts cells by
// type and maps back by Nhmd::input_cell. A numbering applies only while its count equals the
// mesh's (a mesh changed in size since it was read has none: positions are used, and said).
// Meshes that are made, not read (generators, insertion outputs, copies) start without one.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mesh/index.hpp"

namespace nhmd {

/// How a file numbers one kind of entity (nodes or cells).
struct Numbering {
  struct Run {
    std::size_t start = 0;   // first position of the run
    std::int64_t first = 0;  // its file number
    std::string word;        // what the file calls it: "node", "element", "point", "Tetrahedra", ...
  };
  std::vector<Run> runs;          // empty: the file has no numbering for it
  std::vector<std::int64_t> ids;  // non-empty: the file number of each position (runs give the word)
  std::size_t count = 0;          // entities numbered

  /// True if this numbering names the `n` entities of a mesh.
  [[nodiscard]] bool applies(std::size_t n) const { return !runs.empty() && count == n; }
  [[nodiscard]] std::int64_t id(std::size_t p) const;
  [[nodiscard]] const std::string& word(std::size_t p) const;
  /// True if every id equals its position (VTK's 0-based ids).
  [[nodiscard]] bool is_position() const;

  /// `count` entities numbered first, first + 1, ...
  [[nodiscard]] static Numbering offset(std::string word, std::int64_t first, std::size_t count);
  /// Arbitrary ids: runs where they are at most count / 8 + 1 stretches of consecutive ids,
  /// else the vector (with one run for the word).
  [[nodiscard]] static Numbering from_ids(std::string word, std::vector<std::int64_t> ids);
};

struct FileIds {
  std::string format;  // "Gmsh MSH", "MEDIT", "VTK", "VTU", "OFF", "OBJ", "STL", "PLY"; empty: not read from a file
  std::string cells_are;  // what the cell numbers are, e.g. "Gmsh element tags"
  std::string nodes_are;  // e.g. "Gmsh node tags", "none (STL has no vertex numbers)"
  Numbering nodes, cells;
};

/// A named entity, as messages print it:
///   "element 502 (position 1)" (file number and 0-based position where they differ),
///   "cell 1" (VTK: the number is the position),
///   "cell at position 1" / "node at position 3" (no file numbering).
[[nodiscard]] std::string entity_name(const Numbering& n, std::size_t count, std::size_t p, const char* none_word);
/// The file number of an entity, or its position where there is no file numbering.
[[nodiscard]] std::int64_t entity_id(const Numbering& n, std::size_t count, std::size_t p);
/// Node lists inside messages: "1003 1004 1005 (positions 2 3 4)", "2 3 4" where they agree or
/// there is no file numbering (the header line of the message says which).
[[nodiscard]] std::string node_list(const Numbering& n, std::size_t count, std::span<const index_t> nodes);
/// One line for the head of a message: which numbering the names use.
[[nodiscard]] std::string describe_numbering(const FileIds& ids, std::size_t num_points, std::size_t num_cells);

}  // namespace nhmd
