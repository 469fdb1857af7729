#include "insert/volume_check.hpp"

#include <algorithm>
#include <map>

#include "geometry/cell_star.hpp"
#include "geometry/cell_validity.hpp"

namespace nhmd::insert {

namespace {

// A face by its work nodes (raw values) as oriented, and who has it.
struct OrientedFace {
  std::uint8_t size;
  std::array<index_t, 4> nodes;
  int who;  // >= 0: filler index; -1: S''; -2: S'''
};

using Key = std::array<index_t, 4>;

Key key_of(const OrientedFace& f) {
  Key k{invalid_index, invalid_index, invalid_index, invalid_index};
  std::copy_n(f.nodes.begin(), f.size, k.begin());
  std::sort(k.begin(), k.end());  // the invalid_index padding stays last
  return k;
}

// True if b runs through a's nodes in the opposite cyclic direction.
bool opposite(const OrientedFace& a, const OrientedFace& b) {
  if (a.size != b.size) return false;
  const int n = a.size;
  int j = 0;
  while (j < n && b.nodes[j] != a.nodes[0]) ++j;
  if (j == n) return false;
  for (int i = 0; i < n; ++i)
    if (b.nodes[(j - i + n) % n] != a.nodes[i]) return false;
  return true;
}

std::string who_name(int who) {
  if (who == -1) return "an S'' face (target side)";
  if (who == -2) return "an S''' face (tool side)";
  return fmt::format("filler cell {}", who);
}

}  // namespace

void check_volume_connection(const InsertionContext& ctx, std::span<const FrontFace> s2,
                             std::span<const FrontFace> s3, std::span<const FillerCell> fillers,
                             std::span<const TargetCell> modified, Evidence& ev) {
  auto nodes_text = [&](std::span<const index_t> raw) {
    std::string s;
    for (index_t r : raw) s += (s.empty() ? "" : ", ") + ctx.name(ctx.work.from_raw(r));
    return s;
  };
  // (a) validity.
  std::vector<geo::Vec3> p;
  for (std::size_t k = 0; k < fillers.size(); ++k) {
    const FillerCell& f = fillers[k];
    const int n = num_nodes(f.type);
    p.clear();
    for (int i = 0; i < n; ++i) p.push_back(ctx.point(f.nodes[i]));
    const bool three_d = dimension(f.type) == 3;
    std::vector<index_t> raw;
    for (int i = 0; i < n; ++i) raw.push_back(f.nodes[i].value);
    if (!three_d || geo::whole_cell_validity(f.type, p) != geo::CellValidity::valid) {
      ev.add("filler cell {} ({}) is not valid over its whole extent: {}", k, name(f.type), nodes_text(raw));
      for (int i = 0; i < n; ++i) ev.blame(f.nodes[i]);
    } else if (geo::face_seen_from_behind(f.type, raw, p, /*strict=*/true) >= 0) {
      ev.add("filler cell {} ({}) is not star-shaped from its centroid (the overlap oracle's view): {}", k,
             name(f.type), nodes_text(raw));
      for (int i = 0; i < n; ++i) ev.blame(f.nodes[i]);
    }
  }
  for (TargetCell c : modified) {
    const CellType t = ctx.target.cell_types[c.value];
    if (dimension(t) != 3) continue;
    p.clear();
    for (index_t v : ctx.target.cell(c.value)) p.push_back(ctx.target_points[v]);
    if (geo::whole_cell_validity(t, p) != geo::CellValidity::valid ||
        geo::face_seen_from_behind(t, ctx.target.cell(c.value), p, /*strict=*/true) >= 0) {
      ev.add("modified target cell {} ({}) is not valid over its whole extent, or not star-shaped from its "
             "centroid, after the extraction", c.value, name(t));
      for (index_t v : ctx.target.cell(c.value)) ev.blame(ctx.work.target(v));
    }
  }

  // (b) pairing.
  std::map<Key, std::vector<OrientedFace>> faces;
  auto add = [&](OrientedFace f) { faces[key_of(f)].push_back(f); };
  for (const FrontFace& f : s2) add({f.size, {f.nodes[0].value, f.nodes[1].value, f.nodes[2].value, f.size == 4 ? f.nodes[3].value : invalid_index}, -1});
  for (const FrontFace& f : s3) add({f.size, {f.nodes[0].value, f.nodes[1].value, f.nodes[2].value, f.size == 4 ? f.nodes[3].value : invalid_index}, -2});
  for (std::size_t k = 0; k < fillers.size(); ++k) {
    const FillerCell& f = fillers[k];
    if (dimension(f.type) != 3) continue;
    const CellDescriptor& d = descriptor(f.type);
    for (int lf = 0; lf < d.num_faces; ++lf) {
      OrientedFace o{d.faces[lf].size, {invalid_index, invalid_index, invalid_index, invalid_index}, static_cast<int>(k)};
      for (int i = 0; i < o.size; ++i) o.nodes[i] = f.nodes[d.faces[lf].nodes[i]].value;
      add(o);
    }
  }
  for (const auto& [key, list] : faces) {
    const OrientedFace& a = list[0];
    const std::span<const index_t> raw(a.nodes.data(), a.size);
    const bool paired = list.size() == 2 && opposite(list[0], list[1]) && (list[0].who >= 0 || list[1].who >= 0);
    if (paired) continue;
    if (list.size() == 1)
      ev.add("{} is met by no other cell (the gap is not closed there, or a quad meets triangles): {}",
             who_name(a.who), nodes_text(raw));
    else if (list.size() == 2 && list[0].who < 0 && list[1].who < 0)
      ev.add("an S'' face and an S''' face coincide with no cell between them: {}", nodes_text(raw));
    else if (list.size() == 2)
      ev.add("{} and {} share a face with the same orientation (they overlap): {}", who_name(list[0].who),
             who_name(list[1].who), nodes_text(raw));
    else
      ev.add("a face is shared by {} cells or surfaces ({}, {}, ...): {}", list.size(), who_name(list[0].who),
             who_name(list[1].who), nodes_text(raw));
    for (index_t r : raw) ev.blame(ctx.work.from_raw(r));
  }
}

}  // namespace nhmd::insert
