// TetGen wrapper (see tetgen_wrap.hpp). TETLIBRARY makes terminatetetgen throw an int
// instead of calling exit(): every call into the library catches it.
#define TETLIBRARY
#include <tetgen.h>

#include "reference/tetgen_wrap.hpp"

#include <algorithm>
#include <cmath>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

#include "io/file_util.hpp"

namespace nhmd::ref::tetgen {
namespace {
// tetrahedralize() re-initialises the predicates with a static filter sized for its input;
// orient3d() of this wrapper must stay exact for any coordinates, so it resets them.
void exact_predicates_without_filter() { exactinit(0, 0, 1, 1.0, 1.0, 1.0); }
}  // namespace

TetMesh tetrahedralize(const Plc& plc, const std::string& switches, const std::vector<std::array<double, 4>>& regions) {
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(plc.points.size());
  in.pointlist = new REAL[3 * plc.points.size()];
  for (std::size_t i = 0; i < plc.points.size(); ++i)
    for (int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = plc.points[i][k];
  in.numberoffacets = static_cast<int>(plc.triangles.size());
  in.facetlist = new tetgenio::facet[plc.triangles.size()];
  in.facetmarkerlist = new int[plc.triangles.size()];
  for (std::size_t f = 0; f < plc.triangles.size(); ++f) {
    tetgenio::facet& fa = in.facetlist[f];
    fa.numberofpolygons = 1;
    fa.polygonlist = new tetgenio::polygon[1];
    fa.numberofholes = 0;
    fa.holelist = nullptr;
    fa.polygonlist[0].numberofvertices = 3;
    fa.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) fa.polygonlist[0].vertexlist[k] = static_cast<int>(plc.triangles[f][k]);
    in.facetmarkerlist[f] = plc.markers.empty() ? 1 : plc.markers[f];
  }
  if (!regions.empty()) {
    in.numberofregions = static_cast<int>(regions.size());
    in.regionlist = new REAL[5 * regions.size()];
    for (std::size_t r = 0; r < regions.size(); ++r) {
      for (int k = 0; k < 4; ++k) in.regionlist[5 * r + k] = regions[r][k];
      in.regionlist[5 * r + 4] = -1;  // no volume constraint
    }
  }
  std::string sw = switches;
  try {
    tetgenbehavior b;
    if (!b.parse_commandline(sw.data())) throw std::runtime_error("tetgen: bad switches " + switches);
    ::tetrahedralize(&b, &in, &out);
    exact_predicates_without_filter();
  } catch (int code) {
    exact_predicates_without_filter();
    throw std::runtime_error(fmt::format("tetgen: error code {} (switches {})", code, switches));
  }
  TetMesh m;
  m.points.resize(out.numberofpoints);
  for (int i = 0; i < out.numberofpoints; ++i)
    m.points[i] = {out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]};
  const int base = out.firstnumber;
  m.tets.resize(out.numberoftetrahedra);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
    for (int k = 0; k < 4; ++k) m.tets[t][k] = out.tetrahedronlist[t * out.numberofcorners + k] - base;
  if (out.neighborlist) {
    m.neighbors.resize(out.numberoftetrahedra);
    for (int t = 0; t < out.numberoftetrahedra; ++t)
      for (int k = 0; k < 4; ++k) {
        const int n = out.neighborlist[4 * t + k];
        m.neighbors[t][k] = n < base ? -1 : n - base;
      }
  }
  if (out.numberoftetrahedronattributes > 0) {
    m.attributes.resize(out.numberoftetrahedra);
    for (int t = 0; t < out.numberoftetrahedra; ++t)
      m.attributes[t] = out.tetrahedronattributelist[t * out.numberoftetrahedronattributes];
  }
  for (int f = 0; f < out.numberoftrifaces; ++f) {
    std::array<int, 3> s{out.trifacelist[3 * f] - base, out.trifacelist[3 * f + 1] - base,
                         out.trifacelist[3 * f + 2] - base};
    std::sort(s.begin(), s.end());
    m.subfaces.push_back(s);
    m.subface_markers.push_back(out.trifacemarkerlist ? out.trifacemarkerlist[f] : 0);
  }
  return m;
}

namespace {
/// The point orders of the retries (detect_self_intersections, region_volume): as given,
/// reversed, then two seeded shuffles.
std::vector<std::size_t> point_order(std::size_t n, int attempt) {
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  if (attempt >= 1) std::reverse(order.begin(), order.end());
  if (attempt >= 2) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(20261217 + attempt));
    std::shuffle(order.begin(), order.end(), rng);
  }
  return order;
}

Plc reordered(const Plc& plc, const std::vector<std::size_t>& order) {
  Plc r;
  r.markers = plc.markers;
  std::vector<index_t> where(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    where[order[k]] = static_cast<index_t>(k);
    r.points.push_back(plc.points[order[k]]);
  }
  for (const auto& t : plc.triangles) r.triangles.push_back({where[t[0]], where[t[1]], where[t[2]]});
  return r;
}

/// One `tetgen -d` run on plc with its points written in the order `order` (a permutation of
/// the point ids; the triangles renumbered to match). Returns TetGen's output and exit status.
std::pair<std::string, int> run_detect(const Plc& plc, const std::vector<std::size_t>& order) {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() /
                   fmt::format("nhmd_tetgen_{}_{}", static_cast<long>(::getpid()), counter++);
  std::filesystem::create_directories(dir);
  const auto file = dir / "plc.smesh";
  {
    std::vector<std::size_t> where(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) where[order[k]] = k;
    std::ofstream o(file);
    o << plc.points.size() << " 3 0 0\n";
    for (std::size_t k = 0; k < order.size(); ++k) {
      const auto& q = plc.points[order[k]];
      o << k << ' ' << io::format_double(q[0]) << ' ' << io::format_double(q[1]) << ' ' << io::format_double(q[2])
        << '\n';
    }
    o << plc.triangles.size() << " 0\n";
    for (const auto& t : plc.triangles) o << "3 " << where[t[0]] << ' ' << where[t[1]] << ' ' << where[t[2]] << '\n';
    o << "0\n0\n";
    if (!o) throw std::runtime_error("tetgen: cannot write " + file.string());
  }
  std::string output;
  const std::string cmd = fmt::format("cd '{}' && tetgen -d plc.smesh 2>&1", dir.string());
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("tetgen: cannot run the tetgen program");
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) output.append(buf, n);
  const int rc = ::pclose(p);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return {output, rc};
}

/// switches with TetGen's `n` (neighbours) added where it is missing.
std::string with_neighbors(const std::string& switches) {
  return switches.find('n') == std::string::npos ? switches + "n" : switches;
}

/// The region attribute of each tet of tm, taken from its component: the tets joined across
/// faces that are not on the PLC (not among tm.subfaces). TetGen 1.5.0 assigns attributes when
/// it carves the regions and does not pass them on to some tets it makes later (the Steiner
/// points of -Y, the flips of its optimisation): those read 0 inside a seeded region. A
/// component whose tets carry more than one non-zero attribute is an error (two seeds of
/// different regions with no PLC face between them); one with none keeps 0.
std::vector<double> attributes_by_component(const TetMesh& tm) {
  if (tm.attributes.empty()) return {};
  if (tm.neighbors.size() != tm.tets.size()) throw std::runtime_error("tetgen: no neighbours in the output");
  std::set<std::array<int, 3>> on_plc(tm.subfaces.begin(), tm.subfaces.end());
  std::vector<double> attr(tm.tets.size(), 0);
  std::vector<char> seen(tm.tets.size(), 0);
  std::vector<std::size_t> component, stack;
  for (std::size_t s = 0; s < tm.tets.size(); ++s) {
    if (seen[s]) continue;
    component.clear();
    stack = {s};
    seen[s] = 1;
    double a = 0;
    while (!stack.empty()) {
      const std::size_t t = stack.back();
      stack.pop_back();
      component.push_back(t);
      if (tm.attributes[t] != 0) {
        if (a != 0 && a != tm.attributes[t])
          throw std::runtime_error(fmt::format("tetgen: regions {} and {} meet without a PLC face between them", a,
                                               tm.attributes[t]));
        a = tm.attributes[t];
      }
      for (int k = 0; k < 4; ++k) {
        const int nb = tm.neighbors[t][k];
        if (nb < 0 || seen[nb]) continue;
        // TetGen's neighbour k is across the face opposite corner k.
        std::array<int, 3> f{};
        for (int j = 0, w = 0; j < 4; ++j)
          if (j != k) f[w++] = tm.tets[t][j];
        std::sort(f.begin(), f.end());
        if (on_plc.count(f)) continue;
        seen[nb] = 1;
        stack.push_back(static_cast<std::size_t>(nb));
      }
    }
    for (std::size_t t : component) attr[t] = a;
  }
  return attr;
}
}  // namespace

SelfIntersectionReport detect_self_intersections(const Plc& plc) {
  // TetGen 1.5.0's -d can stop on an assertion (tetgen.cxx:11026, `locate`) for some inputs,
  // points on a grid among them, depending on the order the points come in; the answer does not
  // depend on that order. So where a run gives no report, the same PLC is run again with its
  // points reversed, then in two seeded shuffles; all four failing is an error with every output.
  std::string outputs;
  for (int attempt = 0; attempt < 4; ++attempt) {
    auto [output, rc] = run_detect(plc, point_order(plc.points.size(), attempt));
    SelfIntersectionReport r;
    r.output = output;
    std::smatch mt;
    if (std::regex_search(r.output, mt, std::regex(R"(Found (\d+) pairs of faces are intersecting)"))) {
      r.intersecting_pairs = std::stol(mt[1]);
      return r;
    }
    if (r.output.find("No faces are intersecting") != std::string::npos) {
      r.intersecting_pairs = 0;
      return r;
    }
    outputs += fmt::format("attempt {} (exit status {}):\n{}", attempt + 1, rc, output);
  }
  throw std::runtime_error(fmt::format("tetgen -d: unexpected report in 4 point orders:\n{}", outputs));
}

double region_volume(const Plc& plc, const std::string& switches, const std::vector<std::array<double, 4>>& regions,
                     double attribute) {
  std::string ends;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const Plc p = reordered(plc, point_order(plc.points.size(), attempt));
    int fd[2];
    if (::pipe(fd) != 0) throw std::runtime_error("tetgen: pipe failed");
    std::fflush(nullptr);
    const pid_t child = ::fork();
    if (child < 0) throw std::runtime_error("tetgen: fork failed");
    if (child == 0) {  // the child: TetGen, the sum, one message, _exit
      ::close(fd[0]);
      char msg[512];
      int len;
      try {
        const TetMesh tm = tetrahedralize(p, with_neighbors(switches), regions);
        const std::vector<double> attr = attributes_by_component(tm);
        double v = 0;
        for (std::size_t t = 0; t < tm.tets.size(); ++t) {
          if (attr.empty() || attr[t] != attribute) continue;
          const Point &a = tm.points[tm.tets[t][0]], &b = tm.points[tm.tets[t][1]], &c = tm.points[tm.tets[t][2]],
                      &d = tm.points[tm.tets[t][3]];
          const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
                       z[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
          v += std::abs(u[0] * (w[1] * z[2] - w[2] * z[1]) - u[1] * (w[0] * z[2] - w[2] * z[0]) +
                        u[2] * (w[0] * z[1] - w[1] * z[0])) / 6;
        }
        len = std::snprintf(msg, sizeof msg, "ok %.17g\n", v);
      } catch (const std::exception& e) {
        len = std::snprintf(msg, sizeof msg, "error %s\n", e.what());
      }
      const ssize_t n = ::write(fd[1], msg, static_cast<std::size_t>(std::max(len, 0)));
      ::_exit(n == len ? 0 : 1);
    }
    ::close(fd[1]);
    std::string msg;
    char buf[512];
    ssize_t n;
    while ((n = ::read(fd[0], buf, sizeof buf)) > 0) msg.append(buf, static_cast<std::size_t>(n));
    ::close(fd[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && msg.rfind("ok ", 0) == 0) return std::stod(msg.substr(3));
    if (msg.rfind("error ", 0) == 0) throw std::runtime_error(msg.substr(6, msg.find_last_not_of('\n') - 5));
    ends += fmt::format("; attempt {}: {}", attempt + 1,
                        WIFSIGNALED(status) ? fmt::format("stopped by signal {} (a TetGen assertion)", WTERMSIG(status))
                                            : fmt::format("exit status {}", WEXITSTATUS(status)));
  }
  throw std::runtime_error("tetgen: tetrahedralize did not come back in 4 point orders" + ends);
}

double orient3d(const Point& a, const Point& b, const Point& c, const Point& d) {
  static const bool init = (exact_predicates_without_filter(), true);
  (void)init;
  Point A = a, B = b, C = c, D = d;
  return ::orient3d(A.data(), B.data(), C.data(), D.data());
}

}  // namespace nhmd::ref::tetgen
