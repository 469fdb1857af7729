// nhmd_queries_bench (issue 21): NHMD's queries beyond node->cells against VTK's
// vtkStaticCellLinksTemplate<int> (GetCells over the same connectivity) in the same run, on
// about 1M hexes, tets and a hybrid (hexes, prisms, pyramids, tets), ordered and shuffled node
// numbering; and the whole-mesh passes against a sort-based baseline and the time nhmd takes
// to read the mesh. Every answer of both sides is compared before anything is timed.
// Names: q/<query>/<mesh>/<order> (pairs NHMD, peer back to back: counters nhmd_ns, peer_ns,
// ratio = peer / nhmd, the median over pairs), pass/<pass>/<mesh>/<order> (NHMD against the
// sort baseline, paired the same way), vs_read/<pass>/tet/<order> (the pass paired with
// reading the same mesh: ratio = read / pass), read/<mesh>/<format>. See bench/README.md.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "generators/box.hpp"
#include "io/mesh_io.hpp"
#include "mesh/nhmd.hpp"
#if defined(NHMD_BENCH_HAVE_VTK)
#include "vtk_links.hpp"
#endif

namespace nhmd::bench {
namespace {

constexpr std::uint64_t kShuffleSeed = 0x6e686d64'0001ULL;
constexpr std::uint64_t kQuerySeed = 0x6e686d64'0021ULL;
constexpr std::size_t kQueries = std::size_t(1) << 16;

// --- the cases ----------------------------------------------------------------------------
// Cells sorted by type (stable), so that NHMD's cell ids are the input's and VTK's.
MeshArrays sorted_by_type(const MeshArrays& in) {
  MeshArrays out;
  out.points = in.points;
  for (CellType t : all_cell_types)
    for (std::size_t c = 0; c < in.num_cells(); ++c)
      if (in.cell_types[c] == t) out.add_cell(t, in.cell(c));
  return out;
}

// The surface kinds (2D cells only) exercise the passes over 2D cells: boundary_edges,
// non_manifold_edges and non_manifold_nodes' D = 2 rule; the queries run on the volume kinds.
bool surface_kind(const std::string& kind) { return kind == "sheet" || kind == "faces"; }

// sheet: a 700 x 700 grid of the plane, each square a quad or (one in three, by a fixed hash)
// two triangles: a manifold surface with a boundary, 0.65M cells.
MeshArrays sheet_mesh() {
  constexpr index_t n = 700;
  MeshArrays m;
  for (index_t j = 0; j <= n; ++j)
    for (index_t i = 0; i <= n; ++i) m.points.push_back({double(i), double(j), 0.0});
  auto at = [](index_t i, index_t j) { return j * (n + 1) + i; };
  for (index_t j = 0; j < n; ++j)
    for (index_t i = 0; i < n; ++i) {
      const index_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if ((i * 7 + j * 13) % 3 == 0) {
        m.add_cell(CellType::triangle, {a, b, c});
        m.add_cell(CellType::triangle, {a, c, d});
      } else {
        m.add_cell(CellType::quadrilateral, {a, b, c, d});
      }
    }
  return sorted_by_type(m);
}

// faces: every distinct face of a hybrid_box 30^3 as a 2D cell (triangles and quads): a
// non-manifold surface where an interior edge has 3 or more faces, 0.5M cells.
MeshArrays faces_mesh() {
  const MeshArrays vol = gen::hybrid_box({.cells = {30, 30, 30}, .seed = 21});
  const Nhmd v(vol);
  MeshArrays m;
  m.points = vol.points;
  for (FaceId f : v.unique_faces()) {
    const LocalNodes fn = v.face_nodes(f);
    std::vector<index_t> ids;
    for (NodeId x : fn.view()) ids.push_back(x.value);
    m.add_cell(ids.size() == 3 ? CellType::triangle : CellType::quadrilateral, ids);
  }
  return sorted_by_type(m);
}

MeshArrays make_mesh(const std::string& kind) {
  if (kind == "hex") return gen::hex_box({.cells = {100, 100, 100}});            // 1.00M hexes
  if (kind == "tet") return gen::tet_box({.cells = {55, 55, 55}}, 6);            // 0.998M tets
  if (kind == "sheet") return sheet_mesh();
  if (kind == "faces") return faces_mesh();
  return sorted_by_type(gen::hybrid_box({.cells = {67, 67, 67}, .seed = 21}));   // 1.03M cells, 4 types
}

void shuffle_nodes(MeshArrays& m) {
  const std::size_t n = m.num_points();
  std::vector<index_t> perm(n);
  for (std::size_t i = 0; i < n; ++i) perm[i] = static_cast<index_t>(i);
  std::mt19937_64 rng(kShuffleSeed);
  for (std::size_t i = n - 1; i > 0; --i) std::swap(perm[i], perm[rng() % (i + 1)]);
  std::vector<std::array<double, 3>> points(n);
  for (std::size_t i = 0; i < n; ++i) points[perm[i]] = m.points[i];
  m.points = std::move(points);
  for (index_t& v : m.connectivity) v = perm[v];
}

struct Case {
  std::string kind;
  bool shuffled = false;
  MeshArrays mesh;
  std::unique_ptr<Nhmd> nh;
  std::vector<index_t> nodes;
  std::vector<std::array<index_t, 2>> edges;
  std::vector<FaceId> faces;
#if defined(NHMD_BENCH_HAVE_VTK)
  std::unique_ptr<VtkLinks> vtk;
  VtkLinks::Ids vtk_nodes;
  VtkLinks::Edges vtk_edges, vtk_faces;  // faces: (cell, VTK local face)
#endif
  std::string disagreement;
};
std::unique_ptr<Case> g_case;

#if defined(NHMD_BENCH_HAVE_VTK)
std::string check_agreement(const Case& c);
#endif

Case& get_case(const std::string& kind, bool shuffled) {
  if (g_case && g_case->kind == kind && g_case->shuffled == shuffled) return *g_case;
  g_case.reset();
  auto c = std::make_unique<Case>();
  c->kind = kind;
  c->shuffled = shuffled;
  c->mesh = make_mesh(kind);
  if (shuffled) shuffle_nodes(c->mesh);
  c->nh = std::make_unique<Nhmd>(c->mesh);
  const Nhmd& m = *c->nh;
  std::mt19937_64 rng(kQuerySeed);
  for (std::size_t i = 0; i < (surface_kind(kind) ? 0 : kQueries); ++i) {
    c->nodes.push_back(static_cast<index_t>(rng() % m.num_nodes()));
    const CellId cell(static_cast<index_t>(rng() % m.num_cells()));
    const auto& d = descriptor(m.type(cell));
    const auto [a, b] = m.edge_nodes({cell, static_cast<std::uint8_t>(rng() % d.num_edges)});
    c->edges.push_back({a.value, b.value});
    const CellId fcell(static_cast<index_t>(rng() % m.num_cells()));
    c->faces.push_back({fcell, static_cast<std::uint8_t>(rng() % descriptor(m.type(fcell)).num_faces)});
  }
#if defined(NHMD_BENCH_HAVE_VTK)
  if (surface_kind(kind)) {
    g_case = std::move(c);
    return *g_case;
  }
  VtkLinks::Ids offsets{0}, conn;
  std::vector<std::uint8_t> types;
  for (std::size_t k = 0; k < c->mesh.num_cells(); ++k) {
    const CellType t = c->mesh.cell_types[k];
    const auto nodes = c->mesh.cell(k);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      conn.push_back(static_cast<std::int32_t>(t == CellType::prism ? nodes[prism_vtk_permutation[i]] : nodes[i]));
    offsets.push_back(static_cast<std::int32_t>(conn.size()));
    types.push_back(static_cast<std::uint8_t>(vtk_type_id(t)));
  }
  c->vtk = std::make_unique<VtkLinks>(c->mesh.num_points(), offsets, conn, std::move(types));
  c->vtk->build(true);
  c->vtk_nodes.assign(c->nodes.begin(), c->nodes.end());
  for (const auto& e : c->edges)
    c->vtk_edges.push_back({static_cast<std::int32_t>(e[0]), static_cast<std::int32_t>(e[1])});
  for (FaceId f : c->faces) {
    std::vector<std::int32_t> fn;
    for (NodeId v : m.face_nodes(f).view()) fn.push_back(static_cast<std::int32_t>(v.value));
    const auto cell = static_cast<std::int32_t>(f.cell.value);
    c->vtk_faces.push_back({cell, c->vtk->vtk_face_of(cell, fn)});
  }
  c->disagreement = check_agreement(*c);
#endif
  g_case = std::move(c);
  return *g_case;
}

// --- NHMD's batches -------------------------------------------------------------------------
std::uint64_t nhmd_edge_cells(const Case& c) {
  static std::vector<CellId> out;
  std::uint64_t sum = 0;
  for (const auto& e : c.edges) {
    c.nh->cells_around_edge(NodeId(e[0]), NodeId(e[1]), out);
    for (CellId x : out) sum += x.value;
  }
  return sum;
}
std::uint64_t nhmd_edge_local(const Case& c) {
  static std::vector<EdgeId> out;
  std::uint64_t sum = 0;
  for (const auto& e : c.edges) {
    c.nh->edge_occurrences(NodeId(e[0]), NodeId(e[1]), out);
    for (EdgeId x : out) sum += x.cell.value + x.local;
  }
  return sum;
}
std::uint64_t nhmd_face_cells(const Case& c) {
  static std::vector<FaceId> out;
  std::uint64_t sum = 0;
  for (FaceId f : c.faces) {
    c.nh->faces_across(f, out);
    for (FaceId x : out) sum += x.cell.value;
  }
  return sum;
}
std::uint64_t nhmd_node_nodes(const Case& c) {
  static std::vector<NodeId> out;
  std::uint64_t sum = 0;
  for (index_t n : c.nodes) {
    c.nh->nodes_around_node(NodeId(n), out);
    for (NodeId x : out) sum += x.value;
  }
  return sum;
}

#if defined(NHMD_BENCH_HAVE_VTK)
std::string check_agreement(const Case& c) {
  const Nhmd& m = *c.nh;
  const VtkLinks& v = *c.vtk;
  std::vector<CellId> cells;
  std::vector<EdgeId> occ;
  std::vector<FaceId> across;
  std::vector<NodeId> nodes;
  for (std::size_t i = 0; i < kQueries; ++i) {
    const auto [a, b] = c.edges[i];
    m.cells_around_edge(NodeId(a), NodeId(b), cells);
    std::vector<std::int64_t> mine;
    for (CellId x : cells) mine.push_back(x.value);
    if (mine != v.edge_cells(c.vtk_edges[i][0], c.vtk_edges[i][1]))
      return fmt::format("edge {}-{} (query {}): edge->cells differ", a, b, i);
    m.edge_occurrences(NodeId(a), NodeId(b), occ);
    std::vector<std::array<std::int64_t, 3>> locals;
    for (EdgeId o : occ) {
      const auto [p, q] = m.edge_nodes(o);
      locals.push_back({o.cell.value, std::min(p.value, q.value), std::max(p.value, q.value)});
    }
    if (locals != v.edge_locals(c.vtk_edges[i][0], c.vtk_edges[i][1]))
      return fmt::format("edge {}-{} (query {}): edge->(cell, local edge) differ", a, b, i);
    if (c.vtk_faces[i][1] < 0) return fmt::format("face query {}: no VTK face with its nodes", i);
    m.faces_across(c.faces[i], across);
    mine.clear();
    for (FaceId x : across) mine.push_back(x.cell.value);
    if (mine != v.face_cells(c.vtk_faces[i][0], c.vtk_faces[i][1]))
      return fmt::format("face {}:{} (query {}): cells across differ", c.faces[i].cell.value, c.faces[i].local, i);
    m.nodes_around_node(NodeId(c.nodes[i]), nodes);
    mine.clear();
    for (NodeId x : nodes) mine.push_back(x.value);
    if (mine != v.node_nodes(c.vtk_nodes[i])) return fmt::format("node {} (query {}): node->nodes differ", c.nodes[i], i);
  }
  return {};
}
#endif

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

// Times a and b back to back per iteration (the first alternates), keeps b_time / a_time.
template <class A, class B>
void paired(benchmark::State& state, double per, A&& a, B&& b, bool same_checksum) {
  using clock = std::chrono::steady_clock;
  std::vector<double> ratio, ta, tb;
  std::uint64_t sa = 0, sb = 0;
  bool b_first = false;
  for (auto _ : state) {
    double t[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      const bool run_a = (k == 0) != b_first;
      const auto t0 = clock::now();
      if (run_a)
        benchmark::DoNotOptimize(sa = a());
      else
        benchmark::DoNotOptimize(sb = b());
      t[run_a ? 0 : 1] = std::chrono::duration<double>(clock::now() - t0).count();
    }
    b_first = !b_first;
    state.SetIterationTime(t[0] + t[1]);
    ta.push_back(t[0]);
    tb.push_back(t[1]);
    ratio.push_back(t[1] / t[0]);
  }
  if (same_checksum && sa != sb) {
    state.SkipWithError(fmt::format("checksums differ: nhmd {} peer {}", sa, sb).c_str());
    return;
  }
  state.counters["nhmd_ns"] = quantile(ta, 0.5) * 1e9 / per;
  state.counters["peer_ns"] = quantile(tb, 0.5) * 1e9 / per;
  state.counters["ratio"] = quantile(ratio, 0.5);
  state.counters["ratio_p10"] = quantile(ratio, 0.1);
  state.counters["ratio_p90"] = quantile(ratio, 0.9);
  state.counters["pairs"] = static_cast<double>(ratio.size());
}

#if defined(NHMD_BENCH_HAVE_VTK)
void query_pair(benchmark::State& state, std::string kind, bool shuffled, std::string query) {
  const Case& c = get_case(kind, shuffled);
  if (!c.disagreement.empty()) {
    state.SkipWithError(c.disagreement.c_str());
    return;
  }
  const VtkLinks& v = *c.vtk;
  const double per = kQueries;
  if (query == "edge_cells")
    paired(state, per, [&] { return nhmd_edge_cells(c); }, [&] { return v.edge_query_batch(c.vtk_edges); }, true);
  else if (query == "edge_local")
    paired(state, per, [&] { return nhmd_edge_local(c); }, [&] { return v.edge_local_batch(c.vtk_edges); },
           false);  // VTK numbers some local edges otherwise (hex 10/11, wedge): the answers were compared
  else if (query == "face_cells")
    paired(state, per, [&] { return nhmd_face_cells(c); }, [&] { return v.face_query_batch(c.vtk_faces); }, true);
  else if (query == "node_nodes")
    paired(state, per, [&] { return nhmd_node_nodes(c); }, [&] { return v.node_nodes_batch(c.vtk_nodes); }, true);
  state.counters["cells"] = static_cast<double>(c.nh->num_cells());
}
#endif

// --- whole-mesh passes and the sort-based baseline ------------------------------------------
// The baseline: every face (edge) of the selected cells as (sorted node ids, id) in one array,
// std::sort, one scan over the runs of equal keys; the chosen ids sorted back into id order.
struct FaceRec {
  std::array<index_t, 4> key;
  FaceId id;
  bool operator<(const FaceRec& o) const { return std::tie(key, id) < std::tie(o.key, o.id); }
};
struct EdgeRec {
  std::array<index_t, 2> key;
  EdgeId id;
  bool operator<(const EdgeRec& o) const { return std::tie(key, id) < std::tie(o.key, o.id); }
};
// The scan both record kinds share: sort, one pass over the runs of equal keys, the first id of
// each run whose length `keep` accepts, the ids back in id order.
template <class Rec, class Keep>
auto kept_runs(std::vector<Rec>& recs, Keep keep) {
  std::sort(recs.begin(), recs.end());
  std::vector<decltype(Rec::id)> out;
  for (std::size_t g = 0; g < recs.size();) {
    std::size_t h = g + 1;
    while (h < recs.size() && recs[h].key == recs[g].key) ++h;
    if (keep(h - g)) out.push_back(recs[g].id);
    g = h;
  }
  std::sort(out.begin(), out.end());
  return out;
}
template <class Keep>
std::vector<FaceId> baseline_faces(const Nhmd& m, int min_dim, Keep keep) {
  std::vector<FaceRec> recs;
  for (index_t c = 0; c < m.num_cells(); ++c) {
    const auto& d = descriptor(m.type(CellId(c)));
    if (d.dimension < min_dim) continue;
    for (int lf = 0; lf < d.num_faces; ++lf) {
      const FaceId f{CellId(c), static_cast<std::uint8_t>(lf)};
      const LocalNodes fn = m.face_nodes(f);
      FaceRec r{{invalid_index, invalid_index, invalid_index, invalid_index}, f};
      for (int i = 0; i < fn.size; ++i) r.key[i] = fn.nodes[i].value;
      std::sort(r.key.begin(), r.key.end());
      recs.push_back(r);
    }
  }
  return kept_runs(recs, keep);
}
std::vector<EdgeId> baseline_unique_edges(const Nhmd& m) {
  std::vector<EdgeRec> recs;
  for (index_t c = 0; c < m.num_cells(); ++c) {
    const auto& d = descriptor(m.type(CellId(c)));
    for (int le = 0; le < d.num_edges; ++le) {
      const EdgeId e{CellId(c), static_cast<std::uint8_t>(le)};
      const auto [a, b] = m.edge_nodes(e);
      recs.push_back({{std::min(a.value, b.value), std::max(a.value, b.value)}, e});
    }
  }
  std::sort(recs.begin(), recs.end());
  std::vector<EdgeId> out;
  for (std::size_t g = 0; g < recs.size(); ++g)
    if (g == 0 || recs[g].key != recs[g - 1].key) out.push_back(recs[g].id);
  std::sort(out.begin(), out.end());
  return out;
}

// Edges of the 2D cells, sorted; a run of one occurrence is a boundary edge, of three or more
// a non-manifold one (the first occurrence of each is chosen, as NHMD's passes do).
template <class Keep>
std::vector<EdgeId> baseline_surface_edges(const Nhmd& m, Keep keep) {
  std::vector<EdgeRec> recs;
  for (index_t c = 0; c < m.num_cells(); ++c) {
    const auto& d = descriptor(m.type(CellId(c)));
    if (d.dimension != 2) continue;
    for (int le = 0; le < d.num_edges; ++le) {
      const EdgeId e{CellId(c), static_cast<std::uint8_t>(le)};
      const auto [a, b] = m.edge_nodes(e);
      recs.push_back({{std::min(a.value, b.value), std::max(a.value, b.value)}, e});
    }
  }
  return kept_runs(recs, keep);
}

// non_manifold_nodes by sorting, for a mesh whose cells all have one dimension D (2 or 3):
// every (D-1)-entity of every cell (edges of 2D cells, faces of 3D cells) with its sorted node
// ids, one std::sort; a run of two joins the two cells' occurrences of each of the entity's
// nodes (union-find over the connectivity positions), a run of three or more marks its nodes;
// a node whose occurrences end in more than one set is not one fan either.
std::vector<NodeId> baseline_non_manifold_nodes(const Nhmd& m) {
  struct Rec {
    std::array<index_t, 4> key;
    index_t cell;
    std::uint8_t local;
    bool operator<(const Rec& o) const { return std::tie(key, cell, local) < std::tie(o.key, o.cell, o.local); }
  };
  const index_t nc = m.num_cells();
  std::vector<index_t> first(nc + 1, 0);
  int dim = -1;
  for (index_t c = 0; c < nc; ++c) {
    const auto& d = descriptor(m.type(CellId(c)));
    if (dim < 0) dim = d.dimension;
    if (d.dimension != dim || dim < 2) throw std::runtime_error("baseline_non_manifold_nodes: one dimension >= 2 only");
    first[c + 1] = first[c] + static_cast<index_t>(d.num_nodes);
  }
  // The local nodes of entity `local` of cell c: an edge (D = 2) or a face (D = 3).
  auto entity = [&](index_t c, int local, std::array<int, 4>& ln) {
    const auto& d = descriptor(m.type(CellId(c)));
    if (dim == 2) {
      ln = {d.edges[local][0], d.edges[local][1], -1, -1};
      return 2;
    }
    const LocalFace& f = d.faces[local];
    for (int i = 0; i < f.size; ++i) ln[i] = f.nodes[i];
    return int(f.size);
  };
  std::vector<Rec> recs;
  for (index_t c = 0; c < nc; ++c) {
    const auto& d = descriptor(m.type(CellId(c)));
    for (int le = 0; le < (dim == 2 ? d.num_edges : d.num_faces); ++le) {
      std::array<int, 4> ln{};
      const int k = entity(c, le, ln);
      Rec r{{invalid_index, invalid_index, invalid_index, invalid_index}, c, static_cast<std::uint8_t>(le)};
      for (int i = 0; i < k; ++i) r.key[i] = m.node(CellId(c), ln[i]).value;
      std::sort(r.key.begin(), r.key.end());
      recs.push_back(r);
    }
  }
  std::sort(recs.begin(), recs.end());
  std::vector<index_t> parent(first[nc]);
  for (index_t i = 0; i < first[nc]; ++i) parent[i] = i;
  auto find = [&](index_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> bad(m.num_nodes(), 0);
  for (std::size_t g = 0; g < recs.size();) {
    std::size_t h = g + 1;
    while (h < recs.size() && recs[h].key == recs[g].key) ++h;
    std::array<int, 4> la{}, lb{};
    const int k = entity(recs[g].cell, recs[g].local, la);
    if (h - g >= 3) {
      for (int i = 0; i < k; ++i) bad[m.node(CellId(recs[g].cell), la[i]).value] = 1;
    } else if (h - g == 2) {
      entity(recs[g + 1].cell, recs[g + 1].local, lb);
      for (int i = 0; i < k; ++i) {
        const index_t x = m.node(CellId(recs[g].cell), la[i]).value;
        for (int j = 0; j < k; ++j)
          if (m.node(CellId(recs[g + 1].cell), lb[j]).value == x)
            parent[find(first[recs[g].cell] + la[i])] = find(first[recs[g + 1].cell] + lb[j]);
      }
    }
    g = h;
  }
  std::vector<index_t> root(m.num_nodes(), invalid_index);
  for (index_t c = 0; c < nc; ++c)
    for (index_t p = first[c]; p < first[c + 1]; ++p) {
      const index_t x = m.node(CellId(c), static_cast<int>(p - first[c])).value;
      const index_t r = find(p);
      if (root[x] == invalid_index)
        root[x] = r;
      else if (root[x] != r)
        bad[x] = 1;
    }
  std::vector<NodeId> out;
  for (index_t x = 0; x < m.num_nodes(); ++x)
    if (bad[x]) out.push_back(NodeId(x));
  return out;
}

std::uint64_t digest(const std::vector<NodeId>& v) {
  std::uint64_t h = v.size();
  for (NodeId x : v) h = h * 1000003 + x.value;
  return h;
}
template <class T>
std::uint64_t digest(const std::vector<T>& v) {
  std::uint64_t h = v.size();
  for (const T& x : v) h = h * 1000003 + x.cell.value * 16 + x.local;
  return h;
}

void pass_pair(benchmark::State& state, std::string kind, bool shuffled, std::string pass) {
  const Case& c = get_case(kind, shuffled);
  const Nhmd& m = *c.nh;
  const double per = 1.0;  // ns per pass
  if (pass == "boundary_faces")
    paired(state, per, [&] { return digest(m.boundary_faces()); },
           [&] { return digest(baseline_faces(m, 3, [](std::size_t n) { return n == 1; })); }, true);
  else if (pass == "non_manifold_faces")
    paired(state, per, [&] { return digest(m.non_manifold_faces()); },
           [&] { return digest(baseline_faces(m, 3, [](std::size_t n) { return n >= 3; })); }, true);
  else if (pass == "unique_faces")
    paired(state, per, [&] { return digest(m.unique_faces()); },
           [&] { return digest(baseline_faces(m, 2, [](std::size_t) { return true; })); }, true);
  else if (pass == "unique_edges")
    paired(state, per, [&] { return digest(m.unique_edges()); }, [&] { return digest(baseline_unique_edges(m)); }, true);
  else if (pass == "boundary_edges")
    paired(state, per, [&] { return digest(m.boundary_edges()); },
           [&] { return digest(baseline_surface_edges(m, [](std::size_t n) { return n == 1; })); }, true);
  else if (pass == "non_manifold_edges")
    paired(state, per, [&] { return digest(m.non_manifold_edges()); },
           [&] { return digest(baseline_surface_edges(m, [](std::size_t n) { return n >= 3; })); }, true);
  else if (pass == "non_manifold_nodes")
    paired(state, per, [&] { return digest(m.non_manifold_nodes()); },
           [&] { return digest(baseline_non_manifold_nodes(m)); }, true);
  state.counters["cells"] = static_cast<double>(m.num_cells());
}

// A pass against reading the same mesh (io::read_mesh of a binary legacy VTK file, nhmd's
// fastest reader, written once untimed), back to back: ratio = read time / pass time, so the
// issue's "within 2x of the read" is ratio >= 0.5.
void pass_vs_read(benchmark::State& state, std::string kind, bool shuffled, std::string pass) {
  const Case& c = get_case(kind, shuffled);
  const Nhmd& m = *c.nh;
  const std::string path = fmt::format("/tmp/nhmd_queries_bench_vs_read_{}.vtk", shuffled ? "s" : "o");
  io::write_mesh(path, c.mesh, {.binary = true});
  auto read = [&] {
    MeshArrays r = io::read_mesh(path);
    return static_cast<std::uint64_t>(r.num_cells());
  };
  auto run = [&]() -> std::uint64_t {
    if (pass == "boundary_faces") return m.boundary_faces().size();
    if (pass == "non_manifold_faces") return m.non_manifold_faces().size();
    if (pass == "unique_faces") return m.unique_faces().size();
    if (pass == "unique_edges") return m.unique_edges().size();
    if (pass == "non_manifold_edges") return m.non_manifold_edges().size();
    return m.non_manifold_nodes().size();
  };
  paired(state, 1.0, run, read, false);
  std::remove(path.c_str());
}

// Reading the mesh with nhmd (io::read_mesh: the file's bytes and their parse) and building
// the NHMD structure, the yardstick of the passes: the file is written once, untimed.
void read_mesh_bench(benchmark::State& state, std::string kind, std::string ext, bool binary) {
  const Case& c = get_case(kind, false);
  const std::string path = fmt::format("/tmp/nhmd_queries_bench_{}{}.{}", kind, binary ? "_bin" : "", ext);
  io::write_mesh(path, c.mesh, {.binary = binary});
  std::size_t cells = 0;
  for (auto _ : state) {
    MeshArrays m = io::read_mesh(path);
    cells = m.num_cells();
    benchmark::DoNotOptimize(m.connectivity.data());
  }
  std::remove(path.c_str());
  state.counters["cells"] = static_cast<double>(cells);
}
void build_bench(benchmark::State& state, std::string kind) {
  const Case& c = get_case(kind, false);
  for (auto _ : state) {
    Nhmd m(c.mesh);
    benchmark::DoNotOptimize(m.cj().data());
  }
}

void register_all() {
  for (const std::string kind : {"sheet", "faces"})
    for (bool shuffled : {false, true}) {
      const std::string base = fmt::format("{}/{}", kind, shuffled ? "shuffled" : "ordered");
      for (const std::string p : {"boundary_edges", "non_manifold_edges", "non_manifold_nodes", "unique_edges"})
        benchmark::RegisterBenchmark(fmt::format("pass/{}/{}", p, base).c_str(), pass_pair, kind, shuffled, p)
            ->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(4);
    }
  for (const std::string kind : {"hex", "tet", "mixed"}) {
    for (bool shuffled : {false, true}) {
      const std::string base = fmt::format("{}/{}", kind, shuffled ? "shuffled" : "ordered");
#if defined(NHMD_BENCH_HAVE_VTK)
      for (const std::string q : {"edge_cells", "edge_local", "face_cells", "node_nodes"})
        benchmark::RegisterBenchmark(fmt::format("q/{}/{}", q, base).c_str(), query_pair, kind, shuffled, q)
            ->Unit(benchmark::kMicrosecond)->UseManualTime()->Iterations(40);
#endif
      for (const std::string p : {"boundary_faces", "non_manifold_faces", "unique_faces", "unique_edges",
                                  "non_manifold_nodes"})
        benchmark::RegisterBenchmark(fmt::format("pass/{}/{}", p, base).c_str(), pass_pair, kind, shuffled, p)
            ->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(4);
      if (kind == "tet")
        for (const std::string p : {"boundary_faces", "non_manifold_faces", "unique_faces", "unique_edges",
                                    "non_manifold_edges", "non_manifold_nodes"})
          benchmark::RegisterBenchmark(fmt::format("vs_read/{}/{}", p, base).c_str(), pass_vs_read, kind, shuffled, p)
              ->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(4);
      if (!shuffled) {
        for (bool binary : {true, false})
          for (const std::string ext : {"msh", "vtk"})
            benchmark::RegisterBenchmark(fmt::format("read/{}/{}_{}", kind, ext, binary ? "binary" : "ascii").c_str(),
                                         read_mesh_bench, kind, ext, binary)
                ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
        benchmark::RegisterBenchmark(fmt::format("build/{}", kind).c_str(), build_bench, kind)
            ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
      }
    }
  }
}

}  // namespace
}  // namespace nhmd::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 3;
  benchmark::AddCustomContext("shuffle_seed", fmt::format("{:#x}", nhmd::bench::kShuffleSeed));
  benchmark::AddCustomContext("query_seed", fmt::format("{:#x}", nhmd::bench::kQuerySeed));
  {
    std::ifstream f("/proc/loadavg");
    std::string a, b, c;
    f >> a >> b >> c;
    benchmark::AddCustomContext("loadavg_at_start", a + " " + b + " " + c);
  }
  nhmd::bench::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
