// The facts `nhmd info` (and `nhmd demo`) print about a mesh, computed once on the NHMD structure.
#pragma once
#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::cli {

struct MeshSummary {
  std::size_t nodes = 0;
  std::array<std::size_t, 7> cells{};
  int dimension = 0;
  std::array<double, 3> lo{}, hi{};
  std::size_t isolated_nodes = 0, boundary_faces = 0, boundary_edges = 0;
  std::size_t non_manifold_edges = 0, non_manifold_faces = 0, non_manifold_nodes = 0;
  std::size_t nnz = 0, topology_integers = 0, topology_bytes = 0, coordinate_bytes = 0;
};

[[nodiscard]] MeshSummary summarize(const MeshArrays& mesh);
[[nodiscard]] nlohmann::json to_json(const MeshSummary& s);
[[nodiscard]] std::string to_text(const MeshSummary& s, const std::string& title);

}  // namespace nhmd::cli
