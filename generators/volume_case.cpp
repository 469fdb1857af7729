#include "generators/volume_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "generators/box.hpp"
#include "generators/cylinder.hpp"
#include "generators/rng.hpp"
#include "generators/shells.hpp"
#include "generators/tet_ball.hpp"
#include "generators/transform.hpp"

namespace nhmd::gen {
namespace {

constexpr std::string_view kTargetNames[] = {"hex", "tet", "prism", "hybrid"};
constexpr std::string_view kToolNames[] = {"tet-ball",  "hex-block",  "hex-cylinder", "prism-cylinder",
                                           "pyramid-tet-cylinder", "tri-shell", "quad-shell", "mixed-shell"};

// Slack on the clearance, in box sides: what the checked placement has beyond the bound, so
// that rounding in the final translation cannot put a node on it.
constexpr double kSlack = 1e-6;

std::string join(std::span<const int> v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + std::to_string(v[i]);
  return s;
}

int parse_int(const std::string& key, std::string_view text) {
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size())
    throw std::invalid_argument(fmt::format("volume-case: {}={}: not an integer", key, text));
  return v;
}

template <std::size_t N>
std::array<int, N> parse_ints(const std::string& key, const std::string& text) {
  std::array<int, N> out{};
  std::size_t start = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t comma = text.find(',', start);
    const bool last = i + 1 == N;
    if (last != (comma == std::string::npos))
      throw std::invalid_argument(fmt::format("volume-case: {}={}: needs {} integers separated by commas", key, text, N));
    out[i] = parse_int(key, std::string_view(text).substr(start, last ? std::string::npos : comma - start));
    start = comma + 1;
  }
  return out;
}

// Largest node-to-node distance within one cell, over all cells: a bound of the longest edge
// (and so of d_m, the shortest side at a node) that needs no cell table.
double longest_in_cell(const MeshArrays& m) {
  double best = 0;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const auto n = m.cell(c);
    for (std::size_t i = 0; i < n.size(); ++i)
      for (std::size_t j = i + 1; j < n.size(); ++j) {
        const auto &p = m.points[n[i]], &q = m.points[n[j]];
        const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
        best = std::max(best, dx * dx + dy * dy + dz * dz);
      }
  }
  return std::sqrt(best);
}

double cell_size(const VolumeCaseSpec& s, int axis) { return 1.0 / s.cells[axis]; }
double clearance(const VolumeCaseSpec& s, int axis) { return (1.0 + s.jitter / 100.0) * cell_size(s, axis); }

// The tool of the spec centred at the origin, elongated and rotated, before scaling.
MeshArrays shaped_tool(const VolumeCaseSpec& s) {
  MeshArrays m;
  const int r = s.res;
  CylinderSpec cyl;
  cyl.base = {0, 0, -0.5};
  cyl.axis = 2;
  cyl.radius = 0.5;
  cyl.length = 1.0;
  cyl.block = r;
  cyl.rings = r;
  cyl.layers = 2 * r;
  switch (s.tool) {
    case ToolType::tet_ball: {
      BallSpec b;
      b.center = {0, 0, 0};
      b.radius = 0.5;
      b.subdivisions = r;
      m = tet_ball(b);
      break;
    }
    case ToolType::hex_block: {
      BoxSpec b;
      b.lo = {-0.5, -0.5, -0.5};
      b.hi = {0.5, 0.5, 0.5};
      b.cells = {r + 1, r + 1, r + 1};
      m = hex_box(b);
      break;
    }
    case ToolType::hex_cylinder: m = hex_cylinder(cyl); break;
    case ToolType::prism_cylinder: m = prism_cylinder(cyl); break;
    case ToolType::pyramid_tet_cylinder: m = pyramid_tet_cylinder(cyl, s.seed); break;
    case ToolType::tri_shell: m = tri_sphere({0, 0, 0}, 0.5, r); break;
    case ToolType::quad_shell: m = quad_sphere({0, 0, 0}, 0.5, r + 1); break;
    case ToolType::mixed_shell: {
      SubmarineSpec sub;
      sub.nose = {-0.5, 0, 0};
      sub.length = 1.0;
      sub.radius = 0.2;
      sub.along = 4 + 4 * r;
      sub.around = 4 + 4 * r;
      m = mixed_submarine(sub);
      break;
    }
  }
  if (s.elongation != 1000) scale(m, {s.elongation / 1000.0, 1, 1}, {0, 0, 0});
  if (s.rotation != std::array<int, 4>{1, 0, 0, 0})
    rotate(m, rotation_from_quaternion(s.rotation[0], s.rotation[1], s.rotation[2], s.rotation[3]), {0, 0, 0});
  return m;
}

}  // namespace

int max_jitter_percent(TargetType t) {
  const double m = t == TargetType::hybrid ? max_hybrid_jitter : max_box_jitter;
  return static_cast<int>(std::lround(100 * m));
}

namespace {
// Seeded draws of the geometry, one attempt; every field is drawn so that the stream does not
// depend on what is fixed.
void draw_geometry(Rng& rng, VolumeCaseSpec& s, const VolumeCaseConstraints& f) {
  std::array<int, 3> cells{};
  for (int& c : cells) c = 4 + static_cast<int>(rng.below(7));
  const int split = rng.below(2) ? 5 : 6;
  const int jitter = rng.below(2) ? 1 + static_cast<int>(rng.below(10)) : 0;
  const int res = 1 + static_cast<int>(rng.below(3));
  const int elongation = rng.below(2) ? 1000 + static_cast<int>(rng.below(501)) : 1000;
  std::array<int, 4> rotation{1, 0, 0, 0};
  const bool turned = rng.below(4) != 0;
  std::array<int, 4> q{};
  do {
    for (int& x : q) x = static_cast<int>(rng.below(11)) - 5;
  } while (q == std::array<int, 4>{0, 0, 0, 0});
  if (turned) rotation = q;
  const int size = 150 + static_cast<int>(rng.below(451));
  std::array<int, 3> at{};
  for (int& a : at) a = static_cast<int>(rng.below(1001));
  s.cells = f.cells.value_or(cells);
  s.split = f.split.value_or(split);
  s.jitter = f.jitter.value_or(std::min(jitter, max_jitter_percent(s.target)));
  s.res = f.res.value_or(res);
  s.elongation = f.elongation.value_or(elongation);
  s.rotation = f.rotation.value_or(rotation);
  s.size = f.size.value_or(size);
  s.at = f.at.value_or(at);
}

bool all_fixed(const VolumeCaseConstraints& f) {
  return f.target && f.tool && f.cells && f.split && f.jitter && f.res && f.elongation && f.rotation && f.size && f.at;
}

}  // namespace

std::string_view name(TargetType t) { return kTargetNames[static_cast<int>(t)]; }
std::string_view name(ToolType t) { return kToolNames[static_cast<int>(t)]; }

TargetType target_type_from_name(std::string_view s) {
  for (TargetType t : all_target_types)
    if (name(t) == s) return t;
  throw std::invalid_argument(fmt::format("volume-case: target '{}' is none of hex, tet, prism, hybrid", s));
}

ToolType tool_type_from_name(std::string_view s) {
  for (ToolType t : all_tool_types)
    if (name(t) == s) return t;
  std::string names;
  for (ToolType t : all_tool_types) names += (names.empty() ? "" : ", ") + std::string(name(t));
  throw std::invalid_argument(fmt::format("volume-case: tool '{}' is none of {}", s, names));
}

bool is_shell(ToolType t) {
  return t == ToolType::tri_shell || t == ToolType::quad_shell || t == ToolType::mixed_shell;
}

std::string VolumeCaseSpec::validate() const {
  for (int a = 0; a < 3; ++a)
    if (cells[a] < 3 || cells[a] > 40) return fmt::format("cells {} not in [3, 40]", join(cells));
  if (split != 5 && split != 6) return fmt::format("split {} is not 5 or 6", split);
  if (jitter < 0 || jitter > max_jitter_percent(target))
    return fmt::format("jitter {} not in [0, {}] for a {} target{}", jitter, max_jitter_percent(target),
                       name(target), target == TargetType::hybrid ? " (generators/box.hpp, max_hybrid_jitter)" : "");
  if (res < 1 || res > 4) return fmt::format("res {} not in [1, 4]", res);
  if (elongation < 1000 || elongation > 3000) return fmt::format("elongation {} not in [1000, 3000]", elongation);
  for (int x : rotation)
    if (x < -20 || x > 20) return fmt::format("rotation {} has a component outside [-20, 20]", join(rotation));
  if (rotation == std::array<int, 4>{0, 0, 0, 0}) return "rotation 0,0,0,0 is no rotation";
  if (size < 50 || size > 900) return fmt::format("size {} not in [50, 900]", size);
  for (int a : at)
    if (a < 0 || a > 1000) return fmt::format("at {} not in [0, 1000]", join(at));
  return "";
}

std::map<std::string, std::string> VolumeCaseSpec::params() const {
  return {{"target", std::string(name(target))},
          {"tool", std::string(name(tool))},
          {"cells", join(cells)},
          {"split", std::to_string(split)},
          {"jitter", std::to_string(jitter)},
          {"res", std::to_string(res)},
          {"elongation", std::to_string(elongation)},
          {"rotation", join(rotation)},
          {"size", std::to_string(size)},
          {"at", join(at)}};
}

std::string VolumeCaseSpec::command(std::string_view target_file, std::string_view tool_file) const {
  std::string c = fmt::format("nhmd generate volume-case --seed {} --param", seed);
  // A fixed, readable order (not the map's).
  const auto p = params();
  for (const char* k : {"target", "tool", "cells", "split", "jitter", "res", "elongation", "rotation", "size", "at"})
    c += fmt::format(" {}={}", k, p.at(k));
  return c + fmt::format(" -o {} --tool-output {}", target_file, tool_file);
}

VolumeCaseConstraints volume_constraints_from_params(const std::map<std::string, std::string>& p) {
  VolumeCaseConstraints f;
  for (const auto& [k, v] : p) {
    if (k == "target") f.target = target_type_from_name(v);
    else if (k == "tool") f.tool = tool_type_from_name(v);
    else if (k == "cells") f.cells = parse_ints<3>(k, v);
    else if (k == "split") f.split = parse_int(k, v);
    else if (k == "jitter") f.jitter = parse_int(k, v);
    else if (k == "res") f.res = parse_int(k, v);
    else if (k == "elongation") f.elongation = parse_int(k, v);
    else if (k == "rotation") f.rotation = parse_ints<4>(k, v);
    else if (k == "size") f.size = parse_int(k, v);
    else if (k == "at") f.at = parse_ints<3>(k, v);
    else
      throw std::invalid_argument(fmt::format(
          "volume-case: unknown parameter '{}' (target, tool, cells, split, jitter, res, elongation, rotation, size, at)", k));
  }
  return f;
}

MeshArrays build_volume_target(const VolumeCaseSpec& s) {
  if (const std::string bad = s.validate(); !bad.empty()) throw std::invalid_argument("volume-case: " + bad);
  BoxSpec b;
  b.lo = {0, 0, 0};
  b.hi = {1, 1, 1};
  b.cells = s.cells;
  b.jitter = s.jitter / 100.0;
  b.seed = s.seed;
  switch (s.target) {
    case TargetType::hex: return hex_box(b);
    case TargetType::tet: return tet_box(b, s.split);
    case TargetType::prism: return prism_box(b);
    case TargetType::hybrid: return hybrid_box(b);
  }
  throw std::logic_error("volume-case: unknown target type");
}

MeshArrays build_volume_tool(const VolumeCaseSpec& s) {
  if (const std::string bad = s.validate(); !bad.empty()) throw std::invalid_argument("volume-case: " + bad);
  MeshArrays m = shaped_tool(s);
  // Scale about the bounding-box centre so that the largest extent is size/1000 of the box.
  Box3 b = bounding_box(m);
  const Vec3 c = b.center();
  const double extent = std::max({b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]});
  const double k = (s.size / 1000.0) / extent;
  for (auto& p : m.points)
    for (int a = 0; a < 3; ++a) p[a] = k * (p[a] - c[a]);
  b = bounding_box(m);
  const double grow = 0.5 * longest_in_cell(m);
  Vec3 shift{};
  for (int a = 0; a < 3; ++a) {
    const double lo = clearance(s, a) + kSlack + grow - b.lo[a];        // smallest shift
    const double hi = 1.0 - clearance(s, a) - kSlack - grow - b.hi[a];  // largest shift
    if (!(lo <= hi))
      throw std::invalid_argument(fmt::format(
          "volume-case: a tool of size {} does not fit {} cells along axis {} with the clearance of (1 + {}%) cells",
          s.size, s.cells[a], a, s.jitter));
    shift[a] = lo + (hi - lo) * (s.at[a] / 1000.0);
  }
  translate(m, shift);
  return m;
}

VolumeCase build_volume_case(const VolumeCaseSpec& s) {
  VolumeCase c{build_volume_target(s), build_volume_tool(s)};
  if (const std::string bad = placement_problem(s, c.tool); !bad.empty())
    throw std::invalid_argument("volume-case: " + bad);
  return c;
}

std::string placement_problem(const VolumeCaseSpec& s, const MeshArrays& tool) {
  if (tool.num_points() == 0) return "the tool has no nodes";
  const Box3 b = bounding_box(tool);
  const double grow = 0.5 * longest_in_cell(tool);
  for (int a = 0; a < 3; ++a) {
    const double m = clearance(s, a);
    if (!(b.lo[a] - grow > m) || !(b.hi[a] + grow < 1.0 - m))
      return fmt::format("the tool's box grown by {} spans [{}, {}] along axis {}: not clear of the boundary by {}",
                         grow, b.lo[a] - grow, b.hi[a] + grow, a, m);
  }
  return "";
}

VolumeCaseSpec draw_volume_case(std::uint64_t seed, const VolumeCaseConstraints& fixed) {
  Rng rng(mix64(seed ^ 0x766f6c756d65ULL));
  VolumeCaseSpec s;
  s.seed = seed;
  const TargetType target = all_target_types[rng.below(all_target_types.size())];
  const ToolType tool = all_tool_types[rng.below(all_tool_types.size())];
  s.target = fixed.target.value_or(target);
  s.tool = fixed.tool.value_or(tool);
  const int attempts = all_fixed(fixed) ? 1 : 1000;
  std::string last;
  for (int i = 0; i < attempts; ++i) {
    draw_geometry(rng, s, fixed);
    if (const std::string bad = s.validate(); !bad.empty()) throw std::invalid_argument("volume-case: " + bad);
    try {
      const MeshArrays t = build_volume_tool(s);
      last = placement_problem(s, t);
      if (last.empty()) return s;
    } catch (const std::invalid_argument& e) {
      last = e.what();
    }
  }
  throw std::invalid_argument(fmt::format("volume-case seed {}: no placement in {} draws (last: {})", seed, attempts, last));
}

VolumeCaseSpec volume_case_from_bytes(std::span<const std::uint8_t> bytes) {
  std::size_t at = 0;
  auto u8 = [&]() -> unsigned { return at < bytes.size() ? bytes[at++] : (++at, 0u); };
  auto u16 = [&]() -> unsigned { const unsigned hi = u8(); return hi << 8 | u8(); };
  VolumeCaseSpec s;
  s.target = all_target_types[u8() % all_target_types.size()];
  s.tool = all_tool_types[u8() % all_tool_types.size()];
  for (int& c : s.cells) c = 4 + static_cast<int>(u8() % 7);
  s.split = u8() % 2 ? 5 : 6;
  s.jitter = std::min(static_cast<int>(u8() % 11), max_jitter_percent(s.target));
  s.res = 1 + static_cast<int>(u8() % 3);
  s.elongation = 1000 + static_cast<int>(u16() % 501);
  for (int& q : s.rotation) q = static_cast<int>(u8() % 11) - 5;
  if (s.rotation == std::array<int, 4>{0, 0, 0, 0}) s.rotation = {1, 0, 0, 0};
  s.size = 150 + static_cast<int>(u16() % 451);
  for (int& a : s.at) a = static_cast<int>(u16() % 1001);
  std::uint64_t seed = 0;
  for (int i = 0; i < 8; ++i) seed = seed << 8 | u8();
  s.seed = seed;
  auto placeable = [](const VolumeCaseSpec& t) {
    try {
      return placement_problem(t, build_volume_tool(t)).empty();
    } catch (const std::invalid_argument&) {
      return false;
    }
  };
  if (placeable(s)) return s;
  s.size = 150;
  s.at = {500, 500, 500};
  if (placeable(s)) return s;
  s.cells = {10, 10, 10};
  return s;
}

}  // namespace nhmd::gen
