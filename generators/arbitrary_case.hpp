// RapidCheck generators of insertion cases (target, tool):
// - arbitrary_insertion_case: drawn from the catalogue's case kinds (generators/catalog.hpp):
//   kind, seed, transform and target jitter are random and shrink towards the first kind, seed
//   0, no transform and no jitter;
// - arbitrary_volume_case: the random volume case of generators/volume_case.hpp (its header
//   has the distribution), drawn from a RapidCheck-chosen seed; it shrinks the spec towards a
//   small, simple case (tool res 1, 4 cells per axis, no rotation, jitter or elongation, the
//   tool centred, size 0.15), keeping only candidates whose placement still holds. RapidCheck's
//   size parameter is not used: every run draws from the distribution of the header.
// A counterexample prints as the `nhmd generate` command that remakes it. Header-only: include
// after <rapidcheck.h>.
#pragma once
#include <rapidcheck.h>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "generators/catalog.hpp"
#include "generators/volume_case.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen {

struct InsertionCase {
  std::string kind;
  Params params;
  MeshArrays target, tool;
  /// The command that writes this case: target.vtk and tool.vtk.
  [[nodiscard]] std::string command() const {
    std::string c = "nhmd generate " + kind + " --seed " + std::to_string(params.seed);
    if (params.transform != "none") c += " --transform " + params.transform;
    if (params.jitter) c += " --jitter " + std::to_string(*params.jitter);
    return c + " -o target.vtk --tool-output tool.vtk";
  }
};

inline void showValue(const InsertionCase& c, std::ostream& os) {
  os << "InsertionCase{" << c.command() << "; target " << c.target.num_cells() << " cells, tool "
     << c.tool.num_cells() << " cells}";
}

/// The names of the catalogue's insertion-case kinds, in catalogue order.
inline std::vector<std::string> case_kind_names() {
  std::vector<std::string> names;
  for (const Kind& k : all_kinds())
    if (k.role == Role::insertion_case) names.emplace_back(k.name);
  return names;
}

/// Random insertion cases; `kinds` restricts the choice (default: every case kind).
inline rc::Gen<InsertionCase> arbitrary_insertion_case(std::vector<std::string> kinds = case_kind_names()) {
  return rc::gen::apply(
      [](const std::string& kind, unsigned seed, const std::string& transform, int jitter_percent) {
        InsertionCase c;
        c.kind = kind;
        c.params.seed = seed;
        c.params.transform = transform;
        if (jitter_percent > 0) c.params.jitter = jitter_percent / 100.0;
        Generated g = generate(*find_kind(kind), c.params);
        c.target = std::move(g.mesh);
        c.tool = std::move(*g.tool);
        return c;
      },
      rc::gen::elementOf(kinds), rc::gen::inRange(0u, 1000000u),
      rc::gen::element<std::string>("none", "translate", "rotate"), rc::gen::inRange(0, 11));
}

/// A drawn volume case with its meshes.
struct VolumeInsertionCase {
  VolumeCaseSpec spec;
  MeshArrays target, tool;
  [[nodiscard]] std::string command() const { return spec.command(); }
};

inline void showValue(const VolumeInsertionCase& c, std::ostream& os) {
  os << "VolumeInsertionCase{" << c.command() << "; target " << c.target.num_cells() << " cells, tool "
     << c.tool.num_cells() << " cells}";
}

/// True if the spec validates and its tool can be placed clear of the boundary.
inline bool volume_spec_placeable(const VolumeCaseSpec& s) {
  if (!s.validate().empty()) return false;
  try {
    return placement_problem(s, build_volume_tool(s)).empty();
  } catch (const std::invalid_argument&) {
    return false;
  }
}

/// Simpler specs than s, one field at a time, most simplifying first; each still placeable.
/// The types are kept unless free_types (then they shrink towards hex and tet-ball).
inline rc::Seq<VolumeCaseSpec> shrink_volume_spec(const VolumeCaseSpec& s, bool free_types) {
  using Seq = rc::Seq<VolumeCaseSpec>;
  auto field = [s](auto set, int value, int target) {
    return rc::seq::map(rc::shrink::towards(value, target), [s, set](int v) {
      VolumeCaseSpec t = s;
      set(t, v);
      return t;
    });
  };
  std::vector<Seq> parts;
  if (free_types) {
    if (s.target != TargetType::hex) {
      VolumeCaseSpec t = s;
      t.target = TargetType::hex;
      parts.push_back(rc::seq::just(t));
    }
    if (s.tool != ToolType::tet_ball) {
      VolumeCaseSpec t = s;
      t.tool = ToolType::tet_ball;
      parts.push_back(rc::seq::just(t));
    }
  }
  parts.push_back(field([](VolumeCaseSpec& t, int v) { t.res = v; }, s.res, 1));
  for (int a = 0; a < 3; ++a)
    parts.push_back(field([a](VolumeCaseSpec& t, int v) { t.cells[a] = v; }, s.cells[a], 4));
  if (s.rotation != std::array<int, 4>{1, 0, 0, 0}) {
    VolumeCaseSpec t = s;
    t.rotation = {1, 0, 0, 0};
    parts.push_back(rc::seq::just(t));
  }
  parts.push_back(field([](VolumeCaseSpec& t, int v) { t.jitter = v; }, s.jitter, 0));
  parts.push_back(field([](VolumeCaseSpec& t, int v) { t.elongation = v; }, s.elongation, 1000));
  for (int a = 0; a < 3; ++a)
    parts.push_back(field([a](VolumeCaseSpec& t, int v) { t.at[a] = v; }, s.at[a], 500));
  parts.push_back(field([](VolumeCaseSpec& t, int v) { t.size = v; }, s.size, 150));
  parts.push_back(field([](VolumeCaseSpec& t, int v) { t.split = v; }, s.split, 6));
  if (s.seed != 0) {
    VolumeCaseSpec t = s;
    t.seed = 0;
    parts.push_back(rc::seq::just(t));
  }
  Seq all;
  for (auto& p : parts) all = rc::seq::concat(std::move(all), std::move(p));
  return rc::seq::filter(std::move(all), [](const VolumeCaseSpec& t) { return volume_spec_placeable(t); });
}

/// Random volume cases; target and tool types fixed if given (the properties per pair).
inline rc::Gen<VolumeInsertionCase> arbitrary_volume_case(std::optional<TargetType> target = std::nullopt,
                                                          std::optional<ToolType> tool = std::nullopt) {
  return rc::Gen<VolumeInsertionCase>([target, tool](const rc::Random& random, int) {
    rc::Random r = random;
    VolumeCaseConstraints fixed;
    fixed.target = target;
    fixed.tool = tool;
    const VolumeCaseSpec spec = draw_volume_case(r.next(), fixed);
    const bool free_types = !target && !tool;
    auto specs = rc::shrinkable::shrinkRecur(spec, [free_types](const VolumeCaseSpec& s) {
      return shrink_volume_spec(s, free_types);
    });
    return rc::shrinkable::map(std::move(specs), [](const VolumeCaseSpec& s) {
      VolumeCase c = build_volume_case(s);
      return VolumeInsertionCase{s, std::move(c.target), std::move(c.tool)};
    });
  });
}

}  // namespace nhmd::gen
