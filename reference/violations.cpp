// violations.hpp: the offenders of a check as an annotated VTK mesh. Plain C++: it decides
// nothing, it copies what the oracles found.
#include "reference/violations.hpp"

#include <fmt/format.h>

#include <set>
#include <unordered_map>

namespace nhmd::ref {

io::AnnotatedVtk violations_mesh(const MeshArrays& m, const CheckReport& r) {
  io::AnnotatedVtk out;
  auto& node_id = out.point_data["node_id"];
  auto& node_pos = out.point_data["node"];
  std::unordered_map<index_t, index_t> point_of;  // checked node -> point of the file
  auto point = [&](index_t n) {
    const auto [it, added] = point_of.try_emplace(n, static_cast<index_t>(out.mesh.points.size()));
    if (added) {
      out.mesh.points.push_back(m.points[n]);
      node_id.push_back(m.node_file_id(n));
      node_pos.push_back(static_cast<std::int64_t>(n));
    }
    return it->second;
  };
  auto witness = [&](const std::array<double, 3>& p) {
    out.mesh.points.push_back(p);
    node_id.push_back(-1);
    node_pos.push_back(-1);
    return static_cast<index_t>(out.mesh.points.size() - 1);
  };
  std::set<std::string> kind_names;
  for (const Verdict& v : r.verdicts)
    for (const Offender& f : v.offenders) kind_names.insert(f.kind);
  std::map<std::string, std::int64_t> kind_code;
  for (const std::string& k : kind_names) kind_code.emplace(k, static_cast<std::int64_t>(kind_code.size()));

  // Cells first (the mesh's), vertices after them: the cell data is gathered in two parts.
  struct Tag { std::int64_t oracle, offender, role, kind; };
  std::vector<Tag> cell_tags, vertex_tags;
  for (std::size_t vi = 0; vi < r.verdicts.size(); ++vi) {
    const auto& offs = r.verdicts[vi].offenders;
    for (std::size_t oi = 0; oi < offs.size(); ++oi) {
      const Offender& f = offs[oi];
      auto tag = [&](ViolationRole role) {
        return Tag{static_cast<std::int64_t>(vi), static_cast<std::int64_t>(oi), static_cast<std::int64_t>(role),
                   kind_code.at(f.kind)};
      };
      std::vector<index_t> nodes;
      for (index_t c : f.cells) {
        if (c >= m.num_cells()) continue;
        nodes.clear();
        for (index_t n : m.cell(c)) nodes.push_back(point(n));
        out.mesh.add_cell(m.cell_types[c], nodes);
        cell_tags.push_back(tag(ViolationRole::cell));
      }
      if (f.face.size() >= 2 && f.face.size() <= 4) {
        const CellType t = f.face.size() == 2 ? CellType::line
                           : f.face.size() == 3 ? CellType::triangle
                                                : CellType::quadrilateral;
        nodes.clear();
        for (index_t n : f.face) nodes.push_back(point(n));
        out.mesh.add_cell(t, nodes);
        cell_tags.push_back(tag(ViolationRole::face));
      }
      for (index_t n : f.nodes) {
        if (n >= m.num_points()) continue;
        out.vertices.push_back(point(n));
        vertex_tags.push_back(tag(ViolationRole::node));
      }
      if (f.nodes.empty() && f.cells.empty())
        for (const auto& p : f.points) {
          out.vertices.push_back(witness(p));
          vertex_tags.push_back(tag(ViolationRole::point));
        }
    }
  }
  if (cell_tags.empty() && vertex_tags.empty()) {  // no offender: one marker, so that meshio reads it
    out.vertices.push_back(m.num_points() > 0 ? point(0) : witness({0, 0, 0}));
    if (m.num_points() == 0) node_id.back() = node_pos.back() = -1;
    vertex_tags.push_back({-1, -1, static_cast<std::int64_t>(ViolationRole::none), -1});
  }
  auto& oracle = out.cell_data["oracle"];
  auto& offender = out.cell_data["offender"];
  auto& role = out.cell_data["role"];
  auto& kind = out.cell_data["kind"];
  for (const auto* tags : {&cell_tags, &vertex_tags})
    for (const Tag& t : *tags) {
      oracle.push_back(t.oracle);
      offender.push_back(t.offender);
      role.push_back(t.role);
      kind.push_back(t.kind);
    }
  std::size_t violations = 0;
  for (std::size_t vi = 0; vi < r.verdicts.size(); ++vi) {
    out.field_data["oracle." + r.verdicts[vi].oracle] = static_cast<std::int64_t>(vi);
    violations += r.verdicts[vi].violations;
  }
  for (const auto& [ro, name] : violation_roles) out.field_data[fmt::format("role.{}", name)] = static_cast<std::int64_t>(ro);
  for (const auto& [k, code] : kind_code) out.field_data["kind." + k] = code;
  out.field_data["violations"] = static_cast<std::int64_t>(violations);
  out.field_data["passed"] = r.passed() ? 1 : 0;
  return out;
}

}  // namespace nhmd::ref
