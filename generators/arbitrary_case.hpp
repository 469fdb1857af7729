// RapidCheck generator of insertion cases (target, tool) drawn from the catalogue's case
// kinds (generators/catalog.hpp): kind, seed, transform and target jitter are random and
// shrink towards the first kind, seed 0, no transform and no jitter. A counterexample prints
// as the `nhmd generate` command that remakes it. Header-only: include after <rapidcheck.h>.
#pragma once
#include <rapidcheck.h>

#include <ostream>
#include <string>
#include <vector>

#include "generators/catalog.hpp"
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

}  // namespace nhmd::gen
