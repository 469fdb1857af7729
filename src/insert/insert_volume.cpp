// The pipeline of volume targets (paper 3.3), in the order of the paper: S' (offset.cpp), the
// removal by S' (detect_volume.cpp), S'' (extract.cpp), the two-step front (front_*.cpp), the
// self-check (volume_check.cpp), the output (assemble.cpp). Where the front cannot fill a
// pocket, two remedies (beyond the paper; rounds bounded by --room-rounds, none with
// --paper-only) extract and connect again, reusing the context's structures: "move less" (the
// pocket's nodes move half as far onto S', down to not at all: a thicker gap there), then the
// local front for the pockets no star fills (front_fill.cpp, remedy_split), then a room round
// (the hole grows by one local layer around them, never into a cell with a node on the target's
// boundary), then, where the hole cannot grow, "move back" (the stuck nodes move away from the
// tool, into their kept cells, 1/8 then 1/4 of their shortest side). Where that still fails,
// the whole pipeline runs again from the offset with S' twice,
// then four times as far (the "thicker gap" runs, remedy_offset; none with --paper-only).
// Part 2 handles a tool inside the target, away from its boundary: a removal that reaches the
// target's boundary (the tool meets it or pokes out, part 3: issue 14) is reported, not written.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>
#include <map>

#include "geometry/cell_quality.hpp"
#include "geometry/cell_validity.hpp"
#include "insert/assemble.hpp"
#include "insert/context.hpp"
#include "insert/detect.hpp"
#include "insert/detect_volume.hpp"
#include "insert/evidence.hpp"
#include "insert/extract.hpp"
#include "insert/front.hpp"
#include "insert/offset.hpp"
#include "insert/phases.hpp"
#include "insert/volume_check.hpp"

namespace nhmd::insert {

namespace {

// Faces of removed 3D cells that no other 3D cell has: where the hole meets the target's own
// boundary. The first one is named in `first`.
std::size_t removed_boundary_faces(const InsertionContext& ctx, std::string& first) {
  const Nhmd& mesh = ctx.target_mesh;
  std::size_t n = 0;
  std::vector<FaceId> across;
  for (index_t c = mesh.cell_begin()[0]; c < mesh.cell_begin()[4]; ++c) {
    if (!ctx.detection.removed(TargetCell(mesh.input_cell(CellId(c))))) continue;
    const CellDescriptor& d = descriptor(mesh.type(CellId(c)));
    for (int lf = 0; lf < d.num_faces; ++lf) {
      mesh.faces_across({CellId(c), static_cast<std::uint8_t>(lf)}, across);
      if (!across.empty()) continue;
      if (n++ == 0) {
        const LocalNodes fn = mesh.face_nodes({CellId(c), static_cast<std::uint8_t>(lf)});
        first = fmt::format("a face of removed target cell {}, nodes", mesh.input_cell(CellId(c)));
        for (int i = 0; i < fn.size; ++i) first += " " + ctx.name(ctx.work.target(fn.nodes[i].value));
      }
    }
  }
  return n;
}

// The target's outer boundary (faces of one 3D cell only): its nodes and the cells with a
// node on it (every cell with a boundary face among them). Beyond the paper: the room rounds
// never remove those cells, so the hole of a
// tool inside the target stays closed however often it grows (part 2's case); and a terminal
// node on the boundary never moves (its move_scale is 0), so the target's boundary is kept
// exactly even where the hole reaches one of its nodes.
struct TargetBoundary {
  std::vector<char> nodes;  // per target node: 1 on the boundary
  /// Per target cell: 1 where a node of it is on the boundary (a face, an edge or a node).
  std::vector<char> touching;
};

TargetBoundary target_boundary(const InsertionContext& ctx) {
  const Nhmd& mesh = ctx.target_mesh;
  TargetBoundary b{std::vector<char>(ctx.target.num_points(), 0), std::vector<char>(ctx.target.num_cells(), 0)};
  std::vector<FaceId> across;
  for (index_t c = mesh.cell_begin()[0]; c < mesh.cell_begin()[4]; ++c) {
    const CellDescriptor& d = descriptor(mesh.type(CellId(c)));
    for (int lf = 0; lf < d.num_faces; ++lf) {
      mesh.faces_across({CellId(c), static_cast<std::uint8_t>(lf)}, across);
      if (!across.empty()) continue;
      const LocalNodes fn = mesh.face_nodes({CellId(c), static_cast<std::uint8_t>(lf)});
      for (int i = 0; i < fn.size; ++i) b.nodes[fn.nodes[i].value] = 1;
    }
  }
  for (std::size_t c = 0; c < ctx.target.num_cells(); ++c)
    for (index_t v : ctx.target.cell(c)) b.touching[c] = b.touching[c] || b.nodes[v];
  return b;
}

// S''' for a tool inside the target: S itself, outward (a closed shell given inward is turned).
std::vector<FrontFace> tool_side_faces(const InsertionContext& ctx) {
  const bool inward = signed_volume6(ctx.surface) < 0;
  std::vector<FrontFace> out;
  out.reserve(ctx.S.faces().size());
  for (const PolygonSurface::Face& f : ctx.S.faces()) {
    FrontFace g{f.size, {}};
    for (int i = 0; i < f.size; ++i) g.nodes[i] = ctx.work.tool(f.nodes[inward ? f.size - 1 - i : i]);
    out.push_back(g);
  }
  return out;
}

std::vector<FrontFace> target_side_faces(const InsertionContext& ctx, const Extraction& s2) {
  std::vector<FrontFace> out;
  out.reserve(s2.faces.size());
  for (const TerminalFace& f : s2.faces) {
    FrontFace g{f.size, {}};
    for (int i = 0; i < f.size; ++i) g.nodes[i] = ctx.work.target(f.nodes[i]);
    out.push_back(g);
  }
  return out;
}

MeshArrays violations_mesh(const InsertionContext& ctx, const std::vector<FailedPocket>& pockets) {
  MeshArrays m;
  std::vector<std::int64_t> pocket;
  std::map<index_t, index_t> id;
  for (std::size_t k = 0; k < pockets.size(); ++k)
    for (const FrontFace& f : pockets[k].faces) {
      std::vector<index_t> nodes;
      for (int i = 0; i < f.size; ++i) {
        auto [it, fresh] = id.try_emplace(f.nodes[i].value, static_cast<index_t>(m.points.size()));
        if (fresh) m.points.push_back(ctx.point(f.nodes[i]));
        nodes.push_back(it->second);
      }
      m.add_cell(f.size == 4 ? CellType::quadrilateral : CellType::triangle, nodes);
      pocket.push_back(static_cast<std::int64_t>(k));
    }
  m.cell_data["pocket"] = std::move(pocket);
  return m;
}

void quality(const InsertionContext& ctx, const std::vector<FillerCell>& fillers, InsertReport& r) {
  std::vector<geo::Vec3> p;
  for (const FillerCell& f : fillers) {
    if (dimension(f.type) != 3) continue;
    p.clear();
    for (int i = 0; i < num_nodes(f.type); ++i) p.push_back(ctx.point(f.nodes[i]));
    const double q = geo::corner_scaled_jacobian(f.type, p);
    InsertReport::Quality& s = r.filler_quality[static_cast<int>(f.type)];
    s.min = s.cells == 0 ? q : std::min(s.min, q);
    s.mean += q;
    ++s.cells;
  }
  for (auto& s : r.filler_quality)
    if (s.cells) s.mean /= static_cast<double>(s.cells);
}

// The "move back" steps, in shortest terminal-face sides at the node.
constexpr std::array<double, 2> kMoveBack = {0.125, 0.25};

// One run of the pipeline with S' at `fraction` of d_m. Leaves its failures in the report.
// At most `rounds` rounds of remedies (move less, the local front, room, move back), and at
// most `room` of them room rounds.
void run_volume(InsertionContext& ctx, const TargetBoundary& boundary, const InsertOptions& options, double fraction,
                int rounds, int room, Phases& phases, InsertResult& result) {
  InsertReport& r = result.report;
  phases.start("offset");
  OffsetOptions oo;
  oo.kernel_direction = !options.paper_only;  // beyond the paper (offset.hpp)
  oo.fraction = fraction;
  const OffsetSurface offset = make_offset(ctx, oo);
  r.offset_halved_nodes = offset.halved_nodes;
  r.offset_halvings = offset.halvings;
  r.offset_sharp_repairs = offset.sharp_repairs;
  r.offset_kernel_moves = offset.kernel_moves;
  if (!offset.ok()) {
    for (const auto& f : offset.failures) r.failures.push_back("offset S': " + f);
    return;
  }

  phases.start("detect");
  detect_undesired_volume(ctx, offset, options.extra_layers, options.threads);
  const Detection& det = ctx.detection;
  for (Side s : det.node_side) {
    r.target_nodes_inside += s == Side::inside;
    r.target_nodes_boundary += s == Side::boundary;
  }
  const std::vector<FrontFace> s3 = tool_side_faces(ctx);

  Extraction s2;
  VolumeConnection front;
  std::vector<double> move_scale;  // the "move less" remedy, per target node
  move_scale.assign(ctx.target.num_points(), 1.0);
  for (std::size_t v = 0; v < move_scale.size(); ++v)
    if (boundary.nodes[v]) move_scale[v] = 0.0;  // the target's boundary never moves
  std::vector<std::string> self_check;
  bool split = false;  // the local front (front_fill.cpp): once "move less" has nothing left to hold back
  int room_rounds = 0;
  for (int round = 0;; ++round) {
    const std::string again = round > 0 ? fmt::format(" (room round {})", round) : "";
    std::string first;
    if (const std::size_t open = removed_boundary_faces(ctx, first); open > 0) {
      if (round == 0)
        r.failures.push_back(fmt::format(
            "the removal reaches the target's boundary ({} faces; first: {}): a tool that meets the target's "
            "boundary or lies within one cell of it is not supported yet (insertion part 3, issue 14)",
            open, first));
      else
        r.failures.push_back(fmt::format(
            "after {} room round(s) the hole reaches the target's boundary ({} faces; first: {}), which part 2 "
            "does not handle (issue 14); the front's failures before that round follow",
            r.room_rounds, open, first));
      break;
    }
    if (det.terminal_faces.empty()) {
      r.failures.push_back("no target cell was removed around the tool: the tool does not lie inside the target "
                           "(insertion part 3, issue 14)");
      break;
    }
    phases.start("extract", again.empty() ? "" : "extract" + again);
    ExtractionOptions eo;
    eo.move = options.extract;
    if (options.paper_only) {  // the paper's single pass, no quality floor (extract.hpp)
      eo.retry_passes = 0;
      eo.min_quality = 0;
    }
    eo.move_scale = move_scale;
    s2 = extract_offset(ctx, offset, eo);
    if (!s2.ok()) {
      for (const auto& f : s2.failures) r.failures.push_back("extraction S'': " + f);
      break;
    }
    phases.start("work region", again.empty() ? "" : "work region" + again);
    ctx.index_work_region();  // the kept 1D/2D cells near the hole, for the filler guard
    phases.start("connect volume", again.empty() ? "" : "connect volume" + again);
    const std::vector<FrontFace> s2_faces = target_side_faces(ctx, s2);
    front = connect_volume(ctx, s2_faces, s3, options.paper_only, split, options.merge_pockets);
    std::vector<index_t> stuck = front.stuck_nodes;
    self_check.clear();
    if (front.ok()) {
      phases.start("self-check", again.empty() ? "" : "self-check" + again);
      Evidence ev(ctx, self_check);
      check_volume_connection(ctx, s2_faces, s3, front.cells, s2.modified_cells, ev);
      ev.close();
      stuck = ev.stuck();
    }
    if ((front.ok() && self_check.empty()) || options.paper_only || round >= rounds) break;
    // Remedies, beyond the paper. First "move less": the stuck nodes that the extraction moved
    // go half as far (after kMoveHalvings halvings, not at all), which opens the gap there.
    // Where every stuck node is already in place, the local front (front_fill.cpp) gets its turn
    // on the pockets no star fills; where that fails too, the hole grows by one local layer.
    bool held_back = false;
    if (options.extract) {
      for (index_t v : stuck) {
        if (move_scale[v] <= 0) continue;  // in place, or moved back (below)
        move_scale[v] = move_scale[v] <= 0.25 ? 0.0 : move_scale[v] * 0.5;
        held_back = true;
      }
    }
    if (held_back) {
      ++r.remedy_move_less;
      continue;
    }
    // Then the local front for the pockets no star fills, before the hole grows.
    if (!split) {
      split = true;
      continue;
    }
    phases.start("make room");
    if (room_rounds < room && make_room(ctx, stuck, &boundary.touching) > 0) {
      ++r.room_rounds;
      ++room_rounds;
      continue;
    }
    // Where the hole cannot grow there (its cells touch the target's boundary), "move back":
    // the stuck nodes move away from the tool, into their kept cells (the extraction's checks
    // keep them valid), by 1/8, then 1/4 of their shortest side: a thicker gap where the tool
    // comes within about a cell of the target's boundary. The boundary's own nodes never move.
    bool backed = false;
    if (options.extract && options.move_back) {
      for (index_t v : stuck) {
        if (boundary.nodes[v] || move_scale[v] <= -kMoveBack[1]) continue;
        move_scale[v] = move_scale[v] < 0 ? -kMoveBack[1] : -kMoveBack[0];
        backed = true;
      }
    }
    if (!backed) break;
    ++r.remedy_move_back;
  }

  r.removed = det.removed_by_type;
  r.removed_node_inside = det.removed_node_inside;
  r.removed_touching = det.removed_touching;
  r.removed_extra = det.removed_extra;
  r.removed_room = det.removed_room;
  r.terminal_nodes = det.terminal_nodes.size();
  r.terminal_faces = det.terminal_faces.size();
  r.moved_nodes = s2.moved_nodes.size();
  r.moves_full = s2.moves_full;
  r.moves_shortened = s2.moves_shortened;
  r.moves_dropped = s2.moves_dropped;
  for (TargetCell c : s2.modified_cells) ++r.modified[static_cast<int>(ctx.target.cell_types[c.value])];
  r.side_triangles = front.side_triangles;
  r.side_quads = front.side_quads;
  r.pockets_primitive = front.pockets_primitive;
  r.pockets_star = front.pockets_star;
  r.pockets_s3 = front.pockets_s3;
  r.added_points = ctx.added_points.size();
  r.remedy_point = front.remedy_point;
  r.remedy_split = front.remedy_split;
  r.remedy_side = front.remedy_side;
  r.remedy_merge = front.remedy_merge;
  for (const auto& f : front.failures) r.failures.push_back("connect volume: " + f);
  for (const auto& f : self_check) r.failures.push_back("self-check: " + f);
  for (const FillerCell& f : front.cells) ++r.added[static_cast<int>(f.type)];
  quality(ctx, front.cells, r);

  if (!r.ok()) {
    result.violations = violations_mesh(ctx, front.failed_pockets);
    return;
  }
  phases.start("assemble");
  result.mesh = assemble_output(ctx, front.cells, s2.modified_cells);
  r.output_nodes = result.mesh.num_points();
  r.output_cells = result.mesh.num_cells();
}

}  // namespace

void insert_volume(InsertionContext& ctx, const InsertOptions& options, Phases& phases, InsertResult& result) {
  InsertReport& r = result.report;
  r.volume_target = true;
  // Beyond the paper, the "thicker gap" remedy: where the pipeline fails with the paper's S'
  // (options.offset_fraction, 0.5 d_m), it runs again from the offset with S' twice, then four
  // times as far (a fine tool in a coarse target: S' so close to S that the pockets over the
  // large S'' faces cannot be filled from one point). Counted in remedy_offset; none with
  // --paper-only. Where every run fails, the failures (and --violations) reported are those of
  // the paper's run, and the last run's first failure follows them; the counts are the last
  // run's.
  // Each run gets --room-rounds rounds of remedies of every kind (move less, the local front,
  // room, move back; a case that inserts in the first run does exactly what it did without the
  // thicker runs); the thicker runs grow the hole in at most an eighth of them. Before, a
  // thicker run had an eighth of the rounds of every kind, which stopped it before the local
  // front: campaign hex seed 840 needs 6 move-less rounds and the local front at twice the
  // offset, hex seed 641 9-12 rounds, hex seed 508 17-24.
  const int runs = options.paper_only || options.room_rounds == 0 ? 1 : 3;
  std::vector<std::string> first_failures;
  MeshArrays first_violations;
  const TargetBoundary boundary = target_boundary(ctx);  // the target is the same in every run
  for (int k = 0; k < runs; ++k) {
    const int rounds = options.room_rounds;
    const int room = k == 0 ? std::numeric_limits<int>::max() : options.room_rounds / 8;
    if (k > 0) {
      r.failures.clear();
      r.added = {};
      r.modified = {};
      r.filler_quality = {};
      result.violations = MeshArrays{};
      ++r.remedy_offset;
    }
    run_volume(ctx, boundary, options, options.offset_fraction * static_cast<double>(1 << k), rounds, room, phases,
               result);
    if (r.ok()) return;
    if (k == 0) {
      first_failures = r.failures;
      first_violations = result.violations;
    }
  }
  if (runs > 1) {
    const std::string last = r.failures.empty() ? std::string("none") : r.failures.front();
    r.failures = std::move(first_failures);
    r.failures.push_back(fmt::format("the thicker-gap runs (S' at {} times the paper's offset) failed too; the "
                                     "first failure of the last: {}",
                                     1 << (runs - 1), last));
    result.violations = std::move(first_violations);
  }
}
}  // namespace nhmd::insert
