// The one random-case generator for volume insertion (issue 13, paper 3.3): a target box of
// hexes, tets, prisms or a hybrid mix, and a volume or closed-shell tool placed strictly inside
// it. A case is a VolumeCaseSpec of small integers, drawn from a seed (draw_volume_case) and
// built into meshes separately (build_volume_case), so the RapidCheck properties
// (arbitrary_case.hpp: they shrink the spec), the fuzzer and the campaigns of issue 14 share it.
// Every spec prints as the `nhmd generate volume-case` command that remakes it byte for byte.
//
// The distribution (draw_volume_case; each line independent unless said):
//   target type   hex | tet | prism | hybrid, uniform (hybrid: generators/box.hpp hybrid_box,
//                 hexes | prism columns | hexes+pyramids+tets along x)
//   tool type     tet-ball | hex-block | hex-cylinder | prism-cylinder | pyramid-tet-cylinder |
//                 tri-shell | quad-shell | mixed-shell, uniform (see ToolType)
//   target box    the unit cube [0,1]^3; cells per axis uniform in [4, 10], each axis on its
//                 own; tet split 5 or 6 (tet targets), each 1/2
//   target jitter 0 with probability 1/2, else uniform in {1..10} % of a cell (interior nodes;
//                 box.hpp's bound keeps every cell valid), lowered to 5 for hybrid targets
//                 (max_jitter_percent: draws 5..10 give 5, 6/10 of the jittered hybrid cases)
//   tool shape    res uniform in {1, 2, 3} (ToolType says what it sets); elongation along the
//                 tool's own x: 1 with probability 1/2, else uniform in [1, 1.5] (permille)
//   rotation      identity with probability 1/4, else an exact rational rotation from an
//                 integer quaternion, components uniform in [-5, 5] (not all 0)
//   size          the rotated tool's largest bounding-box extent, uniform in [0.15, 0.60] of
//                 the box side (permille)
//   position      the tool's bounding-box centre, per axis uniform (permille) over the range
//                 that keeps the tool clear of the boundary (below)
// Placement (placement_problem, checked on the built meshes): the tool's bounding box grown by
// half its longest edge (a bound of where S' can reach: S' moves each node by half its
// shortest side at most, before the sharp-corner repair) stays at least (1 + jitter) target
// cells from every face of the box, so that no cell on the target's boundary is in reach of
// S'. A draw that fails is redrawn (types kept, geometry redrawn, up to 1000 attempts); so,
// after rejection, the largest tools come with the finest targets. The draw is deterministic
// in the seed; the geometry of the built case in the spec.
// What comes out (1000 draws, seeds 1..250 per target type, nhmd_volume_campaign --draw-only):
// size quartiles 0.21 / 0.30 / 0.37 of the box (min 0.15, max 0.60); the coarsest axis has 4
// cells in 31% of the cases, 10 in 0.4%; target cells median 800 (max 5000), tool cells median
// 144 (max 2789); 24% unrotated, 48% jittered; the 8 tools 10-15% each.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen {

enum class TargetType : std::uint8_t { hex, tet, prism, hybrid };
/// Tool shapes before placement (each centred, then elongated, rotated, scaled, moved):
///   tet-ball              TetGen ball (tet_ball.hpp), icosphere subdivisions = res
///   hex-block             hex box, res+1 cells per axis
///   hex-cylinder          O-grid hex cylinder (cylinder.hpp), block = rings = res, 2 res layers
///   prism-cylinder        the same disc in prisms
///   pyramid-tet-cylinder  the hex cylinder split into pyramids and tets (seeded by the case seed)
///   tri-shell             closed triangle sphere (shells.hpp), subdivisions = res
///   quad-shell            closed quad sphere, res+1 quads per cube edge (warped quads)
///   mixed-shell           submarine body: quads between rings, triangle fans at the tips,
///                         4+4 res rings along and 4+4 res around (radius 0.2 of its length)
enum class ToolType : std::uint8_t {
  tet_ball, hex_block, hex_cylinder, prism_cylinder, pyramid_tet_cylinder, tri_shell, quad_shell, mixed_shell
};
inline constexpr std::array<TargetType, 4> all_target_types{TargetType::hex, TargetType::tet, TargetType::prism,
                                                            TargetType::hybrid};
inline constexpr std::array<ToolType, 8> all_tool_types{
    ToolType::tet_ball,   ToolType::hex_block,  ToolType::hex_cylinder, ToolType::prism_cylinder,
    ToolType::pyramid_tet_cylinder, ToolType::tri_shell, ToolType::quad_shell, ToolType::mixed_shell};

[[nodiscard]] std::string_view name(TargetType t);
[[nodiscard]] std::string_view name(ToolType t);
/// Throws std::invalid_argument naming the valid names.
[[nodiscard]] TargetType target_type_from_name(std::string_view s);
[[nodiscard]] ToolType tool_type_from_name(std::string_view s);
/// The largest `jitter` (percent of a cell) of a target type: 10 (box.hpp's max_box_jitter),
/// 5 for hybrid (max_hybrid_jitter: its centred pyramids). A draw above it is lowered to it.
[[nodiscard]] int max_jitter_percent(TargetType t);
/// True for the tools that are closed shells (2D cells), false for volume tools.
[[nodiscard]] bool is_shell(ToolType t);

/// One case, all integers so that its command is exact. Ranges are those of the draw; a spec
/// given by hand may use others within the checked limits (validate()).
struct VolumeCaseSpec {
  std::uint64_t seed = 1;  // target jitter, hybrid and pyramid-tet choices
  TargetType target = TargetType::hex;
  ToolType tool = ToolType::tet_ball;
  std::array<int, 3> cells{6, 6, 6};   // target cells per axis, 3..40 (hybrid: x >= 3)
  int split = 6;                       // tet target: 5 or 6 tets per hex
  int jitter = 0;                      // target interior node jitter, % of a cell, 0..max_jitter_percent
  int res = 1;                         // tool resolution, 1..4
  int elongation = 1000;               // permille along the tool's own x, 1000..3000
  std::array<int, 4> rotation{1, 0, 0, 0};  // integer quaternion, components in [-20, 20], not all 0
  int size = 300;                      // permille of the box side, 50..900
  std::array<int, 3> at{500, 500, 500};  // permille of the free range per axis, 0..1000

  /// "" if every field is in its range, else what is wrong.
  [[nodiscard]] std::string validate() const;
  /// `nhmd generate volume-case --seed N --param k=v ... -o TARGET --tool-output TOOL`: every
  /// field given, so it remakes this spec whatever the draw of the seed.
  [[nodiscard]] std::string command(std::string_view target_file = "target.vtk",
                                    std::string_view tool_file = "tool.vtk") const;
  /// The same fields as key=value words (the --param values of command()).
  [[nodiscard]] std::map<std::string, std::string> params() const;
  friend bool operator==(const VolumeCaseSpec&, const VolumeCaseSpec&) = default;
};

/// Fields fixed by the caller (`--param`), the others drawn.
struct VolumeCaseConstraints {
  std::optional<TargetType> target;
  std::optional<ToolType> tool;
  std::optional<std::array<int, 3>> cells;
  std::optional<int> split, jitter, res, elongation, size;
  std::optional<std::array<int, 4>> rotation;
  std::optional<std::array<int, 3>> at;
};

/// Parses `--param` words (keys target, tool, cells=a,b,c, split, jitter, res, elongation,
/// rotation=a,b,c,d, size, at=x,y,z). Throws std::invalid_argument naming the bad word.
[[nodiscard]] VolumeCaseConstraints volume_constraints_from_params(const std::map<std::string, std::string>& p);

/// Draws a spec from the seed; fixed fields are kept, the geometry is redrawn until the
/// placement holds. Deterministic. Throws std::invalid_argument if the fixed fields leave no
/// placement that holds (every field fixed and the tool not clear of the boundary, or no draw
/// in 1000 attempts).
[[nodiscard]] VolumeCaseSpec draw_volume_case(std::uint64_t seed, const VolumeCaseConstraints& fixed = {});

/// For fuzzers (structure-aware): the bytes set the fields directly, one or two bytes each, in
/// the order target, tool, cells x3, split, jitter, res, elongation (2), rotation x4, size (2),
/// at x3 (2 each), seed (8), each reduced into the draw's ranges (missing bytes read as 0).
/// Where that placement fails, the tool shrinks to size 0.15 and is centred; where that still
/// fails, the target gets 10 cells per axis, which always fits. Deterministic; never throws.
[[nodiscard]] VolumeCaseSpec volume_case_from_bytes(std::span<const std::uint8_t> bytes);

struct VolumeCase {
  MeshArrays target, tool;
};
/// The target box and the placed tool of the spec. Throws std::invalid_argument for a spec
/// that does not validate or whose tool cannot be placed (size too large for the clearance).
[[nodiscard]] VolumeCase build_volume_case(const VolumeCaseSpec& spec);
/// The tool alone, placed (what build_volume_case puts in .tool).
[[nodiscard]] MeshArrays build_volume_tool(const VolumeCaseSpec& spec);
/// The target alone.
[[nodiscard]] MeshArrays build_volume_target(const VolumeCaseSpec& spec);

/// "" if the tool's nodes, grown by half the tool's longest edge, lie at least (1 + jitter)
/// target cells from every face of the box [0,1]^3 (strictly), else what is wrong. Reads the
/// meshes only (not the spec's arithmetic), so it checks what was built.
[[nodiscard]] std::string placement_problem(const VolumeCaseSpec& spec, const MeshArrays& tool);

}  // namespace nhmd::gen
