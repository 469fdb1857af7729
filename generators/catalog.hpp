// The catalogue of generator kinds behind `nhmd generate KIND`: targets, tools, and insertion
// cases (target + tool: the paper's examples and the edge cases). One table, so the CLI, the
// corpus and the tests all see the same kinds with the same parameters.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen {

/// Options of `nhmd generate`; each kind reads the ones it lists and has its own defaults.
struct Params {
  std::uint64_t seed = 1;
  std::optional<std::array<double, 3>> lo, hi;  // box corners
  std::optional<std::array<int, 3>> cells;      // cells per axis
  std::optional<double> jitter;                 // interior node jitter, fraction of a cell (<= 0.1)
  std::optional<int> split;                     // tet-box: 5 or 6
  std::optional<double> radius, inner_radius, length;
  std::optional<std::array<double, 3>> center;  // ball/shell centre, cylinder base centre
  std::optional<int> axis;                      // 0, 1, 2 (x, y, z)
  std::optional<int> subdivisions, block, rings, layers, around, spacing;
  /// Applied last to every mesh of the kind: "none", "rotate" (seeded exact rational
  /// rotation about the centre of the first mesh's box) or "translate" (seeded shift).
  std::string transform = "none";
  /// `--param KEY=VALUE` words, for kinds with parameters of their own (volume-case: see
  /// generators/volume_case.hpp); a kind that reads none ignores them.
  std::map<std::string, std::string> case_params;
};

enum class Role : std::uint8_t { target, tool, insertion_case };

struct Generated {
  MeshArrays mesh;                 // the target for a case
  std::optional<MeshArrays> tool;  // set for cases only
};

/// Case kinds: whether `nhmd insert` handles the case a kind makes with its defaults. The
/// corpus holds the evidence (corpus/tests/catalog_corpus_test.cpp): the row named after a
/// kind carries the label "pending" exactly when its kind says part3.
enum class InsertSupport : std::uint8_t {
  yes,    // inserts and passes the oracles
  part3,  // the tool meets, leaves or comes too near the target's boundary, or a region is
          // narrow: issue 14 (part 3); today refused (exit 3) or reported (exit 1), nothing written
};

struct Kind {
  std::string_view name;
  Role role;
  std::string_view summary;  // one line: what it makes and what is special about it
  /// Exactly the options that change what the kind makes, e.g. "--lo --hi --cells --jitter"
  /// (words starting with "--"; the rest is explanation). `nhmd generate` refuses any other
  /// shape option for the kind; --seed, --transform, --binary and -o apply to every kind.
  /// tests/generators/catalog_options_test.cpp proves the list: each option it names changes
  /// the output, each other option does not.
  std::string_view options;
  Generated (*make)(const Params&);
  InsertSupport insert = InsertSupport::yes;  // case kinds only
};

/// The option names of kind.options (its words that start with "--"), in order.
[[nodiscard]] std::vector<std::string_view> option_names(const Kind& kind);
/// Every shape option of `nhmd generate`: the options some kinds read and others do not.
[[nodiscard]] std::span<const std::string_view> shape_options();

[[nodiscard]] std::span<const Kind> all_kinds();
/// nullptr if there is no kind of that name.
[[nodiscard]] const Kind* find_kind(std::string_view name);
/// Runs the kind and applies p.transform. Throws std::invalid_argument for bad parameters.
[[nodiscard]] Generated generate(const Kind& kind, const Params& p);

}  // namespace nhmd::gen
