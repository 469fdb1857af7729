// gap_peers.hpp: the gap of an insertion output, a made-up gap, the measure, TetGen's and
// Gmsh's fills.
#include "bench/gap_peers.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <fmt/format.h>
#include <map>
#include <numeric>
#include <span>
#include <stdexcept>

#include "bench/gap_gmsh.hpp"
#include "generators/box.hpp"
#include "generators/shells.hpp"
#include "geometry/cell_validity.hpp"
#include "insert/origin.hpp"
#include "reference/cell_tables.hpp"
#include "reference/tetgen_wrap.hpp"

extern char** environ;

namespace nhmd::bench {
namespace {

using P3 = std::array<double, 3>;
constexpr std::int64_t kOriginTool = insert::origin::tool, kOriginFiller = insert::origin::filler;

/// A face as its sorted nodes (size 3 or 4; the unused slot is invalid_index), the key of face matching.
using FaceKey = std::array<index_t, 4>;
FaceKey key_of(std::span<const index_t> nodes) {
  FaceKey k{invalid_index, invalid_index, invalid_index, invalid_index};
  const auto n = static_cast<std::ptrdiff_t>(std::min<std::size_t>(nodes.size(), 4));
  std::copy(nodes.begin(), nodes.begin() + n, k.begin());
  std::sort(k.begin(), k.begin() + n);
  return k;
}

/// The faces of a 3D cell, outward (the descriptor's local faces), as global node lists.
template <class F>
void for_each_face(const MeshArrays& m, std::size_t c, F&& f) {
  const CellDescriptor& d = descriptor(m.cell_types[c]);
  const auto nodes = m.cell(c);
  for (int i = 0; i < d.num_faces; ++i) {
    const LocalFace& lf = d.faces[i];
    std::array<index_t, 4> g{};
    for (int k = 0; k < lf.size; ++k) g[k] = nodes[lf.nodes[k]];
    f(std::span<const index_t>(g.data(), lf.size));
  }
}

/// Signed volume of the cone of a face from `ref`, the face split by quad_split (6x the volume).
double face_cone6(const MeshArrays& m, std::span<const index_t> f, const P3& ref) {
  const auto tri = [&](index_t a, index_t b, index_t c) {
    const geo::Vec3 u = geo::sub(m.points[a], ref), v = geo::sub(m.points[b], ref), w = geo::sub(m.points[c], ref);
    return geo::dot(u, geo::cross(v, w));
  };
  if (f.size() == 3) return tri(f[0], f[1], f[2]);
  const auto s = quad_split(std::span<const index_t, 4>(f.data(), 4));
  return tri(f[s[0][0]], f[s[0][1]], f[s[0][2]]) + tri(f[s[1][0]], f[s[1][1]], f[s[1][2]]);
}

/// Verdict's scaled Jacobian of a 3D cell: the least det of the three unit edge vectors at a
/// corner (the corner tets of reference/cell_tables.hpp), times the type's scale (ideal cell 1).
double corner_scaled_jacobian(CellType t, const std::vector<geo::Vec3>& x) {
  const ref::RefCell rc = ref::ref_cell(t);
  double q = std::numeric_limits<double>::infinity();
  for (const ref::CornerTet& ct : rc.corners) {
    std::array<geo::Vec3, 3> e;
    bool zero = false;
    for (int i = 0; i < 3; ++i) {
      e[i] = geo::sub(x[ct[i + 1]], x[ct[0]]);
      const double n = geo::norm(e[i]);
      if (n == 0) zero = true;
      else e[i] = geo::scale(e[i], 1 / n);
    }
    q = std::min(q, zero ? 0.0 : rc.jacobian_scale * geo::dot(e[0], geo::cross(e[1], e[2])));
  }
  return q;
}

/// Connected shells of a face mesh (faces sharing an edge), as lists of face indices.
std::vector<std::vector<std::size_t>> shells(const MeshArrays& b) {
  std::vector<std::size_t> parent(b.num_cells());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::map<std::pair<index_t, index_t>, std::size_t> edge_face;
  for (std::size_t c = 0; c < b.num_cells(); ++c) {
    const auto f = b.cell(c);
    for (std::size_t i = 0; i < f.size(); ++i) {
      const index_t p = f[i], q = f[(i + 1) % f.size()];
      const auto e = std::minmax(p, q);
      auto [it, fresh] = edge_face.emplace(std::pair{e.first, e.second}, c);
      if (!fresh) parent[find(c)] = find(it->second);
    }
  }
  std::map<std::size_t, std::vector<std::size_t>> by_root;
  for (std::size_t c = 0; c < b.num_cells(); ++c) by_root[find(c)].push_back(c);
  std::vector<std::vector<std::size_t>> out;
  for (auto& [root, faces] : by_root) out.push_back(std::move(faces));
  return out;
}

double thread_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

P3 box_centre(const MeshArrays& m) {
  P3 lo = m.points.at(0), hi = lo;
  for (const P3& p : m.points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  return geo::midpoint(lo, hi);
}

double shell_volume(const MeshArrays& b, const std::vector<std::size_t>& faces, const P3& ref) {
  double v6 = 0;
  for (std::size_t c : faces) v6 += face_cone6(b, b.cell(c), ref);
  return v6 / 6;
}

}  // namespace

Gap gap_of_insertion(const MeshArrays& out, MeshArrays* fill) {
  const auto it = out.cell_data.find("origin");
  if (it == out.cell_data.end() || it->second.size() != out.num_cells())
    throw std::runtime_error("gap_of_insertion: the output has no cell data 'origin' (one value per cell)");
  const std::vector<std::int64_t>& origin = it->second;
  // Faces of the filler cells: count, and the first (outward) node list of each.
  std::map<FaceKey, std::pair<int, std::vector<index_t>>> faces;
  std::size_t fillers = 0;
  for (std::size_t c = 0; c < out.num_cells(); ++c) {
    if (origin[c] != kOriginFiller) continue;
    if (dimension(out.cell_types[c]) != 3)
      throw std::runtime_error(fmt::format("gap_of_insertion: filler cell {} is not a 3D cell", c));
    ++fillers;
    for_each_face(out, c, [&](std::span<const index_t> f) {
      auto& e = faces[key_of(f)];
      if (e.first++ == 0) e.second.assign(f.begin(), f.end());
    });
  }
  if (fillers == 0) throw std::runtime_error("gap_of_insertion: the output has no filler cells (origin 3)");
  // Boundary nodes numbered first, in output order; then the fill's other nodes.
  std::vector<index_t> map(out.num_points(), invalid_index);
  std::vector<char> on_boundary(out.num_points(), 0);
  for (const auto& [k, e] : faces) {
    if (e.first > 2)
      throw std::runtime_error(fmt::format("gap_of_insertion: a face of {} filler cells (nodes {} {} {})", e.first,
                                           e.second[0], e.second[1], e.second[2]));
    if (e.first == 1)
      for (index_t n : e.second) on_boundary[n] = 1;
  }
  Gap gap;
  for (std::size_t n = 0; n < out.num_points(); ++n)
    if (on_boundary[n]) {
      map[n] = static_cast<index_t>(gap.boundary.points.size());
      gap.boundary.points.push_back(out.points[n]);
    }
  for (const auto& [k, e] : faces) {
    if (e.first != 1) continue;
    std::vector<index_t> f;
    for (index_t n : e.second) f.push_back(map[n]);
    gap.boundary.add_cell(f.size() == 3 ? CellType::triangle : CellType::quadrilateral, f);
  }
  if (fill) {
    *fill = MeshArrays{};
    fill->points = gap.boundary.points;
    for (std::size_t c = 0; c < out.num_cells(); ++c) {
      if (origin[c] != kOriginFiller) continue;
      std::vector<index_t> nodes;
      for (index_t n : out.cell(c)) {
        if (map[n] == invalid_index) {
          map[n] = static_cast<index_t>(fill->points.size());
          fill->points.push_back(out.points[n]);
        }
        nodes.push_back(map[n]);
      }
      fill->add_cell(out.cell_types[c], nodes);
    }
  }
  // Holes: a tool cell on each inner shell.
  std::map<FaceKey, std::size_t> tool_face;
  for (std::size_t c = 0; c < out.num_cells(); ++c)
    if (origin[c] == kOriginTool && dimension(out.cell_types[c]) == 3)
      for_each_face(out, c, [&](std::span<const index_t> f) { tool_face.emplace(key_of(f), c); });
  std::vector<index_t> back(gap.boundary.num_points());
  for (std::size_t n = 0; n < out.num_points(); ++n)
    if (on_boundary[n]) back[map[n]] = static_cast<index_t>(n);
  const P3 ref = box_centre(gap.boundary);
  for (const auto& shell : shells(gap.boundary)) {
    if (shell_volume(gap.boundary, shell, ref) > 0) continue;
    std::vector<index_t> f;
    for (index_t n : gap.boundary.cell(shell.front())) f.push_back(back[n]);
    const auto t = tool_face.find(key_of(f));
    if (t == tool_face.end())
      throw std::runtime_error("gap_of_insertion: an inner shell of the gap is not on a tool cell (a shell tool?)");
    P3 centre{0, 0, 0};
    const auto nodes = out.cell(t->second);
    for (index_t n : nodes)
      for (int k = 0; k < 3; ++k) centre[k] += out.points[n][k] / static_cast<double>(nodes.size());
    gap.holes.push_back(centre);
  }
  return gap;
}

Gap nested_shells_gap(const std::array<double, 3>& c, double r, int subdivisions, int n) {
  gen::BoxSpec spec;
  spec.lo = {c[0] - 2 * r, c[1] - 2 * r, c[2] - 2 * r};
  spec.hi = {c[0] + 2 * r, c[1] + 2 * r, c[2] + 2 * r};
  spec.cells = {n, n, n};
  const MeshArrays box = gen::hex_box(spec);
  std::map<FaceKey, std::pair<int, std::vector<index_t>>> faces;
  for (std::size_t h = 0; h < box.num_cells(); ++h)
    for_each_face(box, h, [&](std::span<const index_t> f) {
      auto& e = faces[key_of(f)];
      if (e.first++ == 0) e.second.assign(f.begin(), f.end());
    });
  Gap gap;
  std::vector<index_t> map(box.num_points(), invalid_index);
  for (const auto& [k, e] : faces) {
    if (e.first != 1) continue;
    std::vector<index_t> f;
    for (index_t v : e.second) {
      if (map[v] == invalid_index) {
        map[v] = static_cast<index_t>(gap.boundary.points.size());
        gap.boundary.points.push_back(box.points[v]);
      }
      f.push_back(map[v]);
    }
    gap.boundary.add_cell(CellType::quadrilateral, f);
  }
  const MeshArrays sphere = gen::tri_sphere(c, r, subdivisions);
  const auto base = static_cast<index_t>(gap.boundary.points.size());
  gap.boundary.points.insert(gap.boundary.points.end(), sphere.points.begin(), sphere.points.end());
  for (std::size_t t = 0; t < sphere.num_cells(); ++t) {
    const auto f = sphere.cell(t);  // outward of the sphere: reversed, out of the gap
    gap.boundary.add_cell(CellType::triangle, {base + f[0], base + f[2], base + f[1]});
  }
  gap.holes.push_back(c);
  return gap;
}

Measure measure(const Gap& gap, const MeshArrays& fill) {
  Measure m;
  m.nodes = fill.num_points();
  const P3 ref = box_centre(gap.boundary);
  for (const auto& shell : shells(gap.boundary)) m.gap_volume += shell_volume(gap.boundary, shell, ref);
  std::map<FaceKey, std::pair<int, std::vector<index_t>>> faces;
  std::vector<char> used(fill.num_points(), 0);
  double jr_sum = 0, sj_sum = 0;
  std::array<double, 7> sj_type_sum{};
  m.jr_min = m.sj_min = 1;
  m.sj_min_type.fill(1);
  std::vector<geo::Vec3> xyz;
  for (std::size_t c = 0; c < fill.num_cells(); ++c) {
    const CellType t = fill.cell_types[c];
    ++m.cells[static_cast<int>(t)];
    if (dimension(t) != 3) continue;
    ++m.cells_3d;
    xyz.clear();
    for (index_t n : fill.cell(c)) {
      xyz.push_back(fill.points[n]);
      used[n] = 1;
    }
    const double jr = geo::scaled_jacobian_bound(t, xyz);
    m.jr_min = std::min(m.jr_min, jr);
    jr_sum += jr;
    if (jr <= 0) ++m.non_positive;
    const double sj = corner_scaled_jacobian(t, xyz);
    const int ti = static_cast<int>(t);
    m.sj_min = std::min(m.sj_min, sj);
    m.sj_min_type[ti] = std::min(m.sj_min_type[ti], sj);
    sj_sum += sj;
    sj_type_sum[ti] += sj;
    double v6 = 0;
    for_each_face(fill, c, [&](std::span<const index_t> f) {
      v6 += face_cone6(fill, f, ref);
      auto& e = faces[key_of(f)];
      if (e.first++ == 0) e.second.assign(f.begin(), f.end());
    });
    m.volume += v6 / 6;
  }
  const double n3 = static_cast<double>(std::max<std::size_t>(m.cells_3d, 1));
  m.jr_mean = jr_sum / n3;
  m.sj_mean = sj_sum / n3;
  for (int t = 0; t < 7; ++t) {
    if (m.cells[t] == 0) m.sj_min_type[t] = 0;
    m.sj_mean_type[t] = m.cells[t] ? sj_type_sum[t] / static_cast<double>(m.cells[t]) : 0;
  }
  const auto nb = static_cast<index_t>(gap.boundary.num_points());
  for (std::size_t n = 0; n < fill.num_points(); ++n) m.interior_nodes += used[n] && static_cast<index_t>(n) >= nb;
  // The boundary as the fill meets it.
  const auto open = [&](const FaceKey& k) {
    const auto it = faces.find(k);
    return it != faces.end() && it->second.first == 1 ? &it->second.first : nullptr;
  };
  for (std::size_t f = 0; f < gap.boundary.num_cells(); ++f) {
    const auto b = gap.boundary.cell(f);
    if (b.size() == 3) {
      if (int* o = open(key_of(b))) {
        *o = -1;  // seen
        ++m.triangles;
      } else {
        ++m.unmatched;
      }
      continue;
    }
    if (int* o = open(key_of(b))) {
      *o = -1;
      ++m.quads_as_quads;
      continue;
    }
    bool split = false;
    for (int s = 0; s < 2 && !split; ++s) {
      const auto& d = quad_both_splits;
      const std::array<index_t, 3> t0{b[d[2 * s][0]], b[d[2 * s][1]], b[d[2 * s][2]]};
      const std::array<index_t, 3> t1{b[d[2 * s + 1][0]], b[d[2 * s + 1][1]], b[d[2 * s + 1][2]]};
      int* o0 = open(key_of(t0));
      int* o1 = open(key_of(t1));
      if (o0 && o1) {
        *o0 = *o1 = -1;
        split = true;
        ++m.quads_split;
      }
    }
    if (!split) ++m.unmatched;
  }
  for (const auto& [k, e] : faces) m.extra += e.first == 1;
  return m;
}

MeshArrays fill_tetgen_with(const Gap& gap, FillTime* time, const std::string& switches) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  ref::tetgen::Plc plc;
  plc.points = gap.boundary.points;
  for (std::size_t f = 0; f < gap.boundary.num_cells(); ++f) {
    const auto b = gap.boundary.cell(f);
    if (b.size() == 3) {
      plc.triangles.push_back({b[0], b[1], b[2]});
      continue;
    }
    for (const auto& t : quad_split(std::span<const index_t, 4>(b.data(), 4))) plc.triangles.push_back({b[t[0]], b[t[1]], b[t[2]]});
  }
  // The holes as regions of attribute 1, the gap as the rest (attribute 0 with -A).
  std::vector<std::array<double, 4>> regions;
  for (const P3& h : gap.holes) regions.push_back({h[0], h[1], h[2], 1.0});
  const ref::tetgen::TetMesh t = ref::tetgen::tetrahedralize(plc, switches + (regions.empty() ? "Q" : "AQ"), regions);
  if (time) *time = {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), thread_cpu_seconds() - c0};
  if (!regions.empty() && t.attributes.size() != t.tets.size())
    throw std::runtime_error("fill_tetgen: TetGen gave no region attributes");
  MeshArrays out;
  out.points = t.points;
  for (std::size_t i = 0; i < t.tets.size(); ++i) {
    if (!regions.empty() && t.attributes[i] == 1.0) continue;
    const auto& q = t.tets[i];
    // TetGen's tets come in nhmd's orientation (fourth node on the positive side of the
    // first three counter-clockwise): copied as they are, never fixed per cell.
    out.add_cell(CellType::tetrahedron, {static_cast<index_t>(q[0]), static_cast<index_t>(q[1]),
                                         static_cast<index_t>(q[2]), static_cast<index_t>(q[3])});
  }
  return out;
}

MeshArrays fill_tetgen(const Gap& gap, FillTime* time) { return fill_tetgen_with(gap, time, "pY"); }
MeshArrays fill_tetgen_quality(const Gap& gap, FillTime* time) { return fill_tetgen_with(gap, time, "pq1.414Y"); }

namespace {
/// Runs `program in out`, waits; returns its exit status (or throws if it cannot run or died).
int run_program(const std::string& program, const std::string& in, const std::string& out) {
  std::vector<std::string> args{program, in, out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (const int e = ::posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ); e != 0)
    throw std::runtime_error(fmt::format("fill_gmsh: cannot run {}: {}", program, std::strerror(e)));
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) throw std::runtime_error("fill_gmsh: waitpid failed");
  if (!WIFEXITED(status)) throw std::runtime_error(fmt::format("fill_gmsh: {} died (status {})", program, status));
  return WEXITSTATUS(status);
}
}  // namespace

MeshArrays fill_gmsh(const Gap& gap, FillTime* time) {
  const MeshArrays& b = gap.boundary;
  const P3 ref = box_centre(b);
  const auto shell_list = shells(b);
  std::vector<std::size_t> outer, inner;
  for (std::size_t s = 0; s < shell_list.size(); ++s)
    (shell_volume(b, shell_list[s], ref) > 0 ? outer : inner).push_back(s);
  if (outer.size() != 1)
    throw std::runtime_error(fmt::format("fill_gmsh: the gap has {} outer shells (one expected)", outer.size()));
  gmsh_io::Input in;
  in.points = b.points;
  outer.insert(outer.end(), inner.begin(), inner.end());
  for (std::size_t s : outer) {
    auto& shell = in.shells.emplace_back();
    for (std::size_t f : shell_list[s]) {
      const auto nodes = b.cell(f);
      shell.emplace_back(nodes.begin(), nodes.end());
    }
  }
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() /
                   fmt::format("nhmd_gap_gmsh_{}_{}", static_cast<long>(::getpid()), counter++);
  std::filesystem::create_directories(dir);
  struct Cleanup {
    std::filesystem::path d;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    }
  } cleanup{dir};
  const std::string in_path = (dir / "gap.bin").string(), out_path = (dir / "fill.bin").string();
  gmsh_io::write(in_path, in);
  const char* program = std::getenv("NHMD_GAP_GMSH");
  const std::string prog = program ? program : NHMD_GAP_GMSH_PROGRAM;
  if (const int rc = run_program(prog, in_path, out_path); rc != 0)
    throw std::runtime_error(fmt::format("fill_gmsh: {} exited with {}", prog, rc));
  const gmsh_io::Output res = gmsh_io::read_output(out_path);
  if (!res.error.empty()) throw std::runtime_error(res.error);
  if (time) *time = {res.seconds, res.cpu_seconds};
  MeshArrays out;
  out.points = b.points;
  out.points.insert(out.points.end(), res.added_points.begin(), res.added_points.end());
  for (std::size_t c = 0; c < res.cells.size(); ++c) {
    const std::uint64_t g = res.types[c];
    const CellType t = g == 5 ? CellType::hexahedron : g == 6 ? CellType::prism : g == 7 ? CellType::pyramid
                                                                                         : CellType::tetrahedron;
    if (g < 4 || g > 7 || res.cells[c].size() != static_cast<std::size_t>(num_nodes(t)))
      throw std::runtime_error(fmt::format("fill_gmsh: cell {} of Gmsh type {} with {} nodes", c, g, res.cells[c].size()));
    std::vector<index_t> nodes;
    for (std::uint64_t n : res.cells[c]) {
      if (n >= out.points.size()) throw std::runtime_error(fmt::format("fill_gmsh: cell {} names node {}", c, n));
      nodes.push_back(static_cast<index_t>(n));
    }
    out.add_cell(t, nodes);
  }
  if (out.num_cells() == 0) throw std::runtime_error("fill_gmsh: Gmsh made no 3D cell");
  return out;
}

}  // namespace nhmd::bench
